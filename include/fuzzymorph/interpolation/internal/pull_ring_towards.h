// pull_ring_towards: moves the points of a simple ring back towards the
// points of another ring of the same length (its goal), one point at a time,
// each move kept only where the ring stays simple.
//
// Why: the convex-combination fallback mends a frame into an embedding of the
// box's fixed triangulation. Where a triangle of that triangulation is turned
// over in the frame it replaces although the frame's ring is simple there
// (three ring points, as on Japan's generalization pair at t = 0.8), every
// embedding must move ring points the outline does not need moved. The frame
// is the ring; the triangulation is the means to a simple one. Once the ring
// is simple it is drawn back to the goal wherever it stays simple.
//
// Every move is checked exactly (orientation predicates of Epick, exact on
// the doubles) against the ring as it is: the two edges of the moved point
// must meet no other edge and the consecutive ones only at their shared
// point, so a simple ring stays simple after each move, whatever the goal.
// Candidate edges come from a uniform grid over the box of both rings, kept
// up to date as points move. The work is bounded (`Ring_pull_limits`): where
// long edges would cross many cells the pull stops, leaving the ring simple.
#ifndef FUZZYMORPH_INTERPOLATION_INTERNAL_PULL_RING_TOWARDS_H
#define FUZZYMORPH_INTERPOLATION_INTERNAL_PULL_RING_TOWARDS_H

#include <fuzzymorph/polygon/internal/edge_grid.h>
#include <fuzzymorph/polygon/internal/is_simple_ring.h>

#include <CGAL/Bbox_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

