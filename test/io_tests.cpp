// Reading GeoJSON and SVG path data.
#include "test_support.h"

#include <fuzzymorph/exceptions.h>
#include <fuzzymorph/io/read_geojson_polygon.h>
#include <fuzzymorph/io/read_svg_path_polygon.h>
#include <fuzzymorph/io/read_wkt_polygon.h>

#include <boost/test/unit_test.hpp>

#include <cstddef>
#include <filesystem>
#include <fstream>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <unistd.h>

using namespace fuzzymorph;
using namespace fuzzymorph::test;

namespace {

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

/// The Parse_error that `read` raises (fails the test if none).
Parse_error parse_error_of(const std::function<void()>& read, const std::string& label) {
  try {
    read();
  } catch (const Parse_error& e) {
    return e;
  }
  BOOST_FAIL("no Parse_error for: " << label);
  return Parse_error("", 0, 0);
}

/// The vertices of `polygon` as doubles, in order.
template <class K>
Ring ring_of(const CGAL::Polygon_2<K>& polygon) {
  Ring ring;
  for (const auto& p : polygon) ring.push_back({CGAL::to_double(p.x()), CGAL::to_double(p.y())});
  return ring;
}

/// Same vertices in the same order (not merely cyclically equal).
template <class K>
bool same_vertices(const CGAL::Polygon_2<K>& a, const CGAL::Polygon_2<K>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t k = 0; k < a.size(); ++k)
    if (a[k] != b[k]) return false;
  return true;
}

/// Reads `content` as a file, through read_svg_path_polygon_file.
Ring read_svg_text(const std::string& content) {
  const std::filesystem::path path = std::filesystem::temp_directory_path() /
                                     ("fuzzymorph_io_tests_" + std::to_string(::getpid()) + ".svg");
  std::ofstream(path, std::ios::binary) << content;
  struct Remove {
    std::filesystem::path path;
    ~Remove() {
      std::error_code ignored;
      std::filesystem::remove(path, ignored);
    }
  } remove{path};
  return ring_of(read_svg_path_polygon_file<Epick>(path.string()));
}

struct Error_case {
  std::string text;
  std::size_t line, column;
  std::string says;
};

const std::string unit_square = "[[[0, 0], [4, 0], [4, 3], [0, 3], [0, 0]]]";

std::string polygon_json(const std::string& coordinates) {
  return R"({"type": "Polygon", "coordinates": )" + coordinates + "}";
}

std::string feature_json(const std::string& geometry) {
  return R"({"type": "Feature", "properties": {}, "geometry": )" + geometry + "}";
}

}  // namespace

BOOST_AUTO_TEST_SUITE(geojson)

BOOST_AUTO_TEST_CASE(reads_a_polygon_geometry_and_drops_the_closing_point) {
  const auto p = read_geojson_polygon<Epick>(polygon_json(unit_square));
  BOOST_TEST(p.size() == 4u);
  BOOST_TEST(p[2].x() == 4.0);
  BOOST_TEST(p[2].y() == 3.0);
  // An open ring, fractions and exponents, foreign members.
  const auto q = read_geojson_polygon<Epick>(
      R"({"bbox": [0, 0, 1, 1], "coordinates": [[[-1.5e1, 2], [4.25, 0], [0.5, 3E-1]]], "type": "Polygon"})");
  BOOST_TEST(q.size() == 3u);
  BOOST_TEST(q[0].x() == -15.0);
  BOOST_TEST(q[1].x() == 4.25);
  BOOST_TEST(q[2].y() == 0.3);
}

BOOST_AUTO_TEST_CASE(reads_a_feature_and_a_multipolygon_of_one_polygon) {
  BOOST_TEST(read_geojson_polygon<Epick>(feature_json(polygon_json(unit_square))).size() == 4u);
  const std::string multi = R"({"type": "MultiPolygon", "coordinates": [)" + unit_square + "]}";
  BOOST_TEST(read_geojson_polygon<Epick>(multi).size() == 4u);
  BOOST_TEST(read_geojson_polygon<Epick>(feature_json(multi)).size() == 4u);
}

