#include "frames_output.h"

#include "atomic_file.h"
#include "exit_codes.h"

#include <fuzzymorph/io/write_frames.h>

#include <cstdio>
#include <iostream>

namespace fuzzymorph::cli {

void check_frame_budget(std::size_t frames, std::size_t vertices_per_frame) {
  const double total = static_cast<double>(frames) * static_cast<double>(vertices_per_frame);
  if (frames <= max_frames && total <= max_output_vertices) return;
  char message[320];
  std::snprintf(message, sizeof message,
                "--frames %zu: %zu frames of %zu vertices are %.3g vertices, more than one command writes (%.3g); "
                "ask for fewer frames, or for parts of the morph with --t",
                frames, frames, vertices_per_frame, total, max_output_vertices);
  throw Command_error(message, exit_usage_error);
}

std::vector<double> frame_times(std::size_t count) {
  std::vector<double> ts;
  for (std::size_t k = 0; k < count; ++k)
    ts.push_back(k + 1 == count ? 1.0 : static_cast<double>(k) / static_cast<double>(count - 1));
  return ts;
}

std::string render_frames(const Morph_view& morpher, const std::string& format, const std::vector<double>& ts,
                          const Render_options& options) {
  if (format == "svg-anim") {
    if (ts.size() < 2) throw Command_error("svg-anim: an animation needs --frames N >= 2", exit_usage_error);
    std::vector<Frame_points> frames;
    for (double t : ts) frames.push_back(morpher.vertices_at(t));
    return write_svg_animation(frames, options.svg);
  }
  // Paired: the end frames too in the pairs' form (a vertex per pair, the
  // repeated or spread ones included), so every frame has one count.
  std::vector<Frame_points> frames;
  for (double t : ts) frames.push_back(options.paired ? morpher.vertices_at(t) : frame_points(morpher.polygon_at(t)));
  if (format == "wkt") return write_wkt_frames(frames, options.text);
  if (format == "geojson") return write_geojson_frames(frames, ts, options.text);
  std::vector<std::pair<std::array<double, 2>, std::array<double, 2>>> pairs;
  if (options.lines) {
    const auto start = morpher.vertices_at(0.0), end = morpher.vertices_at(1.0);
    for (std::size_t k = 0; k < start.size(); ++k) pairs.push_back({start[k], end[k]});
  }
  return write_svg_filmstrip(frames, frame_points(morpher.polygon_at(0.0)), frame_points(morpher.polygon_at(1.0)),
                             ts, pairs, options.svg);
}

void note_multiresolution_fallback(std::size_t source_vertices, std::size_t target_vertices) {
  std::cerr << "fuzzymorph: note: outlines of " << source_vertices << " and " << target_vertices
            << " vertices: the correspondence was found by the multi-resolution search (as --solver multires, "
               "approximate; --correspondence fuzzy searches exactly, up to 1e9 vertex pairs)\n";
}

void write_output(const std::string& text, const std::string& path) {
  if (path.empty() || path == "-") {
    std::cout << text << std::flush;
    if (!std::cout) throw Command_error("cannot write to standard output", exit_output_error);
    return;
  }
  write_file_atomically(path, text);
}

std::string html_escape(const std::string& text) {
  std::string out;
  for (char c : text) {
    if (c == '&') out += "&amp;";
    else if (c == '<') out += "&lt;";
    else if (c == '>') out += "&gt;";
    else if (c == '"') out += "&quot;";
    else out += c;
  }
  return out;
}

}  // namespace fuzzymorph::cli
