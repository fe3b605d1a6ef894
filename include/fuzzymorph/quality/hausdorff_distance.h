// hausdorff_distance: how far apart two closed outlines are, as curves.
//
// Input: two rings, each the vertices of a closed polygonal boundary in order
// (the closing edge from the last vertex back to the first is implied; no
// closing repeat needed, repeated vertices are allowed), at least one point
// each, every coordinate finite. A ring of one point is that point; a ring of
// two is the segment between them (traversed there and back).
//
// - `directed_boundary_hausdorff_distance(a, b)`: the largest distance from a
//   point of boundary a, vertices and edges, to the nearest point of boundary
//   b;
// - `boundary_hausdorff_distance(a, b)`: the symmetric Hausdorff distance, the
//   larger of the two directed ones.
//
// These are distances between the boundaries, not between the regions: a ring
// inside another is not at distance 0 from it.
//
// Why edges and not only vertices: the farthest point of a from b is either a
// vertex of a or a point inside an edge of a equidistant from two features of
// b (the middle of a long edge that spans a bay of b), so the vertices alone
// can give too small a value. Each edge of a is searched by branch and bound:
// the distance to b along the edge is 1-Lipschitz, and it is at most the
// distance to any single segment of b, which is convex along the edge and so
// below its chord. A piece of an edge is dropped when either bound proves it
// holds no point farther than the current best by more than the tolerance;
// otherwise it is split where the bound peaks (the estimated crossing of the
// two nearest features, so a maximum between two straight features is found
// at once).
//
// Guarantee: the result r is the distance of a point of a (so r <= H up to
// rounding) and H <= max((1 + 1e-3) r, r + 1e-9 D), D the larger
// bounding-box diagonal of a and b. It is computed in doubles: it is a
// measure, not a predicate.
//
// Cost: the nearest segment of b is found in CGAL's AABB tree (the rings lie
// in the plane z = 0: CGAL 5.5's tree is three-dimensional), built once per
// ring, O(n log n); each query is about O(log n). Two rings of 20,000 vertices
// take a few tenths of a second.
#ifndef FUZZYMORPH_QUALITY_HAUSDORFF_DISTANCE_H
#define FUZZYMORPH_QUALITY_HAUSDORFF_DISTANCE_H

#include <fuzzymorph/exceptions.h>

#include <CGAL/AABB_segment_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace fuzzymorph {

namespace internal {

using Ring_point_2 = std::array<double, 2>;

/// Throws unless `ring` has a point and every coordinate is finite; `what`
/// names the caller and the ring in the message.
inline void check_distance_ring(const std::vector<Ring_point_2>& ring, const std::string& what) {
  if (ring.empty()) throw Invalid_argument_error(what + ": the ring has no points");
  for (std::size_t k = 0; k < ring.size(); ++k)
    if (!std::isfinite(ring[k][0]) || !std::isfinite(ring[k][1]))
      throw Invalid_argument_error(what + ": point " + std::to_string(k) + " has a non-finite coordinate");
}

inline double ring_diagonal(const std::vector<Ring_point_2>& ring) {
  double x0 = ring[0][0], x1 = x0, y0 = ring[0][1], y1 = y0;
  for (const Ring_point_2& p : ring)
    x0 = std::min(x0, p[0]), x1 = std::max(x1, p[0]), y0 = std::min(y0, p[1]), y1 = std::max(y1, p[1]);
  return std::hypot(x1 - x0, y1 - y0);
}

/// Distance from p to the segment [s, e] (a point when s == e).
inline double point_segment_distance(const Ring_point_2& p, const Ring_point_2& s, const Ring_point_2& e) {
  const double dx = e[0] - s[0], dy = e[1] - s[1];
  const double px = p[0] - s[0], py = p[1] - s[1];
  const double length2 = dx * dx + dy * dy;
  double u = length2 > 0 ? (px * dx + py * dy) / length2 : 0.0;
  u = std::clamp(u, 0.0, 1.0);
  return std::hypot(px - u * dx, py - u * dy);
}

/// One ring, ready for distance queries: its non-degenerate edges in an AABB
/// tree. Built once and queried from many points (or many rings: the quality
/// measure compares every frame with the same two end frames).
class Ring_distance_2 {
public:
  struct Nearest {
    double distance;
    std::size_t segment;  // index into the edges kept
  };

