// Reading WKT, validating outlines, normalizing them.
#include "test_support.h"

#include <fuzzymorph/exceptions.h>
#include <fuzzymorph/interpolation/Polygon_morpher_2.h>
#include <fuzzymorph/io/internal/bounded_read.h>
#include <fuzzymorph/io/read_wkt_polygon.h>
#include <fuzzymorph/polygon/check_outline.h>
#include <fuzzymorph/polygon/normalize_outline.h>

#include <boost/test/unit_test.hpp>

#include <algorithm>
#include <cmath>
#include <iterator>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

using namespace fuzzymorph;
using namespace fuzzymorph::test;

namespace {

/// The Parse_error that `text` raises (fails the test if none).
Parse_error parse_error_of(const std::string& text) {
  try {
    read_wkt_polygon<Epick>(text);
  } catch (const Parse_error& e) {
    return e;
  }
  BOOST_FAIL("no Parse_error for: " << text);
  return Parse_error("", 0, 0);
}

}  // namespace

BOOST_AUTO_TEST_SUITE(wkt)

BOOST_AUTO_TEST_CASE(reads_a_polygon_and_drops_the_closing_point) {
  const auto p = read_wkt_polygon<Epick>("POLYGON ((0 0, 4 0, 4 3, 0 3, 0 0))");
  BOOST_TEST(p.size() == 4u);
  BOOST_TEST(p[2].x() == 4.0);
  BOOST_TEST(p[2].y() == 3.0);
}

BOOST_AUTO_TEST_CASE(accepts_case_space_signs_and_exponents) {
  // Rings must be closed (OGC): the last point repeats the first, in any spelling.
  const auto p = read_wkt_polygon<Epick>("  polygon\n(( -1.5e1 +2 ,\t4. 0,.5 3E-1, -15 2.0 ))\n");
  BOOST_TEST(p.size() == 3u);
  BOOST_TEST(p[0].x() == -15.0);
  BOOST_TEST(p[0].y() == 2.0);
  BOOST_TEST(p[1].x() == 4.0);
  BOOST_TEST(p[2].x() == 0.5);
  BOOST_TEST(p[2].y() == 0.3);
}

BOOST_AUTO_TEST_CASE(reads_a_multipolygon_of_one_part) {
  const auto p = read_wkt_polygon<Epick>("MULTIPOLYGON (((0 0, 1 0, 0 1, 0 0)))");
  BOOST_TEST(p.size() == 3u);
}

BOOST_AUTO_TEST_CASE(every_shared_test_shape_reads_with_its_vertex_count) {
  // Vertex counts from ../shared/shapes/pairs.tsv (distinct ring vertices).
  const std::vector<std::pair<std::string, std::size_t>> shapes = {
      {"glyph_sans_E", 12}, {"glyph_sans_F", 10}, {"icon_cow", 248}, {"icon_deer", 255},
      {"country_italy_110m", 65}, {"state_colorado", 40}, {"prim_square", 4}};
  for (const auto& [name, count] : shapes) {
    const auto p = read_wkt_polygon_file<Epick>(data_path(name + ".wkt"));
    BOOST_TEST(p.size() == count, name);
    BOOST_TEST(check_outline(p).is_valid(), name << ": " << check_outline(p).reason);
  }
}

BOOST_AUTO_TEST_CASE(malformed_text_is_rejected_with_its_position) {
  struct Case {
    std::string text;
    std::size_t line, column;
    std::string says;
  };
  const std::vector<Case> cases = {
      {"", 1, 1, "empty input"},
      {"POINT (1 2)", 1, 1, "POLYGON or MULTIPOLYGON"},
      {"POLYGON ((0 0, 1 0, 1 1, 0 0) x", 1, 31, "',' or ')' after a ring"},
      {"POLYGON ((0 0, 1 0, 1 1 0 0))", 1, 25, "only 2D"},
      {"POLYGON ((0 0, 1 x, 1 1, 0 0))", 1, 18, "a number"},
      {"POLYGON ((0 0, 1 0,\n 1 1, 0 nan))", 2, 9, "a number"},
      {"POLYGON ((0 0, 1 0, 1 1e, 0 0))", 1, 25, "exponent"},
      {"POLYGON ((0 0, 1 0, 1 1, 0 0)) trailing", 1, 32, "end of input"},
      {"POLYGON EMPTY", 1, 9, "EMPTY"},
      {"POLYGON ((0 0, 1e999 0, 1 1, 0 0))", 1, 16, "range of a double"},
      {"MULTIPOLYGON (((0 0, 1 0, 0 1, 0 0)), ((5 5, 6 5, 5 6, 5 5)))", 1, 37, "one part"},
      {"POLYGON ((0 0, 1 0, 0 1, 0 0)", 1, 30, "reached the end"},
      {"POLYGON ((1.2.3 0, 1 0, 0 1))", 1, 11, "a number"},
  };
  for (const Case& c : cases) {
    const Parse_error e = parse_error_of(c.text);
    BOOST_TEST(e.line() == c.line, c.text << " -> " << e.what());
    BOOST_TEST(e.column() == c.column, c.text << " -> " << e.what());
    BOOST_TEST(contains(e.what(), c.says), c.text << " -> " << e.what());
  }
}

