// polygon_similarity: the paper's sim_p of two outlines under a given
// correspondence, the mean sim_t of the corresponding vertex triangles:
//
//   sim_p(P0, P1) = 1 / (m + 1) * sum_i sim_t(T_i^0, T_map(i)^1)
//
// It lies in [0, 1] and is 1 when the outlines are similar under the map.
//
// Kernel requirements: those of `normalize_outline` and `vertex_triangles`.
#ifndef FUZZYMORPH_CORRESPONDENCE_POLYGON_SIMILARITY_H
#define FUZZYMORPH_CORRESPONDENCE_POLYGON_SIMILARITY_H

#include <fuzzymorph/correspondence/Fuzzy_correspondence_2.h>
#include <fuzzymorph/correspondence/triangle_similarity.h>
#include <fuzzymorph/exceptions.h>
#include <fuzzymorph/polygon/normalize_outline.h>

#include <CGAL/Polygon_2.h>

#include <string>
#include <vector>

namespace fuzzymorph {

/// sim_p over `pairs` (input indices, one pair per vertex of the outline
/// with more vertices, as `compute_vertex_correspondence` returns them).
/// Throws `Invalid_outline_error` for invalid outlines and
/// `Invalid_argument_error` for an empty list or an index out of range.
template <class K>
double polygon_similarity(const CGAL::Polygon_2<K>& source, const CGAL::Polygon_2<K>& target,
                          const std::vector<Vertex_pair>& pairs,
                          const Similarity_weights& weights = {}) {
  check_similarity_weights(weights);
  if (pairs.empty()) throw Invalid_argument_error("polygon_similarity: no pairs given");
  const Normalized_outline<K> p0 = normalize_outline(source);
  const Normalized_outline<K> p1 = normalize_outline(target);
  const std::vector<Vertex_triangle> t0 = vertex_triangles(p0.polygon);
  const std::vector<Vertex_triangle> t1 = vertex_triangles(p1.polygon);
  double sum = 0;
  for (const Vertex_pair& pair : pairs) {
    if (pair.source >= p0.normalized_index.size() || pair.target >= p1.normalized_index.size())
      throw Invalid_argument_error("polygon_similarity: pair (" + std::to_string(pair.source) +
                                   ", " + std::to_string(pair.target) + ") is out of range");
    sum += triangle_similarity(t0[p0.normalized_index[pair.source]],
                               t1[p1.normalized_index[pair.target]], weights);
  }
  return sum / static_cast<double>(pairs.size());
}

}  // namespace fuzzymorph

#endif  // FUZZYMORPH_CORRESPONDENCE_POLYGON_SIMILARITY_H
