// The fuzzy interpolation: smooth_a, the control triple, the affine map, its
// polar decomposition and interpolation, and the in-betweens.
#include "test_support.h"

#include <fuzzymorph/correspondence/compute_vertex_correspondence.h>
#include <fuzzymorph/interpolation/Polygon_morpher_2.h>
#include <fuzzymorph/polygon/check_outline.h>
#include <fuzzymorph/interpolation/affine_transformation.h>
#include <fuzzymorph/interpolation/angle_smoothness.h>
#include <fuzzymorph/interpolation/check_frames.h>
#include <fuzzymorph/interpolation/choose_control_triple.h>
#include <fuzzymorph/interpolation/internal/pull_ring_towards.h>
#include <fuzzymorph/interpolation/intrinsic_in_between.h>
#include <fuzzymorph/interpolation/linear_in_between.h>
#include <fuzzymorph/interpolation/morph_interpolator.h>
#include <fuzzymorph/quality/hausdorff_distance.h>
#include <fuzzymorph/quality/morph_quality.h>
#include <fuzzymorph/interpolation/interpolate_transformation.h>
#include <fuzzymorph/interpolation/polar_decomposition.h>
#include <fuzzymorph/correspondence/match_parts.h>
#include <fuzzymorph/interpolation/Multipolygon_morpher_2.h>
#include <fuzzymorph/io/read_geojson_multipolygon.h>
#include <fuzzymorph/io/read_multipolygon_outline.h>
#include <fuzzymorph/io/read_wkt_multipolygon.h>
#include <fuzzymorph/io/write_multipolygon_frames.h>
#include <fuzzymorph/polygon/check_multipolygon.h>

#include <boost/test/unit_test.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <numeric>
#include <random>
#include <set>
#include <string>
#include <tuple>
#include <vector>

using namespace fuzzymorph;
using namespace fuzzymorph::test;
namespace tt = boost::test_tools;

namespace {

using Point = std::array<double, 2>;

std::vector<Point> points_of(const Ring& ring) { return {ring.begin(), ring.end()}; }

template <class K>
std::vector<Point> points_of(const CGAL::Polygon_2<K>& polygon) {
  std::vector<Point> out;
  for (const auto& p : polygon) out.push_back({CGAL::to_double(p.x()), CGAL::to_double(p.y())});
  return out;
}

double shoelace_area(const std::vector<Point>& p) {
  double a = 0;
  for (std::size_t k = 0; k < p.size(); ++k) {
    const Point& u = p[k];
    const Point& v = p[(k + 1) % p.size()];
    a += u[0] * v[1] - v[0] * u[1];
  }
  return a / 2;
}

Point shoelace_centroid(const std::vector<Point>& p) {
  double a = 0, cx = 0, cy = 0;
  for (std::size_t k = 0; k < p.size(); ++k) {
    const Point& u = p[k];
    const Point& v = p[(k + 1) % p.size()];
    const double cross = u[0] * v[1] - v[0] * u[1];
    a += cross;
    cx += (u[0] + v[0]) * cross;
    cy += (u[1] + v[1]) * cross;
  }
  return {cx / (3 * a), cy / (3 * a)};
}

double edge_length(const std::vector<Point>& p, std::size_t k) {
  const Point& u = p[k];
  const Point& v = p[(k + 1) % p.size()];
  return std::hypot(v[0] - u[0], v[1] - u[1]);
}

Ring apply(const Matrix_2& a, const Point& shift, const Ring& ring) {
  Ring out;
  for (const auto& p : ring)
    out.push_back({a[0][0] * p[0] + a[0][1] * p[1] + shift[0], a[1][0] * p[0] + a[1][1] * p[1] + shift[1]});
  return out;
}

std::vector<Vertex_pair> identity_pairs(std::size_t n) {
  std::vector<Vertex_pair> pairs;
  for (std::size_t k = 0; k < n; ++k) pairs.push_back({k, k});
  return pairs;
}

/// The rotation of a 2x2 matrix with positive determinant by another route
/// than the paper's closed form: Q = A (A^T A)^(-1/2), with the square root of
/// a symmetric positive definite 2x2 matrix M = (M + sqrt(det M) I) / sqrt(tr M + 2 sqrt(det M)).
Matrix_2 independent_rotation(const Matrix_2& a, Matrix_2& stretch) {
  const Matrix_2 at{{{a[0][0], a[1][0]}, {a[0][1], a[1][1]}}};
  const Matrix_2 m = multiply(at, a);
  const double s = std::sqrt(m[0][0] * m[1][1] - m[0][1] * m[1][0]);
  const double norm = std::sqrt(m[0][0] + m[1][1] + 2 * s);
  stretch = {{{(m[0][0] + s) / norm, m[0][1] / norm}, {m[1][0] / norm, (m[1][1] + s) / norm}}};
  const double det = stretch[0][0] * stretch[1][1] - stretch[0][1] * stretch[1][0];
  const Matrix_2 inverse{{{stretch[1][1] / det, -stretch[0][1] / det}, {-stretch[1][0] / det, stretch[0][0] / det}}};
  return multiply(a, inverse);
}

double max_distance(const std::vector<Point>& a, const std::vector<Point>& b) {
  BOOST_REQUIRE_EQUAL(a.size(), b.size());
  double d = 0;
  for (std::size_t k = 0; k < a.size(); ++k) d = std::max(d, std::hypot(a[k][0] - b[k][0], a[k][1] - b[k][1]));
  return d;
}

double diameter(const std::vector<Point>& p) {
  double xmin = 1e300, xmax = -1e300, ymin = 1e300, ymax = -1e300;
  for (const Point& q : p) {
    xmin = std::min(xmin, q[0]);
    xmax = std::max(xmax, q[0]);
    ymin = std::min(ymin, q[1]);
    ymax = std::max(ymax, q[1]);
  }
  return std::hypot(xmax - xmin, ymax - ymin);
}

}  // namespace

BOOST_AUTO_TEST_SUITE(polar_decomposition_and_blend)

BOOST_AUTO_TEST_CASE(scales_beyond_the_range_of_the_determinant_still_decompose) {
  // A turn by 30 degrees with a scale of 1e156 (the determinant 1e312 is no
  // double) or 1e-156 (it underflows to 0): the same rotation and the
  // stretch scaled. A reflection at either scale is still refused, saying so.
  for (const double scale : {1e156, 1e-156, 1.0}) {
    const Matrix_2 r = rotation_matrix(30);
    const Matrix_2 a{{{scale * r[0][0], scale * r[0][1]}, {scale * r[1][0], scale * r[1][1]}}};
    const Polar_decomposition d = polar_decomposition(a);
    BOOST_TEST(std::abs(d.theta - 30.0) < 1e-9, scale);
    BOOST_TEST(std::abs(d.stretch[0][0] / scale - 1.0) < 1e-12, scale);
    BOOST_TEST(std::abs(d.stretch[1][1] / scale - 1.0) < 1e-12, scale);
    BOOST_TEST(std::abs(d.stretch[0][1] / scale) < 1e-12, scale);
    const Matrix_2 mirrored{{{a[0][0], a[0][1]}, {-a[1][0], -a[1][1]}}};
    try {
      polar_decomposition(mirrored);
      BOOST_FAIL("a reflection was decomposed at scale " << scale);
    } catch (const Invalid_argument_error& e) {
      BOOST_TEST(std::string(e.what()).find("reverses orientation (a reflection)") != std::string::npos, e.what());
    }
  }
  BOOST_CHECK_THROW(polar_decomposition(Matrix_2{{{0, 0}, {0, 0}}}), Invalid_argument_error);
}

BOOST_AUTO_TEST_CASE(closed_form_matches_an_independent_polar_decomposition) {
  std::mt19937 random(5);
  std::uniform_real_distribution<double> entry(-3, 3);
  for (int k = 0; k < 1000; ++k) {
    const Matrix_2 a{{{entry(random), entry(random)}, {entry(random), entry(random)}}};
    if (a[0][0] * a[1][1] - a[0][1] * a[1][0] < 1e-3) continue;
    Matrix_2 stretch{};
    const Matrix_2 q = independent_rotation(a, stretch);
    const Polar_decomposition d = polar_decomposition(a);
    BOOST_TEST(d.theta > -180.0);
    BOOST_TEST(d.theta <= 180.0);
    const Matrix_2 r = rotation_matrix(d.theta);
    for (int i = 0; i < 2; ++i)
      for (int j = 0; j < 2; ++j) {
        BOOST_TEST(r[i][j] == q[i][j], tt::tolerance(1e-9) << " " << k);
        BOOST_TEST(d.stretch[i][j] == stretch[i][j], tt::tolerance(1e-9));
      }
    // B C = A.
    const Matrix_2 back = multiply(r, d.stretch);
    for (int i = 0; i < 2; ++i)
      for (int j = 0; j < 2; ++j) BOOST_TEST(back[i][j] == a[i][j], tt::tolerance(1e-9));
  }
}

BOOST_AUTO_TEST_CASE(reflections_have_no_rotation) {
  BOOST_CHECK_THROW(polar_decomposition(Matrix_2{{{1, 0}, {0, -1}}}), Invalid_argument_error);
  BOOST_CHECK_THROW(polar_decomposition(Matrix_2{{{1, 2}, {2, 4}}}), Invalid_argument_error);
}

BOOST_AUTO_TEST_CASE(shoemake_duff_keeps_a_rotation_rigid_and_the_paper_blend_shrinks_it) {
  for (const double degrees : {150.0, 180.0}) {
    const Matrix_2 r = rotation_matrix(degrees);
    Affine_map_2 map;
    map.linear = r;
    const Polar_decomposition d = polar_decomposition(r);
    BOOST_TEST(std::abs(d.theta) == degrees, tt::tolerance(1e-12));
    for (const double t : {0.25, 0.5, 0.75}) {
      const Matrix_2 m = blend_matrix(d, t, Matrix_blend::shoemake_duff);
      BOOST_TEST(m[0][0] * m[1][1] - m[0][1] * m[1][0] == 1.0, tt::tolerance(1e-12));
      BOOST_TEST(std::atan2(m[1][0], m[0][0]) * 180 / M_PI == t * d.theta, tt::tolerance(1e-9));
      // The paper's blend: (1 - t) I + t R(t theta) scales by |1 - t + t e^{i t theta}|.
      const Matrix_2 p = blend_matrix(d, t, Matrix_blend::paper);
      const double radians = t * d.theta * M_PI / 180;
      const double expected = std::hypot(1 - t + t * std::cos(radians), t * std::sin(radians));
      BOOST_TEST(std::sqrt(p[0][0] * p[1][1] - p[0][1] * p[1][0]) == expected, tt::tolerance(1e-12));
    }
    if (degrees == 180.0) {
      const Matrix_2 p = blend_matrix(d, 0.5, Matrix_blend::paper);
      BOOST_TEST(std::sqrt(p[0][0] * p[1][1] - p[0][1] * p[1][0]) == std::sqrt(0.5), tt::tolerance(1e-12));
    }
  }
}

