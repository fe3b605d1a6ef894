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
// 3. the edges so made do not close in general. `Intrinsic_closure` says
//    what is corrected to close them:
//    - `lengths`, as published: the lengths, by S_k minimizing
//      sum S_k^2 / W_k subject to closure, with the paper's weights
//      W_k = max(|L1_k - L2_k|, L_tol)^2, L_tol = 1e-4 max |L1_k - L2_k|
//      (uniform weights when no length changes): a 2 x 2 linear system;
//    - `lengths_and_angles`: the lengths and the turning angles together,
//      each in proportion to how much it changes between the outlines (see
//      `internal::Lengths_and_angles_closure`). With lengths only, short
//      edges that barely change still take their share of a correction
//      along their direction, and fold over; sharing it with the angles
//      keeps every quantity close to its blend;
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
#include <fuzzymorph/interpolation/morph_options.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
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

/// The blended intrinsic quantities at t, walked from the anchor edge:
/// position s of every array is edge (anchor + s) mod n, and turning[s] is the
/// turn at that edge's start (turning[0], at the anchor, is implied by the
/// others).
struct Intrinsic_blend {
  std::size_t anchor = 0;
  double anchor_direction = 0;
  std::vector<double> length, turning;
  std::vector<double> length_change, turning_change;  // |target - source|
  std::array<double, 2> mean{0, 0};
};

inline Intrinsic_blend blend_intrinsic(const Intrinsic_outline& a, const Intrinsic_outline& b, double t) {
  const std::size_t n = a.length.size();
  Intrinsic_blend blend;
  // The anchor: the edge longest on both sides.
  for (std::size_t k = 1; k < n; ++k)
    if (std::min(a.length[k], b.length[k]) > std::min(a.length[blend.anchor], b.length[blend.anchor]))
      blend.anchor = k;
  const std::size_t anchor = blend.anchor;
  blend.anchor_direction = a.direction[anchor] + t * wrap_angle(b.direction[anchor] - a.direction[anchor]);
  blend.length.resize(n);
  blend.turning.resize(n);
  blend.length_change.resize(n);
  blend.turning_change.resize(n);
  for (std::size_t s = 0; s < n; ++s) {
    const std::size_t k = (anchor + s) % n;
    blend.length[s] = (1 - t) * a.length[k] + t * b.length[k];
    blend.turning[s] = (1 - t) * a.turning[k] + t * b.turning[k];
    blend.length_change[s] = std::abs(a.length[k] - b.length[k]);
    blend.turning_change[s] = std::abs(a.turning[k] - b.turning[k]);
  }
  blend.mean = {(1 - t) * a.mean[0] + t * b.mean[0], (1 - t) * a.mean[1] + t * b.mean[1]};
  return blend;
}

/// Points of the outline walked from the anchor with these lengths and
/// directions, placed with their mean at `mean`, in the input's order.
inline std::vector<std::array<double, 2>> place_walk(const Intrinsic_blend& blend, const std::vector<double>& length,
                                                     const std::vector<double>& direction) {
  const std::size_t n = length.size();
  std::vector<std::array<double, 2>> out(n);
  std::array<double, 2> z{0, 0}, sum{0, 0};
  for (std::size_t s = 0; s < n; ++s) {
    out[(blend.anchor + s) % n] = z;
    sum[0] += z[0], sum[1] += z[1];
    z = {z[0] + length[s] * std::cos(direction[s]), z[1] + length[s] * std::sin(direction[s])};
  }
  const double dx = blend.mean[0] - sum[0] / static_cast<double>(n), dy = blend.mean[1] - sum[1] / static_cast<double>(n);
  for (auto& p : out) p = {p[0] + dx, p[1] + dy};
  return out;
}

