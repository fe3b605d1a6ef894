// read_svg_path_multipolygon: SVG path data with several subpaths (a glyph
// with counters, a shape with holes) into a Multipolygon_with_holes_2, by
// the path's fill rule.
//
// The path data is parsed with the whole SVG path grammar, as
// read_svg_path_curve reads it (same errors, same positions). Every subpath
// is a ring, closed whether or not Z is written:
// - a subpath of lines only gives its start, then the end of each segment
//   (zero-length lines kept as duplicate vertices), a closing point equal to
//   the first dropped: the vertices read_svg_path_polygon gives;
// - a subpath with curves is flattened by `flatten_curve`, with one absolute
//   tolerance for the whole path: `flattening.tolerance`, or by default
//   `flattening.relative_tolerance` times the size of the whole path (the
//   CLI's rule for a curved outline);
// - a subpath whose every segment has zero length (a lone moveto) paints
//   nothing and is skipped. Subpaths are numbered in messages as written,
//   from 0, skipped ones included.
//
// Which rings are outer rings and which holes is decided as a renderer fills
// the path (SVG 2, 13.4.2 'fill-rule'). Every ring must be an outline
// (check_outline) and no two rings may cross or share a segment
// (`Invalid_outline_error`, `rings_cross` or `rings_overlap`: the regions of
// a self-overlapping path are not rings); they may touch at points. The
// rings then nest into a containment tree (one point-in-polygon test per
// candidate pair of rings whose boxes meet). The region just inside a ring
// R, between R and the rings R contains, has the winding number w(R) = the
// sum of the orientations (+1 counter-clockwise, -1 clockwise) of R and of
// every ring containing R; the region just outside has w(parent of R), 0 at
// the top. `Fill_rule::nonzero` fills a region when its winding number is
// not zero, `Fill_rule::evenodd` when the number of rings around it (R's
// depth, R included) is odd. A ring with the inside filled and the outside
// not is an outer ring; with the outside filled and the inside not, a hole
// of the nearest outer ring around it; with both sides filled or both
// unfilled it is no boundary and is dropped (a same-direction ring inside
// another under nonzero, say). The same data thus gives different holes
// under the two rules: two concentric counter-clockwise squares are one
// square under nonzero and a square with a square hole under evenodd.
//
// The y axis: coordinates are taken as written (no flip, as the other SVG
// readers), and orientations are measured in them with y up, as in WKT. A
// winding number only changes sign under a flip, so the rings kept do not
// depend on it; the result's outer rings are counter-clockwise in the
// coordinates as written (clockwise as an SVG viewer, y down, draws them),
// holes clockwise, each ring's vertex 0 kept first. The result is validated
// by `check_multipolygon`.
//
// `read_svg_multipolygon` reads an SVG document: its first `path` element,
// as read_svg_polygon finds it, with the `transform` attributes around it
// applied. Its fill rule, unless the caller gives one, is the `fill-rule`
// of the path, as an attribute or a `style` declaration (`style` wins), or
// else inherited from the innermost element around it that declares one, or
// else nonzero, the SVG default; `inherit` defers to the element around. Any
// other value is a `Parse_error` at it.
//
// Kernel requirements: `K::Point_2` constructible from two doubles, and
// those of check_multipolygon.
#ifndef FUZZYMORPH_IO_READ_SVG_PATH_MULTIPOLYGON_H
#define FUZZYMORPH_IO_READ_SVG_PATH_MULTIPOLYGON_H

#include <fuzzymorph/io/fill_rule.h>
#include <fuzzymorph/curve/Curved_outline_2.h>
#include <fuzzymorph/curve/flatten_curve.h>
#include <fuzzymorph/exceptions.h>
#include <fuzzymorph/io/internal/ring_input.h>
#include <fuzzymorph/io/internal/svg_path_parser.h>
#include <fuzzymorph/polygon/Multipolygon_with_holes_2.h>
#include <fuzzymorph/polygon/check_multipolygon.h>
#include <fuzzymorph/polygon/check_outline.h>
#include <fuzzymorph/polygon/normalize_outline.h>

#include <CGAL/Polygon_2.h>
#include <CGAL/Polygon_with_holes_2.h>
#include <CGAL/box_intersection_d.h>

#include <algorithm>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace fuzzymorph {

