// fuzzymorph: the command-line tool. Subcommands live in their own files;
// this file parses the command line and maps every failure to an exit code
// and one line on stderr.
#include "atomic_file.h"
#include "commands.h"
#include "exit_codes.h"

#include <fuzzymorph/internal/format_number.h>
#include <fuzzymorph/version.h>

#include <CLI/CLI.hpp>

#include <exception>
#include <iostream>
#include <new>
#include <regex>
#include <string>

namespace {

/// CLI11's messages as sentences that say what to give instead; our own
/// checks (the validators of arguments.h) already read so and pass through.
std::string sentence_of(const CLI::ParseError& error) {
  const std::string text = error.what();
  std::smatch m;
  if (dynamic_cast<const CLI::ExtrasError*>(&error)) {
    const auto colon = text.find(": ");
    const std::string extras = colon == std::string::npos ? text : text.substr(colon + 2);
    return "unknown option or extra argument: " + fuzzymorph::internal::abbreviate_input(extras, 80);
  }
  if (std::regex_match(text, m, std::regex("(.+) is required")))
    return "the argument " + m[1].str() + " is missing";
  if (std::regex_match(text, m, std::regex("(--?[A-Za-z0-9-]+): [0-9]+ required [A-Z]+ missing")))
    return m[1].str() + " needs a value";
  if (std::regex_match(text, m, std::regex("(--?[A-Za-z0-9-]+): (.*) not in \\{(.*)\\}"))) {
    const std::string choices = std::regex_replace(m[3].str(), std::regex(","), ", ");
    return m[1].str() + ": expected one of " + choices + ", got '" + fuzzymorph::internal::abbreviate_input(m[2].str()) + "'";
  }
  if (std::regex_match(text, m, std::regex("Could not convert: (--?[A-Za-z0-9-]+) = (.*)")))
    return m[1].str() + ": expected a number, got '" + fuzzymorph::internal::abbreviate_input(m[2].str()) + "'";
  if (std::regex_match(text, m, std::regex("(--?[A-Za-z0-9-]+) excludes (--?[A-Za-z0-9-]+)")))
    return m[1].str() + " and " + m[2].str() + " exclude each other: give one of them";
  return text;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace fuzzymorph::cli;
  install_interrupt_cleanup();
  CLI::App app("fuzzymorph " FUZZYMORPH_VERSION
               ": morph one 2D outline into another (Zhang 1996, fuzzy warping).",
               "fuzzymorph");
  app.footer(exit_codes_help);
  app.set_version_flag("--version", std::string("fuzzymorph ") + FUZZYMORPH_VERSION);
  app.require_subcommand(1);

  const Command_action correspond = add_correspond_command(app);
  const Command_action morph = add_morph_command(app);
  const Command_action demo = add_demo_command(app);
  const Command_action batch = add_batch_command(app);
  const Command_action bench_quality = add_bench_quality_command(app);

  // CLI11 would only say that a subcommand is required.
  if (argc > 1 && argv[1][0] != '-' && app.get_subcommands([&](CLI::App* command) {
                                          return command->get_name() == argv[1];
                                        }).empty()) {
    std::cerr << "fuzzymorph: unknown subcommand '" << argv[1]
              << "' (available: correspond, morph, demo, batch, bench-quality; run 'fuzzymorph --help')\n";
    return exit_usage_error;
  }

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    const std::string command = argc > 1 && argv[1][0] != '-' ? std::string(" ") + argv[1] : std::string();
    std::cerr << "fuzzymorph: " << sentence_of(e) << "\n(run 'fuzzymorph" << command << " --help' for usage)\n";
    return exit_usage_error;
  }

  try {
    if (app.got_subcommand("correspond")) correspond();
    if (app.got_subcommand("morph")) morph();
    if (app.got_subcommand("demo")) demo();
    if (app.got_subcommand("batch")) batch();
    if (app.got_subcommand("bench-quality")) bench_quality();
    return exit_ok;
  } catch (const Command_error& e) {
    std::cerr << "fuzzymorph: " << e.what() << '\n';
    return e.exit_code();
  } catch (const std::bad_alloc&) {
    std::cerr << "fuzzymorph: out of memory\n";
    return exit_internal_error;
  } catch (const std::exception& e) {
    std::cerr << "fuzzymorph: internal error: " << e.what() << '\n';
    return exit_internal_error;
  }
}
