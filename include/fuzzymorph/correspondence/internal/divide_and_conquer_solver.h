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
#include <utility>
#include <vector>

namespace fuzzymorph {
namespace internal {

/// Absolute (unwrapped) column of each row 0..M of a complete path.
using Column_path = std::vector<std::uint32_t>;

/// The lowest optimal path from column `start` that stays within
/// [lower[i], upper[i]] in every row (both inclusive; no bounds: only the
/// parallelogram). Returns its cost (weight of [0, start] included) and
/// fills `path` (M + 1 absolute columns).
///
/// `Row_costs` provides `fill(i, from, to, out)`: the node weights of row i
/// for the absolute columns from..to (inclusive; column j is vertex j mod N)
/// into out[0..].
/// Rows of a band only widen or shift by one column from row to row, so one
/// padding cell of +infinity on each side of the previous row replaces all
/// bounds tests in the inner loop.
template <class Row_costs>
class Band_solver {
public:
  Band_solver(std::size_t m, std::size_t n, const Row_costs& costs) : m_(m), n_(n), costs_(costs) {}

  double solve(std::size_t start, const Column_path* lower, const Column_path* upper, Column_path& path) {
    constexpr double infinity = std::numeric_limits<double>::infinity();
    const std::size_t slack = m_ - n_;
    lo_.resize(m_ + 1);
    hi_.resize(m_ + 1);
    offset_.resize(m_ + 2);
    std::size_t words = 0, widest = 1;
    for (std::size_t i = 0; i <= m_; ++i) {
      std::size_t lo = start + (i > slack ? i - slack : 0);
      std::size_t hi = start + std::min(i, n_);
      if (lower) lo = std::max<std::size_t>(lo, (*lower)[i]);
      if (upper) hi = std::min<std::size_t>(hi, (*upper)[i]);
      lo_[i] = lo;
      hi_[i] = hi;
      offset_[i] = words;  // each row starts on a 64-bit word
      words += (hi - lo + 1 + 63) / 64;
      widest = std::max(widest, hi - lo + 1);
    }
    bits_.resize(words);  // every word is written before it is read
    previous_.assign(widest + 2, infinity);
    current_.assign(widest + 2, infinity);
    weights_.resize(widest);

    previous_[1] = 0.0;  // row 0 holds `start` alone; its weight is added last
    for (std::size_t i = 1; i <= m_; ++i) {
      const std::size_t lo = lo_[i], hi = hi_[i], plo = lo_[i - 1], phi = hi_[i - 1];
      const std::size_t width = hi - lo + 1;
      previous_[phi - plo + 2] = infinity;  // right padding of the previous row
      if (i < m_) {
        costs_.fill(i, lo, hi, weights_.data());
      } else {
        std::fill(weights_.begin(), weights_.begin() + static_cast<std::ptrdiff_t>(width), 0.0);
      }
      const double* east = previous_.data() + 1 + (lo - plo);  // column lo + t of the previous row
      const double* north_east = east - 1;                      // column lo + t - 1
      double* out = current_.data() + 1;
      std::uint64_t* row_bits = bits_.data() + offset_[i];
      // Bits gather in a register, 64 cells at a time: a read-modify-write
      // of memory per cell would chain every cell to the previous one.
      for (std::size_t base = 0; base < width; base += 64) {
        const std::size_t end = std::min(width, base + 64);
        std::uint64_t word = 0;
        for (std::size_t t = base; t < end; ++t) {
          const bool take_north_east = north_east[t] <= east[t];
          out[t] = (take_north_east ? north_east[t] : east[t]) + weights_[t];
          word |= static_cast<std::uint64_t>(take_north_east) << (t - base);
        }
        row_bits[base >> 6] = word;
      }
      current_[0] = infinity;
      std::swap(previous_, current_);
    }
    const double total = previous_[1] + costs_.at(0, start < n_ ? start : start % n_);

    path.resize(m_ + 1);
    std::size_t j = start + n_;
    path[m_] = static_cast<std::uint32_t>(j);
    for (std::size_t i = m_; i >= 1; --i) {
      const std::size_t t = j - lo_[i];
      if ((bits_[offset_[i] + (t >> 6)] >> (t & 63)) & 1u) --j;
      path[i - 1] = static_cast<std::uint32_t>(j);
    }
    return total;
  }

private:
  std::size_t m_, n_;
  const Row_costs& costs_;
  std::vector<std::size_t> lo_, hi_, offset_;
  std::vector<std::uint64_t> bits_;
  std::vector<double> previous_, current_, weights_;
};

/// Row costs from a callable cost(i, j), j in 0..N-1.
template <class Cost>
struct Callable_row_costs {
  const Cost& cost;
  std::size_t n;
  void fill(std::size_t i, std::size_t from, std::size_t to, double* out) const {
    std::size_t c = from < n ? from : from % n;
    for (std::size_t j = from; j <= to; ++j, c = c + 1 == n ? 0 : c + 1) *out++ = cost(i, c);
  }
  double at(std::size_t i, std::size_t j) const { return cost(i, j); }
};

/// The cost of the best path of every start column, and the lowest optimal
/// path of each, handed to `visit(start, cost, path)` as they are found.
template <class Row_costs, class Visit>
void all_starts_divide_and_conquer_rows(std::size_t m, std::size_t n, const Row_costs& costs, Visit&& visit) {
  Band_solver<Row_costs> band(m, n, costs);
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

/// The same with a callable cost(i, j).
template <class Cost, class Visit>
void all_starts_divide_and_conquer(std::size_t m, std::size_t n, const Cost& cost, Visit&& visit) {
  const Callable_row_costs<Cost> rows{cost, n};
  all_starts_divide_and_conquer_rows(m, n, rows, std::forward<Visit>(visit));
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
