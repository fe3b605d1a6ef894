// flatten_curve: a closed polyline through points of a curved outline, within
// a distance tolerance of it.
//
// Every segment contributes its start point and as many interior points as
// the tolerance needs; its end is the next segment's start. The bound is
// rigorous, not sampled:
// - Bezier pieces are split (de Casteljau) until the interior control points
//   of each piece lie within the tolerance of its chord; the piece lies in
//   the convex hull of its control points, so within the tolerance too;
// - arcs are cut into equal angular steps with max(rx, ry) (1 - cos(step / 2))
//   <= tolerance (the sagitta of the circle scaled by the larger semi-axis);
// - lines need no interior points.
// Each chord then lies within the tolerance of its piece and the piece
// within the tolerance of its chord, so the Hausdorff distance between the
// curve and the polyline is at most the tolerance.
//
// The tolerance is absolute (`Flattening_options::tolerance`) or, by
// default, `relative_tolerance` times the diagonal of the box around all
// control points (and arc ellipses). Coordinates must be finite and at most
// `max_outline_coordinate` (1e100) in magnitude, the rule of check_outline.
#ifndef FUZZYMORPH_CURVE_FLATTEN_CURVE_H
#define FUZZYMORPH_CURVE_FLATTEN_CURVE_H

#include <fuzzymorph/curve/Curved_outline_2.h>
#include <fuzzymorph/curve/curve_morph_options.h>
#include <fuzzymorph/exceptions.h>
#include <fuzzymorph/internal/format_number.h>
#include <fuzzymorph/polygon/check_outline.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <string>
#include <vector>

