// Exit codes of the fuzzymorph command (documented in the README and --help).
#ifndef FUZZYMORPH_CLI_EXIT_CODES_H
#define FUZZYMORPH_CLI_EXIT_CODES_H

namespace fuzzymorph::cli {

enum Exit_code : int {
  exit_ok = 0,
  exit_internal_error = 1,  ///< a bug: please report it
  exit_usage_error = 2,     ///< unknown option, missing or malformed argument, option out of range
  exit_input_error = 3,     ///< unreadable file, malformed input, outline rejected
  exit_output_error = 4,    ///< the result could not be written
  exit_invalid_frames = 5   ///< morph --strict: an in-between is not a valid outline
};

inline constexpr const char* exit_codes_help =
    "Exit codes: 0 success, 1 internal error, 2 usage error (bad option or argument),\n"
    "3 input error (unreadable file, malformed input, invalid outline), 4 output error,\n"
    "5 an in-between is not a valid outline (morph --strict).";

}  // namespace fuzzymorph::cli

#endif  // FUZZYMORPH_CLI_EXIT_CODES_H
