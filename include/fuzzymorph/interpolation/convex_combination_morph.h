// Convex_combination_morph: a morph of two outlines whose every frame is a
// valid triangulation, so no frame folds and every frame's ring is a simple
// polygon. It is the convex-combination morph of M. Floater and C. Gotsman,
// "How to morph tilings injectively" (J. Comput. Appl. Math. 101, 1999) and
// V. Surazhsky and C. Gotsman, "Controllable morphing of compatible planar
// triangulations" (ACM TOG 20, 2001), resting on the Tutte / Floater
// embedding theorem (W. Tutte 1963; M. Floater, "One-to-one piecewise linear
// mappings over triangulations", Math. Comp. 72, 2003), with mean value
// weights (M. Floater, "Mean value coordinates", CAGD 20, 2003).
//
// The construction, as built here:
//
//  1. One box, the same for source and target, around both rings (and the
//     collars' circles, see 2) grown by `margin` times its diagonal. Its
//     corners c0 (lower left), c1, c2, c3 (counter-clockwise) never move.
//  2. The region between ring and box is one annulus (ring to box) or two
//     (ring to collar, collar to box). The collar is a regular polygon of
//     `collar_points` vertices around each ring's centroid, its inscribed
//     circle 10% clear of the ring, the target's turned against the
//     source's by the least-squares rotation of the centred rings plus 0,
//     45, ..., 315 degrees. Why: when the ring turns against the box, every
//     ring vertex joined to the box must cross the other embedding's such
//     edges, Theta(n^2) Steiner points; a collar takes the turn on its few
//     vertices. Of "no collar" and the eight turns, the one whose overlays
//     (step 4b) would add the fewest points is taken (counted exactly, before
//     any overlay is built).
//  3. Each annulus (inner polygon, outer convex polygon) is cut into a disk
//     along a path from inner vertex k to outer vertex o (for the box: a
//     point e added on its right side; for the collar: its vertex 0), in
//     both. Each side's path is straight when that segment misses the inner
//     polygon (exact test), else it leaves straight for a track (a convex
//     polygon strictly between inner and outer: half way to the box, or the
//     collar shrunk by 5%), in one of six directions whose segment is free,
//     and follows the track to a point from which the end is straight: only
//     the first piece can meet the inner polygon, and it does not. Of the 32
//     vertices best placed in each embedding (rightmost, or farthest towards
//     collar vertex 0), k is the one with the fewest path points, then the
//     most clearance. Failing all (not met in the tests), k is the source's
//     best vertex (its straight segment is free: every other point of it is
//     farther out than the whole polygon) and the target path runs through
//     the dual graph of the constrained Delaunay triangulation of both
//     polygons (CGAL, Epick): triangle centroids and shared-edge midpoints of
//     a shortest chain of triangles, each piece in one open triangle. The
//     path with fewer points gets more (cut evenly, or its longest piece
//     halved) so both have m pieces. Short paths matter: a long chain of
//     path points is a ladder of triangles that the morph's frames squeeze
//     below the doubles' resolution.
//  4. The cut annulus is a weakly simple polygon of N = n + K + 2m vertices
//     (the path's points, inner k and outer o twice, once for each side).
//     Two compatible triangulations of the pair are tried:
//     a. `compatible_triangulation` (CDT fast paths, common diagonals,
//        compatible ears, ...) on the cut opened into a simple polygon, each
//        copy of a path point moved into its own side by a thousandth of the
//        path's clearance, then the copies merged back. Taken when it adds
//        fewer points than b and every triangle is positive in both after
//        the merge (exact check).
//     b. The overlay of B. Aronov, R. Seidel and D. Souvaine, "On compatible
//        triangulations of simple polygons" (CGTA 3, 1993): each cut annulus
//        triangulated without new points (CDT of both polygons and the path;
//        a triangle's path vertices take the copy of its side), both drawn on
//        a convex N-gon, a vertex at every crossing of their diagonals, the
//        convex faces cut into fans, each crossing mapped back to each
//        embedding along the diagonal it lies on in that embedding (the maps
//        from the convex image are affine and orientation preserving on each
//        triangle, so every triangle is positive in both, in real
//        arithmetic). The combinatorics is exact without arithmetic: two
//        diagonals of a convex polygon cross iff their endpoints interleave,
//        and the crossings along a diagonal are ordered by the other
//        diagonals' endpoints, since diagonals of one triangulation do not
//        cross (`internal::convex_combination::overlay_polygon_triangulations`).
//        Only the crossings' positions are rounded.
//     The two copies of each path point then merge into one vertex. The
//     annulus's own points (collar, path, Steiner points) are then smoothed
//     in each embedding apart: moved towards their neighbours' centroid, or
//     away from the edge opposite in their worst triangle, where that raises
//     the worst shape among their triangles and keeps them positive (exact),
//     so that no sliver is left for a frame's rounding to turn over.
//  5. With the interior compatible triangulation (its first n points the
//     rings) this is one compatible triangulation of the box: boundary c0,
//     c1, e, c2, c3; ring points, interior, collar and annulus Steiner
//     points all interior vertices. Checked exactly on the stored doubles:
//     every triangle positive in both (CGAL::orientation, Epick), every
//     interior edge in two triangles in opposite directions and the box's
//     five sides in one, Euler characteristic 1, no edge c1-c2.
//  6. Each interior vertex gets mean value weights with respect to its
//     neighbours, W0 in the source and W1 in the target: positive, because
//     an embedded vertex's 1-ring is star-shaped about it, and summing to 1.
//     At t the weights are (1 - t) W0 + t W1 (positive, summing to 1), the
//     corners stay, e moves along the right side, and the interior vertices
//     solve x_i = sum_j w_ij(t) x_j (Eigen SparseLU).
//
// What is proven. The checks of step 5 make the stored source and target an
// exact compatible triangulation of the box (a triangulated disk whose
// triangles are all positive, over a simple boundary, is an embedding:
// summed winding numbers cover each point once). In real arithmetic, at
// every t in [0, 1] the boundary is a convex polygon traversed once whose
// only collinear boundary vertices c1, e, c2 share no interior edge, and
// every interior vertex is a convex combination with positive weights of its
// neighbours; by Floater's theorem (2003, Theorem 6.1) the map is one-to-one
// and every triangle is positive. So every frame is an embedding, its ring
// (a cycle of it) is a simple polygon, and the interior stays inside it.
// Mean value coordinates reproduce linear functions, so the frames at t = 0
// and t = 1 are the source and the target.
//
// What holds only up to rounding: the weights and the linear solve, so a
// frame is an embedding up to rounding; it is not certified here (check the
// triangles of `positions_at(t)` with exact orientation where it matters;
// the tests do at t = 0.05, 0.1, ..., 0.95); the reproduction of the inputs
// at t = 0 and t = 1 (measured within 1e-12 of the box's size). A
// construction that rounds a triangle to a non-positive one is refused
// (Invalid_argument_error), never returned. Convex-combination frames can
// be squeezed exponentially (a long ladder of triangles, a deep channel),
// beyond what doubles resolve: seen with a 2,000-point spiral cut along a
// path of 2,000 points (before the tracks of step 3), not since in the
// tests and stress runs (spirals, combs, random star pairs, n up to 2,000).
//
// Cost: choosing the cut and the collar, O(n) CDTs and O(n^2) integer tests
// at most; the overlay (4b) O(n^2) crossings in the worst case, the usual
// path (4a) tens of Steiner points; a frame, one sparse LU factorisation
// (COLAMD) of the interior vertices' system.
#ifndef FUZZYMORPH_INTERPOLATION_CONVEX_COMBINATION_MORPH_H
#define FUZZYMORPH_INTERPOLATION_CONVEX_COMBINATION_MORPH_H

#include <fuzzymorph/exceptions.h>
#include <fuzzymorph/interpolation/convex_combination_morph_options.h>
#include <fuzzymorph/triangulation/compatible_triangulation.h>

#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_2.h>
#include <CGAL/Triangulation_face_base_with_info_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include <Eigen/Sparse>
#include <Eigen/SparseLU>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <functional>
#include <future>
#include <initializer_list>
#include <limits>
#include <map>
#include <optional>
#include <queue>
#include <string>
#include <system_error>
#include <tuple>
#include <utility>
#include <vector>

