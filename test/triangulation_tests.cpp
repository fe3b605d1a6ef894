// Compatible triangulations of two corresponding rings
// (fuzzymorph/triangulation/compatible_triangulation.h): the exact checker,
// hard pairs, real outlines resampled to one count, bad input, the Steiner
// limit, and the overlay fallback on its own.
#include "test_support.h"

#include <fuzzymorph/exceptions.h>
#include <fuzzymorph/triangulation/compatible_triangulation.h>

#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Polygon_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include <boost/test/unit_test.hpp>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <limits>
#include <random>
#include <set>
#include <string>
#include <vector>

using namespace fuzzymorph;
using namespace fuzzymorph::test;

namespace {

using Point = std::array<double, 2>;
using Triangle = std::array<std::size_t, 3>;

// A spiral strip of n points: the outer arm out to `turns` turns, the inner
// arm back (the radius grows by 1 per turn, the strip is 0.45 wide).
Ring spiral_ring(std::size_t n, double turns) {
  const std::size_t out = n / 2, back = n - out;
  const double end = 2 * M_PI * turns;
  Ring ring;
  for (std::size_t i = 0; i < out; ++i) {
    const double a = end * static_cast<double>(i) / static_cast<double>(out - 1);
    const double r = 1 + a / (2 * M_PI) + 0.45;
    ring.push_back({r * std::cos(a), r * std::sin(a)});
  }
  for (std::size_t i = 0; i < back; ++i) {
    const double a = end * (1 - static_cast<double>(i) / static_cast<double>(back - 1));
    const double r = 1 + a / (2 * M_PI);
    ring.push_back({r * std::cos(a), r * std::sin(a)});
  }
  return ring;
}

// A comb: a bar and `teeth` parallelogram teeth 4 high whose tops are shifted
// by `lean` (to the right when positive).
Ring comb_ring(std::size_t teeth, double lean) {
  Ring ring{{0, 0}, {static_cast<double>(teeth), 0}};
  for (std::size_t i = teeth; i-- > 0;) {
    const double x = static_cast<double>(i) + 0.25;
    ring.push_back({x + 0.5, 1});
    ring.push_back({x + 0.5 + lean, 5});
    ring.push_back({x + lean, 5});
    ring.push_back({x, 1});
  }
  return ring;
}

// x -> -x with the ring order reversed to stay counter-clockwise: point k is
// the mirror image of point (n - k) % n.
Ring mirrored(const Ring& ring) {
  Ring out;
  const std::size_t n = ring.size();
  for (std::size_t k = 0; k < n; ++k) out.push_back({-ring[(n - k) % n][0], ring[(n - k) % n][1]});
  return out;
}

Ring star_ring(std::size_t tips, double inner) {
  Ring ring;
  for (std::size_t k = 0; k < 2 * tips; ++k) {
    const double a = M_PI * static_cast<double>(k) / static_cast<double>(tips);
    const double r = k % 2 ? inner : 1.0;
    ring.push_back({r * std::cos(a), r * std::sin(a)});
  }
  return ring;
}

// `count` points at equal arc length along the closed ring, from its lowest
// (then leftmost) vertex.
Ring resample(const Ring& ring, std::size_t count) {
  const std::size_t n = ring.size();
  std::size_t start = 0;
  for (std::size_t k = 1; k < n; ++k)
    if (ring[k][1] < ring[start][1] || (ring[k][1] == ring[start][1] && ring[k][0] < ring[start][0])) start = k;
  std::vector<double> length(n + 1, 0);
  for (std::size_t k = 0; k < n; ++k) {
    const Point& a = ring[(start + k) % n];
    const Point& b = ring[(start + k + 1) % n];
    length[k + 1] = length[k] + std::hypot(b[0] - a[0], b[1] - a[1]);
  }
  Ring out;
  std::size_t edge = 0;
  for (std::size_t i = 0; i < count; ++i) {
    const double s = length[n] * static_cast<double>(i) / static_cast<double>(count);
    while (length[edge + 1] < s) ++edge;
    const Point& a = ring[(start + edge) % n];
    const Point& b = ring[(start + edge + 1) % n];
    const double f = (s - length[edge]) / (length[edge + 1] - length[edge]);
    out.push_back({a[0] + f * (b[0] - a[0]), a[1] + f * (b[1] - a[1])});
  }
  return out;
}

bool left_turn(const Point& a, const Point& b, const Point& c) {
  return CGAL::orientation(Epick::Point_2(a[0], a[1]), Epick::Point_2(b[0], b[1]), Epick::Point_2(c[0], c[1])) ==
         CGAL::LEFT_TURN;
}

// The test's own check, apart from is_compatible_triangulation: the ring
// points kept in place and order, every triangle counter-clockwise in both,
// Steiner points used, and the triangle count of a disk (n - 2 + 2 s for s
// interior points); the areas of the triangles add up to the ring's (no
// overlap, no gap, up to rounding).
void check_independently(const Compatible_triangulation& t, const Ring& source, const Ring& target) {
  BOOST_TEST_REQUIRE(t.boundary_points == source.size());
  BOOST_TEST_REQUIRE(t.source.size() == t.target.size());
  for (std::size_t k = 0; k < source.size(); ++k) {
    BOOST_TEST_REQUIRE((t.source[k] == source[k]));
    BOOST_TEST_REQUIRE((t.target[k] == target[k]));
  }
  BOOST_TEST(t.triangles.size() == source.size() - 2 + 2 * t.steiner_points());
  std::size_t bad = 0;
  std::vector<char> used(t.source.size(), 0);
  for (const auto& tri : t.triangles) {
    for (const std::size_t v : tri) {
      BOOST_TEST_REQUIRE(v < t.source.size());
      used[v] = 1;
    }
    if (!left_turn(t.source[tri[0]], t.source[tri[1]], t.source[tri[2]]) ||
        !left_turn(t.target[tri[0]], t.target[tri[1]], t.target[tri[2]]))
      ++bad;
  }
  BOOST_TEST(bad == 0u);
  BOOST_TEST((std::count(used.begin(), used.end(), 0) == 0));
  for (const auto* side : {&t.source, &t.target}) {
    const Ring& ring = side == &t.source ? source : target;
    double ring_area = 0, sum = 0;
    for (std::size_t k = 0; k < ring.size(); ++k) {
      const Point& a = ring[k];
      const Point& b = ring[(k + 1) % ring.size()];
      ring_area += (a[0] * b[1] - b[0] * a[1]) / 2;
    }
    for (const auto& tri : t.triangles) {
      const Point &a = (*side)[tri[0]], &b = (*side)[tri[1]], &c = (*side)[tri[2]];
      sum += ((b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0])) / 2;
    }
    BOOST_TEST(sum == ring_area, boost::test_tools::tolerance(1e-9));
  }
}

struct Run {
  Compatible_triangulation result;
  internal::Compatible_triangulation_log log;
  double milliseconds = 0;
};

Run run(const std::string& name, const Ring& source, const Ring& target, Compatible_triangulation_options options = {}) {
  Run r;
  const auto start = std::chrono::steady_clock::now();
  r.result = internal::compatible_triangulation(source, target, options, &r.log);
  r.milliseconds = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  const Triangulation_quality q = triangulation_quality(r.result);
  const auto& l = r.log;
  BOOST_TEST_MESSAGE(name << ": n " << source.size() << ", Steiner " << r.result.steiner_points() << ", triangles "
                          << r.result.triangles.size() << ", smallest angle " << q.smallest_angle_degrees
                          << ", mean smallest " << q.mean_smallest_angle_degrees << ", " << r.milliseconds
                          << " ms; CDT pieces " << l.cdt_pieces << " (" << l.cdt_triangles << " triangles), "
                          << l.split_pieces << " pieces from " << l.common_diagonal_splits << " common-diagonal cuts, "
                          << l.ear_triangles << " ear triangles, " << l.diagonal_splits << " diagonal splits, "
                          << l.path_splits << " path splits (" << l.path_steiner << " Steiner), " << l.star_pieces
                          << " star fans, " << l.overlay_pieces << " overlays (" << l.overlay_steiner
                          << " Steiner, largest piece " << l.overlay_largest << "), flips " << l.flips << ", moves "
                          << l.smoothing_moves);
  BOOST_TEST(is_compatible_triangulation(r.result));
  check_independently(r.result, source, target);
  return r;
}

