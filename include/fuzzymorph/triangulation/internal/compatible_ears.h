// Steiner-free and one-Steiner-point steps of the compatible triangulation
// (fuzzymorph/triangulation/compatible_triangulation.h): compatible ear
// clipping, a search for a diagonal valid in both polygons, and a point in the
// kernel of a star-shaped polygon. All decisions are exact (Epick on the
// stored doubles).
#ifndef FUZZYMORPH_TRIANGULATION_INTERNAL_COMPATIBLE_EARS_H
#define FUZZYMORPH_TRIANGULATION_INTERNAL_COMPATIBLE_EARS_H

#include <fuzzymorph/triangulation/internal/polygon_pieces.h>
#include <fuzzymorph/triangulation/internal/triangulation_geometry.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <optional>
#include <queue>
#include <tuple>
#include <utility>
#include <vector>

namespace fuzzymorph {
namespace internal {

/// Ears with a smaller angle (radians, worst of the two polygons), or whose
/// new diagonal makes a smaller angle with the edge before or after it, are
/// left.
constexpr double ct_min_ear_angle = 1e-6;

/// Triangles cut off by compatible ear clipping (global indices) and what is
/// left (global indices in ring order; empty when all was triangulated).
struct Ct_ear_result {
  std::vector<Ct_triangle> triangles;
  std::vector<std::size_t> remainder;
};

/// Compatible ear clipping of the polygon pair `cycle` (indices into `source`
/// and `target`): repeatedly cuts off a vertex v whose ear (u, v, w) is
/// strictly convex in both polygons and contains, in both, no other vertex of
/// the current polygon in the closed triangle (a vertex on the new diagonal u-w
/// would make the rest non-simple). Then u-w is a diagonal of both, and the
/// rest stays a pair of simple counter-clockwise polygons. The ear with the
/// largest smallest angle (worst of the two) goes first. Ears thinner than
/// ct_min_ear_angle are not cut: along an almost straight chain (points a
/// rounding error off a line) they would leave needles behind, where the
/// Steiner points a later step needs may have no representable position.
///
/// Only vertices that are not strictly convex can lie in an ear (a vertex in
/// the triangle implies a reflex one there, as in FIST and earcut), and
/// vertices only turn from reflex to convex as ears are cut, so each vertex is
/// tested against the current reflex vertices; a vertex blocked by a reflex
/// vertex r is tested again when r is cut or turns convex.
inline Ct_ear_result ct_clip_compatible_ears(const std::vector<Ct_point>& source,
                                             const std::vector<Ct_point>& target,
                                             const std::vector<std::size_t>& cycle) {
  const std::size_t k = cycle.size();
  std::array<std::vector<Ct_point>, 2> p;
  for (std::size_t i = 0; i < k; ++i) p[0].push_back(source[cycle[i]]), p[1].push_back(target[cycle[i]]);
  std::vector<std::size_t> prev(k), next(k);
  for (std::size_t i = 0; i < k; ++i) prev[i] = (i + k - 1) % k, next[i] = (i + 1) % k;
  std::vector<char> alive(k, 1);
  std::array<std::vector<char>, 2> reflex;
  std::array<std::vector<std::size_t>, 2> reflex_list;
  std::array<std::size_t, 2> reflex_count{0, 0};
  const auto is_convex = [&](std::size_t e, std::size_t i) {
    return ct_left_turn(p[e][prev[i]], p[e][i], p[e][next[i]]);
  };
  for (std::size_t e = 0; e < 2; ++e) {
    reflex[e].assign(k, 0);
    for (std::size_t i = 0; i < k; ++i)
      if (!is_convex(e, i)) reflex[e][i] = 1, reflex_list[e].push_back(i), ++reflex_count[e];
  }
  std::vector<std::vector<std::size_t>> blocked(k);
  std::vector<unsigned> stamp(k, 0);
  std::priority_queue<std::tuple<double, std::size_t, unsigned>> ears;
  const std::array<double, 2> min_distance{ct_min_relative_distance * ct_polygon_size(p[0]),
                                           ct_min_relative_distance * ct_polygon_size(p[1])};

  const auto evaluate = [&](std::size_t i) {
    ++stamp[i];
    if (reflex[0][i] || reflex[1][i]) return;
    const std::size_t u = prev[i], w = next[i];
    const double quality = std::min(ct_smallest_angle(p[0][u], p[0][i], p[0][w]),
                                    ct_smallest_angle(p[1][u], p[1][i], p[1][w]));
    if (quality < ct_min_ear_angle) return;
    // The new diagonal u-w must not continue the edge before u or after w
    // almost straight: that is how a chain of almost collinear points gets
    // closed into a needle.
    for (std::size_t e = 0; e < 2; ++e) {
      const auto angle = [&](const Ct_point& o, const Ct_point& a, const Ct_point& b) {
        const double ax = a[0] - o[0], ay = a[1] - o[1], bx = b[0] - o[0], by = b[1] - o[1];
        return std::atan2(std::abs(ax * by - ay * bx), ax * bx + ay * by);
      };
      if (angle(p[e][u], p[e][w], p[e][prev[u]]) < ct_min_ear_angle ||
          angle(p[e][w], p[e][u], p[e][next[w]]) < ct_min_ear_angle)
        return;
    }
    for (std::size_t e = 0; e < 2; ++e) {
      const Ct_point &a = p[e][u], &b = p[e][i], &c = p[e][w];
      const double near = min_distance[e];
      const double xmin = std::min({a[0], b[0], c[0]}) - near, xmax = std::max({a[0], b[0], c[0]}) + near;
      const double ymin = std::min({a[1], b[1], c[1]}) - near, ymax = std::max({a[1], b[1], c[1]}) + near;
      for (const std::size_t r : reflex_list[e]) {
        if (!alive[r] || !reflex[e][r] || r == u || r == w) continue;
        const Ct_point& q = p[e][r];
        if (q[0] < xmin || q[0] > xmax || q[1] < ymin || q[1] > ymax) continue;
        // In the ear, or almost on its new diagonal from outside: the rest
        // would have a vertex on its own edge, a pinch (three vertices of a
        // straight land border on one line to 1e-15). Only a reflex vertex
        // can pinch it: the tip of a notch reaching towards the diagonal.
        if (ct_in_closed_triangle(a, b, c, q) || ct_segment_distance(a, c, q) < near) {
          blocked[r].push_back(i);
          return;
        }
      }
    }
    ears.emplace(quality, i, stamp[i]);
  };
  for (std::size_t i = 0; i < k; ++i) evaluate(i);

  Ct_ear_result result;
  std::size_t remaining = k;
  std::vector<std::size_t> wake;
  while (remaining > 3 && !ears.empty()) {
    const auto [quality, i, s] = ears.top();
    ears.pop();
    if (!alive[i] || s != stamp[i]) continue;
    const std::size_t u = prev[i], w = next[i];
    result.triangles.push_back({cycle[u], cycle[i], cycle[w]});
    alive[i] = 0, --remaining;
    next[u] = w, prev[w] = u;
    wake.swap(blocked[i]);
    blocked[i].clear();
    for (const std::size_t x : {u, w})
      for (std::size_t e = 0; e < 2; ++e)
        if (reflex[e][x] && is_convex(e, x)) {
          reflex[e][x] = 0, --reflex_count[e];
          wake.insert(wake.end(), blocked[x].begin(), blocked[x].end());
          blocked[x].clear();
        }
    evaluate(u);
    evaluate(w);
    for (const std::size_t x : wake)
      if (alive[x] && x != u && x != w) evaluate(x);
    wake.clear();
    for (std::size_t e = 0; e < 2; ++e)
      if (reflex_list[e].size() > 2 * reflex_count[e] + 32) {
        auto& list = reflex_list[e];
        list.erase(std::remove_if(list.begin(), list.end(), [&](std::size_t r) { return !alive[r] || !reflex[e][r]; }),
                   list.end());
      }
  }
  std::size_t start = 0;
  while (!alive[start]) ++start;
  if (remaining == 3) {
    const Ct_triangle last{start, next[start], next[next[start]]};
    for (std::size_t e = 0; e < 2; ++e)
      if (!ct_left_turn(p[e][last[0]], p[e][last[1]], p[e][last[2]]))
        ct_internal_error("ear clipping left a triangle that is not positive");
    result.triangles.push_back({cycle[last[0]], cycle[last[1]], cycle[last[2]]});
    return result;
  }
  std::size_t v = start;
  do {
    result.remainder.push_back(cycle[v]);
    v = next[v];
  } while (v != start);
  return result;
}

/// A diagonal valid in both polygons of the pair `cycle` (cycle-local
/// indices) not closer than ct_min_diagonal_clearance to an edge at its ends, the
/// most balanced first; O(k^3) in the worst case, so only for
/// small pieces.
inline std::optional<Ct_edge> ct_find_common_diagonal(const std::vector<Ct_point>& source,
                                                      const std::vector<Ct_point>& target,
                                                      const std::vector<std::size_t>& cycle) {
  const std::size_t k = cycle.size();
  if (k < 4) return std::nullopt;
  std::vector<Ct_point> ps, pt;
  for (std::size_t v : cycle) ps.push_back(source[v]), pt.push_back(target[v]);
  for (std::size_t gap = k / 2; gap >= 2; --gap)
    for (std::size_t i = 0; i < (2 * gap == k ? gap : k); ++i) {
      const std::size_t j = (i + gap) % k;
      if (std::min(ct_diagonal_clearance(ps, i, j), ct_diagonal_clearance(pt, i, j)) < ct_min_diagonal_clearance) continue;
      if (ct_is_diagonal(ps, i, j) && ct_is_diagonal(pt, i, j) && ct_clear_diagonal(ps, i, j) && ct_clear_diagonal(pt, i, j))
        return Ct_edge(std::min(i, j), std::max(i, j));
    }
  return std::nullopt;
}

/// The most balanced diagonal of one polygon's triangulation that is also a
/// diagonal of the other polygon (cycle-local), or none: O(k^2), so usable on
/// large pieces where the full search is not.
inline std::optional<Ct_edge> ct_find_transferable_diagonal(const std::vector<Ct_point>& source,
                                                            const std::vector<Ct_point>& target,
                                                            const std::vector<std::size_t>& cycle,
                                                            const std::vector<Ct_triangle>& source_triangles,
                                                            const std::vector<Ct_triangle>& target_triangles) {
  const std::size_t k = cycle.size();
  std::vector<Ct_point> ps, pt;
  for (std::size_t v : cycle) ps.push_back(source[v]), pt.push_back(target[v]);
  std::vector<std::pair<std::size_t, Ct_edge>> candidates;  // (balance, diagonal)
  const auto collect = [&](const std::vector<Ct_triangle>& triangles, bool in_target) {
    for (const auto& [u, v] : ct_diagonals(k, triangles))
      candidates.push_back({std::min(v - u, k - (v - u)), in_target ? Ct_edge(u, v) : Ct_edge(v, u)});
  };
  collect(source_triangles, true);
  collect(target_triangles, false);
  std::sort(candidates.begin(), candidates.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
  for (const auto& [balance, edge] : candidates) {
    (void)balance;
    // edge.first < edge.second: a source diagonal to check in the target.
    const bool in_target = edge.first < edge.second;
    const std::size_t u = std::min(edge.first, edge.second), v = std::max(edge.first, edge.second);
    if (std::min(ct_diagonal_clearance(ps, u, v), ct_diagonal_clearance(pt, u, v)) < ct_min_diagonal_clearance) continue;
    if (ct_is_diagonal(in_target ? pt : ps, u, v) && ct_clear_diagonal(ps, u, v) && ct_clear_diagonal(pt, u, v))
      return Ct_edge(u, v);
  }
  return std::nullopt;
}

/// A point p strictly inside the kernel of the counter-clockwise polygon
/// `polygon` (every triangle (v_i, v_i+1, p) positive, checked exactly), or
/// none. The kernel is clipped in double from a box by the edges' half-planes
/// (coordinates centred and scaled, for accuracy); its centroid is then
/// checked exactly.
inline std::optional<Ct_point> ct_kernel_point(const std::vector<Ct_point>& polygon) {
  const std::size_t k = polygon.size();
  double xmin = polygon[0][0], xmax = xmin, ymin = polygon[0][1], ymax = ymin;
  for (const auto& q : polygon)
    xmin = std::min(xmin, q[0]), xmax = std::max(xmax, q[0]), ymin = std::min(ymin, q[1]), ymax = std::max(ymax, q[1]);
  const double cx = (xmin + xmax) / 2, cy = (ymin + ymax) / 2;
  const double scale = std::max(xmax - xmin, ymax - ymin) / 2;
  if (!(scale > 0) || !std::isfinite(scale)) return std::nullopt;
  std::vector<Ct_point> local;
  for (const auto& q : polygon) local.push_back({(q[0] - cx) / scale, (q[1] - cy) / scale});
  std::vector<Ct_point> kernel{{-2, -2}, {2, -2}, {2, 2}, {-2, 2}}, clipped;
  for (std::size_t e = 0; e < k && !kernel.empty(); ++e) {
    const Ct_point& a = local[e];
    const Ct_point& b = local[(e + 1) % k];
    const double dx = b[0] - a[0], dy = b[1] - a[1];
    const auto side = [&](const Ct_point& q) { return dx * (q[1] - a[1]) - dy * (q[0] - a[0]); };
    clipped.clear();
    for (std::size_t m = 0; m < kernel.size(); ++m) {
      const Ct_point& q = kernel[m];
      const Ct_point& r = kernel[(m + 1) % kernel.size()];
      const double sq = side(q), sr = side(r);
      if (sq > 0) clipped.push_back(q);
      if ((sq > 0) != (sr > 0)) {
        const double t = sq / (sq - sr);
        clipped.push_back({q[0] + t * (r[0] - q[0]), q[1] + t * (r[1] - q[1])});
      }
    }
    kernel.swap(clipped);
  }
  if (kernel.size() < 3) return std::nullopt;
  // Area centroid, and the vertex average as a second candidate.
  double area = 0, ax = 0, ay = 0, mx = 0, my = 0;
  for (std::size_t m = 0; m < kernel.size(); ++m) {
    const Ct_point& q = kernel[m];
    const Ct_point& r = kernel[(m + 1) % kernel.size()];
    const double cross = q[0] * r[1] - r[0] * q[1];
    area += cross, ax += (q[0] + r[0]) * cross, ay += (q[1] + r[1]) * cross;
    mx += q[0], my += q[1];
  }
  std::vector<Ct_point> candidates;
  if (area > 0) candidates.push_back({ax / (3 * area), ay / (3 * area)});
  candidates.push_back({mx / static_cast<double>(kernel.size()), my / static_cast<double>(kernel.size())});
  for (const auto& c : candidates) {
    const Ct_point candidate{cx + c[0] * scale, cy + c[1] * scale};
    bool inside = true;
    for (std::size_t e = 0; e < k && inside; ++e) inside = ct_left_turn(polygon[e], polygon[(e + 1) % k], candidate);
    if (inside) return candidate;
  }
  return std::nullopt;
}

}  // namespace internal
}  // namespace fuzzymorph

#endif  // FUZZYMORPH_TRIANGULATION_INTERNAL_COMPATIBLE_EARS_H
