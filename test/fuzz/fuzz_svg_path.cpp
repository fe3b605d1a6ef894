// Fuzz target: bytes -> the SVG readers, as bare path data and as a document:
// read_svg_path_polygon / read_svg_polygon -> check_outline, and
// read_svg_path_curve / read_svg_curve -> flatten_curve, and the
// multipolygon readers (both fill rules) -> check_multipolygon. Flattening is capped
// at 20,000 points: beyond that the library must refuse (an
// Invalid_argument_error), never allocate without end. A curve that flattens
// to at most 2,000 points is also morphed into a circle (Curve_morpher_2):
// key points, pairing and in-betweens on curves as written, not only on
// polygons as the pipeline target makes them.
#include "fuzz_support.h"
#include "fuzz_targets.h"

#include <fuzzymorph/curve/Curve_morpher_2.h>
#include <fuzzymorph/curve/flatten_curve.h>
#include <fuzzymorph/io/read_svg_path_curve.h>
#include <fuzzymorph/io/read_svg_path_multipolygon.h>
#include <fuzzymorph/io/read_svg_path_polygon.h>
#include <fuzzymorph/polygon/check_multipolygon.h>
#include <fuzzymorph/polygon/check_outline.h>

#include <cmath>
#include <cstddef>
#include <cstdint>

using namespace fuzzymorph;
using fuzz::Epick;

namespace {

/// The circle of radius 100 as two arcs.
const Curved_outline_2& circle() {
  static const Curved_outline_2 outline =
      read_svg_path_curve("M 100 0 A 100 100 0 0 1 -100 0 A 100 100 0 0 1 100 0 Z").outline;
  return outline;
}

void check_polygon(const CGAL::Polygon_2<Epick>& polygon) {
  const Outline_check check = check_outline(polygon);
  FUZZ_CHECK(check.is_valid() == check.reason.empty());
}

void check_curve(const Svg_curve& curve) {
  const auto& segments = curve.outline.segments;
  FUZZ_CHECK(!segments.empty());
  // The reader promises a closed chain of segments.
  for (std::size_t k = 0; k < segments.size(); ++k)
    FUZZ_CHECK(segments[k].end() == segments[(k + 1) % segments.size()].start());
  Flattening_options options;
  options.max_points = 20000;
  const Flattened_curve flat = flatten_curve(curve.outline, options);
  FUZZ_CHECK(flat.points.size() == flat.locations.size());
  FUZZ_CHECK(flat.points.size() >= segments.size() && flat.points.size() <= options.max_points);
  for (const Plane_point& p : flat.points) FUZZ_CHECK(std::isfinite(p[0]) && std::isfinite(p[1]));
  if (flat.points.size() > 2000) return;

  Curve_morph_options morph_options;
  morph_options.flattening = options;
  const Curve_morpher_2<Epick> morph(curve.outline, circle(), morph_options);
  for (const double t : {0.0, 0.5, 1.0})
    for (const auto& p : morph.polygon_at(t)) FUZZ_CHECK(std::isfinite(p.x()) && std::isfinite(p.y()));
}

/// A multipolygon the reader returns is one the check accepts, with a part.
void check_multi(const Multipolygon_with_holes_2<Epick>& multipolygon) {
  FUZZ_CHECK(multipolygon.number_of_polygons_with_holes() >= 1);
  FUZZ_CHECK(check_multipolygon(multipolygon).is_valid());
}

Flattening_options capped_flattening() {
  Flattening_options options;
  options.max_points = 20000;
  return options;
}

}  // namespace

int fuzz_svg_path(const std::uint8_t* data, std::size_t size) {
  const auto text = fuzz::text_of(data, size);
  fuzz::expecting_errors(text, [&] { check_polygon(read_svg_path_polygon<Epick>(text)); });
  fuzz::expecting_errors(text, [&] { check_polygon(read_svg_polygon<Epick>(text)); });
  fuzz::expecting_errors(text, [&] { check_curve(read_svg_path_curve(text)); });
  fuzz::expecting_errors(text, [&] { check_curve(read_svg_curve(text)); });
  for (const Fill_rule rule : {Fill_rule::nonzero, Fill_rule::evenodd})
    fuzz::expecting_errors(text, [&] { check_multi(read_svg_path_multipolygon<Epick>(text, rule, capped_flattening())); });
  fuzz::expecting_errors(text, [&] { check_multi(read_svg_multipolygon<Epick>(text, std::nullopt, capped_flattening())); });
  return 0;
}