/// Sederberg et al.'s closure: lengths corrected by S_k minimizing
/// sum S_k^2 / W_k subject to closure, W_k = max(|L1_k - L2_k|, L_tol)^2,
/// L_tol = 1e-4 max |L1_k - L2_k| (uniform weights when no length changes):
/// a 2 x 2 linear system.
inline std::vector<std::array<double, 2>> close_by_lengths(const Intrinsic_blend& blend) {
  const std::size_t n = blend.length.size();
  std::vector<double> length = blend.length, direction(n);
  double max_change = 0;
  for (double c : blend.length_change) max_change = std::max(max_change, c);
  direction[0] = blend.anchor_direction;
  for (std::size_t s = 1; s < n; ++s) direction[s] = direction[s - 1] + blend.turning[s];
  const double tolerance = 1e-4 * max_change;
  double m00 = 0, m01 = 0, m11 = 0, ex = 0, ey = 0;
  std::vector<double> weight(n), ux(n), uy(n);
  for (std::size_t s = 0; s < n; ++s) {
    ux[s] = std::cos(direction[s]);
    uy[s] = std::sin(direction[s]);
    const double w = max_change > 0 ? std::max(blend.length_change[s], tolerance) : 1.0;
    weight[s] = w * w;
    m00 += weight[s] * ux[s] * ux[s];
    m01 += weight[s] * ux[s] * uy[s];
    m11 += weight[s] * uy[s] * uy[s];
    ex += length[s] * ux[s];
    ey += length[s] * uy[s];
  }
  const double det = m00 * m11 - m01 * m01;
  if (det > 1e-300 && std::isfinite(det)) {
    const double lx = -(m11 * ex - m01 * ey) / det, ly = -(m00 * ey - m01 * ex) / det;
    for (std::size_t s = 0; s < n; ++s) length[s] += weight[s] * (lx * ux[s] + ly * uy[s]);
  }
  return place_walk(blend, length, direction);
}

/// The closure of `Intrinsic_closure::lengths_and_angles`: the lengths L_s and
/// the turns theta_s (s >= 1; the anchor's turn follows from them) nearest to
/// their blends in sum (dL_s / (L_bar W_s))^2 + sum (dtheta_s / V_s)^2,
/// subject to closure and to the total turn of the blend.
///
/// W_s and V_s are the changes |L1 - L2| / L_bar and |theta1 - theta2|, at
/// least their means over the outline (and 1e-4 of the largest): what changes
/// between the outlines absorbs most of the correction, and nothing is held
/// rigid against it. L_bar is the mean blended length, which makes lengths
/// and angles comparable.
///
/// The closure is not linear in the angles: each step goes to the nearest
/// point to the blend on the constraints linearized at the current point,
/// O(n), with the step halved while it does not reduce the residuals.
class Lengths_and_angles_closure {
public:
  explicit Lengths_and_angles_closure(const Intrinsic_blend& blend)
      : blend_(blend), n_(blend.length.size()), length_(blend.length), turning_(blend.turning), direction_(n_),
        unit_(n_), p_(n_ + 1), next_length_(n_), next_turning_(n_), trial_length_(n_), trial_turning_(n_) {
    double mean_length = 0, mean_length_change = 0, mean_turning_change = 0;
    for (std::size_t s = 0; s < n_; ++s) {
      mean_length += blend.length[s] / static_cast<double>(n_);
      mean_length_change += blend.length_change[s] / static_cast<double>(n_);
      mean_turning_change += blend.turning_change[s] / static_cast<double>(n_);
      perimeter_ += blend.length[s];
    }
    double largest = 0;
    for (std::size_t s = 0; s < n_; ++s)
      largest = std::max({largest, blend.length_change[s] / mean_length, s > 0 ? blend.turning_change[s] : 0.0});
    const double floor = largest > 0 ? 1e-4 * largest : 1.0;
    length_variance_.resize(n_);
    turning_variance_.assign(n_, 0.0);
    for (std::size_t s = 0; s < n_; ++s) {
      const double w = std::max(std::max(blend.length_change[s], mean_length_change) / mean_length, floor);
      length_variance_[s] = w * w * mean_length * mean_length;
      if (s > 0) {
        const double v = std::max({blend.turning_change[s], mean_turning_change, floor});
        turning_variance_[s] = v * v;
      }
    }
  }

