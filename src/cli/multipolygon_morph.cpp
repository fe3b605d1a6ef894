#include "multipolygon_morph.h"

#include "exit_codes.h"

#include <fuzzymorph/interpolation/Multipolygon_morpher_2.h>
#include <fuzzymorph/interpolation/option_names.h>
#include <fuzzymorph/io/read_wkt_multipolygon.h>
#include <fuzzymorph/io/write_multipolygon_frames.h>

#include <nlohmann/json.hpp>

#include <fuzzymorph/quality/morph_quality.h>

#include <algorithm>
#include <chrono>
#include <charconv>
#include <cmath>
#include <iomanip>
#include <iostream>
#include <limits>
#include <optional>
#include <sstream>

namespace fuzzymorph::cli {
namespace {

nlohmann::json index_or_null(const std::optional<std::size_t>& index) {
  return index ? nlohmann::json(*index) : nlohmann::json(nullptr);
}

nlohmann::json matching_json(const Part_matching& matching) {
  nlohmann::json parts = nlohmann::json::array();
  for (const Part_match& part : matching.parts) {
    nlohmann::json holes = nlohmann::json::array();
    for (const Ring_match& h : part.holes)
      holes.push_back({{"source", index_or_null(h.source)}, {"target", index_or_null(h.target)}, {"cost", h.cost}});
    parts.push_back({{"source", index_or_null(part.source)},
                     {"target", index_or_null(part.target)},
                     {"cost", part.cost},
                     {"holes", holes}});
  }
  return {{"parts", parts}, {"matched_parts", matching.matched_parts()}, {"cost", matching.cost}};
}

nlohmann::json multipolygon_explanation(const Multipolygon_morpher_2<Kernel>& morpher, const std::string& unmatched) {
  nlohmann::json result = matching_json(morpher.matching());
  result["unmatched"] = unmatched;
  nlohmann::json rings = nlohmann::json::array();
  const auto& parts = morpher.parts();
  for (std::size_t m = 0; m < parts.size(); ++m)
    for (std::size_t r = 0; r < parts[m].size(); ++r) {
      const auto& track = morpher.tracks()[parts[m][r]];
      nlohmann::json ring = {{"part", m}, {"ring", r}, {"hole", track.is_hole}};
      if (track.morpher) {
        const auto& c = track.morpher->correspondence();
        ring["matched"] = true;
        ring["method"] = method_name(track.morpher->options().method);
        ring["correspondence"] =
            track.morpher->correspondence_method() == Correspondence_method::physical ? "physical" : "fuzzy";
        ring["positional"] = track.morpher->used_positional_correspondence();
        ring["similarity"] = c.similarity;
        ring["pairs"] = c.pairs.size();
      } else {
        ring["matched"] = false;
        ring["exists_in"] = track.in_source ? "source" : "target";
        ring["anchor"] = {track.anchor[0], track.anchor[1]};
      }
      rings.push_back(std::move(ring));
    }
  result["rings"] = rings;
  return result;
}

}  // namespace

std::string part_matching_json(const Multipolygon_with_holes_2<Kernel>& source,
                               const Multipolygon_with_holes_2<Kernel>& target) {
  std::string json;
  run_reporting_files(
      [&] {
        require_valid_multipolygon(source, "source");
        require_valid_multipolygon(target, "target");
        json = matching_json(match_parts(source, target)).dump();
      },
      "SRC", "DST");
  return json;
}

Part_hint parse_part_hint(const std::string& text) {
  const auto colon = text.find(':');
  const auto number = [&](std::string_view digits, std::size_t& value) {
    const auto* end = digits.data() + digits.size();
    const auto [at, error] = std::from_chars(digits.data(), end, value);
    return !digits.empty() && error == std::errc() && at == end;
  };
  Part_hint hint{0, 0};
  if (colon == std::string::npos || !number(std::string_view(text).substr(0, colon), hint.source) ||
      !number(std::string_view(text).substr(colon + 1), hint.target))
    throw Command_error("--part-hint: expected I:J, a source part and a target part numbered from 0 in the order of "
                        "the files, got '" + internal::abbreviate_input(text) + "'",
                        exit_usage_error);
  return hint;
}

Multipolygon_with_holes_2<Kernel> as_multipolygon(const CGAL::Polygon_2<Kernel>& polygon) {
  return Multipolygon_with_holes_2<Kernel>(CGAL::Polygon_with_holes_2<Kernel>(polygon));
}

std::size_t vertex_count(const Multipolygon_with_holes_2<Kernel>& multipolygon) {
  std::size_t n = 0;
  for (const auto& part : multipolygon) {
    n += part.outer_boundary().size();
    for (auto h = part.holes_begin(); h != part.holes_end(); ++h) n += h->size();
  }
  return n;
}

namespace {

Multipolygon_morph_options morph_options_of(const Multipolygon_morph_request& request) {
  Multipolygon_morph_options options;
  options.ring = request.ring;
  options.matching.hints = request.hints;
  options.unmatched = request.unmatched == "toward-nearest" ? Unmatched_rule::toward_nearest : Unmatched_rule::shrink;
  return options;
}

Multipolygon_frames_text frames_text(const Multipolygon_morpher_2<Kernel>& morpher,
                                     const Multipolygon_morph_request& request) {
  std::size_t vertices = 0;
  for (const auto& track : morpher.tracks())
    vertices += track.morpher ? track.morpher->correspondence().pairs.size() : track.points.size();
  check_frame_budget(request.ts.size(), vertices);
  if (request.format == "svg-anim" && request.ts.size() < 2)
    throw Command_error("svg-anim: an animation needs --frames N >= 2", exit_usage_error);
  // Every frame certified exactly (frame_at), before anything is written.
  Multipolygon_frames_text result;
  std::vector<Multipolygon_frame_points> frames;
  for (double t : request.ts) {
    const auto frame = morpher.frame_at(t);
    if (!frame.check.is_valid() && result.invalid++ == 0) {
      std::ostringstream at;
      at << "the first at t = " << t << ": " << frame.check.reason;
      result.first_invalid = at.str();
    }
    frames.push_back(request.format == "svg-anim" ? morpher.rings_at(t) : multipolygon_frame_points(frame.multipolygon));
  }
  if (request.format == "wkt") {
    result.text = write_wkt_multipolygon_frames(frames, request.render.text);
  } else if (request.format == "geojson") {
    result.text = write_geojson_multipolygon_frames(frames, request.ts, request.render.text);
  } else if (request.format == "svg") {
    result.text = write_svg_multipolygon_filmstrip(frames, multipolygon_frame_points(request.source),
                                                   multipolygon_frame_points(request.target), request.ts,
                                                   request.render.svg);
  } else {
    result.text = write_svg_multipolygon_animation(frames, request.render.svg);
  }
  return result;
}

}  // namespace

Multipolygon_frames_text render_multipolygon_morph(const Multipolygon_morph_request& request) {
  std::optional<Multipolygon_morpher_2<Kernel>> morpher;
  run_reporting_files([&] { morpher.emplace(request.source, request.target, morph_options_of(request)); },
                      request.source_path, request.target_path);
  return frames_text(*morpher, request);
}

void run_multipolygon_morph(const Multipolygon_morph_request& request) {
  std::optional<Multipolygon_morpher_2<Kernel>> morpher;
  run_reporting_files([&] { morpher.emplace(request.source, request.target, morph_options_of(request)); },
                      request.source_path, request.target_path);
  if (request.explain) {
    write_output(multipolygon_explanation(*morpher, request.unmatched).dump(2) + "\n", request.output);
    return;
  }
  const Multipolygon_frames_text frames = frames_text(*morpher, request);
  if (frames.invalid > 0) {
    std::ostringstream message;
    message << frames.invalid << " of " << request.ts.size() << " frames are not valid multipolygons; "
            << frames.first_invalid;
    if (request.strict) throw Command_error(message.str() + " (--strict)", exit_invalid_frames);
    std::cerr << "fuzzymorph: warning: " << message.str() << " (--strict makes this an error)\n";
  }
  write_output(frames.text, request.output);
}

Multipolygon_demo multipolygon_demo(std::string_view source_wkt, std::string_view target_wkt) {
  const auto source = read_wkt_multipolygon<Kernel>(source_wkt), target = read_wkt_multipolygon<Kernel>(target_wkt);
  const Multipolygon_morpher_2<Kernel> morpher(source, target);
  const auto frames_at = [&](const std::vector<double>& ts, bool paired) {
    std::vector<Multipolygon_frame_points> frames;
    for (double t : ts) frames.push_back(paired ? morpher.rings_at(t) : multipolygon_frame_points(morpher.multipolygon_at(t)));
    return frames;
  };
  const std::vector<double> strip = frame_times(9);
  Multipolygon_demo demo;
  demo.filmstrip = write_svg_multipolygon_filmstrip(frames_at(strip, false), multipolygon_frame_points(source),
                                                    multipolygon_frame_points(target), strip);
  demo.animation = write_svg_multipolygon_animation(frames_at(frame_times(41), true));
  demo.wkt = write_wkt_multipolygon_frames(frames_at(frame_times(11), false));
  std::size_t valid = 0, shrunk = 0;
  for (double t : frame_times(11)) {
    const auto frame = morpher.frame_at(t);
    valid += frame.check.is_valid() ? 1 : 0;
    shrunk += frame.rings_shrunk + frame.rings_dropped;
  }
  std::size_t holes = 0;
  for (const auto& part : morpher.matching().parts) holes += part.holes.size();
  std::ostringstream facts;
  facts << source.number_of_polygons_with_holes() << " to " << target.number_of_polygons_with_holes() << " parts, "
        << morpher.matching().matched_parts() << " matched (" << holes << " hole pairings); " << valid
        << " of 11 frames valid (OGC, exact); " << shrunk << " ring repairs";
  demo.facts = facts.str();
  return demo;
}

std::string multipolygon_bench_report(const std::vector<Multipolygon_bench_pair>& pairs, const std::vector<double>& ts,
                                      std::string& csv) {
  struct Method {
    std::string name;
    Multipolygon_morph_options options;
  };
  std::vector<Method> methods(4);
  methods[0].name = "default";
  methods[1].name = "rings rigid";
  methods[1].options.ring.method = Interpolation_method::rigid;
  methods[2].name = "rings linear";
  methods[2].options.ring.method = Interpolation_method::linear;
  methods[3].name = "default, unmatched toward nearest";
  methods[3].options.unmatched = Unmatched_rule::toward_nearest;
  struct Row {
    std::string pair, method, error;
    std::size_t invalid = 0, shrunk = 0, dropped = 0, matched = 0, parts = 0;
    double detour = std::numeric_limits<double>::quiet_NaN(), seconds = 0;
  };
  std::vector<Row> rows;
  for (const auto& pair : pairs)
    for (const Method& method : methods) {
      Row row{pair.id, method.name, "", 0, 0, 0, 0, 0, std::numeric_limits<double>::quiet_NaN(), 0};
      try {
        const auto started = std::chrono::steady_clock::now();
        const Multipolygon_morpher_2<Kernel> morpher(pair.source, pair.target, method.options);
        std::vector<std::vector<std::vector<std::array<double, 2>>>> frames;
        for (double t : ts) {
          const auto frame = morpher.frame_at(t);
          row.invalid += frame.check.is_valid() ? 0 : 1;
          row.shrunk += frame.rings_shrunk;
          row.dropped += frame.rings_dropped;
          std::vector<std::vector<std::array<double, 2>>> rings;
          for (const auto& part : multipolygon_frame_points(frame.multipolygon))
            for (const auto& ring : part) rings.push_back(ring);
          frames.push_back(std::move(rings));
        }
        row.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
        row.detour = multipolygon_detour(frames);
        row.matched = morpher.matching().matched_parts();
        row.parts = morpher.matching().parts.size();
      } catch (const std::exception& e) {
        row.error = e.what();
      }
      rows.push_back(std::move(row));
    }
  const auto number = [](double v, int digits = 4) {
    if (!std::isfinite(v)) return std::string("nan");
    std::ostringstream out;
    out << std::setprecision(digits) << v;
    return out.str();
  };
  std::ostringstream out;
  out << "### Outlines with holes and several parts: summary over " << pairs.size() << " pairs, " << ts.size()
      << " frames each\n\n"
      << "| method | pairs run | pairs with every frame valid | invalid frames | rings shrunk | rings left out | "
         "median detour | total time (s) |\n|---|---|---|---|---|---|---|---|\n";
  for (const Method& method : methods) {
    std::size_t run = 0, clean = 0, invalid = 0, shrunk = 0, dropped = 0;
    double seconds = 0;
    std::vector<double> detours;
    for (const Row& r : rows) {
      if (r.method != method.name || !r.error.empty()) continue;
      ++run;
      clean += r.invalid == 0 ? 1 : 0;
      invalid += r.invalid, shrunk += r.shrunk, dropped += r.dropped, seconds += r.seconds;
      detours.push_back(r.detour);
    }
    std::sort(detours.begin(), detours.end());
    const std::size_t n = detours.size();
    const double median = n == 0 ? std::numeric_limits<double>::quiet_NaN()
                          : n % 2 ? detours[n / 2]
                                  : (detours[n / 2 - 1] + detours[n / 2]) / 2;
    out << "| " << method.name << " | " << run << " | " << clean << " | " << invalid << " | " << shrunk << " | "
        << dropped << " | " << number(median) << " | " << number(seconds, 3) << " |\n";
  }
  out << "\n| pair | method | parts (matched) | invalid frames | rings shrunk | rings left out | detour | time (ms) "
         "|\n|---|---|---|---|---|---|---|---|\n";
  std::ostringstream table;
  table << "pair_id,method,status,parts,matched_parts,invalid_frames,rings_shrunk,rings_left_out,detour,seconds,error\n"
        << std::setprecision(9);
  for (const Row& r : rows) {
    const auto quoted = [](std::string text) {
      std::string q = "\"";
      for (char c : text) q += c == '"' ? std::string("\"\"") : std::string(1, c);
      return q + "\"";
    };
    if (!r.error.empty()) {
      std::string reason = r.error;
      std::replace(reason.begin(), reason.end(), '|', '/');
      out << "| " << r.pair << " | " << r.method << " | failed: " << reason << " | | | | | |\n";
      table << quoted(r.pair) << ',' << quoted(r.method) << ",failed,,,,,,,," << quoted(r.error) << '\n';
      continue;
    }
    out << "| " << r.pair << " | " << r.method << " | " << r.parts << " (" << r.matched << ") | " << r.invalid << " of "
        << ts.size() << " | " << r.shrunk << " | " << r.dropped << " | " << number(r.detour) << " | "
        << number(r.seconds * 1e3, 3) << " |\n";
    table << quoted(r.pair) << ',' << quoted(r.method) << ",ok," << r.parts << ',' << r.matched << ',' << r.invalid
          << ',' << r.shrunk << ',' << r.dropped << ',' << r.detour << ',' << r.seconds << ",\n";
  }
  csv = table.str();
  return out.str();
}

}  // namespace fuzzymorph::cli
