// A legal complete path through the (rotated) complement graph.
#ifndef FUZZYMORPH_CORRESPONDENCE_INTERNAL_CYCLIC_PATH_H
#define FUZZYMORPH_CORRESPONDENCE_INTERNAL_CYCLIC_PATH_H

#include <algorithm>
#include <cstddef>
#include <limits>
#include <vector>

namespace fuzzymorph {
namespace internal {

/// Rows are the M vertices of P0, columns the N vertices of P1 (M >= N >= 1).
/// `column[i]` is the P1 vertex (0..N-1) matched with row i; the path starts
/// at column `start` in row 0 and steps east (same column) or north-east (next
/// column, cyclically), wrapping around exactly once.
struct Cyclic_path {
  std::size_t start = 0;
  std::vector<std::size_t> column;
  double cost = std::numeric_limits<double>::infinity();
};

/// Absolute column j (0, 1, ..., past N as the path wraps) as a vertex of
/// P1; bands rarely pass 2N, so no division in the common case.
inline std::size_t wrapped_column(std::size_t j, std::size_t n) {
  return j < n ? j : j < 2 * n ? j - n : j % n;
}

/// The absolute columns from..to as runs of consecutive vertices of P1:
/// visit(first vertex, run length, offset of the run from `from`), split
/// wherever the columns wrap past vertex N - 1. Callers loop plainly over a
/// run, which the compiler vectorizes.
template <class Visit>
void for_each_wrapped_run(std::size_t from, std::size_t to, std::size_t n, Visit&& visit) {
  std::size_t offset = 0;
  for (std::size_t c = wrapped_column(from, n), remaining = to - from + 1; remaining > 0; c = 0) {
    const std::size_t run = std::min(remaining, n - c);
    visit(c, run, offset);
    offset += run;
    remaining -= run;
  }
}

}  // namespace internal
}  // namespace fuzzymorph

#endif  // FUZZYMORPH_CORRESPONDENCE_INTERNAL_CYCLIC_PATH_H