namespace fuzzymorph {

namespace internal {
namespace convex_combination {

using Point = std::array<double, 2>;
using Triangle = std::array<std::size_t, 3>;
using Edge = std::array<std::size_t, 2>;

/// The overlay of two triangulations (without interior vertices) of one
/// N-gon. Vertices below N are the polygon's; vertex N + c is crossing c, at
/// parameter `s_param` along the first triangulation's diagonal `s_edge`
/// (from s_edge[0]) and `t_param` along the second's `t_edge`.
struct Polygon_overlay {
  struct Crossing {
    Edge s_edge;
    double s_param;
    Edge t_edge;
    double t_param;
  };
  std::vector<Crossing> crossings;
  std::vector<Triangle> triangles;  // counter-clockwise
};

/// The diagonals (a < b) of a triangulation of the N-gon 0, ..., N - 1;
/// throws unless every polygon edge is in one triangle, as i -> i + 1, and
/// every other edge in two, in opposite directions.
inline std::vector<Edge> polygon_diagonals(std::size_t n, const std::vector<Triangle>& triangles, const char* which) {
  if (triangles.size() + 2 != n)
    throw Invalid_argument_error(std::string("convex combination morph: the ") + which + " triangulation has " +
                                 std::to_string(triangles.size()) + " triangles for a polygon of " + std::to_string(n) +
                                 " vertices");
  std::map<Edge, int> directed;  // +1 per a -> b with a < b, -1 per b -> a
  for (const Triangle& t : triangles)
    for (int q = 0; q < 3; ++q) {
      const std::size_t a = t[q], b = t[(q + 1) % 3];
      if (a >= n || b >= n || a == b)
        throw Invalid_argument_error(std::string("convex combination morph: the ") + which +
                                     " triangulation has a bad triangle");
      directed[{std::min(a, b), std::max(a, b)}] += a < b ? 1 : 2;
    }
  std::vector<Edge> diagonals;
  for (const auto& [edge, count] : directed) {
    const bool boundary = edge[1] == edge[0] + 1 || (edge[0] == 0 && edge[1] == n - 1);
    // A boundary edge i -> i + 1 once; n - 1 -> 0 is the pair (0, n - 1) taken downwards.
    const int wanted_boundary = edge[1] == edge[0] + 1 ? 1 : 2;
    if (boundary ? count != wanted_boundary : count != 3)
      throw Invalid_argument_error(std::string("convex combination morph: the ") + which +
                                   " triangulation is not a triangulation of its polygon");
    if (!boundary) diagonals.push_back(edge);
  }
  return diagonals;
}

/// Aronov-Seidel-Souvaine overlay of two triangulations of one N-gon, done on
/// the combinatorics of a convex polygon (the regular N-gon):
///  - diagonals (a, b) and (c, d) cross iff exactly one of c, d is strictly
///    between a and b;
///  - along (a, b) (a < b), the diagonals of the other triangulation that
///    cross it are ordered from a by their endpoint inside (a, b), ascending,
///    then by their other endpoint counted past b, descending: they do not
///    cross each other, so the parts of the polygon they cut off on a's side
///    are nested, and the smaller part's diagonal crosses (a, b) nearer a;
///  - around a crossing of (a, b) with (c, d), counter-clockwise: towards b,
///    towards the endpoint outside (a, b) (on the left of a -> b, since the
///    polygon runs counter-clockwise), towards a, towards the one inside;
///  - around polygon vertex u, the edges are in the order of their far
///    polygon endpoint counted from u.
/// The faces are convex (each lies in one triangle of each triangulation)
/// and are cut into fans. Crossing positions along their diagonals come from
/// the inscribed triangles' areas, 2 |sin sin sin| of half arcs, so that no
/// difference of nearby points is rounded.
inline Polygon_overlay overlay_polygon_triangulations(std::size_t n, const std::vector<Triangle>& first,
                                                      const std::vector<Triangle>& second) {
  const std::vector<Edge> s_diagonals = polygon_diagonals(n, first, "first");
  std::vector<Edge> t_diagonals = polygon_diagonals(n, second, "second");
  {  // a diagonal of both is drawn once
    std::vector<Edge> kept;
    for (const Edge& e : t_diagonals)
      if (!std::binary_search(s_diagonals.begin(), s_diagonals.end(), e)) kept.push_back(e);
    t_diagonals.swap(kept);
  }
  const double pi = 3.14159265358979323846;
  const auto half_arc_sine = [n, pi](std::size_t i, std::size_t j) {
    const std::size_t d = i > j ? i - j : j - i;
    return std::sin(pi * static_cast<double>(d) / static_cast<double>(n));
  };
  // The parameter from a towards b of the crossing of (a, b) with (c, d):
  // area(a, c, d) / (area(a, c, d) + area(b, c, d)).
  const auto parameter = [&](std::size_t a, std::size_t b, std::size_t c, std::size_t d) {
    const double u = half_arc_sine(a, c) * half_arc_sine(a, d);
    const double v = half_arc_sine(b, c) * half_arc_sine(b, d);
    return u / (u + v);
  };

  Polygon_overlay overlay;
  std::vector<std::vector<std::size_t>> along_s(s_diagonals.size()), along_t(t_diagonals.size());
  for (std::size_t i = 0; i < s_diagonals.size(); ++i) {
    const std::size_t a = s_diagonals[i][0], b = s_diagonals[i][1];
    for (std::size_t j = 0; j < t_diagonals.size(); ++j) {
      const std::size_t c = t_diagonals[j][0], d = t_diagonals[j][1];
      if (c == a || c == b || d == a || d == b) continue;
      const bool c_in = a < c && c < b, d_in = a < d && d < b;
      if (c_in == d_in) continue;
      along_s[i].push_back(overlay.crossings.size());
      along_t[j].push_back(overlay.crossings.size());
      overlay.crossings.push_back({{a, b}, parameter(a, b, c, d), {c, d}, parameter(c, d, a, b)});
    }
  }
  // Crossings along (a, b), from a; `other` names each one's other diagonal.
  const auto sort_along = [n](std::vector<std::size_t>& ids, std::size_t a, std::size_t b, const auto& other) {
    const auto key = [&](std::size_t id) {
      const Edge& e = other(id);
      const bool first_in = a < e[0] && e[0] < b;
      const std::size_t in = first_in ? e[0] : e[1], out = first_in ? e[1] : e[0];
      return std::pair<std::size_t, std::size_t>(in, out > b ? out : out + n);
    };
    std::sort(ids.begin(), ids.end(), [&](std::size_t x, std::size_t y) {
      const auto kx = key(x), ky = key(y);
      return kx.first != ky.first ? kx.first < ky.first : kx.second > ky.second;
    });
  };
  for (std::size_t i = 0; i < s_diagonals.size(); ++i)
    sort_along(along_s[i], s_diagonals[i][0], s_diagonals[i][1],
               [&](std::size_t id) -> const Edge& { return overlay.crossings[id].t_edge; });
  for (std::size_t j = 0; j < t_diagonals.size(); ++j)
    sort_along(along_t[j], t_diagonals[j][0], t_diagonals[j][1],
               [&](std::size_t id) -> const Edge& { return overlay.crossings[id].s_edge; });

  // Half-edges 2e (u -> v) and 2e + 1 (v -> u); `key` orders them
  // counter-clockwise around their origin.
  std::vector<std::size_t> origin;
  std::vector<std::size_t> key;
  const std::size_t vertices = n + overlay.crossings.size();
  // The key at crossing x of a half-edge towards polygon endpoint `towards`
  // of the diagonal it runs on.
  const auto crossing_key = [&](std::size_t x, std::size_t towards, bool on_s) -> std::size_t {
    const Polygon_overlay::Crossing& c = overlay.crossings[x - n];
    if (on_s) return towards == c.s_edge[1] ? 0 : 2;
    const std::size_t a = c.s_edge[0], b = c.s_edge[1];
    return a < towards && towards < b ? 3 : 1;
  };
  const auto add_chain = [&](std::size_t a, std::size_t b, const std::vector<std::size_t>& ids, bool on_s) {
    std::size_t previous = a;
    for (std::size_t k = 0; k <= ids.size(); ++k) {
      const std::size_t next = k < ids.size() ? n + ids[k] : b;
      origin.push_back(previous);
      key.push_back(previous < n ? (b + n - a) % n : crossing_key(previous, b, on_s));
      origin.push_back(next);
      key.push_back(next < n ? (a + n - b) % n : crossing_key(next, a, on_s));
      previous = next;
    }
  };
  for (std::size_t u = 0; u < n; ++u) add_chain(u, (u + 1) % n, {}, true);
  for (std::size_t i = 0; i < s_diagonals.size(); ++i) add_chain(s_diagonals[i][0], s_diagonals[i][1], along_s[i], true);
  for (std::size_t j = 0; j < t_diagonals.size(); ++j)
    add_chain(t_diagonals[j][0], t_diagonals[j][1], along_t[j], false);

  std::vector<std::vector<std::size_t>> around(vertices);
  for (std::size_t h = 0; h < origin.size(); ++h) around[origin[h]].push_back(h);
  std::vector<std::size_t> position(origin.size());
  for (std::vector<std::size_t>& hs : around) {
    std::sort(hs.begin(), hs.end(), [&](std::size_t x, std::size_t y) { return key[x] < key[y]; });
    for (std::size_t p = 0; p < hs.size(); ++p) position[hs[p]] = p;
  }
  // The face on the left of h continues with the half-edge before h's twin
  // around h's target.
  const auto next = [&](std::size_t h) {
    const std::size_t twin = h ^ 1;
    const std::vector<std::size_t>& hs = around[origin[twin]];
    return hs[(position[twin] + hs.size() - 1) % hs.size()];
  };
  std::vector<bool> done(origin.size(), false);
  for (std::size_t u = 0; u < n; ++u) done[2 * u + 1] = true;  // (u + 1 -> u): the outer face
  std::vector<std::size_t> face;
  for (std::size_t h0 = 0; h0 < origin.size(); ++h0) {
    if (done[h0]) continue;
    face.clear();
    std::size_t h = h0;
    do {
      if (done[h] || face.size() > origin.size())
        throw Invalid_argument_error("convex combination morph: the overlay of the triangulations is inconsistent");
      done[h] = true;
      face.push_back(origin[h]);
      h = next(h);
    } while (h != h0);
    if (face.size() < 3)
      throw Invalid_argument_error("convex combination morph: the overlay of the triangulations is inconsistent");
    for (std::size_t k = 1; k + 1 < face.size(); ++k) overlay.triangles.push_back({face[0], face[k], face[k + 1]});
  }
  return overlay;
}

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;

inline Kernel::Point_2 to_cgal(const Point& p) { return {p[0], p[1]}; }

inline CGAL::Orientation orientation(const Point& a, const Point& b, const Point& c) {
  return CGAL::orientation(to_cgal(a), to_cgal(b), to_cgal(c));
}

/// The vertices of a cut annulus, counter-clockwise around the cut disk:
/// 0 the left copy of outer o, s the outer vertex o + s (s = 1..K-1), K + m -
/// j the right copy of the path's point p_j (j = 0..m; p_0 is inner k, p_m
/// outer o), K + m + s the inner vertex k - s (s = 1..n-1), and (K + m + n +
/// j) mod N the left copy of p_j; N = n + K + 2m. Labels: inner i is i, outer
/// j is n + j, p_j (j = 1..m-1) is n + K + j - 1.
struct Cut_layout {
  std::size_t n, outer, k, o, m;

  std::size_t size() const { return n + outer + 2 * m; }
  std::size_t path_label(std::size_t j) const { return j == 0 ? k : j == m ? n + o : n + outer + j - 1; }
  /// The label's place on the path, or m + 1 when it is not on it.
  std::size_t path_place(std::size_t label) const {
    if (label == k) return 0;
    if (label == n + o) return m;
    if (label >= n + outer) return label - n - outer + 1;
    return m + 1;
  }
  std::size_t index(std::size_t label, bool left) const {
    const std::size_t j = path_place(label);
    if (j <= m) return left ? (outer + m + n + j) % size() : outer + m - j;
    if (label >= n) return (label - n + outer - o) % outer;
    return outer + m + (k + n - label) % n;
  }
};

/// The annulus between an inner ring (simple, counter-clockwise) and an outer
/// convex polygon (counter-clockwise, weakly convex allowed) around it,
/// triangulated by a CDT of both and, when `cut`, a path from inner vertex k
/// through the given points to outer vertex o. Vertex labels: inner i is i,
/// outer j is n + j, the path's point p_j (j = 1..m-1) is n + K + j - 1.
class Annulus_triangulation {
public:
  struct Face_info {
    bool annulus = false;
    unsigned char left = 0;  // bit q: vertex q is a path point seen from the path's left
  };
  using Vb = CGAL::Triangulation_vertex_base_with_info_2<std::size_t, Kernel>;
  using Fb = CGAL::Constrained_triangulation_face_base_2<Kernel, CGAL::Triangulation_face_base_with_info_2<Face_info, Kernel>>;
  using Tds = CGAL::Triangulation_data_structure_2<Vb, Fb>;
  using Cdt = CGAL::Constrained_Delaunay_triangulation_2<Kernel, Tds, CGAL::No_constraint_intersection_tag>;

  Annulus_triangulation(const std::vector<Point>& inner, const std::vector<Point>& outer, std::size_t k,
                        std::size_t o, const std::vector<Point>& path, bool cut)
      : n_(inner.size()), outer_(outer.size()), k_(k), o_(o), m_(cut ? path.size() + 1 : 0) {
    std::vector<Point> points(inner);
    points.insert(points.end(), outer.begin(), outer.end());
    if (cut) points.insert(points.end(), path.begin(), path.end());
    handles_.reserve(points.size());
    for (std::size_t i = 0; i < points.size(); ++i) {
      auto v = cdt_.insert(to_cgal(points[i]));
      if (cdt_.number_of_vertices() != i + 1)
        throw Invalid_argument_error("convex combination morph: two points of the annulus coincide");
      v->info() = i;
      handles_.push_back(v);
    }
    for (std::size_t i = 0; i < n_; ++i) cdt_.insert_constraint(handles_[i], handles_[(i + 1) % n_]);
    for (std::size_t j = 0; j < outer_; ++j)
      cdt_.insert_constraint(handles_[n_ + j], handles_[n_ + (j + 1) % outer_]);
    for (std::size_t j = 0; j < m_; ++j) cdt_.insert_constraint(handles_[path_label(j)], handles_[path_label(j + 1)]);
    mark_annulus();
    if (cut) mark_sides();
  }

  const Cdt& cdt() const { return cdt_; }
  Cdt::Vertex_handle vertex(std::size_t label) const { return handles_[label]; }
  bool is_inner_edge(Cdt::Face_handle f, int i) const {
    const std::size_t a = f->vertex(Cdt::cw(i))->info(), b = f->vertex(Cdt::ccw(i))->info();
    return a < n_ && b < n_ && ((a + 1) % n_ == b || (b + 1) % n_ == a);
  }

  std::size_t path_label(std::size_t j) const { return layout().path_label(j); }
  Cut_layout layout() const { return {n_, outer_, k_, o_, m_}; }

  /// The triangles of the cut annulus, by `Cut_layout` indices.
  std::vector<Triangle> cut_triangles() const {
    std::vector<Triangle> out;
    for (auto f = cdt_.finite_faces_begin(); f != cdt_.finite_faces_end(); ++f) {
      if (!f->info().annulus) continue;
      Triangle t;
      for (int q = 0; q < 3; ++q) t[q] = cut_index(f->vertex(q)->info(), (f->info().left >> q) & 1);
      out.push_back(t);
    }
    return out;
  }

  std::size_t cut_size() const { return layout().size(); }
  std::size_t cut_index(std::size_t label, bool left) const { return layout().index(label, left); }

private:
  // The faces reached from the outer polygon without crossing an inner edge.
  void mark_annulus() {
    std::queue<Cdt::Face_handle> queue;
    for (auto f = cdt_.all_faces_begin(); f != cdt_.all_faces_end(); ++f) f->info() = Face_info{};
    for (auto f = cdt_.finite_faces_begin(); f != cdt_.finite_faces_end(); ++f)
      for (int i = 0; i < 3; ++i)
        if (cdt_.is_infinite(f->neighbor(i)) && !f->info().annulus) {
          f->info().annulus = true;
          queue.push(f);
        }
    while (!queue.empty()) {
      const Cdt::Face_handle f = queue.front();
      queue.pop();
      for (int i = 0; i < 3; ++i) {
        const Cdt::Face_handle g = f->neighbor(i);
        if (cdt_.is_infinite(g) || g->info().annulus || is_inner_edge(f, i)) continue;
        g->info().annulus = true;
        queue.push(g);
      }
    }
  }

  // At each path point p_j, the faces counter-clockwise from the edge to
  // p_{j+1} (for outer o: to outer o + 1) up to the edge to p_{j-1} (for
  // inner k: to inner k + 1) lie on the path's left.
  void mark_sides() {
    for (std::size_t j = 0; j <= m_; ++j) {
      const Cdt::Vertex_handle centre = handles_[path_label(j)];
      const Cdt::Vertex_handle from = handles_[j == m_ ? n_ + (o_ + 1) % outer_ : path_label(j + 1)];
      const Cdt::Vertex_handle to = handles_[j == 0 ? (k_ + 1) % n_ : path_label(j - 1)];
      Cdt::Face_handle f;
      auto circulator = cdt_.incident_faces(centre), end = circulator;
      do {
        const int i = circulator->index(centre);
        if (!cdt_.is_infinite(circulator) && circulator->vertex(Cdt::ccw(i)) == from) f = circulator;
      } while (++circulator != end);
      if (f == Cdt::Face_handle())
        throw Invalid_argument_error("convex combination morph: the cut path is not an edge path of the annulus");
      for (std::size_t guard = 0;; ++guard) {
        const int i = f->index(centre);
        if (cdt_.is_infinite(f) || !f->info().annulus || guard > cdt_.number_of_faces())
          throw Invalid_argument_error("convex combination morph: the cut path does not split the annulus");
        f->info().left = static_cast<unsigned char>(f->info().left | (1u << i));
        if (f->vertex(Cdt::cw(i)) == to) break;
        f = f->neighbor(Cdt::ccw(i));
      }
    }
  }

