// Outlines with holes and several parts: the multipolygon readers (WKT,
// GeoJSON, SVG with its fill rules), check_multipolygon's OGC rules, and
// the real multipolygons of test/data/multi.
#include "test_support.h"

#include <fuzzymorph/exceptions.h>
#include <fuzzymorph/io/read_geojson_multipolygon.h>
#include <fuzzymorph/io/read_geojson_polygon.h>
#include <fuzzymorph/io/read_multipolygon_outline.h>
#include <fuzzymorph/io/read_svg_path_multipolygon.h>
#include <fuzzymorph/io/read_wkt_multipolygon.h>
#include <fuzzymorph/io/read_wkt_polygon.h>
#include <fuzzymorph/polygon/Multipolygon_with_holes_2.h>
#include <fuzzymorph/polygon/check_multipolygon.h>

#include <boost/test/unit_test.hpp>

#include <chrono>
#include <cmath>
#include <cstddef>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

using namespace fuzzymorph;
using namespace fuzzymorph::test;

namespace {

/// Parts and holes in all.
template <class K>
std::pair<std::size_t, std::size_t> counts(const Multipolygon_with_holes_2<K>& multipolygon) {
  std::size_t holes = 0;
  for (const auto& polygon : multipolygon) holes += polygon.number_of_holes();
  return {multipolygon.number_of_polygons_with_holes(), holes};
}

template <class K>
const CGAL::Polygon_2<K>& hole(const Multipolygon_with_holes_2<K>& multipolygon, std::size_t part, std::size_t k) {
  auto it = multipolygon.polygons_with_holes()[part].holes_begin();
  std::advance(it, static_cast<std::ptrdiff_t>(k));
  return *it;
}

/// Every shell counter-clockwise, every hole clockwise (the sign of the area
/// in double, far from zero here; Polygon_2::orientation() refuses repeated vertices).
template <class K>
bool oriented(const Multipolygon_with_holes_2<K>& multipolygon) {
  const auto sign = [](const auto& ring) { return CGAL::sign(to_polygon<Epick>(ring_of(ring)).area()); };
  for (const auto& polygon : multipolygon) {
    if (sign(polygon.outer_boundary()) != CGAL::POSITIVE) return false;
    for (auto h = polygon.holes_begin(); h != polygon.holes_end(); ++h)
      if (sign(*h) != CGAL::NEGATIVE) return false;
  }
  return true;
}

/// The Invalid_outline_error that `read` raises (fails the test if none).
Invalid_outline_error invalid_outline_of(const std::function<void()>& read, const std::string& label) {
  try {
    read();
  } catch (const Invalid_outline_error& e) {
    return e;
  }
  BOOST_FAIL("no Invalid_outline_error for: " << label);
  return Invalid_outline_error(Outline_defect::none, "");
}

/// An axis-parallel rectangle, counter-clockwise or clockwise.
template <class K>
CGAL::Polygon_2<K> box(double x0, double y0, double x1, double y1, bool counterclockwise = true) {
  Ring ring = counterclockwise ? Ring{{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}} : Ring{{x0, y0}, {x0, y1}, {x1, y1}, {x1, y0}};
  return to_polygon<K>(ring);
}

template <class K>
Multipolygon_with_holes_2<K> one_part(const CGAL::Polygon_2<K>& shell, const std::vector<CGAL::Polygon_2<K>>& holes = {}) {
  CGAL::Polygon_with_holes_2<K> polygon(shell);
  for (const auto& h : holes) polygon.add_hole(h);
  return Multipolygon_with_holes_2<K>(polygon);
}

/// A ring of `n` vertices around (cx, cy) of radius about r, wavy (so not
/// convex), as WKT "(x y, ..., x y)" closed.
std::string wavy_ring_wkt(int n, double r, double cx, double cy, bool counterclockwise, double wave = 0.02) {
  std::ostringstream text;
  text.precision(17);
  text << "(";
  for (int k = 0; k <= n; ++k) {
    const int j = k == n ? 0 : k;
    const double a = 2 * M_PI * (counterclockwise ? j : -j) / n;
    const double radius = r * (1 + wave * std::sin(37.0 * a));
    text << (k ? ", " : "") << cx + radius * std::cos(a) << " " << cy + radius * std::sin(a);
  }
  text << ")";
  return text.str();
}

std::string read_file(const std::string& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

const char* const two_squares = "M0 0 H10 V10 H0 Z M2 2 H8 V8 H2 Z";  // both counter-clockwise (y up)

}  // namespace

BOOST_AUTO_TEST_SUITE(multipolygon_readers)

BOOST_AUTO_TEST_CASE_TEMPLATE(wkt_reads_holes_and_parts_with_exact_coordinates, K, Kernels) {
  const auto polygon = read_wkt_multipolygon<K>(
      "POLYGON ((0 0, 10 0, 10 10, 0 10, 0 0), (2 2, 2 4, 4 4, 4 2, 2 2), (6 6, 6 8, 8 8, 8 6, 6 6))");
  BOOST_TEST((counts(polygon) == std::pair<std::size_t, std::size_t>(1, 2)));
  BOOST_TEST((ring_of(hole(polygon, 0, 1)) == Ring{{6, 6}, {6, 8}, {8, 8}, {8, 6}}));

  const auto parts = read_wkt_multipolygon<K>(
      "MULTIPOLYGON (((0 0, 10 0, 10 10, 0 10, 0 0), (2 2, 2 8, 8 8, 8 2, 2 2)), ((3 3, 7 3, 7 7, 3 7, 3 3)),"
      " ((20 0, 21.5 0, 21.5 1e-3, 20 0)))");
  BOOST_TEST((counts(parts) == std::pair<std::size_t, std::size_t>(3, 1)));
  BOOST_TEST((ring_of(parts.polygons_with_holes()[1].outer_boundary()) == Ring{{3, 3}, {7, 3}, {7, 7}, {3, 7}}));
  BOOST_TEST((ring_of(parts.polygons_with_holes()[2].outer_boundary()) == Ring{{20, 0}, {21.5, 0}, {21.5, 1e-3}}));
}

BOOST_AUTO_TEST_CASE_TEMPLATE(wkt_keeps_the_polygon_readers_tolerance, K, Kernels) {
  Outline_metadata metadata;
  const auto m = read_wkt_multipolygon<K>(
      "\xEF\xBB\xBFSRID=4326;multipolygonZM (((0 0 1 2, 4 0 1 2, 4 4 1 2, 0 0 1 2)), ((5 5 1 2, 6 5 1 2, 6 6 1 2, 5 5 1 2)))",
      &metadata);
  BOOST_TEST(m.number_of_polygons_with_holes() == 2u);
  BOOST_TEST(metadata.had_z);
  BOOST_TEST(metadata.had_m);
  BOOST_TEST(metadata.srid.value_or(0) == 4326);
  // The parse errors are the polygon reader's, at the same positions.
  try {
    read_wkt_multipolygon<K>("MULTIPOLYGON (((0 0, 1 0, 1 1, 0 0)),\n ((5 5, 6 5, 6 6, 5 6)))");
    BOOST_FAIL("an open ring was read");
  } catch (const Parse_error& e) {
    BOOST_TEST(e.line() == 2u);
    BOOST_TEST(contains(e.reason(), "the ring is not closed"));
  }
  try {
    read_wkt_multipolygon<K>("MULTIPOLYGON (((0 0, 1 0, 1 1, 0 0)) x");
    BOOST_FAIL("text after a polygon was read");
  } catch (const Parse_error& e) {
    BOOST_TEST(e.column() == 38u);
    BOOST_TEST(e.reason() == "expected ',' or ')' after a polygon of the MULTIPOLYGON");
  }
  BOOST_CHECK_THROW(read_wkt_multipolygon<K>("MULTIPOLYGON EMPTY"), Parse_error);
}

BOOST_AUTO_TEST_CASE(the_polygon_readers_still_refuse_holes_and_parts) {
  const auto holes = invalid_outline_of(
      [] { read_wkt_polygon<Epick>("POLYGON ((0 0, 10 0, 10 10, 0 0), (1 0.5, 2 0.5, 2 1, 1 0.5))"); }, "wkt hole");
  BOOST_TEST((holes.defect() == Outline_defect::has_holes));
  BOOST_TEST(contains(holes.what(), "1 interior ring(s)"));
  try {
    read_wkt_polygon<Epick>("MULTIPOLYGON (((0 0, 1 0, 1 1, 0 0)), ((5 5, 6 5, 6 6, 5 5)))");
    BOOST_FAIL("two parts were read as a polygon");
  } catch (const Parse_error& e) {
    BOOST_TEST(e.reason() == "expected a MULTIPOLYGON with one part (this one has more; pass the part to morph)");
    BOOST_TEST(e.column() == 37u);
  }
  try {
    read_geojson_polygon<Epick>(R"({"type":"MultiPolygon","coordinates":[[[[0,0],[1,0],[1,1],[0,0]]],[[[5,5],[6,5],[6,6],[5,5]]]]})");
    BOOST_FAIL("two parts were read as a polygon");
  } catch (const Parse_error& e) {
    BOOST_TEST(e.reason() == "expected a MultiPolygon with one polygon at coordinates, found 2 polygons (pass the one to morph)");
  }
}

BOOST_AUTO_TEST_CASE_TEMPLATE(geojson_reads_holes_and_parts, K, Kernels) {
  const auto polygon = read_geojson_multipolygon<K>(
      R"({"type":"Polygon","coordinates":[[[0,0],[10,0],[10,10],[0,10],[0,0]],[[2,2],[2,4],[4,4],[4,2],[2,2]]]})");
  BOOST_TEST((counts(polygon) == std::pair<std::size_t, std::size_t>(1, 1)));
  BOOST_TEST((ring_of(hole(polygon, 0, 0)) == Ring{{2, 2}, {2, 4}, {4, 4}, {4, 2}}));
  Outline_metadata metadata;
  const auto feature = read_geojson_multipolygon<K>(
      R"({"type":"Feature","properties":{},"geometry":{"type":"MultiPolygon","coordinates":[
          [[[0,0,7],[1,0,7],[1,1,7],[0,0,7]]], [[[5,5,7],[6,5,7],[6,6,7],[5,5,7]]], [[[8,8,7],[9,8,7],[9,9,7],[8,8,7]]]]}})",
      Feature_selection(), &metadata);
  BOOST_TEST((counts(feature) == std::pair<std::size_t, std::size_t>(3, 0)));
  BOOST_TEST((ring_of(feature.polygons_with_holes()[2].outer_boundary()) == Ring{{8, 8}, {9, 8}, {9, 9}}));
  BOOST_TEST(metadata.had_z);
}

