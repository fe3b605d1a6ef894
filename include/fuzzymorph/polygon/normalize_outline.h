// normalize_outline: a validated, counter-clockwise ring of distinct vertices,
// with the map back to the input's vertex indices.
//
// Every index a user sees (hints, correspondence pairs) is an input index:
// 0-based, in the order of the input ring, closing point excluded. The
// algorithms work on the normalized ring; `input_index` translates back.
//
// Kernel requirements: those of `check_outline`, plus `Orientation_2`.
#ifndef FUZZYMORPH_POLYGON_NORMALIZE_OUTLINE_H
#define FUZZYMORPH_POLYGON_NORMALIZE_OUTLINE_H

#include <fuzzymorph/exceptions.h>
#include <fuzzymorph/polygon/check_outline.h>
#include <fuzzymorph/polygon/internal/distinct_vertices.h>
#include <fuzzymorph/polygon/internal/predicate_kernel.h>

#include <CGAL/Polygon_2.h>
#include <CGAL/Polygon_2_algorithms.h>

#include <cstddef>
#include <string>
#include <vector>

namespace fuzzymorph {

template <class K>
struct Normalized_outline {
  /// Distinct vertices, counter-clockwise. Vertex 0 is the input's vertex 0.
  CGAL::Polygon_2<K> polygon;
  /// input_index[k]: the input index of normalized vertex k.
  std::vector<std::size_t> input_index;
  /// normalized_index[i]: the normalized vertex that input vertex i became
  /// (a dropped duplicate maps to the vertex it repeats).
  std::vector<std::size_t> normalized_index;
  /// True when the input was clockwise and its order was reversed.
  bool reversed = false;

  std::size_t size() const noexcept { return input_index.size(); }
};

namespace internal {

/// The orientation of a ring that `check_outline` accepts, decided exactly on
/// its distinct vertices. Why not `Polygon_2::orientation`: it requires a
/// polygon that is simple in CGAL's sense, which a repeated consecutive vertex
/// (allowed in an outline) is not. With assertions on that is a CGAL
/// precondition failure; without, CGAL looks at the neighbours of the lowest
/// leftmost vertex, and when one of them repeats it the answer is COLLINEAR,
/// so a clockwise ring passed for counter-clockwise (found by fuzzing).
template <class K>
CGAL::Orientation outline_orientation(const CGAL::Polygon_2<K>& polygon) {
  std::vector<typename Predicate_kernel<K>::Point_2> q;
  for (std::size_t k : distinct_vertex_indices(polygon)) q.push_back(to_predicate_kernel<K>(polygon[k]));
  return CGAL::orientation_2(q.begin(), q.end(), Predicate_kernel<K>());
}

}  // namespace internal

/// Validates `polygon` with `check_outline` (throws `Invalid_outline_error`
/// with its reason), drops consecutive duplicates and the closing point, and
/// orients the ring counter-clockwise, keeping vertex 0 first.
template <class K>
Normalized_outline<K> normalize_outline(const CGAL::Polygon_2<K>& polygon) {
  const Outline_check check = check_outline(polygon);
  if (!check.is_valid()) throw Invalid_outline_error(check.defect, check.reason);

  std::vector<std::size_t> kept = internal::distinct_vertex_indices(polygon);
  std::vector<typename internal::Predicate_kernel<K>::Point_2> q;
  q.reserve(kept.size());
  for (std::size_t k : kept) q.push_back(internal::to_predicate_kernel<K>(polygon[k]));
  const bool clockwise =
      CGAL::orientation_2(q.begin(), q.end(), typename internal::Predicate_kernel<K>()) ==
      CGAL::CLOCKWISE;

  Normalized_outline<K> result;
  result.reversed = clockwise;
  if (clockwise) std::reverse(kept.begin() + 1, kept.end());
  result.input_index = kept;
  for (std::size_t k : kept) result.polygon.push_back(polygon[k]);

  // Map every input index to the kept vertex it equals.
  std::vector<std::size_t> position_of_kept(polygon.size(), 0);
  for (std::size_t k = 0; k < kept.size(); ++k) position_of_kept[kept[k]] = k;
  result.normalized_index.resize(polygon.size());
  std::vector<bool> is_kept(polygon.size(), false);
  for (std::size_t k : kept) is_kept[k] = true;
  std::size_t current = 0;  // input index 0 is always kept
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    if (is_kept[i]) current = i;
    result.normalized_index[i] = position_of_kept[current];
  }
  // A run at the end equal to vertex 0 repeats vertex 0 (a closing point).
  for (std::size_t i = polygon.size(); i-- > 1 && !is_kept[i] && polygon[i] == polygon[0];)
    result.normalized_index[i] = 0;
  return result;
}

namespace internal {

/// `normalize_outline`, its error prefixed with the outline's role ("source",
/// "target") so that a message names which input is at fault.
template <class K>
Normalized_outline<K> normalize_named(const CGAL::Polygon_2<K>& polygon, const char* role) {
  try {
    return normalize_outline(polygon);
  } catch (const Invalid_outline_error& e) {
    throw Invalid_outline_error(e.defect(), std::string(role) + ": " + e.what());
  }
}

}  // namespace internal
}  // namespace fuzzymorph

#endif  // FUZZYMORPH_POLYGON_NORMALIZE_OUTLINE_H