BOOST_AUTO_TEST_CASE(reads_a_feature_collection_of_one_feature_or_the_selected_one) {
  const std::string one =
      R"({"type": "FeatureCollection", "features": [)" + feature_json(polygon_json(unit_square)) + "]}";
  BOOST_TEST(read_geojson_polygon<Epick>(one).size() == 4u);
  BOOST_TEST(read_geojson_polygon<Epick>(one, 0).size() == 4u);
  // Only the selected feature is examined: the others may be anything.
  const std::string mixed = R"({"type": "FeatureCollection", "features": [)"
                            R"({"type": "Feature", "geometry": {"type": "Point", "coordinates": [1, 2]}},)"
                            R"({"type": "Feature", "geometry": null}, )" +
                            feature_json(polygon_json(unit_square)) + "]}";
  BOOST_TEST(read_geojson_polygon<Epick>(mixed, 2).size() == 4u);
}

BOOST_AUTO_TEST_CASE_TEMPLATE(files_give_the_same_vertices_as_the_wkt_file, K, Kernels) {
  const auto e = read_wkt_polygon_file<K>(data_path("glyph_sans_E.wkt"));
  const auto f = read_wkt_polygon_file<K>(data_path("glyph_sans_F.wkt"));
  BOOST_TEST(e.size() == 12u);
  BOOST_TEST(same_vertices(read_geojson_polygon_file<K>(data_path("io/glyph_sans_E_feature.geojson")), e));
  const std::string collection = data_path("io/glyph_sans_EF_collection.geojson");
  BOOST_TEST(same_vertices(read_geojson_polygon_file<K>(collection, 0), e));
  BOOST_TEST(same_vertices(read_geojson_polygon_file<K>(collection, 1), f));
}

BOOST_AUTO_TEST_CASE(feature_index_errors_name_the_count) {
  const std::string collection = data_path("io/glyph_sans_EF_collection.geojson");
  try {
    read_geojson_polygon_file<Epick>(collection);
    BOOST_FAIL("a collection of two features read without an index");
  } catch (const Invalid_argument_error& e) {
    BOOST_TEST(contains(e.what(), "has 2 features"), e.what());
    BOOST_TEST(contains(e.what(), "pass a feature index (0 to 1)"), e.what());
  }
  try {
    read_geojson_polygon_file<Epick>(collection, 2);
    BOOST_FAIL("feature index 2 of 2 accepted");
  } catch (const Invalid_argument_error& e) {
    BOOST_TEST(contains(e.what(), "feature index 2 is out of range"), e.what());
    BOOST_TEST(contains(e.what(), "has 2 features"), e.what());
  }
  try {
    read_geojson_polygon<Epick>(R"({"type": "FeatureCollection", "features": []})", 0);
    BOOST_FAIL("feature index 0 of none accepted");
  } catch (const Invalid_argument_error& e) {
    BOOST_TEST(contains(e.what(), "has no features"), e.what());
  }
  try {
    read_geojson_polygon<Epick>(polygon_json(unit_square), 0);
    BOOST_FAIL("a feature index accepted for a Polygon");
  } catch (const Invalid_argument_error& e) {
    BOOST_TEST(contains(e.what(), "not a FeatureCollection"), e.what());
  }
}

BOOST_AUTO_TEST_CASE(holes_are_rejected_with_a_clear_reason) {
  try {
    read_geojson_polygon<Epick>(
        polygon_json("[[[0, 0], [9, 0], [9, 9], [0, 9], [0, 0]], [[1, 1], [2, 1], [2, 2], [1, 1]],"
                     " [[5, 5], [6, 5], [6, 6], [5, 5]]]"));
    BOOST_FAIL("holes accepted");
  } catch (const Invalid_outline_error& e) {
    BOOST_TEST(static_cast<int>(e.defect()) == static_cast<int>(Outline_defect::has_holes));
    BOOST_TEST(contains(e.what(), "2 interior ring(s); holes are not supported"), e.what());
  }
}