BOOST_AUTO_TEST_CASE(geojson_selects_the_feature_of_a_collection) {
  const std::string collection = R"({"type":"FeatureCollection","features":[
    {"type":"Feature","properties":{"name":"ring"},"geometry":{"type":"Polygon","coordinates":[
      [[0,0],[10,0],[10,10],[0,10],[0,0]],[[2,2],[2,8],[8,8],[8,2],[2,2]]]}},
    {"type":"Feature","properties":{"name":"islands"},"geometry":{"type":"MultiPolygon","coordinates":[
      [[[0,0],[1,0],[1,1],[0,0]]],[[[5,5],[6,5],[6,6],[5,5]]]]}},
    {"type":"Feature","properties":{"name":"bad"},"geometry":{"type":"Point","coordinates":[0,0]}}]})";
  BOOST_TEST((counts(read_geojson_multipolygon<Epick>(collection, Feature_selection::by_index(0))) ==
              std::pair<std::size_t, std::size_t>(1, 1)));
  BOOST_TEST((counts(read_geojson_multipolygon<Epick>(collection, Feature_selection::by_property("name", "islands"))) ==
              std::pair<std::size_t, std::size_t>(2, 0)));
  try {
    read_geojson_multipolygon<Epick>(collection);
    BOOST_FAIL("no selection in a collection of three was accepted");
  } catch (const Feature_selection_error& e) {
    BOOST_TEST((e.reason() == Feature_selection_error::Reason::none_given));
    BOOST_TEST(e.feature_count() == 3u);
  }
  try {
    read_geojson_multipolygon<Epick>(collection, Feature_selection::by_index(2));
    BOOST_FAIL("a Point was read");
  } catch (const Parse_error& e) {
    BOOST_TEST(contains(e.reason(), "features[2].geometry"));
  }
}

