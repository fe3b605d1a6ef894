// Splitting a polygon pair along corresponding interior paths, for the
// compatible triangulation (fuzzymorph/triangulation/compatible_triangulation.h).
//
// Where no diagonal is valid in both polygons, two corresponding vertices i
// and j are joined in each polygon by a polyline through its interior, with
// the same number of bends in both: the bends become Steiner points, and each
// polygon splits into the same two sub-polygons. This is the link-path idea of
// E. Babikov, D. Souvaine, R. Wenger, "Constructing piecewise linear
// homeomorphisms of polygons with holes" (CCCG 1997) and A. Gupta, R. Wenger,
// "Constructing piecewise linear homeomorphisms of simple polygons" (J.
// Algorithms 1997), with a simple path: through the sleeve of triangles of the
// polygon's CDT between i and j, bending at midpoints of the diagonals it
// crosses, then straightened greedily (a bend is dropped while the segment
// that skips it stays inside). Each bend lies on a diagonal that separates the
// rest of the path before it from the rest after it, so the path is simple;
// every path is nevertheless checked exactly before use.
#ifndef FUZZYMORPH_TRIANGULATION_INTERNAL_STEINER_PATHS_H
#define FUZZYMORPH_TRIANGULATION_INTERNAL_STEINER_PATHS_H

#include <fuzzymorph/triangulation/internal/polygon_pieces.h>
#include <fuzzymorph/triangulation/internal/triangulation_geometry.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <optional>
#include <unordered_map>
#include <utility>
#include <vector>

