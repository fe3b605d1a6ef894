// Pairing the boundary points of one stretch of the source (between two key
// points) with those of the partner stretch of the target, by their local
// coordinates (the paper's rule: a source point goes to the target point
// whose local coordinates are nearest).
//
// Both sequences run from the stretch's first key point to its last; the
// first points pair with each other, and so do the last. The pairs returned
// leave out the last pair (it starts the next stretch).
#ifndef FUZZYMORPH_CURVE_INTERNAL_POINT_PAIRING_H
#define FUZZYMORPH_CURVE_INTERNAL_POINT_PAIRING_H

#include <array>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <utility>
#include <vector>

namespace fuzzymorph {
namespace internal {

using Local_point = std::array<double, 2>;
using Index_pairs = std::vector<std::pair<std::size_t, std::size_t>>;

inline double squared_distance(const Local_point& a, const Local_point& b) {
  const double dx = a[0] - b[0], dy = a[1] - b[1];
  return dx * dx + dy * dy;
}

/// The paper's rule as written: every source point but the last, with its
/// nearest target point (the first with the first).
inline Index_pairs nearest_pairing(const std::vector<Local_point>& a, const std::vector<Local_point>& b) {
  Index_pairs pairs;
  for (std::size_t i = 0; i + 1 < a.size(); ++i) {
    std::size_t best = 0;
    if (i > 0) {
      double best_distance = std::numeric_limits<double>::infinity();
      for (std::size_t j = 0; j < b.size(); ++j)
        if (const double d = squared_distance(a[i], b[j]); d < best_distance) best_distance = d, best = j;
    }
    pairs.emplace_back(i, best);
  }
  return pairs;
}

/// The nearest rule kept in order: a monotone path from (0, 0) to the last
/// pair, each step advancing one or both sequences, of least total squared
/// distance. Every point of both sequences is paired, so the end frames are
/// the whole outlines. Above `max_cells` cells the path is found greedily
/// (each step the cheapest of the three), in linear time and memory.
inline Index_pairs ordered_pairing(const std::vector<Local_point>& a, const std::vector<Local_point>& b,
                                   std::size_t max_cells = std::size_t(1) << 25) {
  const std::size_t na = a.size(), nb = b.size();
  Index_pairs pairs;
  if (na == 0 || nb == 0) return pairs;
  if (na > max_cells / nb) {
    std::size_t i = 0, j = 0;
    while (i + 1 < na || j + 1 < nb) {
      pairs.emplace_back(i, j);
      const double diagonal = i + 1 < na && j + 1 < nb ? squared_distance(a[i + 1], b[j + 1])
                                                       : std::numeric_limits<double>::infinity();
      const double down = i + 1 < na ? squared_distance(a[i + 1], b[j]) : std::numeric_limits<double>::infinity();
      const double right = j + 1 < nb ? squared_distance(a[i], b[j + 1]) : std::numeric_limits<double>::infinity();
      // At the last row or column only one move is legal, also when NaN
      // costs make every comparison false.
      if (i + 1 == na) ++j;
      else if (j + 1 == nb) ++i;
      else if (diagonal <= down && diagonal <= right) ++i, ++j;
      else if (down <= right) ++i;
      else ++j;
    }
    return pairs;
  }
  // Back-pointers: 0 diagonal, 1 from (i - 1, j), 2 from (i, j - 1).
  std::vector<std::uint8_t> from(na * nb);
  std::vector<double> previous(nb), current(nb);
  for (std::size_t i = 0; i < na; ++i) {
    for (std::size_t j = 0; j < nb; ++j) {
      const double cost = squared_distance(a[i], b[j]);
      if (i == 0 && j == 0) {
        current[j] = cost;
        continue;
      }
      // On the first row and column the one legal step is taken whatever the
      // costs: a comparison with infinite or NaN costs (local coordinates far
      // beyond the frame overflow the squares) left the diagonal there, and
      // the walk back stepped off the table (found by fuzzing).
      double best = i == 0 ? current[j - 1] : j == 0 ? previous[j] : previous[j - 1];
      std::uint8_t step = i == 0 ? 2 : j == 0 ? 1 : 0;
      if (i > 0 && j > 0 && previous[j] < best) best = previous[j], step = 1;
      if (i > 0 && j > 0 && current[j - 1] < best) best = current[j - 1], step = 2;
      current[j] = best + cost;
      from[i * nb + j] = step;
    }
    std::swap(previous, current);
  }
  std::size_t i = na - 1, j = nb - 1;
  while (i > 0 || j > 0) {
    const std::uint8_t step = from[i * nb + j];
    if (step == 0) --i, --j;
    else if (step == 1) --i;
    else --j;
    pairs.emplace_back(i, j);
  }
  return {pairs.rbegin(), pairs.rend()};
}

}  // namespace internal
}  // namespace fuzzymorph

#endif  // FUZZYMORPH_CURVE_INTERNAL_POINT_PAIRING_H