  Cdt cdt_;
  std::vector<Cdt::Vertex_handle> handles_;
  std::size_t n_, outer_, k_, o_, m_;
};

/// Whether the segment from ring[k] to `end` (outside the ring) meets the
/// ring only at ring[k] (exact predicates).
inline bool segment_is_free(const std::vector<Point>& ring, std::size_t k, const Point& end) {
  const std::size_t n = ring.size();
  const Point& p = ring[k];
  const Kernel::Segment_2 segment(to_cgal(p), to_cgal(end));
  const double x0 = std::min(p[0], end[0]), x1 = std::max(p[0], end[0]);
  const double y0 = std::min(p[1], end[1]), y1 = std::max(p[1], end[1]);
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t j = (i + 1) % n;
    const Point &a = ring[i], &b = ring[j];
    if (std::max(a[0], b[0]) < x0 || std::min(a[0], b[0]) > x1 || std::max(a[1], b[1]) < y0 ||
        std::min(a[1], b[1]) > y1)
      continue;
    if (i == k || j == k) {
      // The edge leaves ring[k]: it blocks only by running along the segment.
      const Point& other = i == k ? b : a;
      if (orientation(p, end, other) == CGAL::COLLINEAR &&
          (other[0] - p[0]) * (end[0] - p[0]) + (other[1] - p[1]) * (end[1] - p[1]) > 0)
        return false;
      continue;
    }
    if (CGAL::do_intersect(segment, Kernel::Segment_2(to_cgal(a), to_cgal(b)))) return false;
  }
  return true;
}

inline double point_segment_distance(const Point& p, const Point& a, const Point& b) {
  const double dx = b[0] - a[0], dy = b[1] - a[1], length = dx * dx + dy * dy;
  const double s = length > 0 ? std::clamp(((p[0] - a[0]) * dx + (p[1] - a[1]) * dy) / length, 0.0, 1.0) : 0.0;
  return std::hypot(p[0] - a[0] - s * dx, p[1] - a[1] - s * dy);
}

/// The distance between segments ab and cd (0 when they meet, exactly decided).
inline double segment_distance(const Point& a, const Point& b, const Point& c, const Point& d) {
  if (CGAL::do_intersect(Kernel::Segment_2(to_cgal(a), to_cgal(b)), Kernel::Segment_2(to_cgal(c), to_cgal(d))))
    return 0;
  return std::min({point_segment_distance(a, c, d), point_segment_distance(b, c, d), point_segment_distance(c, a, b),
                   point_segment_distance(d, a, b)});
}

/// How far the segment from ring[k] to `end` keeps from the ring's edges
/// that do not end at ring[k]; 0 when it is not free.
inline double segment_clearance(const std::vector<Point>& ring, std::size_t k, const Point& end) {
  if (!segment_is_free(ring, k, end)) return 0;
  const std::size_t n = ring.size();
  double clearance = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < n; ++i)
    if (i != k && (i + 1) % n != k) clearance = std::min(clearance, segment_distance(ring[k], end, ring[i], ring[(i + 1) % n]));
  return clearance;
}

/// A path from inner[k] to outer[o] through the annulus: centroids and
/// shared-edge midpoints of a shortest chain of triangles of the CDT of both
/// (every piece lies in one open triangle, so the path is simple and touches
/// the boundary only at its ends). Returns the points between the ends.
inline std::vector<Point> dual_path(const std::vector<Point>& inner, const std::vector<Point>& outer, std::size_t k,
                                    std::size_t o) {
  const Annulus_triangulation annulus(inner, outer, k, o, {}, false);
  using Cdt = Annulus_triangulation::Cdt;
  const Cdt& cdt = annulus.cdt();
  std::map<Cdt::Face_handle, Cdt::Face_handle> parent;
  std::queue<Cdt::Face_handle> queue;
  auto circulator = cdt.incident_faces(annulus.vertex(k)), end = circulator;
  do {
    if (!cdt.is_infinite(circulator) && circulator->info().annulus) {
      parent[circulator] = Cdt::Face_handle();
      queue.push(circulator);
    }
  } while (++circulator != end);
  const Cdt::Vertex_handle target = annulus.vertex(inner.size() + o);
  Cdt::Face_handle goal;
  while (!queue.empty()) {
    const Cdt::Face_handle f = queue.front();
    queue.pop();
    if (f->has_vertex(target)) {
      goal = f;
      break;
    }
    for (int i = 0; i < 3; ++i) {
      const Cdt::Face_handle g = f->neighbor(i);
      if (cdt.is_infinite(g) || !g->info().annulus || annulus.is_inner_edge(f, i) || parent.count(g)) continue;
      parent[g] = f;
      queue.push(g);
    }
  }
  if (goal == Cdt::Face_handle())
    throw Invalid_argument_error("convex combination morph: no path from the ring to the box");
  std::vector<Cdt::Face_handle> chain;
  for (Cdt::Face_handle f = goal; f != Cdt::Face_handle(); f = parent[f]) chain.push_back(f);
  std::reverse(chain.begin(), chain.end());
  const auto point = [](const Kernel::Point_2& p) { return Point{p.x(), p.y()}; };
  const auto centroid = [&](Cdt::Face_handle f) {
    const Point a = point(f->vertex(0)->point()), b = point(f->vertex(1)->point()), c = point(f->vertex(2)->point());
    return Point{(a[0] + b[0] + c[0]) / 3, (a[1] + b[1] + c[1]) / 3};
  };
  std::vector<Point> path;
  for (std::size_t i = 0; i < chain.size(); ++i) {
    path.push_back(centroid(chain[i]));
    if (i + 1 == chain.size()) break;
    const int shared = chain[i]->index(chain[i + 1]);
    const Point a = point(chain[i]->vertex(Cdt::cw(shared))->point()),
                b = point(chain[i]->vertex(Cdt::ccw(shared))->point());
    path.push_back({(a[0] + b[0]) / 2, (a[1] + b[1]) / 2});
  }
  return path;
}

/// Adds points to a path (the points strictly between `start` and `end`)
/// until it has `count`: a straight path is cut evenly, otherwise its
/// longest piece is halved, so the path's shape does not change.
inline std::vector<Point> subdivide_path(const Point& start, std::vector<Point> path, const Point& end,
                                         std::size_t count) {
  if (path.size() >= count) return path;
  if (path.empty()) {
    for (std::size_t j = 1; j <= count; ++j) {
      const double s = static_cast<double>(j) / static_cast<double>(count + 1);
      // a horizontal path stays exactly horizontal
      path.push_back({start[0] + s * (end[0] - start[0]), end[1] == start[1] ? start[1] : start[1] + s * (end[1] - start[1])});
    }
    return path;
  }
  while (path.size() < count) {
    std::size_t longest = 0;
    double length = -1;
    for (std::size_t j = 0; j <= path.size(); ++j) {
      const Point& a = j == 0 ? start : path[j - 1];
      const Point& b = j == path.size() ? end : path[j];
      const double l = std::hypot(b[0] - a[0], b[1] - a[1]);
      if (l > length) length = l, longest = j;
    }
    const Point& a = longest == 0 ? start : path[longest - 1];
    const Point& b = longest == path.size() ? end : path[longest];
    const Point mid{(a[0] + b[0]) / 2, (a[1] + b[1]) / 2};
    path.insert(path.begin() + static_cast<std::ptrdiff_t>(longest), mid);
  }
  return path;
}

/// One annulus to triangulate compatibly: inner rings and outer convex
/// polygons with corresponding vertices, cut from inner vertex k to outer
/// vertex o along paths with as many points in both (the points between the
/// ends).
struct Annulus_plan {
  std::vector<Point> inner_source, inner_target, outer_source, outer_target;
  std::size_t k = 0, o = 0;
  std::vector<Point> source_path, target_path;
};

/// How many pairs of diagonals of a convex n-gon, one from each list (ends
/// e[0] < e[1]), cross: their ends interleave, a < c < b < d or
/// c < a < d < b. By a Fenwick tree over the ends, O((|first| + |second|)
/// log n): the candidate annuli of 20,000-point rings are counted in
/// milliseconds rather than by 4e8 pair tests each.
inline std::size_t interleaving_pairs(std::size_t n, const std::vector<Edge>& first, const std::vector<Edge>& second) {
  // The pairs (e, f) of `outer` and `inner` with e[0] < f[0] < e[1] < f[1]:
  // e taken by decreasing e[1], every f with f[1] > e[1] entered at f[0].
  const auto count_one_way = [n](std::vector<Edge> outer, std::vector<Edge> inner) {
    const auto by_far_end = [](const Edge& x, const Edge& y) { return x[1] > y[1]; };
    std::sort(outer.begin(), outer.end(), by_far_end);
    std::sort(inner.begin(), inner.end(), by_far_end);
    std::vector<std::size_t> tree(n + 1, 0);
    const auto prefix = [&tree](std::size_t end) {  // entries at positions < end
      std::size_t sum = 0;
      for (std::size_t i = end; i > 0; i -= i & (~i + 1)) sum += tree[i];
      return sum;
    };
    std::size_t count = 0, entered = 0;
    for (const Edge& e : outer) {
      for (; entered < inner.size() && inner[entered][1] > e[1]; ++entered)
        for (std::size_t i = inner[entered][0] + 1; i <= n; i += i & (~i + 1)) ++tree[i];
      count += prefix(e[1]) - prefix(e[0] + 1);
    }
    return count;
  };
  return count_one_way(first, second) + count_one_way(second, first);
}

/// The number of crossings the plan's overlay will have (the annulus
/// Steiner points it adds besides the path's), without building it.
inline std::size_t overlay_crossings(const Annulus_plan& plan) {
  const Annulus_triangulation source(plan.inner_source, plan.outer_source, plan.k, plan.o, plan.source_path, true);
  const Annulus_triangulation target(plan.inner_target, plan.outer_target, plan.k, plan.o, plan.target_path, true);
  const std::size_t n = source.cut_size();
  return interleaving_pairs(n, polygon_diagonals(n, source.cut_triangles(), "first"),
                            polygon_diagonals(n, target.cut_triangles(), "second"));
}

/// The plan's compatible triangulation: both cut annuli triangulated (CDT)
/// and overlaid, the copies of the path merged. Local vertex ids: inner i
/// is i, outer j is n + j, the path's points n + K + (0..m-2), then the
/// crossings; `source` and `target` hold all of them.
struct Annulus_overlay {
  std::vector<Point> source, target;
  std::vector<Triangle> triangles;
  std::size_t crossings = 0;
};

inline Annulus_overlay compatible_annulus(const Annulus_plan& plan) {
  const Annulus_triangulation source(plan.inner_source, plan.outer_source, plan.k, plan.o, plan.source_path, true);
  const Annulus_triangulation target(plan.inner_target, plan.outer_target, plan.k, plan.o, plan.target_path, true);
  const std::size_t cut = source.cut_size();
  const Polygon_overlay overlay = overlay_polygon_triangulations(cut, source.cut_triangles(), target.cut_triangles());
  const std::size_t n = plan.inner_source.size(), outer = plan.outer_source.size(), path = plan.source_path.size();
  Annulus_overlay out;
  for (auto [points, inner, outer_points, path_points] :
       {std::make_tuple(&out.source, &plan.inner_source, &plan.outer_source, &plan.source_path),
        std::make_tuple(&out.target, &plan.inner_target, &plan.outer_target, &plan.target_path)}) {
    points->insert(points->end(), inner->begin(), inner->end());
    points->insert(points->end(), outer_points->begin(), outer_points->end());
    points->insert(points->end(), path_points->begin(), path_points->end());
  }
  // Both copies of a path point are one local vertex.
  std::vector<std::size_t> local(cut);
  for (std::size_t label = 0; label < n + outer + path; ++label)
    for (bool left : {false, true}) local[source.cut_index(label, left)] = label;
  const auto along = [](const Point& a, const Point& b, double s) {
    return Point{a[0] + s * (b[0] - a[0]), a[1] + s * (b[1] - a[1])};
  };
  for (const Polygon_overlay::Crossing& c : overlay.crossings) {
    out.source.push_back(along(out.source[local[c.s_edge[0]]], out.source[local[c.s_edge[1]]], c.s_param));
    out.target.push_back(along(out.target[local[c.t_edge[0]]], out.target[local[c.t_edge[1]]], c.t_param));
  }
  const std::size_t first_crossing = n + outer + path;
  for (const Triangle& t : overlay.triangles) {
    Triangle g;
    for (int q = 0; q < 3; ++q) g[q] = t[q] < cut ? local[t[q]] : first_crossing + (t[q] - cut);
    out.triangles.push_back(g);
  }
  out.crossings = overlay.crossings.size();
  return out;
}

/// The unit vector halving the counter-clockwise sweep at `centre` from the
/// direction to `from` to the direction to `to`.
inline Point sector_bisector(const Point& centre, const Point& from, const Point& to) {
  const double pi = 3.14159265358979323846;
  const double a = std::atan2(from[1] - centre[1], from[0] - centre[0]);
  double sweep = std::atan2(to[1] - centre[1], to[0] - centre[0]) - a;
  while (sweep <= 0) sweep += 2 * pi;
  while (sweep > 2 * pi) sweep -= 2 * pi;
  return {std::cos(a + sweep / 2), std::sin(a + sweep / 2)};
}

/// The plan's compatible triangulation by `compatible_triangulation` (its
/// CDT fast paths, common diagonals and compatible ears need far fewer
/// Steiner points than the overlay wherever the two annuli are alike): the
/// cut disk is opened into a simple polygon, each copy of a path point moved
/// into its own side by a thousandth of the path's clearance, triangulated,
/// and the copies merged again. Empty when that throws, or when after the
/// merge a triangle is not positive in both (exact check); the caller then
/// overlays instead.
inline std::optional<Annulus_overlay> channel_annulus(const Annulus_plan& plan) {
  const std::size_t n = plan.inner_source.size(), outer = plan.outer_source.size(), m = plan.source_path.size() + 1;
  const Cut_layout layout{n, outer, plan.k, plan.o, m};
  const std::size_t cut = layout.size(), labels = n + outer + m - 1;
  std::array<std::vector<Point>, 2> base, opened;
  for (int side = 0; side < 2; ++side) {
    const std::vector<Point>& inner = side == 0 ? plan.inner_source : plan.inner_target;
    const std::vector<Point>& outer_points = side == 0 ? plan.outer_source : plan.outer_target;
    const std::vector<Point>& path = side == 0 ? plan.source_path : plan.target_path;
    base[side] = inner;
    base[side].insert(base[side].end(), outer_points.begin(), outer_points.end());
    base[side].insert(base[side].end(), path.begin(), path.end());
    const std::vector<Point>& at = base[side];
    const auto on_path = [&](std::size_t j) -> const Point& { return at[layout.path_label(j)]; };
    // The path's clearance: its pieces' lengths and their distances from
    // the edges (inner, outer, path) they do not share a point with.
    std::vector<Edge> edges;
    for (std::size_t i = 0; i < n; ++i) edges.push_back({i, (i + 1) % n});
    for (std::size_t j = 0; j < outer; ++j) edges.push_back({n + j, n + (j + 1) % outer});
    for (std::size_t j = 0; j < m; ++j) edges.push_back({layout.path_label(j), layout.path_label(j + 1)});
    double clearance = std::numeric_limits<double>::infinity();
    for (std::size_t j = 0; j < m; ++j) {
      const std::size_t a = layout.path_label(j), b = layout.path_label(j + 1);
      clearance = std::min(clearance, std::hypot(at[b][0] - at[a][0], at[b][1] - at[a][1]));
      for (const Edge& e : edges)
        if (e[0] != a && e[0] != b && e[1] != a && e[1] != b)
          clearance = std::min(clearance, segment_distance(at[a], at[b], at[e[0]], at[e[1]]));
    }
    const double shift = 1e-3 * clearance;
    opened[side].assign(cut, Point{0, 0});
    for (std::size_t label = 0; label < labels; ++label) {
      const std::size_t j = layout.path_place(label);
      if (j > m) {
        opened[side][layout.index(label, false)] = at[label];
        continue;
      }
      // The left side: from the next point (outer o + 1 at the end) round to
      // the one before (inner k + 1 at the start); the right: the rest.
      const Point& left_from = j == m ? outer_points[(plan.o + 1) % outer] : on_path(j + 1);
      const Point& left_to = j == 0 ? inner[(plan.k + 1) % n] : on_path(j - 1);
      const Point& right_from = j == 0 ? inner[(plan.k + n - 1) % n] : on_path(j - 1);
      const Point& right_to = j == m ? outer_points[(plan.o + outer - 1) % outer] : on_path(j + 1);
      const Point left = sector_bisector(at[label], left_from, left_to);
      const Point right = sector_bisector(at[label], right_from, right_to);
      opened[side][layout.index(label, true)] = {at[label][0] + shift * left[0], at[label][1] + shift * left[1]};
      opened[side][layout.index(label, false)] = {at[label][0] + shift * right[0], at[label][1] + shift * right[1]};
    }
  }
  Compatible_triangulation triangulation;
  try {
    triangulation = ::fuzzymorph::compatible_triangulation(opened[0], opened[1]);
  } catch (const std::exception&) {
    return std::nullopt;
  }
  std::vector<std::size_t> local(triangulation.source.size());
  for (std::size_t label = 0; label < labels; ++label)
    for (bool left : {false, true}) local[layout.index(label, left)] = label;
  for (std::size_t v = cut; v < local.size(); ++v) local[v] = labels + (v - cut);
  Annulus_overlay out;
  out.source = base[0], out.target = base[1];
  out.source.insert(out.source.end(), triangulation.source.begin() + static_cast<std::ptrdiff_t>(cut), triangulation.source.end());
  out.target.insert(out.target.end(), triangulation.target.begin() + static_cast<std::ptrdiff_t>(cut), triangulation.target.end());
  for (const auto& t : triangulation.triangles) {
    const Triangle g{local[t[0]], local[t[1]], local[t[2]]};
    if (orientation(out.source[g[0]], out.source[g[1]], out.source[g[2]]) != CGAL::LEFT_TURN ||
        orientation(out.target[g[0]], out.target[g[1]], out.target[g[2]]) != CGAL::LEFT_TURN)
      return std::nullopt;
    out.triangles.push_back(g);
  }
  return out;
}

/// tan(theta / 2) for the angle theta at the origin from a to b (0 < theta <
/// pi for a positive triangle): cross / (|a||b| + dot) for an acute angle,
/// (|a||b| - dot) / cross for an obtuse one, so that nothing cancels; the
/// cross product by Kahan's fused multiply-add determinant. Where rounding
/// still leaves no positive value (a triangle flat to 1e-16) a tiny or huge
/// positive one stands in: any positive weights give an embedding (only the
/// reproduction of the inputs at t = 0 and 1 needs the exact ones).
inline double half_angle_tangent(double ax, double ay, double bx, double by) {
  const double w = ay * bx;
  const double cross = std::fma(ax, by, -w) + std::fma(-ay, bx, w);
  const double dot = ax * bx + ay * by, lengths = std::hypot(ax, ay) * std::hypot(bx, by);
  const double tangent = dot >= 0 ? cross / (lengths + dot) : (lengths - dot) / cross;
  if (tangent > 0 && tangent < 1e100) return tangent;
  return dot >= 0 ? 1e-100 : 1e100;
}

/// One incident triangle (v, a, b)'s share of v's mean value weights, to a
/// and to b: tan(angle at v / 2) / |a - v| and / |b - v| (not normalised).
inline std::array<double, 2> mean_value_terms(const Point& v, const Point& a, const Point& b) {
  const double ax = a[0] - v[0], ay = a[1] - v[1], bx = b[0] - v[0], by = b[1] - v[1];
  const double half_tangent = half_angle_tangent(ax, ay, bx, by);
  return {half_tangent / std::hypot(ax, ay), half_tangent / std::hypot(bx, by)};
}

/// Mean value weights of every interior vertex (Floater 2003): per incident
/// triangle (v, a, b), tan(angle at v / 2) / |a - v| to a and likewise to b,
/// normalised.
inline std::vector<double> mean_value_weights(const std::vector<Point>& positions,
                                              const std::vector<Triangle>& triangles, std::size_t interior,
                                              const std::vector<std::size_t>& row_begin,
                                              const std::vector<std::size_t>& column) {
  std::vector<double> weight(column.size(), 0.0);
  const auto add = [&](std::size_t v, std::size_t u, double w) {
    const auto first = column.begin() + static_cast<std::ptrdiff_t>(row_begin[v]);
    const auto last = column.begin() + static_cast<std::ptrdiff_t>(row_begin[v + 1]);
    weight[static_cast<std::size_t>(std::lower_bound(first, last, u) - column.begin())] += w;
  };
  for (const Triangle& t : triangles)
    for (int q = 0; q < 3; ++q) {
      const std::size_t v = t[q], a = t[(q + 1) % 3], b = t[(q + 2) % 3];
      if (v >= interior) continue;
      const std::array<double, 2> w = mean_value_terms(positions[v], positions[a], positions[b]);
      add(v, a, w[0]);
      add(v, b, w[1]);
    }
  for (std::size_t v = 0; v < interior; ++v) {
    double sum = 0;
    for (std::size_t e = row_begin[v]; e < row_begin[v + 1]; ++e) sum += weight[e];
    for (std::size_t e = row_begin[v]; e < row_begin[v + 1]; ++e) weight[e] /= sum;
  }
  return weight;
}

/// The point of the kernel of a vertex's link (the points left of every link
/// edge a -> b, the region where the vertex's triangles are all positive)
/// nearest `p`, moved a tenth of the way towards the kernel's centroid so
/// that it lies strictly inside; nullopt where the kernel is empty or too
/// thin to hold a point in double.
inline std::optional<Point> kernel_point_near(const Point& p, const std::vector<Edge>& link,
                                              const std::vector<Point>& positions) {
  double x0 = p[0], x1 = p[0], y0 = p[1], y1 = p[1];
  for (const Edge& e : link)
    for (const std::size_t u : e) {
      x0 = std::min(x0, positions[u][0]), x1 = std::max(x1, positions[u][0]);
      y0 = std::min(y0, positions[u][1]), y1 = std::max(y1, positions[u][1]);
    }
  std::vector<Point> region{{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
  for (const Edge& e : link) {
    const Point a = positions[e[0]], b = positions[e[1]];
    const auto side = [&](const Point& q) { return (b[0] - a[0]) * (q[1] - a[1]) - (b[1] - a[1]) * (q[0] - a[0]); };
    std::vector<Point> clipped;
    for (std::size_t k = 0; k < region.size(); ++k) {
      const Point& u = region[k];
      const Point& w = region[(k + 1) % region.size()];
      const double su = side(u), sw = side(w);
      if (su > 0) clipped.push_back(u);
      if ((su > 0) != (sw > 0) && su != sw) {
        const double f = su / (su - sw);
        clipped.push_back({u[0] + f * (w[0] - u[0]), u[1] + f * (w[1] - u[1])});
      }
    }
    region = std::move(clipped);
    if (region.size() < 3) return std::nullopt;
  }
  Point centroid{0, 0};
  for (const Point& q : region) centroid = {centroid[0] + q[0], centroid[1] + q[1]};
  centroid = {centroid[0] / static_cast<double>(region.size()), centroid[1] / static_cast<double>(region.size())};
  Point nearest = centroid;
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < region.size(); ++k) {
    const Point& u = region[k];
    const Point& w = region[(k + 1) % region.size()];
    const double dx = w[0] - u[0], dy = w[1] - u[1], length2 = dx * dx + dy * dy;
    const double f = length2 > 0 ? std::clamp(((p[0] - u[0]) * dx + (p[1] - u[1]) * dy) / length2, 0.0, 1.0) : 0.0;
    const Point q{u[0] + f * dx, u[1] + f * dy};
    const double d = std::hypot(q[0] - p[0], q[1] - p[1]);
    if (d < best) best = d, nearest = q;
  }
  return Point{nearest[0] + 0.1 * (centroid[0] - nearest[0]), nearest[1] + 0.1 * (centroid[1] - nearest[1])};
}

}  // namespace convex_combination
}  // namespace internal