BOOST_AUTO_TEST_CASE(interpolation_runs_from_identity_to_the_map_about_the_pivot) {
  Affine_map_2 map;
  map.linear = multiply(rotation_matrix(40), Matrix_2{{{2, 0.3}, {0.3, 0.5}}});
  map.translation = {7, -3};
  const Point pivot{100, 50};
  const Affine_map_2 start = interpolate_transformation(map, 0.0, pivot);
  const Affine_map_2 end = interpolate_transformation(map, 1.0, pivot);
  for (int i = 0; i < 2; ++i) {
    for (int j = 0; j < 2; ++j) {
      BOOST_TEST(start.linear[i][j] == (i == j ? 1.0 : 0.0), tt::tolerance(1e-12));
      BOOST_TEST(end.linear[i][j] == map.linear[i][j], tt::tolerance(1e-12));
    }
    BOOST_TEST(end.translation[i] == map.translation[i], tt::tolerance(1e-9));
  }
  // The pivot travels on the straight line from p to T(p).
  const Point image = map(pivot[0], pivot[1]);
  for (const double t : {0.2, 0.5, 0.9}) {
    const Point moved = interpolate_transformation(map, t, pivot)(pivot[0], pivot[1]);
    BOOST_TEST(moved[0] == (1 - t) * pivot[0] + t * image[0], tt::tolerance(1e-12));
    BOOST_TEST(moved[1] == (1 - t) * pivot[1] + t * image[1], tt::tolerance(1e-12));
  }
  BOOST_CHECK_THROW(interpolate_transformation(map, 1.5, pivot), Invalid_argument_error);
  BOOST_CHECK_THROW(interpolate_transformation(map, std::nan(""), pivot), Invalid_argument_error);
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(affine_transformation_of_three_pairs)

BOOST_AUTO_TEST_CASE_TEMPLATE(uses_column_vectors_on_a_non_symmetric_shear_and_stretch, K, Kernels) {
  using P = typename K::Point_2;
  // x' = x + 0.75 y (a shear that is not its own transpose), then a strongly
  // anisotropic stretch rotated by 30 degrees.
  const Matrix_2 shear{{{1, 0.75}, {0, 1}}};
  const Matrix_2 stretch = multiply(rotation_matrix(30), Matrix_2{{{3, 0}, {0, 0.2}}});
  for (const Matrix_2& a : {shear, stretch}) {
    const std::array<P, 3> s{P(0, 0), P(2, 0), P(1, 3)};
    std::array<P, 3> d;
    for (int k = 0; k < 3; ++k) {
      const double x = CGAL::to_double(s[k].x()), y = CGAL::to_double(s[k].y());
      d[k] = P(a[0][0] * x + a[0][1] * y + 5, a[1][0] * x + a[1][1] * y - 2);
    }
    const CGAL::Aff_transformation_2<K> t = affine_transformation<K>(s, d);
    for (int k = 0; k < 3; ++k) {
      BOOST_TEST(CGAL::to_double(t.transform(s[k]).x()) == CGAL::to_double(d[k].x()), tt::tolerance(1e-12));
      BOOST_TEST(CGAL::to_double(t.transform(s[k]).y()) == CGAL::to_double(d[k].y()), tt::tolerance(1e-12));
    }
    const Matrix_2 linear = linear_part(t);
    for (int i = 0; i < 2; ++i)
      for (int j = 0; j < 2; ++j) BOOST_TEST(linear[i][j] == a[i][j], tt::tolerance(1e-12));
  }
  const Polar_decomposition d = polar_decomposition(stretch);
  BOOST_TEST(d.theta == 30.0, tt::tolerance(1e-12));
  BOOST_TEST(d.stretch[0][0] == 3.0, tt::tolerance(1e-12));
  BOOST_TEST(d.stretch[1][1] == 0.2, tt::tolerance(1e-12));
  BOOST_TEST(std::abs(d.stretch[0][1]) < 1e-12);
}

BOOST_AUTO_TEST_CASE(rejects_collinear_source_points) {
  using P = Epick::Point_2;
  BOOST_CHECK_THROW((affine_transformation<Epick>({P(0, 0), P(1, 1), P(2, 2)}, {P(0, 0), P(1, 0), P(0, 1)})),
                    Invalid_argument_error);
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(control_triple)

BOOST_AUTO_TEST_CASE(smooth_a_is_one_for_congruent_corners_and_zero_for_reflex) {
  using P = Epick::Point_2;
  // Congruent corners with areas far above d: S = 1, R = 0, A / (A + d) near 1.
  const double s = angle_smoothness<Epick>(P(0, 0), P(10, 0), P(10, 10), P(5, 5), P(15, 5), P(15, 15),
                                           {0.4, 0.4, 0.2, 2.0, 0.5, 0.5, Area_units::input});
  BOOST_TEST(s == 0.4 + 0.4 + 0.2 * 100.0 / 102.0, tt::tolerance(1e-12));
  // Reflex or straight on either side: 0.
  BOOST_TEST(angle_smoothness<Epick>(P(0, 0), P(10, 0), P(10, -10), P(0, 0), P(10, 0), P(10, 10)) == 0.0);
  BOOST_TEST(angle_smoothness<Epick>(P(0, 0), P(10, 0), P(20, 0), P(0, 0), P(10, 0), P(10, 10)) == 0.0);
  // A rotated copy loses b R / 180.
  const Ring corner = {{0, 0}, {10, 0}, {10, 10}};
  const Ring turned = similarity_transform(corner, 1.0, 90.0, 0, 0);
  const double r = angle_smoothness<Epick>(P(0, 0), P(10, 0), P(10, 10), P(turned[0][0], turned[0][1]),
                                           P(turned[1][0], turned[1][1]), P(turned[2][0], turned[2][1]),
                                           {0.4, 0.4, 0.2, 2.0, 0.5, 0.5, Area_units::input});
  BOOST_TEST(r == 0.4 + 0.4 * 0.5 + 0.2 * 100.0 / 102.0, tt::tolerance(1e-12));
}

BOOST_AUTO_TEST_CASE(smooth_a_is_scale_invariant_by_default_and_not_in_input_units) {
  using P = Epick::Point_2;
  const auto at = [](double scale, Area_units units) {
    Smoothness_weights w;
    w.area_units = units;
    const double area_scale = smoothness_area_scale(units, 4 * scale * scale, 6 * scale * scale);
    return angle_smoothness<Epick>(P(0, 0), P(scale, 0), P(scale, scale), P(0, 0), P(2 * scale, 0),
                                   P(2 * scale, scale), w, area_scale);
  };
  BOOST_TEST(at(1e-3, Area_units::normalized) == at(1e3, Area_units::normalized), tt::tolerance(1e-12));
  BOOST_TEST(at(1e-3, Area_units::input) < at(1e3, Area_units::input) - 0.1);
}

BOOST_AUTO_TEST_CASE_TEMPLATE(search_equals_the_exhaustive_oracle, K, Kernels) {
  std::mt19937 random(99);
  for (int round = 0; round < 40; ++round) {
    const std::size_t m = 4 + round % 9, n = 3 + round % 7;
    const auto source = to_polygon<K>(random_star_polygon(m, random));
    const auto target = to_polygon<K>(random_star_polygon(n, random));
    const Vertex_correspondence c = compute_vertex_correspondence(source, target);
    const auto ns = normalize_outline(source);
    const auto nt = normalize_outline(target);
    const internal::Pair_frames<K> frames = internal::pair_frames(ns, nt, c.pairs, Smoothness_weights{});
    const double oracle = internal::exhaustive_best_product(frames);
    const Control_triple triple = choose_control_triple(ns, nt, c.pairs);
    if (oracle > 0) {
      BOOST_TEST((triple.rule == Control_triple_rule::smoothness));
      BOOST_TEST(triple.product == oracle, tt::tolerance(1e-12));
    } else {
      BOOST_TEST((triple.rule == Control_triple_rule::largest_frame));
    }
    const auto& k = triple.pair_index;
    BOOST_TEST(frames.is_valid(k[0], k[1], k[2]));
    BOOST_TEST(k[0] < k[1]);
    BOOST_TEST(k[1] < k[2]);
  }
}

BOOST_AUTO_TEST_CASE_TEMPLATE(falls_back_to_the_largest_frame_when_no_pair_is_convex_on_both_sides, K, Kernels) {
  // A star against a copy of itself, every tip (convex) paired with a notch
  // (reflex): every smooth_a is 0.
  const Ring star = load_ring("prim_star5");
  std::vector<Vertex_pair> shifted;
  for (std::size_t k = 0; k < star.size(); ++k) shifted.push_back({k, (k + 1) % star.size()});
  const Polygon_morpher_2<K> morpher(to_polygon<K>(star), to_polygon<K>(star), shifted, std::nullopt,
                                     Morph_options::paper());
  BOOST_TEST((morpher.control_triple().rule == Control_triple_rule::largest_frame));
  BOOST_TEST(morpher.control_triple().product == 0.0);
  const auto frames = morpher.frames(5);
  BOOST_TEST(frames.size() == 5u);
}

// Found by fuzzing (test/fuzz/regressions/svg_path/thin_control_frame_out_of_range_pairing):
// a frame whose sides, from (844, 1e86) to (1319, 1378) and (1319, 1165), round
// to the same double vector. Exact orientation called it valid; its local
// coordinates divided by a zero determinant and every in-between was NaN.
BOOST_AUTO_TEST_CASE_TEMPLATE(a_frame_whose_sides_round_to_parallel_is_no_frame, K, Kernels) {
  const Ring thin = {{1319, 1378}, {844, 1e86}, {1319, 1165}};
  const Ring triangle = {{0, 0}, {100, 0}, {50, 100}};
  BOOST_REQUIRE(check_outline(to_polygon<K>(thin)).is_valid());
  BOOST_CHECK_EXCEPTION(Polygon_morpher_2<K>(to_polygon<K>(thin), to_polygon<K>(triangle), Morph_options::paper()),
                        Invalid_argument_error,
                        [](const Invalid_argument_error& e) {
                          return std::string(e.what()).find("double rounding") != std::string::npos;
                        });
  const std::vector<Vertex_pair> pairs = {{0, 0}, {1, 1}, {2, 2}};
  BOOST_CHECK_THROW(Polygon_morpher_2<K>(to_polygon<K>(thin), to_polygon<K>(triangle), pairs,
                                         std::array<std::size_t, 3>{0, 1, 2}),
                    Invalid_argument_error);
  // With a fourth vertex there are frames to use, and the in-betweens are finite.
  const Ring four = {{1319, 1378}, {844, 1e86}, {1319, 1165}, {1400, 1200}};
  const Ring square = {{0, 0}, {100, 0}, {100, 100}, {0, 100}};
  const Polygon_morpher_2<K> morpher(to_polygon<K>(four), to_polygon<K>(square), Morph_options::paper());
  // Every frame through the far vertex is as thin; only 0, 2, 3 is usable.
  for (const Vertex_pair& pair : morpher.control_triple().pairs) BOOST_TEST(pair.source != 1u);
  for (const double t : {0.25, 0.5, 0.75})
    for (const auto& p : morpher.polygon_at(t))
      BOOST_TEST((std::isfinite(CGAL::to_double(p.x())) && std::isfinite(CGAL::to_double(p.y()))), t);
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(in_betweens)

BOOST_AUTO_TEST_CASE_TEMPLATE(a_morph_across_a_scale_ratio_of_1e156_is_finite_with_exact_endpoints, K, Kernels) {
  // A square 1e-78 across into a triangle 1e78 across, both inside the
  // documented range: once refused with "determinant inf". Every frame is
  // finite and valid, the endpoints are the inputs, and the size at t = 0.5
  // lies between the two (the blend of the stretch is linear in t).
  const Ring square = similarity_transform(load_ring("prim_square"), 1e-80, 0, 0, 0);
  const Ring triangle = similarity_transform(load_ring("prim_triangle"), 1e76, 0, 0, 0);
  const Polygon_morpher_2<K> morph(to_polygon<K>(square), to_polygon<K>(triangle));
  for (const double t : {0.0, 0.25, 0.5, 0.75, 1.0}) {
    const auto frame = morph.polygon_at(t);
    BOOST_TEST(check_outline(frame).is_valid(), "t = " << t << ": " << check_outline(frame).reason);
    for (const auto& p : frame) BOOST_TEST((std::isfinite(CGAL::to_double(p.x())) && std::isfinite(CGAL::to_double(p.y()))));
  }
  // Frame 0 is the source from its vertex 0; the last frame is the target
  // from the partner of that vertex, in the target's order.
  const auto first = morph.polygon_at(0.0), last = morph.polygon_at(1.0);
  BOOST_TEST_REQUIRE(first.size() == square.size());
  BOOST_TEST_REQUIRE(last.size() == triangle.size());
  for (std::size_t k = 0; k < square.size(); ++k)
    BOOST_TEST((CGAL::to_double(first[k].x()) == square[k][0] && CGAL::to_double(first[k].y()) == square[k][1]));
  std::size_t offset = 0;
  while (offset < triangle.size() && CGAL::to_double(last[0].x()) != triangle[offset][0]) ++offset;
  BOOST_TEST_REQUIRE(offset < triangle.size());
  for (std::size_t k = 0; k < triangle.size(); ++k) {
    const auto& expected = triangle[(k + offset) % triangle.size()];
    BOOST_TEST((CGAL::to_double(last[k].x()) == expected[0] && CGAL::to_double(last[k].y()) == expected[1]));
  }
  const auto middle = morph.polygon_at(0.5);
  const double width = CGAL::to_double(middle.bbox().xmax() - middle.bbox().xmin());
  BOOST_TEST((width > 1e60 && width < 1e79), width);
}

BOOST_AUTO_TEST_CASE(the_automatic_correspondence_falls_back_to_multiresolution_beyond_the_exact_size) {
  // 1300 x 500 vertices: beyond the physical search's size, so the automatic
  // choice takes the fuzzy one; with the exact limit lowered below 1300 x 500
  // cells it is searched by the multi-resolution solver instead of failing
  // (at this size that solver runs exactly, so the pairs are the optimum's).
  std::mt19937 random(11);
  const Ring big = random_star_polygon(1300, random);
  const Ring small = similarity_transform(random_star_polygon(500, random), 0.8, 0, 0.1, 0);
  Morph_options options;
  options.correspondence.max_exact_pairs = 1e5;
  // The two stars lie on each other; paired by position the physical search
  // would be allowed at this size.
  options.position = Position_rule::never;
  const Polygon_morpher_2<Epick> morph(to_polygon<Epick>(big), to_polygon<Epick>(small), options);
  BOOST_TEST(morph.used_multiresolution_fallback());
  BOOST_TEST((morph.correspondence_method() == Correspondence_method::fuzzy));
  const Vertex_correspondence exact = compute_vertex_correspondence(to_polygon<Epick>(big), to_polygon<Epick>(small));
  BOOST_TEST(std::abs(morph.correspondence().cost - exact.cost) <= 1e-9 * exact.cost);
  // Asked for the fuzzy correspondence by name, the limit stands.
  options.correspondence_method = Correspondence_method::fuzzy;
  BOOST_CHECK_THROW(Polygon_morpher_2<Epick>(to_polygon<Epick>(big), to_polygon<Epick>(small), options),
                    Invalid_argument_error);
  // Within the limit nothing changes.
  const Polygon_morpher_2<Epick> small_morph(load<Epick>("glyph_sans_E"), load<Epick>("glyph_sans_F"));
  BOOST_TEST(!small_morph.used_multiresolution_fallback());
}

BOOST_AUTO_TEST_CASE(the_interpolator_is_the_morph_as_a_function_of_t) {
  // flubber-style: one vertex count at every t, the morph's paired vertices
  // exactly, t outside [0, 1] only when asked for.
  const auto e = load<Epick>("glyph_sans_E"), f = load<Epick>("glyph_sans_F");
  const Polygon_morpher_2<Epick> morph(e, f);
  const Morph_interpolator frame = morph_interpolator(e, f);
  for (const double t : {0.0, 0.3, 0.5, 1.0}) {
    const auto expected = morph.vertices_at(t), got = frame(t);
    BOOST_TEST_REQUIRE(got.size() == expected.size());
    BOOST_TEST(got.size() == morph.correspondence().pairs.size());
    for (std::size_t k = 0; k < got.size(); ++k) BOOST_TEST((got[k] == expected[k]), "t = " << t);
  }
  BOOST_CHECK_THROW(frame(1.2), Invalid_argument_error);
  const Morph_interpolator overshooting = morph_interpolator(e, f, Morph_options{}, Extrapolation::continued);
  const auto past = overshooting(1.2);
  BOOST_TEST(past.size() == morph.correspondence().pairs.size());
  for (const auto& p : past) BOOST_TEST((std::isfinite(p[0]) && std::isfinite(p[1])));
  const Morph_interpolator copy = frame;  // shares the morph
  BOOST_TEST((copy(0.5) == frame(0.5)));
}

BOOST_AUTO_TEST_CASE(with_a_hint_frame_0_is_the_source_from_its_vertex_0) {
  // A known pair starts the search there; the frames still list the source
  // from its first vertex, as without a hint (once frame 0 began at vertex I).
  const Ring e = load_ring("glyph_sans_E"), f = load_ring("glyph_sans_F");
  for (const Vertex_pair hint : {Vertex_pair{3, 2}, Vertex_pair{7, 5}, Vertex_pair{0, 0}}) {
    Morph_options options;
    options.correspondence.hint = hint;
    const Polygon_morpher_2<Epick> morph(to_polygon<Epick>(e), to_polygon<Epick>(f), options);
    const auto first = morph.polygon_at(0.0);
    BOOST_TEST_REQUIRE(first.size() == e.size());
    for (std::size_t k = 0; k < e.size(); ++k)
      BOOST_TEST((first[k].x() == e[k][0] && first[k].y() == e[k][1]), "hint " << hint.source << ":" << hint.target);
    BOOST_TEST(morph.correspondence().pairs.front().source == 0u);
    // The hint's pair is still among the pairs.
    const auto& pairs = morph.correspondence().pairs;
    BOOST_TEST((std::find(pairs.begin(), pairs.end(), hint) != pairs.end()));
  }
}

BOOST_AUTO_TEST_CASE_TEMPLATE(far_from_the_origin_or_tiny_the_morph_moves_with_its_inputs, K, Kernels) {
  // The morph of moved inputs is the moved morph: translated by 1e12 (where
  // doubles are 1.2e-4 apart, 1.3e-7 of E's size: the in-betweens there are
  // within two such steps) and scaled by 1e-9. E and F have integer
  // coordinates, which the translation keeps exactly; the cow's are rounded
  // to 1.2e-4 by it, and its morph (a control triple of near neighbours)
  // amplifies that about 400 times. The exact rational kernel gives the same
  // in-betweens from the same rounded input, so the difference is the
  // input's, not the arithmetic's (doc/robustness.md).
  struct Case {
    const char *source, *target;
    std::optional<Vertex_pair> hint;
    double far_tolerance;  // relative to the outline's size
  };
  for (const Case& c : {Case{"glyph_sans_E", "glyph_sans_F", std::nullopt, 3e-7},
                        Case{"icon_cow", "icon_deer", Vertex_pair{153, 99}, 2e-4}}) {
    const Ring a = load_ring(c.source), b = load_ring(c.target);
    Morph_options options = Morph_options::paper();
    options.correspondence.hint = c.hint;
    const Polygon_morpher_2<K> reference(to_polygon<K>(a), to_polygon<K>(b), options);
    double size = 0;
    for (const auto& p : a) size = std::max({size, std::abs(p[0] - a[0][0]), std::abs(p[1] - a[0][1])});
    struct Motion {
      double scale, dx, dy, tolerance;
    };
    for (const Motion& m : {Motion{1.0, 1e12, -1e12, c.far_tolerance}, Motion{1e-9, 0.0, 0.0, 1e-9}}) {
      const Ring ma = similarity_transform(a, m.scale, 0, m.dx, m.dy);
      const Ring mb = similarity_transform(b, m.scale, 0, m.dx, m.dy);
      const Polygon_morpher_2<K> moved(to_polygon<K>(ma), to_polygon<K>(mb), options);
      const Polygon_morpher_2<Cartesian_rational> exact(to_polygon<Cartesian_rational>(ma),
                                                        to_polygon<Cartesian_rational>(mb), options);
      BOOST_TEST((moved.correspondence().pairs == reference.correspondence().pairs), c.source);
      for (double t : {0.0, 0.3, 0.7, 1.0}) {
        const auto expected = reference.vertices_at(t), got = moved.vertices_at(t), exact_got = exact.vertices_at(t);
        BOOST_TEST_REQUIRE(expected.size() == got.size());
        double worst = 0, from_exact = 0;
        for (std::size_t k = 0; k < got.size(); ++k) {
          worst = std::max(worst, std::hypot(got[k][0] - (m.scale * expected[k][0] + m.dx),
                                             got[k][1] - (m.scale * expected[k][1] + m.dy)));
          from_exact = std::max(from_exact, std::hypot(got[k][0] - exact_got[k][0], got[k][1] - exact_got[k][1]));
        }
        BOOST_TEST(worst <= m.tolerance * m.scale * size,
                   c.source << " t " << t << " scale " << m.scale << ": " << worst / (m.scale * size));
        // The far coordinates themselves are 1.2e-4 apart: 1e-6 of the size is a few of those steps.
        BOOST_TEST(from_exact <= (m.dx != 0 ? 1e-6 : 1e-9) * m.scale * size,
                   c.source << " t " << t << " against the exact kernel: " << from_exact / (m.scale * size));
      }
    }
  }
}

BOOST_AUTO_TEST_CASE_TEMPLATE(rigid_motion_stays_rigid_and_turns_linearly, K, Kernels) {
  const Ring e = load_ring("glyph_sans_E");
  const Ring moved = similarity_transform(e, 1.0, 150.0, 3000.0, -1200.0);
  const std::vector<Point> source = points_of(e);
  const double area = shoelace_area(source);
  for (const Matrix_blend blend : {Matrix_blend::shoemake_duff, Matrix_blend::paper}) {
    Morph_options options = Morph_options::paper();
    options.blend = blend;
    const Polygon_morpher_2<K> morpher(to_polygon<K>(e), to_polygon<K>(moved), options);
    BOOST_TEST(morpher.correspondence().similarity == 1.0, tt::tolerance(1e-12));
    BOOST_TEST(morpher.decomposition().theta == 150.0, tt::tolerance(1e-9));
    for (int k = 0; k <= 10; ++k) {
      const double t = k / 10.0;
      const std::vector<Point> frame = points_of(morpher.polygon_at(t));
      BOOST_REQUIRE_EQUAL(frame.size(), source.size());
      const double turned = std::atan2(frame[1][1] - frame[0][1], frame[1][0] - frame[0][0]) -
                            std::atan2(source[1][1] - source[0][1], source[1][0] - source[0][0]);
      const double turned_degrees = std::remainder(turned * 180 / M_PI, 360.0);
      if (blend == Matrix_blend::shoemake_duff) {
        for (std::size_t v = 0; v < frame.size(); ++v)
          BOOST_TEST(edge_length(frame, v) == edge_length(source, v), tt::tolerance(1e-9));
        BOOST_TEST(shoelace_area(frame) == area, tt::tolerance(1e-9));
        BOOST_TEST(turned_degrees == std::remainder(150.0 * t, 360.0), tt::tolerance(1e-9));
      } else if (k == 5) {
        // The printed formula: scale |0.5 + 0.5 e^{i 75 deg}| = cos(37.5 deg) at t = 0.5.
        const double scale = std::cos(37.5 * M_PI / 180);
        BOOST_TEST(shoelace_area(frame) == area * scale * scale, tt::tolerance(1e-9));
      }
    }
  }
}

BOOST_AUTO_TEST_CASE_TEMPLATE(affine_images_interpolate_as_the_transformation, K, Kernels) {
  std::mt19937 random(31);
  std::uniform_real_distribution<double> entry(-2, 2), shift(-500, 500);
  const Ring f = load_ring("glyph_sans_F");
  const Point centroid = shoelace_centroid(points_of(f));
  int tried = 0;
  while (tried < 12) {
    const Matrix_2 a{{{entry(random), entry(random)}, {entry(random), entry(random)}}};
    const double det = a[0][0] * a[1][1] - a[0][1] * a[1][0];
    if (det < 0.05) continue;
    ++tried;
    const Point offset{shift(random), shift(random)};
    const Ring image = apply(a, offset, f);
    const Polygon_morpher_2<K> morpher(to_polygon<K>(f), to_polygon<K>(image), identity_pairs(f.size()), std::nullopt,
                                       Morph_options::paper());
    Matrix_2 stretch{};
    const Matrix_2 q = independent_rotation(a, stretch);
    const double theta = std::atan2(q[1][0], q[0][0]) * 180 / M_PI;
    for (const double t : {0.1, 0.37, 0.5, 0.8}) {
      // T_t(X) = R(t theta) ((1 - t) I + t C) (X - c) + c + t (T(c) - c).
      const Matrix_2 m = multiply(rotation_matrix(t * theta),
                                  Matrix_2{{{1 - t + t * stretch[0][0], t * stretch[0][1]},
                                            {t * stretch[1][0], 1 - t + t * stretch[1][1]}}});
      const Point tc{a[0][0] * centroid[0] + a[0][1] * centroid[1] + offset[0],
                     a[1][0] * centroid[0] + a[1][1] * centroid[1] + offset[1]};
      std::vector<Point> expected;
      for (const auto& x : f) {
        const double dx = x[0] - centroid[0], dy = x[1] - centroid[1];
        expected.push_back({m[0][0] * dx + m[0][1] * dy + centroid[0] + t * (tc[0] - centroid[0]),
                            m[1][0] * dx + m[1][1] * dy + centroid[1] + t * (tc[1] - centroid[1])});
      }
      const std::vector<Point> got = points_of(morpher.polygon_at(t));
      BOOST_TEST(max_distance(got, expected) < 1e-9 * diameter(expected), "t " << t << " det " << det);
    }
  }
}

BOOST_AUTO_TEST_CASE_TEMPLATE(frames_do_not_depend_on_where_the_outlines_sit, K, Kernels) {
  const Ring e = load_ring("glyph_sans_E"), f = load_ring("glyph_sans_F");
  const Polygon_morpher_2<K> here(to_polygon<K>(e), to_polygon<K>(f), Morph_options::paper());
  for (const Point v : {Point{1e6, -2e6}, Point{-3.5e5, 7.25e5}, Point{12.5, 0.25}}) {
    const Ring ev = similarity_transform(e, 1, 0, v[0], v[1]);
    const Ring fv = similarity_transform(f, 1, 0, v[0], v[1]);
    const Polygon_morpher_2<K> there(to_polygon<K>(ev), to_polygon<K>(fv), Morph_options::paper());
    BOOST_TEST((there.correspondence().pairs == here.correspondence().pairs));
    for (const double t : {0.0, 0.3, 0.5, 0.9, 1.0}) {
      std::vector<Point> expected = points_of(here.polygon_at(t));
      for (Point& p : expected) p = {p[0] + v[0], p[1] + v[1]};
      const std::vector<Point> got = points_of(there.polygon_at(t));
      BOOST_TEST(max_distance(got, expected) <= 1e-9 * diameter(expected), "t " << t << " v " << v[0]);
    }
  }
  // About the origin (the paper's pivot) a turning morph does depend on v:
  // the shape swings around the origin.
  Morph_options paper = Morph_options::paper();
  paper.pivot = Interpolation_pivot::origin;
  const Ring turned = similarity_transform(e, 1, 90, 0, 0);
  const Polygon_morpher_2<K> near(to_polygon<K>(e), to_polygon<K>(turned), paper);
  BOOST_TEST(near.decomposition().theta == 90.0, tt::tolerance(1e-9));
  const Polygon_morpher_2<K> far(to_polygon<K>(similarity_transform(e, 1, 0, 1e4, 0)),
                                 to_polygon<K>(similarity_transform(turned, 1, 0, 1e4, 0)), paper);
  std::vector<Point> shifted = points_of(near.polygon_at(0.5));
  for (Point& p : shifted) p[0] += 1e4;
  BOOST_TEST(max_distance(points_of(far.polygon_at(0.5)), shifted) > 1000.0);
}

BOOST_AUTO_TEST_CASE_TEMPLATE(endpoints_are_exactly_source_and_target, K, Kernels) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"glyph_sans_E", "glyph_sans_F"},  // m > n
      {"glyph_sans_F", "glyph_sans_E"},  // m < n
      {"glyph_sans_N", "glyph_sans_F"},  // m = n
      {"prim_square", "prim_triangle"}};
  for (const auto& [a, b] : cases) {
    const auto source = load<K>(a);
    const auto target = load<K>(b);
    for (const Collapse_rule collapse : {Collapse_rule::converge, Collapse_rule::spread}) {
      Morph_options options = Morph_options::paper();
      options.collapse = collapse;
      const Polygon_morpher_2<K> morpher(source, target, options);
      const auto first = morpher.polygon_at(0.0);
      const auto last = morpher.polygon_at(1.0);
      BOOST_TEST_REQUIRE(first.size() == source.size());
      BOOST_TEST_REQUIRE(last.size() == target.size());
      // Same ring, started at the first pair's vertex.
      const std::size_t s0 = morpher.correspondence().pairs.front().source;
      const std::size_t t0 = morpher.correspondence().pairs.front().target;
      for (std::size_t k = 0; k < source.size(); ++k) BOOST_TEST((first[k] == source[(s0 + k) % source.size()]));
      for (std::size_t k = 0; k < target.size(); ++k) BOOST_TEST((last[k] == target[(t0 + k) % target.size()]));
    }
  }
  // m = n: a square against a rotated square.
  const Ring square = load_ring("prim_square");
  const auto a = to_polygon<K>(square);
  const auto b = to_polygon<K>(similarity_transform(square, 2, 30, 5, 5));
  const Polygon_morpher_2<K> morpher(a, b, Morph_options::paper());
  const auto first = morpher.polygon_at(0.0), last = morpher.polygon_at(1.0);
  const std::size_t s0 = morpher.correspondence().pairs.front().source;
  const std::size_t t0 = morpher.correspondence().pairs.front().target;
  for (std::size_t k = 0; k < 4; ++k) {
    BOOST_TEST((first[k] == a[(s0 + k) % 4]));
    BOOST_TEST((last[k] == b[(t0 + k) % 4]));
  }
}

