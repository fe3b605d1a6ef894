// min_cost_assignment: the Hungarian method (Kuhn 1955, Munkres 1957) with
// potentials on a square cost matrix, O(n^3). Used to match the parts and
// holes of two multipolygons, where n is their count (tens, rarely hundreds).
#ifndef FUZZYMORPH_CORRESPONDENCE_INTERNAL_MIN_COST_ASSIGNMENT_H
#define FUZZYMORPH_CORRESPONDENCE_INTERNAL_MIN_COST_ASSIGNMENT_H

#include <fuzzymorph/exceptions.h>

#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

namespace fuzzymorph::internal {

/// For an n x n matrix `cost` (row-major, finite entries), the column of each
/// row in an assignment of least total cost. Ties are broken by the order of
/// the rows and columns, so equal costs give the same answer on every run.
inline std::vector<std::size_t> min_cost_assignment(const std::vector<double>& cost, std::size_t n) {
  if (cost.size() != n * n) throw Invalid_argument_error("min_cost_assignment: the matrix is not n x n");
  for (double c : cost)
    if (!std::isfinite(c)) throw Invalid_argument_error("min_cost_assignment: a cost is not finite");
  constexpr double infinity = std::numeric_limits<double>::infinity();
  // 1-based, column 0 a sentinel: u and v are the row and column potentials,
  // owner[j] the row assigned to column j, way[j] the column before j on the
  // shortest augmenting path.
  std::vector<double> u(n + 1, 0.0), v(n + 1, 0.0);
  std::vector<std::size_t> owner(n + 1, 0), way(n + 1, 0);
  for (std::size_t row = 1; row <= n; ++row) {
    owner[0] = row;
    std::size_t column = 0;
    std::vector<double> least(n + 1, infinity);
    std::vector<bool> used(n + 1, false);
    do {
      used[column] = true;
      const std::size_t i = owner[column];
      double delta = infinity;
      std::size_t next = 0;
      for (std::size_t j = 1; j <= n; ++j) {
        if (used[j]) continue;
        const double reduced = cost[(i - 1) * n + (j - 1)] - u[i] - v[j];
        if (reduced < least[j]) least[j] = reduced, way[j] = column;
        if (least[j] < delta) delta = least[j], next = j;
      }
      for (std::size_t j = 0; j <= n; ++j) {
        if (used[j]) u[owner[j]] += delta, v[j] -= delta;
        else least[j] -= delta;
      }
      column = next;
    } while (owner[column] != 0);
    do {  // augment along the path back to the sentinel
      const std::size_t previous = way[column];
      owner[column] = owner[previous];
      column = previous;
    } while (column != 0);
  }
  std::vector<std::size_t> column_of(n);
  for (std::size_t j = 1; j <= n; ++j) column_of[owner[j] - 1] = j - 1;
  return column_of;
}

}  // namespace fuzzymorph::internal

#endif  // FUZZYMORPH_CORRESPONDENCE_INTERNAL_MIN_COST_ASSIGNMENT_H
