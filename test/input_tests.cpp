// Reading WKT, validating outlines, normalizing them.
#include "test_support.h"

#include <fuzzymorph/exceptions.h>
#include <fuzzymorph/interpolation/Polygon_morpher_2.h>
#include <fuzzymorph/io/internal/bounded_read.h>
#include <fuzzymorph/io/read_wkt_polygon.h>
#include <fuzzymorph/polygon/check_outline.h>
#include <fuzzymorph/polygon/internal/is_simple_ring.h>
#include <fuzzymorph/polygon/normalize_outline.h>

#include <boost/test/unit_test.hpp>

#include <algorithm>
#include <cmath>
#include <iterator>
#include <limits>
#include <random>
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

// internal::is_simple_ring (the grid check_outline uses) against
// CGAL::is_simple_2, whose verdict it must give on every ring: each ring is
// decided three ways, by the default (the grid, or the sweep when the grid's
// work would be too large), by the grid alone (no work bound) and by CGAL.
namespace {

struct Simplicity_tally {
  std::size_t cases = 0, simple = 0, not_simple = 0, grid_decided = 0, swept = 0;
};

void report_simplicity(const std::string& what, const Simplicity_tally& t) {
  BOOST_TEST_MESSAGE(what << ": " << t.cases << " rings, " << t.simple << " simple, " << t.not_simple
                          << " not simple; the grid decided " << t.grid_decided << ", the sweep " << t.swept);
}

template <class P>
void expect_cgal_verdict(const std::vector<typename P::Point_2>& q, Simplicity_tally& tally, const std::string& what) {
  const bool expected = CGAL::is_simple_2(q.begin(), q.end(), P());
  bool used_grid = false;
  const bool by_default = internal::is_simple_ring<P>(q, internal::simple_ring_work_per_edge, &used_grid);
  bool forced_grid = false;
  const bool by_grid = internal::is_simple_ring<P>(q, std::size_t{1} << 40, &forced_grid);
  BOOST_TEST(by_default == expected, what << ": CGAL " << expected << ", is_simple_ring " << by_default);
  BOOST_TEST(by_grid == expected, what << ": CGAL " << expected << ", the grid alone " << by_grid);
  BOOST_TEST(forced_grid, what);
  ++tally.cases;
  ++(expected ? tally.simple : tally.not_simple);
  ++(used_grid ? tally.grid_decided : tally.swept);
}

template <class P>
std::vector<typename P::Point_2> simplicity_points(const Ring& ring) {
  std::vector<typename P::Point_2> q;
  for (const auto& p : ring) q.emplace_back(p[0], p[1]);
  return q;
}

/// `count` points evenly spaced by arc length along the closed ring.
Ring simplicity_resampled(const Ring& ring, std::size_t count) {
  const std::size_t n = ring.size();
  std::vector<double> length(n + 1, 0.0);
  for (std::size_t k = 0; k < n; ++k)
    length[k + 1] = length[k] + std::hypot(ring[(k + 1) % n][0] - ring[k][0], ring[(k + 1) % n][1] - ring[k][1]);
  Ring out;
  std::size_t edge = 0;
  for (std::size_t j = 0; j < count; ++j) {
    const double at = length[n] * static_cast<double>(j) / static_cast<double>(count);
    while (edge + 1 < n && length[edge + 1] < at) ++edge;
    const double span = length[edge + 1] - length[edge];
    const double f = span > 0 ? (at - length[edge]) / span : 0.0;
    const auto& a = ring[edge];
    const auto& b = ring[(edge + 1) % n];
    out.push_back({a[0] + f * (b[0] - a[0]), a[1] + f * (b[1] - a[1])});
  }
  return out;
}

/// A sawtooth of `teeth` teeth of height 1 over [0, 1] closed by a base at
/// y = -1: simple, and every tooth edge spans the whole height of the box.
Ring sawtooth(std::size_t teeth) {
  Ring ring;
  const double step = 1.0 / static_cast<double>(2 * teeth);
  for (std::size_t k = 0; k <= 2 * teeth; ++k) ring.push_back({static_cast<double>(k) * step, k % 2 == 0 ? 0.0 : 1.0});
  ring.push_back({1, -1});
  ring.push_back({0, -1});
  return ring;
}

}  // namespace

