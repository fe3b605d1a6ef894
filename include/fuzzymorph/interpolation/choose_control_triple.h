// choose_control_triple: the three corresponding pairs whose affine map
// drives the morph (Zhang 1996, "Choosing affine transformation").
//
// smooth_t of a triple of pairs is the product of their smooth_a. The triple
// maximizing it is chosen among the valid ones: the three source vertices not
// collinear, nor the three target vertices, and both triples with the same
// orientation (otherwise the map reflects and the in-betweens pass through a
// degenerate polygon), and neither frame so thin that its sides, rounded to
// double, are parallel (the local coordinates would divide by zero). The
// pairs need not be adjacent.
//
// The search does not try all O(K^3) triples of the K pairs. Because smooth_t
// is a product of non-negative per-pair factors, the pairs are sorted by
// smooth_a once and the triples enumerated best-first with the bound
// s_a s_b s_c <= best: every loop stops as soon as no remaining triple can
// beat the best valid one. Valid triples are almost always among the first
// few, so the cost is that of the sort, O(K log K); the bound keeps the
// result exact whatever happens.
//
// Fallback, never silent: when no valid triple has smooth_t > 0 (for
// example when no pair of angles is convex on both sides), the triple with
// the largest frame is taken instead, maximizing min(area of the source
// triangle / source area, area of the target triangle / target area) over
// the valid triples of (at most) 48 pairs spread evenly along the
// correspondence; `rule` says so. Only when no valid triple exists at all
// does it throw `Invalid_argument_error`.
#ifndef FUZZYMORPH_INTERPOLATION_CHOOSE_CONTROL_TRIPLE_H
#define FUZZYMORPH_INTERPOLATION_CHOOSE_CONTROL_TRIPLE_H

#include <fuzzymorph/correspondence/Fuzzy_correspondence_2.h>
#include <fuzzymorph/exceptions.h>
#include <fuzzymorph/interpolation/angle_smoothness.h>
#include <fuzzymorph/interpolation/morph_options.h>
#include <fuzzymorph/polygon/internal/predicate_kernel.h>
#include <fuzzymorph/polygon/normalize_outline.h>

#include <CGAL/Polygon_2.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <numeric>
#include <string>
#include <vector>

namespace fuzzymorph {

struct Control_triple {
  /// Indices into the correspondence's pairs, ascending.
  std::array<std::size_t, 3> pair_index{0, 0, 0};
  /// The pairs themselves (input indices).
  std::array<Vertex_pair, 3> pairs{};
  /// smooth_a of each pair.
  std::array<double, 3> smoothness{0, 0, 0};
  /// smooth_t = the product of the three.
  double product = 0;
  Control_triple_rule rule = Control_triple_rule::smoothness;
};

namespace internal {

/// Per-pair data the triple search needs: smooth_a and both points.
template <class K>
struct Pair_frames {
  using P = Predicate_kernel<K>;
  std::vector<double> smoothness;
  std::vector<typename P::Point_2> source;
  std::vector<typename P::Point_2> target;

  /// Orientation of the source triple, if it equals the target's and is not
  /// collinear; COLLINEAR otherwise.
  CGAL::Orientation common_orientation(std::size_t a, std::size_t b, std::size_t c) const {
    const CGAL::Orientation s = CGAL::orientation(source[a], source[b], source[c]);
    if (s == CGAL::COLLINEAR) return CGAL::COLLINEAR;
    return CGAL::orientation(target[a], target[b], target[c]) == s ? s : CGAL::COLLINEAR;
  }
  bool is_valid(std::size_t a, std::size_t b, std::size_t c) const {
    return common_orientation(a, b, c) != CGAL::COLLINEAR && usable_in_double(source[a], source[b], source[c]) &&
           usable_in_double(target[a], target[b], target[c]);
  }