namespace internal {

/// The rings of the subpaths (see the file comment), each with its subpath index.
inline std::vector<std::pair<std::size_t, Plain_ring>> svg_subpath_rings(const Svg_path& path,
                                                                         const Flattening_options& flattening) {
  std::vector<std::pair<std::size_t, Plain_ring>> rings;
  // One tolerance for all: the size of the whole path, so that a small hole
  // is flattened as finely as the outline around it.
  Curved_outline_2 all;
  bool curved = false;
  for (const Svg_subpath& subpath : path)
    for (const Svg_segment& s : subpath.segments) {
      if (s.segment.is_degenerate()) continue;
      all.segments.push_back(s.segment);
      curved = curved || s.segment.kind() != Segment_kind::line;
    }
  Flattening_options options = flattening;
  if (curved) {
    check_curve_range(all);
    options.tolerance = flattening_tolerance(all, flattening);
  }
  for (std::size_t index = 0; index < path.size(); ++index) {
    const Svg_subpath& subpath = path[index];
    Curved_outline_2 outline;
    bool has_curve = false;
    for (const Svg_segment& s : subpath.segments) {
      if (s.segment.is_degenerate()) continue;
      outline.segments.push_back(s.segment);
      has_curve = has_curve || s.segment.kind() != Segment_kind::line;
    }
    if (outline.segments.empty()) continue;
    Plain_ring ring;
    if (!has_curve) {
      ring.push_back(subpath.start);
      for (const Svg_segment& s : subpath.segments) ring.push_back(s.segment.end());
    } else {
      const Plane_point& last = outline.segments.back().end();
      if (last != subpath.start) outline.segments.push_back(Curve_segment::line(last, subpath.start));
      ring = flatten_curve(outline, options).points;
    }
    rings.emplace_back(index, std::move(ring));
  }
  return rings;
}

/// The multipolygon the fill rule makes of `path` (see the file comment).
template <class K>
Multipolygon_with_holes_2<K> svg_multipolygon_of(const Svg_path& path, Fill_rule rule,
                                                 const Flattening_options& flattening) {
  using P = Predicate_kernel<K>;
  const auto subpath_rings = svg_subpath_rings(path, flattening);
  if (subpath_rings.empty())
    throw Invalid_outline_error(Outline_defect::too_few_vertices,
                                "the SVG path data has no subpath with a segment of non-zero length");
  std::vector<CGAL::Polygon_2<K>> polygons;
  std::vector<Checked_ring<P>> rings;
  for (const auto& [index, plain] : subpath_rings) {
    polygons.push_back(polygon_of_ring<K>(plain));
    const std::string name = "subpath " + std::to_string(index);
    const Outline_check check = check_outline(polygons.back());
    if (!check.is_valid()) throw Invalid_outline_error(check.defect, name + ": " + check.reason);
    rings.push_back(make_checked_ring<K>(polygons.back(), 0, 0, name));
  }
  std::vector<Ring_touch<P>> touches;
  if (const auto defect = find_ring_contacts(rings, touches))
    throw Invalid_outline_error(defect->defect,
                                defect->reason + " (the rings of a path filled by a fill rule must not cross)");
  // The containment tree: for each ring, the rings around it.
  const std::size_t n = rings.size();
  std::vector<std::vector<std::size_t>> around(n);
  using Box = CGAL::Box_intersection_d::Box_with_info_d<double, 2, std::size_t>;
  std::vector<Box> boxes;
  for (std::size_t r = 0; r < n; ++r) boxes.emplace_back(rings[r].box, r);
  CGAL::box_self_intersection_d(boxes.begin(), boxes.end(), [&](const Box& a, const Box& b) {
    const std::size_t r = a.info(), s = b.info();
    if (ring_inside(rings[r], rings[s])) around[r].push_back(s);
    else if (ring_inside(rings[s], rings[r])) around[s].push_back(r);
  });
  // Containment nests (no crossings): the parent is the container one level up.
  std::vector<std::size_t> order(n);
  for (std::size_t r = 0; r < n; ++r) order[r] = r;
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return std::pair(around[a].size(), a) < std::pair(around[b].size(), b);
  });
  constexpr std::size_t none = static_cast<std::size_t>(-1);
  std::vector<std::size_t> parent(n, none);
  std::vector<long> winding(n, 0);
  std::vector<bool> filled_inside(n), filled_outside(n);
  const auto filled = [rule](long w, std::size_t depth) { return rule == Fill_rule::nonzero ? w != 0 : depth % 2 == 1; };
  for (std::size_t r : order) {
    for (std::size_t s : around[r])
      if (around[s].size() + 1 == around[r].size()) parent[r] = s;
    const long orientation = outline_orientation(polygons[r]) == CGAL::COUNTERCLOCKWISE ? 1 : -1;
    const long outside = parent[r] == none ? 0 : winding[parent[r]];
    winding[r] = outside + orientation;
    filled_inside[r] = filled(winding[r], around[r].size() + 1);
    filled_outside[r] = filled(outside, around[r].size());
  }
  // Outer rings in the order written, each with the holes whose nearest kept ring around is it.
  Multipolygon_with_holes_2<K> multipolygon;
  std::vector<std::size_t> part_of(n, none);
  for (std::size_t r = 0; r < n; ++r) {
    if (!filled_inside[r] || filled_outside[r]) continue;
    part_of[r] = multipolygon.number_of_polygons_with_holes();
    multipolygon.add_polygon(polygons[r]);
  }
  for (std::size_t r = 0; r < n; ++r) {
    if (filled_inside[r] || !filled_outside[r]) continue;
    std::size_t shell = parent[r];
    while (shell != none && part_of[shell] == none) shell = parent[shell];
    // The region outside r is filled, so a kept ring around it is an outer
    // ring; none would mean the unbounded region is filled, which it is not.
    if (shell == none) continue;
    multipolygon.polygons_with_holes()[part_of[shell]].add_hole(polygons[r]);
  }
  return validated_multipolygon(std::move(multipolygon));
}