BOOST_AUTO_TEST_CASE_TEMPLATE(collapsed_vertices_converge_or_spread_along_target_edges, K, Kernels) {
  const auto e = load<K>("glyph_sans_E");
  const auto f = load<K>("glyph_sans_F");
  Morph_options spread = Morph_options::paper();
  spread.collapse = Collapse_rule::spread;
  const Polygon_morpher_2<K> converging(e, f, Morph_options::paper());
  const Polygon_morpher_2<K> spreading(e, f, spread);
  const auto near_end = converging.vertices_at(1.0);
  const auto spread_end = spreading.vertices_at(1.0);
  const auto& pairs = converging.correspondence().pairs;
  const std::vector<Point> fp = points_of(f);
  std::size_t moved = 0;
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    // Converging: every path ends on its target vertex.
    BOOST_TEST(max_distance({near_end[k]}, {fp[pairs[k].target]}) == 0.0);
    // Spreading: it ends on the boundary of F, next to its target vertex.
    const Point& p = spread_end[k];
    const Point& v = fp[pairs[k].target];
    if (p != v) {
      ++moved;
      const Point& before = fp[(pairs[k].target + fp.size() - 1) % fp.size()];
      const Point& after = fp[(pairs[k].target + 1) % fp.size()];
      const auto on = [&](const Point& q) {
        const double cross = (q[0] - v[0]) * (p[1] - v[1]) - (q[1] - v[1]) * (p[0] - v[0]);
        return std::abs(cross) <= 1e-9 * std::hypot(q[0] - v[0], q[1] - v[1]) * std::hypot(p[0] - v[0], p[1] - v[1]) + 1e-9;
      };
      BOOST_TEST((on(before) || on(after)));
    }
  }
  BOOST_TEST(moved == 2u);  // E has 12 vertices, F 10: two collapse
  // Both end exactly on F.
  BOOST_TEST((spreading.polygon_at(1.0) == converging.polygon_at(1.0)));
}

// The paper's experiments: E to F automatically; cow to deer and chicken to
// rooster from one given pair, as in the paper (here the tips of the noses,
// the rightmost vertices, found from the data), and automatically too. Every
// frame of an 11-frame morph is computed; how many are simple is reported
// (run with --log_level=message), not asserted: that is the quality
// benchmark's job.
BOOST_AUTO_TEST_CASE_TEMPLATE(paper_experiments_produce_every_frame, K, Kernels) {
  const auto rightmost = [](const Ring& ring) {
    std::size_t best = 0;
    for (std::size_t k = 1; k < ring.size(); ++k)
      if (ring[k][0] > ring[best][0]) best = k;
    return best;
  };
  const std::vector<std::tuple<std::string, std::string, bool>> cases = {
      {"glyph_sans_E", "glyph_sans_F", false}, {"icon_cow", "icon_deer", true},
      {"icon_cow", "icon_deer", false},        {"icon_chicken", "icon_rooster", true},
      {"icon_chicken", "icon_rooster", false}};
  for (const auto& [a, b, hinted] : cases) {
    if (std::is_same_v<K, Epeck> && a != "glyph_sans_E") continue;  // slow, and the same numbers
    const Ring ra = load_ring(a), rb = load_ring(b);
    Morph_options options = Morph_options::paper();
    if (hinted) options.correspondence.hint = Vertex_pair{rightmost(ra), rightmost(rb)};
    const Polygon_morpher_2<K> morpher(to_polygon<K>(ra), to_polygon<K>(rb), options);
    const auto frames = morpher.frames(11);
    BOOST_TEST_REQUIRE(frames.size() == 11u);
    std::size_t simple = 0;
    for (const auto& frame : frames) {
      BOOST_TEST(frame.size() >= std::min(ra.size(), rb.size()));
      for (const auto& p : frame) {
        BOOST_TEST(std::isfinite(CGAL::to_double(p.x())));
        BOOST_TEST(std::isfinite(CGAL::to_double(p.y())));
      }
      if (check_outline(frame).is_valid()) ++simple;
    }
    BOOST_TEST(check_outline(frames.front()).is_valid());
    BOOST_TEST(check_outline(frames.back()).is_valid());
    const auto& triple = morpher.control_triple();
    BOOST_TEST_MESSAGE(a << " to " << b << (hinted ? " (nose hint)" : " (automatic)") << ": " << simple
                         << " of 11 frames simple; sim_p " << morpher.correspondence().similarity
                         << "; control pairs " << triple.pair_index[0] << ", " << triple.pair_index[1] << ", "
                         << triple.pair_index[2] << "; theta " << morpher.decomposition().theta);
  }
}

BOOST_AUTO_TEST_CASE(bad_arguments_are_rejected) {
  const auto e = load<Epick>("glyph_sans_E");
  const auto f = load<Epick>("glyph_sans_F");
  const Polygon_morpher_2<Epick> morpher(e, f, Morph_options::paper());
  BOOST_CHECK_THROW(morpher.polygon_at(-0.1), Invalid_argument_error);
  BOOST_CHECK_THROW(morpher.polygon_at(1.0000001), Invalid_argument_error);
  BOOST_CHECK_THROW(morpher.frames(1), Invalid_argument_error);
  // A control triple whose target points are collinear (three pairs on F's left side).
  const auto& pairs = morpher.correspondence().pairs;
  BOOST_CHECK_THROW(Polygon_morpher_2<Epick>(e, f, pairs, std::array<std::size_t, 3>{0, 11, 11}),
                    Invalid_argument_error);
  BOOST_CHECK_THROW(Polygon_morpher_2<Epick>(e, f, pairs, std::array<std::size_t, 3>{0, 1, 40}),
                    Invalid_argument_error);
  // A reflected target cannot be reached by a rotation and a stretch.
  const Ring er = load_ring("glyph_sans_E");
  Ring mirrored;
  for (const auto& p : er) mirrored.push_back({-p[0], p[1]});
  BOOST_CHECK_THROW(Polygon_morpher_2<Epick>(e, to_polygon<Epick>(mirrored), identity_pairs(er.size()),
                                             std::array<std::size_t, 3>{0, 1, 2}),
                    Invalid_argument_error);
}

BOOST_AUTO_TEST_CASE(an_extrapolated_rigid_motion_stays_rigid) {
  // E onto a copy turned by 90 degrees and moved: T is that rigid motion, and
  // past the ends the frames continue it, X(t) = p + t (T(p) - p) + R(90 t)
  // (X - p) about the pivot p, by the paper's method and by the default.
  const Ring e = load_ring("glyph_sans_E");
  const Ring turned = similarity_transform(e, 1.0, 90.0, 1500.0, -300.0);
  for (const Morph_options& options : {Morph_options{}, Morph_options::paper()}) {
    const Polygon_morpher_2<Epick> morph(to_polygon<Epick>(e), to_polygon<Epick>(turned), options);
    BOOST_TEST_REQUIRE(morph.decomposition().theta == 90.0, tt::tolerance(1e-9));
    const std::vector<Point> start = morph.vertices_at(0.0);
    const Point p = morph.pivot();
    const auto moved = morph.transformation().transform(Epick::Point_2(p[0], p[1]));
    const Point image{moved.x(), moved.y()};
    const double size = diameter(start);
    for (const double t : {-0.75, -0.25, 1.2, 1.5, 2.0, 3.0}) {
      const std::vector<Point> frame = morph.vertices_at(t, Extrapolation::continued);
      const double c = std::cos(t * M_PI / 2), s = std::sin(t * M_PI / 2);
      std::vector<Point> expected;
      for (const Point& x : start) {
        const double dx = x[0] - p[0], dy = x[1] - p[1];
        expected.push_back({p[0] + t * (image[0] - p[0]) + c * dx - s * dy, p[1] + t * (image[1] - p[1]) + s * dx + c * dy});
      }
      BOOST_TEST(max_distance(frame, expected) < 1e-9 * size, "t = " << t);
    }
  }
}

