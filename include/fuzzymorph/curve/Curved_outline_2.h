// Curved_outline_2: a closed outline made of segments: straight lines,
// quadratic and cubic Bezier curves and elliptical arcs (SVG's segment kinds).
// Segment k ends where segment k + 1 starts, and the last ends where the
// first starts. A polygon is the outline whose segments are all lines
// (`curved_outline_from_polygon`).
//
// Curves are evaluated in double: a Bezier or an arc point is not a rational
// function of exact input in general, so the outline stores doubles and the
// polygons made from it (flattening, key polygons) are built in whatever
// kernel the caller uses, where the predicates are exact again.
//
// Each segment is parameterized by u in [0, 1]; `point_at(0)` and
// `point_at(1)` are exactly the stored start and end points (for arcs too, so
// joints coincide bit for bit).
#ifndef FUZZYMORPH_CURVE_CURVED_OUTLINE_2_H
#define FUZZYMORPH_CURVE_CURVED_OUTLINE_2_H

#include <fuzzymorph/exceptions.h>

#include <CGAL/Polygon_2.h>

#include <array>
#include <cmath>
#include <cstddef>
#include <string>
#include <vector>

namespace fuzzymorph {

using Plane_point = std::array<double, 2>;

enum class Segment_kind { line, quadratic, cubic, arc };

/// An arc of the ellipse centred at `center` with semi-axes `rx` (along the
/// direction `rotation`, radians from the x axis) and `ry`: the points
/// center + R(rotation) (rx cos a, ry sin a) for a from `start_angle` to
/// `start_angle + sweep_angle` (radians; a positive sweep turns from the x
/// axis towards the y axis).
struct Elliptical_arc {
  Plane_point center{0, 0};
  double rx = 1, ry = 1, rotation = 0;
  double start_angle = 0, sweep_angle = 0;

  Plane_point point_at_angle(double a) const {
    const double c = std::cos(rotation), s = std::sin(rotation);
    const double x = rx * std::cos(a), y = ry * std::sin(a);
    return {center[0] + c * x - s * y, center[1] + s * x + c * y};
  }
};

class Curve_segment {
public:
  static Curve_segment line(const Plane_point& from, const Plane_point& to) {
    return Curve_segment(Segment_kind::line, {from, to, to, to});
  }
  static Curve_segment quadratic(const Plane_point& from, const Plane_point& control, const Plane_point& to) {
    return Curve_segment(Segment_kind::quadratic, {from, control, to, to});
  }
  static Curve_segment cubic(const Plane_point& from, const Plane_point& control1, const Plane_point& control2,
                             const Plane_point& to) {
    return Curve_segment(Segment_kind::cubic, {from, control1, control2, to});
  }
  /// `from` and `to` are the arc's end points as written (they are returned
  /// exactly at u = 0 and 1); `arc` is its centre parameterization.
  static Curve_segment elliptical_arc(const Plane_point& from, const Elliptical_arc& arc, const Plane_point& to) {
    Curve_segment segment(Segment_kind::arc, {from, to, to, to});
    segment.arc_ = arc;
    return segment;
  }

  Segment_kind kind() const noexcept { return kind_; }
  /// The Bezier degree: 1 for lines, 2, 3; arcs report 0.
  int degree() const noexcept {
    switch (kind_) {
      case Segment_kind::line: return 1;
      case Segment_kind::quadratic: return 2;
      case Segment_kind::cubic: return 3;
      case Segment_kind::arc: return 0;
    }
    return 0;
  }
  const Plane_point& start() const noexcept { return points_[0]; }
  const Plane_point& end() const noexcept { return kind_ == Segment_kind::arc ? points_[1] : points_[degree()]; }
  /// Control point k, 0 <= k <= degree() (k = 0 the start, k = degree() the end).
  const Plane_point& control_point(int k) const noexcept { return points_[static_cast<std::size_t>(k)]; }
  const Elliptical_arc& arc() const noexcept { return arc_; }

  Plane_point point_at(double u) const {
    if (u == 0.0) return start();
    if (u == 1.0) return end();
    const double w = 1 - u;
    const auto& p = points_;
    switch (kind_) {
      case Segment_kind::line: return {w * p[0][0] + u * p[1][0], w * p[0][1] + u * p[1][1]};
      case Segment_kind::quadratic:
        return {w * w * p[0][0] + 2 * w * u * p[1][0] + u * u * p[2][0],
                w * w * p[0][1] + 2 * w * u * p[1][1] + u * u * p[2][1]};
      case Segment_kind::cubic: {
        const double b0 = w * w * w, b1 = 3 * w * w * u, b2 = 3 * w * u * u, b3 = u * u * u;
        return {b0 * p[0][0] + b1 * p[1][0] + b2 * p[2][0] + b3 * p[3][0],
                b0 * p[0][1] + b1 * p[1][1] + b2 * p[2][1] + b3 * p[3][1]};
      }
      case Segment_kind::arc: return arc_.point_at_angle(arc_.start_angle + u * arc_.sweep_angle);
    }
    return start();
  }

