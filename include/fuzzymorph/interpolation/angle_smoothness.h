// angle_smoothness: the paper's smooth_a, how good a pair of corresponding
// polygon angles is as a local frame for the affine transformation.
//
// For the triangles T0 = (p0, v0, n0) and T1 = (p1, v1, n1) of a corresponding
// pair (previous vertex, vertex, next vertex of counter-clockwise rings):
//
//   S = w1 (1 - sum_k |e_k^0 - e_k^1| / sum_k (e_k^0 + e_k^1))
//     + w2 max(0, 1 - sum_k |alpha_k^0 - alpha_k^1| / 180)
//   smooth_a = a S + b (1 - R / 180) + c A / (A + d)
//
// with e_k the three sides and alpha_k the three interior angles of each
// triangle (in the same order), R in [0, 180] the rotation angle of the polar
// decomposition of the affine map taking T0 onto T1, and A the sum of the two
// triangle areas. smooth_a is 0 unless both polygon angles lie strictly
// inside (0, 180) (decided with an exact orientation predicate): the triangle
// must be usable as a local frame.
//
// Two readings, documented in doc/interpolation.md:
// - The angle term of S is clamped at 0. The three angle differences can sum
//   to 360, which would make S, and a product of smooth_a, negative.
// - A depends on the units of the input (the paper's are pixels, d = 2). By
//   default (`Area_units::normalized`) areas are measured in units in which
//   the mean area of the two outlines is 10^4, the size of a 100 x 100 pixel
//   figure: smooth_a is then invariant to a uniform scaling of both inputs,
//   and the term keeps its paper role (near 1 for ordinary triangles, small
//   for slivers). `Area_units::input` uses the input units as they are.
//
// Kernel requirements: `Point_2`, `Orientation_2` (through the predicate
// kernel), `FT` convertible with `CGAL::to_double`.
#ifndef FUZZYMORPH_INTERPOLATION_ANGLE_SMOOTHNESS_H
#define FUZZYMORPH_INTERPOLATION_ANGLE_SMOOTHNESS_H

#include <fuzzymorph/exceptions.h>
#include <fuzzymorph/interpolation/morph_options.h>
#include <fuzzymorph/interpolation/polar_decomposition.h>
#include <fuzzymorph/polygon/internal/predicate_kernel.h>

#include <array>
#include <cmath>
#include <string>

