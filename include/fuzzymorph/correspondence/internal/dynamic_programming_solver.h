// Shortest legal complete path by dynamic programming over the band of
// reachable cells.
//
// For start column s, a complete path has exactly N north-east and M - N east
// steps, so in row i its column offset c = j - s lies in
// [max(0, i - (M - N)), min(i, N)]: a parallelogram M - N + 1 cells wide. The
// recurrence D[i][c] = min(D[i-1][c], D[i-1][c-1]) + cost(i, s + c) adds the
// node weights in the same order as Dijkstra does along a path, so both
// solvers return bit-identical optimal costs. Ties go to the north-east
// predecessor: the returned path is the lowest optimal path.
#ifndef FUZZYMORPH_CORRESPONDENCE_INTERNAL_DYNAMIC_PROGRAMMING_SOLVER_H
#define FUZZYMORPH_CORRESPONDENCE_INTERNAL_DYNAMIC_PROGRAMMING_SOLVER_H

#include <fuzzymorph/correspondence/internal/cyclic_path.h>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

namespace fuzzymorph {
namespace internal {

/// Optimal path from column `start` (cost(i, j): node weight, i < m, j < n).
/// With `keep_path` false only the cost is computed, in O(M - N + 1) memory.
template <class Cost>
Cyclic_path shortest_cyclic_path_dp(std::size_t m, std::size_t n, std::size_t start,
                                    const Cost& cost, bool keep_path = true) {
  constexpr double infinity = std::numeric_limits<double>::infinity();
  const std::size_t slack = m - n;  // number of east steps
  const auto lowest = [&](std::size_t i) { return i > slack ? i - slack : std::size_t{0}; };
  const auto highest = [&](std::size_t i) { return std::min(i, n); };
  const std::size_t width = slack + 1;

  std::vector<double> previous(n + 1, infinity), current(n + 1, infinity);
  std::vector<std::uint8_t> came_north_east;  // [row][c - lowest(row)]
  if (keep_path) came_north_east.assign(m * width, 0);
  previous[0] = 0.0;  // the start node's weight is added last, as Dijkstra does
  for (std::size_t i = 1; i <= m; ++i) {
    const std::size_t lo = lowest(i), hi = highest(i);
    const std::size_t previous_lo = lowest(i - 1), previous_hi = highest(i - 1);
    for (std::size_t c = lo; c <= hi; ++c) {
      const double east = c >= previous_lo && c <= previous_hi ? previous[c] : infinity;
      const double north_east = c >= 1 && c - 1 >= previous_lo && c - 1 <= previous_hi
                                    ? previous[c - 1] : infinity;
      const bool take_north_east = north_east <= east;
      std::size_t column = start + c;
      if (column >= n) column -= n;
      const double node = i == m ? 0.0 : cost(i, column);
      current[c] = (take_north_east ? north_east : east) + node;
      if (keep_path) came_north_east[(i - 1) * width + (c - lo)] = take_north_east;
    }
    for (std::size_t c = previous_lo; c <= previous_hi; ++c) previous[c] = infinity;
    for (std::size_t c = lo; c <= hi; ++c) previous[c] = current[c];
  }

  Cyclic_path path;
  path.start = start;
  path.cost = previous[n] + cost(0, start);
  if (!keep_path) return path;
  path.column.assign(m, 0);
  std::size_t c = n;
  for (std::size_t i = m; i >= 1; --i) {
    const bool north_east = came_north_east[(i - 1) * width + (c - lowest(i))] != 0;
    if (north_east) --c;
    std::size_t column = start + c;
    if (column >= n) column -= n;
    path.column[i - 1] = column;
  }
  return path;
}

}  // namespace internal
}  // namespace fuzzymorph

#endif  // FUZZYMORPH_CORRESPONDENCE_INTERNAL_DYNAMIC_PROGRAMMING_SOLVER_H
