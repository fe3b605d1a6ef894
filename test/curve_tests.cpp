// Curved outlines: flattening within a tolerance, key points, and the fuzzy
// morph of curves through key points (Zhang 1996, figure 10: circle to
// hexagon).
#include "test_support.h"

#include <fuzzymorph/curve/Curve_morpher_2.h>
#include <fuzzymorph/curve/Curved_outline_2.h>
#include <fuzzymorph/curve/choose_key_points.h>
#include <fuzzymorph/curve/flatten_curve.h>
#include <fuzzymorph/internal/format_number.h>
#include <fuzzymorph/io/read_svg_path_curve.h>
#include <fuzzymorph/polygon/check_outline.h>

#include <boost/test/unit_test.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

using namespace fuzzymorph;
using namespace fuzzymorph::test;

namespace {

/// The circle of radius 100 about the origin as four cubics (the usual
/// 0.5522847 handle length), as in ../shared/shapes/prim_circle64.svgpath.
Curved_outline_2 bezier_circle(double r = 100) {
  const double h = 0.55228475 * r;
  Curved_outline_2 c;
  c.segments.push_back(Curve_segment::cubic({r, 0}, {r, h}, {h, r}, {0, r}));
  c.segments.push_back(Curve_segment::cubic({0, r}, {-h, r}, {-r, h}, {-r, 0}));
  c.segments.push_back(Curve_segment::cubic({-r, 0}, {-r, -h}, {-h, -r}, {0, -r}));
  c.segments.push_back(Curve_segment::cubic({0, -r}, {h, -r}, {r, -h}, {r, 0}));
  return c;
}

Curved_outline_2 hexagon(double r = 100) {
  Curved_outline_2 c;
  std::vector<Plane_point> v;
  for (int k = 0; k < 6; ++k) v.push_back({r * std::cos(k * M_PI / 3), r * std::sin(k * M_PI / 3)});
  for (int k = 0; k < 6; ++k) c.segments.push_back(Curve_segment::line(v[k], v[(k + 1) % 6]));
  return c;
}

/// One of every kind: a line, a quadratic, a rotated elliptical arc, a cubic
/// with an inflection, closed by a line.
Curved_outline_2 mixed_outline() {
  Curved_outline_2 c;
  c.segments.push_back(Curve_segment::line({0, 0}, {10, 0}));
  c.segments.push_back(Curve_segment::quadratic({10, 0}, {16, 4}, {12, 8}));
  // Half of the ellipse about (8, 10) with rx 4.4721 along 26.565 degrees,
  // ry 1.5, from (12, 8) to (4, 12).
  Elliptical_arc a;
  a.center = {8, 10};
  a.rotation = std::atan2(-2.0, 4.0) + M_PI;  // the axis from (12, 8) to (4, 12)
  a.rx = std::hypot(4.0, 2.0);
  a.ry = 1.5;
  a.start_angle = M_PI;
  a.sweep_angle = -M_PI;
  c.segments.push_back(Curve_segment::elliptical_arc({12, 8}, a, {4, 12}));
  c.segments.push_back(Curve_segment::cubic({4, 12}, {0, 14}, {4, 4}, {0, 6}));
  c.segments.push_back(Curve_segment::line({0, 6}, {0, 0}));
  return c;
}

double distance_to_polyline(const Plane_point& p, const std::vector<Plane_point>& polyline) {
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < polyline.size(); ++k)
    best = std::min(best, internal::distance_to_segment(p, polyline[k], polyline[(k + 1) % polyline.size()]));
  return best;
}

std::vector<Plane_point> dense_samples(const Curved_outline_2& c, std::size_t per_segment) {
  std::vector<Plane_point> out;
  for (const Curve_segment& s : c.segments)
    for (std::size_t k = 0; k < per_segment; ++k) out.push_back(s.point_at(static_cast<double>(k) / per_segment));
  return out;
}

template <class K>
bool is_simple(const CGAL::Polygon_2<K>& polygon) {
  return check_outline(polygon).is_valid();
}

}  // namespace

BOOST_AUTO_TEST_SUITE(curve_flattening)

BOOST_AUTO_TEST_CASE(segments_start_and_end_exactly_and_the_arc_lies_on_its_ellipse) {
  const Curved_outline_2 c = mixed_outline();
  for (std::size_t k = 0; k < c.size(); ++k) {
    BOOST_TEST(c.segments[k].point_at(1.0) == c.segments[(k + 1) % c.size()].point_at(0.0));
  }
  const Curve_segment& arc = c.segments[2];
  // The arc's point at angle a satisfies the ellipse equation in its own axes.
  for (double u : {0.1, 0.37, 0.5, 0.93}) {
    const Plane_point p = arc.point_at(u);
    const double cr = std::cos(arc.arc().rotation), sr = std::sin(arc.arc().rotation);
    const double dx = p[0] - 8, dy = p[1] - 10;
    const double x = cr * dx + sr * dy, y = -sr * dx + cr * dy;
    BOOST_TEST(x * x / (arc.arc().rx * arc.arc().rx) + y * y / 2.25 == 1.0, boost::test_tools::tolerance(1e-12));
  }
  // Analytic end points agree with the stored ones.
  BOOST_TEST(std::abs(arc.arc().point_at_angle(M_PI)[0] - 12) < 1e-12);
  BOOST_TEST(std::abs(arc.arc().point_at_angle(0)[1] - 12) < 1e-12);
}