BOOST_AUTO_TEST_SUITE(simplicity)

BOOST_AUTO_TEST_CASE(small_integer_rings_agree_with_cgal) {
  // Coordinates 0..5 and 0..8, 3 to 12 vertices: collinear overlaps, vertices
  // on other edges, repeated and consecutive equal points, doubling back.
  std::mt19937 random(20261218);
  Simplicity_tally tally, exact;
  const std::size_t count = 30000;
  for (std::size_t c = 0; c < count; ++c) {
    const int range = c % 2 == 0 ? 6 : 9;
    const std::size_t n = 3 + random() % 10;
    Ring ring;
    for (std::size_t k = 0; k < n; ++k)
      ring.push_back({static_cast<double>(random() % range), static_cast<double>(random() % range)});
    const std::string what = "ring " + std::to_string(c);
    expect_cgal_verdict<Epick>(simplicity_points<Epick>(ring), tally, what);
    if (c % 10 == 0) {
      expect_cgal_verdict<Epeck>(simplicity_points<Epeck>(ring), exact, what + " (Epeck)");
      expect_cgal_verdict<Cartesian_rational>(simplicity_points<Cartesian_rational>(ring), exact, what + " (rational)");
    }
  }
  report_simplicity("small integer rings, Epick", tally);
  report_simplicity("small integer rings, Epeck and rational", exact);
  BOOST_TEST(tally.cases == count);
  BOOST_TEST(exact.cases == 2 * count / 10);
  // Not vacuous: both verdicts, both often, and decided by the grid.
  BOOST_TEST(tally.simple > count / 20, tally.simple);
  BOOST_TEST(tally.not_simple > count / 2, tally.not_simple);
  BOOST_TEST(exact.simple > 0u);
  BOOST_TEST(exact.not_simple > 0u);
  BOOST_TEST(tally.grid_decided > count / 2, tally.grid_decided);
}

BOOST_AUTO_TEST_CASE(star_polygons_and_one_vertex_moved) {
  // Star-shaped rings are simple by construction. Moving a vertex to radius
  // 2 on the opposite side (the star reaches 1.6) makes its edges run
  // through the middle and leave through the far boundary (a crossing);
  // moving it onto the opposite vertex pinches the ring.
  std::mt19937 random(7);
  Simplicity_tally tally, exact;
  std::size_t built = 0;
  for (const std::size_t n : {50u, 51u, 200u, 999u, 1000u, 3000u}) {
    for (int copy = 0; copy < 4; ++copy) {
      const Ring star = random_star_polygon(n, random);
      const std::size_t k = random() % n, opposite = (k + n / 2) % n;
      Ring crossing = star;
      const double outside = -2.0 / std::hypot(star[k][0], star[k][1]);  // radius 2, beyond the 1.6 of the star
      crossing[k] = {outside * star[k][0], outside * star[k][1]};
      Ring pinched = star;
      pinched[k] = star[opposite];
      const std::string what = std::to_string(n) + " vertices, copy " + std::to_string(copy);
      for (const auto& [ring, simple] : {std::pair{star, true}, std::pair{crossing, false}, std::pair{pinched, false}}) {
        const auto q = simplicity_points<Epick>(ring);
        BOOST_TEST(CGAL::is_simple_2(q.begin(), q.end(), Epick()) == simple, what);
        expect_cgal_verdict<Epick>(q, tally, what);
        if (copy == 0 && n <= 1000) expect_cgal_verdict<Epeck>(simplicity_points<Epeck>(ring), exact, what + " (Epeck)");
        ++built;
      }
    }
  }
  report_simplicity("star polygons, Epick", tally);
  report_simplicity("star polygons, Epeck", exact);
  BOOST_TEST(tally.cases == built);
  BOOST_TEST(tally.cases == 6u * 4u * 3u);
  BOOST_TEST(tally.simple == 6u * 4u);
  BOOST_TEST(tally.not_simple == 6u * 4u * 2u);
  BOOST_TEST(exact.cases == 5u * 3u);
}

