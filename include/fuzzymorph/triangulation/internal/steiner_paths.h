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
// polygon's CDT between i and j, bending at midpoints of diagonals it
// crosses, chosen greedily (from each bend the farthest midpoint a segment
// reaches through the sleeve, found with the funnel of directions through
// the diagonals in O(1) per diagonal). Each bend lies on a diagonal that
// separates the path before it from the path after it, so the path is
// simple; every path is nevertheless checked exactly (inside, simple, clear
// of the boundary) before use.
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

/// The path i, bends..., j keeps clear of the boundary (as
/// ct_clear_diagonal: angles at i and j, distances to the vertices) and does
/// not turn back on itself sharply at a bend.
inline bool ct_clear_path(const std::vector<Ct_point>& p, std::size_t i, std::size_t j,
                          const std::vector<Ct_point>& bends) {
  std::vector<Ct_point> path{p[i]};
  path.insert(path.end(), bends.begin(), bends.end());
  path.push_back(p[j]);
  const std::size_t k = p.size();
  const auto angle = [](const Ct_point& o, const Ct_point& a, const Ct_point& b) {
    const double ax = a[0] - o[0], ay = a[1] - o[1], bx = b[0] - o[0], by = b[1] - o[1];
    return std::atan2(std::abs(ax * by - ay * bx), ax * bx + ay * by);
  };
  for (const std::size_t c : {(i + 1) % k, (i + k - 1) % k})
    if (angle(p[i], path[1], p[c]) < ct_min_diagonal_clearance) return false;
  for (const std::size_t c : {(j + 1) % k, (j + k - 1) % k})
    if (angle(p[j], path[path.size() - 2], p[c]) < ct_min_diagonal_clearance) return false;
  for (std::size_t b = 1; b + 1 < path.size(); ++b)
    if (angle(path[b], path[b - 1], path[b + 1]) < ct_min_diagonal_clearance) return false;
  const double min_distance = ct_min_relative_distance * ct_polygon_size(p);
  for (std::size_t s = 0; s + 1 < path.size(); ++s)
    if (!ct_clear_of_vertices(p, path[s], s == 0 ? i : ct_no_vertex, path[s + 1], s + 2 == path.size() ? j : ct_no_vertex,
                              min_distance))
      return false;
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
  // The diagonals crossed, from i's side to j's, as (left, right) seen
  // walking from i: the (head, tail) of the edge in the triangle walked out of.
  std::vector<std::size_t> sleeve;
  for (std::size_t t = end; ; t = from[t]) {
    sleeve.push_back(t);
    if (from[t] == t) break;
  }
  std::reverse(sleeve.begin(), sleeve.end());
  std::vector<Ct_edge> crossed;  // (left, right)
  for (std::size_t s = 0; s + 1 < sleeve.size(); ++s) {
    const Ct_triangle& a = triangles[sleeve[s]];
    const Ct_triangle& b = triangles[sleeve[s + 1]];
    bool found = false;
    for (std::size_t e = 0; e < 3 && !found; ++e)
      if (has(b, a[e]) && has(b, a[(e + 1) % 3])) crossed.emplace_back(a[(e + 1) % 3], a[e]), found = true;
    if (!found) return std::nullopt;
  }
  const std::size_t m = crossed.size();
  std::vector<Ct_point> middle(m);
  for (std::size_t c = 0; c < m; ++c)
    middle[c] = {(p[crossed[c].first][0] + p[crossed[c].second][0]) / 2,
                 (p[crossed[c].first][1] + p[crossed[c].second][1]) / 2};
  // Greedy, from each bend the farthest diagonal midpoint a segment reaches
  // through the sleeve. From `current`, strictly before each diagonal c in
  // turn, the directions through all of them form a wedge bounded by the
  // tightest left and right ends; a point strictly inside it is reached
  // crossing every diagonal in order (the ray enters each triangle of the
  // sleeve from outside, through the diagonal before it, and a convex
  // triangle is entered once), so the segment stays in the sleeve.
  std::vector<Ct_point> bends;
  Ct_point current = p[i];
  std::size_t next = 0;  // first diagonal not yet behind `current`
  while (true) {
    std::size_t left = 0, right = 0, c = next, reach = ct_no_vertex;
    const auto in_wedge = [&](const Ct_point& q) {
      return ct_orientation(current, p[left], q) == CGAL::RIGHT_TURN &&
             ct_orientation(current, p[right], q) == CGAL::LEFT_TURN;
    };
    for (; c < m; ++c) {
      const std::size_t l = crossed[c].first, r = crossed[c].second;
      if (ct_orientation(p[r], p[l], current) != CGAL::LEFT_TURN) break;  // not before c
      if (c == next) {
        left = l, right = r;
      } else {
        if (ct_orientation(current, p[left], p[l]) == CGAL::RIGHT_TURN) left = l;
        if (ct_orientation(current, p[right], p[r]) == CGAL::LEFT_TURN) right = r;
      }
      if (ct_orientation(current, p[right], p[left]) != CGAL::LEFT_TURN) break;  // the wedge closed
      if (in_wedge(middle[c])) reach = c;
    }
    if (c == m && (next == m || in_wedge(p[j]))) break;  // j is reached
    if (reach == ct_no_vertex) return std::nullopt;
    bends.push_back(middle[reach]);
    current = middle[reach], next = reach + 1;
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
    if (!ct_clear_path(ps, i, j, split.source_bends) || !ct_clear_path(pt, i, j, split.target_bends)) continue;
    best = std::move(split);
  }
  return best;
}

}  // namespace internal
}  // namespace fuzzymorph

#endif  // FUZZYMORPH_TRIANGULATION_INTERNAL_STEINER_PATHS_H