// The CDT of a ring computed here: CGAL's, faces kept when their centroid is
// inside the ring.
std::set<Triangle> reference_cdt(const Ring& ring) {
  using Vb = CGAL::Triangulation_vertex_base_with_info_2<std::size_t, Epick>;
  using Fb = CGAL::Constrained_triangulation_face_base_2<Epick>;
  using Cdt = CGAL::Constrained_Delaunay_triangulation_2<Epick, CGAL::Triangulation_data_structure_2<Vb, Fb>>;
  Cdt cdt;
  std::vector<Cdt::Vertex_handle> v;
  for (std::size_t k = 0; k < ring.size(); ++k) {
    v.push_back(cdt.insert(Epick::Point_2(ring[k][0], ring[k][1])));
    v.back()->info() = k;
  }
  for (std::size_t k = 0; k < ring.size(); ++k) cdt.insert_constraint(v[k], v[(k + 1) % ring.size()]);
  const CGAL::Polygon_2<Epick> polygon = to_polygon<Epick>(ring);
  std::set<Triangle> out;
  for (const auto f : cdt.finite_face_handles()) {
    const Epick::Point_2 c = CGAL::centroid(f->vertex(0)->point(), f->vertex(1)->point(), f->vertex(2)->point());
    if (polygon.bounded_side(c) != CGAL::ON_BOUNDED_SIDE) continue;
    Triangle t{f->vertex(0)->info(), f->vertex(1)->info(), f->vertex(2)->info()};
    std::rotate(t.begin(), std::min_element(t.begin(), t.end()), t.end());
    out.insert(t);
  }
  return out;
}

std::set<Triangle> normalized(const std::vector<Triangle>& triangles) {
  std::set<Triangle> out;
  for (Triangle t : triangles) {
    std::rotate(t.begin(), std::min_element(t.begin(), t.end()), t.end());
    out.insert(t);
  }
  return out;
}

template <class F>
void expect_invalid_argument(F f, const std::string& fragment) {
  try {
    f();
    BOOST_ERROR("no Invalid_argument_error; expected one mentioning '" << fragment << "'");
  } catch (const Invalid_argument_error& e) {
    BOOST_TEST_INFO("message: " << e.what());
    BOOST_TEST(std::string(e.what()).find(fragment) != std::string::npos);
  }
}

}  // namespace

BOOST_AUTO_TEST_SUITE(compatible_triangulation)

BOOST_AUTO_TEST_CASE(the_check_accepts_results_and_rejects_corrupted_ones) {
  std::mt19937 random(11);
  const Ring a = random_star_polygon(40, random), b = random_star_polygon(40, random);
  const Compatible_triangulation good = run("random stars 40", a, b).result;
  BOOST_TEST_REQUIRE(is_compatible_triangulation(good));
  BOOST_TEST_REQUIRE(good.triangles.size() > 3u);
  for (std::size_t which = 0; which < good.triangles.size(); which += 7) {
    Compatible_triangulation flipped = good;
    std::swap(flipped.triangles[which][1], flipped.triangles[which][2]);
    BOOST_TEST(!is_compatible_triangulation(flipped));
    Compatible_triangulation missing = good;
    missing.triangles.erase(missing.triangles.begin() + static_cast<std::ptrdiff_t>(which));
    BOOST_TEST(!is_compatible_triangulation(missing));
    Compatible_triangulation duplicated = good;
    duplicated.triangles.push_back(good.triangles[which]);
    BOOST_TEST(!is_compatible_triangulation(duplicated));
    Compatible_triangulation rotated_copy = good;  // the same triangle, its vertices rotated
    const auto& t = good.triangles[which];
    rotated_copy.triangles.push_back({t[1], t[2], t[0]});
    BOOST_TEST(!is_compatible_triangulation(rotated_copy));
  }
  Compatible_triangulation out_of_range = good;
  out_of_range.triangles[0][0] = good.source.size();
  BOOST_TEST(!is_compatible_triangulation(out_of_range));
  Compatible_triangulation sizes = good;
  sizes.target.push_back({0, 0});
  BOOST_TEST(!is_compatible_triangulation(sizes));
  // A point moved so that its triangles overlap their neighbours in the target.
  Compatible_triangulation moved = good;
  moved.target[0] = {-moved.target[0][0] * 3, -moved.target[0][1] * 3};
  BOOST_TEST(!is_compatible_triangulation(moved));
  // A Steiner point no triangle uses (the Euler characteristic of a disk).
  Compatible_triangulation isolated = good;
  isolated.source.push_back({0, 0}), isolated.target.push_back({0, 0});
  BOOST_TEST(!is_compatible_triangulation(isolated));
  // The ring's outside of an edge: a fan over the reversed ring of a triangle.
  Compatible_triangulation reversed_ring;
  reversed_ring.source = reversed_ring.target = {{0, 0}, {0, 1}, {1, 0}};
  reversed_ring.boundary_points = 3;
  reversed_ring.triangles = {{0, 2, 1}};
  BOOST_TEST(!is_compatible_triangulation(reversed_ring));
  reversed_ring.source = reversed_ring.target = {{0, 0}, {1, 0}, {0, 1}};
  reversed_ring.triangles = {{0, 1, 2}};
  BOOST_TEST(is_compatible_triangulation(reversed_ring));
}

BOOST_AUTO_TEST_CASE(identical_rings_give_the_cdt_with_no_steiner_point) {
  std::mt19937 random(5);
  for (const std::size_t n : {3u, 4u, 12u, 97u, 500u}) {
    const Ring ring = n == 4 ? Ring{{0, 0}, {2, 0}, {2, 1}, {0, 1.5}} : random_star_polygon(n, random);
    for (const bool improve : {false, true}) {
      Compatible_triangulation_options options;
      options.improve = improve;
      const Run r = run("identical " + std::to_string(n), ring, ring, options);
      BOOST_TEST(r.result.steiner_points() == 0u);
      BOOST_TEST(r.log.flips == 0u);
      BOOST_TEST((normalized(r.result.triangles) == reference_cdt(ring)));
    }
  }
}

BOOST_AUTO_TEST_CASE(any_triangulation_fits_a_convex_ring) {
  // A spiral and a star against convex rings of the same count: the fast path.
  const Run spiral = run("spiral vs convex", spiral_ring(200, 2), regular_polygon(200));
  BOOST_TEST(spiral.result.steiner_points() == 0u);
  BOOST_TEST(spiral.log.cdt_pieces == 1u);
  const Run star = run("star vs convex", star_ring(30, 0.3), regular_polygon(60));
  BOOST_TEST(star.result.steiner_points() == 0u);
  const Run back = run("convex vs spiral", regular_polygon(200), spiral_ring(200, 2));
  BOOST_TEST(back.result.steiner_points() == 0u);
}

BOOST_AUTO_TEST_CASE(spirals_wound_differently) {
  run("spiral 2 turns vs 1 turn", spiral_ring(200, 2), spiral_ring(200, 1));
  run("spiral 3 turns vs 0.5 turn", spiral_ring(300, 3), spiral_ring(300, 0.5));
  run("spiral vs its mirror image", spiral_ring(200, 2), mirrored(spiral_ring(200, 2)));
  run("spiral 3 turns vs its mirror image", spiral_ring(600, 3), mirrored(spiral_ring(600, 3)));
}