BOOST_AUTO_TEST_CASE(malformed_json_is_rejected_with_its_position) {
  const std::vector<Error_case> cases = {
      {"", 1, 1, "a GeoJSON object, found empty input"},
      {" \n ", 2, 2, "found empty input"},
      // Truncated: the position is the end of the text.
      {"{\"type\": \"Polygon\",\n \"coordinates\": [[[0, 0], [1, 0]", 2, 33,
       "expected valid JSON: unexpected end of input; expected ']'"},
      {"{\"type\": \"Polygon\",\n \"coordinates\": [[[0, 0], [1, 0], [0, 1]]],\n}", 3, 1,
       "expected valid JSON"},
      {"{\"type\": \"Polygon\", \"coordinates\": tru}", 1, 39, "invalid literal"},
      {polygon_json(unit_square) + " x", 1, 80, "expected end of input"},
      {"{\"type\": \"Polygon\", \"coordinates\": [[[0, 0], [1e999, 0], [0, 1]]]}", 1, 47,
       "a number within the range of a double, found '1e999'"},
      // Columns count characters, not bytes.
      {"{\"name\": \"\xC3\x89\", \"type\": x}", 1, 23, "invalid literal"},
      {"\xEF\xBB\xBF{\"type\": x}", 1, 10, "invalid literal"},
  };
  for (const Error_case& c : cases) {
    const Parse_error e = parse_error_of([&] { read_geojson_polygon<Epick>(c.text); }, c.text);
    BOOST_TEST(e.line() == c.line, c.text << " -> " << e.what());
    BOOST_TEST(e.column() == c.column, c.text << " -> " << e.what());
    BOOST_TEST(contains(e.what(), c.says), c.text << " -> " << e.what());
  }
}

BOOST_AUTO_TEST_CASE(wrong_structure_is_rejected_naming_the_json_path) {
  const std::string collection_of = R"({"type": "FeatureCollection", "features": [)";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"[1, 2]", "expected a GeoJSON object at the top level, found an array"},
      {R"({"coordinates": []})", "expected a member 'type' at the top level"},
      {R"({"type": 7})", "expected a string at type, found a number"},
      {R"({"type": "Point", "coordinates": [1, 2]})",
       "expected a Polygon, MultiPolygon, Feature or FeatureCollection at the top level, found type 'Point'"},
      {R"({"type": "Polygon"})", "expected a member 'coordinates' at the top level"},
      {polygon_json("{}"), "expected an array of linear rings at coordinates, found an object"},
      {polygon_json("[]"), "expected a polygon with at least one linear ring at coordinates, found an empty array"},
      {polygon_json("[[]]"), "expected a linear ring with positions at coordinates[0], found an empty array"},
      {polygon_json("[[[0, 0], 5]]"), "expected a position [x, y] at coordinates[0][1], found a number"},
      {polygon_json("[[[0, 0], [1]]]"), "expected a position [x, y] at coordinates[0][1], found 1 value"},
      {polygon_json("[[[0, 0], [1, 0], [1, 1, 7]]]"),
       "expected 2D coordinates at coordinates[0][2], found 3 values"},
      {polygon_json("[[[0, 0], [1, \"0\"], [1, 1]]]"),
       "expected a number at coordinates[0][1][1], found a string"},
      {polygon_json("[[[0, 0], [1, true], [1, 1]]]"),
       "expected a number at coordinates[0][1][1], found a boolean"},
      {polygon_json("[[[0, 0], [1, null], [1, 1]]]"),
       "expected a number at coordinates[0][1][1], found null"},
      {R"({"type": "MultiPolygon", "coordinates": []})",
       "expected a MultiPolygon with one polygon at coordinates, found an empty array"},
      {R"({"type": "MultiPolygon", "coordinates": [)" + unit_square + ", " + unit_square + "]}",
       "expected a MultiPolygon with one polygon at coordinates, found 2 polygons"},
      {R"({"type": "Feature", "properties": {}})", "expected a member 'geometry' at the top level"},
      {feature_json("null"), "at geometry, found null (a Feature without geometry)"},
      {feature_json(R"({"type": "LineString", "coordinates": []})"),
       "expected a Polygon or MultiPolygon geometry at geometry, found type 'LineString'"},
      {R"({"type": "FeatureCollection"})", "expected a member 'features' at the top level"},
      {R"({"type": "FeatureCollection", "features": {}})", "expected an array at features, found an object"},
      {R"({"type": "FeatureCollection", "features": []})",
       "expected a FeatureCollection with a feature at features, found an empty array"},
      {collection_of + polygon_json(unit_square) + "]}",
       "expected a Feature at features[0], found type 'Polygon'"},
      {collection_of + "3]}", "expected a Feature object at features[0], found a number"},
      {collection_of + feature_json(polygon_json("[[[0, 0], [1, 0], [1, 1], [0, 1, \"z\"]]]")) + "]}",
       "expected 2D coordinates at features[0].geometry.coordinates[0][3], found 3 values"},
      {collection_of + feature_json(polygon_json("[[[0, 0], [1, 0], [1, 1], [0, []]]]")) + "]}",
       "expected a number at features[0].geometry.coordinates[0][3][1], found an array"},
  };
  for (const auto& c : cases) {
    const std::string& text = c.first;
    const Parse_error e = parse_error_of([&] { read_geojson_polygon<Epick>(text); }, text);
    BOOST_TEST(e.line() == 1u, text << " -> " << e.what());
    BOOST_TEST(e.column() == 1u, text << " -> " << e.what());
    BOOST_TEST(contains(e.what(), c.second), text << " -> " << e.what());
  }
}

