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
//   solve(lo, hi): mid about (lo + hi) / 2, P(mid) inside [P(lo), P(hi)],
//   then solve(lo, mid) and solve(mid, hi);
//   below 17 starts between lo and hi: all of them in one lane pass.
//
// The middle is rounded to a multiple of 17 from lo, so that the leaves
// come out with 16 starts each, every lane used.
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

#include <fuzzymorph/correspondence/internal/band_row_kernels.h>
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
  Band_solver(std::size_t m, std::size_t n, const Row_costs& costs)
      : m_(m), n_(n), costs_(costs), row_(band_row_kernel()) {}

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
      row_(north_east, east, weights_.data(), out, row_bits, width);
      current_[0] = infinity;
      std::swap(previous_, current_);
    }
    const double total = previous_[1] + costs_.at(0, wrapped_column(start, n_));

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
  Band_row_kernel row_;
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
    for_each_wrapped_run(from, to, n, [&](std::size_t c, std::size_t run, std::size_t at) {
      for (std::size_t k = 0; k < run; ++k) out[at + k] = cost(i, c + k);
    });
  }
  double at(std::size_t i, std::size_t j) const { return cost(i, j); }
};

/// The costs of up to `lanes` consecutive starts at once, inside the band
/// [lower, upper] (inclusive) that holds their lowest optimal paths.
///
/// Deep in the divide and conquer the bands are a few cells wide, and one
/// band per start pays its per-row overhead (bounds, weights, branches) for
/// a handful of cells. Here every cell of the band carries one value per
/// start, and the row's work is shared. A start's own parallelogram needs no
/// test: its value is finite only on cells reachable from it, and cells that
/// cannot reach its end column never feed one that can. No back-pointers:
/// the path of a start found here is recovered by `Band_solver` inside the
/// same band.
template <class Row_costs>
class Lane_band_solver {
public:
  static constexpr std::size_t lanes = 16;

  Lane_band_solver(std::size_t m, std::size_t n, const Row_costs& costs)
      : m_(m), n_(n), costs_(costs), row_(lane_row_kernel<lanes>()) {}

  /// cost[l] for start first + l, l < count <= lanes.
  void solve(std::size_t first, std::size_t count, const Column_path& lower, const Column_path& upper,
             double* cost) {
    constexpr double infinity = std::numeric_limits<double>::infinity();
    const std::size_t slack = m_ - n_, last = first + count - 1;
    std::size_t widest = 1;
    lo_.resize(m_ + 1);
    hi_.resize(m_ + 1);
    for (std::size_t i = 0; i <= m_; ++i) {
      // The band, narrowed to the union of the starts' parallelograms.
      lo_[i] = std::max<std::size_t>(lower[i], first + (i > slack ? i - slack : 0));
      hi_[i] = std::min<std::size_t>(upper[i], last + std::min(i, n_));
      widest = std::max(widest, hi_[i] - lo_[i] + 1);
    }
    // Cell t of a row is at [(t + 1) lanes, (t + 2) lanes): one padding cell
    // of +infinity on each side.
    previous_.assign((widest + 2) * lanes, infinity);
    current_.assign((widest + 2) * lanes, infinity);
    weights_.resize(widest);
    for (std::size_t l = 0; l < count; ++l) previous_[(first + l - lo_[0] + 1) * lanes + l] = 0.0;
    for (std::size_t i = 1; i <= m_; ++i) {
      const std::size_t lo = lo_[i], width = hi_[i] - lo + 1, plo = lo_[i - 1];
      std::fill_n(previous_.data() + (hi_[i - 1] - plo + 2) * lanes, lanes, infinity);
      if (i < m_) {
        costs_.fill(i, lo, hi_[i], weights_.data());
      } else {
        std::fill_n(weights_.data(), width, 0.0);
      }
      const double* east = previous_.data() + (lo - plo + 1) * lanes;
      double* out = current_.data() + lanes;
      row_(east, weights_.data(), out, width);
      std::swap(previous_, current_);
    }
    for (std::size_t l = 0; l < count; ++l) {
      const std::size_t s = first + l;
      cost[l] = previous_[(s + n_ - lo_[m_] + 1) * lanes + l] + costs_.at(0, wrapped_column(s, n_));
    }
  }

private:
  std::size_t m_, n_;
  const Row_costs& costs_;
  Lane_row_kernel<lanes> row_;
  std::vector<std::size_t> lo_, hi_;
  std::vector<double> previous_, current_, weights_;
};

/// The lowest optimal path of one start as the divide and conquer found it:
/// stored, or solved again inside the band that bounds it when first asked.
template <class Row_costs>
class Start_path {
public:
  const Column_path& columns() {
    if (!ready_) {
      band_->solve(start_, lower_, upper_, *path_);
      ready_ = true;
    }
    return *path_;
  }

private:
  template <class R, class V>
  friend void all_starts_divide_and_conquer_rows(std::size_t, std::size_t, const R&, V&&);
  Start_path(Band_solver<Row_costs>* band, std::size_t start, const Column_path* lower, const Column_path* upper,
             Column_path* path, bool ready)
      : band_(band), start_(start), lower_(lower), upper_(upper), path_(path), ready_(ready) {}
  Band_solver<Row_costs>* band_;
  std::size_t start_;
  const Column_path *lower_, *upper_;
  Column_path* path_;
  bool ready_;
};

/// The cost of the best path of every start column, handed to
/// `visit(start, cost, Start_path&)` as they are found; `columns()` of the
/// third argument gives that start's lowest optimal path (M + 1 absolute
/// columns), valid during the call.
template <class Row_costs, class Visit>
void all_starts_divide_and_conquer_rows(std::size_t m, std::size_t n, const Row_costs& costs, Visit&& visit) {
  Band_solver<Row_costs> band(m, n, costs);
  Lane_band_solver<Row_costs> lanes(m, n, costs);
  constexpr std::size_t lane_count = Lane_band_solver<Row_costs>::lanes;
  Column_path first;
  {
    const double c = band.solve(0, nullptr, nullptr, first);
    Start_path<Row_costs> path(&band, 0, nullptr, nullptr, &first, true);
    visit(std::size_t{0}, c, path);
  }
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
  double lane_cost[lane_count];
  while (!stack.empty()) {
    Frame frame = std::move(stack.back());
    stack.pop_back();
    if (frame.hi - frame.lo <= 1) continue;
    if (frame.hi - frame.lo - 1 <= lane_count) {
      // Every start strictly between lo and hi, in one pass.
      const std::size_t count = frame.hi - frame.lo - 1;
      lanes.solve(frame.lo + 1, count, frame.lower, frame.upper, lane_cost);
      for (std::size_t l = 0; l < count; ++l) {
        Start_path<Row_costs> path(&band, frame.lo + 1 + l, &frame.lower, &frame.upper, &middle, false);
        visit(frame.lo + 1 + l, lane_cost[l], path);
      }
      continue;
    }
    // The middle start, rounded to a multiple of lane_count + 1 from lo, so
    // that the leaves come out with every lane used.
    const std::size_t unit = lane_count + 1, units = (frame.hi - frame.lo + unit - 1) / unit;
    const std::size_t mid = frame.lo + unit * (units / 2);
    const double c = band.solve(mid, &frame.lower, &frame.upper, middle);
    {
      Start_path<Row_costs> path(&band, mid, nullptr, nullptr, &middle, true);
      visit(mid, c, path);
    }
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
