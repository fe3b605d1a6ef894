// An approximate all-starts solver for the largest outlines: solve a coarse
// copy exactly, then refine level by level inside a band around the
// projected path.
//
// Each level drops every other vertex of both outlines (and recomputes the
// vertex triangles of what remains), down to at most `base` vertices on the
// larger side, where the exact divide and conquer runs. Going back up, the
// coarse path is projected (fine column = twice the coarse one, odd rows
// halfway), repaired into a legal complete path, and the fine optimum is
// searched among the starts within `radius` columns of the projected start
// and the paths within `radius` columns of the projected path. The coarse
// level's best few starts (8) are all refined, so that a near tie between
// two far-apart starts at the coarse level does not decide alone. A level
// costs 8 (2 radius + 1)^2 M cells, so the whole is near-linear in M for a
// fixed radius. The result is a legal complete path, never better than the exact
// optimum; tests and benchmarks report the gap.
#ifndef FUZZYMORPH_CORRESPONDENCE_INTERNAL_MULTIRESOLUTION_SOLVER_H
#define FUZZYMORPH_CORRESPONDENCE_INTERNAL_MULTIRESOLUTION_SOLVER_H

#include <fuzzymorph/correspondence/internal/cyclic_path.h>
#include <fuzzymorph/correspondence/internal/divide_and_conquer_solver.h>
#include <fuzzymorph/correspondence/similarity_graph.h>
#include <fuzzymorph/correspondence/triangle_similarity.h>

#include <CGAL/Polygon_2.h>
#include <CGAL/Simple_cartesian.h>

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

namespace fuzzymorph {
namespace internal {

/// Outline points in double: the coarse levels only need their vertex triangles.
using Plain_points = CGAL::Polygon_2<CGAL::Simple_cartesian<double>>;

inline Plain_points every_other(const Plain_points& p) {
  Plain_points out;
  for (std::size_t k = 0; k < p.size(); k += 2) out.push_back(p[k]);
  return out;
}

/// Refines the coarse path `rough` into a path of the finer level (see the
/// file comment).
inline Cyclic_path refine(const Cyclic_path& rough, std::size_t mc, std::size_t nc, std::size_t m, std::size_t n,
                          const Similarity_matrix& matrix, std::size_t radius) {
  // Project: coarse vertex c of the columns is fine vertex 2c; unwrap the
  // coarse columns first so the projection is monotone.
  std::vector<std::size_t> unwrapped(mc + 1);
  unwrapped[0] = rough.start;
  for (std::size_t i = 1; i < mc; ++i) {
    std::size_t c = rough.column[i];
    while (c < unwrapped[i - 1]) c += nc;
    unwrapped[i] = c;
  }
  unwrapped[mc] = rough.start + nc;
  const auto fine_of = [&](std::size_t c) { return (c / nc) * n + 2 * (c % nc); };
  // Keep the projection away from 0 so that starts below it stay positive.
  const std::size_t shift = n + radius;
  const std::size_t slack = m - n;
  const std::size_t start0 = fine_of(unwrapped[0]) + shift;
  Column_path estimate(m + 1);
  estimate[0] = static_cast<std::uint32_t>(start0);
  for (std::size_t i = 1; i <= m; ++i) {
    const std::size_t a = fine_of(unwrapped[std::min(i / 2, mc)]);
    const std::size_t b = fine_of(unwrapped[std::min((i + 1) / 2, mc)]);
    const std::size_t target = (a + b) / 2 + shift;
    const std::size_t low = std::max<std::size_t>(estimate[i - 1], start0 + (i > slack ? i - slack : 0));
    const std::size_t high = std::min<std::size_t>(estimate[i - 1] + 1, start0 + std::min(i, n));
    estimate[i] = static_cast<std::uint32_t>(std::clamp(target, low, high));
  }
  Column_path lower(m + 1), upper(m + 1), path;
  for (std::size_t i = 0; i <= m; ++i) {
    lower[i] = static_cast<std::uint32_t>(estimate[i] - radius);
    upper[i] = static_cast<std::uint32_t>(estimate[i] + radius);
  }
  // Every start within the radius, a batch of lanes per pass (each lane's
  // optimum inside the band is what one band per start would find); then
  // the path of the best one.
  Lane_band_solver<Similarity_matrix> lanes(m, n, matrix);
  constexpr std::size_t lane_count = Lane_band_solver<Similarity_matrix>::lanes;
  double cost[lane_count];
  double best_cost = std::numeric_limits<double>::infinity();
  std::size_t best_start = start0;
  for (std::size_t first = start0 - radius; first <= start0 + radius; first += lane_count) {
    const std::size_t count = std::min(lane_count, start0 + radius + 1 - first);
    lanes.solve(first, count, lower, upper, cost);
    for (std::size_t l = 0; l < count; ++l)
      if (cost[l] < best_cost) {
        best_cost = cost[l];
        best_start = first + l;
      }
  }
  Band_solver<Similarity_matrix> band(m, n, matrix);
  const double c = band.solve(best_start, &lower, &upper, path);
  return to_cyclic_path(best_start % n, c, path, n);
}

/// The `keep` best paths found (distinct starts, best first) for `rows` (more
/// points) against `columns`; `matrix` holds this level's weights.
inline std::vector<Cyclic_path> multiresolution_paths(const Plain_points& rows, const Plain_points& columns,
                                                      const Similarity_matrix& matrix, const Similarity_weights& w,
                                                      std::size_t base, std::size_t radius, std::size_t keep) {
  const std::size_t m = rows.size(), n = columns.size();
  std::vector<Cyclic_path> result;
  const auto by_cost = [](const Cyclic_path& a, const Cyclic_path& b) { return a.cost < b.cost; };
  if (m <= base || n < 6) {
    all_starts_divide_and_conquer_rows(m, n, matrix, [&](std::size_t s, double c, auto& path) {
      if (result.size() < keep || c < result.back().cost) {
        result.push_back(to_cyclic_path(s, c, path.columns(), n));
        std::sort(result.begin(), result.end(), by_cost);
        if (result.size() > keep) result.pop_back();
      }
    });
    return result;
  }
  const Plain_points coarse_rows = every_other(rows), coarse_columns = every_other(columns);
  const Similarity_matrix coarse(vertex_triangles(coarse_rows), vertex_triangles(coarse_columns), w);
  for (const Cyclic_path& rough :
       multiresolution_paths(coarse_rows, coarse_columns, coarse, w, base, radius, keep))
    result.push_back(refine(rough, coarse_rows.size(), coarse_columns.size(), m, n, matrix, radius));
  std::sort(result.begin(), result.end(), by_cost);
  return result;
}

/// The best of them.
inline Cyclic_path multiresolution_path(const Plain_points& rows, const Plain_points& columns,
                                        const Similarity_matrix& matrix, const Similarity_weights& w,
                                        std::size_t base, std::size_t radius, std::size_t keep = 1) {
  return multiresolution_paths(rows, columns, matrix, w, base, radius, keep).front();
}

}  // namespace internal
}  // namespace fuzzymorph

#endif  // FUZZYMORPH_CORRESPONDENCE_INTERNAL_MULTIRESOLUTION_SOLVER_H
