// Reading GeoJSON and SVG path data.
#include "test_support.h"

#include <fuzzymorph/exceptions.h>
#include <fuzzymorph/io/read_geojson_polygon.h>
#include <fuzzymorph/io/read_outline.h>
#include <fuzzymorph/io/read_svg_path_polygon.h>
#include <fuzzymorph/io/read_wkt_polygon.h>
#include <fuzzymorph/polygon/check_outline.h>

#include <boost/test/unit_test.hpp>

#include <cstddef>
#include <filesystem>
#include <fstream>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <unistd.h>

using namespace fuzzymorph;
using namespace fuzzymorph::test;

namespace {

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

/// The Feature_selection_error that `read` raises (fails the test if none).
Feature_selection_error selection_error_of(const std::function<void()>& read, const std::string& label) {
  try {
    read();
  } catch (const Feature_selection_error& e) {
    return e;
  }
  BOOST_FAIL("no Feature_selection_error for: " << label);
  return Feature_selection_error(Feature_selection_error::Reason::none_given, 0, 0, "");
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


/// `ascii` in UTF-16 or UTF-32 of either byte order, optionally with a byte
/// order mark.
std::string wide_text(const std::string& ascii, std::size_t width, bool big_endian, bool byte_order_mark) {
  std::string out;
  const auto add = [&](unsigned code) {
    for (std::size_t k = 0; k < width; ++k) {
      const std::size_t shift = 8 * (big_endian ? width - 1 - k : k);
      out += static_cast<char>((code >> shift) & 0xFF);
    }
  };
  if (byte_order_mark) add(0xFEFF);
  for (const char c : ascii) add(static_cast<unsigned char>(c));
  return out;
}

}  // namespace

// The WKT reader's tests are in input_tests.cpp; these cover the rules all
// readers share.
BOOST_AUTO_TEST_SUITE(wkt)

BOOST_AUTO_TEST_CASE(a_utf8_byte_order_mark_is_skipped_and_utf16_and_utf32_are_named) {
  const std::string square = "POLYGON ((0 0, 4 0, 4 3, 0 3, 0 0))";
  const auto p = read_wkt_polygon<Epick>("\xEF\xBB\xBF" + square);
  BOOST_TEST(ring_of(p) == (Ring{{0, 0}, {4, 0}, {4, 3}, {0, 3}}));
  // Positions after the mark do not count it.
  const Parse_error after_mark = parse_error_of([] { read_wkt_polygon<Epick>("\xEF\xBB\xBFPOLYGON ((0 0, x"); }, "mark");
  BOOST_TEST(after_mark.column() == 16u, after_mark.what());

  BOOST_TEST(ring_of(read_wkt_polygon_file<Epick>(data_path("io/bom_square.wkt"))) ==
             (Ring{{0, 0}, {10, 0}, {10, 10}, {0, 10}}));
  BOOST_TEST(parse_error_of([] { read_wkt_polygon_file<Epick>(data_path("bad/utf16le.wkt")); }, "utf16le.wkt").reason() ==
             "the input is UTF-16 (little-endian, with a byte order mark); save it as UTF-8");
  BOOST_TEST(parse_error_of([] { read_geojson_polygon_file<Epick>(data_path("bad/utf16be.geojson")); }, "utf16be")
                 .reason() == "the input is UTF-16 (big-endian); save it as UTF-8");

  // Every reader names UTF-16 and UTF-32, with or without a byte order mark.
  const std::string json = polygon_json(unit_square), path = "M0 0 L4 0 L4 3 Z",
                    svg = "<svg><path d='M0 0 L4 0 L4 3 Z'/></svg>";
  struct Encoding {
    std::size_t width;
    bool big_endian, mark;
    std::string name;
  };
  const std::vector<Encoding> encodings = {
      {2, false, true, "the input is UTF-16 (little-endian, with a byte order mark); save it as UTF-8"},
      {2, true, true, "the input is UTF-16 (big-endian, with a byte order mark); save it as UTF-8"},
      {2, false, false, "the input is UTF-16 (little-endian); save it as UTF-8"},
      {2, true, false, "the input is UTF-16 (big-endian); save it as UTF-8"},
      {4, false, true, "the input is UTF-32 (little-endian, with a byte order mark); save it as UTF-8"},
      {4, true, true, "the input is UTF-32 (big-endian, with a byte order mark); save it as UTF-8"},
      {4, false, false, "the input is UTF-32 (little-endian); save it as UTF-8"},
      {4, true, false, "the input is UTF-32 (big-endian); save it as UTF-8"},
  };
  for (const Encoding& encoding : encodings) {
    const auto wide = [&](const std::string& text) {
      return wide_text(text, encoding.width, encoding.big_endian, encoding.mark);
    };
    const std::vector<std::pair<std::string, std::function<void()>>> readers = {
        {"wkt", [&] { read_wkt_polygon<Epick>(wide(square)); }},
        {"geojson", [&] { read_geojson_polygon<Epick>(wide(json)); }},
        {"svg path", [&] { read_svg_path_polygon<Epick>(wide(path)); }},
        {"svg document", [&] { read_svg_polygon<Epick>(wide(svg)); }},
        {"svg file", [&] { read_svg_text(wide(svg)); }},
        {"svg path file", [&] { read_svg_text(wide(path)); }},
    };
    for (const auto& [reader, read] : readers) {
      const Parse_error e = parse_error_of(read, reader + ": " + encoding.name);
      BOOST_TEST(e.reason() == encoding.name, reader << " -> " << e.what());
      BOOST_TEST(e.line() == 1u);
      BOOST_TEST(e.column() == 1u);
    }
  }
}

BOOST_AUTO_TEST_CASE(unclosed_rings_are_rejected_with_both_points_and_the_rule) {
  const Parse_error e = parse_error_of([] { read_wkt_polygon<Epick>("POLYGON ((0 0, 10 0, 10 10, 0 10))"); }, "open");
  BOOST_TEST(e.line() == 1u);
  BOOST_TEST(e.column() == 33u);  // the ')' closing the ring
  BOOST_TEST(e.reason() ==
             "the ring is not closed: its first point is (0, 0) and its last (0, 10); a WKT ring ends with its "
             "first point (OGC Simple Features 06-103r4, 6.1.7.1: a LinearRing is closed); add (0, 0) at its end");
  // Holes, MULTIPOLYGON parts and points written differently but equal.
  const Parse_error hole = parse_error_of(
      [] { read_wkt_polygon<Epick>("POLYGON ((0 0, 9 0, 9 9, 0 0),\n (1 1, 2 1, 2 2.5))"); }, "open hole");
  BOOST_TEST(hole.line() == 2u);
  BOOST_TEST(hole.column() == 18u);
  BOOST_TEST(contains(hole.reason(), "its first point is (1, 1) and its last (2, 2.5)"), hole.what());
  const Parse_error part =
      parse_error_of([] { read_wkt_polygon<Epick>("MULTIPOLYGON (((0 0, 1 0, 0 1)))"); }, "open part");
  BOOST_TEST(contains(part.reason(), "the ring is not closed"), part.what());
  BOOST_TEST(read_wkt_polygon<Epick>("POLYGON ((0 0, 1 0, 0 1, 0.0 -0e3))").size() == 3u);
}

BOOST_AUTO_TEST_CASE(echoed_input_is_cut_to_forty_characters) {
  const std::string long_word(5000, 'Q');
  const Parse_error keyword = parse_error_of([&] { read_wkt_polygon<Epick>(long_word + " ((0 0))"); }, "keyword");
  BOOST_TEST(keyword.reason() == "expected POLYGON or MULTIPOLYGON, found '" + std::string(40, 'Q') + "...'");
  const std::string digits(10000, '9');
  const Parse_error huge =
      parse_error_of([&] { read_wkt_polygon<Epick>("POLYGON ((0 0, " + digits + " 0, 0 1, 0 0))"); }, "huge");
  BOOST_TEST(huge.reason() == "expected a coordinate within the range of a double (" + std::string(40, '9') +
                                  "... is not)");
  const Parse_error bad_number =
      parse_error_of([&] { read_wkt_polygon<Epick>("POLYGON ((0 0, " + digits + "x 0, 0 1, 0 0))"); }, "x");
  BOOST_TEST(bad_number.reason() == "expected a number (found '" + std::string(40, '9') + "...')");
  // Characters, not bytes: a UTF-8 character is never cut.
  std::string e_acute;
  for (int k = 0; k < 50; ++k) e_acute += "\xC3\x89";
  BOOST_TEST(internal::abbreviate_input(e_acute) == e_acute.substr(0, 80) + "...");
  BOOST_TEST(internal::abbreviate_input("short") == "short");
  BOOST_TEST(internal::abbreviate_input(std::string(40, 'x')) == std::string(40, 'x'));
  // The SVG and GeoJSON readers cut the same way.
  const Parse_error svg = parse_error_of([&] { read_svg_path_polygon<Epick>("M0 0 L" + digits + " 0"); }, "svg");
  BOOST_TEST(svg.reason() == "expected a number within the range of a double (" + std::string(40, '9') + "... is not)");
  const Parse_error json = parse_error_of(
      [&] { read_geojson_polygon<Epick>(polygon_json("[[[0, 0], [" + digits + ", 0], [0, 1], [0, 0]]]")); },
      "json");
  BOOST_TEST(json.reason() == "expected a number within the range of a double, found '" + std::string(40, '9') + "...'");
  // nlohmann quotes the token it stopped in: a string of any length.
  const Parse_error literal = parse_error_of(
      [&] { read_geojson_polygon<Epick>("{\"type\": \"" + std::string(1000, 'r') + "\x01\"}"); }, "literal");
  BOOST_TEST(contains(literal.reason(), "last read: '"), literal.what());
  BOOST_TEST(contains(literal.reason(), std::string(20, 'r') + "...'"), literal.what());
  BOOST_TEST(literal.reason().size() < 200u, literal.what());
  const Parse_error type = parse_error_of(
      [&] { read_geojson_polygon<Epick>("{\"type\": \"" + long_word + "\", \"coordinates\": []}"); }, "type");
  BOOST_TEST(contains(type.reason(), "found type '" + std::string(40, 'Q') + "...'"), type.what());
}


BOOST_AUTO_TEST_CASE_TEMPLATE(z_and_m_are_dropped_giving_the_polygon_of_the_2d_text, K, Kernels) {
  const std::string plain = "POLYGON ((0 0, 4 0, 4 3, 0 3, 0 0))";
  const auto expected = read_wkt_polygon<K>(plain);
  struct Case {
    std::string text;
    bool z, m;
  };
  const std::vector<Case> cases = {
      {"POLYGON Z ((0 0 1, 4 0 2, 4 3 3, 0 3 4, 0 0 1))", true, false},
      {"polygon z((0 0 1,4 0 2,4 3 3,0 3 4,0 0 1))", true, false},
      {"POLYGONZ ((0 0 1, 4 0 2, 4 3 3, 0 3 4, 0 0 1))", true, false},
      // Untagged 3 or 4 numbers are Z and ZM (PostGIS, GEOS).
      {"POLYGON ((0 0 1, 4 0 2, 4 3 3, 0 3 4, 0 0 1))", true, false},
      {"POLYGON ((0 0 1 9, 4 0 2 9, 4 3 3 9, 0 3 4 9, 0 0 1 9))", true, true},
      {"POLYGON ZM ((0 0 1 9, 4 0 2 9, 4 3 3 9, 0 3 4 9, 0 0 1 9))", true, true},
      {"POLYGON M ((0 0 9, 4 0 9, 4 3 9, 0 3 9, 0 0 9))", false, true},
      {"POLYGONM ((0 0 9, 4 0 9, 4 3 9, 0 3 9, 0 0 9))", false, true},
      {"MULTIPOLYGON Z (((0 0 1, 4 0 2, 4 3 3, 0 3 4, 0 0 1)))", true, false},
      {"MULTIPOLYGONZM (((0 0 1 9, 4 0 2 9, 4 3 3 9, 0 3 4 9, 0 0 1 9)))", true, true},
      // Closed in 2D: the closing point may have another Z.
      {"POLYGON Z ((0 0 1, 4 0 2, 4 3 3, 0 3 4, 0 0 -7.5))", true, false},
  };
  for (const Case& c : cases) {
    Outline_metadata metadata;
    metadata.srid = 99;  // overwritten
    const auto polygon = read_wkt_polygon<K>(c.text, &metadata);
    BOOST_TEST(same_vertices(polygon, expected), c.text);
    BOOST_TEST(metadata.had_z == c.z, c.text);
    BOOST_TEST(metadata.had_m == c.m, c.text);
    BOOST_TEST(!metadata.srid, c.text);
  }
  Outline_metadata metadata;
  metadata.had_z = true;
  BOOST_TEST(same_vertices(read_wkt_polygon<K>(plain, &metadata), expected));
  BOOST_TEST(!metadata.had_z);
  BOOST_TEST(!metadata.had_m);
  // The E glyph with a Z at every point is the E glyph.
  const auto e = read_wkt_polygon_file<K>(data_path("glyph_sans_E.wkt"));
  const auto e_z = read_wkt_polygon_file<K>(data_path("io/glyph_sans_E_z.wkt"), &metadata);
  BOOST_TEST(e_z.size() == 12u);
  BOOST_TEST(same_vertices(e_z, e));
  BOOST_TEST(metadata.had_z);
  // read_outline passes the metadata on.
  const auto through_outline =
      read_outline<K>("POLYGON Z ((0 0 1, 4 0 2, 4 3 3, 0 3 4, 0 0 1))", Outline_format::wkt, Feature_selection(),
                      &metadata);
  BOOST_TEST(same_vertices(through_outline, expected));
  BOOST_TEST(metadata.had_z);
}

BOOST_AUTO_TEST_CASE(mixed_2d_and_3d_points_are_parse_errors_at_the_point) {
  const std::vector<Error_case> cases = {
      {"POLYGON ((0 0, 1 0 5, 1 1, 0 0))", 1, 20,
       "expected ',' or ')' after a point: the polygon's first point has 2 coordinates (x y), and so has every "
       "point (only 2D or only 3D points in a polygon, not both)"},
      {"POLYGON ((0 0 5, 1 0 5, 1 1, 0 0 5))", 1, 28,
       "expected a number: the polygon's first point has 3 coordinates (x y z), and so has every point (only 2D or "
       "only 3D points in a polygon, not both); this one has 2"},
      {"POLYGON Z ((0 0 0, 1 0, 1 1 0, 0 0 0))", 1, 23,
       "expected a number: POLYGON Z points have 3 coordinates (x y z); this one has 2"},
      {"POLYGON Z ((0 0 0, 1 0 0 0, 1 1 0, 0 0 0))", 1, 26,
       "expected ',' or ')' after a point: POLYGON Z points have 3 coordinates (x y z)"},
      {"MULTIPOLYGON M (((0 0 0, 1 0 0 0, 1 1 0, 0 0 0)))", 1, 32,
       "expected ',' or ')' after a point: MULTIPOLYGON M points have 3 coordinates (x y m)"},
      {"POLYGON ZM ((0 0 0 0, 1 0 0, 1 1 0 0, 0 0 0 0))", 1, 28,
       "expected a number: POLYGON ZM points have 4 coordinates (x y z m); this one has 3"},
      // A hole has the outer ring's dimension.
      {"POLYGON Z ((0 0 0, 9 0 0, 9 9 0, 0 0 0),\n (1 1, 2 1, 2 2, 1 1))", 2, 6,
       "expected a number: POLYGON Z points have 3 coordinates (x y z); this one has 2"},
      {"POLYGON ((0 0 0 0 0, 1 0, 1 1, 0 0))", 1, 19,
       "expected ',' or ')' after a point (a point has at most 4 coordinates, x y z m)"},
      {"POLYGON Z EMPTY", 1, 11, "expected a polygon with vertices, found EMPTY"},
      {"POLYGON ZZ ((0 0 0))", 1, 9, "expected '(' after POLYGON, found 'ZZ'"},
  };
  for (const Error_case& c : cases) {
    const Parse_error e = parse_error_of([&] { read_wkt_polygon<Epick>(c.text); }, c.text);
    BOOST_TEST(e.line() == c.line, c.text << " -> " << e.what());
    BOOST_TEST(e.column() == c.column, c.text << " -> " << e.what());
    BOOST_TEST(e.reason() == c.says, c.text << " -> " << e.what());
  }
}

BOOST_AUTO_TEST_CASE(an_ewkt_srid_is_kept_in_the_metadata) {
  const auto expected = read_wkt_polygon<Epick>("POLYGON ((0 0, 4 0, 4 3, 0 3, 0 0))");
  struct Case {
    std::string text;
    long srid;
    bool z;
  };
  const std::vector<Case> cases = {
      {"SRID=4326;POLYGON ((0 0, 4 0, 4 3, 0 3, 0 0))", 4326, false},
      {"srid = 3857 ;\nMULTIPOLYGON (((0 0, 4 0, 4 3, 0 3, 0 0)))", 3857, false},
      {"\xEF\xBB\xBFSRID=0;POLYGON Z ((0 0 1, 4 0 1, 4 3 1, 0 3 1, 0 0 1))", 0, true},
      {"SRID=900913;POLYGON ((0 0 1, 4 0 1, 4 3 1, 0 3 1, 0 0 1))", 900913, true},
  };
  for (const Case& c : cases) {
    Outline_metadata metadata;
    BOOST_TEST(same_vertices(read_wkt_polygon<Epick>(c.text, &metadata), expected), c.text);
    BOOST_TEST(metadata.srid.has_value(), c.text);
    BOOST_TEST(metadata.srid.value_or(-1) == c.srid, c.text);
    BOOST_TEST(metadata.had_z == c.z, c.text);
  }
  Outline_metadata metadata;
  const auto e = read_wkt_polygon_file<Epick>(data_path("io/glyph_sans_E_srid4326.wkt"), &metadata);
  BOOST_TEST(same_vertices(e, read_wkt_polygon_file<Epick>(data_path("glyph_sans_E.wkt"))));
  BOOST_TEST(metadata.srid.value_or(-1) == 4326);
  // Without the out-parameter the SRID is read and not kept.
  BOOST_TEST(read_wkt_polygon<Epick>("SRID=4326;POLYGON ((0 0, 4 0, 4 3, 0 3, 0 0))").size() == 4u);
}

BOOST_AUTO_TEST_CASE(a_malformed_srid_is_a_parse_error_at_it) {
  const std::vector<Error_case> cases = {
      {"SRID=abc;POLYGON ((0 0, 4 0, 4 3, 0 0))", 1, 6, "expected the SRID, a whole number, after 'SRID=' (found 'abc')"},
      {"SRID=;POLYGON ((0 0, 4 0, 4 3, 0 0))", 1, 6, "expected the SRID, a whole number, after 'SRID='"},
      {"SRID=-1;POLYGON ((0 0, 4 0, 4 3, 0 0))", 1, 6, "expected the SRID, a whole number, after 'SRID=' (found '-1')"},
      {"SRID=43.26;POLYGON ((0 0, 4 0, 4 3, 0 0))", 1, 6,
       "expected the SRID, a whole number, after 'SRID=' (found '43.26')"},
      {"SRID=EPSG:4326;POLYGON ((0 0, 4 0, 4 3, 0 0))", 1, 6,
       "expected the SRID, a whole number, after 'SRID=' (found 'EPSG')"},
      {"SRID=99999999999999999999;POLYGON ((0 0, 4 0, 4 3, 0 0))", 1, 6,
       "expected an SRID within the range of a long integer (99999999999999999999 is not)"},
      {"SRID 4326;POLYGON ((0 0, 4 0, 4 3, 0 0))", 1, 6, "expected '=' after SRID"},
      {"SRID=4326 POLYGON ((0 0, 4 0, 4 3, 0 0))", 1, 11, "expected ';' after the SRID"},
      {"SRID=4326;", 1, 11, "expected a WKT POLYGON after the SRID (reached the end of the input)"},
      {"\n  SRID=x;POLYGON ((0 0, 4 0, 4 3, 0 0))", 2, 8, "expected the SRID, a whole number, after 'SRID=' (found 'x')"},
      {"SRID=4326;SRID=4326;POLYGON ((0 0, 4 0, 4 3, 0 0))", 1, 11, "expected POLYGON or MULTIPOLYGON, found 'SRID'"},
  };
  for (const Error_case& c : cases) {
    const Parse_error e = parse_error_of([&] { read_wkt_polygon<Epick>(c.text); }, c.text);
    BOOST_TEST(e.line() == c.line, c.text << " -> " << e.what());
    BOOST_TEST(e.column() == c.column, c.text << " -> " << e.what());
    BOOST_TEST(e.reason() == c.says, c.text << " -> " << e.what());
  }
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(geojson)

BOOST_AUTO_TEST_CASE(reads_a_polygon_geometry_and_drops_the_closing_point) {
  const auto p = read_geojson_polygon<Epick>(polygon_json(unit_square));
  BOOST_TEST(p.size() == 4u);
  BOOST_TEST(p[2].x() == 4.0);
  BOOST_TEST(p[2].y() == 3.0);
  // Fractions and exponents, foreign members.
  const auto q = read_geojson_polygon<Epick>(
      R"({"bbox": [0, 0, 1, 1], "coordinates": [[[-1.5e1, 2], [4.25, 0], [0.5, 3E-1], [-15, 2.0]]], "type": "Polygon"})");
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
    BOOST_TEST(std::string(e.what()) ==
               "the FeatureCollection has 2 features; choose the one to read by its index (0 to 1) or by a property");
    const auto* selection = dynamic_cast<const Feature_selection_error*>(&e);
    BOOST_TEST(selection != nullptr);
    if (selection) {
      BOOST_TEST(static_cast<int>(selection->reason()) ==
                 static_cast<int>(Feature_selection_error::Reason::none_given));
      BOOST_TEST(selection->feature_count() == 2u);
    }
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
       "expected 2 values (as in the polygon's first position, coordinates[0][0]: a ring does not mix 2D and 3D "
       "positions) at coordinates[0][2], found 3 values"},
      {polygon_json("[[[0, 0, 1], [1, 0, 1], [1, 1], [0, 0, 1]]]"),
       "expected 3 values (as in the polygon's first position, coordinates[0][0]: a ring does not mix 2D and 3D "
       "positions) at coordinates[0][2], found 2 values"},
      {polygon_json("[[[0, 0, 1], [1, 0, 1], [1, 1, 1], [0, 0, 1]], [[0, 0], [1, 0], [0, 1], [0, 0]]]"),
       "expected 3 values (as in the polygon's first position, coordinates[0][0]: a ring does not mix 2D and 3D "
       "positions) at coordinates[1][0], found 2 values"},
      {polygon_json("[[[0, 0, 1], [1, 0, \"z\"], [1, 1, 1], [0, 0, 1]]]"),
       "expected a number at coordinates[0][1][2], found a string"},
      {polygon_json("[[[0, 0, 1, 2], [1, 0, 1, null], [1, 1, 1, 2], [0, 0, 1, 2]]]"),
       "expected a number at coordinates[0][1][3], found null"},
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
       "expected 2 values (as in the polygon's first position, features[0].geometry.coordinates[0][0]: a ring "
       "does not mix 2D and 3D positions) at features[0].geometry.coordinates[0][3], found 3 values"},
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

BOOST_AUTO_TEST_CASE(unclosed_rings_are_rejected_with_both_positions_and_the_rule) {
  const Parse_error e = parse_error_of(
      [] { read_geojson_polygon<Epick>(polygon_json("[[[0, 0], [10, 0], [10, 10], [0, 10]]]")); }, "open");
  BOOST_TEST(e.reason() ==
             "the linear ring at coordinates[0] is not closed: its first position is [0, 0] and its last [0, 10]; "
             "RFC 7946 section 3.1.6 requires the last position of a ring to repeat the first; add [0, 0] at its end");
  const std::string hole = R"({"type": "Feature", "geometry": {"type": "MultiPolygon", "coordinates": )"
                           R"([[[[0, 0], [9, 0], [9, 9], [0, 0]], [[1, 1], [2, 1], [2, 2.5]]]]}})";
  const Parse_error h = parse_error_of([&] { read_geojson_polygon<Epick>(hole); }, "open hole");
  BOOST_TEST(contains(h.reason(), "the linear ring at geometry.coordinates[0][1] is not closed: its first position "
                                  "is [1, 1] and its last [2, 2.5]"),
             h.what());
  // Equal numbers written differently close a ring.
  BOOST_TEST(read_geojson_polygon<Epick>(polygon_json("[[[0, 0], [1, 0], [0, 1], [0.0, -0e3]]]")).size() == 3u);
}

BOOST_AUTO_TEST_CASE(a_name_twice_in_an_object_is_rejected_at_the_second) {
  const std::vector<Error_case> cases = {
      {R"({"type": "Polygon", "type": "Point", "coordinates": [[[0, 0], [1, 0], [0, 1], [0, 0]]]})", 1, 21,
       "expected each name once in an object (JSON leaves it undefined which of two counts, RFC 8259 section 4), "
       "found 'type' a second time in the top-level object"},
      {"{\"type\": \"Feature\", \"geometry\": {\"type\": \"Polygon\",\n \"coordinates\": [[[0, 0], [1, 0], [0, 1], "
       "[0, 0]]],\n   \"coordinates\": []}}",
       3, 4, "found 'coordinates' a second time in the object at geometry"},
      {R"({"type": "FeatureCollection", "features": [{}, {"properties": {"a\"b": 1, "a\"b": 2}}]})", 1, 75,
       "found 'a\"b' a second time in the object at features[1].properties"},
      {R"({"type": "FeatureCollection", "features": [[[], 3], [{"k": 1, "k": 2}]]})", 1, 63,
       "found 'k' a second time in the object at features[1][0]"},
      // The first problem in reading order is reported.
      {R"({"a": 1, "a": 2, "b": tru})", 1, 10, "found 'a' a second time"},
      {R"({"a": tru, "a": 2})", 1, 10, "invalid literal"},
  };
  for (const Error_case& c : cases) {
    const Parse_error e = parse_error_of([&] { read_geojson_polygon<Epick>(c.text); }, c.text);
    BOOST_TEST(e.line() == c.line, c.text << " -> " << e.what());
    BOOST_TEST(e.column() == c.column, c.text << " -> " << e.what());
    BOOST_TEST(contains(e.what(), c.says), c.text << " -> " << e.what());
  }
  // The same name in different objects is no duplicate.
  BOOST_TEST(read_geojson_polygon<Epick>(feature_json(polygon_json(unit_square))).size() == 4u);
}

