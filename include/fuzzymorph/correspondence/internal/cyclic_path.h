// A legal complete path through the (rotated) complement graph.
#ifndef FUZZYMORPH_CORRESPONDENCE_INTERNAL_CYCLIC_PATH_H
#define FUZZYMORPH_CORRESPONDENCE_INTERNAL_CYCLIC_PATH_H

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

}  // namespace internal
}  // namespace fuzzymorph

#endif  // FUZZYMORPH_CORRESPONDENCE_INTERNAL_CYCLIC_PATH_H
