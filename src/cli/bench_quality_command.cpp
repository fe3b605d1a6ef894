// fuzzymorph bench-quality [PAIRS.tsv] [--frames N] [--all] [--only ID]
//   [--peer FRAMES.json] [--out DIR]: every method on every pair, judged by
// the same measures (morph_quality.h) and exact validity (check_frames.h).
// Prints a markdown report; --out also writes it with a CSV and an HTML page
// of the methods' filmstrips side by side. The CSV's columns only ever grow
// at the end (detour came last), so scripts that read them by position keep
// working.
#include "arguments.h"
#include "atomic_file.h"
#include "commands.h"
#include "exit_codes.h"
#include "frames_output.h"
#include "multipolygon_morph.h"
#include "pairs_file.h"

#include <fuzzymorph/interpolation/Polygon_morpher_2.h>
#include <fuzzymorph/interpolation/check_frames.h>
#include <fuzzymorph/io/write_frames.h>
#include <fuzzymorph/polygon/check_outline.h>
#include <fuzzymorph/quality/morph_quality.h>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <limits>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

namespace fuzzymorph::cli {
namespace {

using Points = std::vector<std::array<double, 2>>;

struct Bench_options {
  std::string pairs_path = "../shared/shapes/pairs.tsv";
  std::size_t frames = 11;
  bool all = false;
  std::vector<std::string> only;
  std::vector<std::string> methods;
  std::vector<std::string> peers;
  std::string out_dir;
};

/// A method of the library: a correspondence and an interpolation.
struct Method {
  std::string name;
  Morph_options options;
};

/// The default, the paper, the baselines (linear and intrinsic in-betweens on
/// either correspondence), and the default with one of its choices undone.
std::vector<Method> library_methods() {
  using C = Correspondence_method;
  using I = Interpolation_method;
  const auto paper_with = [](C c, I i) {
    Morph_options o = Morph_options::paper();
    o.correspondence_method = c;
    o.method = i;
    return o;
  };
  const auto default_with = [](auto change) {
    Morph_options o;
    change(o);
    return o;
  };
  return {{"default", Morph_options{}},
          {"paper (fuzzy/fuzzy)", Morph_options::paper()},
          {"fuzzy/linear", paper_with(C::fuzzy, I::linear)},
          {"fuzzy/intrinsic", paper_with(C::fuzzy, I::intrinsic)},
          {"physical/fuzzy", paper_with(C::physical, I::fuzzy)},
          {"physical/linear", paper_with(C::physical, I::linear)},
          {"physical/intrinsic", paper_with(C::physical, I::intrinsic)},
          {"default, no fallback", default_with([](Morph_options& o) { o.fallback.clear(); })},
          {"default, fuzzy correspondence",
           default_with([](Morph_options& o) { o.correspondence_method = C::fuzzy; })},
          {"default, control triple",
           default_with([](Morph_options& o) { o.transformation = Transformation_rule::control_triple; })},
          {"default, similarity fit",
           default_with([](Morph_options& o) { o.transformation = Transformation_rule::least_squares_similarity; })},
          {"default, intrinsic area as published", default_with([](Morph_options& o) { o.blend_intrinsic_area = false; })},
          {"default, converging collapse", default_with([](Morph_options& o) { o.collapse = Collapse_rule::converge; })},
          {"default, intrinsic closed by lengths",
           default_with([](Morph_options& o) { o.intrinsic_closure = Intrinsic_closure::lengths; })},
          {"default, fallback chain", default_with([](Morph_options& o) {
             o.fallback = Morph_options::fallback_chain();
             o.triangulation = Compatible_triangulation_options{};
           })},
          {"default, unrefined triangulation",
           default_with([](Morph_options& o) { o.triangulation = Compatible_triangulation_options{}; })},
          {"default, mended ring not pulled back",
           default_with([](Morph_options& o) { o.pull_mended_ring = false; })},
          {"default, shape only", default_with([](Morph_options& o) { o.position = Position_rule::never; })},
          {"physical/rigid, shape only", default_with([](Morph_options& o) {
             o.correspondence_method = C::physical;
             o.position = Position_rule::never;
             o.method = I::rigid;
             o.fallback.clear();
           })},
          {"physical/rigid + convex combination", default_with([](Morph_options& o) {
             o.correspondence_method = C::physical;
             o.method = I::rigid;
             o.fallback = {I::convex_combination};
           })},
          {"physical/fuzzy + convex combination", default_with([](Morph_options& o) {
             o.correspondence_method = C::physical;
             o.fallback = {I::convex_combination};
           })},
          {"physical/linear, positional", default_with([](Morph_options& o) {
             o.correspondence_method = C::physical;
             o.method = I::linear;
             o.fallback.clear();
           })},
          {"physical/linear + convex combination, positional always", default_with([](Morph_options& o) {
             o.correspondence_method = C::physical;
             o.position = Position_rule::always;
             o.method = I::linear;
             o.fallback = {I::convex_combination};
           })},
          {"physical/rigid", default_with([](Morph_options& o) {
             o.correspondence_method = C::physical;
             o.method = I::rigid;
             o.fallback.clear();
           })}};
}

struct Result {
  std::string pair, method;
  std::optional<std::string> error;
  std::size_t invalid = 0, frames = 0, points = 0;
  Morph_quality quality;
  double seconds = 0;
  std::vector<Points> strip;  // frames for the HTML page
  std::vector<bool> strip_valid;
};

/// The measures of `frames`. The ones that compare corresponding points need
/// one point count in every frame; a peer that resamples its frames has not,
/// and gets only the detour (the others NaN, left out of the medians).
Morph_quality measure(const std::vector<Points>& frames, const std::vector<double>& ts) {
  const bool paired = std::all_of(frames.begin(), frames.end(),
                                  [&](const Points& f) { return f.size() == frames.front().size(); });
  if (paired) return morph_quality(frames, ts);
  constexpr double nan = std::numeric_limits<double>::quiet_NaN();
  Morph_quality q{nan, nan, nan, nan, nan, nan, nan};
  q.detour = morph_detour(frames);
  return q;
}

Result judge(const std::string& pair, const std::string& method, const std::vector<Points>& frames,
             const std::vector<CGAL::Polygon_2<Kernel>>& polygons, const std::vector<double>& ts, double seconds) {
  Result r;
  r.pair = pair;
  r.method = method;
  r.frames = ts.size();
  r.points = frames.front().size();
  r.seconds = seconds;
  for (const auto& polygon : polygons) {
    const bool valid = check_outline(polygon).is_valid();
    r.invalid += valid ? 0 : 1;
    r.strip_valid.push_back(valid);
  }
  r.quality = measure(frames, ts);
  for (const auto& polygon : polygons) r.strip.push_back(frame_points(polygon));
  return r;
}

Result run_method(const Pairs_file_entry& pair, const CGAL::Polygon_2<Kernel>& source,
                  const CGAL::Polygon_2<Kernel>& target, const Method& method, const std::vector<double>& ts) {
  try {
    Morph_options options = method.options;
    if (!pair.hint.empty()) options.correspondence.hint = parse_vertex_pair(pair.hint, "hint");
    const auto started = std::chrono::steady_clock::now();
    const Polygon_morpher_2<Kernel> morpher(source, target, options);
    std::vector<Points> frames;
    for (double t : ts) frames.push_back(morpher.vertices_at(t));
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    std::vector<CGAL::Polygon_2<Kernel>> polygons;
    for (double t : ts) polygons.push_back(morpher.polygon_at(t));
    return judge(pair.id, method.name, frames, polygons, ts, seconds);
  } catch (const std::exception& e) {
    Result r;
    r.pair = pair.id;
    r.method = method.name;
    r.error = e.what();
    return r;
  }
}

/// Frames of a peer (test/benchmark/quality/flubber_frames.sh writes them).
struct Peer {
  std::string name;
  nlohmann::json pairs;  // pair_id -> entry
};

Peer read_peer(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw Command_error(path + ": cannot open for reading", exit_input_error);
  nlohmann::json document;
  try {
    document = nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    throw Command_error(path + ": not JSON: " + e.what(), exit_input_error);
  }
  if (!document.is_object() || !document.contains("peer") || !document["peer"].is_string() ||
      !document.contains("pairs") || !document["pairs"].is_array())
    throw Command_error(path + ": expected {\"peer\": NAME, \"pairs\": [...]} (see flubber_frames.sh)",
                        exit_input_error);
  Peer peer{document["peer"].get<std::string>(), nlohmann::json::object()};
  for (const auto& entry : document["pairs"])
    if (entry.is_object() && entry.contains("pair_id") && entry["pair_id"].is_string())
      peer.pairs[entry["pair_id"].get<std::string>()] = entry;
  return peer;
}

Result run_peer(const Peer& peer, const std::string& pair) {
  Result r;
  r.pair = pair;
  r.method = peer.name;
  if (!peer.pairs.contains(pair)) {
    r.error = "no frames for this pair";
    return r;
  }
  const nlohmann::json& entry = peer.pairs[pair];
  if (entry.contains("error")) {
    r.error = entry["error"].is_string() ? entry["error"].get<std::string>() : "failed";
    return r;
  }
  try {
    std::vector<Points> frames;
    for (const auto& frame : entry.at("frames")) {
      Points points;
      for (const auto& p : frame) points.push_back({p.at(0).get<double>(), p.at(1).get<double>()});
      frames.push_back(std::move(points));
    }
    if (frames.size() < 2) throw Invalid_argument_error("fewer than 2 frames");
    std::vector<double> ts;
    for (std::size_t k = 0; k < frames.size(); ++k)
      ts.push_back(k + 1 == frames.size() ? 1.0 : static_cast<double>(k) / static_cast<double>(frames.size() - 1));
    std::vector<CGAL::Polygon_2<Kernel>> polygons;
    for (const Points& f : frames) {
      CGAL::Polygon_2<Kernel> polygon;
      for (const auto& p : f) polygon.push_back(Kernel::Point_2(p[0], p[1]));
      polygons.push_back(std::move(polygon));
    }
    return judge(pair, peer.name, frames, polygons, ts, entry.value("seconds", 0.0));
  } catch (const std::exception& e) {
    r.error = std::string("unreadable frames: ") + e.what();
    return r;
  }
}

std::string number(double value, int digits = 4) {
  if (!std::isfinite(value)) return "nan";
  std::ostringstream out;
  out << std::setprecision(digits) << value;
  return out.str();
}

/// The median of the numbers among `values` (a NaN is a measure that does
/// not apply).
double median(std::vector<double> values) {
  values.erase(std::remove_if(values.begin(), values.end(), [](double v) { return std::isnan(v); }), values.end());
  if (values.empty()) return std::numeric_limits<double>::quiet_NaN();
  std::sort(values.begin(), values.end());
  const std::size_t n = values.size();
  return n % 2 ? values[n / 2] : (values[n / 2 - 1] + values[n / 2]) / 2;
}

std::string markdown_report(const std::vector<std::string>& methods, const std::vector<Result>& results,
                            std::size_t pair_count, std::size_t frames) {
  std::ostringstream out;
  out << "### Summary over " << pair_count << " pairs, " << frames << " frames each\n\n"
      << "| method | pairs run | pairs with every frame valid | invalid frames | median area deviation | "
         "median least area ratio | median edge-length distortion | median angle distortion (deg) | "
         "median path roughness | median turn (deg) | median detour | total time (s) |\n"
      << "|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const std::string& method : methods) {
    std::size_t run = 0, clean = 0, invalid = 0;
    double seconds = 0;
    std::vector<double> area, ratio, edge, angle, rough, turn, detour;
    for (const Result& r : results) {
      if (r.method != method || r.error) continue;
      ++run;
      clean += r.invalid == 0 ? 1 : 0;
      invalid += r.invalid;
      seconds += r.seconds;
      area.push_back(r.quality.area_deviation);
      ratio.push_back(r.quality.least_area_ratio);
      edge.push_back(r.quality.edge_length_distortion);
      angle.push_back(r.quality.angle_distortion_degrees);
      rough.push_back(r.quality.path_roughness);
      turn.push_back(r.quality.turn_degrees);
      detour.push_back(r.quality.detour);
    }
    out << "| " << method << " | " << run << " | " << clean << " | " << invalid << " | " << number(median(area))
        << " | " << number(median(ratio)) << " | " << number(median(edge)) << " | " << number(median(angle), 3)
        << " | " << number(median(rough)) << " | " << number(median(turn), 3) << " | " << number(median(detour))
        << " | " << number(seconds, 3) << " |\n";
  }
  out << "\n### Per pair\n\n"
      << "| pair | method | invalid frames | area deviation | least area ratio | edge-length distortion | "
         "angle distortion (deg) | path roughness | turn (deg) | detour | time (ms) |\n"
      << "|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const Result& r : results) {
    out << "| " << r.pair << " | " << r.method << " | ";
    if (r.error) {
      std::string reason = *r.error;
      std::replace(reason.begin(), reason.end(), '|', '/');
      out << "failed: " << reason << " | | | | | | | | |\n";
      continue;
    }
    out << r.invalid << " of " << r.frames << " | " << number(r.quality.area_deviation) << " | "
        << number(r.quality.least_area_ratio) << " | " << number(r.quality.edge_length_distortion) << " | "
        << number(r.quality.angle_distortion_degrees, 3) << " | " << number(r.quality.path_roughness) << " | "
        << number(r.quality.turn_degrees, 3) << " | " << number(r.quality.detour) << " | "
        << number(r.seconds * 1e3, 3) << " |\n";
  }
  return out.str();
}