/// A morph between two simple counter-clockwise rings with corresponding
/// points, through one compatible triangulation of a box around both, whose
/// every frame is a convex-combination (Tutte) embedding: see the top of this
/// file for the construction, what is proven and what is up to rounding.
///
/// Vertex layout of `triangles()` and `positions_at(t)`: [0, n) the ring
/// points in ring order; then the interior Steiner points in the order of
/// the `Compatible_triangulation`; then the annulus Steiner points (the cut
/// path's points, then the overlay's crossings); the last five are the
/// boundary: e (on the box's right side), then the corners c0..c3
/// counter-clockwise from the lower left.
class Convex_combination_morph {
public:
  using Point = std::array<double, 2>;
  using Triangle = std::array<std::size_t, 3>;

  /// `interior`: a compatible triangulation of the two rings (its first
  /// `boundary_points` points must be the rings, exactly; its triangles
  /// counter-clockwise in both). Throws `Invalid_argument_error` with the
  /// reason for rings of unequal sizes, fewer than 3 points, non-finite
  /// coordinates, a ring that is not simple or not counter-clockwise, an
  /// interior triangulation that does not match the rings or is not a
  /// triangulation of them, a bad margin, or a construction that rounds a
  /// triangle to a non-positive one.
  Convex_combination_morph(const std::vector<Point>& source_ring, const std::vector<Point>& target_ring,
                           const Compatible_triangulation& interior,
                           const Convex_combination_morph_options& options = {}) {
    check_input(source_ring, target_ring, options);
    n_ = source_ring.size();
    take_interior(source_ring, target_ring, interior);
    take_annulus(build_annulus(source_ring, target_ring, options));
    finish();
  }

  /// The same, with the interior triangulated by
  /// `compatible_triangulation(source_ring, target_ring, triangulation)`
  /// (which throws its own errors where it cannot triangulate them). With
  /// `options.concurrent`, and rings of at least
  /// `options.concurrent_from_points` points, the annulus is built on a
  /// second thread meanwhile (one thread where none can be started); the
  /// morph is the same.
  Convex_combination_morph(const std::vector<Point>& source_ring, const std::vector<Point>& target_ring,
                           const Compatible_triangulation_options& triangulation,
                           const Convex_combination_morph_options& options = {}) {
    check_input(source_ring, target_ring, options);
    n_ = source_ring.size();
    std::future<Annulus> annulus;
    if (options.concurrent && n_ >= options.concurrent_from_points) {
      try {
        annulus = std::async(std::launch::async, [&] { return build_annulus(source_ring, target_ring, options); });
      } catch (const std::system_error&) {
        // No thread to be had: the annulus is built after the interior.
      }
    }
    // The future's destructor waits for the annulus, should this throw.
    take_interior(source_ring, target_ring, compatible_triangulation(source_ring, target_ring, triangulation));
    take_annulus(annulus.valid() ? annulus.get() : build_annulus(source_ring, target_ring, options));
    finish();
  }

  /// The same, with the default triangulation options.
  Convex_combination_morph(const std::vector<Point>& source_ring, const std::vector<Point>& target_ring,
                           const Convex_combination_morph_options& options = {})
      : Convex_combination_morph(source_ring, target_ring, Compatible_triangulation_options{}, options) {}

  /// n, the number of ring points.
  std::size_t ring_size() const noexcept { return n_; }
  std::size_t vertex_count() const noexcept { return source_.size(); }
  /// Vertices at or past this index are the box's boundary (e, c0..c3).
  std::size_t first_boundary_vertex() const noexcept { return source_.size() - 5; }
  std::size_t interior_steiner_points() const noexcept { return interior_steiner_; }
  /// Points added between the ring and the box: the cut path's interior
  /// points and the overlay's crossings (e and the corners not counted).
  std::size_t annulus_steiner_points() const noexcept { return first_boundary_vertex() - n_ - interior_steiner_; }
  /// Whether the annulus went through a collar (see the options), and by
  /// how much its target copy is turned (radians); NaN without a collar.
  bool uses_collar() const noexcept { return !std::isnan(collar_turn_); }
  double collar_turn() const noexcept { return collar_turn_; }
  /// How many of the annulus's layers (1, or 2 with a collar) were
  /// triangulated by `compatible_triangulation` through an opened cut rather
  /// than by the overlay.
  std::size_t channel_layers() const noexcept { return channel_layers_; }
  /// The box's corners c0..c3, counter-clockwise from the lower left.
  std::array<Point, 4> box() const {
    const std::size_t c = source_.size() - 4;
    return {source_[c], source_[c + 1], source_[c + 2], source_[c + 3]};
  }
  /// Counter-clockwise in `source_positions()`, `target_positions()` and, up
  /// to rounding, in every `positions_at(t)`.
  const std::vector<Triangle>& triangles() const noexcept { return triangles_; }
  const std::vector<Point>& source_positions() const noexcept { return source_; }
  const std::vector<Point>& target_positions() const noexcept { return target_; }