BOOST_AUTO_TEST_CASE(extrapolation_in_zero_one_is_vertices_at_and_past_the_ends_continues_them) {
  const auto e = load<Epick>("glyph_sans_E");
  const auto f = load<Epick>("glyph_sans_F");
  Morph_options intrinsic;
  intrinsic.method = Interpolation_method::intrinsic;
  for (const Morph_options& options : {Morph_options{}, Morph_options::paper(), intrinsic}) {
    const Polygon_morpher_2<Epick> morph(e, f, options);
    // Exactly the checked frames, fallback included, in [0, 1].
    for (const double t : {0.0, 0.1, 0.37, 0.5, 0.9, 1.0})
      BOOST_TEST((morph.vertices_at(t, Extrapolation::continued) == morph.vertices_at(t)), "t = " << t);
    // Continuous at both ends: a step of 1e-7 in t moves no vertex by more
    // than 1e-5 of the outline's size.
    const double size = diameter(morph.vertices_at(0.0));
    BOOST_TEST(max_distance(morph.vertices_at(1 + 1e-7, Extrapolation::continued), morph.vertices_at(1.0)) < 1e-5 * size);
    BOOST_TEST(max_distance(morph.vertices_at(-1e-7, Extrapolation::continued), morph.vertices_at(0.0)) < 1e-5 * size);
    // ... and not stuck at the end outlines.
    BOOST_TEST(max_distance(morph.vertices_at(1.2, Extrapolation::continued), morph.vertices_at(1.0)) > 1e-3 * size);
    BOOST_CHECK_THROW(morph.vertices_at(1.2), Invalid_argument_error);
    BOOST_CHECK_THROW(morph.vertices_at(1.2, Extrapolation::none), Invalid_argument_error);
    BOOST_CHECK_THROW(morph.vertices_at(std::nan(""), Extrapolation::continued), Invalid_argument_error);
    BOOST_CHECK_THROW(morph.vertices_at(std::numeric_limits<double>::infinity(), Extrapolation::continued),
                      Invalid_argument_error);
  }
  // Linear paths continue as straight lines: X(2) = 2 X1 - X0, X(-1) = 2 X0 - X1.
  Morph_options linear;
  linear.method = Interpolation_method::linear;
  const Polygon_morpher_2<Epick> straight(e, f, linear);
  const std::vector<Point> x0 = straight.vertices_at(0.0), x1 = straight.vertices_at(1.0);
  std::vector<Point> beyond, before;
  for (std::size_t k = 0; k < x0.size(); ++k) {
    beyond.push_back({2 * x1[k][0] - x0[k][0], 2 * x1[k][1] - x0[k][1]});
    before.push_back({2 * x0[k][0] - x1[k][0], 2 * x0[k][1] - x1[k][1]});
  }
  BOOST_TEST(max_distance(straight.vertices_at(2.0, Extrapolation::continued), beyond) < 1e-9 * diameter(x0));
  BOOST_TEST(max_distance(straight.vertices_at(-1.0, Extrapolation::continued), before) < 1e-9 * diameter(x0));
}

BOOST_AUTO_TEST_SUITE_END()

// The baselines of the quality benchmark: the same correspondence, other
// in-betweens (Interpolation_method), and the physical correspondence in a morph.
BOOST_AUTO_TEST_SUITE(interpolation_methods)

const Interpolation_method all_methods[] = {Interpolation_method::fuzzy, Interpolation_method::linear,
                                            Interpolation_method::intrinsic};

BOOST_AUTO_TEST_CASE_TEMPLATE(every_method_has_exact_end_frames_on_the_same_correspondence, K, Kernels) {
  const auto e = load<K>("glyph_sans_E");
  const auto f = load<K>("glyph_sans_F");
  const Polygon_morpher_2<K> fuzzy(e, f, Morph_options::paper());
  const std::vector<Point> e_points = points_of(e), f_points = points_of(f);
  for (const Interpolation_method method : all_methods) {
    Morph_options options = Morph_options::paper();
    options.method = method;
    const Polygon_morpher_2<K> morpher(e, f, options);
    BOOST_TEST((morpher.correspondence().pairs == fuzzy.correspondence().pairs));
    // The end frames are the inputs' own vertices, bit for bit.
    const auto& pairs = morpher.correspondence().pairs;
    const auto at0 = morpher.vertices_at(0.0), at1 = morpher.vertices_at(1.0);
    for (std::size_t k = 0; k < pairs.size(); ++k) {
      BOOST_TEST((at0[k] == e_points[pairs[k].source]));
      BOOST_TEST((at1[k] == f_points[pairs[k].target]));
    }
    BOOST_TEST((points_of(morpher.polygon_at(0.0)) == points_of(fuzzy.polygon_at(0.0))));
    BOOST_TEST((points_of(morpher.polygon_at(1.0)) == points_of(fuzzy.polygon_at(1.0))));
    // In between, the methods differ.
    if (method != Interpolation_method::fuzzy)
      BOOST_TEST((morpher.vertices_at(0.5) != fuzzy.vertices_at(0.5)));
  }
}

BOOST_AUTO_TEST_CASE_TEMPLATE(linear_on_a_translation_moves_every_vertex_by_t_times_it, K, Kernels) {
  const Ring e = load_ring("glyph_sans_E");
  const double dx = 1234, dy = -567;
  const Ring moved = similarity_transform(e, 1.0, 0.0, dx, dy);
  Morph_options options = Morph_options::paper();
  options.method = Interpolation_method::linear;
  options.correspondence.hint = Vertex_pair{0, 0};
  const Polygon_morpher_2<K> morpher(to_polygon<K>(e), to_polygon<K>(moved), options);
  for (const double t : {0.1, 0.25, 0.5, 0.9}) {
    const auto frame = morpher.vertices_at(t);
    BOOST_REQUIRE_EQUAL(frame.size(), e.size());
    for (std::size_t k = 0; k < frame.size(); ++k) {
      const Vertex_pair p = morpher.correspondence().pairs[k];
      BOOST_TEST(p.source == p.target);
      // x + t d, one rounding of t d and one of the sum: exact to the last bit.
      BOOST_TEST(frame[k][0] == e[p.source][0] + t * dx);
      BOOST_TEST(frame[k][1] == e[p.source][1] + t * dy);
    }
  }
}

BOOST_AUTO_TEST_CASE_TEMPLATE(intrinsic_on_a_rigid_motion_stays_rigid, K, Kernels) {
  const Ring e = load_ring("glyph_sans_E");
  const Ring moved = similarity_transform(e, 1.0, 130.0, 2500.0, 900.0);
  for (const Intrinsic_closure closure : {Intrinsic_closure::lengths, Intrinsic_closure::lengths_and_angles}) {
    Morph_options options = Morph_options::paper();
    options.method = Interpolation_method::intrinsic;
    options.intrinsic_closure = closure;
    const Polygon_morpher_2<K> morpher(to_polygon<K>(e), to_polygon<K>(moved), options);
    const std::vector<Point> source = points_of(e);
    const double area = shoelace_area(source);
    for (int k = 1; k < 10; ++k) {
      const double t = k / 10.0;
      const std::vector<Point> frame = points_of(morpher.polygon_at(t));
      BOOST_REQUIRE_EQUAL(frame.size(), source.size());
      for (std::size_t v = 0; v < frame.size(); ++v)
        for (std::size_t w = v + 1; w < frame.size(); ++w)  // every distance, not just the edges
          BOOST_TEST(std::hypot(frame[v][0] - frame[w][0], frame[v][1] - frame[w][1]) ==
                         std::hypot(source[v][0] - source[w][0], source[v][1] - source[w][1]),
                     tt::tolerance(1e-9));
      BOOST_TEST(shoelace_area(frame) == area, tt::tolerance(1e-9));
      const double turned = std::atan2(frame[1][1] - frame[0][1], frame[1][0] - frame[0][0]) -
                            std::atan2(source[1][1] - source[0][1], source[1][0] - source[0][0]);
      BOOST_TEST(std::remainder(turned * 180 / M_PI, 360.0) == 130.0 * t, tt::tolerance(1e-9));
    }
  }
}

BOOST_AUTO_TEST_CASE(intrinsic_blends_lengths_and_angles_and_closes) {
  // A square into a long rectangle (same correspondence, no rotation): the
  // edge lengths blend linearly and the corners stay right angles, and the
  // closure needs no correction because the blend closes by itself.
  const std::vector<Point> square = {{0, 0}, {2, 0}, {2, 2}, {0, 2}};
  const std::vector<Point> rectangle = {{10, 0}, {18, 0}, {18, 1}, {10, 1}};
  const auto half = intrinsic_in_between(square, rectangle, 0.5);
  BOOST_TEST(std::hypot(half[1][0] - half[0][0], half[1][1] - half[0][1]) == 5.0, tt::tolerance(1e-12));
  BOOST_TEST(std::hypot(half[2][0] - half[1][0], half[2][1] - half[1][1]) == 1.5, tt::tolerance(1e-12));
  BOOST_TEST(half[1][1] - half[0][1] == 0.0, tt::tolerance(1e-12));
  // A blend that does not close by itself is closed: a triangle into
  // another one with different angles.
  const std::vector<Point> a = {{0, 0}, {4, 0}, {0, 3}}, b = {{0, 0}, {1, 0}, {0.5, 5}};
  for (const double t : {0.2, 0.5, 0.8}) {
    const auto frame = intrinsic_in_between(a, b, t);
    const internal::Intrinsic_outline o(frame);
    for (std::size_t k = 0; k < 3; ++k) BOOST_TEST(std::isfinite(frame[k][0] + frame[k][1]));
    BOOST_TEST(shoelace_area(frame) > 0);
    // The turning angles are the blends (lengths took the correction).
    const internal::Intrinsic_outline oa(a), ob(b);
    for (std::size_t k = 0; k < 3; ++k)
      BOOST_TEST(o.turning[k] == (1 - t) * oa.turning[k] + t * ob.turning[k], tt::tolerance(1e-9));
  }
  BOOST_CHECK_THROW(intrinsic_in_between(a, square, 0.5), Invalid_argument_error);
  BOOST_CHECK_THROW(linear_in_between(a, square, 0.5), Invalid_argument_error);
}

BOOST_AUTO_TEST_CASE(the_lengths_and_angles_closure_shares_the_correction) {
  // The triangles above do not close by themselves. Closed by lengths and
  // angles, the frame keeps the blend's total turn (a simple outline in the
  // same orientation), both kinds of quantity take part, and the lengths
  // move less than when they carry the whole correction.
  const std::vector<Point> a = {{0, 0}, {4, 0}, {0, 3}}, b = {{0, 0}, {1, 0}, {0.5, 5}};
  const internal::Intrinsic_outline oa(a), ob(b);
  for (const double t : {0.2, 0.5, 0.8}) {
    const auto shared = intrinsic_in_between(a, b, t, Intrinsic_closure::lengths_and_angles);
    const auto published = intrinsic_in_between(a, b, t, Intrinsic_closure::lengths);
    const internal::Intrinsic_outline o(shared), p(published);
    double total_turn = 0, length_change = 0, turning_change = 0, published_length_change = 0;
    for (std::size_t k = 0; k < 3; ++k) {
      const double length = (1 - t) * oa.length[k] + t * ob.length[k];
      const double turning = (1 - t) * oa.turning[k] + t * ob.turning[k];
      total_turn += o.turning[k];
      length_change += std::abs(o.length[k] - length);
      turning_change += std::abs(o.turning[k] - turning);
      published_length_change += std::abs(p.length[k] - length);
    }
    BOOST_TEST(total_turn == 2 * M_PI, tt::tolerance(1e-12));
    BOOST_TEST(shoelace_area(shared) > 0);
    BOOST_TEST(turning_change > 1e-3, t);
    BOOST_TEST(length_change > 1e-3, t);
    BOOST_TEST(length_change < published_length_change, t);
    // The mean of the points is placed as in the published method.
    BOOST_TEST(o.mean[0] == p.mean[0], tt::tolerance(1e-12));
    BOOST_TEST(o.mean[1] == p.mean[1], tt::tolerance(1e-12));
  }
  BOOST_TEST((intrinsic_in_between(a, b, 0.0, Intrinsic_closure::lengths_and_angles) == a));
  BOOST_TEST((intrinsic_in_between(a, b, 1.0, Intrinsic_closure::lengths_and_angles) == b));
  // A blend that closes by itself needs no correction either way.
  const std::vector<Point> square = {{0, 0}, {2, 0}, {2, 2}, {0, 2}};
  const std::vector<Point> rectangle = {{10, 0}, {18, 0}, {18, 1}, {10, 1}};
  const auto half = intrinsic_in_between(square, rectangle, 0.5, Intrinsic_closure::lengths_and_angles);
  const auto half_published = intrinsic_in_between(square, rectangle, 0.5);
  for (std::size_t k = 0; k < 4; ++k)
    for (int c = 0; c < 2; ++c) BOOST_TEST(half[k][c] == half_published[k][c], tt::tolerance(1e-9));
}

// The reference case for the closure: with the physical correspondence, the
// published intrinsic blend of the bison into the cow folds short edges
// over in most frames; sharing the correction with the angles keeps every
// frame valid, and the edge lengths nearer their blends, on every pair of
// icons and glyphs tried.
BOOST_AUTO_TEST_CASE(sharing_the_closure_with_the_angles_keeps_short_edges_from_folding) {
  std::vector<double> ts;
  for (int k = 0; k <= 10; ++k) ts.push_back(k / 10.0);
  const auto frames_of = [&](const Polygon_morpher_2<Epick>& morpher) {
    std::vector<std::vector<Point>> frames;
    for (double t : ts) frames.push_back(morpher.vertices_at(t));
    return frames;
  };
  const std::vector<std::pair<std::string, std::string>> pairs = {
      {"icon_bison", "icon_cow"}, {"icon_cow", "icon_deer"},     {"icon_chicken", "icon_rooster"},
      {"glyph_sans_E", "glyph_sans_F"}, {"glyph_sans_V", "glyph_sans_W"}, {"glyph_sans_E", "glyph_serif_E"}};
  for (const auto& [from, to] : pairs) {
    const auto source = load<Epick>(from);
    const auto target = load<Epick>(to);
    Morph_options options = Morph_options::paper();
    options.correspondence_method = Correspondence_method::physical;
    options.position = Position_rule::never;  // the correspondence these counts were measured on
    options.method = Interpolation_method::intrinsic;
    const Polygon_morpher_2<Epick> published(source, target, options);
    options.intrinsic_closure = Intrinsic_closure::lengths_and_angles;
    const Polygon_morpher_2<Epick> shared(source, target, options);
    const std::size_t published_invalid = check_frames(published, ts).invalid_count();
    const std::size_t shared_invalid = check_frames(shared, ts).invalid_count();
    BOOST_TEST(shared_invalid <= published_invalid, from << " to " << to);
    if (from == "icon_bison") {
      BOOST_TEST(published_invalid >= 5u);
      BOOST_TEST(shared_invalid == 0u);
    }
    const Morph_quality p = morph_quality(frames_of(published), ts), q = morph_quality(frames_of(shared), ts);
    BOOST_TEST(q.edge_length_distortion < p.edge_length_distortion, from << " to " << to);
    BOOST_TEST(q.angle_distortion_degrees < 10.0, from << " to " << to);  // the angles took only a share
  }
}

BOOST_AUTO_TEST_CASE(a_fitted_transformation_recovers_an_affine_or_similar_copy) {
  const Ring e = load_ring("glyph_sans_E");
  const Matrix_2 shear{{{1.2, 0.5}, {-0.3, 0.9}}};
  Ring sheared, similar;
  for (const auto& p : e) {
    sheared.push_back({shear[0][0] * p[0] + shear[0][1] * p[1] + 40, shear[1][0] * p[0] + shear[1][1] * p[1] - 70});
  }
  similar = similarity_transform(e, 2.5, 33.0, -900.0, 120.0);
  const auto affine = fit_affine_transformation(points_of(e), points_of(sheared), Affine_fit::affine);
  BOOST_REQUIRE(affine.has_value());
  for (int r = 0; r < 2; ++r)
    for (int c = 0; c < 2; ++c) BOOST_TEST(affine->linear[r][c] == shear[r][c], tt::tolerance(1e-12));
  BOOST_TEST(affine->translation[0] == 40.0, tt::tolerance(1e-9));
  BOOST_TEST(affine->translation[1] == -70.0, tt::tolerance(1e-9));
  const auto rigid = fit_affine_transformation(points_of(e), points_of(similar), Affine_fit::similarity);
  BOOST_REQUIRE(rigid.has_value());
  const double c = 2.5 * std::cos(33.0 * M_PI / 180), s = 2.5 * std::sin(33.0 * M_PI / 180);
  BOOST_TEST(rigid->linear[0][0] == c, tt::tolerance(1e-12));
  BOOST_TEST(rigid->linear[1][0] == s, tt::tolerance(1e-12));
  BOOST_TEST(rigid->translation[0] == -900.0, tt::tolerance(1e-9));
  // A similarity fitted to a sheared copy stays a rotation times a scale.
  const auto restricted = fit_affine_transformation(points_of(e), points_of(sheared), Affine_fit::similarity);
  BOOST_REQUIRE(restricted.has_value());
  BOOST_TEST(restricted->linear[0][0] == restricted->linear[1][1], tt::tolerance(1e-12));
  BOOST_TEST(restricted->linear[0][1] == -restricted->linear[1][0], tt::tolerance(1e-12));
  // A mirror image has no orientation-preserving affine fit: the similarity is used instead.
  Ring mirrored;
  for (const auto& p : e) mirrored.push_back({-p[0], p[1]});
  const auto fallback = fit_affine_transformation(points_of(e), points_of(mirrored), Affine_fit::affine);
  BOOST_REQUIRE(fallback.has_value());
  BOOST_TEST(fallback->linear[0][0] == fallback->linear[1][1], tt::tolerance(1e-12));
  BOOST_TEST(!fit_affine_transformation(std::vector<Point>(3, Point{1, 1}), std::vector<Point>(3, Point{2, 2})));
  BOOST_CHECK_THROW(fit_affine_transformation(points_of(e), std::vector<Point>(3, Point{0, 0})),
                    Invalid_argument_error);
}