BOOST_AUTO_TEST_CASE(holes_are_rejected_with_a_clear_reason) {
  try {
    read_wkt_polygon<Epick>("POLYGON ((0 0, 9 0, 9 9, 0 9, 0 0), (1 1, 2 1, 2 2, 1 1))");
    BOOST_FAIL("holes accepted");
  } catch (const Invalid_outline_error& e) {
    BOOST_TEST(static_cast<int>(e.defect()) == static_cast<int>(Outline_defect::has_holes));
    BOOST_TEST(contains(e.what(), "1 interior ring"));
  }
}

BOOST_AUTO_TEST_CASE(an_input_beyond_the_size_limit_is_refused_before_it_fills_the_memory) {
  // An endless input (here a stream of spaces, as /dev/zero would be of
  // zeros) stops at the cap with a typed error naming the input and the cap.
  struct Endless : std::streambuf {
    char spaces[4096];
    Endless() {
      std::fill(std::begin(spaces), std::end(spaces), ' ');
      setg(spaces, spaces, std::end(spaces));
    }
    int_type underflow() override {
      setg(spaces, spaces, std::end(spaces));
      return traits_type::to_int_type(' ');
    }
  } endless;
  std::istream in(&endless);
  try {
    internal::read_stream_bounded(in, std::size_t{3} << 20, "endless");
    BOOST_FAIL("an endless input was read");
  } catch (const Input_too_large_error& e) {
    BOOST_TEST(contains(e.what(), "'endless' has more than 3 MiB, the input size limit"), e.what());
  }
  // Up to the cap, exactly, the text is read whole.
  std::istringstream exact(std::string(1000, 'x'));
  BOOST_TEST(internal::read_stream_bounded(exact, 1000, "exact").size() == 1000u);
  std::istringstream over(std::string(1001, 'x'));
  BOOST_CHECK_THROW(internal::read_stream_bounded(over, 1000, "over"), Input_too_large_error);
  // A file larger than the cap is refused by its size, before it is read;
  // within it, read whole.
  const std::string e_path = data_path("glyph_sans_E.wkt");
  try {
    internal::read_text_file(e_path, 100);
    BOOST_FAIL("a file beyond the limit was read");
  } catch (const Input_too_large_error& e) {
    BOOST_TEST(contains(e.what(), "bytes, more than 100 bytes, the input size limit"), e.what());
  }
  BOOST_TEST(internal::read_text_file(e_path).rfind("POLYGON", 0) == 0u);
  BOOST_TEST(internal::byte_count_text(300) == "300 bytes");
  BOOST_TEST(internal::byte_count_text(std::size_t{256} << 20) == "256 MiB");
}

