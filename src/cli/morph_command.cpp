// fuzzymorph morph SRC DST (--frames N | --t T) [options]: the in-between
// polygons, one WKT POLYGON per line; --explain prints why instead.
#include "arguments.h"
#include "commands.h"
#include "exit_codes.h"
#include "frames_output.h"
#include "morph_settings.h"
#include "multipolygon_morph.h"

#include <fuzzymorph/curve/Curve_morpher_2.h>
#include <fuzzymorph/internal/format_number.h>
#include <fuzzymorph/interpolation/check_frames.h>
#include <fuzzymorph/interpolation/Polygon_morpher_2.h>
#include <fuzzymorph/interpolation/option_names.h>
#include <fuzzymorph/io/read_outline.h>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <iterator>
#include <iostream>
#include <map>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

namespace fuzzymorph::cli {
namespace {

struct Morph_command_options : Correspondence_arguments, Morph_method_arguments {
  std::optional<std::size_t> frames;
  std::optional<double> t;
  std::string format = "wkt";
  std::string output;
  unsigned jobs = std::max(1u, std::thread::hardware_concurrency());
  bool lines = false;
  bool explain = false;
  std::optional<std::string> keys;
  std::optional<double> tolerance;
  std::string pairing = "ordered";
  bool paired_endpoints = false;
  std::optional<int> precision;
  std::optional<double> size;
  std::optional<double> duration;
  std::optional<std::string> fill, stroke, easing;
  bool once = false;
  /// What was given on the command line, for the options that apply only
  /// to some formats or inputs.
  bool pairing_given = false, format_given = false;
  bool strict = false;
  std::vector<std::string> part_hints;
  std::optional<std::string> unmatched, fill_rule;
};

/// Checks the frames at `ts` exactly; a summary on stderr when any is not a
/// valid outline, an error (exit 5) with --strict, before anything is written.
template <class Morpher>
void check_rendered_frames(const Morpher& morpher, const std::vector<double>& ts, bool strict) {
  const Frames_check checked = check_frames(morpher, ts);
  const Frame_check* first = checked.first_invalid();
  if (!first) return;
  std::ostringstream message;
  message << checked.invalid_count() << " of " << ts.size() << " frames are not valid outlines; the first at t = "
          << first->t << ": " << first->check.reason;
  if (strict) throw Command_error(message.str() + " (--strict)", exit_invalid_frames);
  std::cerr << "fuzzymorph: warning: " << message.str() << " (--strict makes this an error)\n";
}

nlohmann::json fallback_names(const std::vector<Interpolation_method>& methods) {
  nlohmann::json names = nlohmann::json::array();
  for (const Interpolation_method m : methods) names.push_back(method_name(m));
  return names;
}

nlohmann::json explanation(const Polygon_morpher_2<Kernel>& morpher, const Morph_command_options& options) {
  const Control_triple& triple = morpher.control_triple();
  // A control triple only where T comes from one; a fitted T has none.
  nlohmann::json control = {{"rule", control_triple_rule_name(triple.rule)}};
  if (triple.rule != Control_triple_rule::none) {
    nlohmann::json control_pairs = nlohmann::json::array();
    for (int k = 0; k < 3; ++k)
      control_pairs.push_back({{"source", triple.pairs[k].source},
                               {"target", triple.pairs[k].target},
                               {"smooth_a", triple.smoothness[k]}});
    control["pairs"] = control_pairs;
    control["smooth_t"] = triple.product;
  }
  const auto& t = morpher.transformation();
  const Polar_decomposition& d = morpher.decomposition();
  const Vertex_correspondence& c = morpher.correspondence();
  nlohmann::json pairs = nlohmann::json::array();
  for (const Vertex_pair& p : c.pairs) pairs.push_back({p.source, p.target});
  nlohmann::json result = {
      {"similarity", c.similarity},
      {"source_vertices", c.source_vertices},
      {"target_vertices", c.target_vertices},
      {"pairs", pairs},
      {"control_triple", control},
      {"affine", {{"matrix", {{CGAL::to_double(t.cartesian(0, 0)), CGAL::to_double(t.cartesian(0, 1))},
                              {CGAL::to_double(t.cartesian(1, 0)), CGAL::to_double(t.cartesian(1, 1))}}},
                  {"translation", {CGAL::to_double(t.cartesian(0, 2)), CGAL::to_double(t.cartesian(1, 2))}}}},
      {"decomposition", {{"theta_degrees", d.theta},
                         {"stretch", {{d.stretch[0][0], d.stretch[0][1]}, {d.stretch[1][0], d.stretch[1][1]}}}}},
      {"pivot", {morpher.pivot()[0], morpher.pivot()[1]}},
      {"matrix_blend", options.blend},
      {"collapse", morpher.options().collapse == Collapse_rule::spread ? "spread" : "converge"},
      {"method", method_name(morpher.options().method)},
      {"correspondence", morpher.correspondence_method() == Correspondence_method::physical ? "physical" : "fuzzy"},
      {"positional", morpher.used_positional_correspondence()},
      {"transformation", transformation_name(morpher.options().transformation)},
      {"fallback", fallback_names(morpher.options().fallback)},
      {"intrinsic_closure",
       morpher.options().intrinsic_closure == Intrinsic_closure::lengths ? "lengths" : "lengths-and-angles"},
  };
  result["outline_turn"] = nullptr;
  if (const auto& turn = morpher.outline_turn())
    result["outline_turn"] = {{"turned", turn->turned},
                              {"turn_degrees", turn->turn_degrees},
                              {"unturned_mean_distance", turn->unturned_mean_distance},
                              {"turned_mean_distance", turn->turned_mean_distance}};
  if (const Compatible_triangulation* triangulation = morpher.triangulation()) {
    const Triangulation_quality quality = triangulation_quality(*triangulation);
    result["triangulation"] = {{"triangles", triangulation->triangles.size()},
                               {"steiner_points", triangulation->steiner_points()},
                               {"smallest_angle_degrees", quality.smallest_angle_degrees},
                               {"mean_smallest_angle_degrees", quality.mean_smallest_angle_degrees}};
  }
  return result;
}

nlohmann::json curve_explanation(const Curve_morpher_2<Kernel>& morpher, const Morph_command_options& options) {
  nlohmann::json result = explanation(morpher.key_morph(), options);
  result.erase("collapse");
  const auto keys = [](const std::vector<std::size_t>& indices, const std::vector<Plane_point>& points) {
    nlohmann::json out = nlohmann::json::array();
    for (std::size_t k : indices) out.push_back({points[k][0], points[k][1]});
    return out;
  };
  nlohmann::json pairs = nlohmann::json::array();
  for (const Vertex_pair& p : morpher.key_morph().correspondence().pairs) pairs.push_back({p.source, p.target});
  result["curved"] = true;
  result["key_points"] = {{"source", keys(morpher.source_keys(), morpher.source_points())},
                          {"target", keys(morpher.target_keys(), morpher.target_points())}};
  result["key_pairs"] = pairs;
  result["flattened_points"] = {{"source", morpher.source_points().size()},
                                {"target", morpher.target_points().size()}};
  result["tolerance"] = {{"source", morpher.source_tolerance()}, {"target", morpher.target_tolerance()}};
  result["point_pairs"] = morpher.point_pairs().size();
  result["pairing"] = options.pairing;
  result["pivot"] = {morpher.pivot()[0], morpher.pivot()[1]};
  return result;
}

/// An option that does not apply to the chosen output is an error, never
/// silently ignored.
void check_output_options(const Morph_command_options& options) {
  const auto refuse = [](const std::string& option, const std::string& why) {
    throw Command_error(option + " " + why + "; leave it out", exit_usage_error);
  };
  const std::string& format = options.format;
  if (options.explain) {
    const char* why = "shapes the frames, and --explain prints the explanation (JSON) instead of frames";
    if (options.format_given) refuse("--format", why);
    if (options.lines) refuse("--lines", why);
    if (options.paired_endpoints) refuse("--paired-endpoints", why);
    if (options.precision) refuse("--precision", why);
  }
  if (options.lines && format != "svg") refuse("--lines", "draws the correspondence in the svg filmstrip, and --format is " + format);
  if (options.precision && (format == "svg" || format == "svg-anim"))
    refuse("--precision", "sets the digits of wkt and geojson coordinates, and --format is " + format);
  if (options.precision && !(*options.precision >= 1 && *options.precision <= 17))
    throw Command_error("--precision: expected a number of significant digits from 1 to 17", exit_usage_error);
  const bool svg = format == "svg" || format == "svg-anim";
  if (options.size && !svg) refuse("--size", "sets the size of svg output, and --format is " + format);
  if (options.fill && !svg) refuse("--fill", "colours svg output, and --format is " + format);
  if (options.stroke && !svg) refuse("--stroke", "colours svg output, and --format is " + format);
  if (format != "svg-anim") {
    const std::string why = "times the svg-anim animation, and --format is " + format;
    if (options.duration) refuse("--duration", why);
    if (options.easing) refuse("--easing", why);
    if (options.once) refuse("--once", why);
  }
}

/// --fill and --stroke go into an SVG attribute: colours only (a name, #rgb,
/// rgb(...), ...), nothing that could close the attribute.
std::string colour_argument(const std::string& option, const std::string& value) {
  const bool plain = !value.empty() && value.size() <= 64 && std::all_of(value.begin(), value.end(), [](unsigned char c) {
    return std::isalnum(c) || c == '#' || c == '(' || c == ')' || c == ',' || c == '.' || c == '%' || c == ' ';
  });
  if (!plain)
    throw Command_error(option + ": expected a colour (a name such as teal, #rrggbb or rgb(r, g, b)), got '" +
                            internal::abbreviate_input(value) + "'",
                        exit_usage_error);
  return value;
}

Render_options render_options(const Morph_command_options& options, const std::optional<long>& srid) {
  Render_options render;
  render.lines = options.lines;
  render.paired = options.paired_endpoints;
  if (options.precision) render.text.significant_digits = *options.precision;
  render.text.srid = srid;
  if (options.size) {
    if (!(*options.size >= 16 && *options.size <= 10000))
      throw Command_error("--size: expected a size in pixels from 16 to 10000", exit_usage_error);
    render.svg.cell_size = *options.size;
  }
  if (options.duration) {
    if (!(*options.duration > 0 && *options.duration <= 3600))
      throw Command_error("--duration: expected a number of seconds above 0, at most 3600", exit_usage_error);
    render.svg.animation_seconds = *options.duration;
  }
  if (options.fill) render.svg.fill = colour_argument("--fill", *options.fill);
  if (options.stroke) render.svg.stroke = colour_argument("--stroke", *options.stroke);
  render.svg.loop = !options.once;
  if (options.easing) {
    const std::string& text = *options.easing;
    if (text.find(',') == std::string::npos) {
      try {
        render.svg.easing = Svg_easing::named(text);
      } catch (const Invalid_argument_error& e) {
        throw Command_error(std::string("--easing: ") + e.what(), exit_usage_error);
      }
    } else {
      double v[4];
      char extra = 0;
      if (std::sscanf(text.c_str(), "%lf,%lf,%lf,%lf%c", &v[0], &v[1], &v[2], &v[3], &extra) != 4 ||
          !std::all_of(std::begin(v), std::end(v), [](double x) { return x >= 0 && x <= 1; }))
        throw Command_error("--easing: expected a name or X1,Y1,X2,Y2 (a cubic Bezier as CSS's cubic-bezier, each "
                            "value in [0, 1] as SMIL requires), got '" + internal::abbreviate_input(text) + "'",
                            exit_usage_error);
      render.svg.easing = {v[0], v[1], v[2], v[3]};
    }
  }
  return render;
}

/// SRC or DST has holes or several parts: each matched ring morphs by the
/// polygon method the options choose; a polygon or curve on the other side
/// is a multipolygon of one part.
void run_morph_multipolygons(const Morph_command_options& options, const std::pair<Outline_input, Outline_input>& inputs,
                             const std::vector<double>& ts, const Render_options& render) {
  const auto refuse = [](const std::string& option, const std::string& why) {
    throw Command_error(option + " " + why + ", and SRC or DST has holes or several parts; leave it out",
                        exit_usage_error);
  };
  if (options.keys) refuse("--keys", "pairs key points of two curved outlines");
  if (options.pairing_given) refuse("--pairing", "pairs the points of two curved outlines");
  if (options.hint) refuse("--hint", "names a vertex pair of two polygons (--part-hint I:J pairs parts)");
  if (options.lines) refuse("--lines", "draws the correspondence of two polygons");
  if (options.paired_endpoints) refuse("--paired-endpoints", "writes the end frames of two polygons in pair form");
  Multipolygon_morph_request request;
  Flattening_options flattening;
  if (options.tolerance) flattening.tolerance = *options.tolerance;
  const auto multipolygon_of = [&](const Outline_input& input, const char* role) {
    return input.multipolygon ? *input.multipolygon : as_multipolygon(flattened_polygon(input, flattening, role));
  };
  run_reporting_files(
      [&] {
        request.source = multipolygon_of(inputs.first, "source");
        request.target = multipolygon_of(inputs.second, "target");
      },
      options.source_path, options.target_path);
  request.source_path = options.source_path;
  request.target_path = options.target_path;
  request.ring = options.settings(false, options.options());
  request.ring.convex_combination.concurrent = options.jobs > 1;
  for (const std::string& hint : options.part_hints) request.hints.push_back(parse_part_hint(hint));
  if (options.unmatched) request.unmatched = *options.unmatched;
  request.ts = ts;
  request.format = options.format;
  request.render = render;
  request.explain = options.explain;
  request.strict = options.strict;
  request.output = options.output;
  run_multipolygon_morph(request);
}

void run_morph(const Morph_command_options& options) {
  if (!options.explain && options.frames.has_value() == options.t.has_value())
    throw Command_error("morph: give exactly one of --frames N and --t T (or --explain)", exit_usage_error);
  check_output_options(options);
  Render_options render = render_options(options, std::nullopt);
  if (options.t && !(*options.t >= 0.0 && *options.t <= 1.0))
    throw Command_error("--t: expected a number in [0, 1]", exit_usage_error);

  if (options.fill_rule) {
    const auto is_svg = [&](const std::string& path) {
      try {
        const Outline_format f = !options.input_format.empty() ? outline_format_named(options.input_format)
                                 : path == "-"                 ? Outline_format::wkt
                                                               : outline_format_of(path);
        return f == Outline_format::svg || f == Outline_format::svg_path;
      } catch (const Error&) {
        return false;  // the reading below reports it
      }
    };
    if (!is_svg(options.source_path) && !is_svg(options.target_path))
      throw Command_error("--fill-rule decides the holes of SVG paths, and SRC and DST are not SVG; leave it out",
                          exit_usage_error);
  }
  std::optional<Fill_rule> fill_rule;
  if (options.fill_rule) fill_rule = *options.fill_rule == "evenodd" ? Fill_rule::evenodd : Fill_rule::nonzero;
  const auto inputs = options.read_outline_inputs(true, fill_rule);
  // An SRID read (EWKT) is written back (EWKT, GeoJSON crs); the inputs
  // agree on it or the read refused them.
  render.text.srid = inputs.first.srid ? inputs.first.srid : inputs.second.srid;
  const std::vector<double> ts = options.t ? std::vector<double>{*options.t}
                                 : options.frames ? frame_times(*options.frames)
                                                  : std::vector<double>{};
  if (inputs.first.multipolygon || inputs.second.multipolygon) {
    run_morph_multipolygons(options, inputs, ts, render);
    return;
  }
  if (!options.part_hints.empty() || options.unmatched)
    throw Command_error(std::string(options.unmatched ? "--unmatched" : "--part-hint") +
                            " applies to outlines with holes or several parts, and SRC and DST have one part each; "
                            "leave it out",
                        exit_usage_error);
  const bool has_curves = inputs.first.is_curved() || inputs.second.is_curved();
  // Curves take the polygon pipeline, flattened; the paper's curve method
  // (key polygons, local coordinates of the flattened points) where asked
  // for: with key points, its pairing, or --paper.
  const bool curved = options.keys.has_value() || (has_curves && (options.paper || options.pairing_given));
  // Curve options on two polygons would change nothing: say so.
  if (!has_curves && options.tolerance)
    throw Command_error("--tolerance sets how closely curves are flattened, and SRC and DST have no curves; leave it "
                        "out",
                        exit_usage_error);
  if (!curved && options.pairing_given)
    throw Command_error("--pairing pairs the points of curved outlines, and SRC and DST are polygons (without "
                        "--keys); leave it out",
                        exit_usage_error);
  if (options.tolerance && !(*options.tolerance > 0 && std::isfinite(*options.tolerance)))
    throw Command_error("--tolerance: expected a positive distance", exit_usage_error);
  // The library's defaults (the paper's for curves, as Curve_morph_options),
  // or the paper's; then what was given.
  Morph_options settings = options.settings(curved, options.options());
  // --jobs 1: one thread throughout, the morph's construction too.
  settings.convex_combination.concurrent = options.jobs > 1;
  // The flattened points are no numbering a caller knows.
  if (has_curves && settings.correspondence.hint)
    throw Command_error("--hint names vertices of polygons; for curved outlines give key pairs with --keys",
                        exit_usage_error);

  if (!curved) {
    std::optional<Polygon_morpher_2<Kernel>> morpher;
    run_reporting_files(
        [&] {
          Flattening_options flattening;
          if (options.tolerance) flattening.tolerance = *options.tolerance;
          morpher.emplace(flattened_polygon(inputs.first, flattening, "source"),
                          flattened_polygon(inputs.second, flattening, "target"), settings);
        },
        options.source_path, options.target_path);
    if (morpher->used_multiresolution_fallback())
      note_multiresolution_fallback(morpher->correspondence().source_vertices,
                                    morpher->correspondence().target_vertices);
    if (options.explain) {
      write_output(explanation(*morpher, options).dump(2) + "\n", options.output);
      return;
    }
    check_frame_budget(ts.size(), morpher->correspondence().pairs.size());
    Frame_cache frames(*morpher);
    frames.compute(ts, options.jobs, options.format == "svg-anim" || render.paired);
    check_rendered_frames(frames, ts, options.strict);
    write_output(render_frames(view_of(frames), options.format, ts, render), options.output);
    return;
  }
  if (settings.correspondence.hint)
    throw Command_error("--hint names vertices of polygons; for curved outlines give key pairs with --keys",
                        exit_usage_error);
  Curve_morph_options curve_settings;
  curve_settings.morph = settings;
  if (options.tolerance) curve_settings.flattening.tolerance = *options.tolerance;
  curve_settings.pairing = options.pairing == "nearest" ? Point_pairing::nearest : Point_pairing::ordered;
  const std::vector<Key_point_pair> keys = options.keys ? parse_key_pairs(*options.keys) : std::vector<Key_point_pair>{};
  std::optional<Curve_morpher_2<Kernel>> morpher;
  run_reporting_files(
      [&] {
        const Curved_outline_2 source = inputs.first.as_curve(), target = inputs.second.as_curve();
        if (keys.empty()) morpher.emplace(source, target, curve_settings);
        else morpher.emplace(source, target, keys, curve_settings);
      },
      options.source_path, options.target_path);
  if (options.explain) {
    write_output(curve_explanation(*morpher, options).dump(2) + "\n", options.output);
    return;
  }
  check_frame_budget(ts.size(), morpher->point_pairs().size());
  Frame_cache frames(*morpher);
  frames.compute(ts, options.jobs, options.format == "svg-anim" || render.paired);
  check_rendered_frames(frames, ts, options.strict);
  write_output(render_frames(view_of(frames), options.format, ts, render), options.output);
}

}  // namespace

Command_action add_morph_command(CLI::App& app) {
  auto options = std::make_shared<Morph_command_options>();
  CLI::App* command = app.add_subcommand(
      "morph",
      "Morph SRC into DST and print the frames, one WKT POLYGON (MULTIPOLYGON for several parts) per line,\n"
      "for t = k / (N - 1), k = 0..N-1 (or the one frame at --t). Frame 0 is SRC and the last DST,\n"
      "exactly; in between there is one vertex per corresponding pair. SVG inputs with curves are\n"
      "morphed through key points (see --keys); their frames are the outlines flattened within\n"
      "--tolerance. Outlines with holes or several parts morph ring by ring, parts matched to parts\n"
      "and holes to holes (see --part-hint, --unmatched).");
  options->Correspondence_arguments::add_to(*command);
  auto* frames = command->add_option("--frames", options->frames, "number of frames N")
                     ->check(whole_number_in(2, max_frames));
  auto* t = command->add_option("--t", options->t, "a single frame at T in [0, 1]");
  frames->excludes(t);
  options->Morph_method_arguments::add_to(*command);
  command->add_option("--format", options->format,
                      "wkt (a POLYGON per line), geojson (a FeatureCollection, property t), svg (a filmstrip),\n"
                      "svg-anim (an animated SVG, looping)")
      ->check(CLI::IsMember(frame_formats))
      ->capture_default_str();
  command->add_option("-o,--output", options->output, "write to this file instead of standard output");
  command->add_option("--jobs", options->jobs, "threads for the frames and for building the convex-combination morph\n"
                      "(default: the number of cores; 1: one thread throughout)")
      ->check(whole_number_in(1, 1024));
  command->add_flag("--lines", options->lines, "svg: also draw the correspondence as lines");
  command->add_flag("--paired-endpoints", options->paired_endpoints,
                    "every frame with one vertex per corresponding pair, the first and last too (the same\n"
                    "outlines, with the repeated or spread vertices the pairing needs): one vertex count for\n"
                    "animation pipelines (svg-anim always is)");
  command->add_option("--precision", options->precision,
                      "wkt, geojson: coordinates to N significant digits (default: the shortest form that reads\n"
                      "back as the same double)");
  command->add_option("--size", options->size, "svg, svg-anim: pixels per frame (default 240)");
  command->add_option("--fill", options->fill, "svg, svg-anim: the in-between's fill colour (default #9ecae1)");
  command->add_option("--stroke", options->stroke, "svg, svg-anim: the in-between's outline colour (default #08519c)");
  command->add_option("--duration", options->duration, "svg-anim: seconds from source to target (default 4)");
  command->add_flag("--once", options->once,
                    "svg-anim: play once and stay on the target (default: there and back, looping)");
  command->add_option("--easing", options->easing,
                      "svg-anim: linear (default), ease, ease-in, ease-out, ease-in-out, or X1,Y1,X2,Y2 as CSS's\n"
                      "cubic-bezier (SMIL keySplines; values in [0, 1])");
  command->add_option("--keys", options->keys,
                      "curves: corresponding key points 'A:B;A:B;...', each side a joint index K (the start of\n"
                      "segment K) or a point X,Y (the nearest boundary point); at least 3 pairs, in the same\n"
                      "order along both outlines (default: corners and points of greatest curvature, matched\n"
                      "by the fuzzy correspondence)");
  command->add_option("--tolerance", options->tolerance,
                      "curves: flattening tolerance, a distance in input units (default 0.001 x outline size)");
  command->add_option("--pairing", options->pairing,
                      "curves: ordered (nearest local coordinates, in boundary order, every point paired) or\n"
                      "nearest (each source point with its nearest target point, as in the paper)")
      ->check(CLI::IsMember({"ordered", "nearest"}))
      ->capture_default_str();
  command->add_flag("--strict", options->strict,
                    "fail (exit 5, nothing written) when an in-between is not a valid outline; without it a\n"
                    "warning on stderr says how many frames are not (every frame is checked exactly)");
  command->add_option("--part-hint", options->part_hints,
                      "outlines with holes or several parts: source part I becomes target part J (from 0, in the\n"
                      "order of the files; repeatable); the other parts are matched around it")
      ->take_all();
  command->add_option("--unmatched", options->unmatched,
                      "outlines with holes or several parts: a part or hole without a partner shrinks to (or\n"
                      "grows out of) a point deep inside itself (shrink, the default) or the point of its outline\n"
                      "nearest the nearest matched part (toward-nearest), travelling with that part's coast")
      ->check(CLI::IsMember({"shrink", "toward-nearest"}));
  command->add_option("--fill-rule", options->fill_rule,
                      "svg inputs of several subpaths: which are holes, nonzero (the SVG default) or evenodd\n"
                      "(default: the document's fill-rule)")
      ->check(CLI::IsMember({"nonzero", "evenodd"}));
  command->add_flag("--explain", options->explain,
                    "print the control triple, the transformation and its decomposition as JSON instead");
  command->footer(exit_codes_help);
  return [options, command] {
    options->pairing_given = command->count("--pairing") > 0;
    options->format_given = command->count("--format") > 0;
    run_morph(*options);
  };
}

}  // namespace fuzzymorph::cli
