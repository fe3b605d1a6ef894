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
#include <cstdlib>
#include <limits>
#include <optional>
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

/// How the text writers (WKT, GeoJSON) write coordinates.
struct Frame_text_options {
  /// 0: the shortest decimal that reads back as the same double (frames
  /// round-trip exactly); 1 to 17: rounded to that many significant digits.
  int significant_digits = 0;
  /// Written as EWKT (`SRID=4326;POLYGON ...`) and as the GeoJSON `crs`
  /// member of the 2008 specification (RFC 7946 has no other place for it).
  std::optional<long> srid;
};

namespace internal {

inline double rounded_to_digits(double value, int significant_digits) {
  if (significant_digits <= 0 || !std::isfinite(value)) return value;
  char buffer[48];
  std::snprintf(buffer, sizeof buffer, "%.*g", std::min(significant_digits, 17), value);
  return std::strtod(buffer, nullptr);
}

}  // namespace internal

/// One WKT POLYGON per line (EWKT with an SRID).
inline std::string write_wkt_frames(const std::vector<Frame_points>& frames, const Frame_text_options& options = {}) {
  std::string out;
  const std::string prefix = options.srid ? "SRID=" + std::to_string(*options.srid) + ";POLYGON ((" : "POLYGON ((";
  for (const Frame_points& frame : frames) {
    out += prefix;
    for (std::size_t k = 0; k <= frame.size(); ++k) {
      const auto& p = frame[k % frame.size()];
      internal::append_number(out, internal::rounded_to_digits(p[0], options.significant_digits));
      out += ' ';
      internal::append_number(out, internal::rounded_to_digits(p[1], options.significant_digits));
      if (k < frame.size()) out += ", ";
    }
    out += "))\n";
  }
  return out;
}

/// A FeatureCollection with one Polygon Feature per frame; each has the
/// properties `frame` (0-based) and `t`.
inline std::string write_geojson_frames(const std::vector<Frame_points>& frames, const std::vector<double>& ts,
                                        const Frame_text_options& options = {}) {
  if (frames.size() != ts.size()) throw Invalid_argument_error("write_geojson_frames: one t per frame");
  const auto number = [&](double v) { return internal::rounded_to_digits(v, options.significant_digits); };
  nlohmann::json features = nlohmann::json::array();
  for (std::size_t k = 0; k < frames.size(); ++k) {
    nlohmann::json ring = nlohmann::json::array();
    for (const auto& p : frames[k]) ring.push_back({number(p[0]), number(p[1])});
    if (!frames[k].empty()) ring.push_back({number(frames[k].front()[0]), number(frames[k].front()[1])});
    features.push_back({{"type", "Feature"},
                        {"properties", {{"frame", k}, {"t", ts[k]}}},
                        {"geometry", {{"type", "Polygon"}, {"coordinates", {ring}}}}});
  }
  nlohmann::json collection = {{"type", "FeatureCollection"}, {"features", features}};
  if (options.srid)
    collection["crs"] = {{"type", "name"},
                         {"properties", {{"name", "urn:ogc:def:crs:EPSG::" + std::to_string(*options.srid)}}}};
  return collection.dump() + "\n";
}

/// The timing of an animation, as CSS's cubic-bezier(x1, y1, x2, y2): time
/// runs along x, the morph's t along y, from (0, 0) to (1, 1). SMIL needs
/// every value in [0, 1] (no overshoot).
struct Svg_easing {
  double x1 = 0, y1 = 0, x2 = 1, y2 = 1;  ///< linear
  bool is_linear() const { return x1 == y1 && x2 == y2; }
  static Svg_easing named(const std::string& name) {
    if (name == "ease") return {0.25, 0.1, 0.25, 1};
    if (name == "ease-in") return {0.42, 0, 1, 1};
    if (name == "ease-out") return {0, 0, 0.58, 1};
    if (name == "ease-in-out") return {0.42, 0, 0.58, 1};
    if (name == "linear") return {};
    throw Invalid_argument_error("unknown easing '" + name +
                                 "' (expected linear, ease, ease-in, ease-out, ease-in-out or X1,Y1,X2,Y2)");
  }
};

