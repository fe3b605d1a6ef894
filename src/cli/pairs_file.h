// Pairs files (tab-separated, a header line naming the columns pair_id,
// source_file, target_file and optionally hint and note; file names relative
// to the pairs file), read by batch and bench-quality.
#ifndef FUZZYMORPH_CLI_PAIRS_FILE_H
#define FUZZYMORPH_CLI_PAIRS_FILE_H

#include <cstddef>
#include <string>
#include <vector>

namespace fuzzymorph::cli {

struct Pairs_file_entry {
  std::size_t line = 0;
  std::string id, source, target, hint, note;
};

/// The entries of `path` (blank lines and lines starting with # skipped, a
/// UTF-8 byte order mark allowed); a Command_error (exit 3) naming the line
/// when a required field is missing or a pair_id is not a plain file name
/// (no '/', '\\', control characters, "." or ".."), and naming the lines
/// when a pair_id is used twice: ids name output files.
std::vector<Pairs_file_entry> read_pairs_file(const std::string& path);

}  // namespace fuzzymorph::cli

#endif  // FUZZYMORPH_CLI_PAIRS_FILE_H
