// A dense M x N table of doubles stored the way the band solvers read it.
//
// A complete path advances N columns over M rows, so column j of row i is
// stored in "skewed column" (j - iN/M) mod N: a band then stays in a few
// skewed columns from row to row. Rows are grouped in tiles of 8, one cache
// line of doubles per skewed column: a narrow band walking down the rows
// reuses each line for 8 rows, and a wide row reads consecutive lines (a
// column-major layout would touch one page per cell).
#ifndef FUZZYMORPH_CORRESPONDENCE_INTERNAL_BANDED_VALUE_TABLE_H
#define FUZZYMORPH_CORRESPONDENCE_INTERNAL_BANDED_VALUE_TABLE_H

#include <fuzzymorph/correspondence/internal/cyclic_path.h>

#include <cstddef>
#include <vector>

namespace fuzzymorph {
namespace internal {

class Banded_value_table {
public:
  Banded_value_table() = default;
  Banded_value_table(std::size_t m, std::size_t n)
      : n_(n), shift_(m), values_((m + tile_rows - 1) / tile_rows * tile_rows * n) {
    for (std::size_t i = 0; i < m; ++i) shift_[i] = (i * n / m) % n;
  }

  bool empty() const noexcept { return values_.empty(); }
  double operator()(std::size_t i, std::size_t j) const { return values_[index(i, j)]; }
  double& operator()(std::size_t i, std::size_t j) { return values_[index(i, j)]; }

  /// op(value) of row i for the columns from..to (inclusive; column j is
  /// j mod N, as in the extended graph) into out[0..].
  template <class Op>
  void fill(std::size_t i, std::size_t from, std::size_t to, double* out, Op op) const {
    // Skewed columns run on as the columns do, and wrap where they wrap:
    // the runs of the skewed columns are those of from - shift.
    const std::size_t shift = shift_[i];
    const double* tile = values_.data() + (i / tile_rows) * tile_rows * n_ + i % tile_rows;
    for_each_wrapped_run(from + n_ - shift, to + n_ - shift, n_, [&](std::size_t skewed, std::size_t run, std::size_t at) {
      const double* cell = tile + skewed * tile_rows;
      for (std::size_t k = 0; k < run; ++k, cell += tile_rows) out[at + k] = op(*cell);
    });
  }

private:
  static constexpr std::size_t tile_rows = 8;
  std::size_t skewed_column(std::size_t i, std::size_t j) const {
    const std::size_t shift = shift_[i];
    return j >= shift ? j - shift : j + n_ - shift;
  }
  std::size_t index(std::size_t i, std::size_t j) const {
    return (i / tile_rows) * tile_rows * n_ + skewed_column(i, j) * tile_rows + i % tile_rows;
  }

  std::size_t n_ = 0;
  std::vector<std::size_t> shift_;
  std::vector<double> values_;
};

}  // namespace internal
}  // namespace fuzzymorph

#endif  // FUZZYMORPH_CORRESPONDENCE_INTERNAL_BANDED_VALUE_TABLE_H
