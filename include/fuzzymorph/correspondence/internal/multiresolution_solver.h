// An approximate all-starts solver for the largest outlines: solve a coarse
// copy exactly, then refine level by level inside a band around the
// projected path.
//
// Each level drops every other vertex of both outlines (and recomputes the
// vertex triangles of what remains), down to at most `base` vertices on the
// larger side, where the exact divide and conquer runs over all starts. The
// costs of different starts differ by a few percent only and have several
// basins, and the coarse optimum is often in another basin than the fine
// one; so the coarsest level hands up several candidates, the best start of
// each of `candidates` equal ranges of start columns. Going back up, each
// coarse path is projected (fine column = twice the coarse one, odd rows
// halfway), repaired into a legal complete path, and the fine optimum is
// searched among the starts within a few columns (7) of the projected start
// and the paths within `radius` columns of the projected path. At the finest
// level every candidate then walks: the band moves to the path found and is
// searched again while that helps. Only the coarsest level's weights are
// cached; finer levels compute the weights of their bands once per search.
// A search costs about (2 radius + 1) M weights and 16 (2 radius + 1) M cell
// updates (the 15 starts go in one pass of 16 lanes), so the whole is
// near-linear in M for a fixed radius. Once the radius spans the outline
// every start and path is searched, and the result is exact. The result is a legal complete path, never better than the exact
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
#include <cmath>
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

/// The weights of a band [lower[i], upper[i]] (absolute columns), read once
/// from the matrix per search; a row-cost source for the band solvers. Its
/// storage is kept from one search to the next; `lower` must outlive it.
class Band_weights {
public:
  explicit Band_weights(const Similarity_matrix& matrix) : matrix_(matrix) {}
  void assign(const Column_path& lower, const Column_path& upper) {
    lower_ = &lower;
    offset_.resize(lower.size() + 1);
    offset_[0] = 0;
    for (std::size_t i = 0; i < lower.size(); ++i) offset_[i + 1] = offset_[i] + (upper[i] - lower[i] + 1);
    values_.resize(offset_.back());
    // Row M repeats row 0 and is never read (its weights are 0).
    for (std::size_t i = 0; i + 1 < lower.size(); ++i) matrix_.fill(i, lower[i], upper[i], values_.data() + offset_[i]);
  }
  void fill(std::size_t i, std::size_t from, std::size_t to, double* out) const {
    const double* row = values_.data() + offset_[i] + (from - (*lower_)[i]);
    std::copy(row, row + (to - from + 1), out);
  }
  double at(std::size_t i, std::size_t j) const { return matrix_.at(i, j); }

private:
  const Similarity_matrix& matrix_;
  const Column_path* lower_ = nullptr;
  std::vector<std::size_t> offset_;
  std::vector<double> values_;
};

/// The search of one level: the best start within `start_radius` columns of
/// estimate[0] and its best path within `radius` columns of `estimate`
/// (absolute columns, estimate[0] >= radius, a legal path). The band's
/// weights are read once; the starts go a batch of lanes per pass (each
/// lane's optimum inside the band is what one band per start would find);
/// then the path of the best one. Buffers are kept across searches.
class Band_search {
public:
  explicit Band_search(const Similarity_matrix& matrix)
      : m_(matrix.rows()), n_(matrix.columns()), weights_(matrix), lanes_(m_, n_, weights_), band_(m_, n_, weights_),
        lower_(m_ + 1), upper_(m_ + 1) {}

  std::size_t rows() const noexcept { return m_; }
  std::size_t columns() const noexcept { return n_; }

  Cyclic_path run(const Column_path& estimate, std::size_t radius, std::size_t start_radius) {
    const std::size_t start0 = estimate[0];
    for (std::size_t i = 0; i <= m_; ++i) {
      lower_[i] = static_cast<std::uint32_t>(estimate[i] - radius);
      upper_[i] = static_cast<std::uint32_t>(estimate[i] + radius);
    }
    weights_.assign(lower_, upper_);
    constexpr std::size_t lane_count = Lane_band_solver<Band_weights>::lanes;
    double cost[lane_count];
    double best_cost = std::numeric_limits<double>::infinity();
    std::size_t best_start = start0;
    for (std::size_t first = start0 - start_radius; first <= start0 + start_radius; first += lane_count) {
      const std::size_t count = std::min(lane_count, start0 + start_radius + 1 - first);
      lanes_.solve(first, count, lower_, upper_, cost);
      for (std::size_t l = 0; l < count; ++l)
        if (cost[l] < best_cost) {
          best_cost = cost[l];
          best_start = first + l;
        }
    }
    const double c = band_.solve(best_start, &lower_, &upper_, path_);
    return to_cyclic_path(best_start % n_, c, path_, n_);
  }

private:
  std::size_t m_, n_;
  Band_weights weights_;
  Lane_band_solver<Band_weights> lanes_;
  Band_solver<Band_weights> band_;
  Column_path lower_, upper_, path_;
};

/// Starts searched around a projected or walked path: a few (one batch of
/// lanes), since the projection of a coarse start lands within a couple of
/// columns of the fine one and walks correct the rest; all of them once the
/// radius spans the whole outline, where the search is then exact.
inline std::size_t start_radius_for(std::size_t radius, std::size_t n) {
  constexpr std::size_t few = 7;
  return radius >= n ? radius : std::min(radius, few);
}