BOOST_AUTO_TEST_CASE_TEMPLATE(svg_fill_rules_give_different_holes_for_the_same_data, K, Kernels) {
  // Two counter-clockwise squares: nonzero fills the inner one (winding 2), evenodd does not.
  const auto nonzero = read_svg_path_multipolygon<K>(two_squares, Fill_rule::nonzero);
  const auto evenodd = read_svg_path_multipolygon<K>(two_squares, Fill_rule::evenodd);
  BOOST_TEST((counts(nonzero) == std::pair<std::size_t, std::size_t>(1, 0)));
  BOOST_TEST((counts(evenodd) == std::pair<std::size_t, std::size_t>(1, 1)));
  BOOST_TEST((ring_of(nonzero.polygons_with_holes()[0].outer_boundary()) == Ring{{0, 0}, {10, 0}, {10, 10}, {0, 10}}));
  // The hole is reversed to clockwise, vertex 0 kept.
  BOOST_TEST((ring_of(hole(evenodd, 0, 0)) == Ring{{2, 2}, {2, 8}, {8, 8}, {8, 2}}));
  BOOST_TEST(oriented(evenodd));
  // The inner square drawn the other way is a hole under both rules.
  const char* opposite = "M0 0 H10 V10 H0 Z M2 2 V8 H8 V2 Z";
  BOOST_TEST(counts(read_svg_path_multipolygon<K>(opposite, Fill_rule::nonzero)).second == 1u);
  BOOST_TEST(counts(read_svg_path_multipolygon<K>(opposite, Fill_rule::evenodd)).second == 1u);
  // Three nested squares, all counter-clockwise: nonzero one square; evenodd
  // a square with a hole and an island in it.
  const char* three = "M0 0 H10 V10 H0 Z M1 1 H9 V9 H1 Z M2 2 H8 V8 H2 Z";
  BOOST_TEST((counts(read_svg_path_multipolygon<K>(three, Fill_rule::nonzero)) == std::pair<std::size_t, std::size_t>(1, 0)));
  const auto island = read_svg_path_multipolygon<K>(three, Fill_rule::evenodd);
  BOOST_TEST((counts(island) == std::pair<std::size_t, std::size_t>(2, 1)));
  BOOST_TEST((ring_of(island.polygons_with_holes()[1].outer_boundary()) == Ring{{2, 2}, {8, 2}, {8, 8}, {2, 8}}));
  // Same, with the middle square clockwise: winding 1, 0, 1 -> both rules agree.
  const char* alternating = "M0 0 H10 V10 H0 Z M1 1 V9 H9 V1 Z M2 2 H8 V8 H2 Z";
  BOOST_TEST((counts(read_svg_path_multipolygon<K>(alternating, Fill_rule::nonzero)) ==
              std::pair<std::size_t, std::size_t>(2, 1)));
  // Clockwise outer (as drawn y down): the same sets, oriented.
  const auto flipped = read_svg_path_multipolygon<K>("M0 0 V10 H10 V0 Z M2 2 V8 H8 V2 Z", Fill_rule::nonzero);
  BOOST_TEST((counts(flipped) == std::pair<std::size_t, std::size_t>(1, 0)));
  BOOST_TEST(oriented(flipped));
}

