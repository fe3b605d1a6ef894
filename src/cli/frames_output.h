// Rendering a morph in the output formats, and writing it to a file or to
// standard output. Shared by morph, demo and batch.
#ifndef FUZZYMORPH_CLI_FRAMES_OUTPUT_H
#define FUZZYMORPH_CLI_FRAMES_OUTPUT_H

#include "arguments.h"

#include <fuzzymorph/io/write_frames.h>

#include <CGAL/Polygon_2.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <exception>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <thread>
#include <vector>

namespace fuzzymorph::cli {

/// The formats of --format, in the order shown in --help.
inline const std::vector<std::string> frame_formats = {"wkt", "geojson", "svg", "svg-anim"};

/// What rendering needs of a morph (a polygon or a curve morpher).
struct Morph_view {
  /// One position per corresponding pair, in order.
  std::function<std::vector<std::array<double, 2>>(double)> vertices_at;
  /// The in-between polygon (exact end frames).
  std::function<CGAL::Polygon_2<Kernel>(double)> polygon_at;
};

template <class Morpher>
Morph_view view_of(const Morpher& morpher) {
  return {[&morpher](double t) { return morpher.vertices_at(t); },
          [&morpher](double t) { return morpher.polygon_at(t); }};
}

/// A morpher whose frames are each computed once, by t: a command checks the
/// frames it then renders (and the demo renders the same t in three
/// formats), and a mended frame of a large pair costs a second. Holds a
/// reference to `morpher`.
template <class Morpher>
class Frame_cache {
public:
  explicit Frame_cache(const Morpher& morpher) : morpher_(morpher) {}
  /// Computes the frames at `ts` (their polygons, and with `vertices` their
  /// vertex lists too) on up to `jobs` threads. A morpher's frames are
  /// independent and its methods const (what it builds lazily is built once,
  /// under std::call_once), so they may run at once; a large pair's mended
  /// frames take about a second each. An error is rethrown as computing the
  /// frames in order would have met it first.
  void compute(const std::vector<double>& ts, unsigned jobs, bool vertices) {
    std::vector<std::optional<CGAL::Polygon_2<Kernel>>> polygons(ts.size());
    std::vector<std::optional<std::vector<std::array<double, 2>>>> points(ts.size());
    std::vector<std::exception_ptr> errors(ts.size());
    std::atomic<std::size_t> next{0};
    const auto work = [&] {
      for (std::size_t k = next++; k < ts.size(); k = next++) {
        try {
          if (vertices) {
            // The frame once: both polygons come from the vertices but at
            // the ends (the outlines as given).
            points[k] = morpher_.vertices_at(ts[k]);
            const bool end = ts[k] == 0.0 || ts[k] == 1.0;
            polygons[k] = end ? morpher_.polygon_at(ts[k]) : morpher_.polygon_of_vertices(*points[k]);
          } else {
            polygons[k] = morpher_.polygon_at(ts[k]);
          }
        } catch (...) {
          errors[k] = std::current_exception();
        }
      }
    };
    std::vector<std::thread> helpers;
    for (std::size_t j = 1; j < std::min<std::size_t>(std::max(jobs, 1u), ts.size()); ++j) helpers.emplace_back(work);
    work();
    for (std::thread& helper : helpers) helper.join();
    for (std::size_t k = 0; k < ts.size(); ++k) {
      if (errors[k]) std::rethrow_exception(errors[k]);
      polygons_.emplace(ts[k], std::move(*polygons[k]));
      if (vertices) vertices_.emplace(ts[k], std::move(*points[k]));
    }
  }
  std::vector<std::array<double, 2>> vertices_at(double t) const {
    auto found = vertices_.find(t);
    if (found == vertices_.end()) found = vertices_.emplace(t, morpher_.vertices_at(t)).first;
    return found->second;
  }
  CGAL::Polygon_2<Kernel> polygon_at(double t) const {
    auto found = polygons_.find(t);
    if (found == polygons_.end()) found = polygons_.emplace(t, morpher_.polygon_at(t)).first;
    return found->second;
  }

private:
  const Morpher& morpher_;
  mutable std::map<double, std::vector<std::array<double, 2>>> vertices_;
  mutable std::map<double, CGAL::Polygon_2<Kernel>> polygons_;
};

/// The most frames one command renders, and the most vertices over all its
/// frames: past them the output would take gigabytes, so the command refuses
/// before it starts.
inline constexpr std::size_t max_frames = 100000;
inline constexpr double max_output_vertices = 5e7;

/// A Command_error (exit 2) when `frames` frames of `vertices_per_frame`
/// vertices are more than one command writes.
void check_frame_budget(std::size_t frames, std::size_t vertices_per_frame);

/// What render_frames writes besides the frames' shape.
struct Render_options {
  bool lines = false;   ///< svg: the correspondence as lines
  bool paired = false;  ///< every frame one vertex per pair, the end frames too
  Frame_text_options text;
  Svg_style svg;
};

/// The morph at `ts` in `format`.
std::string render_frames(const Morph_view& morph, const std::string& format, const std::vector<double>& ts,
                          const Render_options& options = {});

/// t = k / (count - 1), k = 0..count-1.
std::vector<double> frame_times(std::size_t count);

/// `text` with &, <, > and " escaped for HTML.
std::string html_escape(const std::string& text);

/// The note on stderr when the automatic correspondence was larger than the
/// exact search takes by default and the multi-resolution one was used.
void note_multiresolution_fallback(std::size_t source_vertices, std::size_t target_vertices);

/// Writes `text` to `path`, or to standard output when `path` is empty or
/// "-"; a file is replaced atomically (write_file_atomically): a failure
/// leaves what was there. A Command_error (exit 4) when it cannot.
void write_output(const std::string& text, const std::string& path);

}  // namespace fuzzymorph::cli

#endif  // FUZZYMORPH_CLI_FRAMES_OUTPUT_H