BOOST_AUTO_TEST_CASE(the_polyline_is_within_the_tolerance_of_the_true_curve) {
  const Curved_outline_2 c = mixed_outline();
  const std::vector<Plane_point> truth = dense_samples(c, 20000);
  std::size_t previous_count = 0;
  for (double tolerance : {0.5, 0.05, 0.005, 0.0005}) {
    Flattening_options options;
    options.tolerance = tolerance;
    const Flattened_curve f = flatten_curve(c, options);
    BOOST_TEST(f.tolerance == tolerance);
    // Curve to polyline.
    double worst = 0;
    for (const Plane_point& p : truth) worst = std::max(worst, distance_to_polyline(p, f.points));
    BOOST_TEST(worst <= tolerance, "tolerance " << tolerance << ": curve is " << worst << " from the polyline");
    // Polyline to curve: chord points (midpoints and quarters) near the dense samples.
    double spacing = 0;
    for (std::size_t k = 1; k < truth.size(); ++k)
      spacing = std::max(spacing, std::hypot(truth[k][0] - truth[k - 1][0], truth[k][1] - truth[k - 1][1]));
    double back = 0;
    for (std::size_t k = 0; k < f.points.size(); ++k) {
      const Plane_point& a = f.points[k];
      const Plane_point& b = f.points[(k + 1) % f.points.size()];
      for (double s : {0.25, 0.5, 0.75}) {
        const Plane_point q{a[0] + s * (b[0] - a[0]), a[1] + s * (b[1] - a[1])};
        double nearest = std::numeric_limits<double>::infinity();
        for (const Plane_point& p : truth) nearest = std::min(nearest, std::hypot(p[0] - q[0], p[1] - q[1]));
        back = std::max(back, nearest);
      }
    }
    BOOST_TEST(back <= tolerance + spacing, "tolerance " << tolerance << ": polyline is " << back << " from the curve");
    // Adaptive: a tenth of the tolerance needs more points, but not wildly more
    // (smooth pieces need about sqrt(10) times as many).
    BOOST_TEST(f.points.size() > previous_count);
    if (previous_count > 0) BOOST_TEST(f.points.size() < 6 * previous_count);
    previous_count = f.points.size();
  }
}

BOOST_AUTO_TEST_CASE(every_point_is_on_the_curve_at_its_location) {
  const Curved_outline_2 c = mixed_outline();
  const Flattened_curve f = flatten_curve(c);
  BOOST_TEST(f.points.size() == f.locations.size());
  for (std::size_t k = 0; k < f.points.size(); ++k) {
    const Curve_location& l = f.locations[k];
    BOOST_TEST((f.points[k] == c.segments[l.segment].point_at(l.u)));
    if (k > 0) BOOST_TEST((l.segment > f.locations[k - 1].segment ||
                           (l.segment == f.locations[k - 1].segment && l.u > f.locations[k - 1].u)));
  }
  // The default tolerance is relative to the outline's size.
  BOOST_TEST(f.tolerance == 1e-3 * outline_size(c));
}

BOOST_AUTO_TEST_CASE(a_polygon_flattens_to_its_own_vertices) {
  const Curved_outline_2 h = hexagon();
  const Flattened_curve f = flatten_curve(h);
  BOOST_TEST(f.points.size() == 6u);
  for (std::size_t k = 0; k < 6; ++k) BOOST_TEST((f.points[k] == h.segments[k].start()));
}

BOOST_AUTO_TEST_CASE(bad_tolerances_and_runaway_flattening_are_errors) {
  const Curved_outline_2 c = bezier_circle();
  for (double bad : {-1.0, std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity()}) {
    Flattening_options options;
    options.tolerance = bad;
    BOOST_CHECK_THROW(flatten_curve(c, options), Invalid_argument_error);
  }
  Flattening_options tiny;
  tiny.tolerance = 1e-300;
  tiny.max_points = 100000;
  BOOST_CHECK_THROW(flatten_curve(c, tiny), Invalid_argument_error);
  Curved_outline_2 nan = c;
  nan.segments[1] = Curve_segment::cubic({0, 100}, {std::nan(""), 100}, {-100, 55}, {-100, 0});
  BOOST_CHECK_THROW(flatten_curve(nan), Invalid_argument_error);
}