namespace fuzzymorph {

/// Throws `Invalid_argument_error` unless the weights are finite,
/// non-negative, a + b + c = 1, w1 + w2 = 1 (within 1e-9) and d > 0.
inline void check_smoothness_weights(const Smoothness_weights& w) {
  const bool finite = std::isfinite(w.a) && std::isfinite(w.b) && std::isfinite(w.c) &&
                      std::isfinite(w.d) && std::isfinite(w.w1) && std::isfinite(w.w2);
  if (!finite || w.a < 0 || w.b < 0 || w.c < 0 || w.w1 < 0 || w.w2 < 0 || !(w.d > 0) ||
      std::abs(w.a + w.b + w.c - 1) > 1e-9 || std::abs(w.w1 + w.w2 - 1) > 1e-9)
    throw Invalid_argument_error(
        "smoothness weights need a, b, c >= 0 with a + b + c = 1, d > 0, and w1, w2 >= 0 with "
        "w1 + w2 = 1");
}

namespace internal {

struct Plain_triangle {
  std::array<std::array<double, 2>, 3> p;  // previous, vertex, next
};

inline double distance(const std::array<double, 2>& a, const std::array<double, 2>& b) {
  return std::hypot(a[0] - b[0], a[1] - b[1]);
}

/// Interior angle (degrees, [0, 180]) of a triangle at corner k.
inline double corner_angle(const Plain_triangle& t, int k) {
  const auto& o = t.p[k];
  const auto& u = t.p[(k + 1) % 3];
  const auto& v = t.p[(k + 2) % 3];
  const double ux = u[0] - o[0], uy = u[1] - o[1], vx = v[0] - o[0], vy = v[1] - o[1];
  return std::atan2(std::abs(ux * vy - uy * vx), ux * vx + uy * vy) * (180.0 / M_PI);
}

inline double triangle_area(const Plain_triangle& t) {
  const auto& a = t.p[0];
  const auto& b = t.p[1];
  const auto& c = t.p[2];
  return 0.5 * std::abs((b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]));
}

/// Linear part of the affine map taking triangle s onto triangle d.
inline Matrix_2 triangle_map(const Plain_triangle& s, const Plain_triangle& d) {
  const double u1x = s.p[0][0] - s.p[1][0], u1y = s.p[0][1] - s.p[1][1];
  const double u2x = s.p[2][0] - s.p[1][0], u2y = s.p[2][1] - s.p[1][1];
  const double v1x = d.p[0][0] - d.p[1][0], v1y = d.p[0][1] - d.p[1][1];
  const double v2x = d.p[2][0] - d.p[1][0], v2y = d.p[2][1] - d.p[1][1];
  const double det = u1x * u2y - u1y * u2x;
  return {{{(v1x * u2y - v2x * u1y) / det, (v2x * u1x - v1x * u2x) / det},
           {(v1y * u2y - v2y * u1y) / det, (v2y * u1x - v1y * u2x) / det}}};
}

/// smooth_a of two triangles already known to be convex corners (both
/// counter-clockwise); `area_scale` multiplies areas into the chosen units.
inline double angle_smoothness_of(const Plain_triangle& t0, const Plain_triangle& t1,
                                  const Smoothness_weights& w, double area_scale) {
  double edge_difference = 0, edge_sum = 0, angle_difference = 0;
  for (int k = 0; k < 3; ++k) {
    const double e0 = distance(t0.p[k], t0.p[(k + 1) % 3]);
    const double e1 = distance(t1.p[k], t1.p[(k + 1) % 3]);
    edge_difference += std::abs(e0 - e1);
    edge_sum += e0 + e1;
    angle_difference += std::abs(corner_angle(t0, k) - corner_angle(t1, k));
  }
  const double s = w.w1 * (1 - edge_difference / edge_sum) +
                   w.w2 * std::max(0.0, 1 - angle_difference / 180.0);
  const Matrix_2 map = triangle_map(t0, t1);
  // Convex corners of counter-clockwise rings give det > 0; a sliver may
  // round to det <= 0 and is no usable frame.
  if (!(map[0][0] * map[1][1] - map[0][1] * map[1][0] > 0)) return 0.0;
  const double r = std::abs(polar_decomposition(map).theta);
  const double area = (triangle_area(t0) + triangle_area(t1)) * area_scale;
  return w.a * s + w.b * (1 - r / 180.0) + w.c * area / (area + w.d);
}

}  // namespace internal

/// smooth_a of the corner (p0, v0, n0) against the corner (p1, v1, n1) of
/// counter-clockwise rings. `area_scale` converts areas into the units of
/// `w.area_units` (see `smoothness_area_scale`); 1 for input units.
template <class K>
double angle_smoothness(const typename K::Point_2& p0, const typename K::Point_2& v0,
                        const typename K::Point_2& n0, const typename K::Point_2& p1,
                        const typename K::Point_2& v1, const typename K::Point_2& n1,
                        const Smoothness_weights& w = {}, double area_scale = 1.0) {
  const auto convex = [](const auto& p, const auto& v, const auto& n) {
    return CGAL::orientation(internal::to_predicate_kernel<K>(p), internal::to_predicate_kernel<K>(v),
                             internal::to_predicate_kernel<K>(n)) == CGAL::LEFT_TURN;
  };
  if (!convex(p0, v0, n0) || !convex(p1, v1, n1)) return 0.0;
  const auto plain = [](const auto& p, const auto& v, const auto& n) {
    return internal::Plain_triangle{{{{CGAL::to_double(p.x()), CGAL::to_double(p.y())},
                                      {CGAL::to_double(v.x()), CGAL::to_double(v.y())},
                                      {CGAL::to_double(n.x()), CGAL::to_double(n.y())}}}};
  };
  return internal::angle_smoothness_of(plain(p0, v0, n0), plain(p1, v1, n1), w, area_scale);
}

/// The factor that converts input areas into the units of `units`, for
/// outlines of areas `area0` and `area1`.
inline double smoothness_area_scale(Area_units units, double area0, double area1) {
  if (units == Area_units::input) return 1.0;
  return 1e4 / (0.5 * (std::abs(area0) + std::abs(area1)));
}

}  // namespace fuzzymorph

#endif  // FUZZYMORPH_INTERPOLATION_ANGLE_SMOOTHNESS_H
