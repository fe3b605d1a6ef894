// read_svg_path_curve: SVG path data (the `d` attribute of a `<path>`) into a
// Curved_outline_2, curves kept as curves.
//
// Accepted: the whole SVG 1.1 / SVG 2 path grammar, absolute (upper case) and
// relative (lower case) commands:
// - M m (moveto), L l H h V v (lines), C c S s (cubic Beziers), Q q T t
//   (quadratic Beziers), A a (elliptical arcs), Z z (closepath);
// - the path data starts with M or m (an initial m is relative to (0, 0));
// - a command's argument groups may repeat without repeating the letter;
//   extra coordinate pairs after M are implicit L, after m implicit l;
// - S reflects the second control point of the previous segment about the
//   current point when that segment was a C or S, and uses the current point
//   otherwise; T does the same with the control point of a previous Q or T
//   (so T after T chains the reflections);
// - arc flags are the single characters 0 or 1 and need no separator after
//   them ("a1 1 0 0110 10" is rx 1, ry 1, rotation 0, large-arc 0, sweep 1,
//   to (10, 10) relative);
// - arcs follow the SVG implementation notes (F.6.2, F.6.5, F.6.6): negative
//   radii are taken absolute, a zero radius makes the arc a straight line, equal
//   end points omit the arc, radii too small for the end points are scaled
//   up (by sqrt(Lambda)) until the ellipse passes through both; the rotation
//   is in degrees; sweep flag 1 is a positive angle sweep, i.e. from the x
//   axis towards the y axis, Elliptical_arc's positive `sweep_angle`;
// - numbers are separated by white space, by one comma (with optional white
//   space around it), or by nothing where that is unambiguous ("1-2",
//   ".5.5", "1.2.3" is 1.2 and 0.3); they may have a sign and an exponent;
// - after Z the current point is the subpath's start, and a command other
//   than M starts a new subpath there.
// The whole path data is checked, every subpath of it.
//
// The outline is the FIRST subpath, always closed: when its last point
// differs from its first, a closing line is added (whether or not Z was
// written). Degenerate segments (every point of the segment is its start:
// zero-length lines, curves with all control points equal) are dropped.
// `ignored_subpaths` counts the further subpaths with at least one
// non-degenerate segment. Relative coordinates are added up in double. Bare
// path data is taken as written; in a document the `transform` attributes of
// the path and of the elements around it apply (see read_svg_path_polygon.h):
// lines and Beziers map their control points, an arc maps to the arc of the
// image ellipse (an affine image of an ellipse is one; its axes come from the
// singular value decomposition, so non-uniform scaling and skews are exact,
// not flattened). No viewBox, no y flip.
//
// Rejected with `Parse_error`, at the 1-based line and column of the offending
// character (columns count UTF-8 characters): unknown letters, missing or
// malformed numbers and flags, numbers beyond the range of a double (also
// when relative steps or reflections add up beyond it, or when an arc's
// centre or radii cannot be computed in double), empty path data, anywhere
// in the path data, UTF-16 and UTF-32 text (named), malformed transform lists. Rejected with `Invalid_outline_error`
// (`too_few_vertices`): a first subpath without any non-degenerate segment.
// The outline is not validated otherwise (a single line there and back is
// returned as is).
//
// `read_svg_curve` reads an SVG document: the `d` attribute of its first
// `path` element, as `read_svg_polygon` finds it; errors carry positions in
// the document. `read_svg_path_curve_file` reads either kind of file: a file
// whose first non-space character is '<' as an SVG document, any other (a
// `.svgpath` file) as bare path data.
#ifndef FUZZYMORPH_IO_READ_SVG_PATH_CURVE_H
#define FUZZYMORPH_IO_READ_SVG_PATH_CURVE_H

#include <fuzzymorph/curve/Curved_outline_2.h>
#include <fuzzymorph/exceptions.h>
#include <fuzzymorph/io/internal/ring_input.h>
#include <fuzzymorph/io/internal/svg_path_parser.h>

#include <cstddef>
#include <string>
#include <string_view>

namespace fuzzymorph {

/// The outline read from SVG path data.
struct Svg_curve {
  Curved_outline_2 outline;
  /// Subpaths after the first with at least one non-degenerate segment.
  std::size_t ignored_subpaths = 0;
};

namespace internal {

inline Svg_curve svg_curve_of(const Svg_path& path) {
  Svg_curve curve;
  const Svg_subpath& first = path.front();
  for (const Svg_segment& s : first.segments)
    if (!s.segment.is_degenerate()) curve.outline.segments.push_back(s.segment);
  if (curve.outline.segments.empty())
    throw Invalid_outline_error(Outline_defect::too_few_vertices,
                                "the first subpath of the SVG path data has no segment of non-zero length");
  const Plane_point& last = curve.outline.segments.back().end();
  if (last != first.start) curve.outline.segments.push_back(Curve_segment::line(last, first.start));
  for (std::size_t k = 1; k < path.size(); ++k) {
    for (const Svg_segment& s : path[k].segments) {
      if (!s.segment.is_degenerate()) {
        ++curve.ignored_subpaths;
        break;
      }
    }
  }
  return curve;
}

}  // namespace internal

/// Reads the outline from SVG path data (see the file comment); a leading
/// byte order mark is skipped.
inline Svg_curve read_svg_path_curve(std::string_view path_data) {
  return internal::svg_curve_of(internal::parse_svg_path_data(path_data));
}

/// Reads the outline from an SVG document: the path data of its first `path`
/// element. Throws `Parse_error` with positions in `document`.
inline Svg_curve read_svg_curve(std::string_view document) {
  return internal::svg_curve_of(internal::parse_svg_document_path(document));
}

/// Reads the outline from the file at `path`: an SVG document when its first
/// non-space character is '<' (`read_svg_curve`), bare path data otherwise
/// (`read_svg_path_curve`). Throws `Error` when the file cannot be read, and
/// `Parse_error` (positions in the file) otherwise.
inline Svg_curve read_svg_path_curve_file(const std::string& path) {
  return internal::svg_curve_of(internal::parse_svg_text(internal::read_text_file(path)));
}

}  // namespace fuzzymorph

#endif  // FUZZYMORPH_IO_READ_SVG_PATH_CURVE_H