  /// Every vertex at t in [0, 1]: one sparse LU solve.
  std::vector<Point> positions_at(double t) const {
    check_t(t);
    std::vector<Point> out = boundary_at(t);
    solve_interior(out, blended_weights(t), std::vector<char>(first_boundary_vertex(), 1));
    return out;
  }

  /// The frame `guide` made an embedding: the controllable convex-combination
  /// morph of V. Surazhsky and C. Gotsman (2001), with another morph's frame
  /// at t as its guide. `guide` gives the first g positions (the n ring
  /// points, optionally followed by the interior Steiner points), n <= g <=
  /// `first_boundary_vertex()`. The vertices it leaves out are first placed
  /// by the blended weights with the guided ones held. A fold that moving one
  /// vertex can mend is mended so: each folded vertex, in turn, goes to the
  /// point of its link's kernel nearest it, which makes its own triangles
  /// positive and changes no other (`untangle_by_kernels`). The folds left are
  /// mended by weights, from the frame so untangled. For the weights, every
  /// interior vertex whose triangles are all positive there (exact
  /// orientation) takes its mean value weights in that frame. A folded vertex
  /// takes its mean value weights at the point of its link's kernel nearest
  /// its position (the region where its triangles would all be positive), or,
  /// where that kernel is empty, the blended weights (1 - t) W0 + t W1.
  /// These weights are positive and sum to 1. The frame is solved first for
  /// the vertices near the folds, the others held where they are, with the
  /// region grown until every triangle is positive (exact); where the last
  /// local radius leaves folds, that attempt is untangled and taken if none
  /// is left; at the latest the frame is solved for every interior vertex
  /// as in `positions_at`: then it is an embedding by Floater's theorem (up
  /// to rounding) whatever the guide. Last, where the folds are few enough to
  /// mend locally (`mendable_locally`), every vertex the mend moved is
  /// pulled back towards its guide position as far as its own triangles stay
  /// positive (`pull_towards`): the solves spread a fold's mend over a region
  /// (seen as spikes pushed out of a coastline), and the pull takes back what
  /// the fold does not need. Each step of it keeps the frame an embedding
  /// (exact). Mean value coordinates reproduce linear functions, so where the
  /// guide is an embedding it is returned as it is, and where it folds the
  /// frame departs from it around the folds.
  std::vector<Point> positions_guided_by(double t, const std::vector<Point>& guide) const {
    check_t(t);
    const std::size_t interior = first_boundary_vertex();
    if (guide.size() < n_ || guide.size() > interior)
      throw Invalid_argument_error("convex combination morph: a guide of " + std::to_string(guide.size()) +
                                   " points for " + std::to_string(n_) + " ring points and " +
                                   std::to_string(interior - n_) + " Steiner points");
    for (const Point& p : guide)
      if (!std::isfinite(p[0]) || !std::isfinite(p[1]))
        throw Invalid_argument_error("convex combination morph: a guide point is not finite");
    std::vector<Point> out = boundary_at(t);
    std::copy(guide.begin(), guide.end(), out.begin());
    const std::vector<double> blended = blended_weights(t);
    if (guide.size() < interior) {
      std::vector<char> unguided(interior, 0);
      std::fill(unguided.begin() + static_cast<std::ptrdiff_t>(guide.size()), unguided.end(), 1);
      solve_interior(out, blended, unguided);
    }
    const std::vector<char> folded = folded_vertices(out);
    if (!has_folded_vertex(folded)) return out;  // the guide is an embedding
    // The folds that moving one vertex can mend, mended by that move alone;
    // the others by the weights; then every vertex pulled back towards the
    // guide as far as its triangles let it.
    std::vector<Point> mended = out;
    std::vector<char> still_folded = folded;
    untangle_by_kernels(mended, still_folded);
    if (has_folded_vertex(still_folded)) mended = mended_by_weights(std::move(mended), still_folded, blended);
    // Not beyond the local solves' size: a frame of Russia to Canada (394,000
    // vertices, all moved by the whole-box solve) would take twice as long.
    if (mendable_locally(folded)) pull_towards(mended, out);
    return mended;
  }

  /// The n ring points of `positions_guided_by(t, guide)`.
  std::vector<Point> ring_guided_by(double t, const std::vector<Point>& guide) const {
    std::vector<Point> all = positions_guided_by(t, guide);
    all.resize(n_);
    return all;
  }

  /// The n ring points at t in [0, 1].
  std::vector<Point> ring_at(double t) const {
    std::vector<Point> all = positions_at(t);
    all.resize(n_);
    return all;
  }

private:
  using Kernel = internal::convex_combination::Kernel;
  using Edge = internal::convex_combination::Edge;

  static void check_t(double t) {
    if (!(t >= 0 && t <= 1))
      throw Invalid_argument_error("convex combination morph: t must be in [0, 1] (the weights are convex there)");
  }

  /// The boundary's positions at t (the corners stay, e moves along the
  /// right side: its x is the side's, exactly); the interior left at the source.
  std::vector<Point> boundary_at(double t) const {
    const std::size_t interior = first_boundary_vertex();
    std::vector<Point> out = source_;
    out[interior][1] = (1 - t) * source_[interior][1] + t * target_[interior][1];
    return out;
  }

  /// Vertex v's mean value weights (row v of `weight`) with v at
  /// positions[v], over the triangles (v, a, b) of its link's edges.
  void weight_row_at(std::size_t v, const std::vector<Point>& positions, const std::vector<Edge>& link,
                     std::vector<double>& weight) const {
    for (std::size_t e = row_begin_[v]; e < row_begin_[v + 1]; ++e) weight[e] = 0;
    const auto add = [&](std::size_t u, double w) {
      const auto first = column_.begin() + static_cast<std::ptrdiff_t>(row_begin_[v]);
      const auto last = column_.begin() + static_cast<std::ptrdiff_t>(row_begin_[v + 1]);
      weight[static_cast<std::size_t>(std::lower_bound(first, last, u) - column_.begin())] += w;
    };
    for (const Edge& edge : link) {
      const std::array<double, 2> w =
          internal::convex_combination::mean_value_terms(positions[v], positions[edge[0]], positions[edge[1]]);
      add(edge[0], w[0]);
      add(edge[1], w[1]);
    }
    double sum = 0;
    for (std::size_t e = row_begin_[v]; e < row_begin_[v + 1]; ++e) sum += weight[e];
    for (std::size_t e = row_begin_[v]; e < row_begin_[v + 1]; ++e) weight[e] /= sum;
  }

  bool all_triangles_positive(const std::vector<Point>& positions) const {
    return std::all_of(triangles_.begin(), triangles_.end(), [&](const Triangle& tri) {
      return internal::convex_combination::orientation(positions[tri[0]], positions[tri[1]], positions[tri[2]]) ==
             CGAL::POSITIVE;
    });
  }

  /// The frame `out` (with `folded` its vertices on non-positive triangles)
  /// made an embedding by the weights of `positions_guided_by`. Where the
  /// local solves have not settled by the last radius, that attempt is
  /// untangled (`untangle_by_kernels`) and taken if no fold is left; only
  /// then is the whole box solved.
  std::vector<Point> mended_by_weights(std::vector<Point> out, const std::vector<char>& folded,
                                       const std::vector<double>& blended) const {
    const std::size_t interior = first_boundary_vertex();
    std::vector<double> weight =
        internal::convex_combination::mean_value_weights(out, triangles_, interior, row_begin_, column_);
    // A folded vertex: its mean value weights at the point of its link's
    // kernel nearest its guide position, where the kernel is not empty.
    std::vector<std::vector<Edge>> link(interior);
    for (const Triangle& tri : triangles_)
      for (int q = 0; q < 3; ++q)
        if (tri[q] < interior && folded[tri[q]]) link[tri[q]].push_back({tri[(q + 1) % 3], tri[(q + 2) % 3]});
    for (std::size_t v = 0; v < interior; ++v) {
      bool use_blended = false;
      if (folded[v]) {
        const std::optional<Point> moved = internal::convex_combination::kernel_point_near(out[v], link[v], out);
        use_blended = !moved;
        if (moved) {
          const Point guided = out[v];
          out[v] = *moved;
          weight_row_at(v, out, link[v], weight);
          out[v] = guided;
        }
      }
      for (std::size_t e = row_begin_[v]; e < row_begin_[v + 1] && !use_blended; ++e)
        use_blended = !(weight[e] > 0) || !std::isfinite(weight[e]);
      if (use_blended)
        for (std::size_t e = row_begin_[v]; e < row_begin_[v + 1]; ++e) weight[e] = blended[e];
    }
    // Solved first near the folds only, the rest held at the guide: the
    // vertices within a radius of a folded vertex (first 1/256 of the box's
    // diagonal), where the frame is still folded near a fold its radius
    // doubled, until every triangle is positive (exact); at the latest over
    // every interior vertex, where Floater's theorem holds. A fold mended
    // locally leaves the rest of the frame where the guide has it.
    const std::array<Point, 4> corners = box();
    const double size = std::hypot(corners[2][0] - corners[0][0], corners[2][1] - corners[0][1]);
    std::vector<std::size_t> folds;
    for (std::size_t v = 0; v < interior; ++v)
      if (folded[v]) folds.push_back(v);
    const bool local = mendable_locally(folded);
    std::vector<std::size_t> nearest(source_.size(), 0);
    // Squared distances: this scan is most of a mended frame's time, and
    // std::hypot several times slower than the products.
    std::vector<double> distance2(source_.size(), local ? std::numeric_limits<double>::infinity() : 0.0);
    for (std::size_t v = 0; local && v < source_.size(); ++v)
      for (std::size_t f = 0; f < folds.size(); ++f) {
        const double dx = out[v][0] - out[folds[f]][0], dy = out[v][1] - out[folds[f]][1];
        const double d2 = dx * dx + dy * dy;
        if (d2 < distance2[v]) distance2[v] = d2, nearest[v] = f;
      }
    std::vector<double> radius(folds.size(), size / 256);
    constexpr int last_local_round = 11;
    for (int round = 0;; ++round) {
      if (round > last_local_round) std::fill(radius.begin(), radius.end(), std::numeric_limits<double>::infinity());
      std::vector<char> free(interior, 0);
      bool whole = true;
      for (std::size_t v = 0; v < interior; ++v) {
        free[v] = distance2[v] <= radius[nearest[v]] * radius[nearest[v]];
        whole = whole && free[v];
      }
      std::vector<Point> attempt = out;
      solve_interior(attempt, weight, free);
      if (whole) return attempt;
      std::vector<char> folded_now = folded_vertices(attempt), grow(folds.size(), 0);
      bool folded_still = false;
      for (std::size_t v = 0; v < folded_now.size(); ++v)
        if (folded_now[v]) grow[nearest[v]] = 1, folded_still = true;
      if (!folded_still) return attempt;
      // Before the whole box, which moves every vertex: the last local
      // attempt, its folds left mended one vertex at a time where they can be.
      if (round == last_local_round) {
        untangle_by_kernels(attempt, folded_now);
        if (!has_folded_vertex(folded_now)) return attempt;
      }
      for (std::size_t f = 0; f < folds.size(); ++f)
        if (grow[f]) radius[f] *= 2;
    }
  }

  /// Whether the folds are few enough for `mended_by_weights` to find each
  /// vertex's nearest fold (folds times vertices at most 5e7); beyond, the
  /// whole frame is solved at once.
  bool mendable_locally(const std::vector<char>& folded) const {
    const auto last = folded.begin() + static_cast<std::ptrdiff_t>(first_boundary_vertex());
    const auto count = std::count(folded.begin(), last, 1);
    return static_cast<double>(count) * static_cast<double>(source_.size()) <= 5e7;
  }

  /// 1 for every vertex of a triangle that is not positive (exact), else 0.
  std::vector<char> folded_vertices(const std::vector<Point>& positions) const {
    std::vector<char> folded(positions.size(), 0);
    for (const Triangle& tri : triangles_)
      if (internal::convex_combination::orientation(positions[tri[0]], positions[tri[1]], positions[tri[2]]) !=
          CGAL::POSITIVE)
        for (const std::size_t v : tri) folded[v] = 1;
    return folded;
  }

  /// Whether an interior vertex is marked (the boundary's are ignored).
  bool has_folded_vertex(const std::vector<char>& folded) const {
    const auto last = folded.begin() + static_cast<std::ptrdiff_t>(first_boundary_vertex());
    return std::find(folded.begin(), last, 1) != last;
  }

  /// Whether every triangle around interior vertex v is positive (exact).
  bool is_star_positive(const std::vector<Point>& positions, std::size_t v) const {
    for (std::size_t s = star_begin_[v]; s < star_begin_[v + 1]; ++s) {
      const Triangle& tri = triangles_[star_[s]];
      if (internal::convex_combination::orientation(positions[tri[0]], positions[tri[1]], positions[tri[2]]) !=
          CGAL::POSITIVE)
        return false;
    }
    return true;
  }

