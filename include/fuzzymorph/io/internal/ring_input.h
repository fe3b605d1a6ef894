// What every reader shares: reading a whole file (bounded_read.h), and
// turning the rings it parsed into a CGAL::Polygon_2 (holes rejected,
// closing point dropped) or a Multipolygon_with_holes_2.
#ifndef FUZZYMORPH_IO_INTERNAL_RING_INPUT_H
#define FUZZYMORPH_IO_INTERNAL_RING_INPUT_H

#include <fuzzymorph/exceptions.h>
#include <fuzzymorph/io/internal/bounded_read.h>

#include <fuzzymorph/polygon/Multipolygon_with_holes_2.h>

#include <CGAL/Polygon_2.h>
#include <CGAL/Polygon_with_holes_2.h>

#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace fuzzymorph {

/// What a reader learned about the input beside the 2D outline, for the
/// caller to report or carry on (the library never prints). Declared here
/// because every polygon reader includes this header.
struct Outline_metadata {
  bool had_z = false;         ///< the input had Z coordinates, which were dropped
  bool had_m = false;         ///< the input had M (measure) values, which were dropped (WKT)
  std::optional<long> srid;   ///< the SRID of an EWKT input (`SRID=4326;POLYGON ...`)
};

namespace internal {

/// A ring as read: the points exactly as written, closing point included if written.
using Plain_ring = std::vector<std::array<double, 2>>;

/// How many polygons a reader accepts in a multipolygon: exactly one (the
/// polygon readers) or any number (the multipolygon readers).
enum class Polygon_count { one, any };

/// True when `text` starts with the UTF-8 byte order mark.
inline bool has_utf8_byte_order_mark(std::string_view text) { return text.substr(0, 3) == "\xEF\xBB\xBF"; }

/// 1-based line and column of byte `where` of `text`, columns counting UTF-8
/// characters; a leading byte order mark is not a column.
inline std::pair<std::size_t, std::size_t> utf8_line_and_column(std::string_view text, std::size_t where) {
  std::size_t line = 1, column = 1;
  std::size_t k = has_utf8_byte_order_mark(text) ? 3 : 0;
  for (; k < where && k < text.size(); ++k) {
    const unsigned char c = static_cast<unsigned char>(text[k]);
    if (c == '\n') line++, column = 1;
    else if ((c & 0xC0) != 0x80) ++column;
  }
  return {line, column};
}

/// Every reader takes UTF-8 (with or without a byte order mark). Text in
/// UTF-16 or UTF-32, recognized by its byte order mark or by the zero bytes
/// that ASCII characters have in those encodings, is a `Parse_error` naming
/// the encoding (rather than one about the first zero byte).
inline void check_utf8_encoding(std::string_view text) {
  const auto byte = [&](std::size_t k) { return k < text.size() ? static_cast<unsigned char>(text[k]) : 0x100u; };
  const char* encoding = nullptr;
  if (byte(0) == 0xFF && byte(1) == 0xFE && byte(2) == 0 && byte(3) == 0)
    encoding = "UTF-32 (little-endian, with a byte order mark)";
  else if (byte(0) == 0 && byte(1) == 0 && byte(2) == 0xFE && byte(3) == 0xFF)
    encoding = "UTF-32 (big-endian, with a byte order mark)";
  else if (byte(0) == 0xFF && byte(1) == 0xFE)
    encoding = "UTF-16 (little-endian, with a byte order mark)";
  else if (byte(0) == 0xFE && byte(1) == 0xFF)
    encoding = "UTF-16 (big-endian, with a byte order mark)";
  else if (text.size() >= 4 && byte(0) != 0 && byte(1) == 0 && byte(2) == 0 && byte(3) == 0)
    encoding = "UTF-32 (little-endian)";
  else if (text.size() >= 4 && byte(0) == 0 && byte(1) == 0 && byte(2) == 0 && byte(3) != 0)
    encoding = "UTF-32 (big-endian)";
  else if (text.size() >= 2 && byte(0) != 0 && byte(1) == 0)
    encoding = "UTF-16 (little-endian)";
  else if (text.size() >= 2 && byte(0) == 0 && byte(1) != 0)
    encoding = "UTF-16 (big-endian)";
  if (encoding) throw Parse_error(std::string("the input is ") + encoding + "; save it as UTF-8", 1, 1);
}

/// One ring as a polygon: vertex k is point k as written, a closing point
/// equal to the first dropped.
template <class K>
CGAL::Polygon_2<K> polygon_of_ring(const Plain_ring& ring) {
  CGAL::Polygon_2<K> polygon;
  std::size_t count = ring.size();
  if (count > 1 && ring.front() == ring.back()) --count;
  for (std::size_t k = 0; k < count; ++k) polygon.push_back(typename K::Point_2(ring[k][0], ring[k][1]));
  return polygon;
}

/// The outer ring as a polygon (vertex k = point k as written, a closing
/// point equal to the first dropped). More rings are holes: rejected with
/// `Invalid_outline_error` (`has_holes`).
template <class K>
CGAL::Polygon_2<K> polygon_from_rings(const std::vector<Plain_ring>& rings) {
  if (rings.size() > 1)
    throw Invalid_outline_error(
        Outline_defect::has_holes,
        "the polygon has " + std::to_string(rings.size() - 1) +
            " interior ring(s); holes are not supported, pass the outer ring only");
  if (rings.empty()) return CGAL::Polygon_2<K>();
  return polygon_of_ring<K>(rings.front());
}

/// Polygons as read, each its outer ring first, then its holes, into a
/// multipolygon (closing points dropped as above; not validated).
template <class K>
Multipolygon_with_holes_2<K> multipolygon_from_parts(const std::vector<std::vector<Plain_ring>>& parts) {
  Multipolygon_with_holes_2<K> multipolygon;
  for (const std::vector<Plain_ring>& rings : parts) {
    if (rings.empty()) continue;
    CGAL::Polygon_with_holes_2<K> polygon(polygon_of_ring<K>(rings.front()));
    for (std::size_t k = 1; k < rings.size(); ++k) polygon.add_hole(polygon_of_ring<K>(rings[k]));
    multipolygon.add_polygon_with_holes(std::move(polygon));
  }
  return multipolygon;
}

}  // namespace internal
}  // namespace fuzzymorph

#endif  // FUZZYMORPH_IO_INTERNAL_RING_INPUT_H
