// intrinsic_in_between: the baseline of Sederberg, Gao, Wang and Mu, "2D
// shape blending: an intrinsic solution to the vertex path problem"
// (SIGGRAPH 1993). The in-between is built from interpolated intrinsic
// quantities instead of positions:
//
// 1. edge lengths L_k(t) = (1 - t) L1_k + t L2_k, and turning angles (the
//    signed exterior angle at each vertex, in (-pi, pi]) likewise;
// 2. one anchor edge turns by the shorter rotation from its source to its
//    target direction; the other directions follow by adding the turning
//    angles around the outline;
// 3. the edges so made do not close in general; the lengths are corrected by
//    S_k minimizing sum S_k^2 / W_k subject to closure, with the paper's
//    weights W_k = max(|L1_k - L2_k|, L_tol)^2, L_tol = 1e-4 max |L1_k - L2_k|
//    (uniform weights when no length changes): a 2 x 2 linear system;
// 4. the outline is placed with the mean of its points on the straight line
//    between the source's and the target's means.
//
// Zero-length edges (vertices repeated where several vertices of one outline
// share a partner) take the direction of the edge before them: they turn by
// 0 and the whole turn happens at the next real edge.
//
// A rigid motion stays rigid: the lengths and turning angles are constant,
// no correction is needed, and the outline turns by t times the rotation.
// The end frames are the given positions exactly.
#ifndef FUZZYMORPH_INTERPOLATION_INTRINSIC_IN_BETWEEN_H
#define FUZZYMORPH_INTERPOLATION_INTRINSIC_IN_BETWEEN_H

#include <fuzzymorph/exceptions.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <string>
#include <vector>

namespace fuzzymorph {
namespace internal {

inline double wrap_angle(double a) {
  constexpr double pi = 3.14159265358979323846;
  a = std::remainder(a, 2 * pi);  // [-pi, pi]
  return a <= -pi ? a + 2 * pi : a;
}

/// Edge lengths, directions (zero-length edges inherit the previous real
/// edge's) and turning angles of a closed sequence of points.
struct Intrinsic_outline {
  std::vector<double> length, direction, turning;
  std::array<double, 2> mean{0, 0};
  bool has_extent = false;  ///< false when all points coincide

  explicit Intrinsic_outline(const std::vector<std::array<double, 2>>& p) {
    const std::size_t n = p.size();
    length.resize(n);
    direction.assign(n, 0.0);
    turning.assign(n, 0.0);
    std::vector<bool> real(n);
    for (std::size_t k = 0; k < n; ++k) {
      const double dx = p[(k + 1) % n][0] - p[k][0], dy = p[(k + 1) % n][1] - p[k][1];
      length[k] = std::hypot(dx, dy);
      real[k] = length[k] > 0;
      direction[k] = real[k] ? std::atan2(dy, dx) : 0.0;
      mean[0] += p[k][0] / static_cast<double>(n);
      mean[1] += p[k][1] / static_cast<double>(n);
    }
    const auto first_real = std::find(real.begin(), real.end(), true);
    if (first_real == real.end()) return;  // all points coincide: no directions, no turns
    has_extent = true;
    const std::size_t f = static_cast<std::size_t>(first_real - real.begin());
    for (std::size_t s = 1; s < n; ++s) {
      const std::size_t k = (f + s) % n;
      if (!real[k]) direction[k] = direction[(k + n - 1) % n];
    }
    for (std::size_t k = 0; k < n; ++k) turning[k] = wrap_angle(direction[k] - direction[(k + n - 1) % n]);
  }
};

}  // namespace internal

/// Positions at t of the corresponding points `source[k]` -> `target[k]`
/// (same length >= 3, one per corresponding pair, both closed outlines in
/// the same orientation).
inline std::vector<std::array<double, 2>> intrinsic_in_between(const std::vector<std::array<double, 2>>& source,
                                                               const std::vector<std::array<double, 2>>& target,
                                                               double t) {
  if (source.size() != target.size() || source.size() < 3)
    throw Invalid_argument_error("intrinsic_in_between: needs two sequences of the same length >= 3, got " +
                                 std::to_string(source.size()) + " and " + std::to_string(target.size()));
  if (t == 0.0) return source;
  if (t == 1.0) return target;
  const internal::Intrinsic_outline a(source), b(target);
  if (!a.has_extent || !b.has_extent) throw Invalid_argument_error("intrinsic_in_between: all points coincide");
  const std::size_t n = source.size();

  // The anchor: the edge longest on both sides.
  std::size_t anchor = 0;
  for (std::size_t k = 1; k < n; ++k)
    if (std::min(a.length[k], b.length[k]) > std::min(a.length[anchor], b.length[anchor])) anchor = k;

  std::vector<double> length(n), direction(n);
  double max_change = 0;
  for (std::size_t k = 0; k < n; ++k) {
    length[k] = (1 - t) * a.length[k] + t * b.length[k];
    max_change = std::max(max_change, std::abs(a.length[k] - b.length[k]));
  }
  direction[anchor] =
      a.direction[anchor] + t * internal::wrap_angle(b.direction[anchor] - a.direction[anchor]);
  for (std::size_t s = 1; s < n; ++s) {
    const std::size_t k = (anchor + s) % n;
    direction[k] = direction[(k + n - 1) % n] + (1 - t) * a.turning[k] + t * b.turning[k];
  }

  // Closure: edges (L_k + S_k) u_k summing to zero, S_k = W_k (lambda . u_k).
  const double tolerance = 1e-4 * max_change;
  double m00 = 0, m01 = 0, m11 = 0, ex = 0, ey = 0;
  std::vector<double> weight(n), ux(n), uy(n);
  for (std::size_t k = 0; k < n; ++k) {
    ux[k] = std::cos(direction[k]);
    uy[k] = std::sin(direction[k]);
    const double w = max_change > 0 ? std::max(std::abs(a.length[k] - b.length[k]), tolerance) : 1.0;
    weight[k] = w * w;
    m00 += weight[k] * ux[k] * ux[k];
    m01 += weight[k] * ux[k] * uy[k];
    m11 += weight[k] * uy[k] * uy[k];
    ex += length[k] * ux[k];
    ey += length[k] * uy[k];
  }
  const double det = m00 * m11 - m01 * m01;
  if (det > 1e-300 && std::isfinite(det)) {
    const double lx = -(m11 * ex - m01 * ey) / det, ly = -(m00 * ey - m01 * ex) / det;
    for (std::size_t k = 0; k < n; ++k) length[k] += weight[k] * (lx * ux[k] + ly * uy[k]);
  }

  // Walk the edges from the anchor's start, then place the mean.
  std::vector<std::array<double, 2>> out(n);
  std::array<double, 2> z{0, 0}, sum{0, 0};
  for (std::size_t s = 0; s < n; ++s) {
    const std::size_t k = (anchor + s) % n;
    out[k] = z;
    sum[0] += z[0], sum[1] += z[1];
    z = {z[0] + length[k] * ux[k], z[1] + length[k] * uy[k]};
  }
  const std::array<double, 2> mean{(1 - t) * a.mean[0] + t * b.mean[0], (1 - t) * a.mean[1] + t * b.mean[1]};
  const double dx = mean[0] - sum[0] / static_cast<double>(n), dy = mean[1] - sum[1] / static_cast<double>(n);
  for (auto& p : out) p = {p[0] + dx, p[1] + dy};
  return out;
}

}  // namespace fuzzymorph

#endif  // FUZZYMORPH_INTERPOLATION_INTRINSIC_IN_BETWEEN_H