BOOST_AUTO_TEST_CASE(combs_leaning_the_other_way) {
  // The CDT of one comb cuts each tooth by the diagonal the other comb's
  // tooth turns over.
  const Run small = run("comb 20 leaning", comb_ring(20, 1.5), comb_ring(20, -1.5));
  const Run large = run("comb 200 leaning", comb_ring(200, 3), comb_ring(200, -3));
  const Run upright = run("comb upright vs leaning", comb_ring(50, 0), comb_ring(50, 2.5));
  BOOST_TEST(small.result.steiner_points() == 0u);
  BOOST_TEST(large.result.steiner_points() == 0u);
  BOOST_TEST(upright.result.steiner_points() == 0u);
}

BOOST_AUTO_TEST_CASE(polygons_and_their_mirror_images) {
  std::mt19937 random(3);
  for (const std::size_t n : {8u, 30u, 150u}) {
    const Ring ring = random_star_polygon(n, random);
    run("random star " + std::to_string(n) + " vs mirror", ring, mirrored(ring));
  }
  const Ring cow = load_ring("icon_cow");
  run("cow vs mirror", cow, mirrored(cow));
  const Ring e = load_ring("glyph_sans_E");
  run("E vs mirror", e, mirrored(e));
}

BOOST_AUTO_TEST_CASE(an_l_and_a_t_of_equal_count) {
  const Ring l{{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 3}, {0, 3}};
  const Ring t{{1, 0}, {2, 0}, {2, 2}, {3, 2}, {3, 3}, {0, 3}, {0, 2}, {1, 2}};
  for (const std::size_t n : {8u, 24u, 40u, 400u}) run("L vs T " + std::to_string(n), resample(l, n), resample(t, n));
  // The L with two points added on its edges, against the T as it is.
  run("L + 2 vs T", {{0, 0}, {1, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 3}, {0, 3}, {0, 1.5}}, t);
}

BOOST_AUTO_TEST_CASE(random_star_shaped_pairs) {
  std::mt19937 random(7);
  std::size_t steiner = 0;
  for (const std::size_t n : {5u, 10u, 20u, 50u, 100u, 300u, 1000u}) {
    for (int repeat = 0; repeat < (n <= 50 ? 6 : 2); ++repeat) {
      const Ring a = random_star_polygon(n, random), b = random_star_polygon(n, random);
      steiner += run("random stars " + std::to_string(n), a, b).result.steiner_points();
    }
  }
  BOOST_TEST_MESSAGE("random stars: " << steiner << " Steiner points in all");
}

BOOST_AUTO_TEST_CASE(corresponded_real_outlines) {
  const std::vector<std::pair<std::string, std::string>> pairs{
      {"icon_cow", "icon_deer"}, {"glyph_sans_E", "glyph_sans_F"}, {"icon_chicken", "icon_rooster"},
      {"glyph_sans_L", "glyph_sans_T"}, {"country_italy_110m", "country_iceland_110m"}};
  for (const auto& [a, b] : pairs)
    for (const std::size_t n : {250u, 2000u}) {
      const Run r = run(a + "/" + b + " " + std::to_string(n), resample(load_ring(a), n), resample(load_ring(b), n));
      // Generous: the measured times are in the hundreds of milliseconds at -O2.
      BOOST_TEST(r.milliseconds < 20000.0);
      BOOST_TEST(r.result.steiner_points() < n);
      // No needle: arc-length resampling puts points a rounding error off
      // straight edges, and a triangle of three of them (1e-13 degrees) is
      // avoided where the other polygon does not force it.
      BOOST_TEST(triangulation_quality(r.result).smallest_angle_degrees > 1e-3);
    }
}

BOOST_AUTO_TEST_CASE(improvement_never_lowers_the_smallest_angle) {
  std::mt19937 random(23);
  const std::vector<std::pair<Ring, Ring>> cases{
      {random_star_polygon(60, random), random_star_polygon(60, random)},
      {resample(load_ring("icon_cow"), 250), resample(load_ring("icon_deer"), 250)},
      {resample(load_ring("glyph_sans_E"), 250), resample(load_ring("glyph_sans_F"), 250)}};
  for (const auto& [a, b] : cases) {
    Compatible_triangulation_options plain;
    plain.improve = false;
    const Run before = run("not improved", a, b, plain);
    const Run after = run("improved", a, b);
    BOOST_TEST(after.result.steiner_points() == before.result.steiner_points());
    BOOST_TEST(triangulation_quality(after.result).smallest_angle_degrees >=
               triangulation_quality(before.result).smallest_angle_degrees);
  }
}

BOOST_AUTO_TEST_CASE(refinement_keeps_compatibility) {
  // The optional refinement (internal::Ct_refinement): edge splits of bad
  // triangles; more Steiner points, a better mean, still compatible.
  const Ring a = resample(load_ring("icon_cow"), 250), b = resample(load_ring("icon_deer"), 250);
  const Run plain = run("cow/deer 250", a, b);
  internal::Compatible_triangulation_log log;
  const Compatible_triangulation refined = internal::compatible_triangulation(a, b, {}, &log, {2.0, 0.25});
  BOOST_TEST(is_compatible_triangulation(refined));
  check_independently(refined, a, b);
  BOOST_TEST(log.refinement_points > 0u);
  BOOST_TEST(log.refinement_points <= 250u / 4 + 16);
  BOOST_TEST(refined.steiner_points() == plain.result.steiner_points() + log.refinement_points);
  const auto q = triangulation_quality(refined);
  BOOST_TEST_MESSAGE("refined below 2 degrees: " << refined.steiner_points() << " Steiner points, smallest angle "
                                                  << q.smallest_angle_degrees << ", mean " << q.mean_smallest_angle_degrees);
  BOOST_TEST(q.mean_smallest_angle_degrees > triangulation_quality(plain.result).mean_smallest_angle_degrees);
}

BOOST_AUTO_TEST_CASE(the_overlay_alone_is_compatible) {
  // Aronov, Seidel and Souvaine on whole rings: the two CDTs overlaid, one
  // Steiner point per crossing.
  std::mt19937 random(13);
  const std::vector<std::pair<Ring, Ring>> cases{
      {spiral_ring(60, 2), mirrored(spiral_ring(60, 2))},
      {random_star_polygon(40, random), random_star_polygon(40, random)},
      {resample(load_ring("icon_cow"), 80), resample(load_ring("icon_deer"), 80)}};
  for (const auto& [a, b] : cases) {
    std::vector<std::size_t> cycle(a.size());
    for (std::size_t k = 0; k < a.size(); ++k) cycle[k] = k;
    Compatible_triangulation t;
    t.source = {a.begin(), a.end()}, t.target = {b.begin(), b.end()}, t.boundary_points = a.size();
    const auto source_cdt = internal::ct_polygon_cdt(t.source, cycle), target_cdt = internal::ct_polygon_cdt(t.target, cycle);
    const std::uint64_t crossings = internal::ct_overlay_steiner_count(a.size(), source_cdt, target_cdt);
    std::vector<internal::Ct_triangle> triangles;
    internal::ct_overlay_triangulation(t.source, t.target, cycle, source_cdt, target_cdt, triangles);
    for (const auto& tri : triangles) t.triangles.push_back({tri[0], tri[1], tri[2]});
    BOOST_TEST_MESSAGE("overlay of " << a.size() << " points: " << t.steiner_points() << " Steiner points");
    BOOST_TEST(t.steiner_points() == crossings);
    BOOST_TEST(crossings > 0u);
    BOOST_TEST(is_compatible_triangulation(t));
    check_independently(t, a, b);
  }
}

