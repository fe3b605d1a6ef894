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

struct Correspond_options {
  std::string source_path;
  std::string target_path;
  std::string hint;
  std::string solver = "dp";
  std::string weights;
};

void run_correspond(const Correspond_options& options) {
  Correspondence_options settings;
  if (!options.hint.empty()) settings.hint = parse_vertex_pair(options.hint, "--hint");
  if (!options.weights.empty()) settings.weights = parse_similarity_weights(options.weights);
  settings.solver = options.solver == "dijkstra" ? Correspondence_solver::dijkstra
                                                 : Correspondence_solver::dynamic_programming;

  const auto source = read_outline(options.source_path);
  const auto target = read_outline(options.target_path);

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
  auto options = std::make_shared<Correspond_options>();
  CLI::App* command = app.add_subcommand(
      "correspond",
      "Find the fuzzy vertex correspondence of two outlines and print it as JSON:\n"
      "{\"source_vertices\":M,\"target_vertices\":N,\"pairs\":[[i,j],...],\"similarity\":S,"
      "\"cost\":C,...}\nwith 0-based vertex indices in input order (closing point excluded).");
  command->add_option("SRC", options->source_path, "source outline (WKT POLYGON file)")->required();
  command->add_option("DST", options->target_path, "target outline (WKT POLYGON file)")->required();
  command->add_option("--hint", options->hint,
                      "a known pair I:J (source vertex I corresponds to target vertex J)");
  command->add_option("--solver", options->solver,
                      "shortest-path search: dp (banded dynamic program) or dijkstra (reference)")
      ->check(CLI::IsMember({"dp", "dijkstra"}))
      ->capture_default_str();
  command->add_option("--weights", options->weights,
                      "sim_t weights W1,W2 for edge ratio and angle (default 0.5,0.5)");
  command->footer(exit_codes_help);
  return [options] { run_correspond(*options); };
}

}  // namespace fuzzymorph::cli