/// The fill rule a document declares for its first path (see the file
/// comment); none when it declares none.
inline std::optional<Fill_rule> svg_declared_fill_rule(std::string_view document, const Svg_path_location& location) {
  const Svg_text text(document);
  for (std::size_t k = location.fill_rules.size(); k-- > 0;) {
    const auto [begin, end] = location.fill_rules[k];
    const std::string_view value = document.substr(begin, end - begin);
    if (value == "nonzero") return Fill_rule::nonzero;
    if (value == "evenodd") return Fill_rule::evenodd;
    if (value == "inherit") continue;
    text.fail_at(begin, "a fill-rule of nonzero, evenodd or inherit, found '" + abbreviate_input(value) + "'");
  }
  return std::nullopt;
}

template <class K>
Multipolygon_with_holes_2<K> svg_document_multipolygon(std::string_view document, std::optional<Fill_rule> rule,
                                                       const Flattening_options& flattening) {
  const Svg_document_path found = parse_svg_document(document);
  if (!rule) rule = svg_declared_fill_rule(document, found.location);
  return svg_multipolygon_of<K>(found.path, rule.value_or(Fill_rule::nonzero), flattening);
}

}  // namespace internal

/// Reads SVG path data (see the file comment); a leading byte order mark is
/// skipped. Throws `Parse_error` on malformed data, `Invalid_outline_error`
/// for rings that are not outlines, cross or share a segment, or make an
/// invalid multipolygon, `Invalid_argument_error` for a bad flattening
/// tolerance.
template <class Kernel>
Multipolygon_with_holes_2<Kernel> read_svg_path_multipolygon(std::string_view path_data,
                                                             Fill_rule fill_rule = Fill_rule::nonzero,
                                                             const Flattening_options& flattening = {}) {
  return internal::svg_multipolygon_of<Kernel>(internal::parse_svg_path_data(path_data), fill_rule, flattening);
}

/// Reads the first `path` element of an SVG document, by `fill_rule` or,
/// without one, the rule the document declares for it (nonzero by default).
/// Errors as `read_svg_path_multipolygon`, with positions in `document`.
template <class Kernel>
Multipolygon_with_holes_2<Kernel> read_svg_multipolygon(std::string_view document,
                                                        std::optional<Fill_rule> fill_rule = std::nullopt,
                                                        const Flattening_options& flattening = {}) {
  return internal::svg_document_multipolygon<Kernel>(document, fill_rule, flattening);
}

/// Reads the file at `path`: an SVG document when its first non-space
/// character is '<' (`read_svg_multipolygon`), bare path data otherwise (by
/// `fill_rule`, nonzero without one).
template <class Kernel>
Multipolygon_with_holes_2<Kernel> read_svg_path_multipolygon_file(const std::string& path,
                                                                  std::optional<Fill_rule> fill_rule = std::nullopt,
                                                                  const Flattening_options& flattening = {}) {
  const std::string text = internal::read_text_file(path);
  if (internal::svg_text_is_document(text)) return read_svg_multipolygon<Kernel>(text, fill_rule, flattening);
  return read_svg_path_multipolygon<Kernel>(text, fill_rule.value_or(Fill_rule::nonzero), flattening);
}

}  // namespace fuzzymorph

#endif  // FUZZYMORPH_IO_READ_SVG_PATH_MULTIPOLYGON_H