BOOST_AUTO_TEST_CASE(svg_documents_declare_the_fill_rule) {
  const auto holes = [](const std::string& document, std::optional<Fill_rule> rule = std::nullopt) {
    return counts(read_svg_multipolygon<Epick>(document, rule)).second;
  };
  const std::string d = std::string("d='") + two_squares + "'";
  BOOST_TEST(holes("<svg><path " + d + "/></svg>") == 0u);                         // nonzero, the default
  BOOST_TEST(holes("<svg><path fill-rule='evenodd' " + d + "/></svg>") == 1u);     // attribute
  BOOST_TEST(holes("<svg><path style='fill:red; fill-rule : evenodd' " + d + "/></svg>") == 1u);
  BOOST_TEST(holes("<svg><path fill-rule='evenodd' style='fill-rule:nonzero' " + d + "/></svg>") == 0u);
  BOOST_TEST(holes("<svg><g fill-rule='evenodd'><g><path " + d + "/></g></g></svg>") == 1u);  // inherited
  BOOST_TEST(holes("<svg><g fill-rule='evenodd'><path fill-rule='nonzero' " + d + "/></g></svg>") == 0u);
  BOOST_TEST(holes("<svg><g fill-rule='evenodd'><path fill-rule='inherit' " + d + "/></g></svg>") == 1u);
  BOOST_TEST(holes("<svg><path fill-rule='evenodd' " + d + "/></svg>", Fill_rule::nonzero) == 0u);  // the caller's
  // The first path only; the transform applies.
  const auto moved = read_svg_multipolygon<Epick>("<svg><g transform='translate(100 0)'><path fill-rule='evenodd' " + d +
                                                  "/></g><path d='M0 0 H1 V1 Z'/></svg>");
  BOOST_TEST((counts(moved) == std::pair<std::size_t, std::size_t>(1, 1)));
  BOOST_TEST((ring_of(moved.polygons_with_holes()[0].outer_boundary())[0] == std::array<double, 2>{100, 0}));
  try {
    read_svg_multipolygon<Epick>("<svg>\n<path fill-rule='odd' " + d + "/></svg>");
    BOOST_FAIL("an unknown fill rule was read");
  } catch (const Parse_error& e) {
    BOOST_TEST(e.line() == 2u);
    BOOST_TEST(e.column() == 18u);
    BOOST_TEST(contains(e.reason(), "found 'odd'"));
  }
}

BOOST_AUTO_TEST_CASE_TEMPLATE(svg_curved_subpaths_are_flattened, K, Kernels) {
  // A square with a circular hole of radius 20 (two arcs, clockwise in y up)
  // and a circle of cubic quarters (counter-clockwise) as a second part.
  const std::string data =
      "M0 0 H100 V100 H0 Z M50 30 A20 20 0 1 0 50 70 A20 20 0 1 0 50 30 Z "
      "M210 200 C210 205.523 205.523 210 200 210 C194.477 210 190 205.523 190 200 "
      "C190 194.477 194.477 190 200 190 C205.523 190 210 194.477 210 200 Z";
  const auto m = read_svg_path_multipolygon<K>(data, Fill_rule::nonzero);
  BOOST_TEST((counts(m) == std::pair<std::size_t, std::size_t>(2, 1)));
  BOOST_TEST(oriented(m));
  const Ring circle = ring_of(hole(m, 0, 0));
  BOOST_TEST(circle.size() > 16u);
  BOOST_TEST((circle[0] == std::array<double, 2>{50, 30}));
  // Within the tolerance: 1e-3 of the whole path's diagonal.
  const double tolerance = 1e-3 * std::hypot(210.0, 210.0);
  for (const auto& p : circle) BOOST_TEST(std::abs(std::hypot(p[0] - 50, p[1] - 50) - 20) <= tolerance);
  const Ring dot = ring_of(m.polygons_with_holes()[1].outer_boundary());
  BOOST_TEST(dot.size() > 8u);
  for (const auto& p : dot) BOOST_TEST(std::abs(std::hypot(p[0] - 200, p[1] - 200) - 10) <= 0.01);
  // The same under evenodd: the circle is a hole either way.
  BOOST_TEST(counts(read_svg_path_multipolygon<K>(data, Fill_rule::evenodd)).second == 1u);
}