BOOST_AUTO_TEST_CASE_TEMPLATE(a_fitted_morph_of_an_affine_copy_is_the_interpolated_map, K, Kernels) {
  // With T fitted to an exact affine copy, T^-1 of the target is the source,
  // and every in-between is T_t of the source.
  const Ring e = load_ring("glyph_sans_E");
  Ring image;
  for (const auto& p : e) image.push_back({1.1 * p[0] + 0.4 * p[1] + 300, -0.2 * p[0] + 0.8 * p[1] - 50});
  Morph_options options = Morph_options::paper();
  options.transformation = Transformation_rule::least_squares_affine;
  const Polygon_morpher_2<K> morpher(to_polygon<K>(e), to_polygon<K>(image), options);
  BOOST_TEST((morpher.control_triple().rule == Control_triple_rule::none));
  for (const double t : {0.25, 0.5, 0.75}) {
    const Affine_map_2 tt_map =
        interpolate_transformation(Affine_map_2::from(morpher.transformation()), t, morpher.pivot());
    const auto frame = morpher.vertices_at(t);
    for (std::size_t k = 0; k < frame.size(); ++k) {
      const auto& x = e[morpher.correspondence().pairs[k].source];
      const auto expected = tt_map(x[0], x[1]);
      BOOST_TEST(std::hypot(frame[k][0] - expected[0], frame[k][1] - expected[1]) < 1e-8);
    }
  }
}

BOOST_AUTO_TEST_CASE(intrinsic_frames_can_keep_the_blended_area) {
  // E into F (12 to 10 vertices): the intrinsic blend as published changes
  // the area; scaled, every in-between has (1 - t) A0 + t A1, and its turning
  // angles are those of the published frame (a uniform scale keeps angles).
  const auto e = load<Epick>("glyph_sans_E");
  const auto f = load<Epick>("glyph_sans_F");
  Morph_options published = Morph_options::paper();
  published.method = Interpolation_method::intrinsic;
  Morph_options scaled = published;
  scaled.blend_intrinsic_area = true;
  const Polygon_morpher_2<Epick> a(e, f, published), b(e, f, scaled);
  const double a0 = shoelace_area(b.vertices_at(0.0)), a1 = shoelace_area(b.vertices_at(1.0));
  double largest_change = 0;
  for (const double t : {0.2, 0.5, 0.8}) {
    const auto plain = a.vertices_at(t), kept = b.vertices_at(t);
    const double blend = (1 - t) * a0 + t * a1;
    BOOST_TEST(shoelace_area(kept) == blend, tt::tolerance(1e-9));
    largest_change = std::max(largest_change, std::abs(shoelace_area(plain) - blend) / blend);
    const internal::Intrinsic_outline oa(plain), ob(kept);
    for (std::size_t k = 0; k < plain.size(); ++k) BOOST_TEST(std::abs(oa.turning[k] - ob.turning[k]) < 1e-9);
  }
  BOOST_TEST(largest_change > 1e-3);  // the scaling did something
}

BOOST_AUTO_TEST_CASE_TEMPLATE(rigid_on_a_rigid_motion_stays_rigid_with_exact_endpoints, K, Kernels) {
  // Every triangle turns by the same 140 degrees and keeps its shape: the
  // least squares are met exactly, and each frame is the source turned by
  // 140 t (distances kept, the turn linear in t).
  const Ring e = load_ring("glyph_sans_E");
  const Ring moved = similarity_transform(e, 1.0, 140.0, 3000.0, -1200.0);
  std::vector<Vertex_pair> pairs;
  for (std::size_t k = 0; k < e.size(); ++k) pairs.push_back({k, k});
  Morph_options options;
  options.method = Interpolation_method::rigid;
  options.fallback.clear();
  options.triangulation = Compatible_triangulation_options{};  // unrefined: no Steiner point needed
  const Polygon_morpher_2<K> morpher(to_polygon<K>(e), to_polygon<K>(moved), pairs, std::nullopt, options);
  BOOST_REQUIRE(morpher.triangulation() != nullptr);
  BOOST_TEST(morpher.triangulation()->steiner_points() == 0u);  // the source's triangulation fits a turned copy
  const std::vector<Point> source = points_of(e);
  const double size = std::hypot(1000.0, 1000.0);
  for (int k = 1; k < 10; ++k) {
    const double t = k / 10.0;
    const std::vector<Point> frame = morpher.vertices_at(t);
    BOOST_REQUIRE_EQUAL(frame.size(), source.size());
    for (std::size_t a = 0; a < frame.size(); ++a)
      for (std::size_t b = a + 1; b < frame.size(); ++b) {
        const double here = std::hypot(frame[b][0] - frame[a][0], frame[b][1] - frame[a][1]);
        const double there = std::hypot(source[b][0] - source[a][0], source[b][1] - source[a][1]);
        BOOST_TEST(std::abs(here - there) < 1e-9 * size);
      }
    const double turned = std::atan2(frame[1][1] - frame[0][1], frame[1][0] - frame[0][0]) -
                          std::atan2(source[1][1] - source[0][1], source[1][0] - source[0][0]);
    BOOST_TEST(std::remainder(turned * 180 / M_PI - 140.0 * t, 360.0) == 0.0, tt::tolerance(1e-7));
  }
  BOOST_TEST((points_of(morpher.polygon_at(0.0)) == points_of(to_polygon<K>(e))));
  BOOST_TEST((points_of(morpher.polygon_at(1.0)) == points_of(to_polygon<K>(moved))));
}

BOOST_AUTO_TEST_CASE(rigid_on_an_affine_copy_is_the_interpolated_map_of_every_triangle) {
  // Every triangle has the same affine map A, so the least squares are met by
  // the blend of A itself: each frame is A_t (x - c) + c_t, A_t the paper's
  // Shoemake-Duff blend of T.
  const Ring e = load_ring("glyph_sans_E");
  const Matrix_2 a{{{1.1, 0.4}, {-0.2, 0.8}}};
  Ring image;
  for (const auto& p : e) image.push_back({a[0][0] * p[0] + a[0][1] * p[1] + 300, a[1][0] * p[0] + a[1][1] * p[1] - 50});
  std::vector<Vertex_pair> pairs;
  for (std::size_t k = 0; k < e.size(); ++k) pairs.push_back({k, k});
  Morph_options options;
  options.method = Interpolation_method::rigid;
  options.fallback.clear();
  // Unrefined: the refinement smooths its Steiner points in each embedding
  // apart, by angles, which an affine map does not keep, so the triangles'
  // maps would differ.
  options.triangulation = Compatible_triangulation_options{};
  const Polygon_morpher_2<Epick> morpher(to_polygon<Epick>(e), to_polygon<Epick>(image), pairs, std::nullopt,
                                         options);
  const Polar_decomposition d = polar_decomposition(a);
  for (const double t : {0.25, 0.5, 0.75}) {
    const Matrix_2 m = blend_matrix(d, t, Matrix_blend::shoemake_duff);
    const auto frame = morpher.vertices_at(t);
    // The frame minus its first point against A_t applied to the source
    // minus its first point: no translation to guess.
    for (std::size_t k = 1; k < frame.size(); ++k) {
      const double dx = e[k][0] - e[0][0], dy = e[k][1] - e[0][1];
      const double ex = m[0][0] * dx + m[0][1] * dy, ey = m[1][0] * dx + m[1][1] * dy;
      BOOST_TEST(std::hypot(frame[k][0] - frame[0][0] - ex, frame[k][1] - frame[0][1] - ey) < 1e-8);
    }
  }
}

BOOST_AUTO_TEST_CASE(rigid_needs_the_spread_collapse) {
  Morph_options options;
  options.method = Interpolation_method::rigid;
  options.collapse = Collapse_rule::converge;
  BOOST_CHECK_THROW(Polygon_morpher_2<Epick>(load<Epick>("glyph_sans_E"), load<Epick>("glyph_sans_F"), options),
                    Invalid_argument_error);
}

BOOST_AUTO_TEST_CASE_TEMPLATE(a_morph_can_use_the_physical_correspondence, K, Kernels) {
  const auto e = load<K>("glyph_sans_E");
  const auto f = load<K>("glyph_sans_F");
  Morph_options options = Morph_options::paper();
  options.correspondence_method = Correspondence_method::physical;
  options.position = Position_rule::never;  // Sederberg and Greenwood's work alone
  const Polygon_morpher_2<K> morpher(e, f, options);
  const Vertex_correspondence physical = physical_correspondence(e, f);
  BOOST_TEST((morpher.correspondence().pairs == physical.pairs));
  BOOST_TEST(morpher.correspondence().cost == physical.cost);
  const std::vector<Point> e_points = points_of(e), f_points = points_of(f);
  for (const Interpolation_method method : all_methods) {
    options.method = method;
    const Polygon_morpher_2<K> m(e, f, options);
    const auto at0 = m.vertices_at(0.0), at1 = m.vertices_at(1.0);
    for (std::size_t k = 0; k < physical.pairs.size(); ++k) {
      BOOST_TEST((at0[k] == e_points[physical.pairs[k].source]));
      BOOST_TEST((at1[k] == f_points[physical.pairs[k].target]));
    }
  }
}

BOOST_AUTO_TEST_SUITE_END()

// Exact simplicity (CGAL's sweep), for the ring pull's tests.
bool is_simple_ring_exactly(const Ring& ring) {
  const CGAL::Polygon_2<Epick> polygon = to_polygon<Epick>(ring);
  return polygon.is_simple();
}

// check_frames: each frame decided exactly, with the reason.
BOOST_AUTO_TEST_SUITE(frame_validity)

BOOST_AUTO_TEST_CASE(the_default_fallback_ends_in_a_morph_that_cannot_fold) {
  // Z into S paired by shape: the fuzzy frames cross themselves at some t,
  // and no frame of intrinsic, fuzzy-intrinsic or linear is valid at some
  // of them (2 invalid frames of 11 with the previous default's chain
  // without its last entry); the convex-combination morph, the default
  // fallback, gives valid ones there, as the end of that chain too.
  const auto z = load<Epick>("glyph_sans_Z");
  const auto s = load<Epick>("glyph_sans_S");
  std::vector<double> ts;
  for (int k = 0; k <= 10; ++k) ts.push_back(k / 10.0);
  Morph_options with;
  with.position = Position_rule::never;
  Morph_options without = with;
  without.fallback.pop_back();
  BOOST_REQUIRE((Morph_options{}.fallback.back() == Interpolation_method::convex_combination));
  const Frames_check before = check_frames(Polygon_morpher_2<Epick>(z, s, without), ts);
  const Frames_check after = check_frames(Polygon_morpher_2<Epick>(z, s, with), ts);
  BOOST_TEST(before.invalid_count() > 0u);  // the case needs the fallback
  BOOST_TEST(after.invalid_count() == 0u);
  Morph_options chain = with;
  chain.fallback = Morph_options::fallback_chain();
  Morph_options chain_without = chain;
  chain_without.fallback.pop_back();
  BOOST_TEST(check_frames(Polygon_morpher_2<Epick>(z, s, chain_without), ts).invalid_count() > 0u);
  BOOST_TEST(check_frames(Polygon_morpher_2<Epick>(z, s, chain), ts).invalid_count() == 0u);
}

BOOST_AUTO_TEST_CASE(every_frame_of_the_convex_combination_morph_is_valid) {
  const auto z = load<Epick>("glyph_sans_Z");
  const auto s = load<Epick>("glyph_sans_S");
  Morph_options options;
  options.method = Interpolation_method::convex_combination;
  options.fallback.clear();
  const Polygon_morpher_2<Epick> morpher(z, s, options);
  std::vector<double> ts;
  for (int k = 0; k <= 20; ++k) ts.push_back(k / 20.0);
  BOOST_TEST(check_frames(morpher, ts).invalid_count() == 0u);
}

BOOST_AUTO_TEST_CASE(two_scales_of_one_coastline_pair_by_position_and_do_not_turn) {
  // Italy 1:110m into 1:10m: the outlines lie on each other, so the default
  // pairs by position; by shape alone the fitted T turns by tens of degrees.
  const auto coarse = load<Epick>("country_italy_110m");
  const auto fine = load<Epick>("country_italy_10m");
  const Polygon_morpher_2<Epick> positional(coarse, fine);
  BOOST_TEST(positional.used_positional_correspondence());
  BOOST_TEST(std::abs(positional.decomposition().theta) < 2.0);
  Morph_options by_shape;
  by_shape.position = Position_rule::never;
  const Polygon_morpher_2<Epick> shape_only(coarse, fine, by_shape);
  BOOST_TEST(!shape_only.used_positional_correspondence());
  BOOST_TEST(std::abs(shape_only.decomposition().theta) > 10.0);
}

struct Fixed_frames {  // a morpher stand-in with known frames
  std::vector<CGAL::Polygon_2<Epick>> polygons;
  CGAL::Polygon_2<Epick> polygon_at(double t) const { return polygons[static_cast<std::size_t>(t * 2 + 0.5)]; }
};

BOOST_AUTO_TEST_CASE(a_self_intersecting_frame_is_found_with_its_edges) {
  const Fixed_frames frames{{to_polygon<Epick>({{0, 0}, {4, 0}, {4, 4}, {0, 4}}),
                             to_polygon<Epick>({{0, 0}, {4, 4}, {4, 0}, {0, 4}}),  // a bow tie
                             to_polygon<Epick>({{0, 0}, {4, 0}, {2, 3}})}};
  const Frames_check checked = check_frames(frames, {0.0, 0.5, 1.0});
  BOOST_TEST(checked.frames.size() == 3u);
  BOOST_TEST(checked.invalid_count() == 1u);
  BOOST_TEST(checked.frames[0].is_valid());
  BOOST_TEST(checked.frames[2].is_valid());
  BOOST_REQUIRE(checked.first_invalid() != nullptr);
  BOOST_TEST(checked.first_invalid()->t == 0.5);
  const Outline_check& c = checked.first_invalid()->check;
  BOOST_TEST((c.defect == Outline_defect::not_simple));
  BOOST_TEST(c.first_edge == 0u);  // (0,0)-(4,4) crosses (4,0)-(0,4) at (2,2)
  BOOST_TEST(c.second_edge == 2u);
  BOOST_TEST(c.x == 2.0);
  BOOST_TEST(c.y == 2.0);
}

BOOST_AUTO_TEST_CASE_TEMPLATE(known_simple_morphs_pass_and_a_collapsing_one_fails, K, Kernels) {
  const Polygon_morpher_2<K> e_to_f(load<K>("glyph_sans_E"), load<K>("glyph_sans_F"), Morph_options::paper());
  std::vector<double> ts;
  for (int k = 0; k <= 10; ++k) ts.push_back(k / 10.0);
  BOOST_TEST(check_frames(e_to_f, ts).all_valid());
  // Linear paths of a triangle turned by 180 degrees meet at its centroid at
  // t = 1/2: that frame is one point.
  const Ring triangle = {{0, 100}, {-86.60254, -50}, {86.60254, -50}};
  const Ring turned = similarity_transform(triangle, 1.0, 180.0, 0.0, 0.0);
  Morph_options options = Morph_options::paper();
  options.method = Interpolation_method::linear;
  options.correspondence.hint = Vertex_pair{0, 0};
  const Polygon_morpher_2<K> linear(to_polygon<K>(triangle), to_polygon<K>(turned), options);
  const Frames_check checked = check_frames(linear, ts);
  BOOST_TEST(checked.invalid_count() >= 1u);
  BOOST_REQUIRE(checked.first_invalid() != nullptr);
  BOOST_TEST(checked.first_invalid()->t == 0.5);
  // The fuzzy morph turns the triangle instead: every frame valid.
  options.method = Interpolation_method::fuzzy;
  BOOST_TEST(check_frames(Polygon_morpher_2<K>(to_polygon<K>(triangle), to_polygon<K>(turned), options), ts)
                 .all_valid());
}

// The reference case of doc/quality.md: the paper's morph of the cow into the
// deer has frames that cross themselves; the default's (physical
// correspondence, fitted T, spread collapse, fallback) has none.
BOOST_AUTO_TEST_CASE(the_default_morph_keeps_frames_valid_where_the_paper_folds) {
  const auto cow = load<Epick>("icon_cow");
  const auto deer = load<Epick>("icon_deer");
  std::vector<double> ts;
  for (int k = 0; k <= 10; ++k) ts.push_back(k / 10.0);
  const Polygon_morpher_2<Epick> paper(cow, deer, Morph_options::paper());
  BOOST_TEST(check_frames(paper, ts).invalid_count() >= 1u);
  const Polygon_morpher_2<Epick> fine(cow, deer);
  BOOST_TEST((fine.correspondence_method() == Correspondence_method::physical));
  BOOST_TEST((fine.control_triple().rule == Control_triple_rule::none));
  BOOST_TEST(check_frames(fine, ts).all_valid());
  // The fallback only replaces frames that are not valid outlines (one
  // correspondence for both: without a fallback the automatic choice has no
  // validity to go by).
  Morph_options checked;
  checked.correspondence_method = Correspondence_method::physical;
  const Polygon_morpher_2<Epick> repaired(cow, deer, checked);
  BOOST_TEST(check_frames(repaired, ts).all_valid());
  Morph_options plain = checked;
  plain.fallback.clear();
  const Polygon_morpher_2<Epick> unchecked(cow, deer, plain);
  std::size_t replaced = 0;
  for (const double t : ts) {
    const CGAL::Polygon_2<Epick> own = unchecked.polygon_at(t);
    if (check_outline(own).is_valid())
      BOOST_TEST((points_of(own) == points_of(repaired.polygon_at(t))), t);
    else
      ++replaced;
  }
  BOOST_TEST(replaced >= 1u);  // the fallback did something here
}