BOOST_AUTO_TEST_CASE(missing_and_directory_files_are_errors) {
  try {
    read_geojson_polygon_file<Epick>(data_path("io/no_such_shape.geojson"));
    BOOST_FAIL("a missing file read");
  } catch (const Error& e) {
    BOOST_TEST(contains(e.what(), "cannot open"), e.what());
  }
  try {
    read_geojson_polygon_file<Epick>(data_path("io"));
    BOOST_FAIL("a directory read");
  } catch (const Error& e) {
    BOOST_TEST(contains(e.what(), "is a directory"), e.what());
  }
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(svg_path)

BOOST_AUTO_TEST_CASE(reads_absolute_and_relative_commands) {
  const Ring expected = {{0, 0}, {4, 0}, {4, 3}, {1, 3}, {1, 2}, {0, 2}};
  const std::vector<std::string> paths = {
      "M 0 0 L 4 0 L 4 3 L 1 3 L 1 2 L 0 2 Z",
      "M0,0 H4 V3 H1 V2 H0 z",
      "m 0 0 l 4 0 l 0 3 l -3 0 l 0 -1 l -1 0 Z",
      "m0 0 h4 v3 h-3 v-1 h-1",
      // Implicit repetition: pairs after M are L, after m are l; H and V repeat too.
      "M 0 0 4 0 4 3 1 3 1 2 0 2 Z",
      "m 0,0 4,0 0,3 -3,0 0,-1 -1,0 z",
      // Commas, no separators where unambiguous, line breaks.
      "M0,0L4,0,4 , 3\n\tL1 3L1+2e0-0 2",
  };
  for (const std::string& path : paths) {
    const Ring ring = ring_of(read_svg_path_polygon<Epick>(path));
    BOOST_TEST(ring == expected, path);
  }
  const Ring repeated = ring_of(read_svg_path_polygon<Epick>("M0 0H2 4V1 3h-1 -1v-1"));
  BOOST_TEST(repeated == (Ring{{0, 0}, {2, 0}, {4, 0}, {4, 1}, {4, 3}, {3, 3}, {2, 3}, {2, 2}}));
}

BOOST_AUTO_TEST_CASE(numbers_follow_the_svg_grammar) {
  // ".5.5" is two numbers, and so is "1.2.3": 1.2 then .3 (the second '.'
  // starts the next number, as in SVG). "1." is a number.
  const Ring ring = ring_of(read_svg_path_polygon<Epick>("M.5.5L1.2.3L-.25-1e-3l1.+2.5E+1"));
  const Ring expected = {{0.5, 0.5}, {1.2, 0.3}, {-0.25, -0.001}, {0.75, -0.001 + 25.0}};
  BOOST_TEST(ring.size() == expected.size());
  for (std::size_t k = 0; k < ring.size() && k < expected.size(); ++k) {
    BOOST_TEST(ring[k][0] == expected[k][0]);
    BOOST_TEST(ring[k][1] == expected[k][1]);
  }
}

BOOST_AUTO_TEST_CASE(closing_point_is_dropped_z_is_optional_and_a_bom_skipped) {
  BOOST_TEST(read_svg_path_polygon<Epick>("M 0 0 L 4 0 L 4 3 L 0 0 Z").size() == 3u);
  BOOST_TEST(read_svg_path_polygon<Epick>("M 0 0 L 4 0 L 4 3 L 0 0").size() == 3u);
  BOOST_TEST(read_svg_path_polygon<Epick>("  M 0 0 L 4 0 L 4 3  \n").size() == 3u);
  BOOST_TEST(read_svg_path_polygon<Epick>("\xEF\xBB\xBFM 0 0 L 4 0 L 4 3").size() == 3u);
}

BOOST_AUTO_TEST_CASE(only_the_first_subpath_is_read) {
  // The first subpath ends at Z or at the next moveto; the rest is ignored,
  // curves and malformed text included.
  const std::vector<std::string> paths = {
      "M 0 0 L 4 0 L 4 3 Z M 1 1 L 2 1 L 2 2 Z", "M 0 0 L 4 0 L 4 3 z m 1 1 c 1 1 2 2 3 3",
      "M 0 0 L 4 0 L 4 3 M 9 9 L", "M 0 0 L 4 0 L 4 3 Z L 7 7 ???"};
  for (const std::string& path : paths) {
    const Ring ring = ring_of(read_svg_path_polygon<Epick>(path));
    BOOST_TEST(ring == (Ring{{0, 0}, {4, 0}, {4, 3}}), path);
  }
}

BOOST_AUTO_TEST_CASE_TEMPLATE(files_give_the_same_vertices_as_wkt_and_geojson, K, Kernels) {
  const auto e = read_wkt_polygon_file<K>(data_path("glyph_sans_E.wkt"));
  BOOST_TEST(e.size() == 12u);
  BOOST_TEST(same_vertices(read_svg_path_polygon_file<K>(data_path("io/glyph_sans_E.svgpath")), e));
  BOOST_TEST(same_vertices(read_svg_path_polygon_file<K>(data_path("io/glyph_sans_E.svg")), e));
  BOOST_TEST(same_vertices(read_geojson_polygon_file<K>(data_path("io/glyph_sans_E_feature.geojson")),
                           read_svg_path_polygon_file<K>(data_path("io/glyph_sans_E.svg"))));
}

BOOST_AUTO_TEST_CASE(malformed_path_data_is_rejected_with_its_position) {
  const std::vector<Error_case> cases = {
      {"", 1, 1, "expected path data starting with M or m, found empty input"},
      {" \n\t", 2, 2, "found empty input"},
      {"L 1 2 L 3 4", 1, 1, "starting with a moveto command (M or m), found 'L'"},
      {"10 20", 1, 1, "starting with a moveto command"},
      {"M 0 0 L 1 0 C 1 1 2 2 3 3 Z", 1, 13,
       "expected a polygonal command (M, L, H, V, Z); curves are not supported yet, found 'C'"},
      {"M 0 0\nL 1 0\n  a 5 5 0 0 1 0 0", 3, 3, "curves are not supported yet"},
      {"M 0 0 L 1 0 q 1 1 2 2", 1, 13, "curves"},
      {"M 0 0 L 1 0 X 1 2", 1, 13, "expected a path command (M, L, H, V or Z), found 'X'"},
      {"M 0 0 L 1 0 # 1 2", 1, 13, "expected a path command or a number, found '#'"},
      {"M 0 0 L 1", 1, 10, "a number (the y coordinate), reached the end of the path data"},
      {"M 0 0 L 1 Z", 1, 11, "a number (the y coordinate), found 'Z'"},
      {"M 0 0 L Z", 1, 9, "expected a number after L, found 'Z'"},
      {"M 0 0 H", 1, 8, "expected a number after H, reached the end"},
      {"M,0 0 L 1 0", 1, 2, "expected a number after M, found ','"},
      {"M 0 0 L 1 0, L 1 1", 1, 14, "expected a number after ','"},
      {"M 0 0 L 1 0,,1 1", 1, 13, "expected a number after ','"},
      {"M 0 0 L 1 , , 1", 1, 13, "a number (the y coordinate), found ','"},
      {"M 0 0 L - 1", 1, 9, "a number (the x coordinate), found '-'"},
      {"M 0 0 L 1e 1", 1, 11, "digits of the exponent"},
      {"M 0 0 L 1e+ 1", 1, 12, "digits of the exponent"},
      {"M 0 0 L 1e999 0", 1, 9, "within the range of a double (1e999 is not)"},
      {"m 1e308 0 l 1e308 0 l 0 1", 1, 13, "the relative step starting here leaves it"},
      // Columns count characters, not bytes.
      {"M 0 0 L 1 0 \xC3\xA9", 1, 13, "found '\xC3\xA9'"},
  };
  for (const Error_case& c : cases) {
    const Parse_error e = parse_error_of([&] { read_svg_path_polygon<Epick>(c.text); }, c.text);
    BOOST_TEST(e.line() == c.line, c.text << " -> " << e.what());
    BOOST_TEST(e.column() == c.column, c.text << " -> " << e.what());
    BOOST_TEST(contains(e.what(), c.says), c.text << " -> " << e.what());
  }
}

BOOST_AUTO_TEST_CASE(svg_file_errors_carry_positions_in_the_file) {
  const std::vector<Error_case> cases = {
      {"io/bad_curve.svg", 5, 18, "curves are not supported yet, found 'Q'"},
      {"io/no_path.svg", 6, 1, "a <path> element with a 'd' attribute, found none"},
  };
  for (const Error_case& c : cases) {
    const Parse_error e =
        parse_error_of([&] { read_svg_path_polygon_file<Epick>(data_path(c.text)); }, c.text);
    BOOST_TEST(e.line() == c.line, c.text << " -> " << e.what());
    BOOST_TEST(e.column() == c.column, c.text << " -> " << e.what());
    BOOST_TEST(contains(e.what(), c.says), c.text << " -> " << e.what());
  }
}

BOOST_AUTO_TEST_CASE(svg_documents_give_the_d_of_the_first_path_element) {
  const Ring triangle = {{0, 0}, {1, 0}, {0, 1}};
  const std::vector<std::string> documents = {
      "<svg><path d='M0 0 1 0 0 1'/><path d='M 5 5 L 6 5 L 5 6'/></svg>",
      "\xEF\xBB\xBF<svg:svg>\n<svg:path\n  fill = \"red\" d = \"M0 0 1 0 0 1\" ></svg:path></svg:svg>",
      "<?xml version='1.0'?><!DOCTYPE svg [ <!ENTITY e '<path d=\"M 9 9\">'> ]>"
      "<svg><!-- <path d='M 9 9'/> --><![CDATA[<path d='M 9 9'/>]]>"
      "<pathology d='M 9 9'/><g note='<path d=\"M 9 9\"/> >'><path id='d' d='M0 0 1 0 0 1'/></g></svg>",
      "  \nM0 0 1 0 0 1",  // not XML: bare path data
  };
  for (const std::string& document : documents) {
    BOOST_TEST(read_svg_text(document) == triangle, document);
    if (document.find('<') != std::string::npos)
      BOOST_TEST(ring_of(read_svg_polygon<Epick>(document)) == triangle, document);
  }

  const std::vector<Error_case> cases = {
      {"<svg>\n  <path fill='none'/></svg>", 2, 3, "a 'd' attribute in the <path> element"},
      {"<svg><path d=''/></svg>", 1, 15, "path data starting with M or m, found empty input"},
      {"<svg><path d='M0 0 1 0 0 1/></svg>", 1, 14, "a closing quote of the attribute 'd'"},
      {"<svg><path d=M0/></svg>", 1, 14, "a quoted value of the attribute 'd'"},
      {"<svg><path d='M0 0 1 0 0 1'fill='red'/></svg>", 1, 28, "white space before an attribute"},
      {"<svg>\n<!-- <path d='M0 0 1 0 0 1'/>\n</svg>", 2, 1, "'-->' closing the comment"},
      {"\xEF\xBB\xBF<svg>\n<path d='M 0 0 L 1 0 T 1 1'/></svg>", 2, 22, "curves"},
  };
  for (const Error_case& c : cases) {
    for (const Parse_error& e :
         {parse_error_of([&] { read_svg_text(c.text); }, c.text),
          parse_error_of([&] { read_svg_polygon<Epick>(c.text); }, c.text)}) {
      BOOST_TEST(e.line() == c.line, c.text << " -> " << e.what());
      BOOST_TEST(e.column() == c.column, c.text << " -> " << e.what());
      BOOST_TEST(contains(e.what(), c.says), c.text << " -> " << e.what());
    }
  }
}

BOOST_AUTO_TEST_CASE(missing_and_directory_files_are_errors) {
  try {
    read_svg_path_polygon_file<Epick>(data_path("io/no_such_shape.svgpath"));
    BOOST_FAIL("a missing file read");
  } catch (const Error& e) {
    BOOST_TEST(contains(e.what(), "cannot open"), e.what());
  }
  try {
    read_svg_path_polygon_file<Epick>(data_path("io"));
    BOOST_FAIL("a directory read");
  } catch (const Error& e) {
    BOOST_TEST(contains(e.what(), "is a directory"), e.what());
  }
}

BOOST_AUTO_TEST_SUITE_END()

#include <fuzzymorph/interpolation/Polygon_morpher_2.h>
#include <fuzzymorph/io/write_frames.h>

#include <sstream>

BOOST_AUTO_TEST_SUITE(frame_writers)

namespace {

std::vector<fuzzymorph::Frame_points> e_to_f_frames(std::size_t count, std::vector<double>& ts) {
  using namespace fuzzymorph;
  const Polygon_morpher_2<test::Epick> morpher(test::load<test::Epick>("glyph_sans_E"),
                                              test::load<test::Epick>("glyph_sans_F"));
  std::vector<Frame_points> frames;
  for (std::size_t k = 0; k < count; ++k) {
    ts.push_back(k + 1 == count ? 1.0 : static_cast<double>(k) / static_cast<double>(count - 1));
    frames.push_back(frame_points(morpher.polygon_at(ts.back())));
  }
  return frames;
}

}  // namespace

BOOST_AUTO_TEST_CASE(wkt_and_geojson_round_trip_exactly) {
  using namespace fuzzymorph;
  std::vector<double> ts;
  const std::vector<Frame_points> frames = e_to_f_frames(7, ts);
  std::istringstream lines(write_wkt_frames(frames));
  const std::string geojson = write_geojson_frames(frames, ts);
  std::string line;
  for (std::size_t k = 0; k < frames.size(); ++k) {
    BOOST_TEST_REQUIRE(static_cast<bool>(std::getline(lines, line)));
    const Frame_points from_wkt = frame_points(read_wkt_polygon<test::Epick>(line));
    const Frame_points from_geojson = frame_points(read_geojson_polygon<test::Epick>(geojson, k));
    BOOST_TEST((from_wkt == frames[k]), "frame " << k);
    BOOST_TEST((from_geojson == frames[k]), "frame " << k);
  }
  BOOST_TEST(!std::getline(lines, line));
  BOOST_TEST(geojson.find("\"t\":0.5") != std::string::npos);
}

BOOST_AUTO_TEST_CASE(svg_filmstrip_and_animation_have_every_frame) {
  using namespace fuzzymorph;
  std::vector<double> ts;
  const std::vector<Frame_points> frames = e_to_f_frames(5, ts);
  const std::string strip = write_svg_filmstrip(frames, frames.front(), frames.back(), ts);
  std::size_t groups = 0;
  for (std::size_t at = strip.find("<g class=\"frame\">"); at != std::string::npos;
       at = strip.find("<g class=\"frame\">", at + 1))
    ++groups;
  BOOST_TEST(groups == 5u);
  BOOST_TEST(strip.rfind("<svg ", 0) == 0);
  BOOST_TEST(strip.find("</svg>") != std::string::npos);

  // The animation needs equal point counts; the ends of E to F have 12 and 10.
  BOOST_CHECK_THROW(write_svg_animation(frames), Invalid_argument_error);
  std::vector<Frame_points> equal(3, frames[2]);
  const std::string animation = write_svg_animation(equal);
  const std::size_t values = animation.find("values=\"");
  BOOST_TEST_REQUIRE(values != std::string::npos);
  const std::string list = animation.substr(values, animation.find("\"/>", values) - values);
  BOOST_TEST(std::count(list.begin(), list.end(), ';') == 4);  // there and back: 3 + 2 = 5 values
  BOOST_CHECK_THROW(write_geojson_frames(frames, {0.0}), Invalid_argument_error);
}

BOOST_AUTO_TEST_SUITE_END()