BOOST_AUTO_TEST_CASE(coordinates_beyond_1e100_are_out_of_range_before_flattening) {
  // A cubic near 1e300 squared its coordinates to infinity, no piece was ever
  // flat, and flattening asked for a larger tolerance (at its default of
  // 2e297). Now the cause is named, by check_outline's rule for polygons.
  const Svg_curve huge = read_svg_path_curve("M0 0 C1e300 0 1e300 1e300 0 1e300 Z");
  BOOST_CHECK_EXCEPTION(flatten_curve(huge.outline), Invalid_outline_error, [](const Invalid_outline_error& e) {
    return e.defect() == Outline_defect::out_of_range &&
           std::string(e.what()) ==
               "segment 0 has a point (1e+300, 0) with a coordinate beyond 1e100 in magnitude, too large to morph "
               "in double; scale the outline";
  });
  BOOST_CHECK_EXCEPTION(Curve_morpher_2<Epick>(huge.outline, bezier_circle()), Invalid_outline_error,
                        [](const Invalid_outline_error& e) {
                          return e.defect() == Outline_defect::out_of_range &&
                                 std::string(e.what()).rfind("source: segment 0 has a point (1e+300, 0)", 0) == 0;
                        });
  // An arc whose ellipse reaches beyond, with end points inside.
  Curved_outline_2 wide = hexagon();
  Elliptical_arc a;
  a.center = {0, -1e101};
  a.rx = a.ry = 1e101;
  a.start_angle = M_PI / 2;
  a.sweep_angle = 0.5;
  wide.segments[0] = Curve_segment::elliptical_arc(wide.segments[0].start(), a, wide.segments[0].end());
  BOOST_CHECK_EXCEPTION(flatten_curve(wide), Invalid_outline_error, [](const Invalid_outline_error& e) {
    return e.defect() == Outline_defect::out_of_range &&
           std::string(e.what()).find("segment 0 is an arc of centre (0, -1e+101) and radii (1e+101, 1e+101)") == 0;
  });
  // At the limit itself the curve flattens.
  const Svg_curve limit = read_svg_path_curve("M0 0 C1e100 0 1e100 1e100 0 1e100 Z");
  BOOST_TEST(flatten_curve(limit.outline).points.size() > 2u);
}