// A fallback frame is put where the frame it replaces was: the intrinsic
// frame, turned and shifted onto it (least squares), so the vertex paths do
// not jump to where the intrinsic method places its frames.
BOOST_AUTO_TEST_CASE(a_fallback_frame_is_placed_rigidly_onto_the_frame_it_replaces) {
  const auto distance = [](const Point& a, const Point& b) { return std::hypot(a[0] - b[0], a[1] - b[1]); };
  const auto cow = load<Epick>("icon_cow");
  const auto deer = load<Epick>("icon_deer");
  Morph_options options;
  options.correspondence_method = Correspondence_method::physical;
  options.fallback = {Interpolation_method::intrinsic};
  const Polygon_morpher_2<Epick> placed(cow, deer, options);
  options.fallback.clear();
  const Polygon_morpher_2<Epick> unchecked(cow, deer, options);
  options.method = Interpolation_method::intrinsic;
  const Polygon_morpher_2<Epick> intrinsic(cow, deer, options);
  std::size_t compared = 0;
  for (int k = 1; k < 10; ++k) {
    const double t = k / 10.0;
    const std::vector<Point> own = unchecked.vertices_at(t), other = intrinsic.vertices_at(t);
    if (check_outline(to_polygon<Epick>(own)).is_valid() || !check_outline(to_polygon<Epick>(other)).is_valid())
      continue;
    ++compared;
    const std::vector<Point> frame = placed.vertices_at(t);
    BOOST_REQUIRE_EQUAL(frame.size(), other.size());
    const std::size_t n = frame.size();
    // Rigid: every distance between consecutive vertices and across the
    // outline is the intrinsic frame's.
    double size = 0;
    for (std::size_t i = 0; i < n; ++i) size = std::max(size, distance(other[i], other[0]));
    for (std::size_t i = 0; i < n; ++i) {
      BOOST_TEST(std::abs(distance(frame[i], frame[(i + 1) % n]) - distance(other[i], other[(i + 1) % n])) <=
                 1e-9 * size);
      BOOST_TEST(std::abs(distance(frame[i], frame[(i + n / 2) % n]) - distance(other[i], other[(i + n / 2) % n])) <=
                 1e-9 * size);
    }
    // Onto the replaced frame: the same vertex centroid, and the turn that
    // fits best (no cross moment left between the two).
    Point c_frame{0, 0}, c_own{0, 0};
    for (std::size_t i = 0; i < n; ++i)
      for (int a = 0; a < 2; ++a) {
        c_frame[a] += frame[i][a] / static_cast<double>(n);
        c_own[a] += own[i][a] / static_cast<double>(n);
      }
    BOOST_TEST(distance(c_frame, c_own) <= 1e-9 * size);
    double dot = 0, cross = 0;
    for (std::size_t i = 0; i < n; ++i) {
      const double fx = frame[i][0] - c_own[0], fy = frame[i][1] - c_own[1];
      const double ox = own[i][0] - c_own[0], oy = own[i][1] - c_own[1];
      dot += fx * ox + fy * oy;
      cross += fx * oy - fy * ox;
    }
    BOOST_TEST(dot > 0);
    BOOST_TEST(std::abs(cross) <= 1e-9 * dot);
  }
  BOOST_TEST(compared >= 1u);  // the intrinsic fallback replaced frames here
}

// The automatic correspondence is the physical one wherever its search is
// small enough, paired by shape or by position: validity comes from the
// fallback, not from choosing a correspondence by its frames. Paired by
// shape, the physical morph of M into N has frames that cross themselves;
// the convex-combination fallback mends every one of them.
BOOST_AUTO_TEST_CASE(the_automatic_correspondence_is_physical_and_the_fallback_makes_its_frames_valid) {
  std::vector<double> ts;
  for (int k = 0; k <= 10; ++k) ts.push_back(k / 10.0);
  const auto m = load<Epick>("glyph_sans_M");
  const auto n = load<Epick>("glyph_sans_N");
  Morph_options by_shape;
  by_shape.position = Position_rule::never;
  Morph_options unchecked = by_shape;
  unchecked.fallback.clear();
  const Polygon_morpher_2<Epick> raw(m, n, unchecked);
  BOOST_TEST((raw.correspondence_method() == Correspondence_method::physical));
  BOOST_TEST(check_frames(raw, ts).invalid_count() >= 1u);
  const Polygon_morpher_2<Epick> automatic(m, n, by_shape);
  BOOST_TEST((automatic.correspondence_method() == Correspondence_method::physical));
  BOOST_TEST(!automatic.used_positional_correspondence());
  BOOST_TEST((automatic.correspondence().pairs == raw.correspondence().pairs));
  BOOST_TEST(check_frames(automatic, ts).all_valid());
  const Polygon_morpher_2<Epick> positional(m, n);
  BOOST_TEST(positional.used_positional_correspondence());
  BOOST_TEST((positional.correspondence_method() == Correspondence_method::physical));
  BOOST_TEST(check_frames(positional, ts).all_valid());
}

// The least-work start does not see where the outlines are: by shape alone
// it turns the morph of Colorado into Wyoming (two rectangles side by side)
// by about 98 degrees, the square into the triangle by 113 and the bison into
// the cow by 91. None of these is turned against the other, so the default
// pairs them by position, in the frame where both are centred and of one
// area, and the morph turns far less; a copy turned on purpose is paired by
// shape and keeps its turn.
BOOST_AUTO_TEST_CASE(the_automatic_correspondence_does_not_spin_outlines_drawn_upright) {
  std::vector<double> ts;
  for (int k = 0; k <= 10; ++k) ts.push_back(k / 10.0);
  const std::pair<const char*, const char*> pairs[] = {
      {"state_colorado", "state_wyoming"}, {"prim_square", "prim_triangle"}, {"icon_bison", "icon_cow"}};
  for (const auto& [from, to] : pairs) {
    Morph_options by_shape;
    by_shape.position = Position_rule::never;
    const Polygon_morpher_2<Epick> spinning(load<Epick>(from), load<Epick>(to), by_shape);
    const Polygon_morpher_2<Epick> automatic(load<Epick>(from), load<Epick>(to));
    BOOST_TEST(!spinning.used_positional_correspondence(), from);
    BOOST_TEST(automatic.used_positional_correspondence(), from);
    BOOST_TEST(std::abs(spinning.decomposition().theta) > 60, from);
    BOOST_TEST(std::abs(automatic.decomposition().theta) < 10, from << ": " << automatic.decomposition().theta);
    BOOST_TEST(check_frames(automatic, ts).all_valid(), from);
    std::vector<std::vector<Point>> turning, still;
    for (double t : ts) turning.push_back(spinning.vertices_at(t)), still.push_back(automatic.vertices_at(t));
    BOOST_TEST(morph_quality(still, ts).turn_degrees < morph_quality(turning, ts).turn_degrees, from);
    BOOST_TEST(morph_detour(still) < morph_detour(turning), from);
    // Frame 0 is the source from its first vertex on.
    const auto source = load<Epick>(from);
    const auto first = automatic.polygon_at(0.0);
    BOOST_TEST_REQUIRE(first.size() == source.size(), from);
    BOOST_TEST((first[0] == source[0]), from);
  }
  const Ring cow = load_ring("icon_cow");
  const Polygon_morpher_2<Epick> turned(to_polygon<Epick>(cow),
                                        to_polygon<Epick>(similarity_transform(cow, 1.5, 90, 200, 50)));
  BOOST_TEST(!turned.used_positional_correspondence());
  BOOST_TEST(turned.decomposition().theta == 90.0, tt::tolerance(1e-6));
}

// pull_ring_towards: a simple ring drawn back to a goal stays simple after
// every move; it reaches a simple goal near it, and where the goal crosses
// itself every point left away from its goal is one whose goal would make
// the ring cross itself.
BOOST_AUTO_TEST_CASE(a_ring_pulled_towards_a_simple_goal_nearby_reaches_it) {
  std::mt19937 random(7);
  for (int trial = 0; trial < 20; ++trial) {
    const Ring goal = random_star_polygon(60, random);
    Ring ring = goal;
    std::uniform_real_distribution<double> shake(-0.004, 0.004);
    for (auto& p : ring) p = {p[0] + shake(random), p[1] + shake(random)};
    BOOST_REQUIRE(is_simple_ring_exactly(ring));
    BOOST_TEST(internal::pull_ring_towards(ring, goal) == goal.size());
    BOOST_TEST((ring == goal));
  }
}

BOOST_AUTO_TEST_CASE(a_ring_pulled_towards_a_crossing_goal_stays_simple_and_stops_only_where_blocked) {
  // A circle whose goal pokes five points through the far side: the goal
  // crosses itself, the pull must not.
  const std::size_t n = 64;
  Ring ring = regular_polygon(n);
  Ring goal = ring;
  for (std::size_t k = 30; k <= 34; ++k) goal[k] = {-goal[k][0] * 1.0 + 2.4, goal[k][1] * 0.5};
  for (std::size_t k = 0; k < n; ++k)
    if (k < 30 || k > 34) goal[k] = {goal[k][0] * 1.1 + 0.05, goal[k][1] * 1.1};
  BOOST_REQUIRE(!is_simple_ring_exactly(goal));
  const std::size_t moved = internal::pull_ring_towards(ring, goal);
  BOOST_TEST(is_simple_ring_exactly(ring));
  BOOST_TEST(moved >= n - 5);
  std::size_t left_away = 0;
  for (std::size_t k = 0; k < n; ++k) {
    if (ring[k] == goal[k]) continue;
    ++left_away;
    Ring there = ring;
    there[k] = goal[k];
    BOOST_TEST(!is_simple_ring_exactly(there), "point " << k << " could reach its goal");
  }
  BOOST_TEST(left_away >= 1u);   // the goal is not simple
  BOOST_TEST(left_away <= 5u);   // only the points that poke through
  // With too little work allowed the pull stops, the ring simple as it was
  // or as far as it got.
  Ring untouched = regular_polygon(n);
  internal::Ring_pull_limits tight;
  tight.work_per_point = 1;
  BOOST_TEST(internal::pull_ring_towards(untouched, goal, tight) == 0u);
  BOOST_TEST((untouched == regular_polygon(n)));
  tight.work_per_point = 12;
  Ring partway = regular_polygon(n);
  const std::size_t some = internal::pull_ring_towards(partway, goal, tight);
  BOOST_TEST(some < moved);
  BOOST_TEST(is_simple_ring_exactly(partway));
  // Random rings drawn to random goals, mostly crossing the rings' own
  // edges on the way: every result is simple.
  std::mt19937 random(11);
  std::uniform_real_distribution<double> noise(-0.6, 0.6);
  for (int trial = 0; trial < 200; ++trial) {
    Ring from = random_star_polygon(12 + static_cast<std::size_t>(trial % 40), random);
    Ring to = from;
    for (auto& p : to) p = {p[0] + noise(random), p[1] + noise(random)};
    BOOST_REQUIRE(is_simple_ring_exactly(from));
    internal::pull_ring_towards(from, to);
    BOOST_TEST(is_simple_ring_exactly(from), "trial " << trial);
  }
  // A ring that is not given as long as its goal, or too short, is left alone.
  Ring triangle = {{0, 0}, {1, 0}, {0, 1}};
  BOOST_TEST(internal::pull_ring_towards(triangle, Ring{{0, 0}, {2, 0}, {0, 1}}) == 0u);
  BOOST_TEST(internal::pull_ring_towards(ring, Ring(3, Point{0, 0})) == 0u);
}

BOOST_AUTO_TEST_SUITE_END()

// morph_quality: each measure against a case where its value is known.
BOOST_AUTO_TEST_SUITE(quality_measures)

std::vector<std::vector<Point>> frames_of(const Polygon_morpher_2<Epick>& morpher, const std::vector<double>& ts) {
  std::vector<std::vector<Point>> frames;
  for (double t : ts) frames.push_back(morpher.vertices_at(t));
  return frames;
}

const std::vector<double> eleven = {0, .1, .2, .3, .4, .5, .6, .7, .8, .9, 1};

BOOST_AUTO_TEST_CASE(two_scales_of_one_coastline_morph_straight_across_with_every_frame_valid) {
  // 1:110m into 1:10m, the default: the frames fold where detail grows in,
  // and the guided fallback mends them near the folds. Mended frames that
  // stray (a vertex pulled toward the unguided morph, a frame solved over
  // the whole box) showed as detours of 1.22 (Italy) and 1.71 (Japan), and
  // mended frames left where the solve put them as spikes out of Iceland's
  // coast (1.90); now 1.06, 1.03 and 1.32, against 1.10, 1.035 and 1.33 for
  // linear frames, which fold.
  for (const auto& [country, most] : {std::pair<std::string, double>{"country_italy", 1.15},
                                      {"country_japan_honshu", 1.15}, {"country_iceland", 1.4}}) {
    const Polygon_morpher_2<Epick> morpher(to_polygon<Epick>(load_ring(country + "_110m")),
                                           to_polygon<Epick>(load_ring(country + "_10m")));
    BOOST_TEST(morpher.used_positional_correspondence(), country);
    const std::vector<std::vector<Point>> frames = frames_of(morpher, eleven);
    for (std::size_t k = 1; k + 1 < frames.size(); ++k)
      BOOST_TEST(is_valid_outline(to_polygon<Epick>(frames[k])), country << " at t = " << eleven[k]);
    BOOST_TEST(morph_quality(frames, eleven).detour < most, country);
  }
}

// Japan 1:110m into 1:10m: the guided mend keeps the box's triangulation an
// embedding, so it can move ring points where a triangle of the box is
// turned over in the frame it replaces although the frame's ring is simple
// there (at t = 0.8, as first measured: a ring point moved by 0.026 of
// H(S, T)). Pulled back, the mended frame keeps only the departures its ring
// needs, the morph goes no further out of its way than unpulled, and no
// further than linear frames do (which fold).
BOOST_AUTO_TEST_CASE(the_mended_ring_is_pulled_back_where_it_stays_simple) {
  const auto source = to_polygon<Epick>(load_ring("country_japan_honshu_110m"));
  const auto target = to_polygon<Epick>(load_ring("country_japan_honshu_10m"));
  Morph_options unchecked;
  unchecked.fallback.clear();
  Morph_options unpulled;
  unpulled.pull_mended_ring = false;
  const Polygon_morpher_2<Epick> raw(source, target, unchecked), kept(source, target, unpulled),
      pulled(source, target);
  // The unchecked morph must pair the vertices as the checked ones do (the
  // automatic choice can weigh invalid frames), so that its frame is the one
  // they mend.
  BOOST_REQUIRE(raw.correspondence().pairs == pulled.correspondence().pairs);
  BOOST_REQUIRE(kept.correspondence().pairs == pulled.correspondence().pairs);
  const Ring frame = raw.vertices_at(0.8);
  BOOST_REQUIRE(!is_simple_ring_exactly(frame));  // the case needs the mend
  const Ring mended = kept.vertices_at(0.8), drawn_back = pulled.vertices_at(0.8);
  BOOST_TEST(is_simple_ring_exactly(mended));
  BOOST_TEST(is_simple_ring_exactly(drawn_back));
  BOOST_TEST(boundary_hausdorff_distance(drawn_back, frame) < 0.5 * boundary_hausdorff_distance(mended, frame));
  std::size_t away = 0;
  for (std::size_t k = 0; k < frame.size(); ++k) away += drawn_back[k] != frame[k];
  BOOST_TEST(away >= 1u);
  BOOST_TEST(away * 20 < frame.size());
  Morph_options linear = unchecked;
  linear.method = Interpolation_method::linear;
  const Polygon_morpher_2<Epick> straight(source, target, linear);
  BOOST_TEST(morph_quality(frames_of(pulled, eleven), eleven).detour <=
             morph_quality(frames_of(straight, eleven), eleven).detour);
  BOOST_TEST(morph_quality(frames_of(pulled, eleven), eleven).detour <=
             morph_quality(frames_of(kept, eleven), eleven).detour);
}