BOOST_AUTO_TEST_CASE(missing_and_directory_files_are_errors) {
  BOOST_CHECK_THROW(read_wkt_polygon_file<Epick>(data_path("no_such_shape.wkt")), Error);
  BOOST_CHECK_THROW(read_wkt_polygon_file<Epick>(data_path("")), Error);
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(outline_validation)

BOOST_AUTO_TEST_CASE_TEMPLATE(rejects_each_defect_with_its_reason, K, Kernels) {
  struct Case {
    Ring ring;
    Outline_defect defect;
    std::string says;
  };
  const std::vector<Case> cases = {
      {{{0, 0}, {1, 0}}, Outline_defect::too_few_vertices, "2 distinct vertices"},
      {{{0, 0}, {1, 0}, {1, 0}, {0, 0}}, Outline_defect::too_few_vertices, "2 distinct vertices"},
      {{{0, 0}, {1, 1}, {3, 3}, {2, 2}}, Outline_defect::zero_area, "zero area"},
      // A bow tie: edges 0-1 and 2-3 cross at (1, 1).
      {{{0, 0}, {2, 2}, {2, 0}, {0, 2}}, Outline_defect::not_simple,
       "edge 0-1 and edge 2-3 intersect at (1, 1)"},
      // A vertex touching a non-adjacent edge.
      {{{0, 0}, {4, 0}, {4, 4}, {2, 0}, {0, 4}}, Outline_defect::not_simple, "intersect at (2, 0)"},
      // A zero-angle spike: the ring doubles back along edge 1-2.
      {{{0, 0}, {4, 0}, {4, 4}, {4, 2}, {0, 4}}, Outline_defect::not_simple, "overlap"},
      // A vertex repeated later in the ring (pinched).
      {{{0, 0}, {2, 0}, {1, 1}, {2, 2}, {0, 2}, {1, 1}}, Outline_defect::not_simple, "(1, 1)"},
  };
  for (const Case& c : cases) {
    const Outline_check check = check_outline(to_polygon<K>(c.ring));
    BOOST_TEST(static_cast<int>(check.defect) == static_cast<int>(c.defect), check.reason);
    BOOST_TEST(contains(check.reason, c.says), check.reason);
    BOOST_CHECK_THROW(normalize_outline(to_polygon<K>(c.ring)), Invalid_outline_error);
    std::string reason;
    BOOST_TEST(!is_valid_outline(to_polygon<K>(c.ring), &reason));
    BOOST_TEST(reason == check.reason);
  }
}

BOOST_AUTO_TEST_CASE_TEMPLATE(intersection_is_reported_in_input_indices, K, Kernels) {
  // Duplicates before the crossing shift the distinct numbering, not the
  // numbers the user sees.
  const Ring ring = {{0, 0}, {0, 0}, {2, 2}, {2, 2}, {2, 0}, {0, 2}};
  const Outline_check check = check_outline(to_polygon<K>(ring));
  BOOST_TEST(static_cast<int>(check.defect) == static_cast<int>(Outline_defect::not_simple));
  BOOST_TEST(check.first_edge == 0u);
  BOOST_TEST(check.second_edge == 4u);
  BOOST_TEST(check.x == 1.0);
  BOOST_TEST(check.y == 1.0);
  BOOST_TEST(contains(check.reason, "edge 0-2 and edge 4-5"), check.reason);
}

BOOST_AUTO_TEST_CASE_TEMPLATE(accepts_degenerate_but_valid_outlines, K, Kernels) {
  const std::vector<Ring> rings = {
      {{0, 0}, {1, 0}, {2, 0}, {2, 2}, {0, 2}},                  // exact 180-degree vertex
      {{0, 0}, {1, 0}, {2, 0}, {3, 0}, {4, 0}, {4, 1}, {0, 1}},  // a run of collinear vertices
      {{0, 0}, {10, 0}, {10, 1}, {0, 1e-6}},                     // a sliver
      {{0, 0}, {1, 0}, {1, 1e-9}, {1, 1}, {0, 1}},               // a very short edge
      {{0, 0}, {10, 0}, {5, 1e-3}, {10, 2e-3}, {10, 1}, {0, 1}},  // spike close to 360
      {{0, 0}, {0, 1}, {1, 1}, {1, 0}},                          // clockwise
  };
  for (const Ring& ring : rings) {
    const Outline_check check = check_outline(to_polygon<K>(ring));
    BOOST_TEST(check.is_valid(), check.reason);
  }
}

BOOST_AUTO_TEST_CASE_TEMPLATE(non_finite_coordinates_are_rejected, K, Kernels) {
  // An exact number type cannot hold NaN (the readers reject it before), so
  // this runs for the floating-point kernels only.
  if constexpr (std::is_floating_point_v<typename K::FT>) {
    for (const double bad : {std::numeric_limits<double>::quiet_NaN(),
                             std::numeric_limits<double>::infinity()}) {
      const Ring ring = {{0, 0}, {1, 0}, {1, bad}, {0, 1}};
      const Outline_check check = check_outline(to_polygon<K>(ring));
      BOOST_TEST(static_cast<int>(check.defect) ==
                 static_cast<int>(Outline_defect::non_finite_coordinate));
      BOOST_TEST(contains(check.reason, "vertex 2"), check.reason);
    }
  }
}

// Found by fuzzing (test/fuzz/regressions/svg_path/huge_coordinate_nan_similarity,
// test/fuzz/regressions/pipeline/tiny_outline_nan_similarity): outlines with a
// coordinate near 1e154, or 1e-289 across, were valid; their squared lengths
// overflowed or underflowed, the similarities were NaN, and the solver failed
// with std::length_error (the CLI: "internal error"); at 1e150 the in-betweens
// came out NaN. They are now refused with the reason, inside the range the
// morph is finite.
BOOST_AUTO_TEST_CASE_TEMPLATE(outlines_beyond_the_range_of_the_arithmetic_are_rejected, K, Kernels) {
  const Ring largest = {{-1e100, -1e100}, {1e100, -1e100}, {1e100, 1e100}, {-1e100, 1e100}};
  const Ring smallest = {{0, 0}, {1e-100, 0}, {1e-100, 1e-100}, {0, 1e-100}};
  const Ring triangle = {{0, 0}, {2, 0}, {1, 2}};
  BOOST_TEST(check_outline(to_polygon<K>(largest)).is_valid());
  BOOST_TEST(check_outline(to_polygon<K>(smallest)).is_valid());
  // Tiny edges of a normal outline, and a small outline far from the origin, are fine.
  BOOST_TEST(check_outline(to_polygon<K>({{0, 0}, {1, 0}, {1, 1}, {1e-200, 1}, {0, 1}})).is_valid());
  BOOST_TEST(check_outline(to_polygon<K>({{1e12, 1e12}, {1e12 + 1, 1e12}, {1e12, 1e12 + 1}})).is_valid());

  const auto scaled = [](const Ring& ring, double factor) {
    Ring out;
    for (const auto& p : ring) out.push_back({p[0] * factor, p[1] * factor});
    return out;
  };
  const Ring fuzzed_huge = {{209, 1}, {7.4433333333333331e+154, 4.13333333333e+40}, {9, 4.13333333333e+40},
                            {744333333337414, 41}, {9, 41}};
  const Ring fuzzed_tiny = scaled({{-99, 2}, {256, 28416}, {100, 100}}, std::ldexp(1.0, -960));
  struct Case {
    Ring ring;
    std::string says;
  };
  for (const Case& c : std::vector<Case>{{fuzzed_huge, "vertex 1 (7.44333333333e+154, 4.13333333333e+40)"},
                                         {scaled(triangle, 1e150), "beyond 1e100"},
                                         {{{0, 0}, {1, 0}, {0, -1.5e100}}, "vertex 2"},
                                         {fuzzed_tiny, "less than 1e-100"},
                                         {scaled(triangle, 1e-101), "spans only (2e-101, 2e-101)"}}) {
    const auto polygon = to_polygon<K>(c.ring);
    const Outline_check check = check_outline(polygon);
    BOOST_TEST(static_cast<int>(check.defect) == static_cast<int>(Outline_defect::out_of_range), check.reason);
    BOOST_TEST(contains(check.reason, c.says), check.reason);
    BOOST_CHECK_EXCEPTION(Polygon_morpher_2<K>(polygon, to_polygon<K>(triangle)), Invalid_outline_error,
                          [](const Invalid_outline_error& e) { return e.defect() == Outline_defect::out_of_range; });
  }

  // At both ends of the range the morph is finite.
  for (const Ring& ring : {largest, smallest}) {
    const double size = ring[2][0];
    const Polygon_morpher_2<K> morph(to_polygon<K>(ring), to_polygon<K>(scaled(triangle, size / 2)),
                                     Morph_options::paper());
    for (const double t : {0.25, 0.5, 0.75})
      for (const auto& p : morph.polygon_at(t))
        BOOST_TEST((std::isfinite(CGAL::to_double(p.x())) && std::isfinite(CGAL::to_double(p.y()))), size << " " << t);
  }
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(normalization)

BOOST_AUTO_TEST_CASE_TEMPLATE(drops_duplicates_and_keeps_the_map_to_input_indices, K, Kernels) {
  // Input: 0 A, 1 A, 2 B, 3 C, 4 C, 5 D, 6 A (closing), 7 A.
  const Ring ring = {{0, 0}, {0, 0}, {3, 0}, {3, 2}, {3, 2}, {0, 2}, {0, 0}, {0, 0}};
  const Normalized_outline<K> n = normalize_outline(to_polygon<K>(ring));
  BOOST_TEST(n.size() == 4u);
  BOOST_TEST(!n.reversed);
  BOOST_TEST(n.input_index == (std::vector<std::size_t>{0, 2, 3, 5}), boost::test_tools::per_element());
  BOOST_TEST(n.normalized_index == (std::vector<std::size_t>{0, 0, 1, 2, 2, 3, 0, 0}),
             boost::test_tools::per_element());
}

BOOST_AUTO_TEST_CASE_TEMPLATE(orients_counter_clockwise_keeping_vertex_zero, K, Kernels) {
  const Ring clockwise = {{0, 0}, {0, 2}, {3, 2}, {3, 0}};
  const Normalized_outline<K> n = normalize_outline(to_polygon<K>(clockwise));
  BOOST_TEST(n.reversed);
  BOOST_TEST(n.polygon.is_counterclockwise_oriented());
  BOOST_TEST(n.input_index == (std::vector<std::size_t>{0, 3, 2, 1}), boost::test_tools::per_element());
  BOOST_TEST(n.normalized_index == (std::vector<std::size_t>{0, 3, 2, 1}), boost::test_tools::per_element());
  for (std::size_t k = 0; k < n.size(); ++k)
    BOOST_TEST((n.polygon[k] == to_polygon<K>(clockwise)[n.input_index[k]]));
}

BOOST_AUTO_TEST_SUITE_END()
