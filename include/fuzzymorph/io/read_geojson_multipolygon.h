// read_geojson_multipolygon: a GeoJSON (RFC 7946) Polygon with holes or
// MultiPolygon of any number of polygons into a Multipolygon_with_holes_2.
//
// The documents accepted are those of read_geojson_polygon (the same
// reader): a `Polygon` or `MultiPolygon` geometry, a `Feature` of one, or the
// feature of a `FeatureCollection` that a `Feature_selection` names (by
// index or by property; none for a collection of one), with the same
// positions (Z dropped and reported in `Outline_metadata`), the same closed
// rings (closing position dropped) and the same errors, except that interior
// rings and several polygons are read: a Polygon gives one part, a
// MultiPolygon one part per polygon, in the order written, holes in the order
// written.
//
// The result is validated by `check_multipolygon` (OGC Simple Features) and
// oriented: outer rings counter-clockwise, holes clockwise, each ring's
// vertex 0 kept first. Errors: `Parse_error`, `Feature_selection_error` as
// read_geojson_polygon; `Invalid_outline_error` with check_multipolygon's
// defect and reason for an invalid multipolygon.
//
// Kernel requirements: `K::Point_2` constructible from two doubles, and
// those of check_multipolygon. Depends on nlohmann-json 3.
#ifndef FUZZYMORPH_IO_READ_GEOJSON_MULTIPOLYGON_H
#define FUZZYMORPH_IO_READ_GEOJSON_MULTIPOLYGON_H

#include <fuzzymorph/io/internal/ring_input.h>
#include <fuzzymorph/io/read_geojson_polygon.h>
#include <fuzzymorph/polygon/Multipolygon_with_holes_2.h>
#include <fuzzymorph/polygon/check_multipolygon.h>

#include <string>
#include <string_view>

namespace fuzzymorph {

/// Reads the GeoJSON text `text` (see the file comment); `feature` selects a
/// feature of a FeatureCollection. With `metadata`, stores there whether Z
/// coordinates were dropped.
template <class Kernel>
Multipolygon_with_holes_2<Kernel> read_geojson_multipolygon(std::string_view text,
                                                            const Feature_selection& feature = Feature_selection(),
                                                            Outline_metadata* metadata = nullptr) {
  internal::Geojson_polygon_reader reader(text, feature, internal::Polygon_count::any);
  Multipolygon_with_holes_2<Kernel> multipolygon = internal::multipolygon_from_parts<Kernel>(reader.read_parts());
  if (metadata) *metadata = reader.metadata();
  return internal::validated_multipolygon(std::move(multipolygon));
}

/// Reads a GeoJSON multipolygon from the file at `path`. Throws `Error` when
/// the file cannot be read, and as `read_geojson_multipolygon` otherwise.
template <class Kernel>
Multipolygon_with_holes_2<Kernel> read_geojson_multipolygon_file(
    const std::string& path, const Feature_selection& feature = Feature_selection(),
    Outline_metadata* metadata = nullptr) {
  return read_geojson_multipolygon<Kernel>(internal::read_text_file(path), feature, metadata);
}

}  // namespace fuzzymorph

#endif  // FUZZYMORPH_IO_READ_GEOJSON_MULTIPOLYGON_H
