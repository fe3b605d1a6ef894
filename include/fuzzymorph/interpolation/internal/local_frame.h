// The paper's local coordinates: a point X in the frame (B; A - B, C - B) of
// three control points is X = B + u (A - B) + v (C - B). (The paper writes
// them with unit axes and then divides by the axis lengths: these are its
// "normalized local coordinates".)
#ifndef FUZZYMORPH_INTERPOLATION_INTERNAL_LOCAL_FRAME_H
#define FUZZYMORPH_INTERPOLATION_INTERNAL_LOCAL_FRAME_H

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <vector>

namespace fuzzymorph {
namespace internal {

using Frame_point = std::array<double, 2>;
/// A, B, C in that order.
using Local_frame = std::array<Frame_point, 3>;

/// (u, v) of x in the frame; the frame's points must not be collinear.
inline std::array<double, 2> local_coordinates(const Frame_point& x, const Local_frame& f) {
  const double ax = f[0][0] - f[1][0], ay = f[0][1] - f[1][1];
  const double cx = f[2][0] - f[1][0], cy = f[2][1] - f[1][1];
  const double dx = x[0] - f[1][0], dy = x[1] - f[1][1];
  const double det = ax * cy - ay * cx;
  return {(dx * cy - dy * cx) / det, (ax * dy - ay * dx) / det};
}

/// The point with coordinates (u, v) in the frame.
inline Frame_point point_in_frame(double u, double v, const Local_frame& f) {
  return {f[1][0] + u * (f[0][0] - f[1][0]) + v * (f[2][0] - f[1][0]),
          f[1][1] + u * (f[0][1] - f[1][1]) + v * (f[2][1] - f[1][1])};
}

/// Signed area (positive counter-clockwise), summed about the first point.
inline double signed_area(const std::vector<Frame_point>& p) {
  const std::size_t n = p.size();
  double twice = 0;
  for (std::size_t k = 0; k < n; ++k) {
    const auto& a = p[k];
    const auto& b = p[(k + 1) % n];
    twice += (a[0] - p[0][0]) * (b[1] - p[0][1]) - (b[0] - p[0][0]) * (a[1] - p[0][1]);
  }
  return twice / 2;
}

/// The area centroid of a simple closed polygon (shoelace sums taken about
/// its first vertex, for precision far from the origin).
inline Frame_point area_centroid(const std::vector<Frame_point>& polygon) {
  const Frame_point o = polygon[0];
  double area2 = 0, cx = 0, cy = 0;
  const std::size_t n = polygon.size();
  for (std::size_t k = 0; k < n; ++k) {
    const Frame_point& p = polygon[k];
    const Frame_point& q = polygon[(k + 1) % n];
    const double px = p[0] - o[0], py = p[1] - o[1], qx = q[0] - o[0], qy = q[1] - o[1];
    const double cross = px * qy - qx * py;
    area2 += cross;
    cx += (px + qx) * cross;
    cy += (py + qy) * cross;
  }
  return {o[0] + cx / (3 * area2), o[1] + cy / (3 * area2)};
}

/// The rotation and shift that best take `moving` onto `fixed` (least
/// squares over corresponding points, the same count >= 1): x goes to
/// fixed_centroid + R(angle) (x - moving_centroid). `spread` is the largest
/// distance of a moving point from its centroid (0: no orientation to fit).
struct Rigid_fit {
  Frame_point moving_centroid{0, 0}, fixed_centroid{0, 0};
  double cos = 1, sin = 0, angle = 0, spread = 0;
};

inline Rigid_fit best_rigid_fit(const std::vector<Frame_point>& moving, const std::vector<Frame_point>& fixed) {
  Rigid_fit fit;
  const double n = static_cast<double>(moving.size());
  for (std::size_t k = 0; k < moving.size(); ++k)
    for (int i = 0; i < 2; ++i) {
      fit.moving_centroid[i] += moving[k][i] / n;
      fit.fixed_centroid[i] += fixed[k][i] / n;
    }
  double dot = 0, cross = 0;
  for (std::size_t k = 0; k < moving.size(); ++k) {
    const double mx = moving[k][0] - fit.moving_centroid[0], my = moving[k][1] - fit.moving_centroid[1];
    const double fx = fixed[k][0] - fit.fixed_centroid[0], fy = fixed[k][1] - fit.fixed_centroid[1];
    dot += mx * fx + my * fy;
    cross += mx * fy - my * fx;
    fit.spread = std::max(fit.spread, std::hypot(mx, my));
  }
  const double norm = std::hypot(dot, cross);
  if (norm > 0) {
    fit.cos = dot / norm;
    fit.sin = cross / norm;
    fit.angle = std::atan2(cross, dot);
  }
  return fit;
}

}  // namespace internal
}  // namespace fuzzymorph

#endif  // FUZZYMORPH_INTERPOLATION_INTERNAL_LOCAL_FRAME_H