std::string csv_quote(const std::string& text) {
  std::string out = "\"";
  for (char c : text) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

std::string csv_report(const std::vector<Result>& results) {
  std::ostringstream out;
  out << "pair_id,method,status,frames,points,invalid_frames,area_deviation,least_area_ratio,"
         "edge_length_distortion,angle_distortion_degrees,path_roughness,turn_degrees,seconds,error,detour\n";
  out << std::setprecision(9);
  for (const Result& r : results) {
    out << csv_quote(r.pair) << ',' << csv_quote(r.method) << ',';
    if (r.error) {
      out << "failed,,,,,,,,,,," << csv_quote(*r.error) << ",\n";
      continue;
    }
    out << "ok," << r.frames << ',' << r.points << ',' << r.invalid << ',' << r.quality.area_deviation << ','
        << r.quality.least_area_ratio << ',' << r.quality.edge_length_distortion << ','
        << r.quality.angle_distortion_degrees << ',' << r.quality.path_roughness << ','
        << r.quality.turn_degrees << ',' << r.seconds << ",," << r.quality.detour << '\n';
  }
  return out.str();
}

/// One pair: a row of small SVG frames per method, all on one scale; invalid
/// frames in red. The scale is that of the two outlines (the first and last
/// frames), with room around them: a frame that blows up is cut at its cell's
/// edge instead of shrinking every other frame of the pair to a dot.
std::string html_pair(const std::string& pair, const std::vector<const Result*>& rows) {
  double x0 = std::numeric_limits<double>::infinity(), y0 = x0, x1 = -x0, y1 = -x0;
  for (const Result* r : rows) {
    if (r->strip.empty()) continue;
    for (const Points* f : {&r->strip.front(), &r->strip.back()})
      for (const auto& p : *f)
        x0 = std::min(x0, p[0]), x1 = std::max(x1, p[0]), y0 = std::min(y0, p[1]), y1 = std::max(y1, p[1]);
  }
  const double cell = 96, margin = 4, room = 0.2;  // room: a fifth of the outlines' extent on each side
  const double extent = std::isfinite(x0) ? std::max({x1 - x0, y1 - y0, 1e-300}) : 1.0;
  const double scale = (cell - 2 * margin) / ((1 + 2 * room) * extent);
  if (std::isfinite(x0)) {  // the outlines centred in the cell
    x0 -= ((1 + 2 * room) * extent - (x1 - x0)) / 2;
    y0 -= ((1 + 2 * room) * extent - (y1 - y0)) / 2;
  }
  std::ostringstream out;
  out << std::fixed << std::setprecision(1);
  out << "<section><h2>" << html_escape(pair) << "</h2>\n<table>\n";
  for (const Result* r : rows) {
    out << "<tr><th>" << html_escape(r->method) << "</th>";
    if (r->error) {
      out << "<td class=\"failed\">failed: " << html_escape(*r->error) << "</td></tr>\n";
      continue;
    }
    for (std::size_t k = 0; k < r->strip.size(); ++k) {
      out << "<td><svg width=\"" << cell << "\" height=\"" << cell << "\" overflow=\"hidden\"><polygon class=\""
          << (r->strip_valid[k] ? "valid" : "invalid") << "\" points=\"";
      for (const auto& p : r->strip[k])
        out << margin + (p[0] - x0) * scale << ',' << cell - margin - (p[1] - y0) * scale << ' ';
      out << "\"/></svg></td>";
    }
    out << "<td class=\"numbers\">" << r->invalid << " invalid; area dev " << number(r->quality.area_deviation, 3)
        << "; edge dist " << number(r->quality.edge_length_distortion, 3) << "; detour " << number(r->quality.detour, 3)
        << "</td></tr>\n";
  }
  out << "</table></section>\n";
  return out.str();
}

std::string html_report(const std::vector<std::string>& pairs, const std::vector<Result>& results,
                        const std::string& summary) {
  std::string out =
      "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>fuzzymorph quality benchmark</title>\n"
      "<style>body{font-family:sans-serif} td{padding:0} th{text-align:left;padding-right:8px;font-weight:normal}"
      " polygon.valid{fill:#cde;stroke:#246;stroke-width:0.7} polygon.invalid{fill:#fcc;stroke:#c00;stroke-width:1}"
      " .numbers{font-size:12px;padding-left:8px} .failed{color:#c00} pre{font-size:12px}</style></head><body>\n"
      "<h1>fuzzymorph quality benchmark</h1>\n<p>Frames in red are not valid outlines (decided exactly). Each pair is drawn on the scale of its two outlines; a frame that outgrows them is cut at its cell's edge.</p>\n<pre>" +
      html_escape(summary) + "</pre>\n";
  for (const std::string& pair : pairs) {
    std::vector<const Result*> rows;
    for (const Result& r : results)
      if (r.pair == pair) rows.push_back(&r);
    out += html_pair(pair, rows);
  }
  return out + "</body></html>\n";
}

void write_file(const std::filesystem::path& path, const std::string& text) {
  write_file_atomically(path.string(), text);
}

void run_bench_quality(const Bench_options& options) {
  std::vector<Peer> peers;
  for (const std::string& path : options.peers) peers.push_back(read_peer(path));
  std::vector<Pairs_file_entry> entries = read_pairs_file(options.pairs_path);
  for (const std::string& id : options.only)
    if (std::none_of(entries.begin(), entries.end(), [&](const Pairs_file_entry& e) { return e.id == id; }))
      throw Command_error("--only: no pair '" + id + "' in " + options.pairs_path, exit_usage_error);

  const std::vector<double> ts = frame_times(options.frames);
  std::vector<Method> methods = library_methods();
  if (!options.methods.empty()) {
    for (const std::string& name : options.methods)
      if (std::none_of(methods.begin(), methods.end(), [&](const Method& m) { return m.name == name; }))
        throw Command_error("--method: no method '" + name + "' (the rows of the report are the names)",
                            exit_usage_error);
    methods.erase(std::remove_if(methods.begin(), methods.end(),
                                 [&](const Method& m) {
                                   return std::find(options.methods.begin(), options.methods.end(), m.name) ==
                                          options.methods.end();
                                 }),
                  methods.end());
  }
  std::vector<std::string> method_names;
  for (const Method& m : methods) method_names.push_back(m.name);
  for (const Peer& p : peers) method_names.push_back(p.name);

  std::vector<Result> results;
  std::vector<std::string> pairs_run;
  std::vector<Multipolygon_bench_pair> multipolygon_pairs;
  std::size_t skipped = 0;
  for (const Pairs_file_entry& entry : entries) {
    if (!options.only.empty() && std::find(options.only.begin(), options.only.end(), entry.id) == options.only.end())
      continue;
    if (!options.all && options.only.empty() && entry.note.rfind("LARGE", 0) == 0) {
      ++skipped;
      continue;
    }
    // Outlines with holes or several parts have their own section.
    Outline_input source_input = read_outline_or_multipolygon_input(entry.source, "", Feature_choice{}, std::nullopt);
    Outline_input target_input = read_outline_or_multipolygon_input(entry.target, "", Feature_choice{}, std::nullopt);
    if (source_input.multipolygon || target_input.multipolygon) {
      const auto multipolygon_of = [](const Outline_input& input, const std::string& path) {
        if (input.is_curved())
          throw Command_error(path + ": curves beside outlines of several parts are not benchmarked", exit_input_error);
        return input.multipolygon ? *input.multipolygon : as_multipolygon(input.polygon);
      };
      multipolygon_pairs.push_back({entry.id, multipolygon_of(source_input, entry.source),
                                    multipolygon_of(target_input, entry.target)});
      continue;
    }
    const CGAL::Polygon_2<Kernel> source = read_outline(entry.source), target = read_outline(entry.target);
    pairs_run.push_back(entry.id);
    for (const Method& method : methods) results.push_back(run_method(entry, source, target, method, ts));
    for (const Peer& peer : peers) results.push_back(run_peer(peer, entry.id));
  }
  if (pairs_run.empty() && multipolygon_pairs.empty())
    throw Command_error(options.pairs_path + ": no pairs to run", exit_input_error);

  std::string report = pairs_run.empty() ? "" : markdown_report(method_names, results, pairs_run.size(), options.frames);
  std::string multipolygon_csv;
  if (!multipolygon_pairs.empty())
    report += (report.empty() ? "" : "\n") + multipolygon_bench_report(multipolygon_pairs, ts, multipolygon_csv);
  if (skipped > 0)
    report += "\n(" + std::to_string(skipped) + " large pairs skipped; --all runs them)\n";
  std::cout << report << std::flush;
  if (!std::cout) throw Command_error("cannot write to standard output", exit_output_error);
  if (options.out_dir.empty()) return;
  std::error_code error;
  std::filesystem::create_directories(options.out_dir, error);
  if (error) throw Command_error("cannot create '" + options.out_dir + "': " + error.message(), exit_output_error);
  const std::filesystem::path dir(options.out_dir);
  write_file(dir / "quality.md", report);
  if (!pairs_run.empty()) {
    write_file(dir / "quality.csv", csv_report(results));
    write_file(dir / "quality.html", html_report(pairs_run, results, report.substr(0, report.find("### Per pair"))));
  }
  if (!multipolygon_pairs.empty()) write_file(dir / "multipolygon_quality.csv", multipolygon_csv);
}

}  // namespace

