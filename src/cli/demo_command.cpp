// fuzzymorph demo [--out DIR]: the paper's experiments on bundled real
// outlines, written as a gallery (DIR/index.html) with a filmstrip, an
// animation and the frames as WKT for each morph.
#include "arguments.h"
#include "commands.h"
#include "exit_codes.h"
#include "frames_output.h"
#include "multipolygon_morph.h"

#include <fuzzymorph/curve/Curve_morpher_2.h>
#include <fuzzymorph/interpolation/Polygon_morpher_2.h>
#include <fuzzymorph/io/read_svg_path_curve.h>
#include <fuzzymorph/io/read_svg_path_polygon.h>
#include <fuzzymorph/io/read_wkt_polygon.h>
#include <fuzzymorph/polygon/check_outline.h>
#include <fuzzymorph/version.h>

#include <CLI/CLI.hpp>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace fuzzymorph::cli {

// Defined in the generated demo_data.cpp.
const std::vector<std::pair<std::string_view, std::string_view>>& embedded_files();

namespace {

struct Demo_pair {
  const char* id;
  const char* title;
  const char* source;
  const char* target;
  const char* note;
  /// Curved outlines: the key pairs as `morph --keys` takes them, or none
  /// for automatic key points.
  const char* keys = nullptr;
};

// The paper's experiments (Zhang 1996, figures 6 to 10) on real outlines,
// plus a generalization morph of a coastline. The paper gives one pair for
// its animal and dancer figures; the default morph needs none (with the
// paper's pairs it had invalid frames: doc/quality.md), so they are noted,
// not used. Polygons get the default morph, curves the paper's settings.
const std::vector<Demo_pair>& demo_pairs() {
  static const std::vector<Demo_pair> pairs = {
      {"e-to-f", "E to F", "glyph_sans_E.wkt", "glyph_sans_F.wkt",
       "DejaVu Sans letters, fully automatic correspondence (the paper's figure 6)."},
      {"cow-to-deer", "Cow to deer", "icon_cow.wkt", "icon_deer.wkt",
       "The paper's figure 7, automatic (the paper gives one pair, the noses: --hint 153:99)."},
      {"chicken-to-rooster", "Chicken to rooster", "icon_chicken.wkt", "icon_rooster.wkt",
       "The paper's figure 9, automatic (the paper gives one pair, the beaks: --hint 225:217)."},
      {"high-kick-to-body-balance", "High kick to body balance", "icon_high_kick.wkt", "icon_body_balance.wkt",
       "Two human poses, the paper's figure 8, automatic (the paper gives one pair, the tops of the heads: "
       "--hint 142:178)."},
      {"circle-to-hexagon", "Circle to hexagon", "prim_circle64.svgpath", "prim_hexagon.wkt",
       "A circle (four cubic Bezier arcs) into a hexagon through three key pairs given by hand, as in the "
       "paper's figure 10.",
       "100,0:0; -50,86.6:2; -50,-86.6:4"},
      {"c-to-g", "C to G, with curves", "glyph_sans_C.svgpath", "glyph_sans_G.svgpath",
       "DejaVu Sans letters with their quadratic curves; key points (corners, points of greatest curvature) "
       "and their correspondence chosen automatically."},
      {"italy-110m-to-10m", "Italy, 1:110m to 1:10m", "country_italy_110m.wkt", "country_italy_10m.wkt",
       "A generalization morph: 65 to 1934 vertices, automatic."},
  };
  return pairs;
}

std::string_view embedded(std::string_view name) {
  for (const auto& [file, content] : embedded_files())
    if (file == name) return content;
  throw Command_error("demo: no bundled file '" + std::string(name) + "'", exit_internal_error);
}

/// A bundled outline: WKT, or SVG path data (curved unless all lines).
Outline_input read_embedded(std::string_view name) {
  const std::string_view text = embedded(name);
  Outline_input input;
  if (name.size() > 8 && name.substr(name.size() - 8) == ".svgpath") {
    const Svg_curve read = read_svg_path_curve(text);
    if (!read.outline.is_polygonal()) {
      input.curve = read.outline;
      return input;
    }
    input.polygon = read_svg_path_polygon<Kernel>(text);
    return input;
  }
  input.polygon = read_wkt_polygon<Kernel>(text);
  return input;
}


void run_demo(const std::string& out_dir) {
  namespace fs = std::filesystem;
  std::error_code error;
  fs::create_directories(out_dir, error);
  if (error) throw Command_error("cannot create '" + out_dir + "': " + error.message(), exit_output_error);

  std::string sections;
  std::string summary;
  for (const Demo_pair& pair : demo_pairs()) {
    const auto started = std::chrono::steady_clock::now();
    const Outline_input source = read_embedded(pair.source), target = read_embedded(pair.target);
    const Morph_options options;
    std::optional<Polygon_morpher_2<Kernel>> polygon_morpher;
    std::optional<Curve_morpher_2<Kernel>> curve_morpher;
    const bool curved = source.is_curved() || target.is_curved();
    if (curved) {
      Curve_morph_options curve_options;  // the paper's settings on the key polygons
      if (pair.keys) curve_morpher.emplace(source.as_curve(), target.as_curve(), parse_key_pairs(pair.keys), curve_options);
      else curve_morpher.emplace(source.as_curve(), target.as_curve(), curve_options);
    } else {
      polygon_morpher.emplace(source.polygon, target.polygon, options);
    }
    // Each frame computed once for the three renderings and the check.
    std::optional<Frame_cache<Polygon_morpher_2<Kernel>>> polygon_frames;
    std::optional<Frame_cache<Curve_morpher_2<Kernel>>> curve_frames;
    if (curved) curve_frames.emplace(*curve_morpher);
    else polygon_frames.emplace(*polygon_morpher);
    const Morph_view view = curved ? view_of(*curve_frames) : view_of(*polygon_frames);
    const Polygon_morpher_2<Kernel>& morpher = curved ? curve_morpher->key_morph() : *polygon_morpher;
    const std::vector<double> strip_times = frame_times(9);
    Render_options strip;
    strip.lines = !curved;
    const std::string filmstrip = render_frames(view, "svg", strip_times, strip);
    const std::string animation = render_frames(view, "svg-anim", frame_times(41));
    const std::string wkt = render_frames(view, "wkt", frame_times(11));
    std::size_t simple = 0;
    for (double t : frame_times(11))
      if (check_outline(view.polygon_at(t)).is_valid()) ++simple;
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();

    const fs::path dir = fs::path(out_dir) / pair.id;
    fs::create_directories(dir, error);
    if (error) throw Command_error("cannot create '" + dir.string() + "': " + error.message(), exit_output_error);
    write_output(filmstrip, (dir / "filmstrip.svg").string());
    write_output(animation, (dir / "animation.svg").string());
    write_output(wkt, (dir / "frames.wkt").string());

    char facts[512];
    char sizes[160];
    if (curved)
      std::snprintf(sizes, sizeof sizes, "%zu to %zu key points (%s), %zu to %zu points flattened",
                    curve_morpher->source_keys().size(), curve_morpher->target_keys().size(),
                    pair.keys ? "given" : "automatic", curve_morpher->source_points().size(),
                    curve_morpher->target_points().size());
    else
      std::snprintf(sizes, sizeof sizes, "%zu to %zu vertices", morpher.correspondence().source_vertices,
                    morpher.correspondence().target_vertices);
    char transformation[96];
    if (morpher.control_triple().rule == Control_triple_rule::none)
      std::snprintf(transformation, sizeof transformation, "T fitted to all pairs");
    else
      std::snprintf(transformation, sizeof transformation, "control triple smooth_t %.3f",
                    morpher.control_triple().product);
    std::snprintf(facts, sizeof facts,
                  "%s; %s correspondence, sim_p %.4f; %s; rotation %.1f degrees; %zu of 11 frames valid; %.2f s",
                  sizes, morpher.correspondence_method() == Correspondence_method::physical ? "physical" : "fuzzy",
                  morpher.correspondence().similarity, transformation, morpher.decomposition().theta, simple,
                  seconds);
    const std::string keys_text = pair.keys ? std::string(" (--keys '") + pair.keys + "')" : std::string();
    sections += "<section id=\"" + std::string(pair.id) + "\">\n<h2>" + html_escape(pair.title) + "</h2>\n<p>" +
                html_escape(pair.note) + html_escape(keys_text) + "<br><small>" + facts + "</small></p>\n" +
                "<div class=\"filmstrip\">\n" + filmstrip + "</div>\n<div class=\"animation\">\n" + animation +
                "</div>\n<p><a href=\"" + pair.id + "/frames.wkt\">frames as WKT</a> &middot; <a href=\"" + pair.id +
                "/filmstrip.svg\">filmstrip.svg</a> &middot; <a href=\"" + pair.id + "/animation.svg\">animation.svg</a></p>\n" +
                "</section>\n";
    summary += std::string("  ") + pair.id + ": " + facts + "\n";
  }
  // Outlines with holes and several parts (doc/multipolygons.md).
  struct Multi_pair {
    const char *id, *title, *source, *target, *note;
  };
  const Multi_pair multi_pairs[] = {
      {"p-to-r", "P to R, with their counters", "glyph_sans_P.wkt", "glyph_sans_R.wkt",
       "DejaVu Sans letters with holes: the counters are matched to each other and stay inside the letters."},
      {"denmark-110m-to-50m", "Denmark, 1:110m to 1:50m", "country_denmark_110m.wkt", "country_denmark_50m.wkt",
       "A country of islands at two scales: Jutland and Zealand keep their partners, the islands only 1:50m has "
       "grow out of the sea where they will be."}};
  std::size_t morphs = demo_pairs().size();
  for (const Multi_pair& pair : multi_pairs) {
    const auto started = std::chrono::steady_clock::now();
    const Multipolygon_demo demo = multipolygon_demo(embedded(pair.source), embedded(pair.target));
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    const fs::path dir = fs::path(out_dir) / pair.id;
    fs::create_directories(dir, error);
    if (error) throw Command_error("cannot create '" + dir.string() + "': " + error.message(), exit_output_error);
    write_output(demo.filmstrip, (dir / "filmstrip.svg").string());
    write_output(demo.animation, (dir / "animation.svg").string());
    write_output(demo.wkt, (dir / "frames.wkt").string());
    char time[32];
    std::snprintf(time, sizeof time, "; %.2f s", seconds);
    const std::string facts = demo.facts + time;
    sections += "<section id=\"" + std::string(pair.id) + "\">\n<h2>" + html_escape(pair.title) + "</h2>\n<p>" +
                html_escape(pair.note) + "<br><small>" + html_escape(facts) + "</small></p>\n" +
                "<div class=\"filmstrip\">\n" + demo.filmstrip + "</div>\n<div class=\"animation\">\n" +
                demo.animation + "</div>\n<p><a href=\"" + pair.id + "/frames.wkt\">frames as WKT</a> &middot; <a href=\"" +
                pair.id + "/filmstrip.svg\">filmstrip.svg</a> &middot; <a href=\"" + pair.id +
                "/animation.svg\">animation.svg</a></p>\n</section>\n";
    summary += std::string("  ") + pair.id + ": " + facts + "\n";
    ++morphs;
  }
  write_output(std::string(embedded("SOURCES.md")), (fs::path(out_dir) / "SOURCES.md").string());
  const std::string page =
      "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>fuzzymorph demo</title>\n"
      "<style>body{font-family:sans-serif;max-width:1400px;margin:2em auto;padding:0 1em}"
      ".filmstrip{overflow-x:auto}.animation svg{border:1px solid #ddd}section{margin-bottom:3em}</style>\n"
      "</head>\n<body>\n<h1>fuzzymorph " FUZZYMORPH_VERSION " demo</h1>\n"
      "<p>The paper's experiments (Zhang 1996) on real outlines, morphed by fuzzymorph's default method (each row "
      "says which correspondence it took): the correspondence (first cell, source in orange, target in green), "
      "the frames from t = 0 to 1, and a looping animation.</p>\n" +
      sections +
      "<footer><p>Outlines: DejaVu fonts, game-icons.net (CC BY 3.0: Delapouite, Caro Asercion), Natural Earth. "
      "See <a href=\"SOURCES.md\">SOURCES.md</a>.</p></footer>\n</body>\n</html>\n";
  const std::string index = (fs::path(out_dir) / "index.html").string();
  write_output(page, index);
  std::cout << "fuzzymorph demo: wrote " << index << " (" << morphs << " morphs)\n" << summary << std::flush;
}

}  // namespace

Command_action add_demo_command(CLI::App& app) {
  auto out_dir = std::make_shared<std::string>("fuzzymorph-demo");
  CLI::App* command = app.add_subcommand(
      "demo", "Morph the bundled outlines (the paper's experiments) and write a gallery, DIR/index.html,\n"
              "with a filmstrip, an animation and the frames as WKT for each morph.");
  command->add_option("--out", *out_dir, "the folder to write")->capture_default_str();
  command->footer(exit_codes_help);
  return [out_dir] { run_demo(*out_dir); };
}

}  // namespace fuzzymorph::cli