  explicit Ring_distance_2(const std::vector<Ring_point_2>& ring,
                           const std::string& what = "boundary_hausdorff_distance")
      : Ring_distance_2(std::vector<std::vector<Ring_point_2>>{ring}, what) {}

  /// Several rings as one boundary (the rings of a multipolygon).
  explicit Ring_distance_2(const std::vector<std::vector<Ring_point_2>>& rings,
                           const std::string& what = "boundary_hausdorff_distance")
      : diagonal_(0) {
    if (rings.empty()) throw Invalid_argument_error(what + ": no rings");
    double x0 = std::numeric_limits<double>::infinity(), x1 = -x0, y0 = x0, y1 = -x0;
    for (const std::vector<Ring_point_2>& ring : rings) {
      check_distance_ring(ring, what);
      for (const Ring_point_2& p : ring)
        x0 = std::min(x0, p[0]), x1 = std::max(x1, p[0]), y0 = std::min(y0, p[1]), y1 = std::max(y1, p[1]);
      const std::size_t n = ring.size();
      for (std::size_t k = 0; k < n; ++k) {
        const Ring_point_2 &s = ring[k], &e = ring[(k + 1) % n];
        // A zero-length edge adds nothing its neighbours do not: its point ends
        // them. Only a boundary of one place keeps one, as a point.
        if (s != e) edges_.push_back({s, e});
      }
    }
    diagonal_ = std::hypot(x1 - x0, y1 - y0);
    if (edges_.empty()) {
      edges_.push_back({rings[0][0], rings[0][0]});
      return;
    }
    segments_.reserve(edges_.size());
    for (const auto& edge : edges_)
      segments_.emplace_back(Point_3(edge[0][0], edge[0][1], 0), Point_3(edge[1][0], edge[1][1], 0));
    tree_ = std::make_unique<Tree>(segments_.cbegin(), segments_.cend());
    tree_->do_not_accelerate_distance_queries();  // every query brings its hint
    tree_->build();
  }

  Ring_distance_2(const Ring_distance_2&) = delete;  // the tree points into segments_
  Ring_distance_2& operator=(const Ring_distance_2&) = delete;

  double diagonal() const noexcept { return diagonal_; }
  std::size_t segment_count() const noexcept { return edges_.size(); }

  double segment_distance(const Ring_point_2& p, std::size_t segment) const {
    return point_segment_distance(p, edges_[segment][0], edges_[segment][1]);
  }

  /// The nearest edge to p; `hint`, an edge probably near, only speeds the
  /// search up (the tree starts from its distance instead of a guess).
  Nearest nearest(const Ring_point_2& p, std::size_t hint = 0) const {
    if (!tree_) return {segment_distance(p, 0), 0};
    hint = std::min(hint, edges_.size() - 1);
    const Point_3 query(p[0], p[1], 0);
    const Point_3 on_hint = segments_[hint].source();
    const auto found =
        tree_->closest_point_and_primitive(query, std::make_pair(on_hint, segments_.cbegin() + static_cast<std::ptrdiff_t>(hint)));
    const std::size_t segment = static_cast<std::size_t>(found.second - segments_.cbegin());
    return {segment_distance(p, segment), segment};
  }

