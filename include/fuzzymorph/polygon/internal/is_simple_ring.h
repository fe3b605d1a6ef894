// is_simple_ring: the verdict of CGAL::is_simple_2 on a ring, found faster.
//
// CGAL's sweep keeps a balanced tree of edges ordered by exact predicates and
// dominates the exact check of a morph's frames. Here the candidate pairs of
// edges come from a uniform grid over the bounding box instead: on outlines
// (edges short against the ring, spread over the box) each edge meets a few
// cells and few other edges, and every candidate is decided once by an exact
// predicate. Doubles only choose the candidates, conservatively; where the grid
// would not pay (an edge crossing many cells, many edges in one cell), the
// ring goes to CGAL::is_simple_2 itself, so the worst case stays O(n log n).
//
// Semantics (those of CGAL::is_simple_2, Polygon_2_simplicity.h): a ring is
// simple when its vertices are pairwise distinct, two edges that do not share
// a vertex have no point in common, and two consecutive edges have only their
// shared vertex in common (they overlap exactly when the three vertices are
// collinear and the ring doubles back at the middle one). A ring of fewer
// than 3 vertices is decided by CGAL::is_simple_2 (simple when its points are
// distinct); a triangle is simple unless its vertices are collinear.
#ifndef FUZZYMORPH_POLYGON_INTERNAL_IS_SIMPLE_RING_H
#define FUZZYMORPH_POLYGON_INTERNAL_IS_SIMPLE_RING_H

#include <fuzzymorph/polygon/internal/edge_grid.h>

#include <CGAL/Bbox_2.h>
#include <CGAL/Polygon_2_algorithms.h>
#include <CGAL/enum.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