  /// True when the frame of p, q, r can carry local coordinates in double:
  /// whichever point is the base B, the determinant of the sides A - B and
  /// C - B, as the in-betweens compute it, exceeds its own rounding error.
  /// Exact orientation alone is not enough: sides of 1e86 that differ by 1e3
  /// round to the same vector, the determinant to 0, and the local
  /// coordinates and in-betweens came out NaN (found by fuzzing).
  static bool usable_in_double(const typename P::Point_2& p, const typename P::Point_2& q,
                               const typename P::Point_2& r) {
    const std::array<std::array<double, 2>, 3> v = {{{CGAL::to_double(p.x()), CGAL::to_double(p.y())},
                                                     {CGAL::to_double(q.x()), CGAL::to_double(q.y())},
                                                     {CGAL::to_double(r.x()), CGAL::to_double(r.y())}}};
    for (std::size_t k = 0; k < 3; ++k) {
      const auto &b = v[k], &a = v[(k + 1) % 3], &c = v[(k + 2) % 3];
      const double ax = a[0] - b[0], ay = a[1] - b[1], cx = c[0] - b[0], cy = c[1] - b[1];
      const double sides = std::hypot(ax, ay) * std::hypot(cx, cy);
      if (!(std::abs(ax * cy - ay * cx) > 8 * std::numeric_limits<double>::epsilon() * sides)) return false;
    }
    return true;
  }
};

template <class K>
Pair_frames<K> pair_frames(const Normalized_outline<K>& source, const Normalized_outline<K>& target,
                           const std::vector<Vertex_pair>& pairs, const Smoothness_weights& w) {
  check_smoothness_weights(w);
  const double scale = smoothness_area_scale(w.area_units, CGAL::to_double(source.polygon.area()),
                                             CGAL::to_double(target.polygon.area()));
  Pair_frames<K> frames;
  const std::size_t m = source.size(), n = target.size();
  for (const Vertex_pair& pair : pairs) {
    if (pair.source >= source.normalized_index.size() || pair.target >= target.normalized_index.size())
      throw Invalid_argument_error("a corresponding pair (" + std::to_string(pair.source) + ", " +
                                   std::to_string(pair.target) + ") is out of range");
    const std::size_t i = source.normalized_index[pair.source];
    const std::size_t j = target.normalized_index[pair.target];
    const auto& s = source.polygon;
    const auto& t = target.polygon;
    frames.smoothness.push_back(angle_smoothness<K>(s[(i + m - 1) % m], s[i], s[(i + 1) % m],
                                                    t[(j + n - 1) % n], t[j], t[(j + 1) % n], w,
                                                    scale));
    frames.source.push_back(to_predicate_kernel<K>(s[i]));
    frames.target.push_back(to_predicate_kernel<K>(t[j]));
  }
  return frames;
}

/// The best-first bounded search described in the file comment. Returns
/// false when no valid triple has a positive product.
template <class K>
bool best_smoothness_triple(const Pair_frames<K>& frames, std::array<std::size_t, 3>& best_triple,
                            double& best_product) {
  const std::vector<double>& s = frames.smoothness;
  std::vector<std::size_t> order;
  for (std::size_t k = 0; k < s.size(); ++k)
    if (s[k] > 0) order.push_back(k);
  // Best first; among equals, the earlier pair (deterministic).
  std::stable_sort(order.begin(), order.end(), [&](std::size_t x, std::size_t y) { return s[x] > s[y]; });
  const std::size_t count = order.size();
  best_product = 0;
  bool found = false;
  for (std::size_t a = 0; a + 2 < count; ++a) {
    if (s[order[a]] * s[order[a + 1]] * s[order[a + 2]] <= best_product) break;
    for (std::size_t b = a + 1; b + 1 < count; ++b) {
      if (s[order[a]] * s[order[b]] * s[order[b + 1]] <= best_product) break;
      for (std::size_t c = b + 1; c < count; ++c) {
        const double product = s[order[a]] * s[order[b]] * s[order[c]];
        if (product <= best_product) break;
        if (frames.is_valid(order[a], order[b], order[c])) {
          best_product = product;
          best_triple = {order[a], order[b], order[c]};
          found = true;
          break;  // later c only score lower
        }
      }
    }
  }
  return found;
}

template <class K>
bool largest_frame_triple(const Pair_frames<K>& frames, double source_area, double target_area,
                          std::array<std::size_t, 3>& best_triple) {
  const std::size_t k = frames.source.size();
  const std::size_t count = std::min<std::size_t>(k, 48);
  std::vector<std::size_t> candidates;
  for (std::size_t q = 0; q < count; ++q) candidates.push_back(q * k / count);
  const auto area = [](const auto& a, const auto& b, const auto& c) {
    return std::abs(CGAL::to_double(CGAL::area(a, b, c)));
  };
  double best = -1;
  for (std::size_t x = 0; x < count; ++x)
    for (std::size_t y = x + 1; y < count; ++y)
      for (std::size_t z = y + 1; z < count; ++z) {
        const std::size_t a = candidates[x], b = candidates[y], c = candidates[z];
        if (!frames.is_valid(a, b, c)) continue;
        const double size = std::min(area(frames.source[a], frames.source[b], frames.source[c]) / source_area,
                                     area(frames.target[a], frames.target[b], frames.target[c]) / target_area);
        if (size > best) {
          best = size;
          best_triple = {a, b, c};
        }
      }
  return best >= 0;
}

template <class K>
Control_triple make_control_triple(const Pair_frames<K>& frames, const std::vector<Vertex_pair>& pairs,
                                   std::array<std::size_t, 3> triple, Control_triple_rule rule) {
  std::sort(triple.begin(), triple.end());
  Control_triple result;
  result.pair_index = triple;
  result.rule = rule;
  result.product = 1;
  for (int k = 0; k < 3; ++k) {
    result.pairs[k] = pairs[triple[k]];
    result.smoothness[k] = frames.smoothness[triple[k]];
    result.product *= result.smoothness[k];
  }
  return result;
}

}  // namespace internal

/// The control triple of a correspondence between normalized outlines.
template <class K>
Control_triple choose_control_triple(const Normalized_outline<K>& source,
                                     const Normalized_outline<K>& target,
                                     const std::vector<Vertex_pair>& pairs,
                                     const Smoothness_weights& weights = {}) {
  const internal::Pair_frames<K> frames = internal::pair_frames(source, target, pairs, weights);
  std::array<std::size_t, 3> triple{};
  double product = 0;
  if (internal::best_smoothness_triple(frames, triple, product))
    return internal::make_control_triple(frames, pairs, triple, Control_triple_rule::smoothness);
  if (internal::largest_frame_triple(frames, std::abs(CGAL::to_double(source.polygon.area())),
                                     std::abs(CGAL::to_double(target.polygon.area())), triple))
    return internal::make_control_triple(frames, pairs, triple, Control_triple_rule::largest_frame);
  throw Invalid_argument_error(
      "no three corresponding pairs form a frame (non-collinear on both sides, same orientation, and not so "
      "thin that double rounding makes them collinear)");
}

/// The same for outlines as given (validated and normalized here).
template <class K>
Control_triple choose_control_triple(const CGAL::Polygon_2<K>& source, const CGAL::Polygon_2<K>& target,
                                     const std::vector<Vertex_pair>& pairs,
                                     const Smoothness_weights& weights = {}) {
  return choose_control_triple(normalize_outline(source), normalize_outline(target), pairs, weights);
}

namespace internal {

/// Test oracle: every triple of pairs, O(K^3). The best product among valid
/// triples, 0 when there is none.
template <class K>
double exhaustive_best_product(const Pair_frames<K>& frames) {
  const std::size_t k = frames.smoothness.size();
  double best = 0;
  for (std::size_t a = 0; a < k; ++a)
    for (std::size_t b = a + 1; b < k; ++b)
      for (std::size_t c = b + 1; c < k; ++c) {
        const double product = frames.smoothness[a] * frames.smoothness[b] * frames.smoothness[c];
        if (product > best && frames.is_valid(a, b, c)) best = product;
      }
  return best;
}

}  // namespace internal

}  // namespace fuzzymorph

#endif  // FUZZYMORPH_INTERPOLATION_CHOOSE_CONTROL_TRIPLE_H