  /// d point / du.
  Plane_point derivative_at(double u) const {
    const double w = 1 - u;
    const auto& p = points_;
    switch (kind_) {
      case Segment_kind::line: return {p[1][0] - p[0][0], p[1][1] - p[0][1]};
      case Segment_kind::quadratic:
        return {2 * (w * (p[1][0] - p[0][0]) + u * (p[2][0] - p[1][0])),
                2 * (w * (p[1][1] - p[0][1]) + u * (p[2][1] - p[1][1]))};
      case Segment_kind::cubic:
        return {3 * (w * w * (p[1][0] - p[0][0]) + 2 * w * u * (p[2][0] - p[1][0]) + u * u * (p[3][0] - p[2][0])),
                3 * (w * w * (p[1][1] - p[0][1]) + 2 * w * u * (p[2][1] - p[1][1]) + u * u * (p[3][1] - p[2][1]))};
      case Segment_kind::arc: {
        const double a = arc_.start_angle + u * arc_.sweep_angle;
        const double c = std::cos(arc_.rotation), s = std::sin(arc_.rotation);
        const double x = -arc_.rx * std::sin(a) * arc_.sweep_angle, y = arc_.ry * std::cos(a) * arc_.sweep_angle;
        return {c * x - s * y, s * x + c * y};
      }
    }
    return {0, 0};
  }

  /// d^2 point / du^2.
  Plane_point second_derivative_at(double u) const {
    const auto& p = points_;
    switch (kind_) {
      case Segment_kind::line: return {0, 0};
      case Segment_kind::quadratic:
        return {2 * (p[2][0] - 2 * p[1][0] + p[0][0]), 2 * (p[2][1] - 2 * p[1][1] + p[0][1])};
      case Segment_kind::cubic: {
        const double w = 1 - u;
        return {6 * (w * (p[2][0] - 2 * p[1][0] + p[0][0]) + u * (p[3][0] - 2 * p[2][0] + p[1][0])),
                6 * (w * (p[2][1] - 2 * p[1][1] + p[0][1]) + u * (p[3][1] - 2 * p[2][1] + p[1][1]))};
      }
      case Segment_kind::arc: {
        const double a = arc_.start_angle + u * arc_.sweep_angle;
        const double c = std::cos(arc_.rotation), s = std::sin(arc_.rotation);
        const double k = arc_.sweep_angle * arc_.sweep_angle;
        const double x = -arc_.rx * std::cos(a) * k, y = -arc_.ry * std::sin(a) * k;
        return {c * x - s * y, s * x + c * y};
      }
    }
    return {0, 0};
  }

  /// Signed curvature at u (positive turning left); 0 where the derivative
  /// vanishes (a cusp has no curvature to report).
  double curvature_at(double u) const {
    const Plane_point d = derivative_at(u), dd = second_derivative_at(u);
    const double speed2 = d[0] * d[0] + d[1] * d[1];
    if (!(speed2 > 0)) return 0;
    return (d[0] * dd[1] - d[1] * dd[0]) / (speed2 * std::sqrt(speed2));
  }

  /// The unit tangent at u; at a point where the derivative vanishes (a
  /// control point on an end point) the direction the segment leaves or
  /// enters it by.
  Plane_point tangent_at(double u) const {
    Plane_point d = derivative_at(u);
    double length = std::hypot(d[0], d[1]);
    if (!(length > 0)) {
      // The direction is that of the first distinct control point.
      const Plane_point& base = u < 0.5 ? start() : end();
      const int last = kind_ == Segment_kind::arc ? 1 : degree();
      for (int k = 1; k <= last && !(length > 0); ++k) {
        const Plane_point& q = u < 0.5 ? points_[static_cast<std::size_t>(k)]
                                       : points_[static_cast<std::size_t>(last - k)];
        d = u < 0.5 ? Plane_point{q[0] - base[0], q[1] - base[1]} : Plane_point{base[0] - q[0], base[1] - q[1]};
        length = std::hypot(d[0], d[1]);
      }
      if (!(length > 0)) return {0, 0};
    }
    return {d[0] / length, d[1] / length};
  }

  /// True when every point of the segment is its start point.
  bool is_degenerate() const noexcept {
    if (kind_ == Segment_kind::arc) return points_[0] == points_[1];
    for (int k = 1; k <= degree(); ++k)
      if (points_[static_cast<std::size_t>(k)] != points_[0]) return false;
    return true;
  }

private:
  Curve_segment(Segment_kind kind, std::array<Plane_point, 4> points) : kind_(kind), points_(points) {}

  Segment_kind kind_;
  std::array<Plane_point, 4> points_;
  Elliptical_arc arc_{};
};

/// A closed outline of segments (see the file comment).
struct Curved_outline_2 {
  std::vector<Curve_segment> segments;

  std::size_t size() const noexcept { return segments.size(); }
  /// True when every segment is a line (the outline is a polygon).
  bool is_polygonal() const noexcept {
    for (const Curve_segment& s : segments)
      if (s.kind() != Segment_kind::line) return false;
    return true;
  }
};

/// The polygon as an outline of lines: segment k runs from vertex k to k + 1.
template <class K>
Curved_outline_2 curved_outline_from_polygon(const CGAL::Polygon_2<K>& polygon) {
  Curved_outline_2 outline;
  const std::size_t n = polygon.size();
  for (std::size_t k = 0; k < n; ++k) {
    const auto& p = polygon[k];
    const auto& q = polygon[(k + 1) % n];
    outline.segments.push_back(Curve_segment::line({CGAL::to_double(p.x()), CGAL::to_double(p.y())},
                                                   {CGAL::to_double(q.x()), CGAL::to_double(q.y())}));
  }
  return outline;
}

}  // namespace fuzzymorph

#endif  // FUZZYMORPH_CURVE_CURVED_OUTLINE_2_H