  /// The closed outline, or no points when the steps do not converge.
  std::vector<std::array<double, 2>> close() {
    if (!(perimeter_ > 0) || !std::isfinite(perimeter_)) return {};
    std::array<double, 3> residual = evaluate(length_, turning_);
    for (int iteration = 0; iteration < 100; ++iteration) {
      if (std::abs(residual[0]) <= 1e-13 * perimeter_ && std::abs(residual[1]) <= 1e-13 * perimeter_ &&
          std::abs(residual[2]) <= 1e-13)
        return place_walk(blend_, length_, direction_);
      // The step goes to base + V J^T lambda with J V J^T lambda =
      // J (x - base) - r. base = the blend gives the nearest point to it on
      // the linearized constraints; those steps converge linearly, so once
      // the residuals are tiny (or after many steps) steps from the current
      // point (base = x) finish the closure quadratically.
      const double current = merit(residual);
      const bool from_current = current < 1e-22 || iteration >= 60;
      const std::vector<double>& base_length = from_current ? length_ : blend_.length;
      const std::vector<double>& base_turning = from_current ? turning_ : blend_.turning;
      std::array<std::array<double, 4>, 3> m{};  // J V J^T | J (x - base) - r
      const auto accumulate = [&](const std::array<double, 3>& j, double variance, double deviation) {
        for (std::size_t r = 0; r < 3; ++r) {
          m[r][3] += j[r] * deviation;
          for (std::size_t c = 0; c < 3; ++c) m[r][c] += variance * j[r] * j[c];
        }
      };
      for (std::size_t s = 0; s < n_; ++s) {
        accumulate(row(s, true), length_variance_[s], length_[s] - base_length[s]);
        if (s > 0) accumulate(row(s, false), turning_variance_[s], turning_[s] - base_turning[s]);
      }
      for (std::size_t r = 0; r < 3; ++r) m[r][3] -= residual[r];
      std::array<double, 3> lambda{};
      if (!solve_3x3(m, lambda)) return {};
      const auto step = [&](const std::array<double, 3>& j) { return j[0] * lambda[0] + j[1] * lambda[1] + j[2] * lambda[2]; };
      for (std::size_t s = 0; s < n_; ++s) {
        next_length_[s] = base_length[s] + length_variance_[s] * step(row(s, true));
        next_turning_[s] = s > 0 ? base_turning[s] + turning_variance_[s] * step(row(s, false)) : turning_[s];
      }
      // Far from the solution the linearization overshoots: halve the step
      // until the residuals shrink.
      bool improved = false;
      for (double fraction = 1; fraction > 1e-6 && !improved; fraction /= 2) {
        for (std::size_t s = 0; s < n_; ++s) {
          trial_length_[s] = length_[s] + fraction * (next_length_[s] - length_[s]);
          trial_turning_[s] = turning_[s] + fraction * (next_turning_[s] - turning_[s]);
        }
        const std::array<double, 3> trial = evaluate(trial_length_, trial_turning_);
        if (merit(trial) < current) {
          residual = trial;
          length_.swap(trial_length_);
          turning_.swap(trial_turning_);
          improved = true;
        }
      }
      if (!improved) return {};
    }
    return {};
  }

private:
  /// Walks the outline (directions, their unit vectors, and points
  /// P_0 = 0 .. P_n: the state `row` reads) and returns the
  /// residuals: the gap P_n - P_0 and the total turn's departure from the
  /// blend's.
  std::array<double, 3> evaluate(const std::vector<double>& lengths, const std::vector<double>& turns) {
    direction_[0] = blend_.anchor_direction;
    for (std::size_t s = 1; s < n_; ++s) direction_[s] = direction_[s - 1] + turns[s];
    p_[0] = {0, 0};
    double turn_residual = 0;
    for (std::size_t s = 0; s < n_; ++s) {
      unit_[s] = {std::cos(direction_[s]), std::sin(direction_[s])};
      p_[s + 1] = {p_[s][0] + lengths[s] * unit_[s][0], p_[s][1] + lengths[s] * unit_[s][1]};
      if (s > 0) turn_residual += turns[s] - blend_.turning[s];
    }
    return {p_[n_][0], p_[n_][1], turn_residual};
  }

  double merit(const std::array<double, 3>& r) const {
    const double v = (r[0] / perimeter_) * (r[0] / perimeter_) + (r[1] / perimeter_) * (r[1] / perimeter_) + r[2] * r[2];
    return std::isfinite(v) ? v : std::numeric_limits<double>::infinity();
  }

  /// Row s of the Jacobian J at the current walk, against the length
  /// (`is_length`) or the turn at position s: dP_n/dL_s = u_s,
  /// dP_n/dtheta_s = (P_n - P_s)^perp, d(total turn)/dtheta_s = 1.
  std::array<double, 3> row(std::size_t s, bool is_length) const {
    if (is_length) return {unit_[s][0], unit_[s][1], 0.0};
    return {-(p_[n_][1] - p_[s][1]), p_[n_][0] - p_[s][0], 1.0};
  }