namespace fuzzymorph {
namespace internal {

/// Beyond this many cell registrations, or candidate pairs, per edge the grid
/// costs more than the sweep it replaces (many long edges, or most edges in a
/// few cells): such rings go to CGAL::is_simple_2.
constexpr std::size_t simple_ring_work_per_edge = 32;

/// Whether segments [a, b] and [c, d] (a != b, c != d) have a point in common,
/// by orientations only: on Epick these are statically filtered, cheaper than
/// the filtered segment intersection test.
template <class P>
bool segments_meet(const P& traits, const typename P::Point_2& a, const typename P::Point_2& b,
                   const typename P::Point_2& c, const typename P::Point_2& d) {
  const auto orientation = traits.orientation_2_object();
  const CGAL::Orientation abc = orientation(a, b, c), abd = orientation(a, b, d);
  if (abc == abd && abc != CGAL::COLLINEAR) return false;
  const CGAL::Orientation cda = orientation(c, d, a), cdb = orientation(c, d, b);
  if (cda == cdb && cda != CGAL::COLLINEAR) return false;
  // Each segment now reaches the other's line (or lies on it); unless both
  // lie on one line that is a common point.
  if (abc != CGAL::COLLINEAR || abd != CGAL::COLLINEAR) return true;
  // On one line the xy order is the order along it: the spans must overlap.
  const auto compare = traits.compare_xy_2_object();
  const bool ab = compare(a, b) == CGAL::SMALLER, cd = compare(c, d) == CGAL::SMALLER;
  const auto& ab_low = ab ? a : b;
  const auto& ab_high = ab ? b : a;
  const auto& cd_low = cd ? c : d;
  const auto& cd_high = cd ? d : c;
  return compare(ab_high, cd_low) != CGAL::SMALLER && compare(cd_high, ab_low) != CGAL::SMALLER;
}

/// The grid's verdict: simple, not simple, or too much work (the sweep then
/// decides, once the grid's memory is released).
enum class Grid_verdict { simple, not_simple, undecided };

/// `is_simple_ring` on a ring of at least 3 vertices, through the grid.
template <class P>
Grid_verdict simple_ring_by_grid(const std::vector<typename P::Point_2>& q, std::size_t work_per_edge) {
  const std::size_t n = q.size();
  const P traits;
  const auto orientation = traits.orientation_2_object();
  const auto compare = traits.compare_xy_2_object();
  const auto next = [n](std::size_t k) { return k + 1 == n ? std::size_t{0} : k + 1; };

  // Consecutive edges: a zero-length edge (CGAL rejects any repeated point),
  // or a doubling back at the shared vertex: the three vertices collinear and
  // the middle one not strictly between the others. On a line the xy order is
  // the order along it, so a vertex between its neighbours in xy order needs
  // no orientation (which, on nearly straight runs, the filter cannot decide
  // in double). Equal vertices elsewhere need no test of their own: the two
  // edges leaving them do not share a vertex (they would only if the vertices
  // were consecutive) and meet there.
  for (std::size_t k = 0; k < n; ++k) {
    const auto& a = q[k];
    const auto& b = q[next(k)];
    const auto& c = q[next(next(k))];
    const CGAL::Comparison_result ab = compare(a, b);
    if (ab == CGAL::EQUAL) return Grid_verdict::not_simple;
    if (compare(b, c) != ab && orientation(a, b, c) == CGAL::COLLINEAR) return Grid_verdict::not_simple;
  }
  // In a triangle every two edges are consecutive: decided above.
  if (n == 3) return Grid_verdict::simple;

  // The box of an edge: exact for double coordinates, enclosing for exact
  // number types (CGAL's bbox of a point is an interval around it). Two edges
  // that meet have boxes that overlap as closed boxes.
  const auto box = [&](std::size_t k) { return q[k].bbox() + q[next(k)].bbox(); };
  CGAL::Bbox_2 all = q[0].bbox();
  double extent = 0;
  for (std::size_t k = 0; k < n; ++k) {
    const CGAL::Bbox_2 b = box(k);
    all += b;
    extent += std::max(b.xmax() - b.xmin(), b.ymax() - b.ymin());
  }
  const std::optional<Edge_grid> grid = edge_grid(all, extent, n);
  if (!grid) return Grid_verdict::undecided;
  const std::size_t columns = grid->columns, rows = grid->rows;
  using Cells = Edge_grid::Cells;
  std::vector<Cells> cells(n);
  // (At most 2^31 registrations: cell starts and edge numbers are 32-bit.)
  const std::size_t most = std::size_t{1} << 31;
  const std::size_t budget = work_per_edge > most / n ? most : work_per_edge * n;
  std::size_t registrations = 0;
  for (std::size_t k = 0; k < n; ++k) {
    const Cells& r = cells[k] = grid->cells_of(box(k));
    registrations += std::size_t{r.x1 - r.x0 + 1} * std::size_t{r.y1 - r.y0 + 1};
    if (registrations > budget) return Grid_verdict::undecided;
  }

  // The edges of each cell, in increasing order: a counting sort, filled
  // from the back so that `start[c]` ends at the first edge of cell c.
  const std::size_t cell_count = grid->cell_count();
  std::vector<std::uint32_t> start(cell_count + 1, 0);
  for (const Cells& r : cells)
    for (std::size_t y = r.y0; y <= r.y1; ++y)
      for (std::size_t x = r.x0; x <= r.x1; ++x) ++start[y * columns + x];
  std::size_t pairs = 0;
  for (std::size_t c = 0; c < cell_count; ++c) {
    const std::size_t here = start[c];
    pairs += here * (here - (here > 0 ? 1 : 0)) / 2;
    if (c > 0) start[c] += start[c - 1];
  }
  start[cell_count] = static_cast<std::uint32_t>(registrations);
  if (pairs > budget) return Grid_verdict::undecided;
  std::vector<std::uint32_t> member(registrations);
  for (std::size_t k = n; k-- > 0;)
    for (std::size_t y = cells[k].y0; y <= cells[k].y1; ++y)
      for (std::size_t x = cells[k].x0; x <= cells[k].x1; ++x)
        member[--start[y * columns + x]] = static_cast<std::uint32_t>(k);

  // Each pair of edges that share cells is decided in the first cell they
  // share (the largest of their lowest columns and rows), so once.
  for (std::size_t y = 0; y < rows; ++y) {
    for (std::size_t x = 0; x < columns; ++x) {
      const std::size_t c = y * columns + x;
      for (std::size_t i = start[c]; i < start[c + 1]; ++i) {
        const std::size_t a = member[i];
        const Cells& ra = cells[a];
        for (std::size_t j = i + 1; j < start[c + 1]; ++j) {
          const std::size_t b = member[j];
          const Cells& rb = cells[b];
          // Consecutive edges were decided above (b > a: b follows a, or a
          // is the first edge and b the last).
          if (b == a + 1 || (a == 0 && b + 1 == n)) continue;
          if (std::max(ra.x0, rb.x0) != x || std::max(ra.y0, rb.y0) != y) continue;
          if (!CGAL::do_overlap(box(a), box(b))) continue;
          if (segments_meet(traits, q[a], q[next(a)], q[b], q[next(b)])) return Grid_verdict::not_simple;
        }
      }
    }
  }
  return Grid_verdict::simple;
}

/// CGAL::is_simple_2(q.begin(), q.end(), P()), the same verdict (P: a kernel
/// with exact predicates). `work_per_edge` bounds the grid's work before the
/// sweep takes over (0: the sweep always); `used_grid`, when given, tells
/// whether the grid decided (tests use both).
template <class P>
bool is_simple_ring(const std::vector<typename P::Point_2>& q,
                    std::size_t work_per_edge = simple_ring_work_per_edge, bool* used_grid = nullptr) {
  const std::size_t n = q.size();
  if (used_grid) *used_grid = false;
  if (n == 0) return true;  // (CGAL reads past the end of an empty range)
  if (n >= 3 && work_per_edge > 0 && n <= (std::size_t{1} << 26)) {
    const Grid_verdict verdict = simple_ring_by_grid<P>(q, work_per_edge);
    if (verdict != Grid_verdict::undecided) {
      if (used_grid) *used_grid = true;
      return verdict == Grid_verdict::simple;
    }
  }
  return CGAL::is_simple_2(q.begin(), q.end(), P());
}

}  // namespace internal
}  // namespace fuzzymorph

#endif  // FUZZYMORPH_POLYGON_INTERNAL_IS_SIMPLE_RING_H