Command_action add_bench_quality_command(CLI::App& app) {
  auto options = std::make_shared<Bench_options>();
  CLI::App* command = app.add_subcommand(
      "bench-quality",
      "Run every method (fuzzy, physical correspondence; fuzzy, linear, intrinsic in-betweens) on every\n"
      "pair of PAIRS.tsv and report, per pair and method: invalid frames (decided exactly), area\n"
      "deviation from the blend of the end areas, least area ratio, edge-length and turning-angle\n"
      "distortion against their blends, path roughness, turn, detour (how far the frames stray from the\n"
      "two outlines, by Hausdorff distance) and time; then medians per method. Pairs with holes or\n"
      "several parts get their own section (invalid frames, rings shrunk and left out, detour, time).");
  command->add_option("pairs", options->pairs_path, "pairs file (pair_id, source_file, target_file, note)")
      ->capture_default_str();
  command->add_option("--frames", options->frames, "frames per morph, t = k / (N - 1)")
      ->check(whole_number_in(3, 1000))
      ->capture_default_str();
  command->add_flag("--all", options->all, "also the pairs whose note starts with LARGE");
  command->add_option("--only", options->only, "run only these pair ids (repeatable)");
  command->add_option("--method", options->methods,
                      "run only these methods, named as the report's rows (repeatable; default: all)");
  command->add_option("--peer", options->peers,
                      "frames of another library as JSON (test/benchmark/quality/flubber_frames.sh), judged the same");
  command->add_option("--out", options->out_dir, "also write quality.md, quality.csv and quality.html here");
  command->footer(exit_codes_help);
  return [options] { run_bench_quality(*options); };
}

}  // namespace fuzzymorph::cli
