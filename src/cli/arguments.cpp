#include "arguments.h"

#include "exit_codes.h"

#include <fuzzymorph/exceptions.h>
#include <fuzzymorph/io/read_outline.h>

#include <iostream>
#include <iterator>

#include <charconv>
#include <optional>

namespace fuzzymorph::cli {
namespace {

std::optional<std::size_t> parse_index(const std::string& text) {
  std::size_t value = 0;
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, value);
  if (text.empty() || ec != std::errc() || ptr != end) return std::nullopt;
  return value;
}

}  // namespace

Vertex_pair parse_vertex_pair(const std::string& text, const std::string& option) {
  const auto colon = text.find(':');
  if (colon != std::string::npos) {
    const auto source = parse_index(text.substr(0, colon));
    const auto target = parse_index(text.substr(colon + 1));
    if (source && target) return Vertex_pair{*source, *target};
  }
  throw Command_error(option + ": expected I:J with two vertex indices (0-based), got '" + text + "'",
                      exit_usage_error);
}

Similarity_weights parse_similarity_weights(const std::string& text) {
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
  throw Command_error("--weights: expected W1,W2 (two numbers in [0, 1] summing to 1), got '" + text + "'",
                      exit_usage_error);
}

void Correspondence_arguments::add_to(CLI::App& command) {
  command.add_option("SRC", source_path, "source outline file (WKT, GeoJSON, SVG, SVG path data; - for stdin)")
      ->required();
  command.add_option("DST", target_path, "target outline file (as SRC)")->required();
  command.add_option("--input-format", input_format,
                     "format of SRC and DST: wkt, geojson, svg, svgpath (default: by extension; needed for -)")
      ->check(CLI::IsMember({"wkt", "geojson", "svg", "svgpath"}));
  command.add_option("--feature", feature, "GeoJSON: the feature of a FeatureCollection to read (0-based), both files");
  command.add_option("--source-feature", source_feature, "GeoJSON: the same for SRC only");
  command.add_option("--target-feature", target_feature, "GeoJSON: the same for DST only");
  command.add_option("--hint", hint, "a known pair I:J (source vertex I corresponds to target vertex J)");
  command.add_option("--solver", solver,
                     "correspondence search: dc (all starts by divide and conquer, O(mn log n)), dp (one banded\n"
                     "dynamic program per start), dijkstra (Boost.Graph, the paper's search, reference) or\n"
                     "multires (approximate, for the largest outlines: exact on a coarse copy, refined in a band)")
      ->check(CLI::IsMember({"dc", "dp", "dijkstra", "multires"}))
      ->capture_default_str();
  command.add_option("--weights", weights, "sim_t weights W1,W2 for edge ratio and angle (default 0.5,0.5)");
}

Correspondence_options Correspondence_arguments::options() const {
  Correspondence_options result;
  if (!hint.empty()) result.hint = parse_vertex_pair(hint, "--hint");
  if (!weights.empty()) result.weights = parse_similarity_weights(weights);
  result.solver = solver == "dijkstra"   ? Correspondence_solver::dijkstra
                  : solver == "dp"       ? Correspondence_solver::dynamic_programming
                  : solver == "multires" ? Correspondence_solver::multiresolution
                                         : Correspondence_solver::divide_and_conquer;
  return result;
}

std::pair<CGAL::Polygon_2<Kernel>, CGAL::Polygon_2<Kernel>> Correspondence_arguments::read_outlines() const {
  if (source_path == "-" && target_path == "-")
    throw Command_error("only one of SRC and DST can be read from standard input", exit_usage_error);
  return {read_outline(source_path, input_format, source_feature ? source_feature : feature),
          read_outline(target_path, input_format, target_feature ? target_feature : feature)};
}

CGAL::Polygon_2<Kernel> read_outline(const std::string& path, const std::string& format,
                                     std::optional<std::size_t> feature) {
  const std::string name = path == "-" ? "standard input" : path;
  try {
    if (path == "-") {
      if (format.empty())
        throw Command_error("reading standard input needs --input-format (wkt, geojson, svg, svgpath)",
                            exit_usage_error);
      const std::string text{std::istreambuf_iterator<char>(std::cin), std::istreambuf_iterator<char>()};
      return fuzzymorph::read_outline<Kernel>(text, outline_format_named(format), feature);
    }
    const std::optional<Outline_format> chosen =
        format.empty() ? std::nullopt : std::optional<Outline_format>(outline_format_named(format));
    return read_outline_file<Kernel>(path, chosen, feature);
  } catch (const Invalid_argument_error& e) {
    throw Command_error(name + ": " + e.what(), exit_usage_error);
  } catch (const Error& e) {
    throw Command_error(name + ": " + e.what(), exit_input_error);
  }
}

void run_reporting_files(const std::function<void()>& compute, const std::string& source_path,
                         const std::string& target_path) {
  try {
    compute();
  } catch (const Invalid_outline_error& e) {
    const std::string message = e.what();
    const bool is_source = message.rfind("source: ", 0) == 0;
    const bool is_target = message.rfind("target: ", 0) == 0;
    const std::string& path = is_source ? source_path : target_path;
    const std::string reason = is_source || is_target ? message.substr(8) : message;
    throw Command_error(path + ": " + reason, exit_input_error);
  } catch (const Invalid_argument_error& e) {
    throw Command_error(e.what(), exit_usage_error);
  }
}

}  // namespace fuzzymorph::cli