namespace fuzzymorph {
namespace internal {

/// How far the pull goes. A point that cannot reach its goal moves half its
/// way left where that is open, at most `partial_moves_per_point` times (its
/// gap to what blocks it then stays at least 1/2^k of its way at the start):
/// the pull must not leave the ring all but touching itself.
struct Ring_pull_limits {
  int partial_moves_per_point = 6;
  /// Passes over the points still away from their goal (a point blocked by
  /// another that has not yet moved gets its turn in the next pass).
  int passes = 16;
  /// Grid cells and candidate edges visited, per point of the ring, before
  /// the pull stops (long edges across many cells).
  std::size_t work_per_point = 4096;
};

/// Pulls the simple ring `ring` towards `goal` (the same length; any ring,
/// simple or not) as far as `ring` stays simple; returns how many points
/// moved. Rings of fewer than 4 points, and non-finite coordinates, are left
/// as they are.
inline std::size_t pull_ring_towards(std::vector<std::array<double, 2>>& ring,
                                     const std::vector<std::array<double, 2>>& goal,
                                     const Ring_pull_limits& limits = {}) {
  using K = CGAL::Exact_predicates_inexact_constructions_kernel;
  using P2 = K::Point_2;
  const std::size_t n = ring.size();
  if (n < 4 || goal.size() != n) return 0;
  for (std::size_t k = 0; k < n; ++k)
    if (!std::isfinite(ring[k][0]) || !std::isfinite(ring[k][1]) || !std::isfinite(goal[k][0]) ||
        !std::isfinite(goal[k][1]))
      return 0;
  std::vector<std::size_t> away;
  for (std::size_t k = 0; k < n; ++k)
    if (ring[k] != goal[k]) away.push_back(k);
  if (away.empty()) return 0;

  const K traits;
  const auto orientation = traits.orientation_2_object();
  const auto compare = traits.compare_xy_2_object();
  const auto point = [&](std::size_t k) { return P2(ring[k][0], ring[k][1]); };
  const auto next = [n](std::size_t k) { return k + 1 == n ? std::size_t{0} : k + 1; };
  const auto previous = [n](std::size_t k) { return k == 0 ? n - 1 : k - 1; };
  // Consecutive edges [a, b], [b, c] (a != b, b != c) have more than b in
  // common when the three are collinear and the ring doubles back at b.
  const auto doubles_back = [&](const P2& a, const P2& b, const P2& c) {
    return compare(b, c) != compare(a, b) && orientation(a, b, c) == CGAL::COLLINEAR;
  };

  // The grid over the box of both rings: every point the pull places lies
  // between its place and its goal, so inside that box.
  CGAL::Bbox_2 all(ring[0][0], ring[0][1], ring[0][0], ring[0][1]);
  double extent = 0;
  for (std::size_t k = 0; k < n; ++k) {
    all += CGAL::Bbox_2(ring[k][0], ring[k][1], ring[k][0], ring[k][1]);
    all += CGAL::Bbox_2(goal[k][0], goal[k][1], goal[k][0], goal[k][1]);
    const auto& a = ring[k];
    const auto& b = ring[next(k)];
    extent += std::max(std::abs(a[0] - b[0]), std::abs(a[1] - b[1]));
  }
  const std::optional<Edge_grid> sized = edge_grid(all, extent, n);
  if (!sized) return 0;
  const Edge_grid& cells_grid = *sized;
  using Cells = Edge_grid::Cells;
  const auto cells_of = [&](const std::array<double, 2>& a, const std::array<double, 2>& b) {
    return cells_grid.cells_of(CGAL::Bbox_2(std::min(a[0], b[0]), std::min(a[1], b[1]), std::max(a[0], b[0]),
                                            std::max(a[1], b[1])));
  };
  // Work is bounded: cell registrations and visits, and segment tests, at
  // most `work_per_point` per point of the ring. Where long edges would
  // cross many cells the grid does not pay: the pull stops there, and the
  // ring is simple however far it got (every move was checked).
  const std::size_t most_work = limits.work_per_point * n;
  std::size_t work = 0;
  std::size_t registered = 0;
  for (std::size_t e = 0; e < n; ++e) {
    const Cells c = cells_of(ring[e], ring[next(e)]);
    registered += (static_cast<std::size_t>(c.x1 - c.x0) + 1) * (static_cast<std::size_t>(c.y1 - c.y0) + 1);
  }
  if (registered > most_work / 4) return 0;
  std::vector<std::vector<std::uint32_t>> grid(cells_grid.cell_count());
  std::vector<Cells> edge_cells(n);
  const auto insert = [&](std::size_t e) {
    const Cells c = edge_cells[e] = cells_of(ring[e], ring[next(e)]);
    for (std::uint32_t y = c.y0; y <= c.y1; ++y)
      for (std::uint32_t x = c.x0; x <= c.x1; ++x)
        grid[cells_grid.index(x, y)].push_back(static_cast<std::uint32_t>(e)), ++work;
  };
  const auto erase = [&](std::size_t e) {
    const Cells c = edge_cells[e];
    for (std::uint32_t y = c.y0; y <= c.y1; ++y)
      for (std::uint32_t x = c.x0; x <= c.x1; ++x) {
        auto& cell = grid[cells_grid.index(x, y)];
        const auto at = std::find(cell.begin(), cell.end(), static_cast<std::uint32_t>(e));
        *at = cell.back();
        cell.pop_back();
      }
  };
  for (std::size_t e = 0; e < n; ++e) insert(e);

  // Whether [a, b] meets an edge of the ring other than those in `skip`.
  std::vector<std::uint32_t> seen(n, 0);
  std::uint32_t stamp = 0;
  const auto meets_other_edge = [&](const std::array<double, 2>& a, const std::array<double, 2>& b,
                                    const std::array<std::size_t, 3>& skip) {
    ++stamp;
    for (const std::size_t e : skip) seen[e] = stamp;
    const P2 pa(a[0], a[1]), pb(b[0], b[1]);
    const Cells c = cells_of(a, b);
    for (std::uint32_t y = c.y0; y <= c.y1; ++y)
      for (std::uint32_t x = c.x0; x <= c.x1; ++x)
        for (const std::uint32_t e : grid[cells_grid.index(x, y)]) {
          ++work;
          if (seen[e] == stamp) continue;
          seen[e] = stamp;
          if (segments_meet(traits, pa, pb, point(e), point(next(e)))) return true;
        }
    return false;
  };
  // Whether the ring stays simple with point v at p.
  const auto open = [&](std::size_t v, const std::array<double, 2>& p) {
    const std::size_t before = previous(v), after = next(v);
    if (p == ring[before] || p == ring[after]) return false;
    const P2 q(p[0], p[1]);
    if (doubles_back(point(previous(before)), point(before), q) || doubles_back(point(before), q, point(after)) ||
        doubles_back(q, point(after), point(next(after))))
      return false;
    // Edge e joins points e and e + 1: v's edges are `before` and v.
    return !meets_other_edge(ring[before], p, {previous(before), before, v}) &&
           !meets_other_edge(p, ring[after], {before, v, after});
  };
  const auto move = [&](std::size_t v, const std::array<double, 2>& p) {
    const std::size_t before = previous(v);
    erase(before), erase(v);
    ring[v] = p;
    insert(before), insert(v);
  };

  std::vector<int> partial_moves(n, 0);
  std::vector<char> moved_at_all(n, 0);
  for (int pass = 0; pass < limits.passes && !away.empty(); ++pass) {
    bool moved = false;
    std::vector<std::size_t> still_away;
    for (const std::size_t v : away) {
      if (work > most_work) break;
      if (open(v, goal[v])) {
        move(v, goal[v]);
        moved = true;
        moved_at_all[v] = 1;
        continue;
      }
      if (partial_moves[v] < limits.partial_moves_per_point) {
        const std::array<double, 2> half{0.5 * (ring[v][0] + goal[v][0]), 0.5 * (ring[v][1] + goal[v][1])};
        if (half != ring[v] && half != goal[v] && open(v, half)) {
          move(v, half);
          ++partial_moves[v];
          moved = true;
          moved_at_all[v] = 1;
        }
      }
      still_away.push_back(v);
    }
    away = std::move(still_away);
    if (!moved) break;
  }
  return static_cast<std::size_t>(std::count(moved_at_all.begin(), moved_at_all.end(), 1));
}

}  // namespace internal
}  // namespace fuzzymorph

#endif  // FUZZYMORPH_INTERPOLATION_INTERNAL_PULL_RING_TOWARDS_H