BOOST_AUTO_TEST_CASE(shared_shapes_and_their_linear_in_betweens) {
  // The shapes of test/data as they are, then resampled to 256 points and
  // blended linearly two by two (point j with point j): many in-betweens
  // fold over themselves, the rest are simple.
  const std::vector<std::string> names = {
      "country_iceland_110m", "country_italy_10m", "country_italy_110m", "country_japan_honshu_10m",
      "country_japan_honshu_110m", "glyph_sans_E", "glyph_sans_F", "glyph_sans_L", "glyph_sans_M", "glyph_sans_N",
      "glyph_sans_S", "glyph_sans_T", "glyph_sans_V", "glyph_sans_W", "glyph_sans_Z", "glyph_serif_E",
      "icon_bison", "icon_chicken", "icon_cow", "icon_deer", "icon_rooster", "prim_hexagon", "prim_pentagon",
      "prim_square", "prim_star5", "prim_triangle", "state_colorado", "state_wyoming"};
  Simplicity_tally shapes, blends;
  std::vector<Ring> resampled;
  for (const std::string& name : names) {
    const Ring ring = load_ring(name);
    expect_cgal_verdict<Epick>(simplicity_points<Epick>(ring), shapes, name);
    resampled.push_back(simplicity_resampled(ring, 256));
  }
  BOOST_TEST(shapes.cases == names.size());
  BOOST_TEST(shapes.simple == names.size());
  for (std::size_t a = 0; a < names.size(); ++a) {
    for (std::size_t b = a + 1; b < names.size(); ++b) {
      for (const double t : {0.25, 0.5, 0.75}) {
        Ring blend;
        for (std::size_t j = 0; j < 256; ++j)
          blend.push_back({(1 - t) * resampled[a][j][0] + t * resampled[b][j][0],
                           (1 - t) * resampled[a][j][1] + t * resampled[b][j][1]});
        expect_cgal_verdict<Epick>(simplicity_points<Epick>(blend), blends, names[a] + " to " + names[b]);
      }
    }
  }
  report_simplicity("shared shapes", shapes);
  report_simplicity("linear in-betweens of the shared shapes", blends);
  BOOST_TEST(blends.cases == names.size() * (names.size() - 1) / 2 * 3);
  BOOST_TEST(blends.simple > 0u);
  BOOST_TEST(blends.not_simple > 0u);
  BOOST_TEST(blends.grid_decided > blends.cases / 2, blends.grid_decided);
}

