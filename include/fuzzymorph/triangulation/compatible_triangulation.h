// compatible_triangulation: triangulations of two corresponding outlines with
// the same connectivity, for an as-rigid-as-possible morph (one affine map per
// triangle).
//
// Input: two simple counter-clockwise rings with the same number n >= 3 of
// points, point k of the source corresponding to point k of the target.
// Collinear consecutive points and very thin parts are fine; repeated
// consecutive points (also a last point equal to the first) are not.
// Output: triangles (i, j, k) over the n ring points and Steiner points added
// in both at corresponding places, every triangle strictly counter-clockwise
// (CGAL::orientation == LEFT_TURN, decided exactly on the stored doubles by
// Exact_predicates_inexact_constructions_kernel) in BOTH embeddings.
//
// Why "all triangles positive" is enough. Take a triangulated disk whose
// boundary maps onto a simple polygon, and a point p off every edge. Summing
// the winding numbers of the triangles' boundaries around p, the interior
// edges cancel (each appears once in each direction), so the sum equals the
// winding number of the ring: 1 inside, 0 outside. When every triangle is
// positive, each term is 1 or 0, so p is covered exactly once inside and never
// outside: the triangles tile the polygon without overlap, i.e. the map is an
// embedding. `is_compatible_triangulation` checks exactly this: the
// combinatorial disk (edges paired, the ring edges once, Euler characteristic
// 1) and every triangle positive in both; the rings themselves are checked
// simple on input.
//
// The algorithm, cheapest first. A work list of polygon pairs (index cycles,
// the whole ring first); each pair goes through these steps until one of
// them triangulates it or cuts it into smaller pairs:
//  1. Fast path: the constrained Delaunay triangulation (CDT) of the source
//     polygon; if all its triangles are positive in the target, done with no
//     Steiner point. Likewise the target's CDT checked in the source (the
//     better of the two, by smallest angle, when both work).
//  2. Split: the diagonals common to both CDTs are diagonals of both
//     polygons; cutting along all of them gives pairs of corresponding
//     sub-polygons, each with its two restricted CDTs, back to step 1.
//  3. Compatible ear clipping: cut off, best smallest angle first, a vertex
//     whose ear is strictly convex and empty (closed triangle, exact) in
//     both. What is left when no common ear remains starts over at step 1
//     (its CDTs differ from the restricted ones).
//  4. Steiner-free splits and single Steiner points, for a pair without a
//     common ear: a diagonal of one CDT that is also a diagonal of the other
//     polygon (O(k^2)); for pieces of at most ct_diagonal_search_limit
//     vertices, any diagonal valid in both (O(k^3) search), the most balanced
//     first; if both polygons are star-shaped, one Steiner point in both
//     kernels and a fan.
//  5. Corresponding interior paths (internal/steiner_paths.h; the link-path
//     idea of Babikov, Souvaine and Wenger 1997 and Gupta and Wenger 1997):
//     between two opposite vertices, a polyline through the polygon's CDT
//     sleeve with few bends in each polygon, as many in both; the bends are
//     Steiner points and both pairs halve. Used when the overlay of step 6
//     would need more Steiner points than the piece has vertices.
//  6. Always succeeding: B. Aronov, R. Seidel, D. Souvaine, "On compatible
//     triangulations of simple polygons", Computational Geometry 3 (1993)
//     27-35 — the overlay of both CDTs drawn on a convex polygon with exact
//     integer vertices (i, i^2), a Steiner point per crossing, O(k^2) of them
//     for a piece of k vertices (internal/overlay_triangulation.h). In
//     practice it only meets pieces of a few vertices.
//  7. Improvement (`improve`), in the spirit of V. Surazhsky, C. Gotsman,
//     "High quality compatible triangulations", Engineering with Computers 20
//     (2004) 147-156: flips of interior edges that raise the smallest angle
//     (worst of the two embeddings) and keep both new triangles positive in
//     both; then each Steiner point moves, in each embedding, to the best of
//     a few candidates (Laplacian steps toward its neighbours' centroid, the
//     centre of the kernel of its neighbours' polygon) where every incident
//     triangle stays positive (exact) and their smallest angle does not drop;
//     flips again, twice. The smallest angle of the whole never drops.
// Splits never follow a diagonal or path closer than 1e-6 rad to the
// boundary at its ends or nearer than 1e-9 of the size to a vertex, and ears
// thinner than 1e-6 rad are not cut: along an almost straight chain (points a
// rounding error off a line, as arc-length resampling makes them) these would
// leave needles where no Steiner point has a representable position.
// All Steiner points are interior: crossings of diagonals, points in an open
// kernel, and path bends at midpoints of diagonals (paths touch the boundary
// only at their ends). Every step's output is decided by exact predicates
// except the rounding of the overlay's rational crossings to double; the
// result is checked exactly at the end, a triangle the rounding turned over
// is repaired by moving its Steiner point into the kernel of its neighbours,
// and if that fails Compatible_triangulation_error is thrown rather than an
// invalid result returned.
//
// Cost: steps 1-2 are O(n log n) (CGAL's CDT); ear clipping O(k r) for a
// piece of k vertices with r reflex ones; step 4 O(k^2); a path O(k) per
// bend checked exactly; the overlay O(k^2) in its crossings. Measured at -O2
// (one core, a loaded machine): resampled cow/deer and E/F at 2,000 points
// about 0.1 s each, the CDT-only cases at 20,000 points about 0.4 s.
//
// Errors: Invalid_argument_error when the point counts differ, n < 3, a
// coordinate is not finite, a ring repeats a point consecutively, is not
// simple (check_outline) or is not counter-clockwise, or when more than
// `max_steiner_points` Steiner points would be needed (the message names the
// count); Compatible_triangulation_error (an Error) on an internal failure.
#ifndef FUZZYMORPH_TRIANGULATION_COMPATIBLE_TRIANGULATION_H
#define FUZZYMORPH_TRIANGULATION_COMPATIBLE_TRIANGULATION_H