/// How the SVG writers draw.
struct Svg_style {
  double cell_size = 240;            ///< pixels per frame cell
  std::string fill = "#9ecae1";      ///< in-between fill
  std::string stroke = "#08519c";    ///< in-between outline
  std::string source_color = "#d95f02";
  std::string target_color = "#1b9e77";
  double animation_seconds = 4;      ///< one way
  bool loop = true;                  ///< there and back, forever; else once, ending on the target
  Svg_easing easing;                 ///< over each way, frames taken at evenly spaced t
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

namespace internal {

/// The SMIL timing of `frames` values at evenly spaced t under `easing`:
/// keyTimes (frame k is reached when the easing's t is k / (frames - 1)) and,
/// for each interval, the piece of the easing curve between its two frames,
/// rescaled to the unit square (keySplines), so the whole way follows the
/// easing exactly rather than repeating it between every two frames.
struct Smil_timing {
  std::vector<double> key_times;
  std::vector<std::array<double, 4>> key_splines;
};

inline Smil_timing smil_timing(std::size_t frames, const Svg_easing& e) {
  const auto bezier = [](double p1, double p2, double s) {
    const double u = 1 - s;
    return 3 * u * u * s * p1 + 3 * u * s * s * p2 + s * s * s;
  };
  // The curve parameter where the easing's t (y) reaches `y`: y is monotone
  // in s when y1 and y2 lie in [0, 1].
  const auto parameter_of = [&](double y) {
    double lo = 0, hi = 1;
    for (int k = 0; k < 60; ++k) {
      const double mid = 0.5 * (lo + hi);
      (bezier(e.y1, e.y2, mid) < y ? lo : hi) = mid;
    }
    return 0.5 * (lo + hi);
  };
  std::vector<double> s(frames);
  for (std::size_t k = 0; k < frames; ++k)
    s[k] = k == 0 ? 0.0 : k + 1 == frames ? 1.0 : parameter_of(static_cast<double>(k) / static_cast<double>(frames - 1));
  Smil_timing timing;
  for (std::size_t k = 0; k < frames; ++k) timing.key_times.push_back(k + 1 == frames ? 1.0 : bezier(e.x1, e.x2, s[k]));
  using Point = std::array<double, 2>;
  const auto lerp = [](const Point& a, const Point& b, double u) -> Point {
    return {a[0] + u * (b[0] - a[0]), a[1] + u * (b[1] - a[1])};
  };
  // De Casteljau: the part of the control polygon after parameter u.
  const auto after = [&](const std::array<Point, 4>& c, double u) {
    const Point a = lerp(c[0], c[1], u), b = lerp(c[1], c[2], u), d = lerp(c[2], c[3], u);
    const Point ab = lerp(a, b, u), bd = lerp(b, d, u), m = lerp(ab, bd, u);
    return std::array<Point, 4>{m, bd, d, c[3]};
  };
  const auto before = [&](const std::array<Point, 4>& c, double u) {
    const Point a = lerp(c[0], c[1], u), b = lerp(c[1], c[2], u), d = lerp(c[2], c[3], u);
    const Point ab = lerp(a, b, u), bd = lerp(b, d, u), m = lerp(ab, bd, u);
    return std::array<Point, 4>{c[0], a, ab, m};
  };
  const std::array<Point, 4> whole{Point{0, 0}, Point{e.x1, e.y1}, Point{e.x2, e.y2}, Point{1, 1}};
  for (std::size_t k = 0; k + 1 < frames; ++k) {
    const auto tail = after(whole, s[k]);
    const double span = s[k] < 1 ? (s[k + 1] - s[k]) / (1 - s[k]) : 1.0;
    const auto piece = before(tail, span);
    const double width = piece[3][0] - piece[0][0], height = piece[3][1] - piece[0][1];
    const auto unit = [](double value, double from, double extent) {
      return extent > 0 ? std::clamp((value - from) / extent, 0.0, 1.0) : 0.0;  // SMIL needs [0, 1]
    };
    timing.key_splines.push_back({unit(piece[1][0], piece[0][0], width), unit(piece[1][1], piece[0][1], height),
                                  unit(piece[2][0], piece[0][0], width), unit(piece[2][1], piece[0][1], height)});
  }
  return timing;
}

}  // namespace internal

namespace internal {

/// The animated SVG of write_svg_animation from each frame's path data
/// (`paths`, in the viewport of the whole animation); `fill_rule` empty for
/// the SVG default (nonzero).
inline std::string svg_path_animation(const std::vector<std::string>& paths, const Svg_style& style,
                                      const std::string& fill_rule = "") {
  const Svg_easing& e = style.easing;
  for (const double v : {e.x1, e.y1, e.x2, e.y2})
    if (!(v >= 0 && v <= 1))
      throw Invalid_argument_error("write_svg_animation: the easing's control values must lie in [0, 1] (SMIL keySplines)");
  if (!(style.animation_seconds > 0) || !std::isfinite(style.animation_seconds))
    throw Invalid_argument_error("write_svg_animation: the duration must be a positive number of seconds");
  std::string values;
  for (std::size_t k = 0; k < paths.size(); ++k) values += (k ? ";" : "") + paths[k];
  if (style.loop)
    for (std::size_t k = paths.size() - 1; k-- > 0;) values += ";" + paths[k];
  char duration[32];
  std::snprintf(duration, sizeof duration, "%gs", (style.loop ? 2 : 1) * style.animation_seconds);
  std::string timing;
  if (!e.is_linear()) {
    // Each way follows the easing: the way back reaches frame N-1-j when the
    // way there reaches frame j, so its times and pieces are the same.
    const Smil_timing one_way = smil_timing(paths.size(), e);
    std::string times, splines;
    char number[64];
    const auto add_time = [&](double value) {
      std::snprintf(number, sizeof number, "%.6g", value);
      times += (times.empty() ? "" : ";") + std::string(number);
    };
    const auto add_splines = [&] {
      for (const auto& c : one_way.key_splines) {
        std::snprintf(number, sizeof number, "%.6g %.6g %.6g %.6g", c[0], c[1], c[2], c[3]);
        splines += (splines.empty() ? "" : ";") + std::string(number);
      }
    };
    const double share = style.loop ? 0.5 : 1.0;
    for (const double t : one_way.key_times) add_time(share * t);
    add_splines();
    if (style.loop) {
      for (std::size_t k = 1; k < one_way.key_times.size(); ++k) add_time(0.5 + 0.5 * one_way.key_times[k]);
      add_splines();
    }
    timing = "\" calcMode=\"spline\" keyTimes=\"" + times + "\" keySplines=\"" + splines;
  }
  std::string out = svg_header(style.cell_size, style.cell_size);
  out += "<path d=\"" + paths.front() + "\" fill=\"" + style.fill + "\"" +
         (fill_rule.empty() ? "" : " fill-rule=\"" + fill_rule + "\"") + " stroke=\"" + style.stroke +
         "\">\n<animate attributeName=\"d\" dur=\"" + duration +
         (style.loop ? "\" repeatCount=\"indefinite" : "\" fill=\"freeze") + timing + "\" values=\"" + values +
         "\"/>\n</path>\n</svg>\n";
  return out;
}

}  // namespace internal

/// One SVG whose outline animates through the frames (SMIL `<animate
/// attributeName="d">`, which plays in browsers): there and back, looping,
/// or once, ending on the last frame (`Svg_style::loop`), timed by
/// `Svg_style::easing` over each way. Every frame must have the same number
/// of points, and the frames are taken to lie at evenly spaced t.
inline std::string write_svg_animation(const std::vector<Frame_points>& frames, const Svg_style& style = {}) {
  if (frames.size() < 2) throw Invalid_argument_error("write_svg_animation: at least 2 frames needed");
  for (const Frame_points& f : frames)
    if (f.size() != frames.front().size() || f.size() < 3)
      throw Invalid_argument_error("write_svg_animation: every frame needs the same number (>= 3) of points");
  std::vector<const Frame_points*> all;
  for (const Frame_points& f : frames) all.push_back(&f);
  const internal::Svg_viewport view(all, style.cell_size);
  std::vector<std::string> paths;
  for (const Frame_points& f : frames) paths.push_back(view.path(f));
  return internal::svg_path_animation(paths, style);
}

}  // namespace fuzzymorph

#endif  // FUZZYMORPH_IO_WRITE_FRAMES_H