  /// The edges opposite interior vertex v in its triangles, each as it runs
  /// counter-clockwise around v.
  void link_of(std::size_t v, std::vector<Edge>& link) const {
    link.clear();
    for (std::size_t s = star_begin_[v]; s < star_begin_[v + 1]; ++s) {
      const Triangle& tri = triangles_[star_[s]];
      const int q = tri[0] == v ? 0 : tri[1] == v ? 1 : 2;
      link.push_back({tri[(q + 1) % 3], tri[(q + 2) % 3]});
    }
  }

  /// Moves each interior vertex of the embedding `positions`, one at a time,
  /// back towards its place in `goal`: to it where its triangles stay positive
  /// there, else to the point of its link's kernel nearest it; again whenever
  /// a neighbour has moved, until no vertex can move (or the limits below are
  /// reached). Every move keeps the vertex's own triangles positive (exact)
  /// and changes no other, so `positions` stays an embedding.
  void pull_towards(std::vector<Point>& positions, const std::vector<Point>& goal) const {
    const std::size_t interior = first_boundary_vertex();
    const std::array<Point, 4> corners = box();
    const double size = std::hypot(corners[2][0] - corners[0][0], corners[2][1] - corners[0][1]);
    // Squared distances throughout (this runs for every vertex of a mended frame).
    const double negligible = 1e-18 * size * size;
    const auto away = [&](std::size_t v, const Point& p) {
      const double dx = goal[v][0] - p[0], dy = goal[v][1] - p[1];
      return dx * dx + dy * dy;
    };
    // A worklist: the vertices away from their goal, and again the
    // neighbours of each vertex moved, which may have room now. A vertex is
    // not tried again for its own move: whether its goal or a nearer kernel
    // point is open depends on its link alone.
    std::vector<std::size_t> work;
    std::vector<char> queued(interior, 0);
    for (std::size_t v = 0; v < interior; ++v)
      if (away(v, positions[v]) > negligible) work.push_back(v), queued[v] = 1;
    // Partial moves creep (a spike draws back a little at a time, each vertex
    // as its neighbours make room): each must shorten the way left by 1 %, a
    // vertex makes 128 at most, and all moves together 64 per vertex away at
    // the start. A full move is always taken. Without the limits a frame
    // mended over the whole box (Norway to Chile) crept for a million moves.
    std::vector<int> partial_moves(interior, 0);
    std::size_t budget = 64 * work.size();
    std::vector<Edge> link;
    for (std::size_t next = 0; next < work.size() && budget > 0; ++next, --budget) {
      const std::size_t v = work[next];
      queued[v] = 0;
      const Point kept = positions[v];
      const double before = away(v, kept);
      positions[v] = goal[v];
      if (!is_star_positive(positions, v)) {
        positions[v] = kept;
        if (partial_moves[v] == 128) continue;
        link_of(v, link);
        const std::optional<Point> inside = internal::convex_combination::kernel_point_near(goal[v], link, positions);
        if (!inside || !(away(v, *inside) < 0.99 * 0.99 * before)) continue;
        ++partial_moves[v];
        positions[v] = *inside;
        // Rounding can leave a triangle of a thin kernel flat: then the move is undone.
        if (!is_star_positive(positions, v)) {
          positions[v] = kept;
          continue;
        }
      }
      for (std::size_t s = star_begin_[v]; s < star_begin_[v + 1]; ++s)
        for (const std::size_t u : triangles_[star_[s]])
          if (u != v && u < interior && !queued[u] && away(u, positions[u]) > negligible)
            work.push_back(u), queued[u] = 1;
    }
  }

  /// Moves each folded interior vertex, one at a time, to the point of its
  /// link's kernel nearest it (`kernel_point_near`), in passes until no
  /// triangle is folded or a pass moves no vertex; `folded` is updated to the
  /// vertices of the triangles still not positive (exact orientation). A move
  /// changes only the vertex's own triangles and leaves them all positive, so
  /// no pass folds a triangle that was positive: each move departs from the
  /// frame only as far as that vertex's fold needs. The folds left are those
  /// where no single vertex can be placed to mend its triangles (every
  /// vertex of them has an empty kernel).
  void untangle_by_kernels(std::vector<Point>& positions, std::vector<char>& folded) const {
    const std::size_t interior = first_boundary_vertex();
    std::vector<Edge> link;
    const auto kernel_point = [&](std::size_t v) -> std::optional<Point> {
      if (is_star_positive(positions, v)) return std::nullopt;
      link_of(v, link);
      return internal::convex_combination::kernel_point_near(positions[v], link, positions);
    };
    for (bool moved = true; moved;) {
      moved = false;
      // The shortest moves first: a fold two vertices could mend is mended
      // by the one that has less far to go.
      std::vector<std::pair<double, std::size_t>> order;
      for (std::size_t v = 0; v < interior; ++v)
        if (folded[v])
          if (const std::optional<Point> inside = kernel_point(v))
            order.emplace_back(std::hypot((*inside)[0] - positions[v][0], (*inside)[1] - positions[v][1]), v);
      std::sort(order.begin(), order.end());
      for (const auto& [distance, v] : order) {
        // Recomputed: an earlier move may have mended this fold or moved its link.
        const std::optional<Point> inside = kernel_point(v);
        if (!inside) continue;
        const Point kept = positions[v];
        positions[v] = *inside;
        // Rounding can leave a triangle of a thin kernel flat: then the move is undone.
        if (is_star_positive(positions, v))
          moved = true;
        else
          positions[v] = kept;
      }
      folded = folded_vertices(positions);
    }
  }

  std::vector<double> blended_weights(double t) const {
    std::vector<double> w(column_.size());
    for (std::size_t e = 0; e < w.size(); ++e) w[e] = (1 - t) * weight_source_[e] + t * weight_target_[e];
    return w;
  }

  /// Solves x_v = sum_u w_vu x_u for the interior vertices v marked `free`,
  /// every other vertex held where `out` has it (one sparse LU).
  void solve_interior(std::vector<Point>& out, const std::vector<double>& weight, const std::vector<char>& free) const {
    const std::size_t interior = first_boundary_vertex();
    std::vector<Eigen::Index> index(interior, -1);
    Eigen::Index unknowns = 0;
    for (std::size_t v = 0; v < interior; ++v)
      if (free[v]) index[v] = unknowns++;
    if (unknowns == 0) return;
    std::vector<Eigen::Triplet<double>> entries;
    entries.reserve(column_.size() + static_cast<std::size_t>(unknowns));
    Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(unknowns, 2);
    for (std::size_t v = 0; v < interior; ++v) {
      if (index[v] < 0) continue;
      const Eigen::Index row = index[v];
      entries.emplace_back(row, row, 1.0);
      for (std::size_t e = row_begin_[v]; e < row_begin_[v + 1]; ++e) {
        const std::size_t u = column_[e];
        if (u < interior && index[u] >= 0) {
          entries.emplace_back(row, index[u], -weight[e]);
        } else {
          rhs(row, 0) += weight[e] * out[u][0];
          rhs(row, 1) += weight[e] * out[u][1];
        }
      }
    }
    Eigen::SparseMatrix<double> matrix(unknowns, unknowns);
    matrix.setFromTriplets(entries.begin(), entries.end());
    Eigen::SparseLU<Eigen::SparseMatrix<double>, Eigen::COLAMDOrdering<int>> solver;
    solver.analyzePattern(matrix);
    solver.factorize(matrix);
    if (solver.info() != Eigen::Success) throw Error("convex combination morph: the frame's system could not be factored");
    const Eigen::MatrixXd solved = solver.solve(rhs);
    for (std::size_t v = 0; v < interior; ++v)
      if (index[v] >= 0) out[v] = {solved(index[v], 0), solved(index[v], 1)};
  }

  static void check_input(const std::vector<Point>& source_ring, const std::vector<Point>& target_ring,
                          const Convex_combination_morph_options& options) {
    check_rings(source_ring, target_ring);
    if (!(options.margin > 0) || !std::isfinite(options.margin))
      throw Invalid_argument_error("convex combination morph: the margin must be positive and finite");
    if (options.collar_points != 0 && options.collar_points < 3)
      throw Invalid_argument_error("convex combination morph: a collar needs at least 3 points (or 0 for none)");
  }

  /// After the interior and the annulus are in place.
  void finish() {
    smooth_annulus_points(source_);
    smooth_annulus_points(target_);
    check_triangulation();
    prepare_weights();
  }

  /// The region between the rings and the box: vertices [0, n) are the
  /// rings' points, then its own points, then e, c0..c3 (the layout of
  /// `positions_at` without the interior Steiner points).
  struct Annulus {
    std::vector<Point> source, target;
    std::vector<Triangle> triangles;
    double collar_turn;  // NaN without a collar
    std::size_t channel_layers;
  };