BOOST_AUTO_TEST_CASE(rings_the_grid_leaves_to_the_sweep) {
  // Every edge of a sawtooth crosses the whole box: with 2,000 teeth all
  // edges share every cell, the pairs exceed the bound and the sweep decides;
  // with 4 teeth the grid still does. A tooth pushed over its neighbours
  // crosses them. Then a zigzag of 400 long edges over 4,000 short ones
  // (edges across many cells): the sweep again.
  Simplicity_tally tally;
  for (const std::size_t teeth : {4u, 2000u}) {
    const Ring ring = sawtooth(teeth);
    Ring crossed = ring;
    crossed[3][0] += 3.0 / static_cast<double>(2 * teeth);
    for (const Ring& r : {ring, crossed}) {
      const auto q = simplicity_points<Epick>(r);
      bool used_grid = true;
      internal::is_simple_ring<Epick>(q, internal::simple_ring_work_per_edge, &used_grid);
      BOOST_TEST(used_grid == (teeth == 4), teeth << " teeth");
      expect_cgal_verdict<Epick>(q, tally, std::to_string(teeth) + " teeth");
    }
  }
  // Many short edges along the bottom (y in [-1, 0]), long zigzag edges
  // above (y in [1, 1000]).
  Ring zigzag;
  for (std::size_t k = 0; k <= 4000; ++k)
    zigzag.push_back({static_cast<double>(k) / 4, k % 2 == 0 ? 0.0 : -1.0});
  for (std::size_t k = 0; k <= 400; ++k)
    zigzag.push_back({1000 - static_cast<double>(k) * 2.5, k % 2 == 0 ? 1000.0 : 1.0});
  Ring zigzag_crossed = zigzag;
  zigzag_crossed[4001 + 200][1] = -0.5;  // a long edge down through the short ones
  for (const Ring& r : {zigzag, zigzag_crossed}) {
    const auto q = simplicity_points<Epick>(r);
    bool used_grid = true;
    internal::is_simple_ring<Epick>(q, internal::simple_ring_work_per_edge, &used_grid);
    BOOST_TEST(!used_grid);
    expect_cgal_verdict<Epick>(q, tally, "zigzag");
  }
  // One long edge, the diameter closing 2,000 short ones along a half
  // circle (the grid copes: its cells are capped at about 2n), and the same
  // with one arc vertex pulled below the diameter.
  Ring half_disc;
  for (std::size_t k = 0; k <= 2000; ++k) {
    const double angle = M_PI * static_cast<double>(k) / 2000;
    half_disc.push_back({std::cos(angle), std::sin(angle)});
  }
  Ring half_disc_crossed = half_disc;
  half_disc_crossed[1000][1] = -0.5;
  for (const Ring& r : {half_disc, half_disc_crossed})
    expect_cgal_verdict<Epick>(simplicity_points<Epick>(r), tally, "half disc");
  // The default bound never uses the grid with no work allowed.
  bool used_grid = true;
  const auto square = simplicity_points<Epick>({{0, 0}, {1, 0}, {1, 1}, {0, 1}});
  BOOST_TEST(internal::is_simple_ring<Epick>(square, 0, &used_grid));
  BOOST_TEST(!used_grid);
  report_simplicity("sawtooth, zigzag and half disc", tally);
  BOOST_TEST(tally.cases == 8u);
  BOOST_TEST(tally.simple == 4u);
  BOOST_TEST(tally.not_simple == 4u);
  BOOST_TEST(tally.swept == 4u, tally.swept);
}

BOOST_AUTO_TEST_CASE(check_outline_gives_the_verdict_of_cgal_on_the_distinct_vertices) {
  // Through the public check: consecutive duplicates merged, collinear rings
  // refused first, the rest not simple exactly when CGAL says so.
  std::mt19937 random(3);
  std::size_t compared = 0, valid = 0, not_simple = 0;
  for (std::size_t c = 0; c < 5000; ++c) {
    Ring ring;
    const std::size_t n = 4 + random() % 8;
    for (std::size_t k = 0; k < n; ++k)
      ring.push_back({static_cast<double>(random() % 7), static_cast<double>(random() % 7)});
    const auto polygon = to_polygon<Epick>(ring);
    const Outline_check check = check_outline(polygon);
    if (check.defect != Outline_defect::none && check.defect != Outline_defect::not_simple) continue;
    std::vector<Epick::Point_2> q;
    for (const std::size_t k : internal::distinct_vertex_indices(polygon)) q.push_back(polygon[k]);
    BOOST_TEST(check.is_valid() == CGAL::is_simple_2(q.begin(), q.end(), Epick()), "ring " << c);
    ++compared;
    ++(check.is_valid() ? valid : not_simple);
  }
  BOOST_TEST_MESSAGE("check_outline: " << compared << " rings compared, " << valid << " valid, " << not_simple
                                       << " not simple");
  BOOST_TEST(compared > 2000u, compared);
  BOOST_TEST(valid > 0u);
  BOOST_TEST(not_simple > 0u);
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
