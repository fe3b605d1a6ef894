// fuzzymorph correspond SRC DST [--hint I:J] [--solver dijkstra|dp] [--weights W1,W2]
#include "commands.h"
#include "exit_codes.h"

#include <fuzzymorph/correspondence/compute_vertex_correspondence.h>
#include <fuzzymorph/exceptions.h>
#include <fuzzymorph/io/read_wkt_polygon.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <charconv>
#include <iostream>
#include <memory>
#include <optional>
#include <string>

namespace fuzzymorph::cli {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;

struct Correspond_options {
  std::string source_path;
  std::string target_path;
  std::string hint;
  std::string solver = "dp";
  std::string weights;
};

std::optional<std::size_t> parse_index(const std::string& text) {
  std::size_t value = 0;
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, value);
  if (text.empty() || ec != std::errc() || ptr != end) return std::nullopt;
  return value;
}

Vertex_pair parse_hint(const std::string& text) {
  const auto colon = text.find(':');
  if (colon != std::string::npos) {
    const auto source = parse_index(text.substr(0, colon));
    const auto target = parse_index(text.substr(colon + 1));
    if (source && target) return Vertex_pair{*source, *target};
  }
  throw Command_error("--hint: expected I:J with two vertex indices (0-based), got '" + text + "'",
                      exit_usage_error);
}

Similarity_weights parse_weights(const std::string& text) {
  const auto comma = text.find(',');
  if (comma != std::string::npos) {
    try {
      std::size_t used_1 = 0, used_2 = 0;
      const std::string first = text.substr(0, comma), second = text.substr(comma + 1);
      const double w1 = std::stod(first, &used_1);
      const double w2 = std::stod(second, &used_2);
      if (used_1 == first.size() && used_2 == second.size()) {
        Similarity_weights weights{w1, w2};
        check_similarity_weights(weights);
        return weights;
      }
    } catch (const Invalid_argument_error& e) {
      throw Command_error(std::string("--weights: ") + e.what(), exit_usage_error);
    } catch (const std::exception&) {
    }
  }
  throw Command_error("--weights: expected W1,W2 (two numbers in [0, 1] summing to 1), got '" +
                          text + "'",
                      exit_usage_error);
}

CGAL::Polygon_2<Kernel> read_outline(const std::string& path) {
  try {
    return read_wkt_polygon_file<Kernel>(path);
  } catch (const Error& e) {
    throw Command_error(path + ": " + e.what(), exit_input_error);
  }
}

void run_correspond(const Correspond_options& options) {
  Correspondence_options settings;
  if (!options.hint.empty()) settings.hint = parse_hint(options.hint);
  if (!options.weights.empty()) settings.weights = parse_weights(options.weights);
  settings.solver = options.solver == "dijkstra" ? Correspondence_solver::dijkstra
                                                 : Correspondence_solver::dynamic_programming;

  const auto source = read_outline(options.source_path);
  const auto target = read_outline(options.target_path);

  Vertex_correspondence result;
  try {
    result = compute_vertex_correspondence(source, target, settings);
  } catch (const Invalid_outline_error& e) {
    // The message starts with "source: " or "target: "; name the file instead.
    const std::string message = e.what();
    const bool is_source = message.rfind("source: ", 0) == 0;
    const std::string& path = is_source ? options.source_path : options.target_path;
    throw Command_error(path + ": " + message.substr(message.find(": ") + 2), exit_input_error);
  } catch (const Invalid_argument_error& e) {
    throw Command_error(e.what(), exit_usage_error);
  }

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
