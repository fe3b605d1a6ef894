// read_wkt_multipolygon: a WKT POLYGON with interior rings, or a MULTIPOLYGON
// of any number of polygons, into a Multipolygon_with_holes_2.
//
// The grammar and its tolerance are those of read_wkt_polygon (the same
// parser): keyword case-insensitive, Z, M and ZM tags (also glued, and
// untagged points of 3 or 4 numbers; Z and M dropped and reported in
// `Outline_metadata`), EWKT `SRID=N;`, a leading UTF-8 byte order mark, every
// ring closed (its closing point dropped, so vertex k of a ring is point k of
// the file). A POLYGON gives one part; a MULTIPOLYGON one part per polygon,
// in the order written, each with its holes in the order written. EMPTY is
// refused.
//
// The result is validated by `check_multipolygon` (OGC Simple Features:
// simple rings, holes inside their shell and disjoint, parts with disjoint
// interiors, rings touching only at points) and oriented: outer rings
// counter-clockwise, holes clockwise (y up), each ring's vertex 0 kept first.
//
// Errors: `Parse_error` (line and column) for malformed text, as
// read_wkt_polygon; `Invalid_outline_error` with check_multipolygon's defect
// and reason (naming the part and ring) for an invalid multipolygon.
//
// Kernel requirements: `K::Point_2` constructible from two doubles, and
// those of check_multipolygon.
#ifndef FUZZYMORPH_IO_READ_WKT_MULTIPOLYGON_H
#define FUZZYMORPH_IO_READ_WKT_MULTIPOLYGON_H

#include <fuzzymorph/io/internal/ring_input.h>
#include <fuzzymorph/io/read_wkt_polygon.h>
#include <fuzzymorph/polygon/Multipolygon_with_holes_2.h>
#include <fuzzymorph/polygon/check_multipolygon.h>

#include <string>
#include <string_view>

namespace fuzzymorph {

/// Reads the WKT or EWKT text `wkt` (see the file comment). With `metadata`,
/// stores there whether Z or M values were dropped and the SRID.
template <class Kernel>
Multipolygon_with_holes_2<Kernel> read_wkt_multipolygon(std::string_view wkt, Outline_metadata* metadata = nullptr) {
  internal::Wkt_polygon_parser parser(wkt, internal::Wkt_parts::any);
  Multipolygon_with_holes_2<Kernel> multipolygon = internal::multipolygon_from_parts<Kernel>(parser.parse_parts());
  if (metadata) *metadata = parser.metadata();
  return internal::validated_multipolygon(std::move(multipolygon));
}

/// Reads a WKT multipolygon from the file at `path`. Throws `Error` when the
/// file cannot be read, and as `read_wkt_multipolygon` otherwise.
template <class Kernel>
Multipolygon_with_holes_2<Kernel> read_wkt_multipolygon_file(const std::string& path,
                                                             Outline_metadata* metadata = nullptr) {
  return read_wkt_multipolygon<Kernel>(internal::read_text_file(path), metadata);
}

}  // namespace fuzzymorph

#endif  // FUZZYMORPH_IO_READ_WKT_MULTIPOLYGON_H