  /// Solves the 3 x 3 system [m | rhs] by elimination with partial pivoting;
  /// false when it is singular.
  static bool solve_3x3(std::array<std::array<double, 4>, 3> m, std::array<double, 3>& x) {
    const double scale = std::max({std::abs(m[0][0]), std::abs(m[1][1]), std::abs(m[2][2])});
    if (!(scale > 0) || !std::isfinite(scale)) return false;
    for (std::size_t c = 0; c < 3; ++c) {
      std::size_t pivot = c;
      for (std::size_t r = c + 1; r < 3; ++r)
        if (std::abs(m[r][c]) > std::abs(m[pivot][c])) pivot = r;
      if (!(std::abs(m[pivot][c]) > 1e-14 * scale)) return false;
      std::swap(m[c], m[pivot]);
      for (std::size_t r = c + 1; r < 3; ++r) {
        const double f = m[r][c] / m[c][c];
        for (std::size_t k = c; k < 4; ++k) m[r][k] -= f * m[c][k];
      }
    }
    for (std::size_t c = 3; c-- > 0;) {
      double v = m[c][3];
      for (std::size_t k = c + 1; k < 3; ++k) v -= m[c][k] * x[k];
      x[c] = v / m[c][c];
    }
    return true;
  }

  const Intrinsic_blend& blend_;
  std::size_t n_;
  double perimeter_ = 0;
  std::vector<double> length_variance_, turning_variance_;
  std::vector<double> length_, turning_, direction_;
  std::vector<std::array<double, 2>> unit_, p_;
  std::vector<double> next_length_, next_turning_, trial_length_, trial_turning_;
};

}  // namespace internal

namespace internal {

/// `intrinsic_in_between` of two outlines whose intrinsic quantities are
/// given, at t other than 0 and 1: they do not depend on t, so a caller making
/// many frames of one pair computes them once (each costs an atan2 and a hypot
/// per edge, a third of a frame's cost at 2,000 points).
inline std::vector<std::array<double, 2>> intrinsic_in_between(const Intrinsic_outline& a, const Intrinsic_outline& b,
                                                               double t, Intrinsic_closure closure) {
  if (a.length.size() != b.length.size() || a.length.size() < 3)
    throw Invalid_argument_error("intrinsic_in_between: needs two sequences of the same length >= 3, got " +
                                 std::to_string(a.length.size()) + " and " + std::to_string(b.length.size()));
  if (!a.has_extent || !b.has_extent) throw Invalid_argument_error("intrinsic_in_between: all points coincide");
  const Intrinsic_blend blend = blend_intrinsic(a, b, t);
  if (closure == Intrinsic_closure::lengths_and_angles) {
    std::vector<std::array<double, 2>> closed = Lengths_and_angles_closure(blend).close();
    if (!closed.empty()) return closed;
  }
  return close_by_lengths(blend);
}

}  // namespace internal

/// Positions at t of the corresponding points `source[k]` -> `target[k]`
/// (same length >= 3, one per corresponding pair, both closed outlines in
/// the same orientation), closed as `closure` says. Where the steps of
/// `lengths_and_angles` do not converge (a blend far from any closed
/// outline), the published closure is used.
inline std::vector<std::array<double, 2>> intrinsic_in_between(const std::vector<std::array<double, 2>>& source,
                                                               const std::vector<std::array<double, 2>>& target,
                                                               double t,
                                                               Intrinsic_closure closure = Intrinsic_closure::lengths) {
  if (source.size() != target.size() || source.size() < 3)
    throw Invalid_argument_error("intrinsic_in_between: needs two sequences of the same length >= 3, got " +
                                 std::to_string(source.size()) + " and " + std::to_string(target.size()));
  if (t == 0.0) return source;
  if (t == 1.0) return target;
  return internal::intrinsic_in_between(internal::Intrinsic_outline(source), internal::Intrinsic_outline(target), t,
                                        closure);
}

}  // namespace fuzzymorph

#endif  // FUZZYMORPH_INTERPOLATION_INTRINSIC_IN_BETWEEN_H