#include <fuzzymorph/exceptions.h>
#include <fuzzymorph/polygon/check_outline.h>
#include <fuzzymorph/triangulation/compatible_triangulation_options.h>
#include <fuzzymorph/triangulation/internal/compatible_ears.h>
#include <fuzzymorph/triangulation/internal/improve_triangulation.h>
#include <fuzzymorph/triangulation/internal/overlay_triangulation.h>
#include <fuzzymorph/triangulation/internal/polygon_pieces.h>
#include <fuzzymorph/triangulation/internal/steiner_paths.h>
#include <fuzzymorph/triangulation/internal/triangulation_geometry.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_2.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

namespace fuzzymorph {

/// Two triangulations with one connectivity. `source` and `target` hold the
/// n ring points first (in ring order), then the Steiner points; `triangles`
/// index both and are counter-clockwise in both.
struct Compatible_triangulation {
  using Point = std::array<double, 2>;
  std::vector<Point> source, target;
  std::size_t boundary_points = 0;
  std::vector<std::array<std::size_t, 3>> triangles;
  std::size_t steiner_points() const { return source.size() - boundary_points; }
};

/// Angles over the triangles, each triangle counted by the worse of its two
/// embeddings: the smallest, and the mean of the triangles' smallest angles.
struct Triangulation_quality {
  double smallest_angle_degrees;
  double mean_smallest_angle_degrees;
};

inline Triangulation_quality triangulation_quality(const Compatible_triangulation& t) {
  double smallest = 180, sum = 0;
  for (const auto& triangle : t.triangles) {
    const double angle = internal::ct_smallest_angle(t.source, t.target, triangle) * 180.0 / M_PI;
    smallest = std::min(smallest, angle), sum += angle;
  }
  if (t.triangles.empty()) return {0, 0};
  return {smallest, sum / static_cast<double>(t.triangles.size())};
}

/// Exact check that `t` is a compatible triangulation of a disk: equal sizes,
/// n >= 3 ring points, indices in range, no triangle repeating a vertex, every
/// triangle LEFT_TURN in both embeddings, every directed edge in at most one
/// triangle, each interior edge in exactly two triangles in opposite
/// directions, each ring edge (k, k+1) in exactly one triangle (and never
/// (k+1, k)), every point in some triangle, and V - E + F = 1.
inline bool is_compatible_triangulation(const Compatible_triangulation& t) {
  using namespace internal;
  const std::size_t count = t.source.size(), n = t.boundary_points;
  if (t.target.size() != count || n < 3 || n > count || t.triangles.empty()) return false;
  std::unordered_map<std::uint64_t, char> directed;
  directed.reserve(3 * t.triangles.size());
  std::vector<char> used(count, 0);
  for (const auto& triangle : t.triangles) {
    for (const std::size_t v : triangle)
      if (v >= count) return false;
    if (triangle[0] == triangle[1] || triangle[1] == triangle[2] || triangle[0] == triangle[2]) return false;
    const Ct_triangle local{triangle[0], triangle[1], triangle[2]};
    if (!ct_positive(t.source, local) || !ct_positive(t.target, local)) return false;
    for (std::size_t e = 0; e < 3; ++e) {
      used[triangle[e]] = 1;
      if (!directed.emplace(ct_edge_key(triangle[e], triangle[(e + 1) % 3], count), 1).second) return false;
    }
  }
  if (std::find(used.begin(), used.end(), 0) != used.end()) return false;
  std::size_t edges = 0;
  for (const auto& [key, unused] : directed) {
    (void)unused;
    const std::size_t u = static_cast<std::size_t>(key / count), v = static_cast<std::size_t>(key % count);
    const bool ring_forward = u < n && v < n && (u + 1) % n == v;
    const bool ring_backward = u < n && v < n && (v + 1) % n == u;
    const bool twin = directed.count(ct_edge_key(v, u, count)) != 0;
    if (ring_backward) return false;  // the outside of a ring edge
    if (ring_forward) {
      if (twin) return false;
      ++edges;
    } else {
      if (!twin) return false;  // an interior edge with one side only
      if (u < v) ++edges;
    }
  }
  std::size_t ring_edges = 0;
  for (std::size_t k = 0; k < n; ++k) ring_edges += directed.count(ct_edge_key(k, (k + 1) % n, count));
  if (ring_edges != n) return false;
  const long long euler = static_cast<long long>(count) - static_cast<long long>(edges) +
                          static_cast<long long>(t.triangles.size());
  return euler == 1;
}

namespace internal {

/// What each step of `compatible_triangulation` did (for tests and
/// measurements; not part of the stable API).
struct Compatible_triangulation_log {
  std::size_t cdt_pieces = 0, cdt_triangles = 0;        ///< solved by one polygon's (restricted) CDT
  std::size_t common_diagonal_splits = 0, split_pieces = 0;
  std::size_t triangle_pieces = 0;                       ///< pieces that were one triangle
  std::size_t ear_runs = 0, ear_triangles = 0, ear_complete = 0;
  std::size_t diagonal_splits = 0;                       ///< step 4, a diagonal of both found by search
  std::size_t path_splits = 0, path_steiner = 0;         ///< step 5, corresponding interior paths
  std::size_t star_pieces = 0, star_triangles = 0;
  std::size_t overlay_pieces = 0, overlay_vertices = 0, overlay_largest = 0, overlay_steiner = 0,
              overlay_triangles = 0;
  std::size_t flips = 0, smoothing_moves = 0, repaired_points = 0, refinement_points = 0;
};

/// Optional refinement after the improvement (not used by the public
/// function, whose results keep their few Steiner points): interior edges of
/// triangles with a smallest angle below `below_degrees` (worst of the two
/// embeddings) are split at their midpoints (ct_split_bad_edges), adding at
/// most `budget_fraction` n + 16 Steiner points, with smoothing and flips
/// after each round. Off when `below_degrees` is 0.
struct Ct_refinement {
  double below_degrees = 0;
  double budget_fraction = 0.25;
};

/// Pieces up to this size without a common ear get the O(k^3) diagonal search.
constexpr std::size_t ct_diagonal_search_limit = 200;

inline void ct_check_ring(const std::vector<Ct_point>& ring, const char* name) {
  const std::string which(name);
  for (std::size_t k = 0; k < ring.size(); ++k) {
    if (!std::isfinite(ring[k][0]) || !std::isfinite(ring[k][1]))
      throw Invalid_argument_error("compatible triangulation: " + which + " point " + std::to_string(k) +
                                   " has a non-finite coordinate");
    const Ct_point& next = ring[(k + 1) % ring.size()];
    if (ring[k] == next)
      throw Invalid_argument_error("compatible triangulation: " + which + " points " + std::to_string(k) + " and " +
                                   std::to_string((k + 1) % ring.size()) +
                                   " are equal; give each point once (no closing point)");
  }
  CGAL::Polygon_2<Ct_kernel> polygon;
  for (const auto& p : ring) polygon.push_back(ct_cgal_point(p));
  const Outline_check check = check_outline(polygon);
  if (!check.is_valid()) throw Invalid_argument_error("compatible triangulation: " + which + " ring: " + check.reason);
  if (polygon.orientation() != CGAL::COUNTERCLOCKWISE)
    throw Invalid_argument_error("compatible triangulation: the " + which + " ring is clockwise; give it counter-clockwise");
}

/// A polygon pair still to triangulate: global indices in ring order and,
/// when known, its two CDTs (cycle-local).
struct Ct_task {
  std::vector<std::size_t> cycle;
  std::vector<Ct_triangle> source, target;
  bool have_triangulations = false;
  bool ears_tried = false;
};

inline Compatible_triangulation compatible_triangulation(const std::vector<Ct_point>& source,
                                                         const std::vector<Ct_point>& target,
                                                         const Compatible_triangulation_options& options,
                                                         Compatible_triangulation_log* log,
                                                         const Ct_refinement& refinement = {}) {
  if (source.size() != target.size())
    throw Invalid_argument_error("compatible triangulation: the source has " + std::to_string(source.size()) +
                                 " points and the target " + std::to_string(target.size()) +
                                 "; corresponding rings need the same count");
  if (source.size() < 3)
    throw Invalid_argument_error("compatible triangulation: the rings have " + std::to_string(source.size()) +
                                 " points; at least 3 are needed");
  ct_check_ring(source, "source");
  ct_check_ring(target, "target");
  Compatible_triangulation_log local_log;
  Compatible_triangulation_log& stat = log ? *log : local_log;

  const std::size_t n = source.size();
  Compatible_triangulation result;
  result.source = source, result.target = target, result.boundary_points = n;
  std::vector<Ct_point>& s = result.source;
  std::vector<Ct_point>& t = result.target;
  std::vector<Ct_triangle> triangles;
  const auto emit = [&](const Ct_task& task, const std::vector<Ct_triangle>& local) {
    for (const auto& tri : local) triangles.push_back({task.cycle[tri[0]], task.cycle[tri[1]], task.cycle[tri[2]]});
  };
  const auto budget_check = [&](std::uint64_t more) {
    const std::uint64_t needed = static_cast<std::uint64_t>(s.size() - n) + more;
    if (needed > options.max_steiner_points)
      throw Invalid_argument_error("compatible triangulation: needs at least " + std::to_string(needed) +
                                   " Steiner points, more than max_steiner_points = " +
                                   std::to_string(options.max_steiner_points));
  };

  Ct_task whole;
  whole.cycle.resize(n);
  for (std::size_t i = 0; i < n; ++i) whole.cycle[i] = i;
  std::vector<Ct_task> stack;
  stack.push_back(std::move(whole));
  while (!stack.empty()) {
    Ct_task task = std::move(stack.back());
    stack.pop_back();
    const std::size_t k = task.cycle.size();
    if (k == 3) {
      triangles.push_back({task.cycle[0], task.cycle[1], task.cycle[2]});
      ++stat.triangle_pieces;
      continue;
    }
    if (!task.have_triangulations) {
      task.source = ct_polygon_cdt(s, task.cycle);
      task.target = ct_polygon_cdt(t, task.cycle);
      task.have_triangulations = true;
    }
    // 1. One polygon's CDT, positive in the other, and not a needle there
    // (thinner than ct_min_ear_angle where it was not in its own polygon).
    const auto works = [&](const std::vector<Ct_triangle>& local, const std::vector<Ct_point>& own,
                           const std::vector<Ct_point>& other) {
      for (const auto& tri : local) {
        const Ct_point &a = other[task.cycle[tri[0]]], &b = other[task.cycle[tri[1]]], &c = other[task.cycle[tri[2]]];
        if (!ct_left_turn(a, b, c)) return false;
        const double angle = ct_smallest_angle(a, b, c);
        if (angle < ct_min_ear_angle &&
            angle < ct_smallest_angle(own[task.cycle[tri[0]]], own[task.cycle[tri[1]]], own[task.cycle[tri[2]]]))
          return false;
      }
      return true;
    };
    const bool source_works = works(task.source, s, t);
    const bool target_works = works(task.target, t, s);
    if (source_works || target_works) {
      const auto worst = [&](const std::vector<Ct_triangle>& local) {
        double q = 10;
        for (const auto& tri : local)
          q = std::min(q, ct_smallest_angle(s, t, {task.cycle[tri[0]], task.cycle[tri[1]], task.cycle[tri[2]]}));
        return q;
      };
      const bool take_source = source_works && (!target_works || worst(task.source) >= worst(task.target));
      emit(task, take_source ? task.source : task.target);
      ++stat.cdt_pieces, stat.cdt_triangles += k - 2;
      continue;
    }
    // 2. Cut along the diagonals both CDTs share.
    std::vector<Ct_edge> common = ct_common_diagonals(k, task.source, task.target);
    {
      // Not along an almost straight chain: that would cut off a needle.
      std::vector<Ct_point> ps, pt;
      for (const std::size_t v : task.cycle) ps.push_back(s[v]), pt.push_back(t[v]);
      common.erase(std::remove_if(common.begin(), common.end(),
                                  [&](const Ct_edge& e) {
                                    return std::min(ct_diagonal_clearance(ps, e.first, e.second),
                                                    ct_diagonal_clearance(pt, e.first, e.second)) <
                                           ct_min_diagonal_clearance;
                                  }),
                   common.end());
    }
    if (!common.empty()) {
      std::vector<Ct_piece> pieces = ct_split_along(k, task.source, task.target, common);
      ++stat.common_diagonal_splits, stat.split_pieces += pieces.size();
      for (auto& piece : pieces) {
        Ct_task sub;
        for (const std::size_t v : piece.vertices) sub.cycle.push_back(task.cycle[v]);
        sub.source = std::move(piece.source), sub.target = std::move(piece.target);
        sub.have_triangulations = true;
        stack.push_back(std::move(sub));
      }
      continue;
    }
    // 3. Compatible ears; what is left starts over with its own CDTs.
    if (!task.ears_tried) {
      Ct_ear_result ears = ct_clip_compatible_ears(s, t, task.cycle);
      if (!ears.triangles.empty()) {
        ++stat.ear_runs, stat.ear_triangles += ears.triangles.size();
        triangles.insert(triangles.end(), ears.triangles.begin(), ears.triangles.end());
        if (ears.remainder.empty()) {
          ++stat.ear_complete;
          continue;
        }
        Ct_task rest;
        rest.cycle = std::move(ears.remainder);
        rest.ears_tried = true;  // no common ear is left in it
        stack.push_back(std::move(rest));
        continue;
      }
    }
    // 4. A diagonal of both found by search, one Steiner point, or a path.
    const auto split_at = [&](std::size_t i, std::size_t j, const std::vector<std::size_t>& forward,
                              const std::vector<std::size_t>& backward) {
      // i < j cycle-local; forward: path points from i to j (global).
      Ct_task first, second;
      for (std::size_t v = i; v <= j; ++v) first.cycle.push_back(task.cycle[v]);
      first.cycle.insert(first.cycle.end(), backward.begin(), backward.end());
      for (std::size_t v = j; v != i; v = (v + 1) % k) second.cycle.push_back(task.cycle[v]);
      second.cycle.push_back(task.cycle[i]);
      second.cycle.insert(second.cycle.end(), forward.begin(), forward.end());
      stack.push_back(std::move(first));
      stack.push_back(std::move(second));
    };
    if (const auto diagonal = ct_find_transferable_diagonal(s, t, task.cycle, task.source, task.target)) {
      ++stat.diagonal_splits;
      split_at(diagonal->first, diagonal->second, {}, {});
      continue;
    }
    if (k <= ct_diagonal_search_limit) {
      if (const auto diagonal = ct_find_common_diagonal(s, t, task.cycle)) {
        ++stat.diagonal_splits;
        split_at(diagonal->first, diagonal->second, {}, {});
        continue;
      }
    }
    {
      std::vector<Ct_point> ps, pt;
      for (const std::size_t v : task.cycle) ps.push_back(s[v]), pt.push_back(t[v]);
      const auto in_source = ct_kernel_point(ps);
      const auto in_target = in_source ? ct_kernel_point(pt) : std::nullopt;
      if (in_source && in_target) {
        budget_check(1);
        const std::size_t centre = s.size();
        s.push_back(*in_source), t.push_back(*in_target);
        for (std::size_t i = 0; i < k; ++i) triangles.push_back({task.cycle[i], task.cycle[(i + 1) % k], centre});
        ++stat.star_pieces, stat.star_triangles += k;
        continue;
      }
    }
    const std::uint64_t crossings = ct_overlay_steiner_count(k, task.source, task.target);
    if (crossings > k) {
      if (const auto split = ct_find_path_split(s, t, task.cycle, task.source, task.target)) {
        const std::size_t m = split->source_bends.size();
        budget_check(m);
        std::vector<std::size_t> forward, backward;
        for (std::size_t b = 0; b < m; ++b) {
          forward.push_back(s.size());
          s.push_back(split->source_bends[b]), t.push_back(split->target_bends[b]);
        }
        backward.assign(forward.rbegin(), forward.rend());
        ++stat.path_splits, stat.path_steiner += m;
        split_at(split->i, split->j, forward, backward);
        continue;
      }
    }
    // 5. The overlay of both CDTs (Aronov, Seidel and Souvaine).
    budget_check(crossings);
    const std::size_t before_points = s.size(), before_triangles = triangles.size();
    ct_overlay_triangulation(s, t, task.cycle, task.source, task.target, triangles);
    ++stat.overlay_pieces, stat.overlay_vertices += k, stat.overlay_largest = std::max(stat.overlay_largest, k);
    stat.overlay_steiner += s.size() - before_points, stat.overlay_triangles += triangles.size() - before_triangles;
  }

  // Slivers the rounding of the overlay's crossings turned over.
  if (ct_repair_embedding(s, n, triangles, &stat.repaired_points) != 0 ||
      ct_repair_embedding(t, n, triangles, &stat.repaired_points) != 0)
    throw Compatible_triangulation_error(
        "compatible triangulation: rounding a Steiner point to double turned a triangle over and moving the point "
        "did not repair it");

  // 6. Flips, smoothing, flips.
  if (options.improve) {
    const std::size_t max_flips = 20 * triangles.size() + 1000;
    stat.flips += ct_flip_edges(s, t, triangles, max_flips);
    const double refine_below = refinement.below_degrees * M_PI / 180.0;
    const std::size_t refine_budget =
        refine_below > 0 ? std::min<std::size_t>(options.max_steiner_points - std::min(options.max_steiner_points, s.size() - n),
                                                 static_cast<std::size_t>(refinement.budget_fraction * static_cast<double>(n)) + 16)
                         : 0;
    std::size_t refined = 0;
    for (int pass = 0; pass < 6; ++pass) {
      const std::size_t added = ct_split_bad_edges(s, t, triangles, refine_below, refine_budget - refined);
      refined += added, stat.refinement_points += added;
      if (s.size() == n) break;  // nothing to smooth, no flip left to find
      stat.smoothing_moves += ct_smooth_steiner_points(s, n, triangles, 4);
      stat.smoothing_moves += ct_smooth_steiner_points(t, n, triangles, 4);
      stat.flips += ct_flip_edges(s, t, triangles, max_flips);
      if (added == 0 && pass > 0) break;
    }
  }
  result.triangles.reserve(triangles.size());
  for (const auto& tri : triangles) result.triangles.push_back({tri[0], tri[1], tri[2]});
  if (!is_compatible_triangulation(result))
    ct_internal_error("the result failed the final exact check");
  return result;
}

}  // namespace internal

/// Compatible triangulations of the corresponding rings `source` and `target`
/// (see the top of this header for the algorithm and the errors).
inline Compatible_triangulation compatible_triangulation(const std::vector<std::array<double, 2>>& source,
                                                         const std::vector<std::array<double, 2>>& target,
                                                         const Compatible_triangulation_options& options = {}) {
  return internal::compatible_triangulation(source, target, options, nullptr,
                                            {options.refine_below_degrees, options.refine_budget_fraction});
}

}  // namespace fuzzymorph

#endif  // FUZZYMORPH_TRIANGULATION_COMPATIBLE_TRIANGULATION_H
