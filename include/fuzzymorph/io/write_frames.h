// Writing the frames of a morph: WKT lines, a GeoJSON FeatureCollection, an
// SVG filmstrip and an animated SVG (SMIL).
//
// Frames are point lists (`Frame_points`), in y-up coordinates; the SVG
// writers flip y for display. The animation needs the same number of points
// in every frame: use `Polygon_morpher_2::vertices_at`, which keeps one point
// per corresponding pair even at the ends.
#ifndef FUZZYMORPH_IO_WRITE_FRAMES_H
#define FUZZYMORPH_IO_WRITE_FRAMES_H

#include <fuzzymorph/exceptions.h>
#include <fuzzymorph/io/write_wkt_polygon.h>

#include <CGAL/Polygon_2.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <utility>
#include <vector>

namespace fuzzymorph {

using Frame_points = std::vector<std::array<double, 2>>;

/// The points of a polygon, in double.
template <class K>
Frame_points frame_points(const CGAL::Polygon_2<K>& polygon) {
  Frame_points points;
  points.reserve(polygon.size());
  for (const auto& p : polygon) points.push_back({CGAL::to_double(p.x()), CGAL::to_double(p.y())});
  return points;
}

/// One WKT POLYGON per line.
inline std::string write_wkt_frames(const std::vector<Frame_points>& frames) {
  std::string out;
  for (const Frame_points& frame : frames) {
    out += "POLYGON ((";
    for (std::size_t k = 0; k <= frame.size(); ++k) {
      const auto& p = frame[k % frame.size()];
      internal::append_number(out, p[0]);
      out += ' ';
      internal::append_number(out, p[1]);
      if (k < frame.size()) out += ", ";
    }
    out += "))\n";
  }
  return out;
}

/// A FeatureCollection with one Polygon Feature per frame; each has the
/// properties `frame` (0-based) and `t`.
inline std::string write_geojson_frames(const std::vector<Frame_points>& frames, const std::vector<double>& ts) {
  if (frames.size() != ts.size()) throw Invalid_argument_error("write_geojson_frames: one t per frame");
  nlohmann::json features = nlohmann::json::array();
  for (std::size_t k = 0; k < frames.size(); ++k) {
    nlohmann::json ring = nlohmann::json::array();
    for (const auto& p : frames[k]) ring.push_back({p[0], p[1]});
    if (!frames[k].empty()) ring.push_back({frames[k].front()[0], frames[k].front()[1]});
    features.push_back({{"type", "Feature"},
                        {"properties", {{"frame", k}, {"t", ts[k]}}},
                        {"geometry", {{"type", "Polygon"}, {"coordinates", {ring}}}}});
  }
  const nlohmann::json collection = {{"type", "FeatureCollection"}, {"features", features}};
  return collection.dump() + "\n";
}

/// How the SVG writers draw.
struct Svg_style {
  double cell_size = 240;            ///< pixels per frame cell
  std::string fill = "#9ecae1";      ///< in-between fill
  std::string stroke = "#08519c";    ///< in-between outline
  std::string source_color = "#d95f02";
  std::string target_color = "#1b9e77";
  double animation_seconds = 4;      ///< one way; the animation plays there and back
};

namespace internal {

/// Maps y-up data into a y-down square cell of `size` with a margin.
class Svg_viewport {
public:
  Svg_viewport(const std::vector<const Frame_points*>& all, double size) : size_(size) {
    double xmin = std::numeric_limits<double>::infinity(), ymin = xmin, xmax = -xmin, ymax = -xmin;
    for (const Frame_points* frame : all)
      for (const auto& p : *frame) {
        xmin = std::min(xmin, p[0]);
        xmax = std::max(xmax, p[0]);
        ymin = std::min(ymin, p[1]);
        ymax = std::max(ymax, p[1]);
      }
    const double extent = std::max(xmax - xmin, ymax - ymin);
    scale_ = extent > 0 ? 0.9 * size / extent : 1.0;
    x0_ = xmin - (size / scale_ - (xmax - xmin)) / 2;
    y1_ = ymax + (size / scale_ - (ymax - ymin)) / 2;
  }
  std::string point(const std::array<double, 2>& p, double dx = 0) const {
    char buffer[64];
    std::snprintf(buffer, sizeof buffer, "%.2f,%.2f", (p[0] - x0_) * scale_ + dx, (y1_ - p[1]) * scale_);
    return buffer;
  }
  std::string points(const Frame_points& frame, double dx = 0) const {
    std::string out;
    for (const auto& p : frame) out += (out.empty() ? "" : " ") + point(p, dx);
    return out;
  }
  std::string path(const Frame_points& frame) const {
    std::string out = "M";
    for (std::size_t k = 0; k < frame.size(); ++k) out += (k ? " L" : "") + point(frame[k]);
    return out + " Z";
  }
  double size() const { return size_; }

private:
  double size_, scale_ = 1, x0_ = 0, y1_ = 0;
};

inline std::string svg_header(double width, double height) {
  char buffer[256];
  std::snprintf(buffer, sizeof buffer,
                "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"%.0f\" height=\"%.0f\" viewBox=\"0 0 %.0f %.0f\">\n"
                "<rect width=\"100%%\" height=\"100%%\" fill=\"white\"/>\n",
                width, height, width, height);
  return buffer;
}

}  // namespace internal

/// A static filmstrip: the frames side by side, each over faint outlines of
/// the source and the target, all at one scale. With `pairs` (one source
/// and one target point per corresponding pair), a first cell shows source
/// and target with a line between corresponding vertices.
inline std::string write_svg_filmstrip(const std::vector<Frame_points>& frames, const Frame_points& source,
                                       const Frame_points& target, const std::vector<double>& ts,
                                       const std::vector<std::pair<std::array<double, 2>, std::array<double, 2>>>& pairs = {},
                                       const Svg_style& style = {}) {
  if (frames.empty() || frames.size() != ts.size())
    throw Invalid_argument_error("write_svg_filmstrip: frames and one t per frame needed");
  std::vector<const Frame_points*> all{&source, &target};
  for (const Frame_points& f : frames) all.push_back(&f);
  const internal::Svg_viewport view(all, style.cell_size);
  const double cell = style.cell_size;
  const std::size_t cells = frames.size() + (pairs.empty() ? 0 : 1);
  std::string out = internal::svg_header(cell * static_cast<double>(cells), cell + 24);
  double dx = 0;
  if (!pairs.empty()) {
    out += "<g class=\"correspondence\">\n";
    out += "<polygon points=\"" + view.points(source) + "\" fill=\"none\" stroke=\"" + style.source_color + "\"/>\n";
    out += "<polygon points=\"" + view.points(target) + "\" fill=\"none\" stroke=\"" + style.target_color + "\"/>\n";
    for (const auto& [a, b] : pairs) {
      const std::string pa = view.point(a), pb = view.point(b);
      out += "<line x1=\"" + pa.substr(0, pa.find(',')) + "\" y1=\"" + pa.substr(pa.find(',') + 1) + "\" x2=\"" +
             pb.substr(0, pb.find(',')) + "\" y2=\"" + pb.substr(pb.find(',') + 1) +
             "\" stroke=\"#888\" stroke-width=\"0.5\"/>\n";
    }
    out += "<text x=\"4\" y=\"" + std::to_string(static_cast<int>(cell + 18)) +
           "\" font-family=\"sans-serif\" font-size=\"13\">correspondence</text>\n</g>\n";
    dx += cell;
  }
  for (std::size_t k = 0; k < frames.size(); ++k, dx += cell) {
    out += "<g class=\"frame\">\n";
    out += "<polygon points=\"" + view.points(source, dx) + "\" fill=\"none\" stroke=\"" + style.source_color +
           "\" stroke-opacity=\"0.35\"/>\n";
    out += "<polygon points=\"" + view.points(target, dx) + "\" fill=\"none\" stroke=\"" + style.target_color +
           "\" stroke-opacity=\"0.35\"/>\n";
    out += "<polygon points=\"" + view.points(frames[k], dx) + "\" fill=\"" + style.fill + "\" fill-opacity=\"0.8\" stroke=\"" +
           style.stroke + "\"/>\n";
    char label[64];
    std::snprintf(label, sizeof label, "t = %.3g", ts[k]);
    out += "<text x=\"" + std::to_string(static_cast<int>(dx + 4)) + "\" y=\"" + std::to_string(static_cast<int>(cell + 18)) +
           "\" font-family=\"sans-serif\" font-size=\"13\">" + label + "</text>\n</g>\n";
  }
  return out + "</svg>\n";
}

/// One SVG whose outline animates through the frames and back, looping
/// (SMIL `<animate attributeName="d">`, which plays in browsers). Every
/// frame must have the same number of points.
inline std::string write_svg_animation(const std::vector<Frame_points>& frames, const Svg_style& style = {}) {
  if (frames.size() < 2) throw Invalid_argument_error("write_svg_animation: at least 2 frames needed");
  for (const Frame_points& f : frames)
    if (f.size() != frames.front().size() || f.size() < 3)
      throw Invalid_argument_error("write_svg_animation: every frame needs the same number (>= 3) of points");
  std::vector<const Frame_points*> all;
  for (const Frame_points& f : frames) all.push_back(&f);
  const internal::Svg_viewport view(all, style.cell_size);
  std::string values;
  for (std::size_t k = 0; k < frames.size(); ++k) values += view.path(frames[k]) + ";";
  for (std::size_t k = frames.size() - 1; k-- > 0;) values += view.path(frames[k]) + (k ? ";" : "");
  char duration[32];
  std::snprintf(duration, sizeof duration, "%gs", 2 * style.animation_seconds);
  std::string out = internal::svg_header(style.cell_size, style.cell_size);
  out += "<path d=\"" + view.path(frames.front()) + "\" fill=\"" + style.fill + "\" stroke=\"" + style.stroke +
         "\">\n<animate attributeName=\"d\" dur=\"" + duration + "\" repeatCount=\"indefinite\" values=\"" + values +
         "\"/>\n</path>\n</svg>\n";
  return out;
}

}  // namespace fuzzymorph

#endif  // FUZZYMORPH_IO_WRITE_FRAMES_H
