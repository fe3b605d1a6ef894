// choose_key_points: the key points of a curved outline when the user gives
// none. The key points form the polygon on which the fuzzy correspondence
// and the control triple are computed (Zhang 1996, "In-betweening of curved
// shapes"), so they should be what a person would mark: the corners, and on
// smooth stretches the points where the outline bends most.
//
// 1. Corners: segment joints where the tangent turns by more than
//    `corner_angle` degrees. On a polygon these are its vertices that are not
//    (nearly) straight.
// 2. Every stretch between consecutive key points that turns by more than
//    `max_turning` degrees in total (measured on the flattened outline) is
//    split, recursively: at its point of largest curvature within the middle
//    half of its turning when that curvature stands out (more than 5 % above
//    the stretch's mean), otherwise (a circle) where half its turning is
//    reached. An outline without corners starts from its point of largest
//    curvature, or from its first point when the curvature is flat.
// 3. Until there are `minimum` key points, the stretch that turns most (the
//    longest, when none turns) is split where half its turning (length) is
//    reached.
// Curvature is measured on the flattened outline: the turning angle at a
// point over the mean length of its two chords, which approaches the true
// curvature as the tolerance shrinks and is defined for polygons as well.
#ifndef FUZZYMORPH_CURVE_CHOOSE_KEY_POINTS_H
#define FUZZYMORPH_CURVE_CHOOSE_KEY_POINTS_H

#include <fuzzymorph/curve/Curved_outline_2.h>
#include <fuzzymorph/curve/curve_morph_options.h>
#include <fuzzymorph/curve/flatten_curve.h>
#include <fuzzymorph/exceptions.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <optional>
#include <set>
#include <vector>

namespace fuzzymorph {

namespace internal {

/// Turning angle (radians, signed, left positive) and chord lengths at each
/// point of a closed polyline.
struct Polyline_turning {
  std::vector<double> turn;
  std::vector<double> curvature;  // |turn| over the mean adjacent chord length
  std::vector<double> chord;      // chord k runs from point k to k + 1
};

inline Polyline_turning polyline_turning(const std::vector<Plane_point>& p) {
  const std::size_t n = p.size();
  Polyline_turning r;
  r.turn.assign(n, 0);
  r.curvature.assign(n, 0);
  r.chord.assign(n, 0);
  for (std::size_t k = 0; k < n; ++k) {
    const Plane_point& a = p[k];
    const Plane_point& b = p[(k + 1) % n];
    r.chord[k] = std::hypot(b[0] - a[0], b[1] - a[1]);
  }
  for (std::size_t k = 0; k < n; ++k) {
    const Plane_point& a = p[(k + n - 1) % n];
    const Plane_point& b = p[k];
    const Plane_point& c = p[(k + 1) % n];
    const double ux = b[0] - a[0], uy = b[1] - a[1], vx = c[0] - b[0], vy = c[1] - b[1];
    if ((ux == 0 && uy == 0) || (vx == 0 && vy == 0)) continue;
    r.turn[k] = std::atan2(ux * vy - uy * vx, ux * vx + uy * vy);
    const double mean = 0.5 * (r.chord[(k + n - 1) % n] + r.chord[k]);
    r.curvature[k] = mean > 0 ? std::abs(r.turn[k]) / mean : 0;
  }
  return r;
}

/// Angle (radians, in [0, pi]) between the tangents on either side of the
/// joint at the start of segment `k`.
inline double joint_angle(const Curved_outline_2& outline, std::size_t k) {
  const std::size_t n = outline.size();
  const Plane_point in = outline.segments[(k + n - 1) % n].tangent_at(1.0);
  const Plane_point out = outline.segments[k].tangent_at(0.0);
  return std::abs(std::atan2(in[0] * out[1] - in[1] * out[0], in[0] * out[0] + in[1] * out[1]));
}

/// Splits stretches between sorted key points (indices into the polyline).
class Key_point_splitter {
public:
  Key_point_splitter(const std::vector<Plane_point>& points, std::set<std::size_t> keys)
      : n_(points.size()), turning_(polyline_turning(points)), keys_(std::move(keys)) {}

  const std::set<std::size_t>& keys() const { return keys_; }
  const Polyline_turning& turning() const { return turning_; }

  /// The interior points of the stretch starting at key `a` (cyclic), its
  /// total |turning| and length.
  struct Stretch {
    std::size_t first = 0, count = 0;  // interior points first .. first + count - 1 (mod n)
    double turning = 0, length = 0;
  };