BOOST_AUTO_TEST_CASE(rounding_can_turn_a_needle_over_and_is_caught) {
  // A piece once cut from the cow and the deer resampled at 2,000 points: five
  // points of one straight edge of the cow, almost collinear (their distance
  // from the line is near the rounding of the coordinates). The overlay's
  // exact Steiner points, rounded to double, turn triangles over; the
  // checker and the repair report it, and the public function avoids such
  // needles (see corresponded_real_outlines).
  const std::vector<Point> s{{81.236417475765776, 241.53876175354921}, {80.384176289760191, 240.78572777033},
                             {79.531935103754606, 240.03269378711082}, {78.67969391774902, 239.27965980389163},
                             {75.87156467140629, 228.90623260185558}};
  const std::vector<Point> t{{112.54348717040969, 88.824979455305368}, {113.61621530139098, 89.594890018248051},
                             {114.68894343237262, 90.364800581191005}, {115.7616715633539, 91.134711144133703},
                             {126.48895287316707, 98.833816773560869}};
  Compatible_triangulation c;
  c.source = s, c.target = t, c.boundary_points = 5;
  const std::vector<std::size_t> cycle{0, 1, 2, 3, 4};
  const std::vector<internal::Ct_triangle> source_triangles{{1, 4, 0}, {2, 4, 1}, {3, 4, 2}};
  const std::vector<internal::Ct_triangle> target_triangles{{0, 1, 2}, {0, 3, 4}, {3, 0, 2}};
  BOOST_TEST_REQUIRE(internal::ct_all_positive(c.source, cycle, source_triangles));
  BOOST_TEST_REQUIRE(internal::ct_all_positive(c.target, cycle, target_triangles));
  std::vector<internal::Ct_triangle> triangles;
  internal::ct_overlay_triangulation(c.source, c.target, cycle, source_triangles, target_triangles, triangles);
  for (const auto& tri : triangles) c.triangles.push_back({tri[0], tri[1], tri[2]});
  BOOST_TEST(c.steiner_points() == 3u);
  BOOST_TEST(!is_compatible_triangulation(c));
  std::vector<Point> target_copy = c.target;
  BOOST_TEST(internal::ct_repair_embedding(target_copy, 5, triangles) > 0u);
  // The public function on this pair (a needle in the target) returns a
  // valid result or refuses, never an invalid result.
  const Ring a{s.begin(), s.end()}, b{t.begin(), t.end()};
  try {
    const Compatible_triangulation r = fuzzymorph::compatible_triangulation(a, b);
    BOOST_TEST(is_compatible_triangulation(r));
    BOOST_TEST_MESSAGE("needle pair: " << r.steiner_points() << " Steiner points");
  } catch (const Compatible_triangulation_error& e) {
    BOOST_TEST_MESSAGE("needle pair refused: " << e.what());
    BOOST_TEST(std::string(e.what()).find("rounding") != std::string::npos);
  }
}

BOOST_AUTO_TEST_CASE(ears_leave_no_vertex_on_their_new_diagonal) {
  // A piece of the region between Russia 1:10m (a straight stretch of its
  // western border, source) and Canada 1:10m (target), cut by the
  // convex-combination morph's annulus. Source points 1, 7 and 17 lie on one
  // line to 1e-15. Cutting off the ears between 17 and 1 once made 17-1 an
  // edge of the rest with point 7 on it: a pinch, where the Steiner points of
  // every later piece had no positions in doubles, and the triangulation
  // failed ("rounding ... did not repair it"). An ear is not cut when a
  // reflex vertex lies that close to its new diagonal.
  const Ring source{
        {31.130905, 54.028275}, {31.118102, 54.021521}, {31.090667, 54.018144}, {31.094325, 53.997881},
        {31.096154, 53.992815}, {31.105299, 53.960732}, {31.108957, 53.943847}, {31.107128, 53.925272},
        {31.097983, 53.908386}, {31.088838, 53.906698}, {31.081522, 53.916829}, {31.074206, 53.928649},
        {31.070547, 53.938781}, {31.068718, 53.945535}, {31.039454, 53.869549}, {31.081522, 53.8324},
        {31.094325, 53.818892}, {31.092496, 53.79694}};
  const Ring target{
        {-70.055722, 52.405553}, {-70.051783, 52.412307}, {-70.057691, 52.449456}, {-70.049814, 52.484916},
        {-70.034059, 52.511933}, {-70.012396, 52.522064}, {-70.006487, 52.518687}, {-70.000579, 52.511933},
        {-69.994671, 52.505179}, {-69.992702, 52.501802}, {-69.984824, 52.505179}, {-69.984824, 52.51531},
        {-69.988763, 52.523753}, {-69.988763, 52.528819}, {-70.065569, 52.51531}, {-70.07689275000001, 52.5034905},
        {-70.077385, 52.501802}, {-70.079354, 52.495047}};
  BOOST_TEST_REQUIRE(to_polygon<Epick>(source).is_simple());
  BOOST_TEST_REQUIRE(to_polygon<Epick>(target).is_simple());
  const Run r = run("pinched border", source, target);
  BOOST_TEST(r.result.steiner_points() < source.size());
}