BOOST_AUTO_TEST_CASE(svg_crossing_or_touching_subpaths_are_refused) {
  const auto crossing = invalid_outline_of(
      [] { read_svg_path_multipolygon<Epick>("M0 0 H10 V10 H0 Z M5 5 H15 V15 H5 Z"); }, "crossing");
  BOOST_TEST((crossing.defect() == Outline_defect::rings_cross));
  BOOST_TEST(contains(crossing.what(), "subpath 0 (edge 1-2) and subpath 1 (edge 0-1) cross at (10, 5)"));
  const auto shared = invalid_outline_of(
      [] { read_svg_path_multipolygon<Epick>("M0 0 H10 V10 H0 Z M10 0 H20 V10 H10 Z"); }, "shared edge");
  BOOST_TEST((shared.defect() == Outline_defect::rings_overlap));
  // A lone moveto paints nothing; a bowtie subpath is named by its number.
  BOOST_TEST(read_svg_path_multipolygon<Epick>("M0 0 H10 V10 H0 Z M50 50").number_of_polygons_with_holes() == 1u);
  const auto bowtie = invalid_outline_of(
      [] { read_svg_path_multipolygon<Epick>("M0 0 H10 V10 H0 Z M20 0 L30 10 L30 0 L20 10 Z"); }, "bowtie");
  BOOST_TEST((bowtie.defect() == Outline_defect::not_simple));
  BOOST_TEST(contains(bowtie.what(), "subpath 1: the ring is not simple"));
}