namespace fuzzymorph {
namespace internal {

/// The polyline i, bends..., j is a simple path inside p touching its
/// boundary at i and j only (exact).
inline bool ct_valid_path(const std::vector<Ct_point>& p, std::size_t i, std::size_t j,
                          const std::vector<Ct_point>& bends) {
  std::vector<Ct_point> path{p[i]};
  path.insert(path.end(), bends.begin(), bends.end());
  path.push_back(p[j]);
  const std::size_t m = path.size() - 1;  // segments
  for (std::size_t s = 0; s < m; ++s)
    if (!ct_segment_inside(p, path[s], s == 0 ? i : ct_no_vertex, path[s + 1], s + 1 == m ? j : ct_no_vertex))
      return false;
  for (std::size_t s = 0; s + 1 < m; ++s) {
    // Consecutive segments must not double back over each other.
    const Ct_point &a = path[s], &b = path[s + 1], &c = path[s + 2];
    if (ct_orientation(a, b, c) == CGAL::COLLINEAR &&
        !CGAL::collinear_are_ordered_along_line(ct_cgal_point(a), ct_cgal_point(b), ct_cgal_point(c)))
      return false;
    for (std::size_t r = s + 2; r < m; ++r)
      if (ct_segments_meet(path[s], path[s + 1], path[r], path[r + 1])) return false;
  }
  return true;
}

/// Bends of an interior path from vertex i to vertex j of polygon p (local
/// points) through the sleeve of its triangulation `triangles` (local), or
/// none if the path fails the exact check.
inline std::optional<std::vector<Ct_point>> ct_interior_path(const std::vector<Ct_point>& p,
                                                            const std::vector<Ct_triangle>& triangles,
                                                            std::size_t i, std::size_t j) {
  const std::size_t k = p.size();
  std::unordered_map<std::uint64_t, std::size_t> by_edge;
  by_edge.reserve(3 * triangles.size());
  for (std::size_t t = 0; t < triangles.size(); ++t)
    for (std::size_t e = 0; e < 3; ++e) by_edge[ct_edge_key(triangles[t][e], triangles[t][(e + 1) % 3], k)] = t;
  const auto has = [](const Ct_triangle& t, std::size_t v) { return t[0] == v || t[1] == v || t[2] == v; };
  // Breadth-first search in the dual tree from the triangles at i.
  const std::size_t none = ct_no_vertex;
  std::vector<std::size_t> from(triangles.size(), none), queue;
  for (std::size_t t = 0; t < triangles.size(); ++t)
    if (has(triangles[t], i)) from[t] = t, queue.push_back(t);
  std::size_t end = none;
  for (std::size_t head = 0; head < queue.size() && end == none; ++head) {
    const std::size_t t = queue[head];
    if (has(triangles[t], j)) end = t;
    for (std::size_t e = 0; e < 3 && end == none; ++e) {
      const auto twin = by_edge.find(ct_edge_key(triangles[t][(e + 1) % 3], triangles[t][e], k));
      if (twin == by_edge.end() || from[twin->second] != none) continue;
      from[twin->second] = t, queue.push_back(twin->second);
    }
  }
  if (end == none) return std::nullopt;
  // The diagonals crossed, from j's side back to i's, then reversed.
  std::vector<Ct_point> candidates;
  for (std::size_t t = end; from[t] != t; t = from[t]) {
    const Ct_triangle& a = triangles[t];
    const Ct_triangle& b = triangles[from[t]];
    std::vector<std::size_t> shared;
    for (const std::size_t v : a)
      if (has(b, v)) shared.push_back(v);
    if (shared.size() != 2) return std::nullopt;
    candidates.push_back({(p[shared[0]][0] + p[shared[1]][0]) / 2, (p[shared[0]][1] + p[shared[1]][1]) / 2});
  }
  std::reverse(candidates.begin(), candidates.end());
  // Straighten: from each bend, go on to the farthest next candidate still
  // reachable by one segment inside (growing forward while it is).
  std::vector<Ct_point> bends;
  Ct_point current = p[i];
  std::size_t current_vertex = i, next = 0;
  while (true) {
    if (ct_segment_inside(p, current, current_vertex, p[j], j)) break;
    if (next >= candidates.size()) return std::nullopt;
    std::size_t reach = next;
    while (reach + 1 < candidates.size() && ct_segment_inside(p, current, current_vertex, candidates[reach + 1], ct_no_vertex))
      ++reach;
    bends.push_back(candidates[reach]);
    current = candidates[reach], current_vertex = ct_no_vertex, next = reach + 1;
  }
  if (!ct_valid_path(p, i, j, bends)) return std::nullopt;
  return bends;
}

/// Adds points on the longest segments of the path i, bends..., j until it
/// has `count` bends (points on a segment inside stay inside).
inline std::vector<Ct_point> ct_subdivide_path(const Ct_point& from, const Ct_point& to, std::vector<Ct_point> bends,
                                               std::size_t count) {
  while (bends.size() < count) {
    std::vector<Ct_point> path{from};
    path.insert(path.end(), bends.begin(), bends.end());
    path.push_back(to);
    std::size_t longest = 0;
    double best = -1;
    for (std::size_t s = 0; s + 1 < path.size(); ++s) {
      const double length = std::hypot(path[s + 1][0] - path[s][0], path[s + 1][1] - path[s][1]);
      if (length > best) best = length, longest = s;
    }
    const Ct_point middle{(path[longest][0] + path[longest + 1][0]) / 2, (path[longest][1] + path[longest + 1][1]) / 2};
    bends.insert(bends.begin() + static_cast<std::ptrdiff_t>(longest), middle);
  }
  return bends;
}

/// A split of a polygon pair along corresponding interior paths between the
/// cycle-local vertices i < j: the bends, the same number in both.
struct Ct_path_split {
  std::size_t i = 0, j = 0;
  std::vector<Ct_point> source_bends, target_bends;
};

/// The best path split among a few balanced vertex pairs: fewest bends, both
/// sub-polygons smaller than the polygon. `source_triangles` and
/// `target_triangles` triangulate the cycle (local indices).
inline std::optional<Ct_path_split> ct_find_path_split(const std::vector<Ct_point>& source,
                                                       const std::vector<Ct_point>& target,
                                                       const std::vector<std::size_t>& cycle,
                                                       const std::vector<Ct_triangle>& source_triangles,
                                                       const std::vector<Ct_triangle>& target_triangles) {
  const std::size_t k = cycle.size();
  if (k < 6) return std::nullopt;
  std::vector<Ct_point> ps, pt;
  for (const std::size_t v : cycle) ps.push_back(source[v]), pt.push_back(target[v]);
  std::optional<Ct_path_split> best;
  const std::size_t tries = std::min<std::size_t>(k, 12);
  for (std::size_t attempt = 0; attempt < tries; ++attempt) {
    const std::size_t a = attempt * k / tries, b = (a + k / 2) % k;
    const std::size_t i = std::min(a, b), j = std::max(a, b);
    if (ct_ring_adjacent(i, j, k)) continue;
    const auto in_source = ct_interior_path(ps, source_triangles, i, j);
    if (!in_source) continue;
    const auto in_target = ct_interior_path(pt, target_triangles, i, j);
    if (!in_target) continue;
    const std::size_t m = std::max(in_source->size(), in_target->size());
    // Both sides must shrink, or the recursion would not end.
    if ((j - i + 1) + m >= k || (k - (j - i) + 1) + m >= k) continue;
    if (best && best->source_bends.size() <= m) continue;
    Ct_path_split split;
    split.i = i, split.j = j;
    split.source_bends = ct_subdivide_path(ps[i], ps[j], *in_source, m);
    split.target_bends = ct_subdivide_path(pt[i], pt[j], *in_target, m);
    if (!ct_valid_path(ps, i, j, split.source_bends) || !ct_valid_path(pt, i, j, split.target_bends)) continue;
    best = std::move(split);
  }
  return best;
}

}  // namespace internal
}  // namespace fuzzymorph

#endif  // FUZZYMORPH_TRIANGULATION_INTERNAL_STEINER_PATHS_H