BOOST_AUTO_TEST_CASE(numbers_beyond_the_range_of_a_double_follow_the_rule_of_wkt) {
  // One rule for every reader (std::from_chars'): overflow, and non-zero
  // numbers that round to zero, are refused; subnormal numbers are read.
  for (const std::string& number : {std::string("1e-400"), std::string("-2e-324"), std::string("1e999")}) {
    const Parse_error json = parse_error_of(
        [&] { read_geojson_polygon<Epick>(polygon_json("[[[0, 0], [" + number + ", 0], [0, 1], [0, 0]]]")); },
        number);
    BOOST_TEST(json.line() == 1u);
    BOOST_TEST(json.column() == 47u, json.what());
    BOOST_TEST(contains(json.reason(), "expected a number within the range of a double, found '" + number + "'"),
               json.what());
    BOOST_TEST(contains(json.reason(), "it would be read as 0") == (number != "1e999"), json.what());
    const Parse_error wkt = parse_error_of(
        [&] { read_wkt_polygon<Epick>("POLYGON ((0 0, " + number + " 0, 0 1, 0 0))"); }, number);
    BOOST_TEST(contains(wkt.reason(), "within the range of a double (" + number + " is not)"), wkt.what());
    const Parse_error svg = parse_error_of([&] { read_svg_path_polygon<Epick>("M0 0 L" + number + " 0 L0 1"); }, number);
    BOOST_TEST(contains(svg.reason(), "within the range of a double (" + number + " is not)"), svg.what());
  }
  for (const std::string& number : {std::string("1e-310"), std::string("0e-999"), std::string("4.9e-324")}) {
    const double expected = std::strtod(number.c_str(), nullptr);
    const auto json = read_geojson_polygon<Epick>(polygon_json("[[[0, 0], [" + number + ", 1], [0, 1], [0, 0]]]"));
    const auto wkt = read_wkt_polygon<Epick>("POLYGON ((0 0, " + number + " 1, 0 1, 0 0))");
    BOOST_TEST(json[1].x() == expected, number);
    BOOST_TEST(wkt[1].x() == expected, number);
  }
  // Integers beyond 64 bits are numbers like any other.
  BOOST_TEST(read_geojson_polygon<Epick>(polygon_json("[[[0, 0], [123456789012345678901234567890, 0], [0, 1], "
                                                      "[0, 0]]]"))[1]
                 .x() == 1.2345678901234568e29);
}


