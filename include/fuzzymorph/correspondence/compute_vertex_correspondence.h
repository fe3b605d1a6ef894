// compute_vertex_correspondence: the fuzzy vertex correspondence of two
// outlines (Zhang 1996), in one call.
//
//   auto source = fuzzymorph::read_wkt_polygon_file<K>("E.wkt");
//   auto target = fuzzymorph::read_wkt_polygon_file<K>("F.wkt");
//   fuzzymorph::Vertex_correspondence c =
//       fuzzymorph::compute_vertex_correspondence(source, target);
//   for (auto [i, j] : c.pairs) ...   // input indices
//
// Both outlines are validated and normalized (see `normalize_outline`); the
// polygon with more vertices is P0, and every one of its vertices is matched
// to exactly one vertex of the other, in order, covering all of them, so as to
// maximize sim_p (the mean sim_t over the pairs). Either may have more
// vertices; the result is always given from the caller's side.
#ifndef FUZZYMORPH_CORRESPONDENCE_COMPUTE_VERTEX_CORRESPONDENCE_H
#define FUZZYMORPH_CORRESPONDENCE_COMPUTE_VERTEX_CORRESPONDENCE_H

#include <fuzzymorph/correspondence/Fuzzy_correspondence_2.h>

#include <CGAL/Polygon_2.h>

namespace fuzzymorph {

/// Throws `Invalid_outline_error` for an outline `check_outline` rejects and
/// `Invalid_argument_error` for bad options (weights, hint out of range).
template <class K>
Vertex_correspondence compute_vertex_correspondence(const CGAL::Polygon_2<K>& source,
                                                    const CGAL::Polygon_2<K>& target,
                                                    const Correspondence_options& options = {}) {
  return Fuzzy_correspondence_2<K>(source, target, options.weights).solve(options);
}

}  // namespace fuzzymorph

#endif  // FUZZYMORPH_CORRESPONDENCE_COMPUTE_VERTEX_CORRESPONDENCE_H
