// The vertices of a ring that remain once consecutive duplicates (and a
// closing point equal to the first) are dropped.
#ifndef FUZZYMORPH_POLYGON_INTERNAL_DISTINCT_VERTICES_H
#define FUZZYMORPH_POLYGON_INTERNAL_DISTINCT_VERTICES_H

#include <CGAL/Polygon_2.h>

#include <cstddef>
#include <vector>

namespace fuzzymorph {
namespace internal {

/// Input indices of the vertices kept, in input order. A run of equal
/// consecutive points keeps its first point; a run that wraps around the end
/// of the ring is kept at its start (index 0 side). Equality is exact in K.
template <class K>
std::vector<std::size_t> distinct_vertex_indices(const CGAL::Polygon_2<K>& polygon) {
  const std::size_t n = polygon.size();
  std::vector<std::size_t> kept;
  kept.reserve(n);
  for (std::size_t k = 0; k < n; ++k)
    if (kept.empty() || polygon[k] != polygon[kept.back()]) kept.push_back(k);
  while (kept.size() > 1 && polygon[kept.back()] == polygon[kept.front()]) kept.pop_back();
  return kept;
}

}  // namespace internal
}  // namespace fuzzymorph

#endif  // FUZZYMORPH_POLYGON_INTERNAL_DISTINCT_VERTICES_H