BOOST_AUTO_TEST_CASE_TEMPLATE(positions_with_z_are_read_dropping_z, K, Kernels) {
  const auto expected = read_geojson_polygon<K>(polygon_json(unit_square));
  Outline_metadata metadata;
  metadata.had_z = true;  // overwritten
  BOOST_TEST(same_vertices(read_geojson_polygon<K>(polygon_json(unit_square), Feature_selection(), &metadata),
                           expected));
  BOOST_TEST(!metadata.had_z);
  // RFC 7946 3.1.1: a third number is the altitude, more are allowed.
  const std::vector<std::string> with_z = {
      "[[[0, 0, 10], [4, 0, 11.5], [4, 3, -2], [0, 3, 1e3], [0, 0, 10]]]",
      "[[[0, 0, 10, 1], [4, 0, 11.5, 2], [4, 3, -2, 3], [0, 3, 1e3, 4], [0, 0, 10, 5]]]",
      "[[[0, 0, 10], [4, 0, 11.5], [4, 3, -2], [0, 3, 1e3], [0, 0, 99]]]",  // closed in 2D
  };
  for (const std::string& coordinates : with_z) {
    metadata = Outline_metadata();
    const auto polygon = read_geojson_polygon<K>(feature_json(polygon_json(coordinates)), Feature_selection(), &metadata);
    BOOST_TEST(same_vertices(polygon, expected), coordinates);
    BOOST_TEST(metadata.had_z, coordinates);
    BOOST_TEST(!metadata.srid, coordinates);
  }
  const auto f = read_wkt_polygon_file<K>(data_path("glyph_sans_F.wkt"));
  metadata = Outline_metadata();
  const auto f_z = read_geojson_polygon_file<K>(data_path("io/glyph_sans_F_z.geojson"), Feature_selection(), &metadata);
  BOOST_TEST(f_z.size() == 10u);
  BOOST_TEST(same_vertices(f_z, f));
  BOOST_TEST(metadata.had_z);
  metadata = Outline_metadata();
  BOOST_TEST(same_vertices(read_outline_file<K>(data_path("io/glyph_sans_F_z.geojson"), std::nullopt,
                                                Feature_selection(), &metadata),
                           f));
  BOOST_TEST(metadata.had_z);
}

BOOST_AUTO_TEST_CASE_TEMPLATE(features_are_chosen_by_property, K, Kernels) {
  const std::string by_name = data_path("io/glyphs_by_name.geojson");
  const auto e = read_wkt_polygon_file<K>(data_path("glyph_sans_E.wkt"));
  const auto f = read_wkt_polygon_file<K>(data_path("glyph_sans_F.wkt"));
  const auto triangle = read_wkt_polygon_file<K>(data_path("prim_triangle.wkt"));
  BOOST_TEST(e.size() == 12u);
  BOOST_TEST(f.size() == 10u);
  BOOST_TEST(triangle.size() == 3u);
  const auto read = [&](const std::string& key, const std::string& value) {
    return read_geojson_polygon_file<K>(by_name, Feature_selection::by_property(key, value));
  };
  BOOST_TEST(same_vertices(read("name", "E"), e));
  BOOST_TEST(same_vertices(read("name", "F"), f));
  BOOST_TEST(same_vertices(read("name", "triangle"), triangle));
  BOOST_TEST(same_vertices(read("kind", "shape"), triangle));
  // Numbers, booleans and null by their JSON text.
  BOOST_TEST(same_vertices(read("sides", "12"), e));
  BOOST_TEST(same_vertices(read("sides", "3"), triangle));
  BOOST_TEST(same_vertices(read("serif", "null"), triangle));
  // By index as before, through every entry point.
  BOOST_TEST(same_vertices(read_geojson_polygon_file<K>(by_name, Feature_selection::by_index(1)), f));
  BOOST_TEST(same_vertices(read_geojson_polygon_file<K>(by_name, 1), f));
  BOOST_TEST(same_vertices(read_outline_file<K>(by_name, std::nullopt, 2), triangle));
  BOOST_TEST(same_vertices(read_outline_file<K>(by_name, Outline_format::geojson,
                                                Feature_selection::by_property("name", "F")),
                           f));
  BOOST_TEST(same_vertices(read_geojson_polygon_file<K>(by_name, Feature_selection::from_index(0)), e));

  // Strings compare their text, other values their compact JSON text: the
  // string "5" and the number 5 are both "5"; the number 5.0 is "5.0".
  const std::string collection =
      R"({"type": "FeatureCollection", "features": [)"
      R"({"type": "Feature", "properties": {"code": 5, "size": 5.0, "tags": [1, "a"], "ok": true},)"
      R"( "geometry": {"type": "Polygon", "coordinates": [[[0, 0], [1, 0], [0, 1], [0, 0]]]}},)"
      R"({"type": "Feature", "properties": {"code": "7", "size": 1e3, "tags": {"b": 2}, "ok": false, "name": "Zürich"},)"
      R"( "geometry": {"type": "Polygon", "coordinates": [[[0, 0], [2, 0], [2, 2], [0, 2], [0, 0]]]}},)"
      R"(7, {"type": "Feature", "properties": null, "geometry": null}]})";
  const auto size_of = [&](const std::string& key, const std::string& value) {
    return read_geojson_polygon<K>(collection, Feature_selection::by_property(key, value)).size();
  };
  BOOST_TEST(size_of("code", "5") == 3u);
  BOOST_TEST(size_of("code", "7") == 4u);
  BOOST_TEST(size_of("size", "5.0") == 3u);
  BOOST_TEST(size_of("size", "1000.0") == 4u);
  BOOST_TEST(size_of("tags", "[1,\"a\"]") == 3u);
  BOOST_TEST(size_of("tags", "{\"b\":2}") == 4u);
  BOOST_TEST(size_of("ok", "true") == 3u);
  BOOST_TEST(size_of("ok", "false") == 4u);
  BOOST_TEST(size_of("name", "Zürich") == 4u);
}