BOOST_AUTO_TEST_CASE(a_translation_has_no_distortion_and_a_linear_half_turn_shrinks_to_nothing) {
  const Ring e = load_ring("glyph_sans_E");
  Morph_options options = Morph_options::paper();
  options.method = Interpolation_method::linear;
  options.correspondence.hint = Vertex_pair{0, 0};
  const Polygon_morpher_2<Epick> moved(to_polygon<Epick>(e), to_polygon<Epick>(similarity_transform(e, 1, 0, 300, 40)),
                                       options);
  const Morph_quality still = morph_quality(frames_of(moved, eleven), eleven);
  BOOST_TEST(still.area_deviation < 1e-12);
  BOOST_TEST(still.least_area_ratio == 1.0, tt::tolerance(1e-12));
  BOOST_TEST(still.edge_length_distortion < 1e-12);
  BOOST_TEST(still.angle_distortion_degrees < 1e-9);
  BOOST_TEST(still.path_roughness < 1e-12);
  BOOST_TEST(still.turn_degrees < 1e-9);
  BOOST_TEST(still.detour == 1.0, tt::tolerance(1e-9));  // H(E, E + v) = |v| at every frame

  const Polygon_morpher_2<Epick> half_turn(to_polygon<Epick>(e),
                                           to_polygon<Epick>(similarity_transform(e, 1, 180, 0, 0)), options);
  const Morph_quality shrunk = morph_quality(frames_of(half_turn, eleven), eleven);
  BOOST_TEST(std::abs(shrunk.least_area_ratio) < 1e-9);  // a point at t = 1/2
  BOOST_TEST(shrunk.area_deviation == 1.0, tt::tolerance(1e-9));
  BOOST_TEST(shrunk.edge_length_distortion == 1.0, tt::tolerance(1e-9));
  BOOST_TEST(shrunk.path_roughness < 1e-12);  // straight paths at even speed
  BOOST_TEST(shrunk.turn_degrees < 1e-9);        // linear frames are the blend

  // The fuzzy morph of the half turn is rigid: no area or length change, but
  // its vertex paths are arcs.
  options.method = Interpolation_method::fuzzy;
  const Polygon_morpher_2<Epick> turning(to_polygon<Epick>(e),
                                         to_polygon<Epick>(similarity_transform(e, 1, 180, 0, 0)), options);
  const Morph_quality rigid = morph_quality(frames_of(turning, eleven), eleven);
  BOOST_TEST(rigid.area_deviation < 1e-9);
  BOOST_TEST(rigid.edge_length_distortion < 1e-9);
  BOOST_TEST(rigid.angle_distortion_degrees < 1e-7);
  BOOST_TEST(rigid.path_roughness > 0.01);
  // At t = 0.4 the blend is the E at a fifth of its size, unturned, and the
  // frame the E turned by 72 degrees; at 0.6 both are turned on (the blend by
  // 180, the frame by 108); at 0.5 the blend is a point and has no turn.
  BOOST_TEST(rigid.turn_degrees == 72.0, tt::tolerance(1e-6));
}

BOOST_AUTO_TEST_CASE(bad_frames_are_rejected) {
  const std::vector<Point> a = {{0, 0}, {1, 0}, {0, 1}};
  BOOST_CHECK_THROW(morph_quality({a}, {0.0}), Invalid_argument_error);
  BOOST_CHECK_THROW(morph_quality({a, a}, {0.0, 0.5}), Invalid_argument_error);
  BOOST_CHECK_THROW(morph_quality({a, {{0, 0}, {1, 0}}}, {0.0, 1.0}), Invalid_argument_error);
  BOOST_TEST(morph_quality({a, a}, {0.0, 1.0}).area_deviation == 0.0);
}

// boundary_hausdorff_distance: the boundaries as curves, against values worked
// out by hand.
const std::vector<Point> unit_square = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};

BOOST_AUTO_TEST_CASE(hausdorff_distance_of_a_shifted_and_of_a_scaled_square) {
  const std::vector<Point> shifted = {{0.3, 0}, {1.3, 0}, {1.3, 1}, {0.3, 1}};
  BOOST_TEST(boundary_hausdorff_distance(unit_square, shifted) == 0.3, tt::tolerance(1e-12));
  BOOST_TEST(directed_boundary_hausdorff_distance(unit_square, shifted) == 0.3, tt::tolerance(1e-12));
  BOOST_TEST(directed_boundary_hausdorff_distance(shifted, unit_square) == 0.3, tt::tolerance(1e-12));
  // Scaled 2x about the corner (0, 0): the small square's far corner (1, 1)
  // is 1 from the big one's far edges; the big one's far corner (2, 2) is
  // sqrt(2) from (1, 1). Not symmetric directed, symmetric undirected.
  const std::vector<Point> doubled = {{0, 0}, {2, 0}, {2, 2}, {0, 2}};
  BOOST_TEST(directed_boundary_hausdorff_distance(unit_square, doubled) == 1.0, tt::tolerance(1e-12));
  BOOST_TEST(directed_boundary_hausdorff_distance(doubled, unit_square) == std::sqrt(2.0), tt::tolerance(1e-12));
  BOOST_TEST(boundary_hausdorff_distance(unit_square, doubled) == std::sqrt(2.0), tt::tolerance(1e-12));
  BOOST_TEST(boundary_hausdorff_distance(doubled, unit_square) == std::sqrt(2.0), tt::tolerance(1e-12));
  // Boundaries, not regions: a ring inside another is not at distance 0.
  const std::vector<Point> inner = {{0.25, 0.25}, {0.75, 0.25}, {0.75, 0.75}, {0.25, 0.75}};
  BOOST_TEST(directed_boundary_hausdorff_distance(inner, unit_square) == 0.25, tt::tolerance(1e-12));
  // One point is a ring: its distance to the square's boundary.
  BOOST_TEST(directed_boundary_hausdorff_distance({{0.5, 0.4}}, unit_square) == 0.4, tt::tolerance(1e-12));
  BOOST_TEST(boundary_hausdorff_distance({{0.5, 0.4}}, unit_square) == std::hypot(0.5, 0.6), tt::tolerance(1e-12));
}

BOOST_AUTO_TEST_CASE(hausdorff_distance_can_be_attained_inside_an_edge) {
  // b: a thin chevron over a; from below its two lower arms are what is near,
  // the left on the line 4x - 6y + 6 = 0, the right on x + y - 11 = 0. a: a
  // flat triangle whose bottom edge y = 0 runs under the chevron; its farthest
  // point from b is where that edge is equally far from both arms (inside the
  // edge, not at x = 5), and every vertex of a is much nearer to b.
  const std::vector<Point> chevron = {{0, 1}, {6, 5}, {10, 1}, {6, 5.5}};
  const std::vector<Point> flat = {{0, 0}, {10, 0}, {6, 0.5}};
  const double r2 = std::sqrt(2.0), r13 = std::sqrt(13.0);
  // (4x + 6) / sqrt(52) = (11 - x) / sqrt(2)
  const double x = (11 * r13 - 3 * r2) / (2 * r2 + r13);
  const double expected = (11 - x) / r2;  // 3.8856...
  BOOST_TEST(directed_boundary_hausdorff_distance(flat, chevron) == expected, tt::tolerance(1e-6));
  double at_vertices = 0;
  for (const Point& v : flat) at_vertices = std::max(at_vertices, directed_boundary_hausdorff_distance({v}, chevron));
  BOOST_TEST(at_vertices < 0.9 * expected);  // vertex sampling would give 3.18
  // The chevron's own farthest point from the flat triangle is its upper apex.
  BOOST_TEST(boundary_hausdorff_distance(chevron, flat) ==
                 std::max(expected, directed_boundary_hausdorff_distance(chevron, flat)),
             tt::tolerance(1e-12));
  BOOST_TEST(boundary_hausdorff_distance(chevron, flat) == boundary_hausdorff_distance(flat, chevron),
             tt::tolerance(1e-12));
}

BOOST_AUTO_TEST_CASE(hausdorff_distance_between_one_boundary_in_two_vertex_lists_is_zero) {
  BOOST_TEST(boundary_hausdorff_distance(unit_square, unit_square) < 1e-12);
  // Every edge split, another first vertex, the other orientation: the same
  // curve, so the split vertices (not vertices of the square) are on it too.
  const std::vector<Point> split = {{1, 0.5}, {1, 0}, {0.5, 0}, {0, 0}, {0, 0.3}, {0, 1}, {0.9, 1}, {1, 1}};
  BOOST_TEST(boundary_hausdorff_distance(unit_square, split) < 1e-12);
  BOOST_TEST(boundary_hausdorff_distance(split, unit_square) < 1e-12);
  // Repeated vertices (as in a morph's paired frames) change nothing.
  const std::vector<Point> repeated = {{0, 0}, {0, 0}, {1, 0}, {1, 1}, {1, 1}, {0, 1}};
  BOOST_TEST(boundary_hausdorff_distance(unit_square, repeated) < 1e-12);
  // A real outline against itself with every edge split.
  const Ring rooster = load_ring("icon_rooster");
  std::vector<Point> halves;
  for (std::size_t k = 0; k < rooster.size(); ++k) {
    const Point &p = rooster[k], &q = rooster[(k + 1) % rooster.size()];
    halves.push_back(p);
    halves.push_back({(p[0] + q[0]) / 2, (p[1] + q[1]) / 2});
  }
  BOOST_TEST(boundary_hausdorff_distance(rooster, halves) < 1e-9);
}

BOOST_AUTO_TEST_CASE(hausdorff_distance_rejects_empty_and_non_finite_rings) {
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  BOOST_CHECK_THROW(boundary_hausdorff_distance({}, unit_square), Invalid_argument_error);
  BOOST_CHECK_THROW(boundary_hausdorff_distance(unit_square, {}), Invalid_argument_error);
  BOOST_CHECK_THROW(directed_boundary_hausdorff_distance({}, unit_square), Invalid_argument_error);
  BOOST_CHECK_THROW(directed_boundary_hausdorff_distance(unit_square, {}), Invalid_argument_error);
  BOOST_CHECK_THROW(boundary_hausdorff_distance({{0, 0}, {nan, 1}, {1, 1}}, unit_square), Invalid_argument_error);
  BOOST_CHECK_THROW(directed_boundary_hausdorff_distance(unit_square, {{0, 0}, {1, inf}, {1, 1}}),
                    Invalid_argument_error);
}

BOOST_AUTO_TEST_CASE(detour_of_a_straight_and_of_a_swelling_morph) {
  const std::vector<Point> shifted = {{0.3, 0}, {1.3, 0}, {1.3, 1}, {0.3, 1}};
  // Straight: the square slides by (0.3, 0); H(F_t, S) + H(F_t, T) = 0.3 t +
  // 0.3 (1 - t) = H(S, T).
  std::vector<std::vector<Point>> sliding;
  for (double t : eleven) {
    std::vector<Point> frame;
    for (const Point& p : unit_square) frame.push_back({p[0] + 0.3 * t, p[1]});
    sliding.push_back(frame);
  }
  BOOST_TEST(morph_detour(sliding) == 1.0, tt::tolerance(1e-9));
  BOOST_TEST(morph_quality(sliding, eleven).detour == 1.0, tt::tolerance(1e-9));
  // Swelling: the middle frame is [-1, 2]^2. Its corner (2, 2) is sqrt(2)
  // from S's (1, 1) (and S's boundary at most 1 from its own); its corners
  // (-1, -1) and (-1, 2) are hypot(1.3, 1) from T's (0.3, 0) and (0.3, 1)
  // (and T's boundary at most 1.3 from its own); H(S, T) = 0.3.
  const std::vector<Point> swollen = {{-1, -1}, {2, -1}, {2, 2}, {-1, 2}};
  const double expected = (std::sqrt(2.0) + std::hypot(1.3, 1.0)) / 0.3;  // 10.18
  BOOST_TEST(morph_detour({unit_square, swollen, shifted}) == expected, tt::tolerance(1e-9));
  // The maximum over the in-betweens.
  BOOST_TEST(morph_detour({unit_square, sliding[3], swollen, sliding[8], shifted}) == expected, tt::tolerance(1e-9));
  // Point counts may differ from frame to frame: the same with the middle
  // frame's edges split.
  const std::vector<Point> swollen_split = {{-1, -1}, {0.5, -1}, {2, -1}, {2, 2}, {1, 2}, {-1, 2}, {-1, 0}};
  BOOST_TEST(morph_detour({unit_square, swollen_split, shifted}) == expected, tt::tolerance(1e-9));
  // No in-betweens: 1. The same outline at both ends: the floor, 1e-3 of the
  // diagonal, is the denominator.
  BOOST_TEST(morph_detour({unit_square, shifted}) == 1.0);
  BOOST_TEST(morph_detour({unit_square, shifted, unit_square}) == 0.6 / (1e-3 * std::sqrt(2.0)), tt::tolerance(1e-9));
  BOOST_CHECK_THROW(morph_detour({}), Invalid_argument_error);
  BOOST_CHECK_THROW(morph_detour({unit_square}), Invalid_argument_error);
  BOOST_CHECK_THROW(morph_detour({unit_square, {}, shifted}), Invalid_argument_error);
}

BOOST_AUTO_TEST_SUITE_END()

// ---------------------------------------------------------------------------
// Outlines with holes and several parts: the matching of parts and holes,
// and the multipolygon morph.

namespace {

template <class K>
Multipolygon_with_holes_2<K> multi_from(const std::vector<std::vector<Ring>>& parts) {
  Multipolygon_with_holes_2<K> m;
  for (const auto& rings : parts) {
    CGAL::Polygon_with_holes_2<K> p(to_polygon<K>(rings.front()));
    for (std::size_t k = 1; k < rings.size(); ++k) p.add_hole(to_polygon<K>(rings[k]));
    m.add_polygon_with_holes(p);
  }
  return m;
}

template <class K>
Multipolygon_with_holes_2<K> load_multi(const std::string& name) {
  return read_multipolygon_outline_file<K>(data_path("multi/" + name + ".wkt"));
}

Ring square_ring(double x, double y, double side, bool clockwise = false) {
  Ring r{{x, y}, {x + side, y}, {x + side, y + side}, {x, y + side}};
  if (clockwise) std::reverse(r.begin(), r.end());
  return r;
}

template <class K>
Multipolygon_with_holes_2<K> transformed(const Multipolygon_with_holes_2<K>& m, double angle, double dx, double dy) {
  const double c = std::cos(angle), s = std::sin(angle);
  const auto map = [&](const CGAL::Polygon_2<K>& ring) {
    Ring r;
    for (const auto& p : ring) {
      const double x = CGAL::to_double(p.x()), y = CGAL::to_double(p.y());
      r.push_back({c * x - s * y + dx, s * x + c * y + dy});
    }
    return to_polygon<K>(r);
  };
  Multipolygon_with_holes_2<K> out;
  for (const auto& part : m) {
    CGAL::Polygon_with_holes_2<K> p(map(part.outer_boundary()));
    for (auto h = part.holes_begin(); h != part.holes_end(); ++h) p.add_hole(map(*h));
    out.add_polygon_with_holes(p);
  }
  return out;
}

/// The (source, target) part pairs of a matching, with unmatched ones as -1.
std::set<std::pair<long, long>> pairs_of(const Part_matching& m) {
  std::set<std::pair<long, long>> pairs;
  for (const Part_match& p : m.parts)
    pairs.insert({p.source ? static_cast<long>(*p.source) : -1L, p.target ? static_cast<long>(*p.target) : -1L});
  return pairs;
}

template <class K>
bool same_rings(const Multipolygon_with_holes_2<K>& a, const Multipolygon_with_holes_2<K>& b) {
  if (a.number_of_polygons_with_holes() != b.number_of_polygons_with_holes()) return false;
  for (std::size_t k = 0; k < a.number_of_polygons_with_holes(); ++k) {
    const auto &pa = a.polygons_with_holes()[k], &pb = b.polygons_with_holes()[k];
    if (pa.outer_boundary().container() != pb.outer_boundary().container()) return false;
    if (pa.number_of_holes() != pb.number_of_holes()) return false;
    for (auto ha = pa.holes_begin(), hb = pb.holes_begin(); ha != pa.holes_end(); ++ha, ++hb)
      if (ha->container() != hb->container()) return false;
  }
  return true;
}

}  // namespace

BOOST_AUTO_TEST_SUITE(part_matching)

BOOST_AUTO_TEST_CASE(the_assignment_is_optimal_on_random_matrices) {
  std::mt19937 random(7);
  std::uniform_real_distribution<double> cost(0, 10);
  for (int trial = 0; trial < 200; ++trial) {
    const std::size_t n = 1 + trial % 6;
    std::vector<double> c(n * n);
    for (double& v : c) v = cost(random);
    const std::vector<std::size_t> found = internal::min_cost_assignment(c, n);
    std::vector<std::size_t> perm(n);
    std::iota(perm.begin(), perm.end(), std::size_t{0});
    double best = std::numeric_limits<double>::infinity();
    do {
      double total = 0;
      for (std::size_t i = 0; i < n; ++i) total += c[i * n + perm[i]];
      best = std::min(best, total);
    } while (std::next_permutation(perm.begin(), perm.end()));
    double total = 0;
    std::vector<bool> used(n, false);
    for (std::size_t i = 0; i < n; ++i) {
      BOOST_REQUIRE(found[i] < n);
      BOOST_REQUIRE(!used[found[i]]);  // a permutation
      used[found[i]] = true;
      total += c[i * n + found[i]];
    }
    BOOST_TEST(total == best, tt::tolerance(1e-9));
  }
}

