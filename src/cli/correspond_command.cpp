// fuzzymorph correspond SRC DST [--hint I:J] [--solver dijkstra|dp] [--weights W1,W2]
#include "arguments.h"
#include "commands.h"
#include "exit_codes.h"

#include <fuzzymorph/correspondence/compute_vertex_correspondence.h>
#include <fuzzymorph/exceptions.h>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <iostream>
#include <memory>
#include <string>

namespace fuzzymorph::cli {
namespace {

void run_correspond(const Correspondence_arguments& options) {
  const Correspondence_options settings = options.options();

  const auto outlines = options.read_outlines();
  const auto& source = outlines.first;
  const auto& target = outlines.second;

  Vertex_correspondence result;
  run_reporting_files([&] { result = compute_vertex_correspondence(source, target, settings); },
                      options.source_path, options.target_path);

  nlohmann::json pairs = nlohmann::json::array();
  for (const Vertex_pair& pair : result.pairs) pairs.push_back({pair.source, pair.target});
  const nlohmann::json out = {
      {"source_vertices", result.source_vertices},
      {"target_vertices", result.target_vertices},
      {"pairs", pairs},
      {"similarity", result.similarity},
      {"cost", result.cost},
      {"start", {result.start.source, result.start.target}},
      {"solver", options.solver},
  };
  std::cout << out.dump() << '\n' << std::flush;
  if (!std::cout) throw Command_error("cannot write the result to standard output", exit_output_error);
}

}  // namespace

Command_action add_correspond_command(CLI::App& app) {
  auto options = std::make_shared<Correspondence_arguments>();
  CLI::App* command = app.add_subcommand(
      "correspond",
      "Find the fuzzy vertex correspondence of two outlines and print it as JSON:\n"
      "{\"source_vertices\":M,\"target_vertices\":N,\"pairs\":[[i,j],...],\"similarity\":S,"
      "\"cost\":C,...}\nwith 0-based vertex indices in input order (closing point excluded).");
  options->add_to(*command);
  command->footer(exit_codes_help);
  return [options] { run_correspond(*options); };
}

}  // namespace fuzzymorph::cli
