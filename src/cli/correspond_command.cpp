// fuzzymorph correspond SRC DST [--correspondence auto|fuzzy|physical] [--hint I:J] [--solver ...] [--weights W1,W2]
#include "arguments.h"
#include "commands.h"
#include "exit_codes.h"
#include "frames_output.h"
#include "multipolygon_morph.h"

#include <fuzzymorph/correspondence/compute_vertex_correspondence.h>
#include <fuzzymorph/exceptions.h>
#include <fuzzymorph/interpolation/Polygon_morpher_2.h>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <iostream>
#include <memory>
#include <string>

namespace fuzzymorph::cli {
namespace {

struct Correspond_options : Correspondence_arguments {
  std::string correspondence = "auto";
};

void run_correspond(const Correspond_options& options) {
  const Correspondence_options settings = options.options();

  // Outlines with holes or several parts: which part becomes which.
  const auto inputs = options.read_outline_inputs(true);
  {
    if (inputs.first.multipolygon || inputs.second.multipolygon) {
      if (settings.hint)
        throw Command_error("--hint names a vertex pair of two polygons, and SRC or DST has holes or several parts; "
                            "leave it out",
                            exit_usage_error);
      const auto multipolygon_of = [](const Outline_input& input, const std::string& path) {
        if (input.is_curved())
          throw Command_error(path + ": the outline has curves; correspond takes polygons ('fuzzymorph morph' takes "
                                     "curves)",
                              exit_input_error);
        return input.multipolygon ? *input.multipolygon : as_multipolygon(input.polygon);
      };
      write_output(part_matching_json(multipolygon_of(inputs.first, options.source_path),
                                      multipolygon_of(inputs.second, options.target_path)) +
                       "\n",
                   "");
      return;
    }
  }
  const auto polygon_of = [](const Outline_input& input, const std::string& path) -> const CGAL::Polygon_2<Kernel>& {
    if (input.is_curved())
      throw Command_error((path == "-" ? std::string("standard input") : path) +
                              ": the outline has curves; this command takes polygons ('fuzzymorph morph' takes curves)",
                          exit_input_error);
    return input.polygon;
  };
  const auto& source = polygon_of(inputs.first, options.source_path);
  const auto& target = polygon_of(inputs.second, options.target_path);

  // The fuzzy search alone, or the morph's own choice (the one `morph` uses
  // with the same options), which may be the physical correspondence.
  Vertex_correspondence result;
  std::string method = "fuzzy";
  std::string solver = options.solver;
  run_reporting_files(
      [&] {
        if (options.correspondence == "fuzzy") {
          result = compute_vertex_correspondence(source, target, settings);
          return;
        }
        Morph_options morph;
        morph.correspondence = settings;
        morph.correspondence_method =
            options.correspondence == "physical" ? Correspondence_method::physical : Correspondence_method::automatic;
        const Polygon_morpher_2<Kernel> morpher(source, target, morph);
        result = morpher.correspondence();
        if (morpher.correspondence_method() == Correspondence_method::physical) method = "physical";
        if (morpher.used_multiresolution_fallback()) {
          note_multiresolution_fallback(result.source_vertices, result.target_vertices);
          method = "fuzzy";
          solver = "multires";
        }
      },
      options.source_path, options.target_path);

  nlohmann::json pairs = nlohmann::json::array();
  for (const Vertex_pair& pair : result.pairs) pairs.push_back({pair.source, pair.target});
  nlohmann::json out = {
      {"source_vertices", result.source_vertices},
      {"target_vertices", result.target_vertices},
      {"pairs", pairs},
      {"similarity", result.similarity},
      {"cost", result.cost},
      {"start", {result.start.source, result.start.target}},
      {"correspondence", method},
  };
  // The solver searches the fuzzy correspondence; the physical one has its own.
  if (method == "fuzzy") out["solver"] = solver;
  std::cout << out.dump() << '\n' << std::flush;
  if (!std::cout) throw Command_error("cannot write the result to standard output", exit_output_error);
}

}  // namespace

Command_action add_correspond_command(CLI::App& app) {
  auto options = std::make_shared<Correspond_options>();
  CLI::App* command = app.add_subcommand(
      "correspond",
      "Find the vertex correspondence of two outlines, the one 'morph' uses with the same options,\n"
      "and print it as JSON: {\"source_vertices\":M,\"target_vertices\":N,\"pairs\":[[i,j],...],\n"
      "\"similarity\":S,\"cost\":C,\"correspondence\":\"physical\"|\"fuzzy\",...} with 0-based vertex indices\n"
      "in input order (closing point excluded). similarity is sim_p of the pairs whichever search found\n"
      "them; cost is what that search minimized (the sum of 1 - sim_t, or the physical work).\n"
      "Outlines with holes or several parts: the matching of parts and holes instead,\n"
      "{\"parts\":[{\"source\":I,\"target\":J,\"cost\":C,\"holes\":[...]},...],...} (null: no partner).");
  options->add_to(*command);
  command->add_option("--correspondence", options->correspondence,
                      "auto (default: what morph uses), fuzzy (the paper: maximal sim_p; --solver applies) or\n"
                      "physical (least stretching and bending work)")
      ->check(CLI::IsMember({"auto", "fuzzy", "physical"}))
      ->capture_default_str();
  command->footer(exit_codes_help);
  return [options] { run_correspond(*options); };
}

}  // namespace fuzzymorph::cli
