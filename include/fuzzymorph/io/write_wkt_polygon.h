// write_wkt_polygon: a CGAL::Polygon_2 as one WKT POLYGON line.
//
// Coordinates are written as the shortest decimal that reads back to the
// same double (`std::to_chars`), so a frame written and read again is the
// same polygon. Exact number types are rounded to the nearest double first.
// The ring is closed (the first point repeated), as WKT requires.
#ifndef FUZZYMORPH_IO_WRITE_WKT_POLYGON_H
#define FUZZYMORPH_IO_WRITE_WKT_POLYGON_H

#include <CGAL/Polygon_2.h>

#include <charconv>
#include <string>

namespace fuzzymorph {

namespace internal {

inline void append_number(std::string& out, double value) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  out.append(buffer, result.ptr);
}

}  // namespace internal

template <class K>
std::string write_wkt_polygon(const CGAL::Polygon_2<K>& polygon) {
  std::string out = "POLYGON ((";
  const auto append_point = [&](const typename K::Point_2& p) {
    internal::append_number(out, CGAL::to_double(p.x()));
    out += ' ';
    internal::append_number(out, CGAL::to_double(p.y()));
  };
  for (std::size_t k = 0; k < polygon.size(); ++k) {
    append_point(polygon[k]);
    out += ", ";
  }
  if (polygon.size() > 0) append_point(polygon[0]);
  out += "))";
  return out;
}

}  // namespace fuzzymorph

#endif  // FUZZYMORPH_IO_WRITE_WKT_POLYGON_H
