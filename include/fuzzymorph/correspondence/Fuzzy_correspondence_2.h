// Fuzzy_correspondence_2: the worker behind `compute_vertex_correspondence`.
//
// It normalizes both outlines once (validating them), computes their vertex
// triangles and the sim_t matrix, and then solves for the correspondence
// that maximizes sim_p, with or without a known pair, by either solver. It
// also exposes the similarity graph for inspection.
//
// Kernel requirements: those of `normalize_outline` and `vertex_triangles`.
#ifndef FUZZYMORPH_CORRESPONDENCE_FUZZY_CORRESPONDENCE_2_H
#define FUZZYMORPH_CORRESPONDENCE_FUZZY_CORRESPONDENCE_2_H

#include <fuzzymorph/correspondence/correspondence_options.h>
#include <fuzzymorph/correspondence/internal/cyclic_path.h>
#include <fuzzymorph/correspondence/internal/dijkstra_solver.h>
#include <fuzzymorph/correspondence/internal/divide_and_conquer_solver.h>
#include <fuzzymorph/correspondence/internal/dynamic_programming_solver.h>
#include <fuzzymorph/correspondence/internal/multiresolution_solver.h>
#include <fuzzymorph/correspondence/similarity_graph.h>
#include <fuzzymorph/correspondence/triangle_similarity.h>
#include <fuzzymorph/exceptions.h>
#include <fuzzymorph/polygon/normalize_outline.h>

#include <CGAL/Polygon_2.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <optional>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace fuzzymorph {

/// The result, from the caller's point of view (source first, input indices).
struct Vertex_correspondence {
  /// The cyclic sequence of corresponding pairs, one per vertex of the
  /// polygon with more vertices, in its counter-clockwise order, starting at
  /// `start`. Both indices advance by at most one vertex per pair.
  std::vector<Vertex_pair> pairs;
  /// Sum of 1 - sim_t over the pairs: the path cost in the complement graph.
  double cost = 0;
  /// sim_p = 1 - cost / pairs.size(), in [0, 1].
  double similarity = 0;
  /// The pair the path starts from: the hint, or the best start column.
  Vertex_pair start;
  /// Distinct vertices of each outline (duplicates merged).
  std::size_t source_vertices = 0;
  std::size_t target_vertices = 0;
};

namespace internal {

/// Where a search over the pairs of two normalized outlines starts: the
/// larger outline's vertex of row 0, and the smaller outline's candidate
/// vertices paired with it (all of them, or the one a known pair names, after
/// checking its input indices). `swapped`: the source is the smaller outline.
struct Search_starts {
  std::size_t row_shift = 0;
  std::vector<std::size_t> starts;
};

template <class K>
Search_starts search_starts(const std::optional<Vertex_pair>& hint, const Normalized_outline<K>& source,
                            const Normalized_outline<K>& target, bool swapped) {
  Search_starts result;
  if (!hint) {
    for (std::size_t s = 0; s < (swapped ? source : target).size(); ++s) result.starts.push_back(s);
    return result;
  }
  const auto check = [](std::size_t index, std::size_t count, const char* role) {
    if (index >= count)
      throw Invalid_argument_error("hint: " + std::string(role) + " vertex " + std::to_string(index) +
                                   " is out of range (the " + role + " has " + std::to_string(count) +
                                   " input vertices, 0.." + std::to_string(count - 1) + ")");
  };
  check(hint->source, source.normalized_index.size(), "source");
  check(hint->target, target.normalized_index.size(), "target");
  const std::size_t source_vertex = source.normalized_index[hint->source];
  const std::size_t target_vertex = target.normalized_index[hint->target];
  result.row_shift = swapped ? target_vertex : source_vertex;
  result.starts.push_back(swapped ? source_vertex : target_vertex);
  return result;
}

}  // namespace internal

template <class K>
class Fuzzy_correspondence_2 {
public:
  /// Validates and normalizes both outlines; throws `Invalid_outline_error`
  /// (with the reason) or `Invalid_argument_error` (bad weights).
  Fuzzy_correspondence_2(const CGAL::Polygon_2<K>& source, const CGAL::Polygon_2<K>& target,
                         const Similarity_weights& weights = {})
      : source_(internal::normalize_named(source, "source")), target_(internal::normalize_named(target, "target")),
        swapped_(source_.size() < target_.size()),
        matrix_(vertex_triangles(larger().polygon), vertex_triangles(smaller().polygon),
                checked(weights)),
        weights_(weights) {}