  /// The directed Hausdorff distance from ring `a` to this ring, with the
  /// guarantee of the header comment for the diagonal `size`.
  double directed_from(const std::vector<Ring_point_2>& a, double size,
                       const std::string& what = "boundary_hausdorff_distance") const {
    check_distance_ring(a, what);
    constexpr double relative = 1e-3;
    const double absolute = 1e-9 * size;
    const std::size_t n = a.size();
    std::vector<Nearest> at_vertex(n);
    double best = 0;
    std::size_t hint = 0;
    for (std::size_t k = 0; k < n; ++k) {
      at_vertex[k] = nearest(a[k], hint);
      hint = at_vertex[k].segment;  // consecutive vertices are close: a good start
      best = std::max(best, at_vertex[k].distance);
    }
    if (n == 1) return best;

    struct Piece {
      Ring_point_2 p0, p1;
      Nearest n0, n1;
    };
    std::vector<Piece> pieces;
    for (std::size_t k = 0; k < n; ++k) {
      const std::size_t next = (k + 1) % n;
      if (a[k] == a[next]) continue;
      pieces.push_back({a[k], a[next], at_vertex[k], at_vertex[next]});
      while (!pieces.empty()) {
        const Piece piece = pieces.back();
        pieces.pop_back();
        const double length = std::hypot(piece.p1[0] - piece.p0[0], piece.p1[1] - piece.p0[1]);
        const double f0 = piece.n0.distance, f1 = piece.n1.distance;
        // Lipschitz: the two cones from the ends meet at most this high, here.
        double bound = (f0 + f1 + length) / 2;
        double split = length > 0 ? (length + f1 - f0) / (2 * length) : 0.5;
        if (piece.n0.segment == piece.n1.segment) {
          // One edge of b is nearest at both ends: the distance to it is
          // convex along the piece, so at most its larger end value.
          if (std::max(f0, f1) < bound) bound = std::max(f0, f1);
        } else {
          // Below the lower of the two chords (end values of the distances to
          // the two nearest edges); they cross where the bound peaks.
          const double a1 = segment_distance(piece.p1, piece.n0.segment);  // the first's chord: f0 -> a1
          const double b0 = segment_distance(piece.p0, piece.n1.segment);  // the second's: b0 -> f1
          const double rise = std::max(0.0, b0 - f0), fall = std::max(0.0, a1 - f1);
          const double lambda = rise + fall > 0 ? rise / (rise + fall) : 0.5;
          const double chord = std::max({f0, f1, f0 + lambda * (a1 - f0)});
          if (chord < bound) bound = chord, split = lambda;
        }
        const double limit = std::max(best * (1 + relative), best + absolute);
        // !(bound > limit) also ends the search on a NaN.
        if (!(bound > limit) || !(length > absolute)) continue;
        split = std::clamp(split, 1.0 / 16, 15.0 / 16);  // both parts shrink
        const Ring_point_2 m = {piece.p0[0] + split * (piece.p1[0] - piece.p0[0]),
                                piece.p0[1] + split * (piece.p1[1] - piece.p0[1])};
        const Nearest at_m = nearest(m, split < 0.5 ? piece.n0.segment : piece.n1.segment);
        best = std::max(best, at_m.distance);
        pieces.push_back({piece.p0, m, piece.n0, at_m});
        pieces.push_back({m, piece.p1, at_m, piece.n1});
      }
    }
    return best;
  }

private:
  using Epick = CGAL::Exact_predicates_inexact_constructions_kernel;
  using Point_3 = Epick::Point_3;
  using Segments = std::vector<Epick::Segment_3>;
  using Primitive = CGAL::AABB_segment_primitive<Epick, Segments::const_iterator>;
  using Tree = CGAL::AABB_tree<CGAL::AABB_traits<Epick, Primitive>>;

  double diagonal_;
  std::vector<std::array<Ring_point_2, 2>> edges_;
  Segments segments_;
  std::unique_ptr<Tree> tree_;
};

/// The symmetric distance between two prepared rings.
inline double boundary_hausdorff_distance(const Ring_distance_2& a_prepared, const std::vector<Ring_point_2>& a,
                                          const Ring_distance_2& b_prepared, const std::vector<Ring_point_2>& b) {
  const double size = std::max(a_prepared.diagonal(), b_prepared.diagonal());
  return std::max(b_prepared.directed_from(a, size), a_prepared.directed_from(b, size));
}

}  // namespace internal

/// The largest distance from a point of closed boundary `a` (vertices and
/// edges) to closed boundary `b`. Throws Invalid_argument_error on an empty
/// ring or a non-finite coordinate.
inline double directed_boundary_hausdorff_distance(const std::vector<std::array<double, 2>>& a,
                                                   const std::vector<std::array<double, 2>>& b) {
  internal::check_distance_ring(a, "directed_boundary_hausdorff_distance: ring a");
  const internal::Ring_distance_2 to_b(b, "directed_boundary_hausdorff_distance: ring b");
  return to_b.directed_from(a, std::max(internal::ring_diagonal(a), to_b.diagonal()));
}

/// The symmetric Hausdorff distance between closed boundaries `a` and `b`.
/// Throws Invalid_argument_error on an empty ring or a non-finite coordinate.
inline double boundary_hausdorff_distance(const std::vector<std::array<double, 2>>& a,
                                          const std::vector<std::array<double, 2>>& b) {
  const internal::Ring_distance_2 to_a(a, "boundary_hausdorff_distance: ring a");
  const internal::Ring_distance_2 to_b(b, "boundary_hausdorff_distance: ring b");
  return internal::boundary_hausdorff_distance(to_a, a, to_b, b);
}

}  // namespace fuzzymorph

#endif  // FUZZYMORPH_QUALITY_HAUSDORFF_DISTANCE_H