BOOST_AUTO_TEST_CASE(bad_input_is_refused) {
  const Ring square{{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  const Ring triangle{{0, 0}, {1, 0}, {0, 1}};
  expect_invalid_argument([&] { fuzzymorph::compatible_triangulation(square, triangle); }, "same count");
  expect_invalid_argument([&] { fuzzymorph::compatible_triangulation(Ring{{0, 0}, {1, 0}}, Ring{{0, 0}, {1, 0}}); }, "at least 3");
  expect_invalid_argument([&] { fuzzymorph::compatible_triangulation(Ring{}, Ring{}); }, "at least 3");
  const double nan = std::numeric_limits<double>::quiet_NaN();
  expect_invalid_argument([&] { fuzzymorph::compatible_triangulation(Ring{{0, 0}, {1, nan}, {0, 1}}, triangle); }, "non-finite");
  expect_invalid_argument(
      [&] { fuzzymorph::compatible_triangulation(triangle, Ring{{0, 0}, {1, 0}, {0, std::numeric_limits<double>::infinity()}}); },
      "target point 2");
  const Ring bow_tie{{0, 0}, {1, 1}, {1, 0}, {0, 1}};
  expect_invalid_argument([&] { fuzzymorph::compatible_triangulation(bow_tie, square); }, "not simple");
  expect_invalid_argument([&] { fuzzymorph::compatible_triangulation(square, bow_tie); }, "target");
  expect_invalid_argument([&] { fuzzymorph::compatible_triangulation(reversed(square), square); }, "clockwise");
  expect_invalid_argument([&] { fuzzymorph::compatible_triangulation(Ring{{0, 0}, {1, 0}, {1, 0}, {0, 1}}, square); }, "equal");
  expect_invalid_argument([&] { fuzzymorph::compatible_triangulation(Ring{{0, 0}, {1, 0}, {0, 1}, {0, 0}}, square); }, "equal");
  expect_invalid_argument([&] { fuzzymorph::compatible_triangulation(Ring{{0, 0}, {1, 0}, {2, 0}}, triangle); }, "zero area");
  // Collinear consecutive points are fine.
  run("collinear points", Ring{{0, 0}, {1, 0}, {2, 0}, {2, 1}}, Ring{{0, 0}, {1, 0}, {1, 1}, {0, 1}});
}

BOOST_AUTO_TEST_CASE(the_steiner_limit_is_kept) {
  const Ring cow = resample(load_ring("icon_cow"), 250), deer = resample(load_ring("icon_deer"), 250);
  const std::size_t needed = fuzzymorph::compatible_triangulation(cow, deer).steiner_points();
  BOOST_TEST_REQUIRE(needed > 0u);
  Compatible_triangulation_options options;
  options.max_steiner_points = 0;
  expect_invalid_argument([&] { fuzzymorph::compatible_triangulation(cow, deer, options); }, "max_steiner_points = 0");
  options.max_steiner_points = needed;
  BOOST_TEST(fuzzymorph::compatible_triangulation(cow, deer, options).steiner_points() == needed);
  // Identical rings need none.
  options.max_steiner_points = 0;
  BOOST_TEST(fuzzymorph::compatible_triangulation(cow, cow, options).steiner_points() == 0u);
}

BOOST_AUTO_TEST_SUITE_END()

// ---------------------------------------------------------------------------
// The convex-combination morph (fuzzymorph/interpolation/convex_combination_morph.h):
// pairs whose linear vertex morph folds, every frame at t = 0.05, ..., 0.95
// checked exactly (every triangle positive, the ring simple), the endpoints,
// the overlay on its own, bad input.
#include <fuzzymorph/interpolation/convex_combination_morph.h>

namespace {
namespace ccm {

using Point = std::array<double, 2>;
using Ring = std::vector<Point>;
constexpr double pi = 3.14159265358979323846;

Point turn_point(const Point& p, const Point& centre, double degrees) {
  const double c = std::cos(degrees * pi / 180), s = std::sin(degrees * pi / 180);
  const double x = p[0] - centre[0], y = p[1] - centre[1];
  return {centre[0] + c * x - s * y, centre[1] + s * x + c * y};
}

Ring turned(const Ring& ring, double degrees, const Point& shift = {0, 0}) {
  Ring out;
  for (const Point& p : ring) {
    const Point q = turn_point(p, {0, 0}, degrees);
    out.push_back({q[0] + shift[0], q[1] + shift[1]});
  }
  return out;
}

Ring resampled(const Ring& ring, std::size_t per_edge) {
  Ring out;
  for (std::size_t i = 0; i < ring.size(); ++i) {
    const Point &a = ring[i], &b = ring[(i + 1) % ring.size()];
    for (std::size_t k = 0; k < per_edge; ++k) {
      const double s = static_cast<double>(k) / static_cast<double>(per_edge);
      out.push_back({a[0] + s * (b[0] - a[0]), a[1] + s * (b[1] - a[1])});
    }
  }
  return out;
}

// A bar [0,4]x[0,1] with an arm [4,9]x[0.3,1] hinged at (4,1): the arm
// turned by `degrees` about the hinge, its outer half (past x = 6.5) by
// `forearm` more about the elbow (6.5, 0.65).
Ring hinged_arm(double degrees, double forearm, std::size_t per_edge = 4) {
  const Ring corners{{0, 0}, {4, 0}, {4, 0.3}, {9, 0.3}, {9, 1}, {4, 1}, {0, 1}};
  Ring out;
  for (const Point& p : resampled(corners, per_edge)) {
    const bool on_arm = p[0] > 4 || (p[0] == 4 && p[1] > 0 && p[1] < 1);
    Point q = p;
    if (on_arm && p[0] > 6.5) q = turn_point(q, {6.5, 0.65}, forearm);
    if (on_arm) q = turn_point(q, {4, 1}, degrees);
    out.push_back(q);
  }
  return out;
}

// A comb of `teeth` teeth, each a stem then an arc of `curl` degrees
// curling left (curl > 0) or right, `arc_points` points per side.
Ring curled_comb(int teeth, double curl, std::size_t arc_points = 8) {
  const double pitch = 3.0, width = 0.4, stem = 2.0, radius = 0.9;
  Ring ring{{-1.0, -1.0}, {pitch * (teeth - 1) + 1.0, -1.0}};
  for (int i = teeth - 1; i >= 0; --i) {
    const double x = pitch * i, sign = curl > 0 ? 1 : -1, total = std::abs(curl) * pi / 180;
    std::vector<Point> spine{{x, 0}, {x, stem}}, normal{{1, 0}, {1, 0}};  // normal: right of the spine
    for (std::size_t k = 1; k <= arc_points; ++k) {
      const double a = total * static_cast<double>(k) / static_cast<double>(arc_points);
      spine.push_back({x - sign * radius + sign * radius * std::cos(a), stem + radius * std::sin(a)});
      normal.push_back({std::cos(a), sign * std::sin(a)});
    }
    for (std::size_t k = 0; k < spine.size(); ++k)
      ring.push_back({spine[k][0] + width / 2 * normal[k][0], spine[k][1] + width / 2 * normal[k][1]});
    for (std::size_t k = spine.size(); k-- > 0;)
      ring.push_back({spine[k][0] - width / 2 * normal[k][0], spine[k][1] - width / 2 * normal[k][1]});
  }
  return ring;
}

// A strip winding `turns` times round: along its outer side, back along its
// inner one, n points (n even), counter-clockwise.
Ring spiral(std::size_t n, double turns) {
  Ring outer, inner;
  for (std::size_t i = 0; i < n / 2; ++i) {
    const double s = static_cast<double>(i) / static_cast<double>(n / 2 - 1);
    const double a = 2 * pi * turns * s, r = 1.0 + 3.0 * s;
    outer.push_back({r * std::cos(a), r * std::sin(a)});
    inner.push_back({(r - 0.7) * std::cos(a), (r - 0.7) * std::sin(a)});
  }
  Ring ring(outer);
  ring.insert(ring.end(), inner.rbegin(), inner.rend());
  double twice_area = 0;
  for (std::size_t i = 0; i < ring.size(); ++i) {
    const Point &a = ring[i], &b = ring[(i + 1) % ring.size()];
    twice_area += a[0] * b[1] - a[1] * b[0];
  }
  if (twice_area < 0) std::reverse(ring.begin(), ring.end());
  return ring;
}

Ring regular_polygon(std::size_t n, double radius) {
  Ring ring;
  for (std::size_t i = 0; i < n; ++i) {
    const double a = 2 * pi * static_cast<double>(i) / static_cast<double>(n);
    ring.push_back({radius * std::cos(a), radius * std::sin(a)});
  }
  return ring;
}

Ring star(std::size_t n) {
  Ring ring;
  for (std::size_t i = 0; i < n; ++i) {
    const double a = 2 * pi * static_cast<double>(i) / static_cast<double>(n), r = i % 2 ? 0.45 : 1.0;
    ring.push_back({r * std::cos(a), r * std::sin(a)});
  }
  return ring;
}

bool is_simple(const Ring& ring) {
  CGAL::Polygon_2<Epick> polygon;
  for (const Point& p : ring) polygon.push_back({p[0], p[1]});
  return polygon.is_simple();
}

bool is_counter_clockwise(const Ring& ring) {
  CGAL::Polygon_2<Epick> polygon;
  for (const Point& p : ring) polygon.push_back({p[0], p[1]});
  return polygon.orientation() == CGAL::COUNTERCLOCKWISE;
}

CGAL::Orientation orientation_of(const Point& a, const Point& b, const Point& c) {
  return CGAL::orientation(Epick::Point_2(a[0], a[1]), Epick::Point_2(b[0], b[1]), Epick::Point_2(c[0], c[1]));
}

// Frames of the linear vertex morph at t = 0.05, ..., 0.95 that are not simple.
int linear_folds(const Ring& source, const Ring& target) {
  int folds = 0;
  for (int k = 1; k <= 19; ++k) {
    const double t = 0.05 * k;
    Ring frame;
    for (std::size_t i = 0; i < source.size(); ++i)
      frame.push_back({(1 - t) * source[i][0] + t * target[i][0], (1 - t) * source[i][1] + t * target[i][1]});
    folds += !is_simple(frame);
  }
  return folds;
}

// Every frame at t = 0.05, ..., 0.95: every triangle positive (exact), the
// ring simple; at 0 and 1 the rings within 1e-9 of the box's diagonal.
void check_every_frame(const Convex_combination_morph& morph, const Ring& source, const Ring& target) {
  const auto box = morph.box();
  const double size = std::hypot(box[2][0] - box[0][0], box[2][1] - box[0][1]);
  for (int k = 0; k <= 20; ++k) {
    const double t = 0.05 * k;
    const std::vector<Point> frame = morph.positions_at(t);
    BOOST_REQUIRE_EQUAL(frame.size(), morph.vertex_count());
    std::size_t bad = 0;
    for (const auto& tri : morph.triangles())
      bad += CGAL::orientation(Epick::Point_2(frame[tri[0]][0], frame[tri[0]][1]),
                               Epick::Point_2(frame[tri[1]][0], frame[tri[1]][1]),
                               Epick::Point_2(frame[tri[2]][0], frame[tri[2]][1])) != CGAL::LEFT_TURN;
    BOOST_TEST(bad == 0u, "t = " << t << ": " << bad << " of " << morph.triangles().size() << " triangles not positive");
    const Ring ring = morph.ring_at(t);
    BOOST_TEST(is_simple(ring), "t = " << t << ": the ring is not simple");
    BOOST_TEST(is_counter_clockwise(ring), "t = " << t << ": the ring turned over");
    if (k == 0 || k == 20) {
      const Ring& input = k == 0 ? source : target;
      double worst = 0;
      for (std::size_t i = 0; i < input.size(); ++i)
        worst = std::max(worst, std::hypot(ring[i][0] - input[i][0], ring[i][1] - input[i][1]));
      BOOST_TEST(worst <= 1e-9 * size, "t = " << t << ": the ring is " << worst << " off the input");
    }
  }
}

// The convex-combination morph of a pair whose linear morph folds.
void check_pair(const Ring& source, const Ring& target, const Convex_combination_morph_options& options = {}) {
  BOOST_REQUIRE(is_simple(source) && is_simple(target));
  BOOST_TEST(linear_folds(source, target) > 0, "the linear morph of this pair should fold");
  const Convex_combination_morph morph(source, target, options);
  BOOST_TEST(morph.ring_size() == source.size());
  check_every_frame(morph, source, target);
}

}  // namespace ccm
}  // namespace

BOOST_AUTO_TEST_SUITE(convex_combination_morph)

BOOST_AUTO_TEST_CASE(arm_turned_150_degrees_about_its_hinge) {
  ccm::check_pair(ccm::hinged_arm(0, 0), ccm::hinged_arm(150, 50));
}

BOOST_AUTO_TEST_CASE(comb_teeth_curling_left_then_right) {
  ccm::check_pair(ccm::curled_comb(5, 135), ccm::curled_comb(5, -135));
}

BOOST_AUTO_TEST_CASE(spiral_into_a_convex_polygon) {
  ccm::check_pair(ccm::spiral(120, 2.0), ccm::regular_polygon(120, 2.0));
}

BOOST_AUTO_TEST_CASE(l_into_a_mirrored_and_turned_l) {
  const ccm::Ring l{{0, 0}, {3, 0}, {3, 1}, {1, 1}, {1, 4}, {0, 4}};
  ccm::Ring mirrored;  // x -> -x, then the order reversed to stay counter-clockwise
  for (auto p = l.rbegin(); p != l.rend(); ++p) mirrored.push_back({-(*p)[0], (*p)[1]});
  ccm::check_pair(ccm::resampled(l, 3), ccm::resampled(ccm::turned(mirrored, 90), 3));
}

BOOST_AUTO_TEST_CASE(every_path_through_the_overlay_alone) {
  // The always-succeeding construction on its own, without a collar and
  // with one.
  Convex_combination_morph_options overlay;
  overlay.use_compatible_triangulation = false;
  for (const std::size_t collar : {std::size_t{0}, std::size_t{8}}) {
    overlay.collar_points = collar;
    const ccm::Ring source = ccm::curled_comb(3, 135), target = ccm::curled_comb(3, -135);
    const Convex_combination_morph morph(source, target, overlay);
    BOOST_TEST(morph.channel_layers() == 0u);
    if (collar == 0) BOOST_TEST(!morph.uses_collar());
    ccm::check_every_frame(morph, source, target);
    const Convex_combination_morph spiral(ccm::spiral(60, 1.5), ccm::regular_polygon(60, 2.0), overlay);
    ccm::check_every_frame(spiral, ccm::spiral(60, 1.5), ccm::regular_polygon(60, 2.0));
  }
}

BOOST_AUTO_TEST_CASE(a_half_turn_costs_a_collar_not_n_squared_points) {
  // A 250-point star and the same star turned by 150 degrees: its linear
  // morph is a similarity and does not fold, but every ring vertex joined to
  // the box would cross about n/4 of the other's (4,000 points through the
  // overlay without a collar); the collar takes the turn.
  const ccm::Ring source = ccm::star(250), target = ccm::turned(ccm::star(250), 150, {0.3, 0.2});
  const Convex_combination_morph morph(source, target);
  BOOST_TEST(morph.uses_collar());
  BOOST_TEST(morph.annulus_steiner_points() < 100u);
  ccm::check_every_frame(morph, source, target);
}

BOOST_AUTO_TEST_CASE(a_guide_that_is_an_embedding_is_kept_as_it_is) {
  // The morph's own frames are embeddings: guided by their ring (the rest
  // placed by the blended weights) or by all their points, the frame is the
  // same, up to rounding.
  const ccm::Ring source = ccm::hinged_arm(0, 0), target = ccm::hinged_arm(150, 50);
  const Convex_combination_morph morph(source, target);
  const auto box = morph.box();
  const double size = std::hypot(box[2][0] - box[0][0], box[2][1] - box[0][1]);
  for (const double t : {0.0, 0.3, 0.7, 1.0}) {
    const std::vector<Point> own = morph.positions_at(t);
    const std::vector<Point> ring(own.begin(), own.begin() + static_cast<std::ptrdiff_t>(morph.ring_size()));
    const std::vector<Point> interior(own.begin(), own.begin() + static_cast<std::ptrdiff_t>(morph.first_boundary_vertex()));
    for (const std::vector<Point>* guide : {&ring, &interior}) {
      const std::vector<Point> guided = morph.positions_guided_by(t, *guide);
      BOOST_REQUIRE_EQUAL(guided.size(), own.size());
      double worst = 0;
      for (std::size_t v = 0; v < own.size(); ++v)
        worst = std::max(worst, std::hypot(guided[v][0] - own[v][0], guided[v][1] - own[v][1]));
      BOOST_TEST(worst <= 1e-9 * size, "t = " << t << ", guide of " << guide->size() << ": " << worst << " off");
    }
  }
  BOOST_CHECK_THROW(morph.positions_guided_by(0.5, ccm::Ring(source.begin(), source.end() - 1)), Invalid_argument_error);
  BOOST_CHECK_THROW(morph.positions_guided_by(1.5, source), Invalid_argument_error);
}

BOOST_AUTO_TEST_CASE(a_folding_guide_is_made_an_embedding_and_kept_away_from_its_folds) {
  // The linear frames of the arm turned by 150 degrees fold (check_pair's
  // premise). Guided by them, every frame is an embedding: every triangle
  // positive (exact) and the ring simple; where the linear frame is an
  // embedding (the ends), it is returned exactly.
  const ccm::Ring source = ccm::hinged_arm(0, 0), target = ccm::hinged_arm(150, 50);
  BOOST_REQUIRE(ccm::linear_folds(source, target) > 0);
  const Convex_combination_morph morph(source, target);
  std::size_t departed = 0;
  for (int k = 0; k <= 20; ++k) {
    const double t = 0.05 * k;
    ccm::Ring guide;
    for (std::size_t i = 0; i < source.size(); ++i)
      guide.push_back({(1 - t) * source[i][0] + t * target[i][0], (1 - t) * source[i][1] + t * target[i][1]});
    const std::vector<Point> frame = morph.positions_guided_by(t, guide);
    std::size_t bad = 0;
    for (const auto& tri : morph.triangles())
      bad += CGAL::orientation(Epick::Point_2(frame[tri[0]][0], frame[tri[0]][1]),
                               Epick::Point_2(frame[tri[1]][0], frame[tri[1]][1]),
                               Epick::Point_2(frame[tri[2]][0], frame[tri[2]][1])) != CGAL::LEFT_TURN;
    BOOST_TEST(bad == 0u, "t = " << t << ": " << bad << " triangles not positive");
    const ccm::Ring ring = morph.ring_guided_by(t, guide);
    BOOST_TEST(ccm::is_simple(ring), "t = " << t);
    if (k == 0 || k == 20) BOOST_TEST((ring == (k == 0 ? source : target)), "t = " << t);
    departed += ring != guide;
  }
  BOOST_TEST(departed > 0u);  // the guide folds, so some frames leave it
}

BOOST_AUTO_TEST_CASE(a_fold_one_vertex_can_mend_moves_that_vertex_alone) {
  // An embedding with one vertex reflected across the far edge of one of its
  // triangles: that triangle turns over, and the vertex's old place shows
  // its link's kernel is not empty. The guided frame is mended by moving
  // vertices of that star alone (each into its link's kernel) and leaves
  // every other vertex exactly where the guide has it.
  const ccm::Ring source = ccm::hinged_arm(0, 0), target = ccm::hinged_arm(150, 50);
  const Convex_combination_morph morph(source, target);
  const double t = 0.4;
  const std::vector<Point> own = morph.positions_at(t);
  const std::size_t interior = morph.first_boundary_vertex();
  for (const std::size_t v : {std::size_t{3}, morph.ring_size() / 2, interior - 1}) {
    std::vector<Point> guide(own.begin(), own.begin() + static_cast<std::ptrdiff_t>(interior));
    const auto tri = *std::find_if(morph.triangles().begin(), morph.triangles().end(),
                                   [&](const auto& tr) { return std::find(tr.begin(), tr.end(), v) != tr.end(); });
    const int q = tri[0] == v ? 0 : tri[1] == v ? 1 : 2;
    const Point a = own[tri[(q + 1) % 3]], b = own[tri[(q + 2) % 3]];
    const double dx = b[0] - a[0], dy = b[1] - a[1];
    const double f = ((own[v][0] - a[0]) * dx + (own[v][1] - a[1]) * dy) / (dx * dx + dy * dy);
    const Point foot{a[0] + f * dx, a[1] + f * dy};
    guide[v] = {2 * foot[0] - own[v][0], 2 * foot[1] - own[v][1]};
    BOOST_REQUIRE(ccm::orientation_of(guide[v], a, b) == CGAL::RIGHT_TURN);
    const std::vector<Point> frame = morph.positions_guided_by(t, guide);
    std::size_t bad = 0;
    for (const auto& tr : morph.triangles())
      bad += ccm::orientation_of(frame[tr[0]], frame[tr[1]], frame[tr[2]]) != CGAL::LEFT_TURN;
    BOOST_TEST(bad == 0u, "vertex " << v << ": " << bad << " triangles not positive");
    // Moved: the vertex or some of its neighbours (a neighbour's move may be
    // the shorter one), nothing else.
    std::vector<char> near(interior, 0);
    for (const auto& tr : morph.triangles())
      if (std::find(tr.begin(), tr.end(), v) != tr.end())
        for (const std::size_t u : tr)
          if (u < interior) near[u] = 1;
    std::size_t moved = 0, others_moved = 0;
    for (std::size_t u = 0; u < interior; ++u)
      if (frame[u] != guide[u]) ++(near[u] ? moved : others_moved);
    BOOST_TEST(moved >= 1u, "vertex " << v);
    BOOST_TEST(others_moved == 0u, "vertex " << v << ": " << others_moved << " vertices beyond its star moved");
  }
}

BOOST_AUTO_TEST_CASE(a_mended_frame_is_pulled_back_to_the_guide_where_its_triangles_let_it) {
  // Every interior vertex in a disk reflected across the disk's horizontal
  // diameter: the triangles inside turn over together, beyond what moving
  // one vertex mends, so the weights mend them over a region. The pull then
  // takes each vertex back towards its guide position: when it is done, no
  // vertex away from its guide position can go there without turning one of
  // its own triangles over.
  const ccm::Ring source = ccm::hinged_arm(0, 0), target = ccm::hinged_arm(150, 50);
  const Convex_combination_morph morph(source, target);
  const double t = 0.4;
  const std::vector<Point> own = morph.positions_at(t);
  const std::size_t interior = morph.first_boundary_vertex();
  const auto box = morph.box();
  const double size = std::hypot(box[2][0] - box[0][0], box[2][1] - box[0][1]);
  const Point centre = own[morph.ring_size() / 3];
  std::vector<Point> guide(own.begin(), own.begin() + static_cast<std::ptrdiff_t>(interior));
  std::size_t reflected = 0;
  for (Point& p : guide)
    if (std::hypot(p[0] - centre[0], p[1] - centre[1]) < 0.12 * size) p[1] = 2 * centre[1] - p[1], ++reflected;
  const auto folds = [&](const std::vector<Point>& at) {
    std::size_t bad = 0;
    for (const auto& tr : morph.triangles()) bad += ccm::orientation_of(at[tr[0]], at[tr[1]], at[tr[2]]) != CGAL::LEFT_TURN;
    return bad;
  };
  std::vector<Point> guided_all = guide;
  guided_all.insert(guided_all.end(), own.begin() + static_cast<std::ptrdiff_t>(interior), own.end());
  BOOST_REQUIRE(reflected >= 10u);
  BOOST_REQUIRE(folds(guided_all) > 0u);
  const std::vector<Point> frame = morph.positions_guided_by(t, guide);
  BOOST_TEST(folds(frame) == 0u);
  std::size_t away = 0, could_go_back = 0;
  for (std::size_t v = 0; v < interior; ++v) {
    if (!(std::hypot(frame[v][0] - guide[v][0], frame[v][1] - guide[v][1]) > 1e-9 * size)) continue;
    ++away;
    std::vector<Point> back = frame;
    back[v] = guide[v];
    bool positive = true;
    for (const auto& tr : morph.triangles())
      if (std::find(tr.begin(), tr.end(), v) != tr.end())
        positive = positive && ccm::orientation_of(back[tr[0]], back[tr[1]], back[tr[2]]) == CGAL::LEFT_TURN;
    could_go_back += positive;
  }
  BOOST_TEST(away > 0u);
  BOOST_TEST(could_go_back == 0u, could_go_back << " of " << away << " vertices away from the guide could go back");
}

BOOST_AUTO_TEST_CASE(keeps_the_interior_triangulation) {
  const ccm::Ring source = ccm::hinged_arm(0, 0), target = ccm::hinged_arm(150, 50);
  const Compatible_triangulation interior = fuzzymorph::compatible_triangulation(source, target);
  const Convex_combination_morph morph(source, target, interior);
  BOOST_TEST(morph.interior_steiner_points() == interior.steiner_points());
  for (std::size_t v = 0; v < interior.source.size(); ++v) {
    BOOST_TEST(morph.source_positions()[v] == interior.source[v]);
    BOOST_TEST(morph.target_positions()[v] == interior.target[v]);
  }
  BOOST_REQUIRE(morph.triangles().size() > interior.triangles.size());
  BOOST_TEST(std::equal(interior.triangles.begin(), interior.triangles.end(), morph.triangles().begin()));
  // The box: corners fixed, e on the right side in both, five boundary vertices.
  const std::size_t e = morph.first_boundary_vertex();
  BOOST_TEST(e + 5 == morph.vertex_count());
  for (std::size_t q = 1; q <= 4; ++q) BOOST_TEST(morph.source_positions()[e + q] == morph.target_positions()[e + q]);
  BOOST_TEST(morph.source_positions()[e][0] == morph.box()[1][0]);
  BOOST_TEST(morph.target_positions()[e][0] == morph.box()[1][0]);
  // Without a collar, the annulus alone.
  Convex_combination_morph_options no_collar;
  no_collar.collar_points = 0;
  const Convex_combination_morph plain(source, target, interior, no_collar);
  BOOST_TEST(!plain.uses_collar());
  ccm::check_every_frame(plain, source, target);
}

BOOST_AUTO_TEST_CASE(the_annulus_built_beside_the_interior_gives_the_same_morph) {
  // The annulus on a second thread while the interior is triangulated, and
  // both on one thread: the same vertices, triangles and frames; and the
  // interior the one `compatible_triangulation` gives with those options.
  // Without a collar (none allowed) and with one (the deer turned by 120
  // degrees takes one).
  Compatible_triangulation_options refined;
  refined.refine_below_degrees = 20;
  refined.refine_budget_fraction = 1;
  const Ring cow = resample(load_ring("icon_cow"), 400), deer = resample(load_ring("icon_deer"), 400);
  for (const bool turned : {false, true}) {
    const Ring target = turned ? ccm::turned(deer, 120) : deer;
    Convex_combination_morph_options beside, after;
    beside.concurrent_from_points = 3;
    after.concurrent = false;
    if (!turned) beside.collar_points = after.collar_points = 0;
    const Convex_combination_morph concurrent(cow, target, refined, beside), serial(cow, target, refined, after);
    const Compatible_triangulation interior = fuzzymorph::compatible_triangulation(cow, target, refined);
    BOOST_TEST(concurrent.interior_steiner_points() == interior.steiner_points());
    BOOST_TEST(concurrent.annulus_steiner_points() == serial.annulus_steiner_points());
    BOOST_TEST(concurrent.uses_collar() == turned);
    BOOST_TEST(serial.uses_collar() == turned);
    BOOST_TEST(concurrent.source_positions() == serial.source_positions());
    BOOST_TEST(concurrent.target_positions() == serial.target_positions());
    BOOST_TEST(concurrent.triangles() == serial.triangles());
    BOOST_TEST(std::equal(interior.triangles.begin(), interior.triangles.end(), concurrent.triangles().begin()));
    for (const double t : {0.25, 0.5, 0.75}) BOOST_TEST(concurrent.positions_at(t) == serial.positions_at(t));
    ccm::check_every_frame(concurrent, cow, target);
  }
}

BOOST_AUTO_TEST_CASE(overlay_of_two_triangulations_of_a_convex_polygon) {
  // Random triangulations of a convex 40-gon, pairwise overlaid: each
  // crossing is one point whichever diagonal it is placed on, every triangle
  // is positive on the regular polygon and they cover it once.
  namespace ic = fuzzymorph::internal::convex_combination;
  const std::size_t n = 40;
  const ccm::Ring polygon = ccm::regular_polygon(n, 1.0);
  std::mt19937 random(7);
  const auto random_triangulation = [&] {
    std::vector<std::size_t> left(n);
    for (std::size_t i = 0; i < n; ++i) left[i] = i;
    std::vector<ic::Triangle> triangles;
    while (left.size() > 3) {  // cut a random ear
      const std::size_t i = std::uniform_int_distribution<std::size_t>(0, left.size() - 1)(random);
      triangles.push_back({left[(i + left.size() - 1) % left.size()], left[i], left[(i + 1) % left.size()]});
      left.erase(left.begin() + static_cast<std::ptrdiff_t>(i));
    }
    triangles.push_back({left[0], left[1], left[2]});
    return triangles;
  };
  const auto area = [](const ccm::Point& a, const ccm::Point& b, const ccm::Point& c) {
    return ((b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0])) / 2;
  };
  double polygon_area = 0;
  for (std::size_t i = 1; i + 1 < n; ++i) polygon_area += area(polygon[0], polygon[i], polygon[i + 1]);
  for (int trial = 0; trial < 20; ++trial) {
    const std::vector<ic::Triangle> first = random_triangulation(), second = random_triangulation();
    const ic::Polygon_overlay overlay = ic::overlay_polygon_triangulations(n, first, second);
    // The count the annulus's plans are chosen by, before any overlay is built.
    BOOST_TEST(ic::interleaving_pairs(n, ic::polygon_diagonals(n, first, "first"),
                                      ic::polygon_diagonals(n, second, "second")) == overlay.crossings.size());
    std::vector<ccm::Point> at(polygon);
    for (const auto& c : overlay.crossings) {
      const ccm::Point &a = polygon[c.s_edge[0]], &b = polygon[c.s_edge[1]];
      const ccm::Point &p = polygon[c.t_edge[0]], &q = polygon[c.t_edge[1]];
      const ccm::Point on_s{a[0] + c.s_param * (b[0] - a[0]), a[1] + c.s_param * (b[1] - a[1])};
      const ccm::Point on_t{p[0] + c.t_param * (q[0] - p[0]), p[1] + c.t_param * (q[1] - p[1])};
      BOOST_TEST(std::hypot(on_s[0] - on_t[0], on_s[1] - on_t[1]) < 1e-12);
      at.push_back(on_s);
    }
    double covered = 0;
    std::size_t bad = 0;
    for (const auto& t : overlay.triangles) {
      const double a = area(at[t[0]], at[t[1]], at[t[2]]);
      bad += !(a > 0);
      covered += a;
    }
    BOOST_TEST(bad == 0u);
    BOOST_TEST(std::abs(covered - polygon_area) < 1e-12 * polygon_area);
    // V - E + F = 1 with E = (3F + n) / 2.
    BOOST_TEST(2 * (at.size() + overlay.triangles.size()) == 3 * overlay.triangles.size() + n + 2);
  }
}

BOOST_AUTO_TEST_CASE(bad_input_is_refused_with_a_reason) {
  const ccm::Ring square{{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  const ccm::Ring bigger{{0, 0}, {2, 0}, {2, 2}, {0, 2}};
  const Compatible_triangulation interior = fuzzymorph::compatible_triangulation(square, bigger);
  const auto refuses = [](auto&& make, const std::string& words) {
    try {
      make();
    } catch (const Invalid_argument_error& e) {
      BOOST_TEST(std::string(e.what()).find(words) != std::string::npos, e.what() << " (wanted: " << words << ")");
      return;
    }
    BOOST_ERROR("no Invalid_argument_error for: " << words);
  };
  refuses([&] { Convex_combination_morph m(square, {{0, 0}, {1, 0}, {0, 1}}, interior); }, "points, the target ring 3");
  refuses([&] { Convex_combination_morph m({{0, 0}, {1, 0}}, {{0, 0}, {1, 0}}, interior); }, "at least 3");
  refuses([&] { Convex_combination_morph m({{0, 0}, {1, 0}, {1, std::nan("")}, {0, 1}}, bigger, interior); },
          "not finite");
  refuses([&] { Convex_combination_morph m({{0, 0}, {1, 1}, {1, 0}, {0, 1}}, bigger, interior); }, "not simple");
  refuses([&] { Convex_combination_morph m({{0, 0}, {0, 1}, {1, 1}, {1, 0}}, bigger, interior); },
          "not counter-clockwise");
  refuses([&] { Convex_combination_morph m(square, {{0, 0}, {2, 0}, {2, 3}, {0, 2}}, interior); },
          "not the ring's");
  Compatible_triangulation broken = interior;
  broken.triangles.pop_back();
  refuses([&] { Convex_combination_morph m(square, bigger, broken); }, "do not triangulate the ring");
  Convex_combination_morph_options options;
  options.margin = 0;
  refuses([&] { Convex_combination_morph m(square, bigger, interior, options); }, "margin");
  options = {};
  options.collar_points = 2;
  refuses([&] { Convex_combination_morph m(square, bigger, interior, options); }, "at least 3 points");
  const Convex_combination_morph morph(square, bigger, interior);
  refuses([&] { (void)morph.positions_at(1.5); }, "t must be in [0, 1]");
  refuses([&] { (void)morph.ring_at(std::nan("")); }, "t must be in [0, 1]");
  ccm::check_every_frame(morph, square, bigger);
}

BOOST_AUTO_TEST_SUITE_END()