BOOST_AUTO_TEST_CASE_TEMPLATE(one_call_reads_every_format, K, Kernels) {
  const std::pair<std::size_t, std::size_t> expected(2, 1);
  BOOST_TEST((counts(read_multipolygon_outline<K>(
                  "MULTIPOLYGON (((0 0, 10 0, 10 10, 0 10, 0 0), (2 2, 2 8, 8 8, 8 2, 2 2)), ((20 0, 21 0, 21 1, 20 0)))",
                  Outline_format::wkt)) == expected));
  BOOST_TEST((counts(read_multipolygon_outline<K>(
                  R"({"type":"MultiPolygon","coordinates":[[[[0,0],[10,0],[10,10],[0,10],[0,0]],[[2,2],[2,8],[8,8],[8,2],[2,2]]],[[[20,0],[21,0],[21,1],[20,0]]]]})",
                  Outline_format::geojson)) == expected));
  const std::string data = std::string(two_squares) + " M20 0 L21 0 L21 1 Z";
  BOOST_TEST((counts(read_multipolygon_outline<K>(data, Outline_format::svg_path, Feature_selection(), nullptr,
                                                  Fill_rule::evenodd)) == expected));
  BOOST_TEST((counts(read_multipolygon_outline<K>("<svg><path fill-rule='evenodd' d='" + data + "'/></svg>",
                                                  Outline_format::svg)) == expected));
  Outline_metadata metadata;
  const auto file = read_multipolygon_outline_file<K>(data_path("multi/glyph_sans_P.wkt"), std::nullopt,
                                                      Feature_selection(), &metadata);
  BOOST_TEST((counts(file) == std::pair<std::size_t, std::size_t>(1, 1)));
  BOOST_TEST(!metadata.had_z);
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(multipolygon_validity)

BOOST_AUTO_TEST_CASE_TEMPLATE(each_ogc_defect_is_found_with_its_reason, K, Kernels) {
  struct Case {
    const char* label;
    Multipolygon_with_holes_2<K> multipolygon;
    Outline_defect defect;
    std::size_t part, ring, other_part, other_ring;
    const char* reason;
  };
  const auto two_parts = [](const CGAL::Polygon_2<K>& a, const CGAL::Polygon_2<K>& b) {
    Multipolygon_with_holes_2<K> m;
    m.add_polygon(a);
    m.add_polygon(b);
    return m;
  };
  const std::vector<Case> cases{
      {"hole outside its shell", one_part(box<K>(0, 0, 10, 10), {box<K>(12, 2, 14, 4, false)}),
       Outline_defect::hole_outside_shell, 0, 1, 0, 0,
       "part 0's hole 0 is not inside part 0's outer ring (its vertex 0 (12, 2) lies outside)"},
      {"crossing holes", one_part(box<K>(0, 0, 10, 10), {box<K>(2, 2, 6, 6, false), box<K>(5, 5, 8, 8, false)}),
       Outline_defect::rings_cross, 0, 1, 0, 2,
       "part 0's hole 0 (edge 1-2) and part 0's hole 1 (edge 0-1) cross at (5, 6)"},
      {"nested holes", one_part(box<K>(0, 0, 10, 10), {box<K>(2, 2, 8, 8, false), box<K>(3, 3, 4, 4, false)}),
       Outline_defect::nested_holes, 0, 2, 0, 1, "part 0's hole 1 lies inside part 0's hole 0 (its vertex 0 (3, 3))"},
      {"parts overlapping", two_parts(box<K>(0, 0, 10, 10), box<K>(5, 5, 20, 20)), Outline_defect::rings_cross, 0, 0,
       1, 0, "part 0's outer ring (edge 1-2) and part 1's outer ring (edge 0-1) cross at (10, 5)"},
      {"a part inside another, not in a hole", two_parts(box<K>(0, 0, 10, 10), box<K>(2, 2, 3, 3)),
       Outline_defect::parts_overlap, 1, 0, 0, 0, "part 1 lies inside part 0 and not in one of its holes"},
      {"a part covering another's hole",
       [&] {
         auto m = one_part(box<K>(0, 0, 10, 10), {box<K>(4, 4, 6, 6, false)});
         m.add_polygon(box<K>(3, 3, 7, 7));
         return m;
       }(),
       Outline_defect::parts_overlap, 1, 0, 0, 0, "part 1 lies inside part 0"},
      {"rings touching along a segment", two_parts(box<K>(0, 0, 10, 10), box<K>(10, 2, 20, 8)),
       Outline_defect::rings_overlap, 0, 0, 1, 0,
       "part 0's outer ring (edge 1-2) and part 1's outer ring (edge 3-0) touch along a segment from (10, 8) to (10, 2)"},
      {"a hole sharing an edge of its shell", one_part(box<K>(0, 0, 10, 10), {box<K>(0, 2, 4, 4, false)}),
       Outline_defect::rings_overlap, 0, 0, 0, 1, "touch along a segment"},
      {"a hole touching its shell at two points",
       one_part(box<K>(0, 0, 10, 10), {to_polygon<K>(Ring{{0, 5}, {5, 8}, {10, 5}, {5, 2}})}),
       Outline_defect::disconnected_interior, 0, 0, 0, 1, "the rings of part 0 touch in a cycle (closed at (10, 5)"},
      {"a self-crossing hole", one_part(box<K>(0, 0, 10, 10), {to_polygon<K>(Ring{{2, 2}, {4, 4}, {4, 2}, {2, 4}})}),
       Outline_defect::not_simple, 0, 1, 0, 0, "part 0's hole 0: the ring is not simple"},
      {"a part through another's vertex",
       two_parts(box<K>(0, 0, 10, 10), to_polygon<K>(Ring{{10, 10}, {16, 14}, {4, 8}})), Outline_defect::rings_cross,
       0, 0, 1, 0, "cross at (10, 10), where one passes through a vertex"},
      {"no polygon", Multipolygon_with_holes_2<K>(), Outline_defect::too_few_vertices, 0, 0, 0, 0,
       "the multipolygon has no polygon"},
  };
  for (const Case& c : cases) {
    BOOST_TEST_CONTEXT(c.label) {
      const Multipolygon_check check = check_multipolygon(c.multipolygon);
      BOOST_TEST(std::string(outline_defect_name(check.defect)) == outline_defect_name(c.defect));
      BOOST_TEST(check.part == c.part);
      BOOST_TEST(check.ring == c.ring);
      BOOST_TEST(check.other_part == c.other_part);
      BOOST_TEST(check.other_ring == c.other_ring);
      BOOST_TEST(contains(check.reason, c.reason), check.reason);
      std::string reason;
      BOOST_TEST(!is_valid_multipolygon(c.multipolygon, &reason));
      BOOST_TEST(reason == check.reason);
    }
  }
  // The location: the crossing point, the vertex at fault.
  const auto crossing = check_multipolygon(cases[1].multipolygon);
  BOOST_TEST(crossing.x == 5);
  BOOST_TEST(crossing.y == 6);
  const auto outside = check_multipolygon(cases[0].multipolygon);
  BOOST_TEST(outside.x == 12);
  BOOST_TEST(outside.y == 2);
}

BOOST_AUTO_TEST_CASE_TEMPLATE(rings_may_touch_at_points, K, Kernels) {
  // A hole touching its shell at a vertex of both, and at a vertex inside an edge.
  BOOST_TEST(check_multipolygon(one_part(box<K>(0, 0, 10, 10), {to_polygon<K>(Ring{{0, 0}, {4, 6}, {6, 4}})})).is_valid());
  BOOST_TEST(check_multipolygon(one_part(box<K>(0, 0, 10, 10), {to_polygon<K>(Ring{{0, 5}, {5, 8}, {5, 2}})})).is_valid());
  // Two holes touching at a point; two parts at a corner; a part's vertex on another's edge.
  BOOST_TEST(check_multipolygon(one_part(box<K>(0, 0, 10, 10), {box<K>(2, 2, 5, 5, false), box<K>(5, 5, 8, 8, false)}))
                 .is_valid());
  Multipolygon_with_holes_2<K> corner;
  corner.add_polygon(box<K>(0, 0, 10, 10));
  corner.add_polygon(box<K>(10, 10, 20, 20));
  BOOST_TEST(check_multipolygon(corner).is_valid());
  Multipolygon_with_holes_2<K> on_edge;
  on_edge.add_polygon(box<K>(0, 0, 10, 10));
  on_edge.add_polygon(to_polygon<K>(Ring{{10, 5}, {15, 3}, {15, 7}}));
  BOOST_TEST(check_multipolygon(on_edge).is_valid());
  // A part in another's hole, touching the hole at a point; an island in a lake.
  auto lake = one_part(box<K>(0, 0, 10, 10), {box<K>(2, 2, 8, 8, false)});
  lake.add_polygon(to_polygon<K>(Ring{{2, 5}, {5, 3}, {5, 7}}));
  BOOST_TEST(check_multipolygon(lake).is_valid());
  // The same vertex on the inside of the shell's edge instead: the triangle lies in the part.
  Multipolygon_with_holes_2<K> inside;
  inside.add_polygon(box<K>(0, 0, 10, 10));
  inside.add_polygon(to_polygon<K>(Ring{{10, 5}, {5, 3}, {5, 7}}));
  BOOST_TEST(std::string(outline_defect_name(check_multipolygon(inside).defect)) == "parts_overlap");
}

BOOST_AUTO_TEST_CASE_TEMPLATE(orientation_is_normalized_keeping_vertex_zero, K, Kernels) {
  // Clockwise shell, counter-clockwise hole, as written.
  auto m = one_part(box<K>(0, 0, 10, 10, false), {box<K>(2, 2, 4, 4, true)});
  BOOST_TEST(check_multipolygon(m).is_valid());  // orientation is no defect
  normalize_orientation(m);
  BOOST_TEST((ring_of(m.polygons_with_holes()[0].outer_boundary()) == Ring{{0, 0}, {10, 0}, {10, 10}, {0, 10}}));
  BOOST_TEST((ring_of(hole(m, 0, 0)) == Ring{{2, 2}, {2, 4}, {4, 4}, {4, 2}}));
  // The readers do it: a reversed WKT polygon, with a repeated vertex (the
  // orientation of the lowest vertex's neighbours would be collinear).
  const auto read = read_wkt_multipolygon<K>("POLYGON ((0 0, 0 0, 0 10, 10 10, 10 0, 0 0), (2 2, 4 2, 4 4, 2 4, 2 2))");
  BOOST_TEST((ring_of(read.polygons_with_holes()[0].outer_boundary()) == Ring{{0, 0}, {10, 0}, {10, 10}, {0, 10}, {0, 0}}));
  BOOST_TEST(oriented(read));
}

BOOST_AUTO_TEST_CASE_TEMPLATE(readers_throw_the_reason_of_the_check, K, Kernels) {
  const std::string nested = "POLYGON ((0 0, 10 0, 10 10, 0 10, 0 0), (2 2, 2 8, 8 8, 8 2, 2 2), (3 3, 3 4, 4 4, 4 3, 3 3))";
  const auto error = invalid_outline_of([&] { read_wkt_multipolygon<K>(nested); }, "nested wkt");
  BOOST_TEST((error.defect() == Outline_defect::nested_holes));
  BOOST_TEST(std::string(error.what()) == "part 0's hole 1 lies inside part 0's hole 0 (its vertex 0 (3, 3)); the holes "
                                          "of a polygon must be disjoint");
  const auto geojson = invalid_outline_of(
      [] {
        read_geojson_multipolygon<K>(
            R"({"type":"MultiPolygon","coordinates":[[[[0,0],[10,0],[10,10],[0,10],[0,0]]],[[[2,2],[3,2],[3,3],[2,2]]]]})");
      },
      "overlapping geojson parts");
  BOOST_TEST((geojson.defect() == Outline_defect::parts_overlap));
  const auto ring = invalid_outline_of([] { read_wkt_multipolygon<K>("MULTIPOLYGON (((0 0, 1 0, 1 1, 0 0)), ((5 5, 6 6, 5 5)))"); },
                                       "two-vertex part");
  BOOST_TEST((ring.defect() == Outline_defect::too_few_vertices));
  BOOST_TEST(contains(ring.what(), "part 1's outer ring: the ring has 2 distinct vertices"));
}

BOOST_AUTO_TEST_CASE(rings_of_20000_vertices_are_checked_quickly) {
  // A wavy ring of 20,000 vertices with a hole of 20,000, and 100 islands.
  std::string wkt = "MULTIPOLYGON ((" + wavy_ring_wkt(20000, 100, 0, 0, true) + ", " +
                    wavy_ring_wkt(20000, 80, 0, 0, false) + ")";
  for (int k = 0; k < 100; ++k) wkt += ", (" + wavy_ring_wkt(200, 1, 200 + 3 * (k % 10), 3 * (k / 10), true) + ")";
  wkt += ")";
  const auto m = read_wkt_multipolygon<Epick>(wkt);
  BOOST_TEST((counts(m) == std::pair<std::size_t, std::size_t>(101, 1)));
  const auto start = std::chrono::steady_clock::now();
  const Multipolygon_check check = check_multipolygon(m);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  BOOST_TEST(check.is_valid(), check.reason);
  BOOST_TEST_MESSAGE("check_multipolygon, 60,000 vertices: " << seconds << " s");
  BOOST_TEST(seconds < 10.0);  // about 0.1 s at -O2; generous for sanitizer builds
  // A round hole of radius 99 in the wavy shell (98 to 102): they cross, found among the 40,000 edges.
  const std::string crossing =
      "POLYGON (" + wavy_ring_wkt(20000, 100, 0, 0, true) + ", " + wavy_ring_wkt(20000, 99, 0, 0, false, 0) + ")";
  const auto error = invalid_outline_of([&] { read_wkt_multipolygon<Epick>(crossing); }, "crossing hole");
  BOOST_TEST((error.defect() == Outline_defect::rings_cross));
  BOOST_TEST(contains(error.what(), "part 0's outer ring (edge "));
  BOOST_TEST(contains(error.what(), ") and part 0's hole 0 (edge "));
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(multipolygon_real_data)

BOOST_AUTO_TEST_CASE_TEMPLATE(parts_and_holes_of_every_file_match_pairs_tsv, K, Kernels) {
  // pairs.tsv gives "Np/Mh" for each file: N parts, M holes in all.
  std::istringstream table(read_file(data_path("multi/pairs.tsv")));
  std::string line;
  std::getline(table, line);  // header
  std::size_t files = 0;
  while (std::getline(table, line)) {
    std::vector<std::string> fields;
    std::istringstream row(line);
    for (std::string field; std::getline(row, field, '\t');) fields.push_back(field);
    BOOST_REQUIRE(fields.size() >= 6u);
    for (const auto& [file, expected] : {std::pair(fields[1], fields[4]), std::pair(fields[2], fields[5])}) {
      BOOST_TEST_CONTEXT(file) {
        const auto m = read_wkt_multipolygon_file<K>(data_path("multi/" + file));
        const auto [parts, holes] = counts(m);
        BOOST_TEST(std::to_string(parts) + "p/" + std::to_string(holes) + "h" == expected);
        BOOST_TEST(oriented(m));
        BOOST_TEST(check_multipolygon(m).is_valid());
        ++files;
      }
    }
  }
  BOOST_TEST(files == 14u);
}

BOOST_AUTO_TEST_CASE_TEMPLATE(countries_and_glyphs_keep_their_coordinates, K, Kernels) {
  const auto denmark = read_wkt_multipolygon_file<K>(data_path("multi/country_denmark_110m.wkt"));
  BOOST_TEST((counts(denmark) == std::pair<std::size_t, std::size_t>(2, 0)));
  BOOST_TEST((ring_of(denmark.polygons_with_holes()[0].outer_boundary())[0] == std::array<double, 2>{9.923499, 54.983343}));
  const auto uk = read_wkt_multipolygon_file<K>(data_path("multi/country_uk_50m.wkt"));
  BOOST_TEST(uk.polygons_with_holes()[0].outer_boundary().size() == 507u);  // Great Britain
  // P: one contour inside the other, the counter a clockwise hole.
  const auto p = read_wkt_multipolygon_file<K>(data_path("multi/glyph_sans_P.wkt"));
  BOOST_TEST((ring_of(p.polygons_with_holes()[0].outer_boundary())[0] == std::array<double, 2>{19.628906, 0}));
  BOOST_TEST(hole(p, 0, 0).size() > 3u);
  // ! and ?: the dot is the second part, below the stroke.
  for (const char* name : {"glyph_sans_exclam", "glyph_sans_question"}) {
    const auto glyph = read_wkt_multipolygon_file<K>(data_path(std::string("multi/") + name + ".wkt"));
    BOOST_TEST_REQUIRE(glyph.number_of_polygons_with_holes() == 2u);
    const auto stroke = glyph.polygons_with_holes()[0].outer_boundary().bbox();
    const auto dot = glyph.polygons_with_holes()[1].outer_boundary().bbox();
    BOOST_TEST(dot.ymax() < stroke.ymin());
  }
}

BOOST_AUTO_TEST_CASE(the_real_files_cross_when_moved_onto_each_other) {
  // Denmark 1:110m with a copy of itself shifted by a fraction of a degree:
  // its parts then cross the originals.
  const auto denmark = read_wkt_multipolygon_file<Epick>(data_path("multi/country_denmark_110m.wkt"));
  Multipolygon_with_holes_2<Epick> both = denmark;
  for (const auto& polygon : denmark) {
    CGAL::Polygon_2<Epick> moved;
    for (const auto& v : polygon.outer_boundary()) moved.push_back(Epick::Point_2(v.x() + 0.05, v.y() + 0.03));
    both.add_polygon(moved);
  }
  const Multipolygon_check check = check_multipolygon(both);
  BOOST_TEST(std::string(outline_defect_name(check.defect)) == "rings_cross");
  BOOST_TEST(check.other_part >= 2u);
}

BOOST_AUTO_TEST_SUITE_END()
