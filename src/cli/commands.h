// The subcommands of the fuzzymorph command. Each registers its options on the
// application and returns the action to run once the command line is parsed.
#ifndef FUZZYMORPH_CLI_COMMANDS_H
#define FUZZYMORPH_CLI_COMMANDS_H

#include <CLI/CLI.hpp>

#include <functional>
#include <stdexcept>
#include <string>

namespace fuzzymorph::cli {

/// A failure the command reports to the user: a one-line message and the
/// exit code it maps to.
class Command_error : public std::runtime_error {
public:
  Command_error(const std::string& message, int exit_code)
      : std::runtime_error(message), exit_code_(exit_code) {}
  int exit_code() const noexcept { return exit_code_; }

private:
  int exit_code_;
};

using Command_action = std::function<void()>;

/// `fuzzymorph correspond SRC DST ...`: prints the vertex correspondence as JSON.
Command_action add_correspond_command(CLI::App& app);

/// `fuzzymorph morph SRC DST ...`: prints the in-between polygons.
Command_action add_morph_command(CLI::App& app);

/// `fuzzymorph demo [--out DIR]`: the gallery of the bundled morphs.
Command_action add_demo_command(CLI::App& app);

/// `fuzzymorph batch PAIRS.tsv --out DIR`: many morphs in parallel.
Command_action add_batch_command(CLI::App& app);

/// `fuzzymorph bench-quality [PAIRS.tsv]`: every method on every pair, measured.
Command_action add_bench_quality_command(CLI::App& app);

}  // namespace fuzzymorph::cli

#endif  // FUZZYMORPH_CLI_COMMANDS_H