BOOST_AUTO_TEST_CASE(property_selection_errors_say_how_many_matched) {
  const std::string by_name = data_path("io/glyphs_by_name.geojson");
  const auto error_of = [&](const std::string& text, const Feature_selection& selection) {
    return selection_error_of([&] { read_geojson_polygon<Epick>(text, selection); },
                              selection.key() + "=" + selection.value());
  };
  const std::string text = internal::read_text_file(by_name);
  const auto none = error_of(text, Feature_selection::by_property("name", "G"));
  BOOST_TEST(std::string(none.what()) ==
             "no feature has the property name = 'G' (0 of 3 match); the values of name are 'E', 'F', 'triangle'");
  BOOST_TEST(static_cast<int>(none.reason()) == static_cast<int>(Feature_selection_error::Reason::no_match));
  BOOST_TEST(none.feature_count() == 3u);
  BOOST_TEST(none.match_count() == 0u);
  // Values are not converted: the number 12 is not "12.0".
  BOOST_TEST(std::string(error_of(text, Feature_selection::by_property("sides", "12.0")).what()) ==
             "no feature has the property sides = '12.0' (0 of 3 match); the values of sides are '12', '10', '3'");
  BOOST_TEST(std::string(error_of(text, Feature_selection::by_property("colour", "red")).what()) ==
             "no feature has the property colour = 'red' (0 of 3 match); no feature has a property 'colour', the "
             "properties are 'kind', 'name', 'serif', 'sides'");
  const auto several = error_of(text, Feature_selection::by_property("kind", "letter"));
  BOOST_TEST(std::string(several.what()) ==
             "2 of the 3 features have the property kind = 'letter' (features 0, 1); choose by a property whose "
             "value is unique, or by index");
  BOOST_TEST(static_cast<int>(several.reason()) ==
             static_cast<int>(Feature_selection_error::Reason::several_matches));
  BOOST_TEST(several.match_count() == 2u);
  BOOST_TEST(several.feature_count() == 3u);

  // A few values are shown, then how many more there are; a few indices.
  std::string many = R"({"type": "FeatureCollection", "features": [)";
  for (int k = 0; k < 8; ++k)
    many += std::string(k ? "," : "") + R"({"type": "Feature", "properties": {"id": )" + std::to_string(k % 7) +
            R"(, "same": 1}, "geometry": null})";
  many += "]}";
  BOOST_TEST(std::string(error_of(many, Feature_selection::by_property("id", "9")).what()) ==
             "no feature has the property id = '9' (0 of 8 match); the values of id are '0', '1', '2', '3', '4' "
             "and 2 more");
  BOOST_TEST(std::string(error_of(many, Feature_selection::by_property("same", "1")).what()) ==
             "8 of the 8 features have the property same = '1' (features 0, 1, 2, 3, 4, ...); choose by a property "
             "whose value is unique, or by index");
  const std::string empty = R"({"type": "FeatureCollection", "features": []})";
  BOOST_TEST(std::string(error_of(empty, Feature_selection::by_property("a", "b")).what()) ==
             "no feature has the property a = 'b' (0 of 0 match): the FeatureCollection has no features");
  const std::string bare = R"({"type": "FeatureCollection", "features": [)" +
                           feature_json(polygon_json(unit_square)) + "]}";
  BOOST_TEST(std::string(error_of(bare, Feature_selection::by_property("a", "b")).what()) ==
             "no feature has the property a = 'b' (0 of 1 match); the features have no properties");
  // A Feature is a collection of one; a bare geometry has no properties.
  const std::string feature = R"({"type": "Feature", "properties": {"a": "c"}, "geometry": )" +
                              polygon_json(unit_square) + "}";
  BOOST_TEST(read_geojson_polygon<Epick>(feature, Feature_selection::by_property("a", "c")).size() == 4u);
  BOOST_TEST(std::string(error_of(feature, Feature_selection::by_property("a", "b")).what()) ==
             "no feature has the property a = 'b' (0 of 1 match); the values of a are 'c'");
  const auto geometry = error_of(polygon_json(unit_square), Feature_selection::by_property("a", "b"));
  BOOST_TEST(std::string(geometry.what()) ==
             "a property (a = 'b') was given to choose a feature, but the GeoJSON document is a Polygon, which has "
             "no properties");
  BOOST_TEST(static_cast<int>(geometry.reason()) ==
             static_cast<int>(Feature_selection_error::Reason::not_a_collection));
  // Echoed keys and values are cut.
  const std::string long_value(100, 'v');
  BOOST_TEST(contains(error_of(text, Feature_selection::by_property("name", long_value)).what(),
                      "name = '" + std::string(40, 'v') + "...'"));
  // The index errors are Feature_selection_errors too, and still Invalid_argument_errors.
  const auto out_of_range = error_of(text, Feature_selection::by_index(3));
  BOOST_TEST(std::string(out_of_range.what()) == "feature index 3 is out of range: the FeatureCollection has 3 features");
  BOOST_TEST(static_cast<int>(out_of_range.reason()) ==
             static_cast<int>(Feature_selection_error::Reason::index_out_of_range));
  BOOST_TEST(static_cast<int>(error_of(text, Feature_selection()).reason()) ==
             static_cast<int>(Feature_selection_error::Reason::none_given));
  BOOST_CHECK_THROW(read_geojson_polygon<Epick>(text, Feature_selection::by_property("kind", "letter")),
                    Invalid_argument_error);
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(svg_path)

BOOST_AUTO_TEST_CASE(curves_that_are_lines_or_points_are_read_as_lines_or_duplicate_vertices) {
  // SVG 2 implementation notes F.6.2, F.6.6: an arc with a zero radius is a
  // line to its end point, an arc to its own start is omitted (here: a
  // duplicate vertex, merged later like any other); a Bezier whose points are
  // all equal is a zero-length segment.
  struct Case {
    std::string path;
    Ring ring;
  };
  const std::vector<Case> cases = {
      {"M0 0 A0 5 0 0 1 10 0 L10 10 Z", {{0, 0}, {10, 0}, {10, 10}}},
      {"M0 0 A5 0 30 1 0 10 0 L10 10 Z", {{0, 0}, {10, 0}, {10, 10}}},
      {"M0 0 a-0 -0 0 0 1 10 0 l0 10 z", {{0, 0}, {10, 0}, {10, 10}}},
      {"M0 0 L10 0 A5 5 0 1 1 10 0 L10 10 Z", {{0, 0}, {10, 0}, {10, 0}, {10, 10}}},
      {"M0 0 L10 0 a5 5 0 1 1 0 0 L10 10 Z", {{0, 0}, {10, 0}, {10, 0}, {10, 10}}},
      {"M0 0 L10 0 C10 0 10 0 10 0 L10 10", {{0, 0}, {10, 0}, {10, 0}, {10, 10}}},
      {"M0 0 L10 0 c0 0 0 0 0 0 q0 0 0 0 L10 10", {{0, 0}, {10, 0}, {10, 0}, {10, 0}, {10, 10}}},
      // S and T after a point reflect a point: still a point.
      {"M0 0 L10 0 Q10 0 10 0 T10 0 S10 0 10 0 L10 10", {{0, 0}, {10, 0}, {10, 0}, {10, 0}, {10, 0}, {10, 10}}},
  };
  for (const Case& c : cases) {
    const auto polygon = read_svg_path_polygon<Epick>(c.path);
    BOOST_TEST(ring_of(polygon) == c.ring, c.path);
    BOOST_TEST(check_outline(polygon).is_valid(), c.path << ": " << check_outline(polygon).reason);
    // In a document too, where the CLI reads polygons.
    BOOST_TEST(ring_of(read_svg_polygon<Epick>("<svg><path d='" + c.path + "'/></svg>")) == c.ring, c.path);
  }
  BOOST_TEST(ring_of(read_svg_path_polygon_file<Epick>(data_path("io/degenerate_curves.svgpath"))) ==
             (Ring{{0, 0}, {10, 0}, {10, 0}, {10, 0}, {10, 0}, {10, 10}}));
}

BOOST_AUTO_TEST_CASE(transforms_of_the_path_and_the_groups_around_it_apply) {
  struct Case {
    std::string document;
    Ring ring;
  };
  const std::string square = "d='M0 0 L2 0 L2 1 L0 1 Z'";
  const std::vector<Case> cases = {
      {"<svg><path transform='translate(10)' " + square + "/></svg>", {{10, 0}, {12, 0}, {12, 1}, {10, 1}}},
      {"<svg><path transform='translate(10, -5)' " + square + "/></svg>", {{10, -5}, {12, -5}, {12, -4}, {10, -4}}},
      {"<svg><path transform='scale(3)' " + square + "/></svg>", {{0, 0}, {6, 0}, {6, 3}, {0, 3}}},
      {"<svg><path transform='scale(3 -2)' " + square + "/></svg>", {{0, 0}, {6, 0}, {6, -2}, {0, -2}}},
      {"<svg><path transform='rotate(90)' " + square + "/></svg>", {{0, 0}, {0, 2}, {-1, 2}, {-1, 0}}},
      {"<svg><path transform='rotate(-90 1 1)' " + square + "/></svg>", {{0, 2}, {0, 0}, {1, 0}, {1, 2}}},
      {"<svg><path transform='rotate(180,1,0.5)' " + square + "/></svg>", {{2, 1}, {0, 1}, {0, 0}, {2, 0}}},
      {"<svg><path transform='skewX(45)' " + square + "/></svg>", {{0, 0}, {2, 0}, {3, 1}, {1, 1}}},
      {"<svg><path transform='skewY(45)' " + square + "/></svg>", {{0, 0}, {2, 2}, {2, 3}, {0, 1}}},
      {"<svg><path transform='matrix(1 2 3 4 5 6)' " + square + "/></svg>", {{5, 6}, {7, 10}, {10, 14}, {8, 10}}},
      // A list applies right to left: scale first, then translate.
      {"<svg><path transform=' translate(10,0) ,scale(2)\n' " + square + "/></svg>",
       {{10, 0}, {14, 0}, {14, 2}, {10, 2}}},
      {"<svg><path transform='scale(2)translate(10,0)' " + square + "/></svg>", {{20, 0}, {24, 0}, {24, 2}, {20, 2}}},
      // Enclosing groups apply outside the path's own transform, outermost last.
      {"<svg><g transform='translate(100 0)'><g><g transform='scale(2)'><path transform='translate(1 0)' " + square +
           "/></g></g></g></svg>",
       {{102, 0}, {106, 0}, {106, 2}, {102, 2}}},
      // Closed groups and self-closing elements do not apply.
      {"<svg><g transform='scale(5)'></g><g transform='scale(7)'/><svg:g transform='translate(1 1)'>"
       "<rect transform='scale(9)'/><path " + square + "/></svg:g></svg>",
       {{1, 1}, {3, 1}, {3, 2}, {1, 2}}},
  };
  const auto near_ring = [](const Ring& a, const Ring& b) {
    if (a.size() != b.size()) return false;
    for (std::size_t k = 0; k < a.size(); ++k)
      if (std::fabs(a[k][0] - b[k][0]) > 1e-12 || std::fabs(a[k][1] - b[k][1]) > 1e-12) return false;
    return true;
  };
  for (const Case& c : cases) {
    const Ring read = ring_of(read_svg_polygon<Epick>(c.document));
    // Exact but for the skews (tan 45 degrees is not 1 in double).
    if (c.document.find("skew") == std::string::npos) BOOST_TEST(read == c.ring, c.document);
    BOOST_TEST(near_ring(read, c.ring), c.document);
    BOOST_TEST(read_svg_text(c.document) == read, c.document);
  }
  // Bare path data has no attributes: taken as written.
  BOOST_TEST(ring_of(read_svg_path_polygon<Epick>("M0 0 L2 0 L2 1 L0 1 Z")) == (Ring{{0, 0}, {2, 0}, {2, 1}, {0, 1}}));

  const std::vector<Error_case> errors = {
      {"<svg><path transform='translate(1' d='M0 0 1 0 0 1'/></svg>", 1, 34, "a number (an argument of translate), "
                                                                             "reached the end of the transform attribute"},
      {"<svg><path transform='move(1)' d='M0 0 1 0 0 1'/></svg>", 1, 23,
       "expected a transform (matrix, translate, scale, rotate, skewX or skewY), found 'm'"},
      {"<svg><path transform='scale 2' d='M0 0 1 0 0 1'/></svg>", 1, 29, "expected '(' after scale, found '2'"},
      {"<svg><path transform='scale(1 2 3)' d='M0 0 1 0 0 1'/></svg>", 1, 33,
       "expected ')' closing scale (it takes at most 2 numbers), found '3'"},
      {"<svg><path transform='matrix(1 2 3)' d='M0 0 1 0 0 1'/></svg>", 1, 35, "expected matrix with 6 numbers, found 3"},
      {"<svg><path transform='rotate(1 2)' d='M0 0 1 0 0 1'/></svg>", 1, 33, "expected rotate with 1 or 3 numbers"},
      {"<svg><path transform='scale()' d='M0 0 1 0 0 1'/></svg>", 1, 29, "a number (an argument of scale), found ')'"},
      {"<svg><path transform='scale(2),' d='M0 0 1 0 0 1'/></svg>", 1, 32, "a transform after ','"},
      {"<svg><g transform='scale(1e999)'><path d='M0 0 1 0 0 1'/></g></svg>", 1, 26,
       "a number within the range of a double (1e999 is not)"},
      {"<svg><g transform='scale(1e300)'>\n<path transform='scale(1e300)' d='M0 0 1 0 0 1'/></g></svg>", 1, 20,
       "a transform that keeps the path within the range of a double"},
      {"<svg><path transform='skewX(90)' d='M0 0 1 0 0 1'/></svg>", 1, 23, "within the range of a double"},
  };
  for (const Error_case& c : errors) {
    const Parse_error e = parse_error_of([&] { read_svg_polygon<Epick>(c.text); }, c.text);
    BOOST_TEST(e.line() == c.line, c.text << " -> " << e.what());
    BOOST_TEST(e.column() == c.column, c.text << " -> " << e.what());
    BOOST_TEST(contains(e.what(), c.says), c.text << " -> " << e.what());
  }
}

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
  // The first subpath ends at Z or at the next moveto; the rest is parsed
  // (curves allowed there) but ignored.
  const std::vector<std::string> paths = {
      "M 0 0 L 4 0 L 4 3 Z M 1 1 L 2 1 L 2 2 Z", "M 0 0 L 4 0 L 4 3 z m 1 1 c 1 1 2 2 3 3",
      "M 0 0 L 4 0 L 4 3 M 9 9 L 8 8 A 1 1 0 0 1 5 5", "M 0 0 L 4 0 L 4 3 Z L 7 7 Q 1 1 2 2 T 3 3 s 1 1 2 2"};
  for (const std::string& path : paths) {
    const Ring ring = ring_of(read_svg_path_polygon<Epick>(path));
    BOOST_TEST(ring == (Ring{{0, 0}, {4, 0}, {4, 3}}), path);
  }
  // Vertex k is the k-th point visited: a zero-length line is a vertex.
  const Ring repeated = ring_of(read_svg_path_polygon<Epick>("M 0 0 L 0 0 L 4 0 4 0 L 4 3 Z"));
  BOOST_TEST(repeated == (Ring{{0, 0}, {0, 0}, {4, 0}, {4, 0}, {4, 3}}));
  // Malformed data after the first subpath is still an error.
  const std::vector<Error_case> cases = {
      {"M 0 0 L 4 0 L 4 3 M 9 9 L", 1, 26, "expected a number after L, reached the end of the path data"},
      {"M 0 0 L 4 0 L 4 3 Z L 7 7 ???", 1, 27, "expected a path command or a number, found '?'"},
      {"M 0 0 L 4 0 L 4 3 Z 5 5", 1, 21, "expected a path command after Z (it takes no numbers), found '5'"},
      {"M 0 0 L 4 0 L 4 3 Z\nm 1 1 c 1 1 2 2 3", 2, 18, "a number (the y coordinate of the end point)"},
  };
  for (const Error_case& c : cases) {
    const Parse_error e = parse_error_of([&] { read_svg_path_polygon<Epick>(c.text); }, c.text);
    BOOST_TEST(e.line() == c.line, c.text << " -> " << e.what());
    BOOST_TEST(e.column() == c.column, c.text << " -> " << e.what());
    BOOST_TEST(contains(e.what(), c.says), c.text << " -> " << e.what());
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
       "expected a polygonal command (M, L, H, V or Z), found the curve command 'C' (a polygon cannot hold it; "
       "read curved paths as curved outlines)"},
      {"M 0 0\nL 1 0\n  a 5 5 0 0 1 0 1", 3, 3, "found the curve command 'a'"},
      {"M 0 0 L 1 0 q 1 1 2 2", 1, 13, "found the curve command 'q'"},
      {"M 0 0 1 0 0 1 t 1 1 Z M 1 1 S 1 1 2 2", 1, 15, "found the curve command 't'"},
      // The second argument group of a C is the curve: reported there.
      {"M 0 0 L 1 0 C 1 0 1 0 1 0 1 1 2 2 3 3", 1, 27, "found the curve command 'C'"},
      {"M 0 0 L 1 0 X 1 2", 1, 13, "expected a path command (M, L, H, V, C, S, Q, T, A or Z), found 'X'"},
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
      {"io/bad_curve.svg", 5, 18, "found the curve command 'Q'"},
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
      {"\xEF\xBB\xBF<svg>\n<path d='M 0 0 L 1 0 T 1 1'/></svg>", 2, 22, "found the curve command 'T'"},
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

#include <fuzzymorph/curve/flatten_curve.h>
#include <fuzzymorph/io/internal/svg_path_parser.h>
#include <fuzzymorph/io/read_svg_path_curve.h>
#include <fuzzymorph/polygon/normalize_outline.h>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

BOOST_AUTO_TEST_SUITE(svg_path_curves)

namespace {

std::string str(const Plane_point& p) {
  std::ostringstream out;
  out << std::setprecision(17) << '(' << p[0] << ", " << p[1] << ')';
  return out.str();
}

/// Equal within `tolerance` relative to the larger coordinate (at least 1).
bool near(const Plane_point& a, const Plane_point& b, double tolerance = 1e-12) {
  const double scale = std::max({1.0, std::fabs(a[0]), std::fabs(a[1]), std::fabs(b[0]), std::fabs(b[1])});
  return std::fabs(a[0] - b[0]) <= tolerance * scale && std::fabs(a[1] - b[1]) <= tolerance * scale;
}

bool near(double a, double b, double tolerance = 1e-12) {
  return std::fabs(a - b) <= tolerance * std::max({1.0, std::fabs(a), std::fabs(b)});
}

/// The segment has `kind` and exactly the control points `points` (start first).
void check_segment(const Curve_segment& segment, Segment_kind kind, const std::vector<Plane_point>& points,
                   const std::string& label) {
  BOOST_TEST((segment.kind() == kind), label << ": kind " << static_cast<int>(segment.kind()));
  if (segment.kind() != kind) return;
  const int last = kind == Segment_kind::arc ? 1 : segment.degree();
  BOOST_TEST(static_cast<std::size_t>(last + 1) == points.size(), label);
  for (int k = 0; k <= last && static_cast<std::size_t>(k) < points.size(); ++k) {
    const Plane_point& p = kind == Segment_kind::arc ? (k == 0 ? segment.start() : segment.end())
                                                     : segment.control_point(k);
    BOOST_TEST((p == points[static_cast<std::size_t>(k)]),
               label << ": point " << k << " is " << str(p) << ", expected " << str(points[static_cast<std::size_t>(k)]));
  }
}

/// The outline has exactly these segments.
void check_segments(const Curved_outline_2& outline,
                   const std::vector<std::pair<Segment_kind, std::vector<Plane_point>>>& expected,
                   const std::string& label) {
  BOOST_TEST(outline.size() == expected.size(), label);
  for (std::size_t k = 0; k < outline.size() && k < expected.size(); ++k)
    check_segment(outline.segments[k], expected[k].first, expected[k].second, label + ", segment " + std::to_string(k));
}

const Segment_kind line = Segment_kind::line, quadratic = Segment_kind::quadratic, cubic = Segment_kind::cubic,
                   arc = Segment_kind::arc;

/// The single arc the path data starts with.
Curve_segment first_arc(const std::string& path) {
  const Curved_outline_2 outline = read_svg_path_curve(path).outline;
  BOOST_REQUIRE_MESSAGE(!outline.segments.empty() && outline.segments.front().kind() == arc, "no arc in " << path);
  return outline.segments.front();
}

std::string number(double x) {
  std::ostringstream out;
  out << std::setprecision(17) << x;
  return out.str();
}

const double pi = 3.14159265358979323846;

}  // namespace

BOOST_AUTO_TEST_CASE(lines_and_beziers_absolute_and_relative) {
  for (const std::string path : {"M0 0 C1 2 3 4 5 6", "m0 0 c1 2 3 4 5 6", "M0,0C1,2,3,4,5,6z", "M0 0c1 2 3 4 5 6Z"})
    check_segments(read_svg_path_curve(path).outline,
                  {{cubic, {{0, 0}, {1, 2}, {3, 4}, {5, 6}}}, {line, {{5, 6}, {0, 0}}}}, path);
  // Every relative control point is relative to the segment's start.
  for (const std::string path : {"M10 10 C11 12 13 14 15 16", "M10 10 c1 2 3 4 5 6", "m10 10 c1 2 3 4 5 6"})
    check_segments(read_svg_path_curve(path).outline,
                  {{cubic, {{10, 10}, {11, 12}, {13, 14}, {15, 16}}}, {line, {{15, 16}, {10, 10}}}}, path);
  for (const std::string path : {"M1 1 Q2 3 4 5", "m1 1 q1 2 3 4"})
    check_segments(read_svg_path_curve(path).outline, {{quadratic, {{1, 1}, {2, 3}, {4, 5}}}, {line, {{4, 5}, {1, 1}}}},
                  path);
  for (const std::string path : {"M1 1 H4 V5 L1 5 Z", "m1 1 h3 v4 l-3 0 z", "M1 1 H4 V5 H1"})
    check_segments(read_svg_path_curve(path).outline,
                   {{line, {{1, 1}, {4, 1}}}, {line, {{4, 1}, {4, 5}}}, {line, {{4, 5}, {1, 5}}}, {line, {{1, 5}, {1, 1}}}},
                   path);
  // H and V repeat too.
  check_segments(read_svg_path_curve("M1 1 h1 2 v2 2 L1 5").outline,
                 {{line, {{1, 1}, {2, 1}}},
                  {line, {{2, 1}, {4, 1}}},
                  {line, {{4, 1}, {4, 3}}},
                  {line, {{4, 3}, {4, 5}}},
                  {line, {{4, 5}, {1, 5}}},
                  {line, {{1, 5}, {1, 1}}}},
                 "M1 1 h1 2 v2 2 L1 5");
  // Implicit repeats: a second argument group is a second segment.
  for (const std::string path : {"M0 0 C1 1 2 2 3 3 4 4 5 5 6 6", "m0 0 c1 1 2 2 3 3 1 1 2 2 3 3", "M0 0C1 1 2 2 3 3,4 4 5 5 6 6"})
    check_segments(read_svg_path_curve(path).outline,
                  {{cubic, {{0, 0}, {1, 1}, {2, 2}, {3, 3}}},
                   {cubic, {{3, 3}, {4, 4}, {5, 5}, {6, 6}}},
                   {line, {{6, 6}, {0, 0}}}},
                  path);
  for (const std::string path : {"M0 0 Q1 1 2 0 3 -1 4 0", "m0 0 q1 1 2 0 1 -1 2 0"})
    check_segments(read_svg_path_curve(path).outline,
                  {{quadratic, {{0, 0}, {1, 1}, {2, 0}}}, {quadratic, {{2, 0}, {3, -1}, {4, 0}}}, {line, {{4, 0}, {0, 0}}}},
                  path);
  // Pairs after M are lines, after m relative lines.
  check_segments(read_svg_path_curve("M 1 1 2 2 3 3").outline,
                {{line, {{1, 1}, {2, 2}}}, {line, {{2, 2}, {3, 3}}}, {line, {{3, 3}, {1, 1}}}}, "M 1 1 2 2 3 3");
  check_segments(read_svg_path_curve("m 1 1 2 2 3 3").outline,
                {{line, {{1, 1}, {3, 3}}}, {line, {{3, 3}, {6, 6}}}, {line, {{6, 6}, {1, 1}}}}, "m 1 1 2 2 3 3");
}

BOOST_AUTO_TEST_CASE(the_parser_records_subpaths_offsets_and_the_point_after_z) {
  // After Z the current point is the subpath's start: a relative command
  // there is relative to it, and starts a new subpath at it.
  const internal::Svg_path path = internal::parse_svg_path_data("M1 1 L5 1 5 5 Z l2 3 z m1 0 c1 1 2 2 3 3 Z");
  BOOST_REQUIRE(path.size() == 3u);
  BOOST_TEST((path[0].start == Plane_point{1, 1}));
  BOOST_TEST(path[0].closed);
  BOOST_TEST(path[0].segments.size() == 2u);
  BOOST_TEST(path[0].segments[0].offset == 5u);   // the letter L
  BOOST_TEST(path[0].segments[1].offset == 10u);  // its second argument group
  BOOST_TEST(path[0].segments[1].command == 'L');
  BOOST_TEST((path[1].start == Plane_point{1, 1}));
  BOOST_TEST(path[1].offset == 16u);
  BOOST_REQUIRE(path[1].segments.size() == 1u);
  check_segment(path[1].segments[0].segment, line, {{1, 1}, {3, 4}}, "l2 3 after Z");
  BOOST_TEST(path[1].segments[0].command == 'l');
  BOOST_TEST(path[1].closed);
  // m after z: relative to the start of the closed subpath.
  BOOST_TEST((path[2].start == Plane_point{2, 1}));
  BOOST_REQUIRE(path[2].segments.size() == 1u);
  check_segment(path[2].segments[0].segment, cubic, {{2, 1}, {3, 2}, {4, 3}, {5, 4}}, "c after m after z");
  BOOST_TEST(path[2].closed);

  // Implicit linetos after M report L and the offset of their pair;
  // degenerate segments are recorded.
  const internal::Svg_path implicit = internal::parse_svg_path_data("M 0 0 1 0 L 1 0 m 5 5");
  BOOST_REQUIRE(implicit.size() == 2u);
  BOOST_REQUIRE(implicit[0].segments.size() == 2u);
  BOOST_TEST(implicit[0].segments[0].offset == 6u);
  BOOST_TEST(implicit[0].segments[0].command == 'L');
  BOOST_TEST(implicit[0].segments[1].segment.is_degenerate());
  BOOST_TEST(!implicit[0].closed);
  BOOST_TEST((implicit[1].start == Plane_point{6, 5}));
  BOOST_TEST(implicit[1].segments.empty());
}

BOOST_AUTO_TEST_CASE(s_and_t_reflect_the_previous_control_point) {
  using Expected = std::vector<std::pair<Segment_kind, std::vector<Plane_point>>>;
  // S after C: the reflection of C's second control point about the current point.
  const Expected s_after_c = {{cubic, {{0, 0}, {1, 2}, {3, 4}, {5, 5}}},
                              {cubic, {{5, 5}, {7, 6}, {9, 8}, {10, 10}}},
                              {line, {{10, 10}, {0, 0}}}};
  for (const std::string path : {"M0 0 C1 2 3 4 5 5 S9 8 10 10", "m0 0 c1 2 3 4 5 5 s4 3 5 5", "M0 0 C1 2 3 4 5 5 s4 3 5 5"})
    check_segments(read_svg_path_curve(path).outline, s_after_c, path);
  // S after S reflects the previous S's second control point (also in an implicit repeat).
  for (const std::string path : {"M0 0 C1 2 3 4 5 5 S9 8 10 10 S12 16 20 20", "M0 0 C1 2 3 4 5 5 S9 8 10 10 12 16 20 20"})
    check_segments(read_svg_path_curve(path).outline,
                  {s_after_c[0], s_after_c[1], {cubic, {{10, 10}, {11, 12}, {12, 16}, {20, 20}}}, {line, {{20, 20}, {0, 0}}}},
                  path);
  // S after anything else (L, Q, a first S): the first control point is the current point.
  check_segments(read_svg_path_curve("M0 0 L5 5 S9 8 10 10").outline,
                {{line, {{0, 0}, {5, 5}}}, {cubic, {{5, 5}, {5, 5}, {9, 8}, {10, 10}}}, {line, {{10, 10}, {0, 0}}}},
                "S after L");
  check_segments(read_svg_path_curve("M0 0 Q2 4 5 5 S9 8 10 10").outline,
                {{quadratic, {{0, 0}, {2, 4}, {5, 5}}}, {cubic, {{5, 5}, {5, 5}, {9, 8}, {10, 10}}},
                 {line, {{10, 10}, {0, 0}}}},
                "S after Q");
  check_segments(read_svg_path_curve("M0 0 S9 8 10 10").outline,
                {{cubic, {{0, 0}, {0, 0}, {9, 8}, {10, 10}}}, {line, {{10, 10}, {0, 0}}}}, "S first");
  // T after Q reflects Q's control point; T after T chains the reflections.
  const Expected t_after_q = {{quadratic, {{0, 0}, {2, 4}, {5, 5}}},
                              {quadratic, {{5, 5}, {8, 6}, {10, 10}}},
                              {quadratic, {{10, 10}, {12, 14}, {12, 20}}},
                              {line, {{12, 20}, {0, 0}}}};
  for (const std::string path : {"M0 0 Q2 4 5 5 T10 10 T12 20", "M0 0 Q2 4 5 5 T10 10 12 20", "m0 0 q2 4 5 5 t5 5 2 10"})
    check_segments(read_svg_path_curve(path).outline, t_after_q, path);
  // A T that ends where it starts still passes its control point on.
  check_segments(read_svg_path_curve("M0 0 Q2 4 5 5 T5 5 T10 10").outline,
                {{quadratic, {{0, 0}, {2, 4}, {5, 5}}},
                 {quadratic, {{5, 5}, {8, 6}, {5, 5}}},
                 {quadratic, {{5, 5}, {2, 4}, {10, 10}}},
                 {line, {{10, 10}, {0, 0}}}},
                "T loop then T");
  // T after a non-quadratic: the control point is the current point, and the next T reflects that.
  check_segments(read_svg_path_curve("M0 0 L5 5 T10 10 T12 20").outline,
                {{line, {{0, 0}, {5, 5}}},
                 {quadratic, {{5, 5}, {5, 5}, {10, 10}}},
                 {quadratic, {{10, 10}, {15, 15}, {12, 20}}},
                 {line, {{12, 20}, {0, 0}}}},
                "T after L");
  check_segments(read_svg_path_curve("M0 0 C1 2 3 4 5 5 T10 10").outline,
                {{cubic, {{0, 0}, {1, 2}, {3, 4}, {5, 5}}}, {quadratic, {{5, 5}, {5, 5}, {10, 10}}},
                 {line, {{10, 10}, {0, 0}}}},
                "T after C");
  // A closepath between breaks the reflection.
  const internal::Svg_path closed = internal::parse_svg_path_data("M0 0 Q2 4 5 5 Z T10 10");
  BOOST_REQUIRE(closed.size() == 2u);
  BOOST_REQUIRE(closed[1].segments.size() == 1u);
  check_segment(closed[1].segments[0].segment, quadratic, {{0, 0}, {0, 0}, {10, 10}}, "T after Z");
}

BOOST_AUTO_TEST_CASE(arcs_of_a_circle_with_every_flag_combination) {
  // The quarter from (5, 0) to (0, 5) of circles of radius 5: the small arcs
  // have |sweep| pi/2, the large ones 3 pi/2; sweep 1 is a positive angle.
  struct Case {
    const char* flags;
    Plane_point center;
    double sweep;
    Plane_point middle;
  };
  const double h = 5 / std::sqrt(2.0);
  const std::vector<Case> cases = {
      {"0 1", {0, 0}, pi / 2, {h, h}},
      {"0 0", {5, 5}, -pi / 2, {5 - h, 5 - h}},
      {"1 1", {5, 5}, 3 * pi / 2, {5 + h, 5 + h}},
      {"1 0", {0, 0}, -3 * pi / 2, {-h, -h}},
  };
  for (const Case& c : cases) {
    for (const std::string& path :
         {"M5 0 A5 5 0 " + std::string(c.flags) + " 0 5", "M5 0 a5 5 0 " + std::string(c.flags) + " -5 5"}) {
      const Curve_segment s = first_arc(path);
      BOOST_TEST(near(s.arc().center, c.center), path << ": centre " << str(s.arc().center));
      BOOST_TEST(near(s.arc().sweep_angle, c.sweep), path << ": sweep " << s.arc().sweep_angle);
      BOOST_TEST(near(s.arc().rx, 5), path);
      BOOST_TEST(near(s.arc().ry, 5), path);
      BOOST_TEST((s.point_at(0) == Plane_point{5, 0}), path);
      BOOST_TEST((s.point_at(1) == Plane_point{0, 5}), path);
      for (const double u : {0.0, 0.25, 0.5, 1.0}) {
        const Plane_point p = s.point_at(u);
        BOOST_TEST(near(std::hypot(p[0] - c.center[0], p[1] - c.center[1]), 5), path << " at " << u << ": " << str(p));
      }
      // The end of the angle range is the end point too.
      BOOST_TEST(near(s.arc().point_at_angle(s.arc().start_angle + s.arc().sweep_angle), Plane_point{0, 5}), path);
      BOOST_TEST(near(s.point_at(0.5), c.middle), path << ": middle " << str(s.point_at(0.5)));
    }
  }
  // Half circles: the large-arc flag does not matter, the sweep flag picks the side.
  for (const std::string large : {"0", "1"}) {
    const Curve_segment positive = first_arc("M-5 0 A5 5 0 " + large + " 1 5 0");
    BOOST_TEST(near(positive.arc().center, Plane_point{0, 0}));
    BOOST_TEST(near(positive.arc().sweep_angle, pi));
    BOOST_TEST(near(positive.point_at(0.5), Plane_point{0, -5}), str(positive.point_at(0.5)));
    const Curve_segment negative = first_arc("M-5 0 A5 5 0 " + large + " 0 5 0");
    BOOST_TEST(near(negative.arc().sweep_angle, -pi));
    BOOST_TEST(near(negative.point_at(0.5), Plane_point{0, 5}), str(negative.point_at(0.5)));
    BOOST_TEST(near(negative.point_at(0.25), Plane_point{-h, h}), str(negative.point_at(0.25)));
  }
}

BOOST_AUTO_TEST_CASE(arcs_of_a_rotated_ellipse) {
  // Two points of the ellipse with centre (1, 2), semi-axes 4 and 2, rotated 30 degrees.
  const double rotation = pi / 6, c = std::cos(rotation), s = std::sin(rotation);
  auto on_ellipse = [&](double a) {
    const double x = 4 * std::cos(a), y = 2 * std::sin(a);
    return Plane_point{1 + c * x - s * y, 2 + s * x + c * y};
  };
  const Plane_point p = on_ellipse(0.3), q = on_ellipse(2.0);
  auto residual = [&](const Plane_point& point) {
    const double dx = point[0] - 1, dy = point[1] - 2;
    const double x = c * dx + s * dy, y = -s * dx + c * dy;
    return (x / 4) * (x / 4) + (y / 2) * (y / 2) - 1;
  };
  const std::string absolute =
      "M" + number(p[0]) + " " + number(p[1]) + " A4 2 30 0 1 " + number(q[0]) + " " + number(q[1]);
  const std::string relative = "M" + number(p[0]) + " " + number(p[1]) + " a-4 -2 390 0 1 " + number(q[0] - p[0]) +
                               " " + number(q[1] - p[1]);
  for (const std::string& path : {absolute, relative}) {
    const Curve_segment arc_segment = first_arc(path);
    const Elliptical_arc& e = arc_segment.arc();
    BOOST_TEST(near(e.center, Plane_point{1, 2}), path << ": " << str(e.center));
    BOOST_TEST(near(e.rx, 4), path);
    BOOST_TEST(near(e.ry, 2), path);
    BOOST_TEST(near(std::remainder(e.rotation - rotation, 2 * pi), 0.0), path << ": " << e.rotation);
    BOOST_TEST(near(e.start_angle, 0.3), path << ": " << e.start_angle);
    BOOST_TEST(near(e.sweep_angle, 1.7), path << ": " << e.sweep_angle);
    for (const double u : {0.0, 0.25, 0.5, 0.75, 1.0})
      BOOST_TEST(std::fabs(residual(arc_segment.point_at(u))) <= 1e-12, path << " at " << u);
    BOOST_TEST(near(arc_segment.point_at(0.5), on_ellipse(1.15)), path);
  }
  // The other three arcs between the same points are on the other ellipse
  // or the other way round.
  const Curve_segment large_negative =
      first_arc("M" + number(p[0]) + " " + number(p[1]) + " A4 2 30 1 0 " + number(q[0]) + " " + number(q[1]));
  BOOST_TEST(near(large_negative.arc().center, Plane_point{1, 2}));
  BOOST_TEST(near(large_negative.arc().sweep_angle, 1.7 - 2 * pi));
  BOOST_TEST(near(large_negative.point_at(0.5), on_ellipse(0.3 + (1.7 - 2 * pi) / 2)));
}

BOOST_AUTO_TEST_CASE(arc_special_cases) {
  // Radii too small are scaled up (keeping their ratio): a half ellipse
  // through both end points, centred at their midpoint.
  for (const std::string path : {"M0 0 A2 1 0 0 1 8 4", "M0 0 A2 1 0 1 1 8 4", "M0 0 a0.2 0.1 0 0 1 8 4"}) {
    const Curve_segment s = first_arc(path);
    const Elliptical_arc& e = s.arc();
    BOOST_TEST(near(e.center, Plane_point{4, 2}), path << ": " << str(e.center));
    BOOST_TEST(near(e.rx / e.ry, 2), path);
    BOOST_TEST(near(e.rx, 4 * std::sqrt(2.0)), path << ": " << e.rx);
    BOOST_TEST(near(e.sweep_angle, pi), path);
    BOOST_TEST((s.point_at(1) == Plane_point{8, 4}), path);
    for (const double u : {0.0, 0.25, 0.5, 0.75, 1.0}) {
      const Plane_point q = s.point_at(u);
      const double x = (q[0] - 4) / e.rx, y = (q[1] - 2) / e.ry;
      BOOST_TEST(near(x * x + y * y, 1), path << " at " << u);
    }
    BOOST_TEST(near(e.point_at_angle(e.start_angle + e.sweep_angle), Plane_point{8, 4}), path);
  }
  const Curve_segment small_circle = first_arc("M0 0 A1 1 0 0 1 10 0");
  BOOST_TEST(near(small_circle.arc().rx, 5));
  BOOST_TEST(near(small_circle.point_at(0.5), Plane_point{5, -5}), str(small_circle.point_at(0.5)));

  // A zero radius makes a straight line.
  for (const std::string path : {"M0 0 A0 5 0 0 1 10 0 L10 10", "M0 0 A5 0 0 1 0 10 0 L10 10", "M0 0 a0 0 45 1 1 10 0 L10 10"})
    check_segments(read_svg_path_curve(path).outline,
                  {{line, {{0, 0}, {10, 0}}}, {line, {{10, 0}, {10, 10}}}, {line, {{10, 10}, {0, 0}}}}, path);
  // Equal end points: the arc is omitted.
  check_segments(read_svg_path_curve("M0 0 L10 0 A5 5 0 1 1 10 0 L10 10").outline,
                {{line, {{0, 0}, {10, 0}}}, {line, {{10, 0}, {10, 10}}}, {line, {{10, 10}, {0, 0}}}}, "equal end points");
  const internal::Svg_path recorded = internal::parse_svg_path_data("M0 0 L10 0 a5 5 0 1 1 0 0");
  BOOST_REQUIRE(recorded.front().segments.size() == 2u);
  BOOST_TEST((recorded.front().segments[1].segment.kind() == arc));
  BOOST_TEST(recorded.front().segments[1].segment.is_degenerate());

  // Negative radii are taken absolute.
  for (const std::string path : {"M5 0 A-5 5 0 0 1 0 5", "M5 0 A5 -5 0 0 1 0 5", "M5 0 A-5 -5 0 0 1 0 5"}) {
    const Curve_segment s = first_arc(path);
    BOOST_TEST(near(s.arc().center, Plane_point{0, 0}), path);
    BOOST_TEST(s.arc().rx == 5.0);
    BOOST_TEST(s.arc().ry == 5.0);
    BOOST_TEST(near(s.arc().sweep_angle, pi / 2), path);
  }

  // Flags are one character each and need no separator.
  const Curve_segment spaced = first_arc("M0 0 a 1 1 0 0 1 10 10");
  BOOST_TEST(near(spaced.arc().center, Plane_point{5, 5}));
  BOOST_TEST(near(spaced.arc().rx, 5 * std::sqrt(2.0)));
  BOOST_TEST(spaced.arc().sweep_angle > 0);
  for (const std::string path : {"M0 0 a1 1 0 0110 10", "M0 0a1,1,0,0,1,10,10", "M0 0 a1 1 0 0 1 10 10", "M0 0a1 1 0 01 10 10"}) {
    const Curve_segment s = first_arc(path);
    BOOST_TEST((s.end() == Plane_point{10, 10}), path);
    BOOST_TEST((s.arc().center == spaced.arc().center), path);
    BOOST_TEST(s.arc().rx == spaced.arc().rx, path);
    BOOST_TEST(s.arc().sweep_angle == spaced.arc().sweep_angle, path);
  }
  const Curve_segment compact_large = first_arc("M0 0 A5 5 0 11-10 0");
  BOOST_TEST((compact_large.end() == Plane_point{-10, 0}));
  BOOST_TEST(near(compact_large.arc().center, Plane_point{-5, 0}));
  BOOST_TEST(near(compact_large.arc().sweep_angle, pi));
  // Implicit repeats of arcs: two arcs.
  const Curved_outline_2 two = read_svg_path_curve("M0 0 A5 5 0 0 1 10 0 5 5 0 0 1 0 0").outline;
  BOOST_REQUIRE(two.size() == 2u);
  check_segment(two.segments[0], arc, {{0, 0}, {10, 0}}, "first arc");
  check_segment(two.segments[1], arc, {{10, 0}, {0, 0}}, "second arc");
  BOOST_TEST(near(two.segments[0].point_at(0.5), Plane_point{5, -5}));
  BOOST_TEST(near(two.segments[1].point_at(0.5), Plane_point{5, 5}));
}

BOOST_AUTO_TEST_CASE(the_first_subpath_is_closed_and_cleaned) {
  using Expected = std::vector<std::pair<Segment_kind, std::vector<Plane_point>>>;
  const Expected triangle = {{line, {{0, 0}, {4, 0}}}, {line, {{4, 0}, {4, 3}}}, {line, {{4, 3}, {0, 0}}}};
  for (const std::string path : {"M0 0 L4 0 L4 3", "M0 0 L4 0 L4 3 Z", "M0 0 L4 0 L4 3 L0 0", "M0 0 L4 0 L4 3 L0 0 z",
                                 "\xEF\xBB\xBFM0 0 L4 0 L4 3"}) {
    const Svg_curve curve = read_svg_path_curve(path);
    check_segments(curve.outline, triangle, path);
    BOOST_TEST(curve.ignored_subpaths == 0u, path);
  }
  // A curve back to the start needs no closing line.
  check_segments(read_svg_path_curve("M0 0 L4 0 Q4 3 0 0").outline,
                {{line, {{0, 0}, {4, 0}}}, {quadratic, {{4, 0}, {4, 3}, {0, 0}}}}, "curve back to the start");
  // Degenerate segments of every kind are dropped.
  check_segments(read_svg_path_curve("M0 0 L0 0 L4 0 L4 0 C4 0 4 0 4 0 Q4 0 4 0 T4 0 S4 0 4 0 l0 0 h0 v0 A1 1 0 0 1 4 0 "
                                    "L4 3 Z")
                    .outline,
                triangle, "degenerate segments");
  // Only the first subpath; the others with a non-degenerate segment are counted.
  const Svg_curve several = read_svg_path_curve("M0 0 L4 0 L4 3 Z M10 10 L11 10 M20 20 M30 30 L30 30 Z L7 7 z Z "
                                                "m1 1 c1 1 2 2 3 3");
  check_segments(several.outline, triangle, "several subpaths");
  BOOST_TEST(several.ignored_subpaths == 3u);
  BOOST_TEST(read_svg_path_curve("M0 0 L4 0 L4 3 M5 5").ignored_subpaths == 0u);
  BOOST_TEST(read_svg_path_curve("M0 0 L4 0 L4 3 M5 5 h0 Z z").ignored_subpaths == 0u);
  // Nothing left of the first subpath: not an outline.
  for (const std::string path : {"M1 1", "M1 1 L1 1 Z", "M0 0 Z M0 0 L5 5", "M1 1 M2 2 L3 3", "M1 1 A0 0 0 0 1 1 1"}) {
    try {
      read_svg_path_curve(path);
      BOOST_ERROR("no Invalid_outline_error for " << path);
    } catch (const Invalid_outline_error& e) {
      BOOST_TEST((e.defect() == Outline_defect::too_few_vertices), path);
    }
  }
}

BOOST_AUTO_TEST_CASE(documents_and_files) {
  const std::string document = "<?xml version='1.0'?>\n<svg><!-- <path d='M 9 9'/> -->\n"
                               "<path d='M0 0 Q 5 5 10 0 Z'/><path d='M 1 1 L 2 2'/></svg>";
  check_segments(read_svg_curve(document).outline,
                {{quadratic, {{0, 0}, {5, 5}, {10, 0}}}, {line, {{10, 0}, {0, 0}}}}, "document");
  check_segments(read_svg_path_curve_file(data_path("io/bad_curve.svg")).outline,
                {{line, {{1, 1}, {9, 1}}},
                 {line, {{9, 1}, {9, 9}}},
                 {quadratic, {{9, 9}, {5, 5}, {1, 9}}},
                 {line, {{1, 9}, {1, 1}}}},
                "bad_curve.svg");
  // The polygonal files give the polygon's edges.
  const auto e = read_wkt_polygon_file<Epick>(data_path("glyph_sans_E.wkt"));
  for (const std::string file : {"io/glyph_sans_E.svgpath", "io/glyph_sans_E.svg"}) {
    const Svg_curve curve = read_svg_path_curve_file(data_path(file));
    BOOST_TEST(curve.outline.is_polygonal(), file);
    BOOST_REQUIRE(curve.outline.size() == e.size());
    for (std::size_t k = 0; k < e.size(); ++k)
      BOOST_TEST((curve.outline.segments[k].start() == Plane_point{e[k].x(), e[k].y()}), file << " " << k);
  }
  const Parse_error in_document = parse_error_of(
      [&] { read_svg_curve("<svg>\n  <path d='M 0 0 A 1 1 0 2 1 5 5'/></svg>"); }, "arc flag in a document");
  BOOST_TEST(in_document.line() == 2u);
  BOOST_TEST(in_document.column() == 26u);
  BOOST_TEST(contains(in_document.what(), "the large-arc flag (0 or 1), found '2'"), in_document.what());
  try {
    read_svg_path_curve_file(data_path("io/no_such_shape.svgpath"));
    BOOST_FAIL("a missing file read");
  } catch (const Error& error) {
    BOOST_TEST(contains(error.what(), "cannot open"), error.what());
  }
}

BOOST_AUTO_TEST_CASE(malformed_path_data_is_rejected_with_its_position) {
  const std::vector<Error_case> cases = {
      {"", 1, 1, "expected path data starting with M or m, found empty input"},
      {"\xEF\xBB\xBF  ", 1, 3, "found empty input"},
      {"Q 1 1 2 2", 1, 1, "starting with a moveto command (M or m), found 'Q'"},
      // Arc flags.
      {"M0 0 A 1 1 0 2 1 5 5", 1, 14, "expected the large-arc flag (0 or 1), found '2'"},
      {"M0 0 a1 1 0 0210 10", 1, 14, "expected the sweep flag (0 or 1), found '2'"},
      {"M0 0 A 1 1 0 1.0 1 5 5", 1, 15, "expected the sweep flag (0 or 1), found '.'"},
      {"M0 0 A 1 1 0 -1 1 5 5", 1, 14, "expected the large-arc flag (0 or 1), found '-'"},
      // Missing arguments.
      {"M0 0 A 1 1 0 1", 1, 15, "expected the sweep flag (0 or 1), reached the end of the path data"},
      {"M0 0 A 1 1", 1, 11, "expected a number (the x-axis rotation), reached the end"},
      {"M0 0 A 1 1 0 0 1 5", 1, 19, "a number (the y coordinate of the end point), reached the end"},
      {"M0 0 A 1 1 0 0 1 5 5 6", 1, 23, "a number (the y radius), reached the end"},
      {"M0 0 A Z", 1, 8, "expected a number after A, found 'Z'"},
      {"M0 0 C 1 2 3 4 5 Z", 1, 18, "expected a number (the y coordinate of the end point), found 'Z'"},
      {"M0 0 C 1 2 3 4 5 6 7", 1, 21, "a number (the y coordinate of the first control point), reached the end"},
      {"M0 0 s 1 2 3", 1, 13, "a number (the y coordinate of the end point)"},
      {"M0 0 Q 1 2,", 1, 12, "a number (the x coordinate of the end point), reached the end"},
      {"M0 0 T 1", 1, 9, "a number (the y coordinate of the end point)"},
      {"M0 0 S 1 2 3 4,", 1, 16, "expected a number after ','"},
      // Numbers beyond the double range, written or reached.
      {"M0 0 Q 1 1e400 2 2", 1, 10, "a number within the range of a double (1e400 is not)"},
      {"M0 0 A 1e309 1 0 0 1 5 5", 1, 8, "within the range of a double (1e309 is not)"},
      {"m 1e308 0 c 1e308 0 0 0 1 1", 1, 13, "the relative step starting here leaves it"},
      {"M0 0 C0 0 -1e308 0 1e308 0 S 1 1 2 2", 1, 30, "a reflected control point within the range of a double"},
      {"M0 0 L1 0 1e308 1e308 L 1 1\nT 1e308 0 T 1 1", 2, 13, "a reflected control point"},
      // Unknown letters and characters.
      {"M0 0 B 1 1", 1, 6, "expected a path command (M, L, H, V, C, S, Q, T, A or Z), found 'B'"},
      {"M0 0 L 1 1 e 2", 1, 12, "found 'e'"},
      {"M0 0 L 1 1 \xE2\x82\xAC 2", 1, 12, "expected a path command or a number, found '\xE2\x82\xAC'"},
      // Garbage after the first subpath.
      {"M0 0 L1 0 L0 1 Z M 5 x", 1, 22, "expected a number (the y coordinate), found 'x'"},
      {"M0 0 L1 0 L0 1 Z 3", 1, 18, "a path command after Z (it takes no numbers), found '3'"},
      {"M0 0 L1 0 L0 1 z\nm 1 1 c 1 1 2 2 3", 2, 18, "the y coordinate of the end point), reached the end"},
      {"M 0 0\nL 1 0\nA 1 1 0 0 3 5 5", 3, 11, "the sweep flag (0 or 1), found '3'"},
  };
  for (const Error_case& c : cases) {
    const Parse_error e = parse_error_of([&] { read_svg_path_curve(c.text); }, c.text);
    BOOST_TEST(e.line() == c.line, c.text << " -> " << e.what());
    BOOST_TEST(e.column() == c.column, c.text << " -> " << e.what());
    BOOST_TEST(contains(e.what(), c.says), c.text << " -> " << e.what());
  }
}

BOOST_AUTO_TEST_CASE(curves_that_are_lines_or_points_read_the_same_as_polygons) {
  // The command line reads a path as a curve, and again as a polygon when
  // no curve is left (so vertex numbers are as written): both readers accept
  // zero-radius arcs, arcs to their start and Beziers of one point.
  for (const std::string path : {"M0 0 A0 5 0 0 1 10 0 L10 10 Z", "M0 0 L10 0 a5 5 0 1 1 0 0 L10 10 Z",
                                 "M0 0 L10 0 C10 0 10 0 10 0 q0 0 0 0 L10 10", "M0 0 A-0 4 0 0 1 10 0 0 -3 0 0 1 10 10"}) {
    const Svg_curve curve = read_svg_path_curve(path);
    BOOST_TEST(curve.outline.is_polygonal(), path);
    check_segments(curve.outline,
                   {{line, {{0, 0}, {10, 0}}}, {line, {{10, 0}, {10, 10}}}, {line, {{10, 10}, {0, 0}}}}, path);
    const auto polygon = read_svg_path_polygon<Epick>(path);
    const auto normalized = normalize_outline(polygon);
    BOOST_TEST(normalized.polygon.size() == 3u, path);
  }
  // A negative radius is taken absolute, radii too small are scaled up (F.6.6).
  const Curve_segment s = first_arc("M0 0 A-1 -1 0 0 1 10 0");
  BOOST_TEST(near(s.arc().rx, 5));
  BOOST_TEST(near(s.arc().center, Plane_point{5, 0}));
}

BOOST_AUTO_TEST_CASE(transforms_map_lines_beziers_and_arcs_exactly) {
  // Arcs under a non-uniform scale, a skew and a reflection: the mapped arc is
  // the image of the arc, point for point (the image of an ellipse is an
  // ellipse; its axes come from the singular value decomposition).
  const std::string d = "M0 0 L10 0 A5 3 30 0 1 10 10 Q5 15 0 10 C-2 8 -2 2 0 0 Z";
  const Curved_outline_2 plain = read_svg_path_curve(d).outline;
  // matrix(a b c d e f): (x, y) -> (a x + c y + e, b x + d y + f).
  const std::vector<std::pair<std::string, std::array<double, 6>>> maps = {
      {"scale(2 0.5)", {2, 0, 0, 0.5, 0, 0}},
      {"matrix(1 0.3 -0.7 2 5 -4)", {1, 0.3, -0.7, 2, 5, -4}},
      {"scale(-1 1)", {-1, 0, 0, 1, 0, 0}},
      {"translate(3 4) rotate(30)", {std::cos(pi / 6), std::sin(pi / 6), -std::sin(pi / 6), std::cos(pi / 6), 3, 4}},
      {"matrix(0.001 2 3 0.002 0 0)", {0.001, 2, 3, 0.002, 0, 0}},
  };
  for (const auto& [transform, m] : maps) {
    const auto map = [&m = m](const Plane_point& p) {
      return Plane_point{m[0] * p[0] + m[2] * p[1] + m[4], m[1] * p[0] + m[3] * p[1] + m[5]};
    };
    const std::string document = "<svg><g transform='" + transform + "'><path d='" + d + "'/></g></svg>";
    const Curved_outline_2 mapped = read_svg_curve(document).outline;
    BOOST_REQUIRE(mapped.size() == plain.size());
    for (std::size_t k = 0; k < plain.size(); ++k) {
      const Curve_segment& before = plain.segments[k];
      const Curve_segment& after = mapped.segments[k];
      BOOST_TEST((after.kind() == before.kind()), transform << ", segment " << k);
      BOOST_TEST((after.start() == map(before.start())), transform << ", segment " << k);
      BOOST_TEST((after.end() == map(before.end())), transform << ", segment " << k);
      for (const double u : {0.0, 0.1, 0.3, 0.5, 0.7, 0.9, 1.0})
        BOOST_TEST(near(after.point_at(u), map(before.point_at(u)), 1e-12),
                   transform << ", segment " << k << " at " << u << ": " << str(after.point_at(u)) << " against "
                             << str(map(before.point_at(u))));
      if (after.kind() == arc) {
        // Still on the arc at the ends (the centre parameterization agrees
        // with the stored end points), radii positive.
        const Elliptical_arc& e = after.arc();
        BOOST_TEST(e.rx >= 0);
        BOOST_TEST(e.ry >= 0);
        BOOST_TEST(near(e.point_at_angle(e.start_angle), after.start(), 1e-12), transform);
        BOOST_TEST(near(e.point_at_angle(e.start_angle + e.sweep_angle), after.end(), 1e-12), transform);
      }
    }
  }
  // A file with nested groups: translate(50 50) scale(2 1), then rotate(30,
  // 5, 5) skewX(10), then the path's matrix(1 0 0 -1 0 10), innermost first.
  const Curved_outline_2 nested = read_svg_path_curve_file(data_path("io/transformed.svg")).outline;
  BOOST_REQUIRE(nested.size() == 4u);
  const auto nested_map = [](Plane_point p) {
    p = {p[0], 10 - p[1]};
    p = {p[0] + std::tan(pi / 18) * p[1], p[1]};
    const double c = std::cos(pi / 6), s = std::sin(pi / 6), x = p[0] - 5, y = p[1] - 5;
    p = {5 + c * x - s * y, 5 + s * x + c * y};
    return Plane_point{50 + 2 * p[0], 50 + p[1]};
  };
  for (const auto& [k, point] : std::vector<std::pair<std::size_t, Plane_point>>{{0, {0, 0}}, {1, {10, 0}}, {2, {10, 10}},
                                                                                  {3, {0, 10}}})
    BOOST_TEST(near(nested.segments[k].start(), nested_map(point), 1e-12),
               k << ": " << str(nested.segments[k].start()) << " against " << str(nested_map(point)));
  BOOST_TEST((nested.segments[1].kind() == arc));

  // A reflection reverses the sweep; flattening follows the mapped arc.
  const Curved_outline_2 mirrored = read_svg_curve("<svg><path transform='scale(-1 1)' d='" + d + "'/></svg>").outline;
  BOOST_TEST(mirrored.segments[1].arc().sweep_angle == -plain.segments[1].arc().sweep_angle);
  const Flattened_curve flat = flatten_curve(mirrored);
  for (const Plane_point& p : flat.points) BOOST_TEST(std::isfinite(p[0]));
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