  const Normalized_outline<K>& source() const noexcept { return source_; }
  const Normalized_outline<K>& target() const noexcept { return target_; }
  /// True when the target has more vertices, so P0 (the rows) is the target.
  bool roles_swapped() const noexcept { return swapped_; }
  /// sim_t of P0 vertex i (rows, more vertices) and P1 vertex j (columns).
  const Similarity_matrix& similarity_matrix() const noexcept { return matrix_; }

  Similarity_graph similarity_graph(Similarity_graph_kind kind, bool extended) const {
    return make_similarity_graph(matrix_, kind, extended);
  }

  /// The best correspondence: through `hint` when given, otherwise over all
  /// start columns (P0 vertex 0 against every vertex of P1), ties going to
  /// the start whose P1 vertex has the smallest input index.
  Vertex_correspondence solve(const Correspondence_options& options) const {
    return solve(options.hint, options.solver, options.multiresolution_base, options.multiresolution_radius,
                 options.max_exact_pairs, options.multiresolution_candidates, options.max_dynamic_programming_cells,
                 options.max_dijkstra_nodes);
  }

  Vertex_correspondence solve(const std::optional<Vertex_pair>& hint, Correspondence_solver solver,
                              std::size_t multiresolution_base = 1500, std::size_t multiresolution_radius = 32,
                              double max_exact_pairs = 1e9, std::size_t multiresolution_candidates = 16,
                              double max_dynamic_programming_cells = 2e9, double max_dijkstra_nodes = 5e7) const {
    const std::size_t m = matrix_.rows(), n = matrix_.columns();
    // Cells an exact search touches: the band of one start with a hint, all
    // pairs without (the multi-resolution solver does not search them).
    const double work = hint ? static_cast<double>(m) * static_cast<double>(m - n + 1)
                             : static_cast<double>(m) * static_cast<double>(n);
    if ((hint || solver != Correspondence_solver::multiresolution) && work > max_exact_pairs) {
      std::ostringstream message;
      message.precision(3);
      message << "outlines of " << m << " and " << n << " vertices are too large for the exact correspondence"
              << (hint ? " through a known pair (" : " over all starts (") << work << " cells, the limit is "
              << max_exact_pairs << "); use the multi-resolution solver (--solver multires) without a known pair";
      throw Invalid_argument_error(message.str());
    }
    const internal::Search_starts search = internal::search_starts(hint, source_, target_, swapped_);
    const std::size_t row_shift = search.row_shift;
    const std::vector<std::size_t>& starts = search.starts;
    const auto cost = [&](std::size_t i, std::size_t j) {
      std::size_t row = i + row_shift;
      if (row >= m) row -= m;
      return matrix_.cost(row, j);
    };

    // The slower exact solvers over many starts: refused with the faster
    // one's name before they start, as the limit above does.
    const auto refuse_slow = [&](const char* what, double amount, double limit, const char* unit) {
      std::ostringstream message;
      message.precision(3);
      message << "the " << what << " would take " << amount << " " << unit << " over " << starts.size()
              << (starts.size() == 1 ? " start" : " starts") << " for outlines of " << m << " and " << n
              << " vertices (the limit is " << limit << "); use the divide and conquer solver (--solver dc, the "
              << "default), which finds the same optimum in O(mn log n)";
      throw Invalid_argument_error(message.str());
    };
    const double start_count = static_cast<double>(starts.size());
    if (solver == Correspondence_solver::dijkstra) {
      const double nodes = start_count * 2.0 * static_cast<double>(m + 1) * static_cast<double>(n);
      if (nodes > max_dijkstra_nodes) refuse_slow("Dijkstra reference solver", nodes, max_dijkstra_nodes, "node visits");
    } else if (solver == Correspondence_solver::dynamic_programming || hint) {  // one dynamic program a start
      const double cells = start_count * static_cast<double>(m) * static_cast<double>(std::min(m - n + 1, n + 1));
      if (cells > max_dynamic_programming_cells)
        refuse_slow("dynamic programming solver", cells, max_dynamic_programming_cells, "cells");
    }

    internal::Cyclic_path best;
    if (solver == Correspondence_solver::dijkstra) {
      check_dijkstra_size(m, n);
      internal::Dijkstra_solver dijkstra(m, n, cost);
      for (std::size_t s : starts) keep_better(best, dijkstra.shortest_path(s), m);
    } else if (solver == Correspondence_solver::multiresolution && !hint) {
      if (multiresolution_base < 16 || multiresolution_radius < 1 || multiresolution_candidates < 1)
        throw Invalid_argument_error(
            "multiresolution: the base must be at least 16 vertices, the radius and the candidates at least 1");
      const auto plain = [](const CGAL::Polygon_2<K>& polygon) {
        internal::Plain_points points;
        for (const auto& p : polygon) points.push_back(internal::Plain_points::Point_2(CGAL::to_double(p.x()), CGAL::to_double(p.y())));
        return points;
      };
      best = internal::multiresolution_path(plain(larger().polygon), plain(smaller().polygon), matrix_, weights_,
                                            multiresolution_base, multiresolution_radius, multiresolution_candidates);
    } else if (solver == Correspondence_solver::divide_and_conquer && !hint) {
      // Without a hint the rows are not shifted: the matrix gives whole rows.
      internal::all_starts_divide_and_conquer_rows(
          m, n, matrix_, [&](std::size_t s, double c, auto& path) {
            internal::Cyclic_path candidate;
            candidate.start = s;
            candidate.cost = c;
            if (is_better(best, candidate, m)) best = internal::to_cyclic_path(s, c, path.columns(), n);
          });
    } else {
      for (std::size_t s : starts)
        keep_better(best, internal::shortest_cyclic_path_dp(m, n, s, cost, false), m);
      best = internal::shortest_cyclic_path_dp(m, n, best.start, cost, true);
    }
    return to_result(best, row_shift);
  }

private:

  static const Similarity_weights& checked(const Similarity_weights& w) {
    check_similarity_weights(w);
    return w;
  }

  const Normalized_outline<K>& larger() const { return swapped_ ? target_ : source_; }
  const Normalized_outline<K>& smaller() const { return swapped_ ? source_ : target_; }


  static void check_dijkstra_size(std::size_t m, std::size_t n) {
    // The extended graph has (M + 1) 2N nodes and twice as many edges; past
    // this size the reference solver needs gigabytes.
    constexpr double max_nodes = 2e7;
    if (static_cast<double>(m + 1) * 2.0 * static_cast<double>(n) > max_nodes)
      throw Invalid_argument_error(
          "the Dijkstra reference solver is limited to graphs of 2e7 nodes (these outlines have " +
          std::to_string(m) + " and " + std::to_string(n) +
          " vertices); use the dynamic programming solver");
  }

  /// Start ties (equal costs up to rounding) go to the smallest input index
  /// of the start vertex of P1, so the choice does not depend on the order
  /// of summation nor on the solver.
  bool is_better(const internal::Cyclic_path& best, const internal::Cyclic_path& candidate,
                 std::size_t m) const {
    if (std::isinf(best.cost)) return true;
    const double tolerance = 1e-12 * static_cast<double>(m);
    const auto input_of = [&](std::size_t s) { return smaller().input_index[s]; };
    return candidate.cost < best.cost - tolerance ||
           (candidate.cost <= best.cost + tolerance && input_of(candidate.start) < input_of(best.start));
  }
  void keep_better(internal::Cyclic_path& best, internal::Cyclic_path candidate, std::size_t m) const {
    if (is_better(best, candidate, m)) best = std::move(candidate);
  }

  Vertex_correspondence to_result(const internal::Cyclic_path& path, std::size_t row_shift) const {
    const std::size_t m = matrix_.rows();
    Vertex_correspondence result;
    result.pairs.reserve(m);
    for (std::size_t i = 0; i < m; ++i) {
      std::size_t row = i + row_shift;
      if (row >= m) row -= m;
      const std::size_t big = larger().input_index[row];
      const std::size_t small = smaller().input_index[path.column[i]];
      result.pairs.push_back(swapped_ ? Vertex_pair{small, big} : Vertex_pair{big, small});
    }
    result.cost = path.cost;
    result.similarity = 1.0 - path.cost / static_cast<double>(m);
    result.start = result.pairs.front();
    result.source_vertices = source_.size();
    result.target_vertices = target_.size();
    return result;
  }

  Normalized_outline<K> source_;
  Normalized_outline<K> target_;
  bool swapped_;
  Similarity_matrix matrix_;
  Similarity_weights weights_;
};

}  // namespace fuzzymorph

#endif  // FUZZYMORPH_CORRESPONDENCE_FUZZY_CORRESPONDENCE_2_H
