// All start columns at once, exactly, by Maes' divide and conquer (M. Maes,
// "On a cyclic string-to-string correction problem", IPL 35, 1990).
//
// Optimal paths of different starts never cross: for s < t the pointwise
// minimum and maximum of two optimal paths are optimal again (the step set is
// closed under min and max, and costs add per row). So the lowest optimal
// path of the middle start lies between the lowest optimal paths of two outer
// starts, and it can be searched for inside that band only, recursively:
//
//   P(0) by the full parallelogram;  P(N) = P(0) shifted by N columns;
//   solve(lo, hi): mid = (lo + hi) / 2, P(mid) inside [P(lo), P(hi)], then
//   solve(lo, mid) and solve(mid, hi).
//
// Each level of the recursion touches about M (N + 2^level) cells, so the
// whole costs O(M N log N) instead of the O(M N (M - N + 1)) of one
// parallelogram per start. Bands include their bounding paths' own cells,
// and every path is the lowest optimal one (ties go north-east when walking
// back), the one tie rule that makes bounds from separate runs consistent.
// Back-pointers are one bit per band cell; paths are kept one per recursion
// level, so memory is O(M log N) plus the largest band in bits.
#ifndef FUZZYMORPH_CORRESPONDENCE_INTERNAL_DIVIDE_AND_CONQUER_SOLVER_H
#define FUZZYMORPH_CORRESPONDENCE_INTERNAL_DIVIDE_AND_CONQUER_SOLVER_H

#include <fuzzymorph/correspondence/internal/cyclic_path.h>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

namespace fuzzymorph {
namespace internal {

/// Absolute (unwrapped) column of each row 0..M of a complete path.
using Column_path = std::vector<std::uint32_t>;

/// The lowest optimal path from column `start` that stays within
/// [lower[i], upper[i]] in every row (both inclusive; empty bounds: only the
/// parallelogram). Returns its cost (weight of [0, start] included) and
/// fills `path` (M + 1 absolute columns).
template <class Cost>
class Band_solver {
public:
  Band_solver(std::size_t m, std::size_t n, const Cost& cost) : m_(m), n_(n), cost_(cost) {}

  double solve(std::size_t start, const Column_path* lower, const Column_path* upper, Column_path& path) {
    constexpr double infinity = std::numeric_limits<double>::infinity();
    const std::size_t slack = m_ - n_;
    lo_.resize(m_ + 1);
    hi_.resize(m_ + 1);
    offset_.resize(m_ + 2);
    std::size_t cells = 0, widest = 0;
    for (std::size_t i = 0; i <= m_; ++i) {
      std::size_t lo = start + (i > slack ? i - slack : 0);
      std::size_t hi = start + std::min(i, n_);
      if (lower) lo = std::max<std::size_t>(lo, (*lower)[i]);
      if (upper) hi = std::min<std::size_t>(hi, (*upper)[i]);
      lo_[i] = lo;
      hi_[i] = hi;
      offset_[i] = cells;
      if (hi >= lo) {
        cells += hi - lo + 1;
        widest = std::max(widest, hi - lo + 1);
      }
    }
    offset_[m_ + 1] = cells;
    bits_.assign((cells + 63) / 64, 0);
    previous_.assign(widest + 1, infinity);
    current_.assign(widest + 1, infinity);

    previous_[0] = 0.0;  // row 0 holds `start` alone; its weight is added last
    for (std::size_t i = 1; i <= m_; ++i) {
      const std::size_t lo = lo_[i], hi = hi_[i], plo = lo_[i - 1], phi = hi_[i - 1];
      for (std::size_t j = lo; j <= hi; ++j) {
        const double east = j >= plo && j <= phi ? previous_[j - plo] : infinity;
        const double north_east = j >= plo + 1 && j - 1 <= phi ? previous_[j - 1 - plo] : infinity;
        const bool take_north_east = north_east <= east;
        std::size_t column = j;
        while (column >= n_) column -= n_;
        const double node = i == m_ ? 0.0 : cost_(i, column);
        current_[j - lo] = (take_north_east ? north_east : east) + node;
        if (take_north_east) {
          const std::size_t bit = offset_[i] + (j - lo);
          bits_[bit >> 6] |= std::uint64_t{1} << (bit & 63);
        }
      }
      std::swap(previous_, current_);
    }
    const double total = previous_[0] + cost_(0, start);

    path.resize(m_ + 1);
    std::size_t j = start + n_;
    path[m_] = static_cast<std::uint32_t>(j);
    for (std::size_t i = m_; i >= 1; --i) {
      const std::size_t bit = offset_[i] + (j - lo_[i]);
      if ((bits_[bit >> 6] >> (bit & 63)) & 1u) --j;
      path[i - 1] = static_cast<std::uint32_t>(j);
    }
    return total;
  }

private:
  std::size_t m_, n_;
  const Cost& cost_;
  std::vector<std::size_t> lo_, hi_, offset_;
  std::vector<std::uint64_t> bits_;
  std::vector<double> previous_, current_;
};

/// The cost of the best path of every start column, and the lowest optimal
/// path of each, handed to `visit(start, cost, path)` as they are found.
template <class Cost, class Visit>
void all_starts_divide_and_conquer(std::size_t m, std::size_t n, const Cost& cost, Visit&& visit) {
  Band_solver<Cost> band(m, n, cost);
  Column_path first;
  visit(std::size_t{0}, band.solve(0, nullptr, nullptr, first), first);
  if (n == 1) return;
  Column_path last = first;
  for (auto& column : last) column += static_cast<std::uint32_t>(n);
  // Explicit stack of (lo, hi) with their bounding paths: depth log N.
  struct Frame {
    std::size_t lo, hi;
    Column_path lower, upper;
  };
  std::vector<Frame> stack;
  stack.push_back({0, n, std::move(first), std::move(last)});
  Column_path middle;
  while (!stack.empty()) {
    Frame frame = std::move(stack.back());
    stack.pop_back();
    if (frame.hi - frame.lo <= 1) continue;
    const std::size_t mid = frame.lo + (frame.hi - frame.lo) / 2;
    const double c = band.solve(mid, &frame.lower, &frame.upper, middle);
    visit(mid, c, middle);
    stack.push_back({mid, frame.hi, middle, std::move(frame.upper)});
    stack.push_back({frame.lo, mid, std::move(frame.lower), middle});
  }
}

/// The path as `Cyclic_path` (columns wrapped to 0..N-1, rows 0..M-1).
inline Cyclic_path to_cyclic_path(std::size_t start, double cost, const Column_path& path, std::size_t n) {
  Cyclic_path result;
  result.start = start;
  result.cost = cost;
  result.column.resize(path.size() - 1);
  for (std::size_t i = 0; i + 1 < path.size(); ++i) result.column[i] = path[i] % n;
  return result;
}

}  // namespace internal
}  // namespace fuzzymorph

#endif  // FUZZYMORPH_CORRESPONDENCE_INTERNAL_DIVIDE_AND_CONQUER_SOLVER_H