  std::vector<Stretch> stretches() const {
    std::vector<Stretch> result;
    if (keys_.empty()) return result;
    for (auto it = keys_.begin(); it != keys_.end(); ++it) {
      auto next = std::next(it);
      const std::size_t a = *it, b = next == keys_.end() ? *keys_.begin() + n_ : *next;
      Stretch s;
      s.first = (a + 1) % n_;
      s.count = b - a - 1;
      for (std::size_t k = a; k < b; ++k) {
        s.length += turning_.chord[k % n_];
        if (k > a) s.turning += std::abs(turning_.turn[k % n_]);
      }
      result.push_back(s);
    }
    return result;
  }

  /// Where to split `s`: its most curved point in the middle half of its
  /// turning when that stands out, else where half the turning is reached.
  std::optional<std::size_t> split_point(const Stretch& s) const {
    if (s.count == 0) return std::nullopt;
    if (!(s.turning > 0)) return (s.first + s.count / 2) % n_;
    const double mean = s.turning / s.length;
    double before = 0, best = -1;
    std::size_t best_point = s.first, half_point = s.first;
    bool half_found = false;
    for (std::size_t k = 0; k < s.count; ++k) {
      const std::size_t p = (s.first + k) % n_;
      const double after = before + std::abs(turning_.turn[p]);
      if (!half_found && after >= 0.5 * s.turning) half_point = p, half_found = true;
      if (before <= 0.75 * s.turning && after >= 0.25 * s.turning && turning_.curvature[p] > best)
        best = turning_.curvature[p], best_point = p;
      before = after;
    }
    return best > 1.05 * mean ? best_point : half_point;
  }

  void add(std::size_t p) { keys_.insert(p); }

private:
  std::size_t n_;
  Polyline_turning turning_;
  std::set<std::size_t> keys_;
};

}  // namespace internal

/// Indices into `flattened.points` of the key points, ascending (see the file
/// comment). `flattened` must be the flattening of `outline`.
inline std::vector<std::size_t> choose_key_points(const Curved_outline_2& outline, const Flattened_curve& flattened,
                                                  const Key_point_options& options = {}) {
  const std::size_t n = flattened.points.size();
  if (n < 3) throw Invalid_outline_error(Outline_defect::too_few_vertices, "the outline has fewer than 3 points");
  if (!(options.corner_angle >= 0 && options.corner_angle <= 180) ||
      !(options.max_turning > 0 && options.max_turning <= 360))
    throw Invalid_argument_error("key point angles must lie in [0, 180] (corner) and (0, 360] (turning)");
  const double corner = options.corner_angle * M_PI / 180, max_turning = options.max_turning * M_PI / 180;

  std::set<std::size_t> corners;
  for (std::size_t p = 0; p < n; ++p)
    if (flattened.locations[p].u == 0.0 && internal::joint_angle(outline, flattened.locations[p].segment) > corner)
      corners.insert(p);
  internal::Key_point_splitter splitter(flattened.points, corners);
  if (corners.empty()) {
    const auto& curvature = splitter.turning().curvature;
    const std::size_t most = static_cast<std::size_t>(
        std::max_element(curvature.begin(), curvature.end()) - curvature.begin());
    double turning = 0, length = 0;
    for (std::size_t p = 0; p < n; ++p)
      turning += std::abs(splitter.turning().turn[p]), length += splitter.turning().chord[p];
    splitter.add(curvature[most] > 1.05 * turning / length ? most : 0);
  }
  for (bool changed = true; changed;) {
    changed = false;
    for (const auto& s : splitter.stretches())
      if (s.turning > max_turning)
        if (const auto p = splitter.split_point(s)) splitter.add(*p), changed = true;
  }
  while (splitter.keys().size() < options.minimum) {
    const auto stretches = splitter.stretches();
    const auto widest = std::max_element(stretches.begin(), stretches.end(), [](const auto& a, const auto& b) {
      return a.turning != b.turning ? a.turning < b.turning : a.length < b.length;
    });
    const auto p = widest == stretches.end() ? std::nullopt : splitter.split_point(*widest);
    if (!p) break;
    splitter.add(*p);
  }
  return {splitter.keys().begin(), splitter.keys().end()};
}

}  // namespace fuzzymorph

#endif  // FUZZYMORPH_CURVE_CHOOSE_KEY_POINTS_H