namespace fuzzymorph {

/// Where a point of a flattened outline lies: segment and parameter.
struct Curve_location {
  std::size_t segment = 0;
  double u = 0;
};

struct Flattened_curve {
  /// The closed polyline, without a closing copy of the first point.
  std::vector<Plane_point> points;
  /// Where each point lies on the outline (u = 0: a segment's start).
  std::vector<Curve_location> locations;
  /// The absolute tolerance used.
  double tolerance = 0;
};

namespace internal {

inline double distance_to_segment(const Plane_point& p, const Plane_point& a, const Plane_point& b) {
  const double dx = b[0] - a[0], dy = b[1] - a[1];
  const double length2 = dx * dx + dy * dy;
  double s = 0;
  if (length2 > 0) s = std::clamp(((p[0] - a[0]) * dx + (p[1] - a[1]) * dy) / length2, 0.0, 1.0);
  return std::hypot(p[0] - (a[0] + s * dx), p[1] - (a[1] + s * dy));
}

/// De Casteljau split of a Bezier piece of `degree` at 1/2.
inline void split_bezier(const std::array<Plane_point, 4>& p, int degree, std::array<Plane_point, 4>& left,
                         std::array<Plane_point, 4>& right) {
  std::array<Plane_point, 4> work = p;
  left[0] = work[0];
  right[static_cast<std::size_t>(degree)] = work[static_cast<std::size_t>(degree)];
  for (int level = 1; level <= degree; ++level) {
    for (int k = 0; k + level <= degree; ++k) {
      auto& a = work[static_cast<std::size_t>(k)];
      const auto& b = work[static_cast<std::size_t>(k + 1)];
      a = {0.5 * (a[0] + b[0]), 0.5 * (a[1] + b[1])};
    }
    left[static_cast<std::size_t>(level)] = work[0];
    right[static_cast<std::size_t>(degree - level)] = work[static_cast<std::size_t>(degree - level)];
  }
}

inline bool is_flat(const std::array<Plane_point, 4>& p, int degree, double tolerance) {
  for (int k = 1; k < degree; ++k)
    if (!(distance_to_segment(p[static_cast<std::size_t>(k)], p[0], p[static_cast<std::size_t>(degree)]) <=
          tolerance))
      return false;
  return true;
}

}  // namespace internal

/// The size `relative_tolerance` refers to: the diagonal of the box around
/// every control point and every arc's ellipse.
inline double outline_size(const Curved_outline_2& outline) {
  double lo[2] = {std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};
  double hi[2] = {-lo[0], -lo[1]};
  const auto add = [&](const Plane_point& p) {
    for (int k = 0; k < 2; ++k) lo[k] = std::min(lo[k], p[k]), hi[k] = std::max(hi[k], p[k]);
  };
  for (const Curve_segment& s : outline.segments) {
    if (s.kind() == Segment_kind::arc) {
      const Elliptical_arc& a = s.arc();
      const double r = std::max(a.rx, a.ry);
      add({a.center[0] - r, a.center[1] - r});
      add({a.center[0] + r, a.center[1] + r});
      add(s.start());
    } else {
      for (int k = 0; k <= s.degree(); ++k) add(s.control_point(k));
    }
  }
  if (outline.segments.empty()) return 0;
  return std::hypot(hi[0] - lo[0], hi[1] - lo[1]);
}

/// The tolerance `options` asks for on `outline`.
inline double flattening_tolerance(const Curved_outline_2& outline, const Flattening_options& options) {
  if (options.tolerance != 0) {
    if (!(options.tolerance > 0) || !std::isfinite(options.tolerance))
      throw Invalid_argument_error("the flattening tolerance must be a positive number, got " +
                                   internal::format_number(options.tolerance));
    return options.tolerance;
  }
  if (!(options.relative_tolerance > 0) || !std::isfinite(options.relative_tolerance))
    throw Invalid_argument_error("the relative flattening tolerance must be a positive number, got " +
                                 internal::format_number(options.relative_tolerance));
  const double size = outline_size(outline);
  if (!(size > 0) || !std::isfinite(size))
    throw Invalid_argument_error("the outline has no extent to measure a flattening tolerance against");
  return options.relative_tolerance * size;
}

namespace internal {

/// Rejects, as `check_outline` does for polygons (`out_of_range`), a control
/// point, arc centre or arc radius beyond `max_outline_coordinate`: beyond it
/// the flatness test squares coordinates to infinity, no piece is ever flat,
/// and flattening would fail asking for a larger tolerance instead of naming
/// the coordinates.
inline void check_curve_range(const Curved_outline_2& outline) {
  const auto too_large = [](double v) { return std::abs(v) > max_outline_coordinate; };
  for (std::size_t index = 0; index < outline.segments.size(); ++index) {
    const Curve_segment& s = outline.segments[index];
    const std::string where = "segment " + std::to_string(index) + " ";
    for (int k = 0; k <= std::max(1, s.degree()); ++k) {
      const Plane_point& p = s.control_point(k);
      if (too_large(p[0]) || too_large(p[1]))
        throw Invalid_outline_error(Outline_defect::out_of_range,
                                    where + "has a point " + format_point(p[0], p[1], 12) +
                                        " with a coordinate beyond 1e100 in magnitude, too large to morph in "
                                        "double; scale the outline");
    }
    if (s.kind() == Segment_kind::arc) {
      const Elliptical_arc& a = s.arc();
      if (too_large(a.center[0]) || too_large(a.center[1]) || too_large(a.rx) || too_large(a.ry))
        throw Invalid_outline_error(Outline_defect::out_of_range,
                                    where + "is an arc of centre " + format_point(a.center[0], a.center[1], 12) +
                                        " and radii " + format_point(a.rx, a.ry, 12) +
                                        ", beyond 1e100 in magnitude, too large to morph in double; scale the "
                                        "outline");
    }
  }
}

}  // namespace internal

/// The flattened outline (see the file comment). Throws
/// `Invalid_argument_error` for a bad tolerance, a non-finite coordinate or
/// when more than `options.max_points` points would be needed, and
/// `Invalid_outline_error` (`out_of_range`) for coordinates beyond
/// `max_outline_coordinate`.
inline Flattened_curve flatten_curve(const Curved_outline_2& outline, const Flattening_options& options = {}) {
  for (const Curve_segment& s : outline.segments)
    for (int k = 0; k <= std::max(1, s.degree()); ++k)
      if (!std::isfinite(s.control_point(k)[0]) || !std::isfinite(s.control_point(k)[1]))
        throw Invalid_argument_error("the outline has a coordinate that is not a finite number");
  internal::check_curve_range(outline);
  Flattened_curve result;
  result.tolerance = flattening_tolerance(outline, options);
  const double tolerance = result.tolerance;
  const auto emit = [&](const Plane_point& p, std::size_t segment, double u) {
    if (result.points.size() >= options.max_points)
      throw Invalid_argument_error("flattening needs more than " + std::to_string(options.max_points) +
                                   " points at tolerance " + internal::format_number(tolerance, 6) +
                                   "; use a larger tolerance");
    result.points.push_back(p);
    result.locations.push_back({segment, u});
  };
  for (std::size_t index = 0; index < outline.segments.size(); ++index) {
    const Curve_segment& s = outline.segments[index];
    emit(s.start(), index, 0.0);
    if (s.kind() == Segment_kind::line) continue;
    if (s.kind() == Segment_kind::arc) {
      const Elliptical_arc& a = s.arc();
      const double r = std::max(a.rx, a.ry);
      const double cosine = 1 - tolerance / r;
      const double step = cosine <= -1 ? 2 * M_PI : 2 * std::acos(std::max(-1.0, cosine));
      const double pieces = std::ceil(std::abs(a.sweep_angle) / std::max(step, 1e-300));
      if (!(pieces < static_cast<double>(options.max_points)))
        throw Invalid_argument_error("flattening an arc needs more than " + std::to_string(options.max_points) +
                                     " points at tolerance " + internal::format_number(tolerance, 6) +
                                     "; use a larger tolerance");
      const std::size_t count = std::max<std::size_t>(1, static_cast<std::size_t>(pieces));
      for (std::size_t k = 1; k < count; ++k) {
        const double u = static_cast<double>(k) / static_cast<double>(count);
        emit(s.point_at(u), index, u);
      }
      continue;
    }
    // Bezier: depth-first subdivision, pieces emitted in order.
    struct Piece {
      std::array<Plane_point, 4> points;
      double u0, u1;
      int depth;
    };
    const int degree = s.degree();
    std::array<Plane_point, 4> whole{};
    for (int k = 0; k <= degree; ++k) whole[static_cast<std::size_t>(k)] = s.control_point(k);
    std::vector<Piece> stack{{whole, 0.0, 1.0, 0}};
    while (!stack.empty()) {
      const Piece piece = stack.back();
      stack.pop_back();
      // 52 halvings reach the resolution of u; beyond that nothing changes.
      if (piece.depth >= 52 || internal::is_flat(piece.points, degree, tolerance)) {
        if (piece.u1 < 1.0) emit(s.point_at(piece.u1), index, piece.u1);
        continue;
      }
      Piece left{{}, piece.u0, 0.5 * (piece.u0 + piece.u1), piece.depth + 1};
      Piece right{{}, left.u1, piece.u1, piece.depth + 1};
      internal::split_bezier(piece.points, degree, left.points, right.points);
      stack.push_back(right);
      stack.push_back(left);
    }
  }
  return result;
}

}  // namespace fuzzymorph

#endif  // FUZZYMORPH_CURVE_FLATTEN_CURVE_H