BOOST_AUTO_TEST_CASE_TEMPLATE(a_moved_copy_matches_each_part_and_hole_to_itself, K, Kernels) {
  // Denmark's 8 parts and a glyph with a counter, together.
  Multipolygon_with_holes_2<K> source = load_multi<K>("country_denmark_50m");
  for (const auto& part : transformed(load_multi<K>("glyph_sans_0"), 0, 20, 50)) source.add_polygon_with_holes(part);
  for (const double scale_shift : {0.0, 1.0}) {
    const auto target = transformed(source, 0, 100 + scale_shift * 13, -40);
    const Part_matching m = match_parts(source, target);
    BOOST_TEST_REQUIRE(m.parts.size() == source.number_of_polygons_with_holes());
    for (std::size_t k = 0; k < m.parts.size(); ++k) {
      BOOST_TEST(*m.parts[k].source == k);
      BOOST_TEST(*m.parts[k].target == k);
      for (std::size_t h = 0; h < m.parts[k].holes.size(); ++h) BOOST_TEST(*m.parts[k].holes[h].target == h);
    }
    BOOST_TEST(m.cost < 1e-9);
  }
}

BOOST_AUTO_TEST_CASE_TEMPLATE(shuffled_parts_give_the_same_matching, K, Kernels) {
  const auto source = load_multi<K>("country_denmark_110m");
  const auto target = load_multi<K>("country_denmark_50m");
  const std::set<std::pair<long, long>> plain = pairs_of(match_parts(source, target));
  std::vector<std::size_t> order(target.number_of_polygons_with_holes());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::mt19937 random(3);
  for (int trial = 0; trial < 3; ++trial) {
    std::shuffle(order.begin(), order.end(), random);
    Multipolygon_with_holes_2<K> shuffled;
    for (std::size_t k : order) shuffled.add_polygon_with_holes(target.polygons_with_holes()[k]);
    std::set<std::pair<long, long>> back;  // target indices mapped back to the file's order
    for (const auto& [s, t] : pairs_of(match_parts(source, shuffled)))
      back.insert({s, t < 0 ? -1L : static_cast<long>(order[static_cast<std::size_t>(t)])});
    BOOST_TEST((back == plain));
    // The source shuffled too: the same pairs of parts.
    Multipolygon_with_holes_2<K> reversed_source;
    for (std::size_t k = source.number_of_polygons_with_holes(); k-- > 0;)
      reversed_source.add_polygon_with_holes(source.polygons_with_holes()[k]);
    std::set<std::pair<long, long>> both;
    const long last = static_cast<long>(source.number_of_polygons_with_holes()) - 1;
    for (const auto& [s, t] : pairs_of(match_parts(reversed_source, shuffled)))
      both.insert({s < 0 ? -1L : last - s, t < 0 ? -1L : static_cast<long>(order[static_cast<std::size_t>(t)])});
    BOOST_TEST((both == plain));
  }
}

BOOST_AUTO_TEST_CASE(denmark_keeps_its_islands_partners) {
  // 1:110m has Jutland and Zealand; 1:50m adds Funen, Lolland, Bornholm...
  // Each matched 1:110m part's centroid lies inside its 1:50m partner, and the
  // six islands only 1:50m has are without partners.
  const auto source = load_multi<Epick>("country_denmark_110m");
  const auto target = load_multi<Epick>("country_denmark_50m");
  const Part_matching m = match_parts(source, target);
  BOOST_TEST(m.matched_parts() == 2u);
  BOOST_TEST(m.parts.size() == 8u);
  for (const Part_match& p : m.parts) {
    if (!p.is_matched()) continue;
    const auto region = internal::region_of(source.polygons_with_holes()[*p.source]);
    const auto& shell = target.polygons_with_holes()[*p.target].outer_boundary();
    BOOST_TEST(shell.bounded_side(Epick::Point_2(region.centroid[0], region.centroid[1])) == CGAL::ON_BOUNDED_SIDE);
  }
}

BOOST_AUTO_TEST_CASE(hints_pin_a_pairing_and_bad_ones_are_refused) {
  const auto source = load_multi<Epick>("country_denmark_110m");
  const auto target = load_multi<Epick>("country_denmark_50m");
  const Part_matching plain = match_parts(source, target);
  const std::size_t partner_of_0 = *plain.parts[0].target;
  const std::size_t other = partner_of_0 == 2 ? 3 : 2;  // a part 0 is not matched with
  Part_matching_options options;
  options.hints = {{0, other}};
  const Part_matching pinned = match_parts(source, target, options);
  BOOST_TEST(*pinned.parts[0].target == other);
  BOOST_TEST(pinned.cost > plain.cost);
  options.hints = {{0, 8}};
  BOOST_CHECK_EXCEPTION(match_parts(source, target, options), Invalid_argument_error,
                        [](const Invalid_argument_error& e) { return std::string(e.what()).find("the target 8") != std::string::npos; });
  options.hints = {{0, 1}, {1, 1}};
  BOOST_CHECK_THROW(match_parts(source, target, options), Invalid_argument_error);
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(multipolygon_morph)

BOOST_AUTO_TEST_CASE_TEMPLATE(endpoints_are_the_inputs_exactly, K, Kernels) {
  const auto source = load_multi<K>("country_denmark_110m");
  const auto target = load_multi<K>("country_denmark_50m");
  const Multipolygon_morpher_2<K> morpher(source, target);
  BOOST_TEST(same_rings(morpher.multipolygon_at(0.0), source));
  BOOST_TEST(same_rings(morpher.multipolygon_at(1.0), target));
  const auto frames = morpher.frames(5);
  BOOST_TEST(same_rings(frames.front(), source));
  BOOST_TEST(same_rings(frames.back(), target));
  // In between, every part of both: 2 matched, 6 growing.
  BOOST_TEST(frames[2].number_of_polygons_with_holes() == 8u);
}

BOOST_AUTO_TEST_CASE_TEMPLATE(per_ring_rigid_motions_stay_rigid, K, Kernels) {
  // A glyph with its counter and a square beside it, turned by 20 degrees and
  // moved: every ring of every frame keeps its edge lengths.
  const Multipolygon_with_holes_2<K> source =
      multi_from<K>({{square_ring(0, 0, 4), square_ring(1, 1, 2, true)}, {square_ring(6, 0, 2)}});
  const auto target = transformed(source, 20 * 3.14159265358979323846 / 180, 30, 10);
  const Multipolygon_morpher_2<K> morpher(source, target);
  BOOST_TEST(morpher.matching().matched_parts() == 2u);
  for (const double t : {0.25, 0.5, 0.75}) {
    const auto frame = morpher.multipolygon_at(t);
    BOOST_TEST(check_multipolygon(frame).is_valid());
    for (std::size_t p = 0; p < 2; ++p) {
      const auto& part = frame.polygons_with_holes()[p];
      const auto& original = source.polygons_with_holes()[p];
      const auto lengths = [](const CGAL::Polygon_2<K>& ring) {
        std::vector<double> l;
        for (std::size_t k = 0; k < ring.size(); ++k) {
          const auto &a = ring[k], &b = ring[(k + 1) % ring.size()];
          l.push_back(std::hypot(CGAL::to_double(a.x() - b.x()), CGAL::to_double(a.y() - b.y())));
        }
        std::sort(l.begin(), l.end());
        return l;
      };
      const auto a = lengths(part.outer_boundary()), b = lengths(original.outer_boundary());
      BOOST_TEST_REQUIRE(a.size() == b.size());
      for (std::size_t k = 0; k < a.size(); ++k) BOOST_TEST(a[k] == b[k], tt::tolerance(1e-6));
      if (p == 0) {
        BOOST_TEST_REQUIRE(part.number_of_holes() == 1u);
        const auto ha = lengths(*part.holes_begin()), hb = lengths(*original.holes_begin());
        for (std::size_t k = 0; k < ha.size(); ++k) BOOST_TEST(ha[k] == hb[k], tt::tolerance(1e-6));
      }
    }
  }
}

BOOST_AUTO_TEST_CASE_TEMPLATE(a_hole_that_appears_grows_from_deep_inside_itself, K, Kernels) {
  const auto source = multi_from<K>({{square_ring(0, 0, 10)}});
  const Ring hole = square_ring(2, 3, 4, true);
  const auto target = multi_from<K>({{square_ring(0, 0, 10), hole}});
  const Multipolygon_morpher_2<K> morpher(source, target);
  BOOST_TEST_REQUIRE(morpher.matching().parts.size() == 1u);
  BOOST_TEST_REQUIRE(morpher.matching().parts[0].holes.size() == 1u);
  BOOST_TEST(!morpher.matching().parts[0].holes[0].source.has_value());
  // The anchor: deep inside the hole (the square's centre height band).
  const auto& track = morpher.tracks()[morpher.parts()[0][1]];
  BOOST_TEST(!track.morpher);
  BOOST_TEST(track.anchor[0] > 3.0);
  BOOST_TEST(track.anchor[0] < 5.0);
  BOOST_TEST(track.anchor[1] > 4.0);
  BOOST_TEST(track.anchor[1] < 6.0);
  for (const double t : {0.1, 0.3, 0.5, 0.9}) {
    const auto frame = morpher.multipolygon_at(t);
    BOOST_TEST(check_multipolygon(frame).is_valid());
    const auto& h = *frame.polygons_with_holes()[0].holes_begin();
    // Scaled by t about the anchor: area t^2 of the hole's, and the anchor inside.
    BOOST_TEST(std::abs(shoelace_area(points_of(h))) == 16 * t * t, tt::tolerance(1e-9));
    BOOST_TEST(h.bounded_side(typename K::Point_2(track.anchor[0], track.anchor[1])) == CGAL::ON_BOUNDED_SIDE);
  }
}

BOOST_AUTO_TEST_CASE_TEMPLATE(a_part_that_vanishes_shrinks_in_place_or_toward_its_neighbour, K, Kernels) {
  const auto source = multi_from<K>({{square_ring(0, 0, 4)}, {square_ring(10, 0, 2)}});
  const auto target = multi_from<K>({{square_ring(0, 0, 4)}});
  for (const Unmatched_rule rule : {Unmatched_rule::shrink, Unmatched_rule::toward_nearest}) {
    Multipolygon_morph_options options;
    options.unmatched = rule;
    const Multipolygon_morpher_2<K> morpher(source, target, options);
    BOOST_TEST(morpher.matching().matched_parts() == 1u);
    const auto& track = morpher.tracks()[morpher.parts()[1][0]];
    BOOST_TEST(track.in_source);
    if (rule == Unmatched_rule::shrink) {
      BOOST_TEST(track.anchor[0] > 10.5);  // inside the small square
      BOOST_TEST(track.anchor[0] < 11.5);
    } else {
      BOOST_TEST(track.anchor[0] == 10.0);  // its side facing the big square
    }
    for (const double t : {0.2, 0.6, 0.95}) {
      const auto frame = morpher.multipolygon_at(t);
      BOOST_TEST(check_multipolygon(frame).is_valid());
      BOOST_TEST_REQUIRE(frame.number_of_polygons_with_holes() == 2u);
      const auto vanishing = points_of(frame.polygons_with_holes()[1].outer_boundary());
      BOOST_TEST(shoelace_area(vanishing) == 4 * (1 - t) * (1 - t), tt::tolerance(1e-9));
    }
    BOOST_TEST(morpher.multipolygon_at(1.0).number_of_polygons_with_holes() == 1u);
  }
}

BOOST_AUTO_TEST_CASE(invalid_inputs_are_refused_with_the_reason) {
  // A hole outside its shell.
  const auto bad = multi_from<Epick>({{square_ring(0, 0, 4), square_ring(10, 10, 1, true)}});
  const auto good = multi_from<Epick>({{square_ring(0, 0, 4)}});
  BOOST_CHECK_EXCEPTION((Multipolygon_morpher_2<Epick>(bad, good)), Invalid_outline_error, [](const Invalid_outline_error& e) {
    return e.defect() == Outline_defect::hole_outside_shell && std::string(e.what()).find("source") != std::string::npos;
  });
  BOOST_CHECK_THROW((Multipolygon_morpher_2<Epick>(good, good).multipolygon_at(1.5)), Invalid_argument_error);
}

BOOST_AUTO_TEST_CASE(shared_pairs_morph_with_parts_kept_apart) {
  // Denmark at two scales, P to R, ! to ? and e to a: every in-between
  // certified valid, and the islands of Denmark travel little (detour near
  // 1). In e to a the counter, paired by position, runs into the closing
  // mouth of the e at t = 0.3, where no shrinking parts them: the counter is
  // left out of that frame, and only there.
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"country_denmark_110m", "country_denmark_50m"}, {"glyph_sans_P", "glyph_sans_R"},
      {"glyph_sans_exclam", "glyph_sans_question"}, {"glyph_sans_e", "glyph_sans_a"}};
  for (const auto& [a, b] : cases) {
    const Multipolygon_morpher_2<Epick> morpher(load_multi<Epick>(a), load_multi<Epick>(b));
    std::vector<std::vector<std::vector<Point>>> rings;
    std::size_t matched_left_out = 0;
    for (int k = 0; k <= 10; ++k) {
      const double t = k / 10.0;
      const auto checked = morpher.frame_at(t);
      BOOST_TEST(checked.check.is_valid(), a << " to " << b << " at t = " << t << ": " << checked.check.reason);
      matched_left_out += checked.matched_rings_dropped;
      const auto frame = morpher.multipolygon_at(t);
      BOOST_TEST(check_multipolygon(frame).is_valid(), a << " to " << b << " at t = " << t);
      std::vector<std::vector<Point>> all;
      for (const auto& part : frame) {
        all.push_back(points_of(part.outer_boundary()));
        for (auto h = part.holes_begin(); h != part.holes_end(); ++h) all.push_back(points_of(*h));
      }
      rings.push_back(all);
    }
    if (a == "country_denmark_110m") BOOST_TEST(multipolygon_detour(rings) < 1.5);
    BOOST_TEST(matched_left_out <= 1u, a << " to " << b);
  }
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(multipolygon_frame_writers)

BOOST_AUTO_TEST_CASE(wkt_and_geojson_frames_read_back_as_the_same_multipolygons) {
  const auto source = load_multi<Epick>("country_denmark_50m");
  const auto glyph = load_multi<Epick>("glyph_sans_0");
  const std::vector<Multipolygon_frame_points> frames = {multipolygon_frame_points(source),
                                                         multipolygon_frame_points(glyph)};
  const std::string wkt = write_wkt_multipolygon_frames(frames);
  const auto second_line = wkt.find('\n') + 1;
  BOOST_TEST(wkt.rfind("MULTIPOLYGON (((", 0) == 0);
  BOOST_TEST(wkt.compare(second_line, 10, "POLYGON ((") == 0);  // one part: a POLYGON with its hole
  BOOST_TEST(same_rings(read_wkt_multipolygon<Epick>(wkt.substr(0, second_line)), source));
  BOOST_TEST(same_rings(read_wkt_multipolygon<Epick>(wkt.substr(second_line)), glyph));
  const std::string geojson = write_geojson_multipolygon_frames(frames, {0.0, 1.0});
  const auto json = nlohmann::json::parse(geojson);
  BOOST_TEST(json["features"][0]["geometry"]["type"] == "MultiPolygon");
  BOOST_TEST(json["features"][1]["geometry"]["type"] == "Polygon");
  BOOST_TEST(same_rings(read_geojson_multipolygon<Epick>(json["features"][0]["geometry"].dump()), source));
  BOOST_TEST(same_rings(read_geojson_multipolygon<Epick>(json["features"][1]["geometry"].dump()), glyph));
}

BOOST_AUTO_TEST_CASE(svg_frames_draw_holes_evenodd_and_animations_need_one_structure) {
  const auto glyph = multipolygon_frame_points(load_multi<Epick>("glyph_sans_0"));
  const std::string strip = write_svg_multipolygon_filmstrip({glyph, glyph}, glyph, glyph, {0.0, 1.0});
  BOOST_TEST(strip.find("fill-rule=\"evenodd\"") != std::string::npos);
  const std::string animation = write_svg_multipolygon_animation({glyph, glyph});
  BOOST_TEST(animation.find("fill-rule=\"evenodd\"") != std::string::npos);
  BOOST_TEST(animation.find("<animate attributeName=\"d\"") != std::string::npos);
  auto fewer = glyph;
  fewer[0].pop_back();  // the counter gone
  BOOST_CHECK_THROW(write_svg_multipolygon_animation({glyph, fewer}), Invalid_argument_error);
  BOOST_CHECK_THROW(write_wkt_multipolygon_frames({Multipolygon_frame_points{}}), Invalid_argument_error);
}

BOOST_AUTO_TEST_SUITE_END()