BOOST_AUTO_TEST_CASE(messages_print_numbers_in_their_shortest_form) {
  // std::to_string printed "-0.000000" and hundreds of digits.
  Flattening_options small;
  small.tolerance = -1e-9;
  BOOST_CHECK_EXCEPTION(flatten_curve(bezier_circle(), small), Invalid_argument_error,
                        [](const Invalid_argument_error& e) {
                          return std::string(e.what()) == "the flattening tolerance must be a positive number, got -1e-09";
                        });
  Flattening_options large;
  large.relative_tolerance = -1e300;
  BOOST_CHECK_EXCEPTION(flatten_curve(bezier_circle(), large), Invalid_argument_error,
                        [](const Invalid_argument_error& e) {
                          return std::string(e.what()) ==
                                 "the relative flattening tolerance must be a positive number, got -1e+300";
                        });
  Flattening_options tiny;
  tiny.tolerance = 1e-7;
  tiny.max_points = 1000;
  BOOST_CHECK_EXCEPTION(flatten_curve(bezier_circle(), tiny), Invalid_argument_error,
                        [](const Invalid_argument_error& e) {
                          return std::string(e.what()) ==
                                 "flattening needs more than 1000 points at tolerance 1e-07; use a larger tolerance";
                        });
  BOOST_CHECK_EXCEPTION(Curve_morpher_2<Epick>(bezier_circle(), hexagon()).polygon_at(-1),
                        Invalid_argument_error, [](const Invalid_argument_error& e) {
                          return std::string(e.what()) == "t must lie in [0, 1], got -1";
                        });
  BOOST_TEST(internal::format_number(0.1 + 0.2) == "0.30000000000000004");
  BOOST_TEST(internal::format_number(1.0 / 3, 6) == "0.333333");
  BOOST_TEST(internal::format_number(2e297) == "2e+297");
  BOOST_TEST(internal::format_number(-0.0) == "-0");
  BOOST_TEST(internal::format_number(std::numeric_limits<double>::quiet_NaN()) == "nan");
  BOOST_TEST(internal::format_number(-std::numeric_limits<double>::infinity()) == "-inf");
  BOOST_TEST(internal::format_point(1.0 / 3, 1e-300, 12) == "(0.333333333333, 1e-300)");
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(key_points)

BOOST_AUTO_TEST_CASE(a_polygon_keeps_its_corners_and_drops_straight_vertices) {
  Curved_outline_2 square;
  const std::vector<Plane_point> v{{0, 0}, {5, 0}, {10, 0}, {10, 10}, {0, 10}};
  for (std::size_t k = 0; k < v.size(); ++k) square.segments.push_back(Curve_segment::line(v[k], v[(k + 1) % v.size()]));
  const Flattened_curve f = flatten_curve(square);
  BOOST_TEST(choose_key_points(square, f) == (std::vector<std::size_t>{0, 2, 3, 4}), boost::test_tools::per_element());
}

BOOST_AUTO_TEST_CASE(a_circle_gets_four_evenly_spread_keys) {
  const Curved_outline_2 c = bezier_circle();
  const Flattened_curve f = flatten_curve(c);
  const std::vector<std::size_t> keys = choose_key_points(c, f);
  BOOST_TEST_REQUIRE(keys.size() == 4u);
  std::vector<double> angles;
  for (std::size_t k : keys) angles.push_back(std::atan2(f.points[k][1], f.points[k][0]) * 180 / M_PI);
  for (std::size_t k = 0; k < 4; ++k) {
    double step = angles[(k + 1) % 4] - angles[k];
    if (step < 0) step += 360;
    BOOST_TEST(std::abs(step - 90) < 3.0, "keys at " << angles[k] << " and " << angles[(k + 1) % 4]);
  }
}

BOOST_AUTO_TEST_CASE(an_ellipse_gets_keys_at_the_ends_of_its_major_axis) {
  Curved_outline_2 e;
  Elliptical_arc a;
  a.rx = 30;
  a.ry = 10;
  a.start_angle = 0.3;  // start off the axes
  a.sweep_angle = M_PI;
  Elliptical_arc b = a;
  b.start_angle = 0.3 + M_PI;
  e.segments.push_back(Curve_segment::elliptical_arc(a.point_at_angle(0.3), a, a.point_at_angle(0.3 + M_PI)));
  e.segments.push_back(Curve_segment::elliptical_arc(a.point_at_angle(0.3 + M_PI), b, a.point_at_angle(0.3)));
  const Flattened_curve f = flatten_curve(e);
  const std::vector<std::size_t> keys = choose_key_points(e, f);
  BOOST_TEST(keys.size() >= 4u);
  bool left = false, right = false;
  for (std::size_t k : keys) {
    left = left || (std::abs(f.points[k][0] + 30) < 0.5 && std::abs(f.points[k][1]) < 3);
    right = right || (std::abs(f.points[k][0] - 30) < 0.5 && std::abs(f.points[k][1]) < 3);
  }
  BOOST_TEST(left);
  BOOST_TEST(right);
}

BOOST_AUTO_TEST_CASE(no_stretch_between_keys_turns_more_than_the_limit) {
  const Curved_outline_2 c = mixed_outline();
  const Flattened_curve f = flatten_curve(c);
  for (double limit : {90.0, 45.0}) {
    Key_point_options options;
    options.max_turning = limit;
    const std::vector<std::size_t> keys = choose_key_points(c, f, options);
    internal::Key_point_splitter splitter(f.points, {keys.begin(), keys.end()});
    for (const auto& s : splitter.stretches())
      BOOST_TEST((s.turning <= limit * M_PI / 180 || s.count == 0));
  }
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(curve_morph)

BOOST_AUTO_TEST_CASE_TEMPLATE(circle_to_hexagon_through_three_key_pairs, K, Kernels) {
  // The paper's figure 10: three key pairs given by hand.
  const Curved_outline_2 circle = bezier_circle(), hex = hexagon();
  std::vector<Key_point_pair> keys;
  for (int k = 0; k < 3; ++k) {
    const double a = (30 + 120 * k) * M_PI / 180;
    keys.push_back({Key_point::near({200 * std::cos(a), 200 * std::sin(a)}),
                    Key_point::at_joint(static_cast<std::size_t>(2 * k))});
  }
  for (Point_pairing pairing : {Point_pairing::ordered, Point_pairing::nearest}) {
    Curve_morph_options options;
    options.pairing = pairing;
    const Curve_morpher_2<K> morph(circle, hex, keys, options);
    BOOST_TEST_REQUIRE(morph.source_keys().size() == 3u);
    // Key points are on the circle, where asked.
    for (int k = 0; k < 3; ++k) {
      const Plane_point& p = morph.source_points()[morph.source_keys()[k]];
      BOOST_TEST(std::abs(std::atan2(p[1], p[0]) * 180 / M_PI - (30 + 120 * k - (k == 2 ? 360 : 0))) < 0.05);
    }
    // Key points land exactly on their partners at t = 1.
    const std::vector<Plane_point> end = morph.vertices_at(1.0);
    for (int k = 0; k < 3; ++k) {
      const std::size_t s = morph.source_keys()[k], t = morph.target_keys()[k];
      bool found = false;
      for (std::size_t i = 0; i < morph.point_pairs().size(); ++i)
        if (morph.point_pairs()[i].first == s && morph.point_pairs()[i].second == t) {
          found = true;
          BOOST_TEST((end[i] == hex.segments[static_cast<std::size_t>(2 * k)].start()));
        }
      BOOST_TEST(found, "key pair " << k << " is not among the point pairs");
    }
    // Every frame is a simple polygon; t = 1 lies on the hexagon; t = 0 is the flattened circle.
    const auto frames = morph.frames(11);
    for (std::size_t f = 0; f < frames.size(); ++f) BOOST_TEST(is_simple(frames[f]), "frame " << f);
    std::vector<Plane_point> hex_points;
    for (const auto& s : hex.segments) hex_points.push_back(s.start());
    for (const auto& p : frames.back())
      BOOST_TEST(distance_to_polyline({CGAL::to_double(p.x()), CGAL::to_double(p.y())}, hex_points) <= 1e-9);
    for (const auto& p : frames.front())
      BOOST_TEST(std::abs(std::hypot(CGAL::to_double(p.x()), CGAL::to_double(p.y())) - 100) < 0.03);
    if (pairing == Point_pairing::ordered) {
      // Every hexagon corner is in the last frame, every circle point in the first.
      BOOST_TEST(frames.back().size() == 6u);
      BOOST_TEST(frames.front().size() == morph.source_points().size());
    }
    // In between: a smooth shape between the two, its radius between theirs.
    for (const auto& p : frames[5]) {
      const double r = std::hypot(CGAL::to_double(p.x()), CGAL::to_double(p.y()));
      BOOST_TEST((r > 80 && r < 101), "radius " << r);
    }
  }
}

BOOST_AUTO_TEST_CASE_TEMPLATE(a_scaled_copy_morphs_by_the_interpolated_scaling, K, Kernels) {
  // Scale 2 and an integer shift are exact in double, so the copy flattens
  // the same way and every point pairs with its image: the in-betweens are
  // T_t of the source, to rounding.
  const Curved_outline_2 c = mixed_outline();
  Curved_outline_2 image;
  const auto map = [](const Plane_point& p) { return Plane_point{2 * p[0] + 64, 2 * p[1] - 32}; };
  for (const Curve_segment& s : c.segments) {
    if (s.kind() == Segment_kind::line) image.segments.push_back(Curve_segment::line(map(s.start()), map(s.end())));
    if (s.kind() == Segment_kind::quadratic)
      image.segments.push_back(Curve_segment::quadratic(map(s.start()), map(s.control_point(1)), map(s.end())));
    if (s.kind() == Segment_kind::cubic)
      image.segments.push_back(Curve_segment::cubic(map(s.start()), map(s.control_point(1)),
                                                    map(s.control_point(2)), map(s.end())));
    if (s.kind() == Segment_kind::arc) {
      Elliptical_arc a = s.arc();
      a.center = map(a.center);
      a.rx *= 2;
      a.ry *= 2;
      image.segments.push_back(Curve_segment::elliptical_arc(map(s.start()), a, map(s.end())));
    }
  }
  const Curve_morpher_2<K> morph(c, image);
  BOOST_TEST_REQUIRE(morph.source_points().size() == morph.target_points().size());
  BOOST_TEST(morph.source_keys() == morph.target_keys(), boost::test_tools::per_element());
  for (const auto& p : morph.point_pairs()) BOOST_TEST(p.first == p.second);
  for (double t : {0.25, 0.5, 0.8}) {
    const std::vector<Plane_point> points = morph.vertices_at(t);
    const double s = 1 + t;  // T_t about the source centroid: scale (1 - t) + 2 t, centroid on a line
    const Plane_point c0 = morph.pivot();
    const Plane_point c1 = map(c0);
    for (std::size_t k = 0; k < points.size(); ++k) {
      const Plane_point& x = morph.source_points()[morph.point_pairs()[k].first];
      const Plane_point expected{(1 - t) * c0[0] + t * c1[0] + s * (x[0] - c0[0]),
                                 (1 - t) * c0[1] + t * c1[1] + s * (x[1] - c0[1])};
      BOOST_TEST(std::hypot(points[k][0] - expected[0], points[k][1] - expected[1]) < 1e-9);
    }
  }
}

BOOST_AUTO_TEST_CASE_TEMPLATE(an_affine_copy_morphs_by_the_interpolated_affine_map, K, Kernels) {
  // A general affine image flattens differently, so points pair with
  // neighbours of their images: the in-betweens are T_t of the source within
  // the flattening tolerances. Keys at the joints, images of each other.
  const Curved_outline_2 c = bezier_circle();
  const auto map = [](const Plane_point& p) {
    return Plane_point{3.0 * p[0] + 0.5 * p[1] + 500, 0.2 * p[0] + 0.4 * p[1] - 200};
  };
  Curved_outline_2 image;
  for (const Curve_segment& s : c.segments)
    image.segments.push_back(Curve_segment::cubic(map(s.start()), map(s.control_point(1)),
                                                  map(s.control_point(2)), map(s.end())));
  std::vector<Key_point_pair> keys;
  for (std::size_t k = 0; k < 4; ++k) keys.push_back({Key_point::at_joint(k), Key_point::at_joint(k)});
  for (double relative : {1e-3, 1e-5}) {
    Curve_morph_options options;
    options.flattening.relative_tolerance = relative;
    const Curve_morpher_2<K> morph(c, image, keys, options);
    // The copy is flattened on its own (other points): pairing is not one to one.
    BOOST_TEST(morph.target_points().size() != morph.source_points().size());
    double worst = 0;
    const std::vector<Plane_point> points = morph.vertices_at(0.5);
    const Affine_map_2 t_half = interpolate_transformation(Affine_map_2::from(morph.key_morph().transformation()), 0.5,
                                                           morph.pivot());
    std::vector<Plane_point> carried;
    for (const Plane_point& x : morph.source_points()) carried.push_back(t_half(x[0], x[1]));
    for (const Plane_point& p : points) worst = std::max(worst, distance_to_polyline(p, carried));
    // Within a few flattening tolerances of T_t applied to the source.
    const double bound = 4 * std::max(morph.source_tolerance(), morph.target_tolerance());
    BOOST_TEST(worst <= bound, "relative tolerance " << relative << ": " << worst << " > " << bound);
  }
}

BOOST_AUTO_TEST_CASE_TEMPLATE(automatic_keys_morph_a_circle_into_a_hexagon, K, Kernels) {
  const Curve_morpher_2<K> morph(bezier_circle(), hexagon());
  BOOST_TEST(morph.source_keys().size() == 4u);
  BOOST_TEST(morph.target_keys().size() == 6u);
  const auto frames = morph.frames(11);
  for (std::size_t f = 0; f < frames.size(); ++f) BOOST_TEST(is_simple(frames[f]), "frame " << f);
  BOOST_TEST(frames.back().size() == 6u);
}

BOOST_AUTO_TEST_CASE_TEMPLATE(glyphs_with_curves_morph_through_automatic_keys, K, Kernels) {
  // DejaVu Sans C into G with their quadratic curves (a reference case: the
  // demo's c-to-g).
  const Svg_curve c = read_svg_path_curve_file(data_path("glyph_sans_C.svgpath"));
  const Svg_curve g = read_svg_path_curve_file(data_path("glyph_sans_G.svgpath"));
  BOOST_TEST_REQUIRE(!c.outline.is_polygonal());
  const Curve_morpher_2<K> morph(c.outline, g.outline);
  BOOST_TEST(morph.source_keys().size() >= 4u);
  BOOST_TEST(morph.target_keys().size() >= 4u);
  const auto frames = morph.frames(11);
  for (std::size_t f = 0; f < frames.size(); ++f) BOOST_TEST(is_simple(frames[f]), "frame " << f);
  // The end frames are the whole flattened outlines.
  BOOST_TEST(frames.front().size() == morph.source_points().size());
  BOOST_TEST(frames.back().size() == morph.target_points().size());
  // Every corner of G is a key point.
  for (std::size_t k = 0; k < g.outline.size(); ++k) {
    if (internal::joint_angle(g.outline, k) < 60 * M_PI / 180) continue;
    const Plane_point corner = g.outline.segments[k].start();
    bool is_key = false;
    for (std::size_t key : morph.target_keys()) is_key = is_key || morph.target_points()[key] == corner;
    BOOST_TEST(is_key, "corner " << corner[0] << "," << corner[1]);
  }
}

BOOST_AUTO_TEST_CASE_TEMPLATE(a_polygon_is_a_curve_of_lines, K, Kernels) {
  const auto e = load<K>("glyph_sans_E"), f = load<K>("glyph_sans_F");
  const Curve_morpher_2<K> morph(curved_outline_from_polygon(e), curved_outline_from_polygon(f));
  // No points besides the vertices, all of them corners (the E and F have
  // only right angles): the key polygons are the polygons.
  BOOST_TEST(morph.source_points().size() == e.size());
  BOOST_TEST(morph.source_keys().size() == e.size());
  BOOST_TEST(morph.target_keys().size() == f.size());
  const auto first = morph.polygon_at(0.0), last = morph.polygon_at(1.0);
  BOOST_TEST(first.size() == e.size());
  BOOST_TEST(last.size() == f.size());
  for (const auto& p : last) BOOST_TEST((std::find(f.vertices_begin(), f.vertices_end(), p) != f.vertices_end()));
  for (const auto& frame : morph.frames(11)) BOOST_TEST(is_simple(frame));
}

// Found by fuzzing (test/fuzz/regressions/pipeline/curve_morph_repeated_vertex_orientation):
// a clockwise outline whose lowest leftmost vertex is repeated. The
// orientation came from Polygon_2::orientation(), which fails CGAL's
// precondition there (assertions on) or answers COLLINEAR (assertions off), so
// the outline was not turned counter-clockwise.
BOOST_AUTO_TEST_CASE_TEMPLATE(a_repeated_vertex_does_not_hide_a_clockwise_outline, K, Kernels) {
  const auto signed_area = [](const std::vector<Plane_point>& p) {
    double twice = 0;
    for (std::size_t k = 0; k < p.size(); ++k) {
      const Plane_point &a = p[k], &b = p[(k + 1) % p.size()];
      twice += a[0] * b[1] - a[1] * b[0];
    }
    return twice / 2;
  };
  const Ring fuzzed{{0, 0}, {200, -2816}, {-2571, -2571}, {-2571, -2571}};
  const Ring square{{0, 0}, {0, 0}, {0, 10}, {10, 10}, {10, 0}};  // clockwise, vertex 0 twice
  const Ring triangle{{0, -14336}, {0, -2571}, {-2571, -2571}};
  for (const Ring& ring : {fuzzed, square}) {
    const auto source = to_polygon<K>(ring), target = to_polygon<K>(triangle);
    BOOST_REQUIRE(check_outline(source).is_valid());
    const Curve_morpher_2<K> morph(curved_outline_from_polygon(source), curved_outline_from_polygon(target));
    BOOST_TEST(signed_area(morph.source_points()) > 0);
    BOOST_TEST(signed_area(morph.target_points()) > 0);
    BOOST_TEST(morph.polygon_at(0.0).size() == ring.size() - 1);
    for (const auto& p : morph.polygon_at(0.5))
      BOOST_TEST((std::isfinite(CGAL::to_double(p.x())) && std::isfinite(CGAL::to_double(p.y()))));
  }
}

// Found by fuzzing (test/fuzz/regressions/svg_path/huge_coordinate_nan_similarity):
// a path whose key polygon reaches 7.4e154 made NaN similarities, and the
// solver failed with std::length_error. The outline is out of the range the
// morph computes in (outline_validation/outlines_beyond_the_range_of_the_arithmetic_are_rejected).
BOOST_AUTO_TEST_CASE(a_curve_beyond_the_range_of_the_arithmetic_is_rejected) {
  const std::string fuzzed =
      "m 209 1 L 9 41h 1 71  h744333333337333 L 9 41333333333300000000014926626734644483452  "
      "h74433333333333333333333333333333333333333333777777777777777777777777777777777777777777777777"
      "777777777777777777777777773333333333333333333333333333331333342 44 h-944z";
  const Svg_curve curve = read_svg_path_curve(fuzzed);
  BOOST_CHECK_EXCEPTION(Curve_morpher_2<Epick>(curve.outline, bezier_circle()), Invalid_outline_error,
                        [](const Invalid_outline_error& e) {
                          return e.defect() == Outline_defect::out_of_range &&
                                 std::string(e.what()).find("beyond 1e100") != std::string::npos;
                        });
}

// Found by fuzzing (test/fuzz/regressions/svg_path/thin_control_frame_out_of_range_pairing):
// a glyph with one point moved to y = 1e86, morphed into a circle. Its key
// frame rounded to parallel sides: NaN local coordinates, and ordered_pairing
// walked back off its table (the first row and column kept the diagonal step
// when every comparison with NaN was false). Now the frame is refused
// (control_triple/a_frame_whose_sides_round_to_parallel_is_no_frame) and the
// in-betweens are finite.
BOOST_AUTO_TEST_CASE(a_thin_key_frame_is_not_used_and_the_in_betweens_stay_finite) {
  const std::string fuzzed =
      "M1319 1378Q1215 1449 1096.5 1484.5Q978 1520 844 "
      "100000000000000000000000000000000000000000000000000000000000000000000000000000000000520"
      "L844 152005Q5 1520 310 1312.5Q115 1105 115 7L328 745Q328 1041 464 1197.5Q600 1354 856 1354L856 1354"
      "Q986 1354 1101.5 1307Q1217 1260 1319 1165L1319 1378L1319 1378Z";
  const Curved_outline_2 circle =
      read_svg_path_curve("M 100 0 A 100 100 0 0 1 -100 0 A 100 100 0 0 1 100 0 Z").outline;
  Curve_morph_options options;
  options.flattening.max_points = 20000;
  const Curve_morpher_2<Epick> morph(read_svg_path_curve(fuzzed).outline, circle, options);
  for (const double t : {0.0, 0.25, 0.5, 0.75, 1.0})
    for (const auto& p : morph.polygon_at(t)) BOOST_TEST((std::isfinite(p.x()) && std::isfinite(p.y())), t);
}

// Whatever the costs (infinite or NaN local coordinates), the ordered pairing
// is a monotone path over both sequences, inside them.
BOOST_AUTO_TEST_CASE(ordered_pairing_stays_inside_its_table_whatever_the_costs) {
  const double inf = std::numeric_limits<double>::infinity(), nan = std::nan("");
  const std::vector<internal::Local_point> a = {{0, 0}, {inf, 0}, {nan, 1}, {1, 1}};
  const std::vector<internal::Local_point> b = {{0, 0}, {nan, nan}, {-inf, 2}, {1, inf}, {1, 1}};
  for (const std::size_t max_cells : {std::size_t(1) << 25, std::size_t(1)}) {  // dynamic program, greedy
    const internal::Index_pairs pairs = internal::ordered_pairing(a, b, max_cells);
    BOOST_REQUIRE(!pairs.empty());
    BOOST_TEST((pairs.front() == std::pair<std::size_t, std::size_t>{0, 0}));
    for (std::size_t k = 1; k < pairs.size(); ++k) {
      const auto [i0, j0] = pairs[k - 1];
      const auto [i1, j1] = pairs[k];
      BOOST_TEST((i1 - i0 <= 1 && j1 - j0 <= 1 && i1 + j1 > i0 + j0 && i1 < a.size() && j1 < b.size()));
    }
    // The last pair (3, 4) is left out: it starts the next stretch.
    const auto [i, j] = pairs.back();
    BOOST_TEST((i + 1 >= a.size() - 1 && j + 1 >= b.size() - 1 && (i < a.size() - 1 || j < b.size() - 1)));
  }
}

BOOST_AUTO_TEST_CASE(an_invalid_outline_is_reported_with_its_role) {
  // The caller names the file by the role that starts the message: a source
  // defect must not be reported against the target, nor the other way.
  Curved_outline_2 bow_tie;
  bow_tie.segments.push_back(Curve_segment::quadratic({0, 0}, {50, 50}, {100, 100}));
  bow_tie.segments.push_back(Curve_segment::line({100, 100}, {100, 0}));
  bow_tie.segments.push_back(Curve_segment::line({100, 0}, {0, 100}));
  bow_tie.segments.push_back(Curve_segment::line({0, 100}, {0, 0}));
  const auto message = [](const Curved_outline_2& source, const Curved_outline_2& target) -> std::string {
    try {
      Curve_morpher_2<Epick> morph(source, target);
    } catch (const Invalid_outline_error& e) {
      return e.what();
    }
    return "";
  };
  const std::string as_source = message(bow_tie, hexagon()), as_target = message(hexagon(), bow_tie);
  BOOST_TEST(as_source.rfind("source: the outline, flattened within ", 0) == 0u, as_source);
  BOOST_TEST(as_source.find("not simple") != std::string::npos, as_source);
  BOOST_TEST(as_target.rfind("target: the outline, flattened within ", 0) == 0u, as_target);
  BOOST_TEST(message(Curved_outline_2{}, hexagon()) == "source: the outline is empty");
}

BOOST_AUTO_TEST_CASE(bad_key_pairs_are_rejected_with_a_reason) {
  using K = Epick;
  const Curved_outline_2 circle = bezier_circle(), hex = hexagon();
  const auto keys = [](std::vector<std::array<std::size_t, 2>> joints) {
    std::vector<Key_point_pair> out;
    for (const auto& j : joints) out.push_back({Key_point::at_joint(j[0]), Key_point::at_joint(j[1])});
    return out;
  };
  const auto reason = [&](const std::vector<Key_point_pair>& k) -> std::string {
    try {
      Curve_morpher_2<K> morph(circle, hex, k);
    } catch (const Invalid_argument_error& e) {
      return e.what();
    }
    return "";
  };
  BOOST_TEST(reason(keys({{0, 0}, {1, 2}})).find("at least 3") != std::string::npos);
  BOOST_TEST(reason(keys({{0, 0}, {1, 4}, {2, 2}})).find("same order") != std::string::npos);
  BOOST_TEST(reason(keys({{0, 0}, {1, 2}, {1, 4}})).find("same source point") != std::string::npos);
  BOOST_TEST(reason(keys({{0, 0}, {1, 2}, {9, 4}})).find("no joint 9") != std::string::npos);
  // The cyclic order may start anywhere.
  BOOST_TEST(reason(keys({{0, 4}, {1, 0}, {2, 2}})) == "");
  std::vector<Key_point_pair> nan = keys({{0, 0}, {1, 2}, {2, 4}});
  nan[1].source = Key_point::near({std::nan(""), 0});
  BOOST_TEST(reason(nan).find("finite") != std::string::npos);
}

BOOST_AUTO_TEST_SUITE_END()
