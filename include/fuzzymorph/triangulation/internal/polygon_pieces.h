// Triangulations of index cycles and their common diagonals, for the
// compatible triangulation (fuzzymorph/triangulation/compatible_triangulation.h).
//
// A "cycle" is a list of indices into a point array: a simple
// counter-clockwise polygon, possibly with collinear consecutive vertices.
// Triangles here are in cycle-local indices (positions in the cycle),
// counter-clockwise.
#ifndef FUZZYMORPH_TRIANGULATION_INTERNAL_POLYGON_PIECES_H
#define FUZZYMORPH_TRIANGULATION_INTERNAL_POLYGON_PIECES_H

#include <fuzzymorph/triangulation/internal/triangulation_geometry.h>

#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Triangulation_face_base_with_info_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <numeric>
#include <unordered_map>
#include <utility>
#include <vector>

namespace fuzzymorph {
namespace internal {

/// Vertices u and v are consecutive on a cycle of k vertices.
inline bool ct_ring_adjacent(std::size_t u, std::size_t v, std::size_t k) {
  return (u + 1) % k == v || (v + 1) % k == u;
}

constexpr std::size_t ct_no_vertex = std::numeric_limits<std::size_t>::max();

/// Direction from vertex a of the counter-clockwise polygon p to point q is
/// strictly inside the interior angle at a.
inline bool ct_enters(const std::vector<Ct_point>& p, std::size_t a, const Ct_point& q) {
  const std::size_t k = p.size();
  const Ct_point &u = p[(a + k - 1) % k], &v = p[a], &w = p[(a + 1) % k];
  // Both half-planes at a convex vertex, either at a reflex or straight one.
  if (ct_left_turn(u, v, w)) return ct_left_turn(u, v, q) && ct_left_turn(v, w, q);
  return ct_left_turn(u, v, q) || ct_left_turn(v, w, q);
}

/// Segment from `a` to `b` inside the polygon p, touching its boundary only
/// at `a` or `b` when they are the vertices `va` or `vb` (ct_no_vertex for a
/// point that is not a vertex: then `a` must already be known inside).
inline bool ct_segment_inside(const std::vector<Ct_point>& p, const Ct_point& a, std::size_t va,
                              const Ct_point& b, std::size_t vb) {
  const std::size_t k = p.size();
  if (va != ct_no_vertex && !ct_enters(p, va, b)) return false;
  if (vb != ct_no_vertex && !ct_enters(p, vb, a)) return false;
  const double xmin = std::min(a[0], b[0]), xmax = std::max(a[0], b[0]);
  const double ymin = std::min(a[1], b[1]), ymax = std::max(a[1], b[1]);
  for (std::size_t u = 0; u < k; ++u) {
    const std::size_t w = (u + 1) % k;
    if (u == va || u == vb || w == va || w == vb) continue;
    const Ct_point &c = p[u], &d = p[w];
    if (std::max(c[0], d[0]) < xmin || std::min(c[0], d[0]) > xmax || std::max(c[1], d[1]) < ymin ||
        std::min(c[1], d[1]) > ymax)
      continue;
    if (ct_segments_meet(a, b, c, d)) return false;
  }
  return true;
}

/// Segment i-j (vertices, not consecutive) is a diagonal of the simple
/// counter-clockwise polygon p: it leaves i and j into the interior and meets
/// no edge but the four at its ends, there only.
inline bool ct_is_diagonal(const std::vector<Ct_point>& p, std::size_t i, std::size_t j) {
  return ct_segment_inside(p, p[i], i, p[j], j);
}

/// The smallest angle (radians) the segment i-j of polygon p makes with the
/// four edges at its ends. A diagonal almost along the boundary cuts off a
/// needle, where no Steiner point may be representable in double.
inline double ct_diagonal_clearance(const std::vector<Ct_point>& p, std::size_t i, std::size_t j) {
  const std::size_t k = p.size();
  double clearance = 10;
  for (const auto& [a, b] : {Ct_edge(i, j), Ct_edge(j, i)}) {
    const double dx = p[b][0] - p[a][0], dy = p[b][1] - p[a][1];
    for (const std::size_t c : {(a + 1) % k, (a + k - 1) % k}) {
      const double ex = p[c][0] - p[a][0], ey = p[c][1] - p[a][1];
      clearance = std::min(clearance, std::atan2(std::abs(dx * ey - dy * ex), dx * ex + dy * ey));
    }
  }
  return clearance;
}

/// Diagonals closer than this (radians) to an edge at their ends are not
/// used to split pieces.
constexpr double ct_min_diagonal_clearance = 1e-6;

/// Segments of a split passing closer than this, relative to the polygon's
/// size, to a vertex are not used either (the needles again).
constexpr double ct_min_relative_distance = 1e-9;

/// The distance from q to the segment a-b.
inline double ct_segment_distance(const Ct_point& a, const Ct_point& b, const Ct_point& q) {
  const double dx = b[0] - a[0], dy = b[1] - a[1], length2 = dx * dx + dy * dy;
  const double px = q[0] - a[0], py = q[1] - a[1];
  const double s = length2 > 0 ? std::clamp((px * dx + py * dy) / length2, 0.0, 1.0) : 0.0;
  return std::hypot(px - s * dx, py - s * dy);
}

/// The distance from every vertex of p except `va` and `vb` to segment a-b is
/// at least `min_distance`.
inline bool ct_clear_of_vertices(const std::vector<Ct_point>& p, const Ct_point& a, std::size_t va,
                                 const Ct_point& b, std::size_t vb, double min_distance) {
  for (std::size_t v = 0; v < p.size(); ++v)
    if (v != va && v != vb && ct_segment_distance(a, b, p[v]) < min_distance) return false;
  return true;
}

/// The size of p: the diagonal of its bounding box.
inline double ct_polygon_size(const std::vector<Ct_point>& p) {
  double xmin = p[0][0], xmax = xmin, ymin = p[0][1], ymax = ymin;
  for (const auto& q : p)
    xmin = std::min(xmin, q[0]), xmax = std::max(xmax, q[0]), ymin = std::min(ymin, q[1]), ymax = std::max(ymax, q[1]);
  return std::hypot(xmax - xmin, ymax - ymin);
}

/// Diagonal i-j of p is far enough from the boundary to split along.
inline bool ct_clear_diagonal(const std::vector<Ct_point>& p, std::size_t i, std::size_t j) {
  return ct_diagonal_clearance(p, i, j) >= ct_min_diagonal_clearance &&
         ct_clear_of_vertices(p, p[i], i, p[j], j, ct_min_relative_distance * ct_polygon_size(p));
}

/// The constrained Delaunay triangulation of the polygon `cycle` (indices into
/// `points`), its k - 2 triangles in cycle-local indices. The faces inside are
/// found by the parity of the constraints crossed from the infinite face,
/// which is exact for a simple ring.
inline std::vector<Ct_triangle> ct_polygon_cdt(const std::vector<Ct_point>& points,
                                               const std::vector<std::size_t>& cycle) {
  const std::size_t k = cycle.size();
  if (k == 3) return {Ct_triangle{0, 1, 2}};
  using Vb = CGAL::Triangulation_vertex_base_with_info_2<std::size_t, Ct_kernel>;
  using Cfb = CGAL::Constrained_triangulation_face_base_2<Ct_kernel>;
  using Fb = CGAL::Triangulation_face_base_with_info_2<int, Ct_kernel, Cfb>;
  using Tds = CGAL::Triangulation_data_structure_2<Vb, Fb>;
  using Cdt = CGAL::Constrained_Delaunay_triangulation_2<Ct_kernel, Tds, CGAL::No_constraint_intersection_tag>;

  std::vector<std::pair<Cdt::Point, std::size_t>> input;
  input.reserve(k);
  for (std::size_t i = 0; i < k; ++i) input.emplace_back(ct_cgal_point(points[cycle[i]]), i);
  Cdt cdt;
  cdt.insert(input.begin(), input.end());  // spatially sorted, keeps the info
  std::vector<Cdt::Vertex_handle> handle(k);
  std::size_t found = 0;
  for (const auto v : cdt.finite_vertex_handles()) handle[v->info()] = v, ++found;
  if (found != k) ct_internal_error("a polygon piece has repeated points");
  for (std::size_t i = 0; i < k; ++i) cdt.insert_constraint(handle[i], handle[(i + 1) % k]);

  for (const auto f : cdt.all_face_handles()) f->info() = -1;
  std::vector<Cdt::Face_handle> stack{cdt.infinite_face()};
  cdt.infinite_face()->info() = 0;
  while (!stack.empty()) {
    const Cdt::Face_handle f = stack.back();
    stack.pop_back();
    for (int e = 0; e < 3; ++e) {
      const Cdt::Face_handle g = f->neighbor(e);
      if (g->info() != -1) continue;
      // Crossing the ring toggles inside and outside, whatever the path.
      g->info() = (f->info() + (cdt.is_constrained(Cdt::Edge(f, e)) ? 1 : 0)) % 2;
      stack.push_back(g);
    }
  }
  std::vector<Ct_triangle> triangles;
  triangles.reserve(k - 2);
  for (const auto f : cdt.finite_face_handles())
    if (f->info() == 1)
      triangles.push_back({f->vertex(0)->info(), f->vertex(1)->info(), f->vertex(2)->info()});
  if (triangles.size() != k - 2) ct_internal_error("the triangulation of a piece has the wrong size");
  return triangles;
}

/// All triangles positive in `points` (cycle-local triangles).
inline bool ct_all_positive(const std::vector<Ct_point>& points, const std::vector<std::size_t>& cycle,
                            const std::vector<Ct_triangle>& triangles) {
  return std::all_of(triangles.begin(), triangles.end(), [&](const Ct_triangle& t) {
    return ct_left_turn(points[cycle[t[0]]], points[cycle[t[1]]], points[cycle[t[2]]]);
  });
}

/// The diagonals (u < v, not consecutive) of a triangulation of a k-gon, sorted.
inline std::vector<Ct_edge> ct_diagonals(std::size_t k, const std::vector<Ct_triangle>& triangles) {
  std::vector<Ct_edge> out;
  for (const auto& t : triangles)
    for (std::size_t e = 0; e < 3; ++e) {
      const std::size_t u = t[e], v = t[(e + 1) % 3];
      // Each diagonal is in two triangles, once in each direction.
      if (u < v && !ct_ring_adjacent(u, v, k)) out.emplace_back(u, v);
    }
  std::sort(out.begin(), out.end());
  return out;
}

inline std::vector<Ct_edge> ct_common_diagonals(std::size_t k, const std::vector<Ct_triangle>& a,
                                                const std::vector<Ct_triangle>& b) {
  const std::vector<Ct_edge> da = ct_diagonals(k, a), db = ct_diagonals(k, b);
  std::vector<Ct_edge> out;
  std::set_intersection(da.begin(), da.end(), db.begin(), db.end(), std::back_inserter(out));
  return out;
}

/// A sub-polygon of a cut polygon: its vertices (parent-local, in ring order)
/// and the two triangulations restricted to it (piece-local).
struct Ct_piece {
  std::vector<std::size_t> vertices;
  std::vector<Ct_triangle> source, target;
};

namespace ct_detail {

inline std::size_t find_root(std::vector<std::size_t>& parent, std::size_t x) {
  while (parent[x] != x) x = parent[x] = parent[parent[x]];
  return x;
}

/// Components of the triangles glued across every diagonal that is not cut.
inline std::vector<std::size_t> glue_components(std::size_t k, const std::vector<Ct_triangle>& triangles,
                                                const std::vector<Ct_edge>& cuts) {
  std::unordered_map<std::uint64_t, std::size_t> by_edge;
  by_edge.reserve(3 * triangles.size());
  for (std::size_t t = 0; t < triangles.size(); ++t)
    for (std::size_t e = 0; e < 3; ++e) by_edge[ct_edge_key(triangles[t][e], triangles[t][(e + 1) % 3], k)] = t;
  std::vector<std::size_t> parent(triangles.size());
  std::iota(parent.begin(), parent.end(), std::size_t{0});
  for (std::size_t t = 0; t < triangles.size(); ++t)
    for (std::size_t e = 0; e < 3; ++e) {
      const std::size_t u = triangles[t][e], v = triangles[t][(e + 1) % 3];
      if (ct_ring_adjacent(u, v, k)) continue;
      if (std::binary_search(cuts.begin(), cuts.end(), Ct_edge(std::min(u, v), std::max(u, v)))) continue;
      const auto twin = by_edge.find(ct_edge_key(v, u, k));
      if (twin == by_edge.end()) ct_internal_error("a triangulation diagonal has no twin");
      parent[find_root(parent, t)] = find_root(parent, twin->second);
    }
  for (std::size_t t = 0; t < triangles.size(); ++t) parent[t] = find_root(parent, t);
  return parent;
}

}  // namespace ct_detail

/// Cuts a k-gon triangulated twice (`source`, `target`, both containing every
/// diagonal of `cuts`) along `cuts` (sorted, u < v): the pieces with both
/// triangulations restricted to each.
inline std::vector<Ct_piece> ct_split_along(std::size_t k, const std::vector<Ct_triangle>& source,
                                            const std::vector<Ct_triangle>& target,
                                            const std::vector<Ct_edge>& cuts) {
  const auto is_boundary = [&](std::size_t u, std::size_t v) {
    return (u + 1) % k == v || (v + 1) % k == u ||
           std::binary_search(cuts.begin(), cuts.end(), Ct_edge(std::min(u, v), std::max(u, v)));
  };
  const std::vector<std::size_t> component = ct_detail::glue_components(k, source, cuts);
  std::unordered_map<std::size_t, std::size_t> piece_of_root;
  std::vector<std::size_t> piece_of(source.size());
  for (std::size_t t = 0; t < source.size(); ++t) {
    const auto it = piece_of_root.emplace(component[t], piece_of_root.size()).first;
    piece_of[t] = it->second;
  }
  std::vector<Ct_piece> pieces(piece_of_root.size());
  std::vector<std::vector<Ct_edge>> boundary(pieces.size());
  std::unordered_map<std::uint64_t, std::size_t> piece_of_edge;
  for (std::size_t t = 0; t < source.size(); ++t)
    for (std::size_t e = 0; e < 3; ++e) {
      const std::size_t u = source[t][e], v = source[t][(e + 1) % 3];
      if (!is_boundary(u, v)) continue;
      boundary[piece_of[t]].emplace_back(u, v);
      piece_of_edge[ct_edge_key(u, v, k)] = piece_of[t];
    }
  // Walk each piece's boundary: a simple sub-polygon visits a vertex once.
  std::vector<std::size_t> next(k), position(k);
  for (std::size_t p = 0; p < pieces.size(); ++p) {
    for (const auto& [u, v] : boundary[p]) next[u] = v;
    std::size_t start = boundary[p].front().first;
    for (const auto& edge : boundary[p]) start = std::min(start, edge.first);
    std::size_t v = start;
    do {
      pieces[p].vertices.push_back(v);
      v = next[v];
    } while (v != start && pieces[p].vertices.size() <= boundary[p].size());
    if (pieces[p].vertices.size() != boundary[p].size() || pieces[p].vertices.size() < 3)
      ct_internal_error("a piece cut along common diagonals is not a simple polygon");
  }
  std::vector<std::size_t> target_piece_of_root(target.size(), pieces.size());
  const std::vector<std::size_t> target_component = ct_detail::glue_components(k, target, cuts);
  for (std::size_t t = 0; t < target.size(); ++t)
    for (std::size_t e = 0; e < 3; ++e) {
      const std::size_t u = target[t][e], v = target[t][(e + 1) % 3];
      if (!is_boundary(u, v)) continue;
      const auto it = piece_of_edge.find(ct_edge_key(u, v, k));
      if (it == piece_of_edge.end()) ct_internal_error("the target triangulation does not match the pieces");
      target_piece_of_root[target_component[t]] = it->second;
    }
  std::vector<std::vector<std::size_t>> source_members(pieces.size()), target_members(pieces.size());
  for (std::size_t t = 0; t < source.size(); ++t) source_members[piece_of[t]].push_back(t);
  for (std::size_t t = 0; t < target.size(); ++t) {
    const std::size_t p = target_piece_of_root[target_component[t]];
    if (p == pieces.size()) ct_internal_error("a target triangle belongs to no piece");
    target_members[p].push_back(t);
  }
  for (std::size_t p = 0; p < pieces.size(); ++p) {
    Ct_piece& piece = pieces[p];
    for (std::size_t i = 0; i < piece.vertices.size(); ++i) position[piece.vertices[i]] = i;
    const auto local = [&](const Ct_triangle& t) {
      return Ct_triangle{position[t[0]], position[t[1]], position[t[2]]};
    };
    for (std::size_t t : source_members[p]) piece.source.push_back(local(source[t]));
    for (std::size_t t : target_members[p]) piece.target.push_back(local(target[t]));
    if (piece.source.size() != piece.vertices.size() - 2 || piece.target.size() != piece.vertices.size() - 2)
      ct_internal_error("a piece's triangulations have the wrong size");
  }
  return pieces;
}

}  // namespace internal
}  // namespace fuzzymorph

#endif  // FUZZYMORPH_TRIANGULATION_INTERNAL_POLYGON_PIECES_H