  static void check_rings(const std::vector<Point>& source, const std::vector<Point>& target) {
    if (source.size() != target.size())
      throw Invalid_argument_error("convex combination morph: the source ring has " + std::to_string(source.size()) +
                                   " points, the target ring " + std::to_string(target.size()));
    if (source.size() < 3) throw Invalid_argument_error("convex combination morph: a ring needs at least 3 points");
    for (const auto* ring : {&source, &target}) {
      const char* name = ring == &source ? "source" : "target";
      CGAL::Polygon_2<Kernel> polygon;
      for (const Point& p : *ring) {
        if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || std::abs(p[0]) > 1e100 || std::abs(p[1]) > 1e100)
          throw Invalid_argument_error(std::string("convex combination morph: a ") + name +
                                       " coordinate is not finite or beyond 1e100");
        polygon.push_back(internal::convex_combination::to_cgal(p));
      }
      if (!polygon.is_simple())
        throw Invalid_argument_error(std::string("convex combination morph: the ") + name + " ring is not simple");
      if (polygon.orientation() != CGAL::COUNTERCLOCKWISE)
        throw Invalid_argument_error(std::string("convex combination morph: the ") + name +
                                     " ring is not counter-clockwise");
    }
  }

  void take_interior(const std::vector<Point>& source_ring, const std::vector<Point>& target_ring,
                     const Compatible_triangulation& interior) {
    const std::size_t total = interior.source.size();
    if (interior.boundary_points != n_ || interior.target.size() != total || total < n_)
      throw Invalid_argument_error("convex combination morph: the interior triangulation has " +
                                   std::to_string(interior.boundary_points) + " boundary points for rings of " +
                                   std::to_string(n_));
    for (std::size_t i = 0; i < n_; ++i)
      if (interior.source[i] != source_ring[i] || interior.target[i] != target_ring[i])
        throw Invalid_argument_error("convex combination morph: point " + std::to_string(i) +
                                     " of the interior triangulation is not the ring's");
    for (std::size_t i = n_; i < total; ++i)
      for (const Point& p : {interior.source[i], interior.target[i]})
        if (!std::isfinite(p[0]) || !std::isfinite(p[1]))
          throw Invalid_argument_error("convex combination morph: an interior Steiner point is not finite");
    // Every ring edge i -> i + 1 in one triangle, every other edge in two
    // opposite ones: a triangulated disk bounded by the ring.
    std::map<std::pair<std::size_t, std::size_t>, int> directed;
    for (const Triangle& t : interior.triangles)
      for (int q = 0; q < 3; ++q) {
        if (t[q] >= total)
          throw Invalid_argument_error("convex combination morph: an interior triangle names a point out of range");
        ++directed[{t[q], t[(q + 1) % 3]}];
      }
    for (const auto& [edge, count] : directed) {
      const bool ring_edge = edge.first < n_ && edge.second == (edge.first + 1) % n_;
      const auto reverse = directed.find({edge.second, edge.first});
      const int back = reverse == directed.end() ? 0 : reverse->second;
      if (count != 1 || back != (ring_edge ? 0 : 1))
        throw Invalid_argument_error("convex combination morph: the interior triangles do not triangulate the ring");
    }
    for (std::size_t i = 0; i < n_; ++i)
      if (!directed.count({i, (i + 1) % n_}))
        throw Invalid_argument_error("convex combination morph: the interior triangles do not triangulate the ring");
    source_.assign(interior.source.begin(), interior.source.end());
    target_.assign(interior.target.begin(), interior.target.end());
    triangles_ = interior.triangles;
    interior_steiner_ = total - n_;
  }

  struct Collar_frame {
    Point source_centre, target_centre;
    double source_radius, target_radius, turn;  // turn: the rings' best-fitting rotation
  };

  // Centroids of the ring points, the radii of regular polygons whose
  // inscribed circles clear the rings by 10%, and the rotation that best
  // takes the centred source ring onto the centred target (least squares).
  static Collar_frame collar_frame(const std::vector<Point>& source, const std::vector<Point>& target,
                                   std::size_t count) {
    const std::size_t n = source.size();
    const auto centroid = [n](const std::vector<Point>& ring) {
      Point c{0, 0};
      for (const Point& p : ring) c = {c[0] + p[0] / static_cast<double>(n), c[1] + p[1] / static_cast<double>(n)};
      return c;
    };
    Collar_frame frame{centroid(source), centroid(target), 0, 0, 0};
    double cross = 0, dot = 0;
    for (std::size_t i = 0; i < n; ++i) {
      const double ax = source[i][0] - frame.source_centre[0], ay = source[i][1] - frame.source_centre[1];
      const double bx = target[i][0] - frame.target_centre[0], by = target[i][1] - frame.target_centre[1];
      cross += ax * by - ay * bx, dot += ax * bx + ay * by;
      frame.source_radius = std::max(frame.source_radius, std::hypot(ax, ay));
      frame.target_radius = std::max(frame.target_radius, std::hypot(bx, by));
    }
    const double grow = 1.1 / std::cos(pi() / static_cast<double>(count));
    frame.source_radius *= grow, frame.target_radius *= grow;
    frame.turn = cross == 0 && dot == 0 ? 0 : std::atan2(cross, dot);
    return frame;
  }

  static double pi() { return 3.14159265358979323846; }

  // The collar: a regular polygon around each ring, the target's turned by
  // `turn` against the source's.
  static std::array<std::vector<Point>, 2> collars(const Collar_frame& frame, std::size_t count, double turn) {
    std::array<std::vector<Point>, 2> out;
    for (std::size_t j = 0; j < count; ++j) {
      const double angle = 2 * pi() * static_cast<double>(j) / static_cast<double>(count);
      out[0].push_back({frame.source_centre[0] + frame.source_radius * std::cos(angle),
                        frame.source_centre[1] + frame.source_radius * std::sin(angle)});
      out[1].push_back({frame.target_centre[0] + frame.target_radius * std::cos(angle + turn),
                        frame.target_centre[1] + frame.target_radius * std::sin(angle + turn)});
    }
    return out;
  }

  static void equalize_paths(internal::convex_combination::Annulus_plan& plan) {
    namespace ic = internal::convex_combination;
    const std::size_t count = std::max(plan.source_path.size(), plan.target_path.size());
    plan.source_path = ic::subdivide_path(plan.inner_source[plan.k], plan.source_path, plan.outer_source[plan.o], count);
    plan.target_path = ic::subdivide_path(plan.inner_target[plan.k], plan.target_path, plan.outer_target[plan.o], count);
  }

  // One side's cut from inner vertex k: the points strictly between inner[k]
  // and its end, the end, and how far the first piece keeps from the ring.
  struct Side_cut {
    std::vector<Point> points;
    Point end;
    double clearance;
  };

  // Where a cut is going: the outer end (`end_of`: from the last point
  // before it), a convex track between inner and outer polygon, and the
  // track vertices the walk along it may stop at (two: the track's edge
  // between them leads straight to the end from any of its points).
  struct Cut_goal {
    const std::vector<Point>* inner;
    std::vector<Point> track;
    std::vector<std::size_t> stops;
    bool (*straight_end)(const Cut_goal&, const Point&, Point&);  // the end seen from a point, if straight
    Point outer_end;  // for a fixed end (the collar's vertex 0)
    double right;     // for the box's right side
  };

  static bool end_at_right_side(const Cut_goal& goal, const Point& from, Point& end) {
    end = {goal.right, from[1]};
    return true;
  }
  static bool end_at_vertex(const Cut_goal& goal, const Point&, Point& end) {
    end = goal.outer_end;
    return true;
  }

  // A cut for one side: straight to the end if free, else straight out to
  // the track (towards one of a few directions, the first piece free) and
  // along the track to a stop, then straight to the end (the track lies
  // strictly between the polygons, so only the first piece can meet the
  // ring). Empty when neither works.
  static std::optional<Side_cut> side_cut(const Cut_goal& goal, std::size_t k) {
    namespace ic = internal::convex_combination;
    const std::vector<Point>& inner = *goal.inner;
    const Point& start = inner[k];
    Point end;
    goal.straight_end(goal, start, end);
    if (ic::segment_is_free(inner, k, end)) return Side_cut{{}, end, ic::segment_clearance(inner, k, end)};
    Point centre{0, 0};
    for (const Point& p : inner)
      centre = {centre[0] + p[0] / static_cast<double>(inner.size()), centre[1] + p[1] / static_cast<double>(inner.size())};
    const std::vector<Point>& track = goal.track;
    const std::size_t size = track.size();
    const Point towards_stop{track[goal.stops[0]][0] - start[0], track[goal.stops[0]][1] - start[1]};
    const Point directions[6] = {{start[0] - centre[0], start[1] - centre[1]}, towards_stop, {1, 0}, {0, 1}, {-1, 0}, {0, -1}};
    std::optional<Side_cut> best;
    double best_length = std::numeric_limits<double>::infinity();
    for (const Point& d : directions) {
      if (d[0] == 0 && d[1] == 0) continue;
      // The ray's exit from the convex track.
      std::size_t edge = size;
      double reach = std::numeric_limits<double>::infinity();
      for (std::size_t a = 0; a < size; ++a) {
        const Point &p = track[a], &q = track[(a + 1) % size];
        const double ex = q[0] - p[0], ey = q[1] - p[1], det = d[0] * ey - d[1] * ex;
        if (det == 0) continue;
        const double wx = p[0] - start[0], wy = p[1] - start[1];
        const double s = (wx * ey - wy * ex) / det, u = (wx * d[1] - wy * d[0]) / det;
        if (s > 0 && u >= 0 && u <= 1 && s < reach) reach = s, edge = a;
      }
      if (edge == size) continue;
      const Point exit{start[0] + reach * d[0], start[1] + reach * d[1]};
      if (!ic::segment_is_free(inner, k, exit)) continue;
      for (int way = 0; way < 2; ++way) {  // counter-clockwise, clockwise
        std::vector<Point> points{exit};
        double length = std::hypot(exit[0] - start[0], exit[1] - start[1]);
        const bool on_stop_edge = std::count(goal.stops.begin(), goal.stops.end(), edge) &&
                                  std::count(goal.stops.begin(), goal.stops.end(), (edge + 1) % size) &&
                                  goal.stops.size() == 2;
        std::size_t v = way == 0 ? (edge + 1) % size : edge;
        for (std::size_t steps = 0; !on_stop_edge && steps <= size; ++steps) {
          if (points.back() != track[v]) {
            length += std::hypot(track[v][0] - points.back()[0], track[v][1] - points.back()[1]);
            points.push_back(track[v]);
          }
          if (std::count(goal.stops.begin(), goal.stops.end(), v)) break;
          v = way == 0 ? (v + 1) % size : (v + size - 1) % size;
        }
        Point path_end;
        goal.straight_end(goal, points.back(), path_end);
        length += std::hypot(path_end[0] - points.back()[0], path_end[1] - points.back()[1]);
        if (length < best_length)
          best_length = length, best = Side_cut{points, path_end, ic::segment_clearance(inner, k, exit)};
      }
    }
    return best;
  }

  // The cut of an annulus: of the 32 inner vertices best placed in each
  // embedding (by `score`), the one whose two side cuts have the fewest
  // points, then keep farthest from the rings (relative to their sizes);
  // failing all, from the source's best vertex (its straight cut is free
  // by the caller's choice of score), through the target's dual graph.
  template <class Score>
  static internal::convex_combination::Annulus_plan choose_cut(const Cut_goal& source_goal, const Cut_goal& target_goal,
                                                               Score score_source, Score score_target) {
    namespace ic = internal::convex_combination;
    const std::vector<Point>& inner_source = *source_goal.inner;
    const std::vector<Point>& inner_target = *target_goal.inner;
    const std::size_t n = inner_source.size();
    std::vector<std::size_t> candidates;
    for (const Score* score : {&score_source, &score_target}) {
      std::vector<std::size_t> order(n);
      for (std::size_t i = 0; i < n; ++i) order[i] = i;
      const std::size_t tried = std::min<std::size_t>(n, 32);
      std::partial_sort(order.begin(), order.begin() + static_cast<std::ptrdiff_t>(tried), order.end(),
                        [&](std::size_t a, std::size_t b) { return (*score)(a) > (*score)(b); });
      candidates.insert(candidates.end(), order.begin(), order.begin() + static_cast<std::ptrdiff_t>(tried));
    }
    std::sort(candidates.begin(), candidates.end());
    candidates.erase(std::unique(candidates.begin(), candidates.end()), candidates.end());
    const auto size = [](const std::vector<Point>& ring) {
      double x0 = ring[0][0], x1 = x0, y0 = ring[0][1], y1 = y0;
      for (const Point& p : ring)
        x0 = std::min(x0, p[0]), x1 = std::max(x1, p[0]), y0 = std::min(y0, p[1]), y1 = std::max(y1, p[1]);
      return std::hypot(x1 - x0, y1 - y0);
    };
    const double source_size = size(inner_source), target_size = size(inner_target);
    std::size_t best = n, best_points = 0;
    double best_clearance = 0;
    std::optional<Side_cut> best_source, best_target;
    for (const std::size_t k : candidates) {
      std::optional<Side_cut> a = side_cut(source_goal, k);
      if (!a) continue;
      std::optional<Side_cut> b = side_cut(target_goal, k);
      if (!b) continue;
      const std::size_t points = std::max(a->points.size(), b->points.size());
      const double clearance = std::min(a->clearance / source_size, b->clearance / target_size);
      if (best == n || points < best_points || (points == best_points && clearance > best_clearance))
        best = k, best_points = points, best_clearance = clearance, best_source = std::move(a), best_target = std::move(b);
    }
    ic::Annulus_plan plan;
    plan.inner_source = inner_source, plan.inner_target = inner_target;
    if (best < n) {
      plan.k = best;
      plan.source_path = best_source->points, plan.target_path = best_target->points;
      plan.outer_source = {best_source->end}, plan.outer_target = {best_target->end};  // the ends, for the caller
      return plan;
    }
    plan.k = 0;
    for (std::size_t i = 1; i < n; ++i)
      if (score_source(i) > score_source(plan.k)) plan.k = i;
    Point end;
    source_goal.straight_end(source_goal, inner_source[plan.k], end);
    plan.outer_source = {end};
    plan.outer_target.clear();  // the caller draws the dual path
    return plan;
  }

  // Ring to collar, cut from ring vertex k to collar vertex 0 (scores:
  // how far a vertex lies towards collar vertex 0; the track: the collar
  // shrunk by 5%, still clear of the ring).
  static internal::convex_combination::Annulus_plan collar_plan(const std::vector<Point>& source_ring,
                                                                 const std::vector<Point>& target_ring,
                                                                 const Collar_frame& frame,
                                                                 const std::array<std::vector<Point>, 2>& collar) {
    namespace ic = internal::convex_combination;
    const auto goal = [](const std::vector<Point>& ring, const std::vector<Point>& outer, const Point& centre) {
      Cut_goal g{&ring, {}, {0}, &end_at_vertex, outer[0], 0};
      for (const Point& p : outer)
        g.track.push_back({centre[0] + 0.95 * (p[0] - centre[0]), centre[1] + 0.95 * (p[1] - centre[1])});
      return g;
    };
    const Cut_goal source_goal = goal(source_ring, collar[0], frame.source_centre);
    const Cut_goal target_goal = goal(target_ring, collar[1], frame.target_centre);
    const auto towards = [](const std::vector<Point>& ring, const Point& centre, const Point& end) {
      return std::function<double(std::size_t)>([&ring, centre, end](std::size_t i) {
        return (ring[i][0] - centre[0]) * (end[0] - centre[0]) + (ring[i][1] - centre[1]) * (end[1] - centre[1]);
      });
    };
    ic::Annulus_plan plan = choose_cut(source_goal, target_goal, towards(source_ring, frame.source_centre, collar[0][0]),
                                       towards(target_ring, frame.target_centre, collar[1][0]));
    const bool dual = plan.outer_target.empty();
    plan.outer_source = collar[0], plan.outer_target = collar[1], plan.o = 0;
    if (dual) plan.target_path = ic::dual_path(target_ring, collar[1], plan.k, 0);
    equalize_paths(plan);
    return plan;
  }

  // Inner polygon (ring or collar) to the box (c0, c1, e, c2, c3), cut from
  // inner vertex k to e on the right side (scores: x; the track: the inner
  // polygon's bounding box grown by half the margin).
  static internal::convex_combination::Annulus_plan box_plan(const std::vector<Point>& inner_source,
                                                              const std::vector<Point>& inner_target,
                                                              const std::array<Point, 4>& box) {
    namespace ic = internal::convex_combination;
    const double right = box[1][0];
    const auto goal = [&](const std::vector<Point>& inner) {
      double x0 = inner[0][0], x1 = x0, y0 = inner[0][1], y1 = y0;
      for (const Point& p : inner)
        x0 = std::min(x0, p[0]), x1 = std::max(x1, p[0]), y0 = std::min(y0, p[1]), y1 = std::max(y1, p[1]);
      // Half way to the box on every side.
      x0 = (x0 + box[0][0]) / 2, y0 = (y0 + box[0][1]) / 2, x1 = (x1 + box[2][0]) / 2, y1 = (y1 + box[2][1]) / 2;
      return Cut_goal{&inner, {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}, {1, 2}, &end_at_right_side, {0, 0}, right};
    };
    const Cut_goal source_goal = goal(inner_source), target_goal = goal(inner_target);
    const auto x_of = [](const std::vector<Point>& inner) {
      return std::function<double(std::size_t)>([&inner](std::size_t i) { return inner[i][0]; });
    };
    ic::Annulus_plan plan = choose_cut(source_goal, target_goal, x_of(inner_source), x_of(inner_target));
    const bool dual = plan.outer_target.empty();
    const Point e_source = plan.outer_source[0];
    const Point e_target = dual ? Point{right, (box[1][1] + box[2][1]) / 2} : plan.outer_target[0];
    plan.outer_source = {box[0], box[1], e_source, box[2], box[3]};
    plan.outer_target = {box[0], box[1], e_target, box[2], box[3]};
    plan.o = 2;
    if (dual) plan.target_path = ic::dual_path(inner_target, plan.outer_target, plan.k, 2);
    equalize_paths(plan);
    return plan;
  }

  // The annulus, the cheapest of: ring to box directly, or ring to a
  // collar to box, the collar turned by the rings' fitted rotation plus
  // 0, 45, ..., 315 degrees; cheapest by the overlays' crossings (counted
  // before any is built) and path points. It needs the rings alone (not the
  // interior), so it can be built beside the interior triangulation.
  static Annulus build_annulus(const std::vector<Point>& source_ring, const std::vector<Point>& target_ring,
                               const Convex_combination_morph_options& options) {
    namespace ic = internal::convex_combination;
    const std::size_t n = source_ring.size();
    Annulus a{source_ring, target_ring, {}, 0, 0};
    const std::size_t collar_size = options.collar_points;
    Collar_frame frame{};
    if (collar_size > 0) frame = collar_frame(source_ring, target_ring, collar_size);
    // One box for every candidate: around the rings and the collars' circles.
    double x0 = source_ring[0][0], x1 = x0, y0 = source_ring[0][1], y1 = y0;
    for (const std::vector<Point>* points : {&source_ring, &target_ring})
      for (const Point& p : *points)
        x0 = std::min(x0, p[0]), x1 = std::max(x1, p[0]), y0 = std::min(y0, p[1]), y1 = std::max(y1, p[1]);
    if (collar_size > 0)
      for (const auto& [c, r] : {std::make_pair(frame.source_centre, frame.source_radius),
                                 std::make_pair(frame.target_centre, frame.target_radius)})
        x0 = std::min(x0, c[0] - r), x1 = std::max(x1, c[0] + r), y0 = std::min(y0, c[1] - r), y1 = std::max(y1, c[1] + r);
    const double grow = options.margin * std::hypot(x1 - x0, y1 - y0);
    const std::array<Point, 4> box{Point{x0 - grow, y0 - grow}, Point{x1 + grow, y0 - grow}, Point{x1 + grow, y1 + grow},
                                   Point{x0 - grow, y1 + grow}};

    const auto cost = [](const ic::Annulus_plan& plan) { return ic::overlay_crossings(plan) + plan.source_path.size(); };
    std::vector<ic::Annulus_plan> best{box_plan(source_ring, target_ring, box)};
    std::size_t best_cost = cost(best[0]);
    a.collar_turn = std::numeric_limits<double>::quiet_NaN();
    for (int step = 0; collar_size > 0 && step < 8; ++step) {
      const double turn = frame.turn + step * pi() / 4;
      const std::array<std::vector<Point>, 2> collar = collars(frame, collar_size, turn);
      std::vector<ic::Annulus_plan> plans{collar_plan(source_ring, target_ring, frame, collar),
                                          box_plan(collar[0], collar[1], box)};
      const std::size_t c = cost(plans[0]) + collar_size + cost(plans[1]);
      if (c < best_cost) best_cost = c, best = std::move(plans), a.collar_turn = turn;
    }

    // Assembly: each layer's inner ids are the previous layer's outer ones.
    std::vector<std::size_t> inner_ids(n);
    for (std::size_t i = 0; i < n; ++i) inner_ids[i] = i;
    for (std::size_t layer = 0; layer < best.size(); ++layer) {
      // Through compatible_triangulation when it adds fewer points than the
      // overlay would.
      std::optional<ic::Annulus_overlay> opened;
      if (options.use_compatible_triangulation) opened = ic::channel_annulus(best[layer]);
      const std::size_t plain = best[layer].inner_source.size() + best[layer].outer_source.size() +
                                best[layer].source_path.size() + ic::overlay_crossings(best[layer]);
      const ic::Annulus_overlay piece =
          opened && opened->source.size() <= plain ? std::move(*opened) : ic::compatible_annulus(best[layer]);
      a.channel_layers += opened && opened->source.size() <= plain;
      const std::size_t inner = best[layer].inner_source.size(), outer = best[layer].outer_source.size();
      const bool last = layer + 1 == best.size();
      const std::size_t begin = a.source.size();  // of this layer's new vertices
      std::vector<std::size_t> ids(piece.source.size());
      for (std::size_t v = 0; v < inner; ++v) ids[v] = inner_ids[v];
      if (!last) {
        // the collar, then the layer's Steiner points
        for (std::size_t v = inner; v < piece.source.size(); ++v) ids[v] = begin + (v - inner);
        for (std::size_t v = inner; v < piece.source.size(); ++v) {
          a.source.push_back(piece.source[v]);
          a.target.push_back(piece.target[v]);
        }
        inner_ids.assign(outer, 0);
        for (std::size_t j = 0; j < outer; ++j) inner_ids[j] = begin + j;
      } else {
        // the Steiner points, then e, c0, c1, c2, c3
        const std::size_t steiner = piece.source.size() - inner - outer;
        const std::size_t boundary = begin + steiner;
        const std::size_t box_ids[5] = {boundary + 1, boundary + 2, boundary, boundary + 3, boundary + 4};
        for (std::size_t j = 0; j < outer; ++j) ids[inner + j] = box_ids[j];
        for (std::size_t v = inner + outer; v < piece.source.size(); ++v) {
          ids[v] = begin + (v - inner - outer);
          a.source.push_back(piece.source[v]);
          a.target.push_back(piece.target[v]);
        }
        for (const std::size_t q : {2, 0, 1, 3, 4}) {
          a.source.push_back(piece.source[inner + q]);
          a.target.push_back(piece.target[inner + q]);
        }
      }
      for (const Triangle& t : piece.triangles) a.triangles.push_back({ids[t[0]], ids[t[1]], ids[t[2]]});
    }
    return a;
  }

  // Appends the annulus (its ring points are the interior's first n, its
  // own points follow the interior's Steiner points).
  void take_annulus(Annulus&& annulus) {
    const std::size_t shift = interior_steiner_;
    for (std::size_t v = n_; v < annulus.source.size(); ++v) {
      source_.push_back(annulus.source[v]);
      target_.push_back(annulus.target[v]);
    }
    for (const Triangle& t : annulus.triangles) {
      Triangle moved;
      for (int q = 0; q < 3; ++q) moved[q] = t[q] < n_ ? t[q] : t[q] + shift;
      triangles_.push_back(moved);
    }
    collar_turn_ = annulus.collar_turn;
    channel_layers_ = annulus.channel_layers;
  }


  // 4 sqrt(3) area / (sum of squared edges): 1 for an equilateral triangle,
  // 0 for a flat one.
  static double shape_quality(const Point& a, const Point& b, const Point& c) {
    const double area = ((b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0])) / 2;
    const auto square = [](const Point& p, const Point& q) {
      return (p[0] - q[0]) * (p[0] - q[0]) + (p[1] - q[1]) * (p[1] - q[1]);
    };
    return 6.928203230275509 * area / (square(a, b) + square(b, c) + square(c, a));
  }

  // The annulus's own points (collar, path, crossings or Steiner points; not
  // the ring's, the interior triangulation's or the box's) moved, in one
  // embedding, towards the centroid of their neighbours where that raises
  // the worst shape of their triangles and keeps them all positive (exact):
  // the overlay and the opened cut can leave a point next to an edge, whose
  // sliver the rounding of a frame would turn over.
  void smooth_annulus_points(std::vector<Point>& at) const {
    const std::size_t first = n_ + interior_steiner_, last = first_boundary_vertex();
    if (first == last) return;
    std::vector<std::vector<std::size_t>> incident(last - first);
    for (std::size_t f = 0; f < triangles_.size(); ++f)
      for (std::size_t v : triangles_[f])
        if (v >= first && v < last) incident[v - first].push_back(f);
    const auto worst = [&](std::size_t v, const Point& p, bool& positive) {
      const Point keep = at[v];
      at[v] = p;
      double q = 1;
      positive = true;
      for (std::size_t f : incident[v - first]) {
        const Triangle& t = triangles_[f];
        positive = positive && internal::convex_combination::orientation(at[t[0]], at[t[1]], at[t[2]]) == CGAL::LEFT_TURN;
        q = std::min(q, shape_quality(at[t[0]], at[t[1]], at[t[2]]));
      }
      at[v] = keep;
      return q;
    };
    for (int pass = 0; pass < 4; ++pass)
      for (std::size_t v = first; v < last; ++v) {
        Point centre{0, 0};
        double count = 0;
        for (std::size_t f : incident[v - first])
          for (std::size_t u : triangles_[f])
            if (u != v) centre = {centre[0] + at[u][0], centre[1] + at[u][1]}, count += 1;
        centre = {centre[0] / count, centre[1] / count};
        // Candidates: part way to the centroid, or away from the edge
        // opposite v in its worst triangle (when the centroid is outside
        // the star's kernel).
        std::vector<Point> candidates;
        for (double step = 1; step > 1e-3; step /= 4)
          candidates.push_back({at[v][0] + step * (centre[0] - at[v][0]), at[v][1] + step * (centre[1] - at[v][1])});
        std::size_t worst_face = incident[v - first][0];
        for (std::size_t f : incident[v - first]) {
          const Triangle& t = triangles_[f];
          const Triangle& w = triangles_[worst_face];
          if (shape_quality(at[t[0]], at[t[1]], at[t[2]]) < shape_quality(at[w[0]], at[w[1]], at[w[2]])) worst_face = f;
        }
        const Triangle& t = triangles_[worst_face];
        const std::size_t q = t[0] == v ? 0 : t[1] == v ? 1 : 2;
        const Point &a = at[t[(q + 1) % 3]], &b = at[t[(q + 2) % 3]];
        const Point away{a[1] - b[1], b[0] - a[0]};  // left of a -> b, where v is
        for (double step = 0.1; step > 1e-5; step /= 4)
          candidates.push_back({at[v][0] + step * away[0], at[v][1] + step * away[1]});
        bool positive = false;
        double best = worst(v, at[v], positive);
        Point chosen = at[v];
        for (const Point& p : candidates) {
          const double q_new = worst(v, p, positive);
          if (positive && q_new > best) best = q_new, chosen = p;
        }
        at[v] = chosen;
      }
  }

  // Every triangle positive in both (exact predicates on the doubles), and a
  // triangulated disk: each edge in two opposite triangles but the box's five
  // sides, in one; c1-c2 no edge (it would pass through e).
  void check_triangulation() const {
    namespace ic = internal::convex_combination;
    for (const Triangle& t : triangles_) {
      if (ic::orientation(source_[t[0]], source_[t[1]], source_[t[2]]) != CGAL::LEFT_TURN ||
          ic::orientation(target_[t[0]], target_[t[1]], target_[t[2]]) != CGAL::LEFT_TURN)
        throw Invalid_argument_error(
            "convex combination morph: a triangle of the construction rounds to a non-positive one (the input is "
            "too close to degenerate)");
    }
    std::map<std::pair<std::size_t, std::size_t>, int> directed;
    for (const Triangle& t : triangles_)
      for (int q = 0; q < 3; ++q) ++directed[{t[q], t[(q + 1) % 3]}];
    const std::size_t e = first_boundary_vertex();
    const std::pair<std::size_t, std::size_t> sides[5] = {{e + 1, e + 2}, {e + 2, e}, {e, e + 3}, {e + 3, e + 4}, {e + 4, e + 1}};
    std::size_t boundary = 0;
    for (const auto& [edge, count] : directed) {
      const bool side = std::find(std::begin(sides), std::end(sides), edge) != std::end(sides);
      const auto reverse = directed.find({edge.second, edge.first});
      if (count != 1 || (reverse == directed.end()) != side)
        throw Invalid_argument_error("convex combination morph: the construction is not a triangulated disk");
      boundary += side;
    }
    // V - E + F = 1, every vertex in a triangle.
    const std::size_t edges = (directed.size() + boundary) / 2;
    std::vector<bool> used(source_.size(), false);
    for (const Triangle& t : triangles_)
      for (std::size_t v : t) used[v] = true;
    if (boundary != 5 || directed.count({e + 2, e + 3}) || directed.count({e + 3, e + 2}) ||
        source_.size() + triangles_.size() != edges + 1 || std::find(used.begin(), used.end(), false) != used.end())
      throw Invalid_argument_error("convex combination morph: the construction is not a triangulated disk");
  }

  void prepare_weights() {
    const std::size_t interior = first_boundary_vertex();
    std::vector<std::vector<std::size_t>> neighbours(interior);
    for (const Triangle& t : triangles_)
      for (int q = 0; q < 3; ++q)
        if (t[q] < interior) {
          neighbours[t[q]].push_back(t[(q + 1) % 3]);
          neighbours[t[q]].push_back(t[(q + 2) % 3]);
        }
    star_begin_.assign(interior + 1, 0);
    for (const Triangle& t : triangles_)
      for (const std::size_t v : t)
        if (v < interior) ++star_begin_[v + 1];
    for (std::size_t v = 0; v < interior; ++v) star_begin_[v + 1] += star_begin_[v];
    star_.resize(star_begin_[interior]);
    std::vector<std::size_t> filled(star_begin_.begin(), star_begin_.end() - 1);
    for (std::size_t k = 0; k < triangles_.size(); ++k)
      for (const std::size_t v : triangles_[k])
        if (v < interior) star_[filled[v]++] = k;
    row_begin_.assign(1, 0);
    column_.clear();
    for (std::vector<std::size_t>& row : neighbours) {
      std::sort(row.begin(), row.end());
      row.erase(std::unique(row.begin(), row.end()), row.end());
      column_.insert(column_.end(), row.begin(), row.end());
      row_begin_.push_back(column_.size());
    }
    weight_source_ = internal::convex_combination::mean_value_weights(source_, triangles_, interior, row_begin_, column_);
    weight_target_ = internal::convex_combination::mean_value_weights(target_, triangles_, interior, row_begin_, column_);
    for (std::size_t e = 0; e < column_.size(); ++e)
      if (!(weight_source_[e] > 0) || !(weight_target_[e] > 0))
        throw Invalid_argument_error("convex combination morph: a mean value weight rounds to a non-positive one");
  }

  std::size_t n_ = 0;
  std::size_t interior_steiner_ = 0;
  double collar_turn_ = 0;
  std::size_t channel_layers_ = 0;
  std::vector<Point> source_, target_;
  std::vector<Triangle> triangles_;
  std::vector<std::size_t> row_begin_, column_;  // the interior vertices' neighbours, sorted
  std::vector<std::size_t> star_begin_, star_;   // the interior vertices' triangles (indices into triangles_)
  std::vector<double> weight_source_, weight_target_;
};

}  // namespace fuzzymorph

#endif  // FUZZYMORPH_INTERPOLATION_CONVEX_COMBINATION_MORPH_H