/// Refines the coarse path `rough` into a path of the finer level (see the
/// file comment).
inline Cyclic_path refine(const Cyclic_path& rough, std::size_t mc, std::size_t nc, Band_search& search,
                          std::size_t radius) {
  const std::size_t m = search.rows(), n = search.columns();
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
  return search.run(estimate, radius, start_radius_for(radius, n));
}

/// Candidates for refinement at the coarsest level: the best start of each
/// of `windows` equal ranges of start columns, best first. The costs of
/// different starts differ by a few percent only, and the coarse optimum
/// often lies in another basin than the fine one; spread candidates find it.
inline std::vector<Cyclic_path> coarsest_candidates(const Similarity_matrix& matrix, std::size_t windows) {
  const std::size_t m = matrix.rows(), n = matrix.columns();
  windows = std::max<std::size_t>(1, std::min(windows, n));
  std::vector<Cyclic_path> best(windows);
  all_starts_divide_and_conquer_rows(m, n, matrix, [&](std::size_t s, double c, auto& path) {
    Cyclic_path& slot = best[s * windows / n];
    if (c < slot.cost) slot = to_cyclic_path(s, c, path.columns(), n);
  });
  std::sort(best.begin(), best.end(), [](const Cyclic_path& a, const Cyclic_path& b) { return a.cost < b.cost; });
  return best;
}

/// The candidates' paths for `rows` (more points) against `columns`,
/// `matrix` holding this level's weights. Each finer level refines every
/// candidate of the coarser one: keeping only the better ones on the way up
/// lost the right basin on the shared large pairs.
inline std::vector<Cyclic_path> multiresolution_paths(const Plain_points& rows, const Plain_points& columns,
                                                      const Similarity_matrix& matrix, const Similarity_weights& w,
                                                      std::size_t base, std::size_t radius, std::size_t windows) {
  const std::size_t m = rows.size(), n = columns.size();
  if (m <= base || n < 6) return coarsest_candidates(matrix, windows);
  const Plain_points coarse_rows = every_other(rows), coarse_columns = every_other(columns);
  // Only the coarsest level is searched whole; the others are read in
  // narrow bands, so their weights are computed when read, not cached.
  const bool coarsest = coarse_rows.size() <= base || coarse_columns.size() < 6;
  const Similarity_matrix coarse(vertex_triangles(coarse_rows), vertex_triangles(coarse_columns), w,
                                 coarsest ? Similarity_matrix::dense_limit : 0);
  std::vector<Cyclic_path> result;
  Band_search search(matrix);
  for (const Cyclic_path& rough : multiresolution_paths(coarse_rows, coarse_columns, coarse, w, base, radius, windows))
    result.push_back(refine(rough, coarse_rows.size(), coarse_columns.size(), search, radius));
  return result;
}

/// Moves the band to the path found and searches again, while that helps:
/// a path can leave its first band by up to `radius` columns per step.
inline Cyclic_path walk(Cyclic_path best, Band_search& search, std::size_t radius, int max_steps) {
  const std::size_t m = search.rows(), n = search.columns(), shift = n + radius;
  for (int k = 0; k < max_steps; ++k) {
    Column_path estimate(m + 1);
    estimate[0] = static_cast<std::uint32_t>(best.start + shift);
    for (std::size_t i = 1; i < m; ++i) {
      std::size_t c = best.column[i] + shift;
      while (c < estimate[i - 1]) c += n;
      estimate[i] = static_cast<std::uint32_t>(c);
    }
    estimate[m] = static_cast<std::uint32_t>(best.start + n + shift);
    Cyclic_path next = search.run(estimate, radius, start_radius_for(radius, n));
    if (!(next.cost < best.cost)) break;
    // Stop once a step gains less than a millionth: on smooth outlines the
    // band can creep on for many steps, each worth nothing.
    const bool small_gain = std::isfinite(best.cost) && best.cost - next.cost < 1e-6 * best.cost;
    best = std::move(next);
    if (small_gain) break;
  }
  return best;
}

/// The best of them, each walked at the finest level first.
inline Cyclic_path multiresolution_path(const Plain_points& rows, const Plain_points& columns,
                                        const Similarity_matrix& matrix, const Similarity_weights& w,
                                        std::size_t base, std::size_t radius, std::size_t candidates) {
  // Walks end when a step gains (almost) nothing; on the shared large pairs
  // that takes 1 to 5 steps.
  constexpr int max_walk_steps = 16;
  Cyclic_path overall;
  Band_search search(matrix);
  for (const Cyclic_path& candidate : multiresolution_paths(rows, columns, matrix, w, base, radius, candidates)) {
    const Cyclic_path best = walk(candidate, search, radius, max_walk_steps);
    if (best.cost < overall.cost) overall = best;
  }
  return overall;
}

}  // namespace internal
}  // namespace fuzzymorph

#endif  // FUZZYMORPH_CORRESPONDENCE_INTERNAL_MULTIRESOLUTION_SOLVER_H
