// edge_grid: a uniform grid of square cells for the edges of a ring, shared by
// the simplicity test (is_simple_ring) and the ring pull (pull_ring_towards).
//
// Cells are as wide as the mean edge extent (an edge then meets a few cells
// and a cell a few edges; twice as wide was no faster on outlines), but at
// most about 2n of them: the grid is for outlines, whose edges are short, not
// for filling the box. A coordinate maps to its cell by a rounded
// subtraction, a multiplication by a positive number, a clamp and a
// truncation, all monotone: a coordinate inside two closed intervals lands in
// a cell of both cell ranges, so edges whose boxes overlap share a cell,
// however the doubles round.
#ifndef FUZZYMORPH_POLYGON_INTERNAL_EDGE_GRID_H
#define FUZZYMORPH_POLYGON_INTERNAL_EDGE_GRID_H

#include <CGAL/Bbox_2.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <optional>

namespace fuzzymorph {
namespace internal {

struct Edge_grid {
  /// Closed ranges of columns and rows.
  struct Cells {
    std::uint32_t x0, x1, y0, y1;
  };

  double xmin = 0, ymin = 0, scale = 0;
  std::size_t columns = 0, rows = 0;

  Cells cells_of(const CGAL::Bbox_2& b) const {
    return {cell_of(b.xmin(), xmin, columns), cell_of(b.xmax(), xmin, columns), cell_of(b.ymin(), ymin, rows),
            cell_of(b.ymax(), ymin, rows)};
  }
  std::size_t index(std::size_t x, std::size_t y) const { return y * columns + x; }
  std::size_t cell_count() const { return columns * rows; }

private:
  std::uint32_t cell_of(double v, double low, std::size_t count) const {
    return static_cast<std::uint32_t>(std::clamp((v - low) * scale, 0.0, static_cast<double>(count - 1)));
  }
};

/// The grid over `all` for `n` edges whose largest box sides sum to
/// `extent`; none where a size is not finite or the cells cannot be sized.
inline std::optional<Edge_grid> edge_grid(const CGAL::Bbox_2& all, double extent, std::size_t n) {
  const double width = all.xmax() - all.xmin();
  const double height = all.ymax() - all.ymin();
  if (n == 0 || !std::isfinite(width) || !std::isfinite(height) || !std::isfinite(extent)) return std::nullopt;
  const double max_cells = 2.0 * static_cast<double>(n);
  double side = extent / static_cast<double>(n);
  if (width > 0 && height > 0)
    side = std::max(side, std::sqrt(width / max_cells * height));
  else
    side = std::max(side, std::max(width, height) / max_cells);
  if (!(side > 0) || !std::isfinite(1.0 / side)) return std::nullopt;
  Edge_grid grid;
  grid.xmin = all.xmin();
  grid.ymin = all.ymin();
  grid.scale = 1.0 / side;
  const auto count_of = [&](double length) {
    return static_cast<std::size_t>(std::min(length * grid.scale, max_cells)) + 1;
  };
  grid.columns = count_of(width);
  grid.rows = count_of(height);
  return grid;
}

}  // namespace internal
}  // namespace fuzzymorph

#endif  // FUZZYMORPH_POLYGON_INTERNAL_EDGE_GRID_H
