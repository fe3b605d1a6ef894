// read_svg_path_polygon: SVG path data (the `d` attribute of a `<path>`) into a
// CGAL::Polygon_2.
//
// The path data is parsed with the whole SVG path grammar (see
// read_svg_path_curve.h), and all of it is checked. The outline is the first
// subpath, which must be polygonal: the commands M m L l H h V v Z z,
// absolute (upper case) and relative (lower case), and the curve commands
// whose segment is a line or a point, as the SVG 2 implementation notes
// define them: an arc with a zero radius is a line to its end point (F.6.2,
// F.6.6), an arc to its own start point and a Bezier whose points are all
// equal are zero-length segments (F.6.2 omits the arc; both are a duplicate
// vertex here, merged like any other). As in SVG:
// - the path data starts with M or m (an initial m is relative to (0, 0));
// - a command's arguments may repeat without repeating the letter; extra
//   coordinate pairs after M are implicit L, after m implicit l;
// - numbers are separated by white space, by one comma (with optional white
//   space around it), or by nothing where that is unambiguous: "1-2" is 1 and
//   -2, ".5.5" is 0.5 and 0.5, and "1.2.3" is 1.2 and 0.3 (a number ends where
//   a second '.' starts the next); numbers may have a sign and an exponent
//   ("-1.5e-3"), and "1." is a number;
// - Z may be omitted: the outline is closed implicitly.
// The first subpath ends at the first Z or z, or at a second M or m. The
// subpaths after it (curves allowed there) are parsed, so malformed data
// anywhere is an error, but ignored. Vertex k of the result is the k-th point
// the first subpath visits (zero-length lines kept), a closing point equal to
// the first dropped, so vertex indices match the same outline in WKT.
// Relative coordinates are added up in double (exact for integers). Bare path
// data is taken as written; in a document, the `transform` attributes apply
// (see read_svg_polygon below). No viewBox, no y flip.
//
// Rejected with `Parse_error`, at the 1-based line and column of the offending
// character (columns count UTF-8 characters): a curve in the first subpath
// (use read_svg_path_curve for curves), unknown letters, missing or malformed
// numbers, numbers beyond the range of a double (also when relative steps add
// up beyond it), empty path data, UTF-16 and UTF-32 text (named).
//
// `read_svg_polygon` reads an SVG document: the `d` attribute of its first
// `path` element (any namespace prefix; comments, CDATA sections, processing
// instructions and the DOCTYPE are skipped) is the path data, and errors carry
// positions in the document. A first `path` without `d` is an error. XML
// character references inside `d` are not decoded. The `transform` attributes
// of the path and of the elements around it (`g`, ...) apply, outermost
// first, as SVG 1.1 section 7.6 defines them (matrix, translate, scale, rotate
// with an optional centre, skewX, skewY); the vertices are then computed in
// double. A malformed transform list is a `Parse_error` at its position. The
// CSS `transform` property (in `style`), `transform-origin` and `viewBox` are
// not applied. `read_svg_path_polygon_file`
// reads either kind of file: a file whose first non-space character is '<' as
// an SVG document, any other (a `.svgpath` file) as bare path data.
//
// Kernel requirements: `K::Point_2` constructible from two doubles.
#ifndef FUZZYMORPH_IO_READ_SVG_PATH_POLYGON_H
#define FUZZYMORPH_IO_READ_SVG_PATH_POLYGON_H

#include <fuzzymorph/exceptions.h>
#include <fuzzymorph/io/internal/ring_input.h>
#include <fuzzymorph/io/internal/svg_path_parser.h>

#include <CGAL/Polygon_2.h>

#include <string>
#include <string_view>

namespace fuzzymorph {
namespace internal {

/// The first subpath as a polygon: its start, then the end of each segment.
template <class Kernel>
CGAL::Polygon_2<Kernel> svg_polygon_of(const Svg_path& path) {
  const Svg_subpath& first = path.front();
  Plain_ring ring{first.start};
  for (const Svg_segment& s : first.segments) ring.push_back(s.segment.end());
  return polygon_from_rings<Kernel>({ring});
}

}  // namespace internal

/// Reads the outline from SVG path data (see the file comment for the
/// grammar); a leading byte order mark is skipped. Throws `Parse_error` on
/// malformed data and on curves in the first subpath. The result is not
/// validated: pass it to `check_outline()`.
template <class Kernel>
CGAL::Polygon_2<Kernel> read_svg_path_polygon(std::string_view path_data) {
  return internal::svg_polygon_of<Kernel>(
      internal::parse_svg_path_data(path_data, internal::Svg_curves::rejected_in_first_subpath));
}

/// Reads the outline from an SVG document: the path data of its first `path`
/// element. Throws `Parse_error` with positions in `document`.
template <class Kernel>
CGAL::Polygon_2<Kernel> read_svg_polygon(std::string_view document) {
  return internal::svg_polygon_of<Kernel>(
      internal::parse_svg_document_path(document, internal::Svg_curves::rejected_in_first_subpath));
}

/// Reads the outline from the file at `path`: an SVG document when its first
/// non-space character is '<' (`read_svg_polygon`), bare path data otherwise
/// (`read_svg_path_polygon`). Throws `Error` when the file cannot be read, and
/// `Parse_error` (positions in the file) otherwise.
template <class Kernel>
CGAL::Polygon_2<Kernel> read_svg_path_polygon_file(const std::string& path) {
  return internal::svg_polygon_of<Kernel>(
      internal::parse_svg_text(internal::read_text_file(path), internal::Svg_curves::rejected_in_first_subpath));
}

}  // namespace fuzzymorph

#endif  // FUZZYMORPH_IO_READ_SVG_PATH_POLYGON_H
