// The correspondence search: both solvers against a brute-force oracle,
// hints, swapped roles, invariance, degenerate outlines, E to F; the
// physical (least work) correspondence against its own brute force, with and
// without displacement; and the rule for when position means something.
#include "test_support.h"

#include <fuzzymorph/correspondence/compute_vertex_correspondence.h>
#include <fuzzymorph/correspondence/outlines_coincide.h>
#include <fuzzymorph/correspondence/physical_correspondence.h>
#include <fuzzymorph/correspondence/polygon_similarity.h>

#include <boost/test/unit_test.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <random>
#include <set>
#include <string>
#include <utility>
#include <vector>

using namespace fuzzymorph;
using namespace fuzzymorph::test;
namespace tt = boost::test_tools;

namespace {

Correspondence_options with(Correspondence_solver solver,
                            std::optional<Vertex_pair> hint = std::nullopt) {
  Correspondence_options options;
  options.solver = solver;
  options.hint = hint;
  return options;
}

/// Costs are sums of up to a few hundred terms in [0, 1]: equal up to rounding.
bool same_cost(double a, double b) { return std::abs(a - b) <= 1e-12; }

constexpr Correspondence_solver dc = Correspondence_solver::divide_and_conquer;
constexpr Correspondence_solver dp = Correspondence_solver::dynamic_programming;
constexpr Correspondence_solver dijkstra = Correspondence_solver::dijkstra;

template <class K>
void check_against_brute_force(const Ring& source_ring, const Ring& target_ring,
                               const std::string& label) {
  const auto source = to_polygon<K>(source_ring);
  const auto target = to_polygon<K>(target_ring);
  const Fuzzy_correspondence_2<K> problem(source, target);
  const bool swapped = source_ring.size() < target_ring.size();
  const std::size_t big = std::max(source_ring.size(), target_ring.size());

  const Brute_force_optimum oracle = brute_force_optimum(problem.similarity_matrix());
  for (const Correspondence_solver solver : {dc, dp, dijkstra}) {
    const Vertex_correspondence c = compute_vertex_correspondence(source, target, with(solver));
    BOOST_TEST(same_cost(c.cost, oracle.cost), label << ": " << c.cost << " vs " << oracle.cost);
    BOOST_TEST(legality_problem(c.pairs, source_ring.size(), target_ring.size()) == "", label);
    BOOST_TEST(polygon_similarity(source, target, c.pairs) == c.similarity, label << tt::tolerance(1e-12));
    BOOST_TEST(c.similarity == 1.0 - c.cost / static_cast<double>(big), tt::tolerance(1e-14));
  }
  // Every hint: the best path through that pair.
  for (std::size_t i = 0; i < source_ring.size(); ++i) {
    for (std::size_t j = 0; j < target_ring.size(); j += 2) {
      const std::size_t row_shift = swapped ? j : i;
      const long start = static_cast<long>(swapped ? i : j);
      const Brute_force_optimum hinted =
          brute_force_optimum(problem.similarity_matrix(), row_shift, start);
      for (const Correspondence_solver solver : {dc, dp, dijkstra}) {
        const Vertex_correspondence c =
            compute_vertex_correspondence(source, target, with(solver, Vertex_pair{i, j}));
        BOOST_TEST(same_cost(c.cost, hinted.cost), label << " hint " << i << ":" << j);
        BOOST_TEST((c.start == Vertex_pair{i, j}));
        BOOST_TEST(legality_problem(c.pairs, source_ring.size(), target_ring.size()) == "", label);
        BOOST_TEST(c.cost >= oracle.cost - 1e-12);
      }
    }
  }
  BOOST_TEST(oracle.paths > 0u);
}

}  // namespace

BOOST_AUTO_TEST_SUITE(solvers)

BOOST_AUTO_TEST_CASE_TEMPLATE(match_brute_force_on_random_polygons, K, Kernels) {
  std::mt19937 random(2026);
  for (std::size_t m = 3; m <= 8; ++m) {
    for (std::size_t n = 3; n <= m; ++n) {
      const Ring a = random_star_polygon(m, random);
      const Ring b = random_star_polygon(n, random);
      const std::string label = std::to_string(m) + " vs " + std::to_string(n);
      check_against_brute_force<K>(a, b, label);        // m >= n
      if (m != n) check_against_brute_force<K>(b, a, label + " swapped");  // m < n
    }
  }
}

BOOST_AUTO_TEST_CASE_TEMPLATE(match_brute_force_on_regular_polygons, K, Kernels) {
  // Regular polygons tie everywhere: costs must still agree, and both
  // solvers must pick the same start (the smallest).
  for (std::size_t m = 3; m <= 8; ++m) {
    for (std::size_t n = 3; n <= m; ++n) {
      const Ring a = regular_polygon(m, 2.0);
      const Ring b = similarity_transform(regular_polygon(n), 0.5, 10.0, 3.0, -1.0);
      check_against_brute_force<K>(a, b, "regular " + std::to_string(m) + " vs " + std::to_string(n));
      const auto pa = to_polygon<K>(a), pb = to_polygon<K>(b);
      const Vertex_correspondence by_dc = compute_vertex_correspondence(pa, pb, with(dc));
      const Vertex_correspondence by_dp = compute_vertex_correspondence(pa, pb, with(dp));
      const Vertex_correspondence by_dijkstra = compute_vertex_correspondence(pa, pb, with(dijkstra));
      BOOST_TEST((by_dp.start == by_dijkstra.start));
      BOOST_TEST((by_dc.start == by_dijkstra.start));
      if (m == n) BOOST_TEST((by_dp.start == Vertex_pair{0, 0}));
    }
  }
}

BOOST_AUTO_TEST_CASE(agree_on_real_outlines) {
  const std::vector<std::pair<std::string, std::string>> pairs = {
      {"glyph_sans_E", "glyph_sans_F"},       {"glyph_sans_L", "glyph_sans_T"},
      {"glyph_sans_V", "glyph_sans_W"},       {"glyph_sans_M", "glyph_sans_N"},
      {"glyph_sans_E", "glyph_serif_E"},      {"state_colorado", "state_wyoming"},
      {"country_iceland_110m", "country_italy_110m"}, {"prim_square", "prim_triangle"}};
  for (const auto& [a, b] : pairs) {
    const auto source = load<Epick>(a);
    const auto target = load<Epick>(b);
    const Vertex_correspondence by_dc = compute_vertex_correspondence(source, target, with(dc));
    const Vertex_correspondence by_dp = compute_vertex_correspondence(source, target, with(dp));
    const Vertex_correspondence by_dijkstra =
        compute_vertex_correspondence(source, target, with(dijkstra));
    BOOST_TEST(same_cost(by_dp.cost, by_dijkstra.cost), a << " to " << b);
    BOOST_TEST(same_cost(by_dc.cost, by_dijkstra.cost), a << " to " << b);
    BOOST_TEST((by_dc.pairs == by_dp.pairs), a << " to " << b);
    BOOST_TEST(legality_problem(by_dc.pairs, source.size(), target.size()) == "");
    BOOST_TEST((by_dp.start == by_dijkstra.start), a << " to " << b);
    BOOST_TEST(legality_problem(by_dp.pairs, source.size(), target.size()) == "");
    BOOST_TEST(legality_problem(by_dijkstra.pairs, source.size(), target.size()) == "");
  }
}

BOOST_AUTO_TEST_CASE(with_a_hint_on_a_large_pair) {
  // The paper's cow to deer with one given pair (the noses).
  const auto cow = load<Epick>("icon_cow");
  const auto deer = load<Epick>("icon_deer");
  const Vertex_pair hint{0, 0};
  const Vertex_correspondence by_dp = compute_vertex_correspondence(cow, deer, with(dp, hint));
  const Vertex_correspondence by_dijkstra = compute_vertex_correspondence(cow, deer, with(dijkstra, hint));
  BOOST_TEST(same_cost(by_dp.cost, by_dijkstra.cost));
  BOOST_TEST((by_dp.start == hint));
  BOOST_TEST(legality_problem(by_dp.pairs, 248, 255) == "");
  const Vertex_correspondence free = compute_vertex_correspondence(cow, deer);
  BOOST_TEST(free.cost <= by_dp.cost + 1e-12);
}

BOOST_AUTO_TEST_SUITE_END()

// The all-starts solvers on raw weights, independent of geometry: random and
// tie-heavy ({0, 0.5, 1}) weights, m = n, m = n + 1, m >> n.
BOOST_AUTO_TEST_SUITE(solver_agreement)

namespace {

struct Weights {
  std::size_t m, n;
  std::vector<double> w;
  double operator()(std::size_t i, std::size_t j) const { return w[i * n + j]; }
};

Weights random_weights(std::size_t m, std::size_t n, bool ties, std::mt19937& random) {
  std::uniform_real_distribution<double> uniform(0, 1);
  std::uniform_int_distribution<int> level(0, 2);
  Weights w{m, n, {}};
  for (std::size_t k = 0; k < m * n; ++k) w.w.push_back(ties ? 0.5 * level(random) : uniform(random));
  return w;
}

double path_cost(const Weights& w, const internal::Cyclic_path& p) {
  double c = 0;
  for (std::size_t i = 0; i < w.m; ++i) c += w(i, p.column[i]);
  return c;
}

bool is_legal(const internal::Cyclic_path& p, std::size_t n) {
  std::size_t advance = 0;
  if (p.column[0] != p.start) return false;
  for (std::size_t i = 0; i < p.column.size(); ++i) {
    const std::size_t step = (p.column[(i + 1) % p.column.size()] + n - p.column[i]) % n;
    if (step > 1) return false;
    advance += step;
  }
  return advance == n || (n == 1 && advance == 0);
}

}  // namespace

BOOST_AUTO_TEST_CASE(divide_and_conquer_matches_one_band_per_start) {
  std::mt19937 random(17);
  const std::vector<std::pair<std::size_t, std::size_t>> sizes = {
      {5, 5}, {9, 9}, {40, 40}, {6, 5}, {41, 40}, {60, 7}, {120, 3}, {33, 17}, {80, 64}, {3, 3}, {200, 150}};
  for (const auto& [m, n] : sizes) {
    for (const bool ties : {false, true}) {
      const Weights w = random_weights(m, n, ties, random);
      std::vector<double> per_start(n);
      for (std::size_t s = 0; s < n; ++s) per_start[s] = internal::shortest_cyclic_path_dp(m, n, s, w, false).cost;
      std::vector<bool> seen(n, false);
      internal::all_starts_divide_and_conquer(m, n, w, [&](std::size_t s, double c, auto& path) {
        BOOST_TEST(std::abs(c - per_start[s]) <= 1e-9, m << "x" << n << " ties " << ties << " start " << s);
        const internal::Cyclic_path p = internal::to_cyclic_path(s, c, path.columns(), n);
        BOOST_TEST(is_legal(p, n));
        BOOST_TEST(std::abs(path_cost(w, p) - c) <= 1e-9);
        seen[s] = true;
      });
      BOOST_TEST(std::count(seen.begin(), seen.end(), true) == static_cast<long>(n));
      if (m <= 12) {
        // And the brute force over every legal complete path.
        double best = std::numeric_limits<double>::infinity();
        for (std::size_t s = 0; s < n; ++s) best = std::min(best, per_start[s]);
        double brute = std::numeric_limits<double>::infinity();
        for (std::size_t s = 0; s < n; ++s)
          for (unsigned mask = 0; mask < (1u << m); ++mask) {
            if (static_cast<std::size_t>(__builtin_popcount(mask)) != n) continue;
            double c = w(0, s);
            std::size_t column = s;
            for (std::size_t row = 1; row < m; ++row) {
              if (mask & (1u << (row - 1))) ++column;
              c += w(row, column % n);
            }
            brute = std::min(brute, c);
          }
        BOOST_TEST(std::abs(best - brute) <= 1e-12);
      }
    }
  }
}

BOOST_AUTO_TEST_CASE(row_kernels_agree_with_the_recurrence_bit_for_bit) {
  // Every kernel the run-time choice may pick, against the recurrence
  // written out: same values, same tie bits (ties from values in {0, 1, 2}).
  std::mt19937 random(31);
  std::uniform_int_distribution<int> level(0, 2);
  std::vector<internal::Band_row_kernel> band_kernels = {internal::band_row_portable};
  std::vector<internal::Lane_row_kernel<16>> lane_kernels = {internal::lane_row_portable<16>};
#if defined(FUZZYMORPH_HAS_AVX2_KERNELS)
  if (internal::has_avx2()) {
    band_kernels.push_back(internal::band_row_avx2);
    lane_kernels.push_back(internal::lane_row_avx2<16>);
  }
#endif
  BOOST_TEST_MESSAGE(band_kernels.size() << " band kernels checked");
  for (const std::size_t width : {1u, 2u, 3u, 5u, 63u, 64u, 65u, 130u}) {
    std::vector<double> previous(width + 1), weights(width), out(width);
    for (double& v : previous) v = level(random);
    for (double& v : weights) v = 0.5 * level(random);
    for (const auto kernel : band_kernels) {
      std::vector<std::uint64_t> bits((width + 63) / 64, ~std::uint64_t{0});
      kernel(previous.data(), previous.data() + 1, weights.data(), out.data(), bits.data(), width);
      for (std::size_t t = 0; t < width; ++t) {
        const double north_east = previous[t], east = previous[t + 1];
        BOOST_TEST(out[t] == std::min(north_east, east) + weights[t], "width " << width << " cell " << t);
        BOOST_TEST(((bits[t / 64] >> (t % 64)) & 1u) == (north_east <= east ? 1u : 0u), "width " << width << " cell " << t);
      }
    }
    std::vector<double> lanes_previous((width + 1) * 16), lanes_out(width * 16);
    for (double& v : lanes_previous) v = level(random);
    for (const auto kernel : lane_kernels) {
      kernel(lanes_previous.data() + 16, weights.data(), lanes_out.data(), width);
      for (std::size_t t = 0; t < width; ++t)
        for (std::size_t l = 0; l < 16; ++l)
          BOOST_TEST(lanes_out[t * 16 + l] ==
                         std::min(lanes_previous[t * 16 + l], lanes_previous[(t + 1) * 16 + l]) + weights[t],
                     "width " << width << " cell " << t << " lane " << l);
    }
  }
}

BOOST_AUTO_TEST_CASE(lanes_match_one_band_per_start_in_any_band) {
  // The multi-resolution search runs the lane solver in bands that need not
  // hold the starts' optimal paths (a path may be cut off): each lane must
  // still be that start's optimum inside the band, as one band per start
  // finds it, and the stored table must read back what was written.
  std::mt19937 random(29);
  for (const auto& [m, n] : std::vector<std::pair<std::size_t, std::size_t>>{{40, 40}, {57, 31}, {90, 80}, {33, 9}}) {
    for (const bool ties : {false, true}) {
      const Weights w = random_weights(m, n, ties, random);
      internal::Banded_value_table table(m, n);
      for (std::size_t i = 0; i < m; ++i)
        for (std::size_t j = 0; j < n; ++j) table(i, j) = w(i, j);
      for (std::size_t i = 0; i < m; ++i)
        for (std::size_t j = 0; j < n; ++j) BOOST_TEST(table(i, j) == w(i, j));
      // A row read across more than one wrap, as the widest search bands do.
      std::vector<double> row(3 * n);
      table.fill(m / 2, n / 2, n / 2 + 3 * n - 1, row.data(), [](double v) { return v; });
      for (std::size_t k = 0; k < 3 * n; ++k) BOOST_TEST(row[k] == w(m / 2, (n / 2 + k) % n));

      const internal::Callable_row_costs<Weights> rows{w, n};
      internal::Band_solver<internal::Callable_row_costs<Weights>> band(m, n, rows);
      internal::Lane_band_solver<internal::Callable_row_costs<Weights>> lanes(m, n, rows);
      constexpr std::size_t lane_count = internal::Lane_band_solver<internal::Callable_row_costs<Weights>>::lanes;
      for (const std::size_t radius : {std::size_t{1}, std::size_t{3}, std::size_t{9}}) {
        // A band of this radius around the lowest optimal path of start s0,
        // shifted so that starts below s0 stay non-negative.
        const std::size_t s0 = n + radius + n / 3;
        internal::Column_path centre, lower(m + 1), upper(m + 1), path;
        band.solve(s0, nullptr, nullptr, centre);
        for (std::size_t i = 0; i <= m; ++i) {
          lower[i] = centre[i] - static_cast<std::uint32_t>(radius);
          upper[i] = centre[i] + static_cast<std::uint32_t>(radius);
        }
        for (std::size_t first = s0 - radius; first <= s0 + radius; first += lane_count) {
          const std::size_t count = std::min(lane_count, s0 + radius + 1 - first);
          double cost[lane_count];
          lanes.solve(first, count, lower, upper, cost);
          for (std::size_t l = 0; l < count; ++l) {
            const double expected = band.solve(first + l, &lower, &upper, path);
            // The centre start's own optimal path is in its band: never a
            // comparison of two infinities.
            if (first + l == s0) BOOST_TEST(std::isfinite(expected));
            BOOST_TEST((cost[l] == expected || std::abs(cost[l] - expected) <= 1e-9),
                       m << "x" << n << " radius " << radius << " start " << first + l);
          }
        }
      }
    }
  }
}

BOOST_AUTO_TEST_CASE(multiresolution_is_legal_close_and_exact_below_its_base) {
  const std::vector<std::pair<std::string, std::string>> pairs = {
      {"icon_cow", "icon_deer"}, {"icon_chicken", "icon_rooster"}, {"icon_bison", "icon_cow"},
      {"country_italy_110m", "icon_cow"}, {"glyph_sans_E", "glyph_sans_F"}};
  for (const auto& [a, b] : pairs) {
    const auto source = load<Epick>(a);
    const auto target = load<Epick>(b);
    const Vertex_correspondence exact = compute_vertex_correspondence(source, target);
    // Small enough for its base: exactly the default solver.
    Correspondence_options options;
    options.solver = Correspondence_solver::multiresolution;
    const Vertex_correspondence whole = compute_vertex_correspondence(source, target, options);
    BOOST_TEST(same_cost(whole.cost, exact.cost), a << " to " << b);
    // Forced through two coarser levels.
    options.multiresolution_base = 64;
    const Vertex_correspondence approximate = compute_vertex_correspondence(source, target, options);
    BOOST_TEST(legality_problem(approximate.pairs, source.size(), target.size()) == "", a << " to " << b);
    BOOST_TEST(approximate.cost >= exact.cost - 1e-9, a << " to " << b);
    // The stated bound (doc/benchmarks.md): sim_p within 3 % of the exact
    // optimum even when forced through coarse levels this small.
    const double gap = (exact.similarity - approximate.similarity) / exact.similarity;
    BOOST_TEST_MESSAGE(a << " to " << b << ": multiresolution sim_p gap " << gap * 100 << " %");
    BOOST_TEST(gap <= 0.03, a << " to " << b << " gap " << gap);
    BOOST_TEST(polygon_similarity(source, target, approximate.pairs) == approximate.similarity, tt::tolerance(1e-12));
    // A band wider than the outlines leaves nothing out: exact again.
    options.multiresolution_radius = 2 * std::max(source.size(), target.size());
    const Vertex_correspondence covered = compute_vertex_correspondence(source, target, options);
    BOOST_TEST(same_cost(covered.cost, exact.cost), a << " to " << b << ": " << covered.cost << " vs " << exact.cost);
  }
  Correspondence_options bad;
  bad.solver = Correspondence_solver::multiresolution;
  bad.multiresolution_radius = 0;
  BOOST_CHECK_THROW(compute_vertex_correspondence(load<Epick>("icon_cow"), load<Epick>("icon_deer"), bad),
                    Invalid_argument_error);
  bad.multiresolution_radius = 8;
  bad.multiresolution_candidates = 0;
  BOOST_CHECK_THROW(compute_vertex_correspondence(load<Epick>("icon_cow"), load<Epick>("icon_deer"), bad),
                    Invalid_argument_error);
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(invariance)

BOOST_AUTO_TEST_CASE_TEMPLATE(to_scaling_rotation_and_translation_of_either_input, K, Kernels) {
  const std::vector<std::pair<std::string, std::string>> shape_pairs = {
      {"glyph_sans_E", "glyph_sans_F"}, {"glyph_sans_L", "glyph_sans_T"},
      {"glyph_sans_V", "glyph_sans_W"}, {"icon_cow", "icon_deer"}};
  struct Motion {
    double scale, degrees, dx, dy;
  };
  const std::vector<Motion> motions = {{1.0, 0.0, 1234.5, -987.0}, {0.001, 0.0, 0.0, 0.0},
                                       {250.0, 0.0, 0.0, 0.0},     {1.0, 33.0, 0.0, 0.0},
                                       {1.0, -170.0, 0.0, 0.0},    {6.5, 71.0, -3e4, 2e4},
                                       // Far from the origin, and tiny: see doc/robustness.md.
                                       {1.0, 0.0, 1e12, -1e12},    {1e-9, 0.0, 0.0, 0.0}};
  for (const auto& [a, b] : shape_pairs) {
    const Ring ra = load_ring(a), rb = load_ring(b);
    const Vertex_correspondence reference =
        compute_vertex_correspondence(to_polygon<K>(ra), to_polygon<K>(rb));
    for (const Motion& t : motions) {
      const Ring ta = similarity_transform(ra, t.scale, t.degrees, t.dx, t.dy);
      const Ring tb = similarity_transform(rb, t.scale, -t.degrees, -t.dy, t.dx);
      for (int which = 0; which < 2; ++which) {
        const Vertex_correspondence moved = compute_vertex_correspondence(
            to_polygon<K>(which == 0 ? ta : ra), to_polygon<K>(which == 0 ? rb : tb));
        // Coordinates near 1e12 are multiples of 1.2e-4: the moved input itself
        // differs from the exact motion by that rounding (doc/robustness.md).
        const double tolerance = std::abs(t.dx) >= 1e12 ? 1e-5 : 1e-9;
        BOOST_TEST(moved.cost == reference.cost, a << " to " << b << tt::tolerance(tolerance));
        BOOST_TEST((moved.pairs == reference.pairs), a << " to " << b << " motion " << t.scale
                                                        << " " << t.degrees << " input " << which);
      }
    }
  }
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(degenerate_outlines)

BOOST_AUTO_TEST_CASE_TEMPLATE(exact_straight_angles_pair_corners_with_corners, K, Kernels) {
  // A 4 x 2 rectangle with a vertex in the middle of each side (exact
  // 180-degree angles) against a plain rectangle of the same proportions:
  // corners go to their own corners (sim_t 1; the neighbouring corner has the
  // inverse edge ratio and scores 0.7).
  const Ring with_midpoints = {{0, 0}, {2, 0}, {4, 0}, {4, 1}, {4, 2}, {2, 2}, {0, 2}, {0, 1}};
  const Ring rectangle = {{5, 5}, {13, 5}, {13, 9}, {5, 9}};
  for (const Correspondence_solver solver : {dc, dp, dijkstra}) {
    const Vertex_correspondence c = compute_vertex_correspondence(
        to_polygon<K>(with_midpoints), to_polygon<K>(rectangle), with(solver));
    BOOST_TEST(legality_problem(c.pairs, 8, 4) == "");
    for (const Vertex_pair& p : c.pairs)
      if (p.source % 2 == 0) BOOST_TEST(p.target == p.source / 2, "corner " << p.source);
    // A straight angle with edges 2, 2 against a corner with edges 4, 8:
    // 0.5 (1 - |2*8 - 4*2| / (2*8 + 4*2)) + 0.5 (1 - 90/360).
    const double straight = 0.5 * (2.0 / 3.0) + 0.5 * 0.75;
    BOOST_TEST(c.similarity == (4 * 1.0 + 4 * straight) / 8, tt::tolerance(1e-12));
  }
}

BOOST_AUTO_TEST_CASE_TEMPLATE(runs_of_collinear_vertices_spikes_and_short_edges, K, Kernels) {
  const std::vector<Ring> rings = {
      {{0, 0}, {1, 0}, {2, 0}, {3, 0}, {4, 0}, {4, 1}, {0, 1}},         // collinear run
      {{0, 0}, {10, 0}, {10, 1}, {5, 1}, {5.0001, 9}, {4.9999, 1}, {0, 1}},  // spike near 0 deg
      {{0, 0}, {10, 0}, {10, 4}, {5, 4}, {5.0001, 0.5}, {4.9999, 4}, {0, 4}},  // slit near 360
      {{0, 0}, {1, 0}, {1, 1e-9}, {1, 1}, {0, 1}},                      // very short edge
  };
  const Ring hexagon = regular_polygon(6, 3.0);
  const Ring triangle = {{0, 0}, {2, 0}, {0, 1}};
  for (const Ring& ring : rings) {
    for (const Ring& other : {hexagon, triangle}) {
      for (const bool flip : {false, true}) {
        const Ring& a = flip ? other : ring;
        const Ring& b = flip ? ring : other;
        const auto pa = to_polygon<K>(a), pb = to_polygon<K>(b);
        const Vertex_correspondence by_dp = compute_vertex_correspondence(pa, pb, with(dp));
        const Vertex_correspondence by_dc = compute_vertex_correspondence(pa, pb, with(dc));
        const Vertex_correspondence by_dijkstra = compute_vertex_correspondence(pa, pb, with(dijkstra));
        BOOST_TEST(same_cost(by_dp.cost, by_dijkstra.cost));
        BOOST_TEST(same_cost(by_dc.cost, by_dijkstra.cost));
        BOOST_TEST(legality_problem(by_dp.pairs, a.size(), b.size()) == "");
        BOOST_TEST(by_dp.similarity >= 0.0);
        BOOST_TEST(by_dp.similarity <= 1.0);
        if (a.size() <= 8 && b.size() <= 8) {
          const Fuzzy_correspondence_2<K> problem(pa, pb);
          BOOST_TEST(same_cost(by_dp.cost, brute_force_optimum(problem.similarity_matrix()).cost));
        }
      }
    }
  }
}

BOOST_AUTO_TEST_CASE_TEMPLATE(clockwise_input_gives_the_same_correspondence, K, Kernels) {
  const Ring e = load_ring("glyph_sans_E"), f = load_ring("glyph_sans_F");
  const Vertex_correspondence reference = compute_vertex_correspondence(to_polygon<K>(e), to_polygon<K>(f));
  const Vertex_correspondence from_cw =
      compute_vertex_correspondence(to_polygon<K>(reversed(e)), to_polygon<K>(reversed(f)));
  BOOST_TEST(same_cost(from_cw.cost, reference.cost));
  // Input index k of a reversed ring is vertex (n - k) % n of the original.
  std::set<std::pair<std::size_t, std::size_t>> expected, got;
  for (const Vertex_pair& p : reference.pairs) expected.insert({p.source, p.target});
  for (const Vertex_pair& p : from_cw.pairs) got.insert({(12 - p.source) % 12, (10 - p.target) % 10});
  BOOST_TEST((got == expected));
}

BOOST_AUTO_TEST_CASE_TEMPLATE(duplicate_and_closing_vertices_change_nothing, K, Kernels) {
  const Ring e = load_ring("glyph_sans_E"), f = load_ring("glyph_sans_F");
  // Repeat vertex 4 of E, and add a closing point.
  Ring e_dup = e;
  e_dup.insert(e_dup.begin() + 5, e[4]);
  e_dup.push_back(e[0]);
  const Vertex_correspondence reference = compute_vertex_correspondence(to_polygon<K>(e), to_polygon<K>(f));
  const Vertex_correspondence dup = compute_vertex_correspondence(to_polygon<K>(e_dup), to_polygon<K>(f));
  BOOST_TEST(same_cost(dup.cost, reference.cost));
  BOOST_TEST(dup.source_vertices == 12u);
  BOOST_TEST_REQUIRE(dup.pairs.size() == reference.pairs.size());
  for (std::size_t k = 0; k < dup.pairs.size(); ++k) {
    const std::size_t source = dup.pairs[k].source;
    BOOST_TEST((source > 4 ? source - 1 : source) == reference.pairs[k].source);
    BOOST_TEST(dup.pairs[k].target == reference.pairs[k].target);
  }
  // A hint may name the dropped duplicate: it means the vertex it repeats.
  Correspondence_options options;
  options.hint = Vertex_pair{5, 2};
  const Vertex_correspondence hinted = compute_vertex_correspondence(to_polygon<K>(e_dup), to_polygon<K>(f), options);
  BOOST_TEST((hinted.start == Vertex_pair{4, 2}));
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(reference_cases)

// E (12 vertices) to F (10 vertices), DejaVu Sans, fully automatic.
// Drawn and checked (doc/figures/correspondence_E_to_F.svg, made by the
// command in doc/correspondence.md): the middle arm,
// the top arm and the inner corners of E go to their counterparts in F; E's
// bottom arm (1, 2, 3) folds onto F's foot (0, 1, 2); E's bottom-left corner
// 0 goes with the top-left corner 11 to F's top-left corner 9. That last pair
// is what sim_t prefers: it compares angles and edge ratios only, and E0's
// edge ratio is closer to F9's than to F0's. sim_p = 0.9375 here against
// 0.9294 for the pairing through (0, 0).
BOOST_AUTO_TEST_CASE_TEMPLATE(e_to_f_matches_the_checked_drawing, K, Kernels) {
  const auto e = load<K>("glyph_sans_E");
  const auto f = load<K>("glyph_sans_F");
  const std::vector<Vertex_pair> expected = {{0, 9}, {1, 0}, {2, 1}, {3, 2}, {4, 2},  {5, 3},
                                             {6, 4}, {7, 5}, {8, 6}, {9, 7}, {10, 8}, {11, 9}};
  for (const Correspondence_solver solver : {dc, dp, dijkstra}) {
    const Vertex_correspondence c = compute_vertex_correspondence(e, f, with(solver));
    BOOST_TEST(legality_problem(c.pairs, 12, 10) == "");
    BOOST_TEST((c.pairs == expected));
    BOOST_TEST(c.similarity == 0.9374865841941467, tt::tolerance(1e-9));
    BOOST_TEST(c.source_vertices == 12u);
    BOOST_TEST(c.target_vertices == 10u);
  }
  // Seen from F, the same correspondence.
  const Vertex_correspondence back = compute_vertex_correspondence(f, e);
  std::set<std::pair<std::size_t, std::size_t>> forward, backward;
  for (const Vertex_pair& p : expected) forward.insert({p.source, p.target});
  for (const Vertex_pair& p : back.pairs) backward.insert({p.target, p.source});
  BOOST_TEST((forward == backward));
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(bad_arguments)

BOOST_AUTO_TEST_CASE(slow_solvers_are_refused_beyond_their_work_limit_naming_the_fast_one) {
  // The dynamic program and the Dijkstra reference over all starts grow as
  // m^2 n and m n^2 log: beyond their limits they fail at once, naming the
  // divide and conquer solver, which then gives the optimum.
  const auto a = to_polygon<Epick>(load_ring("icon_cow")), b = to_polygon<Epick>(load_ring("icon_deer"));
  Correspondence_options options;
  options.max_dynamic_programming_cells = 1e5;
  options.max_dijkstra_nodes = 1e5;
  for (const auto solver : {Correspondence_solver::dynamic_programming, Correspondence_solver::dijkstra}) {
    options.solver = solver;
    try {
      compute_vertex_correspondence(a, b, options);
      BOOST_FAIL("no error beyond the work limit");
    } catch (const Invalid_argument_error& e) {
      const std::string message = e.what();
      BOOST_TEST(message.find("--solver dc") != std::string::npos, message);
      BOOST_TEST(message.find("the limit is 1e+05") != std::string::npos, message);
      BOOST_TEST(message.find("248 starts") != std::string::npos, message);
    }
  }
  options.solver = Correspondence_solver::divide_and_conquer;
  BOOST_TEST(compute_vertex_correspondence(a, b, options).pairs.size() >= 255u);
  // Within the limits (the defaults) the slow solvers run as before.
  const auto e = to_polygon<Epick>(load_ring("glyph_sans_E")), f = to_polygon<Epick>(load_ring("glyph_sans_F"));
  for (const auto solver : {Correspondence_solver::dynamic_programming, Correspondence_solver::dijkstra}) {
    Correspondence_options defaults;
    defaults.solver = solver;
    BOOST_TEST(compute_vertex_correspondence(e, f, defaults).pairs.size() == 12u);
  }
}

BOOST_AUTO_TEST_CASE(a_million_vertices_fail_fast_naming_the_solver_to_use) {
  // The exact search would take days here; the limit turns it into an
  // immediate error that says what to do.
  Ring big;
  for (std::size_t k = 0; k < 1000000; ++k) {
    const double a = 2 * M_PI * static_cast<double>(k) / 1e6;
    const double r = 1000 * (1 + 0.2 * std::sin(7 * a));
    big.push_back({r * std::cos(a), r * std::sin(a)});
  }
  const Ring small = regular_polygon(2000, 900.0);
  const Fuzzy_correspondence_2<Epick> problem(to_polygon<Epick>(big), to_polygon<Epick>(small));
  for (auto solver : {Correspondence_solver::divide_and_conquer, Correspondence_solver::dynamic_programming}) {
    try {
      problem.solve(std::nullopt, solver);
      BOOST_FAIL("no error for 1e6 x 2000 vertices");
    } catch (const Invalid_argument_error& e) {
      BOOST_TEST(std::string(e.what()).find("--solver multires") != std::string::npos, e.what());
    }
  }
  BOOST_CHECK_THROW(problem.solve(Vertex_pair{0, 0}, Correspondence_solver::dynamic_programming),
                    Invalid_argument_error);
  // The limit is an option; the multi-resolution solver is not bound by it.
  Correspondence_options options;
  options.max_exact_pairs = 100;
  const auto a = to_polygon<Epick>(load_ring("glyph_sans_E")), b = to_polygon<Epick>(load_ring("glyph_sans_F"));
  BOOST_CHECK_THROW(compute_vertex_correspondence(a, b, options), Invalid_argument_error);
  options.solver = Correspondence_solver::multiresolution;
  BOOST_TEST(compute_vertex_correspondence(a, b, options).pairs.size() == 12u);
}

BOOST_AUTO_TEST_CASE(are_rejected_with_the_reason) {
  const auto e = load<Epick>("glyph_sans_E");
  const auto f = load<Epick>("glyph_sans_F");
  Correspondence_options options;
  options.hint = Vertex_pair{12, 0};
  BOOST_CHECK_EXCEPTION(compute_vertex_correspondence(e, f, options), Invalid_argument_error,
                        [](const Invalid_argument_error& x) {
                          return std::string(x.what()).find("source vertex 12 is out of range") != std::string::npos;
                        });
  options.hint = Vertex_pair{0, 10};
  BOOST_CHECK_THROW(compute_vertex_correspondence(e, f, options), Invalid_argument_error);
  options.hint.reset();
  options.weights = {0.9, 0.9};
  BOOST_CHECK_THROW(compute_vertex_correspondence(e, f, options), Invalid_argument_error);

  CGAL::Polygon_2<Epick> bow_tie;
  for (auto [x, y] : {std::pair{0.0, 0.0}, {2.0, 2.0}, {2.0, 0.0}, {0.0, 2.0}}) bow_tie.push_back({x, y});
  BOOST_CHECK_EXCEPTION(compute_vertex_correspondence(e, bow_tie), Invalid_outline_error,
                        [](const Invalid_outline_error& x) {
                          return std::string(x.what()).rfind("target: the ring is not simple", 0) == 0 &&
                                 x.defect() == Outline_defect::not_simple;
                        });
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(kernel_agreement)

// Every pair of outlines in test/data that the shared pairs.tsv names (and
// the two 1:110m countries): the filtered, the lazy exact and the exact
// rational kernel give the same correspondence, because every decision they
// take (orientation, simplicity) is an exact predicate and every measure
// (angles, lengths) is rounded to double once. The plain double kernel is
// checked too.
BOOST_AUTO_TEST_CASE(epick_epeck_and_exact_rationals_give_the_same_correspondence) {
  const std::vector<std::pair<std::string, std::string>> pairs = {
      {"glyph_sans_E", "glyph_sans_F"},   {"glyph_sans_L", "glyph_sans_T"},   {"glyph_sans_V", "glyph_sans_W"},
      {"glyph_sans_M", "glyph_sans_N"},   {"glyph_sans_E", "glyph_serif_E"},  {"icon_cow", "icon_deer"},
      {"icon_chicken", "icon_rooster"},   {"icon_bison", "icon_cow"},         {"prim_square", "prim_triangle"},
      {"prim_star5", "prim_pentagon"},    {"state_colorado", "state_wyoming"}, {"prim_hexagon", "prim_pentagon"},
      {"country_italy_110m", "country_iceland_110m"}};
  for (const auto& [a, b] : pairs) {
    const Ring ra = load_ring(a), rb = load_ring(b);
    const Vertex_correspondence epick = compute_vertex_correspondence(to_polygon<Epick>(ra), to_polygon<Epick>(rb));
    const Vertex_correspondence epeck = compute_vertex_correspondence(to_polygon<Epeck>(ra), to_polygon<Epeck>(rb));
    const Vertex_correspondence rational =
        compute_vertex_correspondence(to_polygon<Cartesian_rational>(ra), to_polygon<Cartesian_rational>(rb));
    const Vertex_correspondence plain =
        compute_vertex_correspondence(to_polygon<Cartesian_double>(ra), to_polygon<Cartesian_double>(rb));
    BOOST_TEST(epick.pairs.size() > 0u);
    BOOST_TEST((epeck.pairs == epick.pairs), a << " to " << b << ": Epeck");
    BOOST_TEST((rational.pairs == epick.pairs), a << " to " << b << ": exact rational");
    BOOST_TEST((plain.pairs == epick.pairs), a << " to " << b << ": Simple_cartesian<double>");
    // The exact kernels round a difference of coordinates once, Epick rounds
    // each coordinate's difference in double: the last bits of sim_t differ.
    BOOST_TEST(epeck.cost == epick.cost, tt::tolerance(1e-12));
    BOOST_TEST(rational.cost == epick.cost, tt::tolerance(1e-12));
  }
}

BOOST_AUTO_TEST_SUITE_END()

// The physical correspondence (Sederberg and Greenwood 1992): the least work
// against an independent brute force over every legal cyclic path, similar
// copies, legality on the test data, bad input.
BOOST_AUTO_TEST_SUITE(physical_correspondence)

namespace {

// The suite's name hides the function: call it qualified.
template <class K>
Vertex_correspondence least_work(const CGAL::Polygon_2<K>& source, const CGAL::Polygon_2<K>& target,
                                 const Physical_work_weights& weights = {},
                                 const std::optional<Vertex_pair>& hint = std::nullopt) {
  return fuzzymorph::physical_correspondence(source, target, weights, hint);
}

/// Works agree within 1e-9 relative (or are both zero up to rounding).
bool same_work(double a, double b) { return std::abs(a - b) <= 1e-9 * std::max(std::abs(a), std::abs(b)) + 1e-15; }

/// The model of physical_correspondence.h written out plainly, on rings that
/// are counter-clockwise without duplicates (their input order is the
/// normalized order): per vertex, the length of the edge arriving at it over
/// the perimeter, and its turning angle in (-pi, pi].
struct Wire {
  std::vector<double> edge, turn;
  Ring points;  // for the displacement work
  double perimeter = 0;
};

Wire wire(const Ring& ring) {
  const std::size_t n = ring.size();
  Wire w;
  w.points = ring;
  double perimeter = 0;
  for (std::size_t k = 0; k < n; ++k) {
    const auto& a = ring[(k + n - 1) % n];
    const auto& b = ring[k];
    const auto& c = ring[(k + 1) % n];
    const double ux = b[0] - a[0], uy = b[1] - a[1], vx = c[0] - b[0], vy = c[1] - b[1];
    w.edge.push_back(std::sqrt(ux * ux + uy * uy));
    w.turn.push_back(std::atan2(ux * vy - uy * vx, ux * vx + uy * vy));
    perimeter += w.edge.back();
  }
  for (double& e : w.edge) e /= perimeter;
  // The displacement work's frame: area centroid at the origin, unit area.
  double area = 0, cx = 0, cy = 0;
  for (std::size_t k = 0; k < n; ++k) {
    const auto& p = ring[k];
    const auto& q = ring[(k + 1) % n];
    const double cross = p[0] * q[1] - q[0] * p[1];
    area += cross / 2, cx += (p[0] + q[0]) * cross / 6, cy += (p[1] + q[1]) * cross / 6;
  }
  const double unit = 1 / std::sqrt(std::abs(area));
  for (auto& p : w.points) p = {(p[0] - cx / area) * unit, (p[1] - cy / area) * unit};
  w.perimeter = perimeter * unit;
  return w;
}

/// (larger vertex, smaller vertex) for each pair of a cyclic path.
using Wire_path = std::vector<std::pair<std::size_t, std::size_t>>;

/// The work of a legal cyclic path: for each step, into pair (i, j) from a
/// pair with smaller vertex j_before, the larger edge arriving at i against
/// the smaller edge arriving at j (or nothing when j == j_before), the turn
/// at i against the turn at j (or 0 when j == j_before), and the squared
/// distance from vertex i to vertex j over the squared mean perimeter.
double work_of(const Wire& big, const Wire& small, const Wire_path& path, const Physical_work_weights& w) {
  double total = 0;
  const double ell = (big.perimeter + small.perimeter) / 2;
  for (std::size_t k = 0; k < path.size(); ++k) {
    const std::size_t j_before = path[k].second;
    const auto [i, j] = path[(k + 1) % path.size()];
    const bool moved = j != j_before;
    const double l0 = big.edge[i], l1 = moved ? small.edge[j] : 0.0;
    const double t0 = big.turn[i], t1 = moved ? small.turn[j] : 0.0;
    if (l0 > 0 || l1 > 0)
      total += w.stretching * (l1 - l0) * (l1 - l0) /
               ((1 - w.stretch_blend) * std::min(l0, l1) + w.stretch_blend * std::max(l0, l1));
    const double dtheta = std::abs(t1 - t0);
    const double dtheta_star = t0 * t1 < 0 ? dtheta : 0.0;
    total += w.bending * std::pow(dtheta + w.sign_change * dtheta_star, 2);
    const double dx = big.points[i][0] - small.points[j][0], dy = big.points[i][1] - small.points[j][1];
    total += w.displacement * (dx * dx + dy * dy) / (ell * ell);
  }
  return total;
}

struct Least_work {
  double work = std::numeric_limits<double>::infinity();
  std::size_t paths = 0;
};

/// Every legal cyclic path whose pair 0 is (first_row, s), s = only_start or
/// every smaller vertex: bit k of the mask set when step k -> k + 1 (the last
/// one closing the cycle) is north-east, exactly N bits set.
Least_work brute_force_least_work(const Wire& big, const Wire& small, const Physical_work_weights& w,
                                  std::size_t first_row = 0, long only_start = -1) {
  const std::size_t m = big.edge.size(), n = small.edge.size();
  Least_work best;
  for (std::size_t s = 0; s < n; ++s) {
    if (only_start >= 0 && s != static_cast<std::size_t>(only_start)) continue;
    for (unsigned mask = 0; mask < (1u << m); ++mask) {
      if (static_cast<std::size_t>(__builtin_popcount(mask)) != n) continue;
      Wire_path path;
      std::size_t c = 0;
      for (std::size_t k = 0; k < m; ++k) {
        path.push_back({(first_row + k) % m, (s + c) % n});
        if (mask & (1u << k)) ++c;
      }
      ++best.paths;
      best.work = std::min(best.work, work_of(big, small, path, w));
    }
  }
  return best;
}

/// Checks every start and every hint against the brute force; returns the
/// number of brute-force searches made.
template <class K>
std::size_t check_least_work(const Ring& source_ring, const Ring& target_ring, const Physical_work_weights& w,
                             const std::string& label) {
  const auto source = to_polygon<K>(source_ring);
  const auto target = to_polygon<K>(target_ring);
  const bool swapped = source_ring.size() < target_ring.size();
  const Wire big = wire(swapped ? target_ring : source_ring);
  const Wire small = wire(swapped ? source_ring : target_ring);
  const auto as_wire_path = [&](const Vertex_correspondence& c) {
    Wire_path path;
    for (const Vertex_pair& p : c.pairs) path.push_back(swapped ? std::pair{p.target, p.source} : std::pair{p.source, p.target});
    return path;
  };

  const Least_work best = brute_force_least_work(big, small, w);
  BOOST_TEST(best.paths > 0u);
  const Vertex_correspondence c = least_work(source, target, w);
  BOOST_TEST(same_work(c.cost, best.work), label << ": " << c.cost << " vs brute force " << best.work);
  BOOST_TEST(legality_problem(c.pairs, source_ring.size(), target_ring.size()) == "", label);
  BOOST_TEST(same_work(work_of(big, small, as_wire_path(c), w), best.work), label << ": the path's own work");
  BOOST_TEST((c.pairs.front() == c.start));
  BOOST_TEST((swapped ? c.start.target : c.start.source) == 0u);
  BOOST_TEST(c.similarity == polygon_similarity(source, target, c.pairs), tt::tolerance(1e-12));
  std::size_t searches = 1;
  for (std::size_t i = 0; i < source_ring.size(); ++i) {
    for (std::size_t j = 0; j < target_ring.size(); ++j) {
      const Least_work hinted = brute_force_least_work(big, small, w, swapped ? j : i, static_cast<long>(swapped ? i : j));
      ++searches;
      const Vertex_correspondence h = least_work(source, target, w, Vertex_pair{i, j});
      BOOST_TEST(same_work(h.cost, hinted.work), label << " hint " << i << ":" << j);
      BOOST_TEST((h.start == Vertex_pair{i, j}), label << " hint " << i << ":" << j);
      BOOST_TEST(legality_problem(h.pairs, source_ring.size(), target_ring.size()) == "", label);
      BOOST_TEST(same_work(work_of(big, small, as_wire_path(h), w), hinted.work), label << " hint " << i << ":" << j);
      BOOST_TEST(h.cost >= best.work * (1 - 1e-9) - 1e-15, label << " hint " << i << ":" << j);
    }
  }
  return searches;
}

}  // namespace

BOOST_AUTO_TEST_CASE_TEMPLATE(equals_the_brute_force_on_small_polygons, K, Kernels) {
  std::mt19937 random(1992);
  // With displacement too: weak, and as strong as the positional mode's
  // (which the bounds of the search over the starts cut hardest).
  const std::vector<Physical_work_weights> weight_sets = {{},
                                                          {2.0, 0.5, 0.25, 3.0},
                                                          {1.0, 4.0, 1.0, 0.0},
                                                          {1.0, 1.0, 0.5, 10.0, 20.0},
                                                          {1.0, 1.0, 0.5, 10.0, positional_displacement_weight}};
  std::size_t searches = 0;
  for (std::size_t m = 3; m <= 7; ++m) {
    for (std::size_t n = 3; n <= m; ++n) {
      const Ring a = random_star_polygon(m, random);
      const Ring b = random_star_polygon(n, random);
      // Regular polygons tie everywhere: the work must still be the least.
      const Ring ra = regular_polygon(m, 2.0);
      const Ring rb = similarity_transform(regular_polygon(n), 0.5, 10.0, 3.0, -1.0);
      const std::string label = std::to_string(m) + " vs " + std::to_string(n);
      for (const Physical_work_weights& w : weight_sets) {
        searches += check_least_work<K>(a, b, w, label);  // m >= n
        searches += check_least_work<K>(ra, rb, w, "regular " + label);
        if (m != n) {
          searches += check_least_work<K>(b, a, w, label + " swapped");  // m < n
          searches += check_least_work<K>(rb, ra, w, "regular " + label + " swapped");
        }
      }
    }
  }
  BOOST_TEST_MESSAGE("physical correspondence: " << searches << " brute-force searches");
  BOOST_TEST(searches > 1000u);
}

BOOST_AUTO_TEST_CASE_TEMPLATE(a_similar_copy_costs_no_work_and_maps_each_vertex_to_its_image, K, Kernels) {
  std::mt19937 random(7);
  const std::vector<Ring> rings = {random_star_polygon(5, random), random_star_polygon(9, random),
                                   random_star_polygon(16, random), load_ring("glyph_sans_E"), load_ring("icon_cow")};
  for (const Ring& ring : rings) {
    const std::size_t n = ring.size();
    const std::string label = std::to_string(n) + " vertices";
    for (const std::size_t shift : {std::size_t{0}, std::size_t{1}, n / 2 + 1}) {
      // Target input j is the moved source vertex (j + shift) % n.
      const Ring copy = cyclic_shift(similarity_transform(ring, 3.5, 33.0, 100.0, -40.0), shift);
      const auto source = to_polygon<K>(ring), target = to_polygon<K>(copy);
      const Vertex_correspondence c = least_work(source, target);
      BOOST_TEST(c.cost <= 1e-12, label << " shift " << shift << ": work " << c.cost);
      BOOST_TEST_REQUIRE(c.pairs.size() == n);
      for (std::size_t i = 0; i < n; ++i)
        BOOST_TEST((c.pairs[i] == Vertex_pair{i, (i + n - shift) % n}), label << " shift " << shift << " pair " << i);
      BOOST_TEST(c.similarity == 1.0, tt::tolerance(1e-9));
      // Seen from the copy, and through the known pair: the same.
      const Vertex_correspondence back = least_work(target, source);
      BOOST_TEST(back.cost <= 1e-12);
      for (std::size_t j = 0; j < n; ++j) BOOST_TEST((back.pairs[j] == Vertex_pair{j, (j + shift) % n}));
      const Vertex_correspondence hinted = least_work(source, target, {}, Vertex_pair{2, (2 + n - shift) % n});
      BOOST_TEST(hinted.cost <= 1e-12);
      BOOST_TEST((hinted.start == Vertex_pair{2, (2 + n - shift) % n}));
      // Any other pairing does work.
      const Vertex_correspondence wrong = least_work(source, target, {}, Vertex_pair{0, (n - shift + 1) % n});
      BOOST_TEST(wrong.cost > 1e-6, label << " shift " << shift << ": wrong pairing costs " << wrong.cost);
    }
    // A clockwise copy: input k of the reversed ring is vertex (n - k) % n.
    const Vertex_correspondence from_cw =
        least_work(to_polygon<K>(ring), to_polygon<K>(reversed(similarity_transform(ring, 0.01, -120.0, 5.0, 5.0))));
    BOOST_TEST(from_cw.cost <= 1e-12, label << " clockwise copy: work " << from_cw.cost);
    for (std::size_t i = 0; i < n; ++i) BOOST_TEST((from_cw.pairs[i] == Vertex_pair{i, (n - i) % n}));
  }
}

BOOST_AUTO_TEST_CASE_TEMPLATE(is_a_legal_correspondence_on_the_test_data, K, Kernels) {
  const std::vector<std::pair<std::string, std::string>> pairs = {
      {"glyph_sans_E", "glyph_sans_F"},  {"glyph_sans_L", "glyph_sans_T"},   {"glyph_sans_V", "glyph_sans_W"},
      {"glyph_sans_M", "glyph_sans_N"},  {"glyph_sans_E", "glyph_serif_E"},  {"state_colorado", "state_wyoming"},
      {"prim_square", "prim_triangle"},  {"prim_star5", "prim_pentagon"},    {"country_iceland_110m", "country_italy_110m"},
      {"icon_cow", "icon_deer"},         {"icon_chicken", "icon_rooster"},   {"icon_bison", "icon_cow"}};
  for (const auto& [a, b] : pairs) {
    const Ring ra = load_ring(a), rb = load_ring(b);
    const auto source = to_polygon<K>(ra), target = to_polygon<K>(rb);
    const std::size_t m = std::max(ra.size(), rb.size());
    const Vertex_correspondence c = least_work(source, target);
    BOOST_TEST(legality_problem(c.pairs, ra.size(), rb.size()) == "", a << " to " << b);
    BOOST_TEST(c.pairs.size() == m);
    BOOST_TEST((c.pairs.front() == c.start));
    BOOST_TEST(c.source_vertices == ra.size());
    BOOST_TEST(c.target_vertices == rb.size());
    BOOST_TEST((std::isfinite(c.cost) && c.cost > 0), a << " to " << b << ": work " << c.cost);
    BOOST_TEST(c.similarity == polygon_similarity(source, target, c.pairs), tt::tolerance(1e-12));
    // Every kernel: the same correspondence, to the last bit.
    const Vertex_correspondence epick = least_work(to_polygon<Epick>(ra), to_polygon<Epick>(rb));
    BOOST_TEST((c.pairs == epick.pairs), a << " to " << b);
    BOOST_TEST(c.cost == epick.cost, a << " to " << b);
    // Swapping source and target keeps the roles: the same work and pairs.
    const Vertex_correspondence back = least_work(target, source);
    BOOST_TEST(same_work(back.cost, c.cost), a << " to " << b);
    BOOST_TEST(legality_problem(back.pairs, rb.size(), ra.size()) == "", b << " to " << a);
    if (ra.size() != rb.size()) {
      std::set<std::pair<std::size_t, std::size_t>> forward, backward;
      for (const Vertex_pair& p : c.pairs) forward.insert({p.source, p.target});
      for (const Vertex_pair& p : back.pairs) backward.insert({p.target, p.source});
      BOOST_TEST((forward == backward), a << " to " << b);
    }
    // Through a known pair: that pair first, never less work.
    const Vertex_pair hint{ra.size() / 2, rb.size() / 3};
    const Vertex_correspondence hinted = least_work(source, target, {}, hint);
    BOOST_TEST((hinted.start == hint), a << " to " << b);
    BOOST_TEST(legality_problem(hinted.pairs, ra.size(), rb.size()) == "", a << " to " << b << " through a pair");
    BOOST_TEST(hinted.cost >= c.cost * (1 - 1e-12), a << " to " << b);
  }
}

namespace {

Physical_work_weights positional() {
  Physical_work_weights w;
  w.displacement = positional_displacement_weight;
  return w;
}

/// Every edge split at its midpoint: input vertex i of `ring` is vertex 2i.
Ring densified(const Ring& ring) {
  Ring out;
  for (std::size_t i = 0; i < ring.size(); ++i) {
    const auto& a = ring[i];
    const auto& b = ring[(i + 1) % ring.size()];
    out.push_back(a);
    out.push_back({(a[0] + b[0]) / 2, (a[1] + b[1]) / 2});
  }
  return out;
}

double bounding_diagonal(const Ring& ring) {
  double x0 = ring[0][0], x1 = x0, y0 = ring[0][1], y1 = y0;
  for (const auto& p : ring) x0 = std::min(x0, p[0]), x1 = std::max(x1, p[0]), y0 = std::min(y0, p[1]), y1 = std::max(y1, p[1]);
  return std::hypot(x1 - x0, y1 - y0);
}

/// The mean distance between paired vertices.
double mean_pair_distance(const Ring& source, const Ring& target, const Vertex_correspondence& c) {
  double sum = 0;
  for (const Vertex_pair& p : c.pairs)
    sum += std::hypot(source[p.source][0] - target[p.target][0], source[p.source][1] - target[p.target][1]);
  return sum / static_cast<double>(c.pairs.size());
}

/// The original vertices of `ring` (of its densified copy, `copy_is_target`
/// or not) that are not paired with themselves.
std::size_t vertices_not_paired_with_themselves(const Ring& ring, const Vertex_correspondence& c, bool copy_is_target) {
  std::vector<bool> itself(ring.size(), false);
  for (const Vertex_pair& p : c.pairs) {
    const std::size_t original = copy_is_target ? p.source : p.target, copy = copy_is_target ? p.target : p.source;
    if (copy == 2 * original) itself[original] = true;
  }
  return static_cast<std::size_t>(std::count(itself.begin(), itself.end(), false));
}

}  // namespace

BOOST_AUTO_TEST_CASE(displacement_zero_is_the_search_without_bounds) {
  // The old search, written out: one full search through every start (larger
  // vertex 0 with each smaller one), the least work kept, ties within 1e-12 M
  // relative to the smallest input index. The branch and bound must give the
  // same pairs and the same work to the last bit, with or without displacement
  // (every kernel gives the same doubles: is_a_legal_correspondence_on_the_test_data).
  const std::vector<std::pair<std::string, std::string>> shape_pairs = {
      {"glyph_sans_E", "glyph_sans_F"},   {"glyph_sans_Z", "glyph_sans_S"},         {"glyph_sans_E", "glyph_serif_E"},
      {"prim_star5", "prim_pentagon"},    {"state_colorado", "state_wyoming"},     {"icon_bison", "icon_cow"},
      {"country_iceland_110m", "country_italy_110m"}, {"country_italy_110m", "country_italy_10m"}};
  for (const auto& [a, b] : shape_pairs) {
    const Ring ra = load_ring(a), rb = load_ring(b);
    const auto source = to_polygon<Epick>(ra), target = to_polygon<Epick>(rb);
    const bool swapped = ra.size() < rb.size();
    for (const Physical_work_weights& w : {Physical_work_weights{}, positional()}) {
      const std::string label = a + " to " + b + (w.displacement > 0 ? " with displacement" : "");
      std::optional<Vertex_correspondence> best;
      const std::size_t m = std::max(ra.size(), rb.size());
      for (std::size_t s = 0; s < std::min(ra.size(), rb.size()); ++s) {
        Vertex_correspondence c = least_work(source, target, w, swapped ? Vertex_pair{s, 0} : Vertex_pair{0, s});
        const double tolerance = best ? 1e-12 * static_cast<double>(m) * std::max(best->cost, 1e-12) : 0.0;
        if (!best || c.cost < best->cost - tolerance) best = std::move(c);
      }
      const Vertex_correspondence searched = least_work(source, target, w);
      BOOST_TEST(searched.cost == best->cost, label);
      BOOST_TEST((searched.pairs == best->pairs), label);
    }
  }
}

BOOST_AUTO_TEST_CASE(a_densified_copy_pairs_each_vertex_with_itself) {
  // The copy has a vertex at each original vertex and one at the middle of
  // each edge; every original vertex belongs with the copy's vertex at the
  // same place. Stretching and bending alone cannot always tell: beside an
  // almost straight vertex the half edges fit the neighbouring edges as well.
  std::size_t failing_without_displacement = 0;
  for (const std::string name : {"glyph_sans_E", "glyph_sans_S", "icon_cow", "icon_bison", "state_colorado",
                                 "state_wyoming", "country_italy_110m", "country_iceland_110m", "prim_star5", "64-gon"}) {
    const Ring ring = name == "64-gon" ? regular_polygon(64, 100.0) : load_ring(name);
    const Ring copy = densified(ring);
    const auto original = to_polygon<Epick>(ring), dense = to_polygon<Epick>(copy);
    for (const bool copy_is_target : {true, false}) {
      const std::string label = name + (copy_is_target ? " to its densified copy" : " from its densified copy");
      const Vertex_correspondence c = copy_is_target ? least_work(original, dense, positional())
                                                     : least_work(dense, original, positional());
      BOOST_TEST(legality_problem(c.pairs, copy_is_target ? ring.size() : copy.size(),
                                  copy_is_target ? copy.size() : ring.size()) == "", label);
      BOOST_TEST(vertices_not_paired_with_themselves(ring, c, copy_is_target) == 0u, label);
      const Vertex_correspondence blind = copy_is_target ? least_work(original, dense) : least_work(dense, original);
      failing_without_displacement += vertices_not_paired_with_themselves(ring, blind, copy_is_target) > 0 ? 1 : 0;
    }
  }
  // The test can fail: without displacement some shapes pair vertices with
  // their neighbours' half edges (measured: 7 of these 10, both ways: S, the
  // cow, the bison, both states, both countries).
  BOOST_TEST(failing_without_displacement >= 6u);
}

BOOST_AUTO_TEST_CASE_TEMPLATE(two_scales_of_one_coastline_pair_by_position, K, Kernels) {
  // Italy at 1:110m (65 vertices) and 1:10m (1,934), in one frame: the
  // outlines lie within 2.3% of the diagonal of each other. Without
  // displacement the pairing drifts along the coast (paired vertices 30% of
  // the diagonal apart on average, measured); with it each 1:10m vertex is
  // paired with a 1:110m vertex close to it: 1.31% on average, when the
  // nearest 1:110m vertex is on average 1.27% away (no pairing can do better,
  // each 1:10m vertex being in one pair).
  const Ring coarse = load_ring("country_italy_110m"), fine = load_ring("country_italy_10m");
  const double diagonal = std::max(bounding_diagonal(coarse), bounding_diagonal(fine));
  double nearest = 0;
  for (const auto& p : fine) {
    double d = std::numeric_limits<double>::infinity();
    for (const auto& q : coarse) d = std::min(d, std::hypot(p[0] - q[0], p[1] - q[1]));
    nearest += d;
  }
  nearest /= static_cast<double>(fine.size());
  for (const bool coarse_first : {true, false}) {
    const Ring& source = coarse_first ? coarse : fine;
    const Ring& target = coarse_first ? fine : coarse;
    const auto s = to_polygon<K>(source), t = to_polygon<K>(target);
    const Vertex_correspondence c = least_work(s, t, positional());
    BOOST_TEST(legality_problem(c.pairs, source.size(), target.size()) == "");
    const double mean = mean_pair_distance(source, target, c);
    BOOST_TEST(mean / diagonal < 0.02, "mean paired distance " << mean / diagonal << " of the diagonal");
    BOOST_TEST(mean <= 1.1 * nearest, "mean paired distance " << mean / nearest << " times the least possible");
    double largest = 0;
    for (const Vertex_pair& p : c.pairs)
      largest = std::max(largest, std::hypot(source[p.source][0] - target[p.target][0],
                                             source[p.source][1] - target[p.target][1]));
    BOOST_TEST(largest / diagonal < 0.06);  // measured 0.044
    // The same bounds fail without displacement.
    const Vertex_correspondence blind = least_work(s, t);
    BOOST_TEST(mean_pair_distance(source, target, blind) / diagonal > 0.2);
  }
}

BOOST_AUTO_TEST_CASE_TEMPLATE(a_moved_and_resized_densified_copy_still_pairs_each_vertex_with_its_image, K, Kernels) {
  // The displacement work is measured with each outline's area centroid at
  // the origin and unit area, so a copy shifted by a tenth of the diagonal
  // and scaled by 1.3 pairs as the copy in place does: every original vertex
  // with its image. In input coordinates the shift would pull the pairs
  // along the outline.
  for (const std::string name : {"glyph_sans_E", "icon_cow", "country_italy_110m", "prim_star5"}) {
    const Ring ring = load_ring(name);
    const double d = bounding_diagonal(ring);
    const Ring copy = similarity_transform(densified(ring), 1.3, 0.0, 0.1 * d, -0.05 * d);
    const Vertex_correspondence c = least_work(to_polygon<K>(ring), to_polygon<K>(copy), positional());
    BOOST_TEST(legality_problem(c.pairs, ring.size(), copy.size()) == "", name);
    BOOST_TEST(vertices_not_paired_with_themselves(ring, c, true) == 0u, name);
    // The work is the same as in place, up to rounding.
    const Vertex_correspondence in_place = least_work(to_polygon<K>(ring), to_polygon<K>(densified(ring)), positional());
    BOOST_TEST(c.cost == in_place.cost, tt::tolerance(1e-6));
  }
}

BOOST_AUTO_TEST_CASE(bad_input_is_rejected_with_the_reason) {
  const auto e = load<Epick>("glyph_sans_E");
  const auto f = load<Epick>("glyph_sans_F");
  CGAL::Polygon_2<Epick> bow_tie;
  for (auto [x, y] : {std::pair{0.0, 0.0}, {2.0, 2.0}, {2.0, 0.0}, {0.0, 2.0}}) bow_tie.push_back({x, y});
  BOOST_CHECK_EXCEPTION(least_work(e, bow_tie), Invalid_outline_error, [](const Invalid_outline_error& x) {
    return std::string(x.what()).rfind("target: the ring is not simple", 0) == 0 &&
           x.defect() == Outline_defect::not_simple;
  });
  BOOST_CHECK_EXCEPTION(least_work(bow_tie, f), Invalid_outline_error, [](const Invalid_outline_error& x) {
    return std::string(x.what()).rfind("source: ", 0) == 0 && x.defect() == Outline_defect::not_simple;
  });
  CGAL::Polygon_2<Epick> two;
  for (auto [x, y] : {std::pair{0.0, 0.0}, {1.0, 0.0}, {1.0, 0.0}}) two.push_back({x, y});
  BOOST_CHECK_EXCEPTION(least_work(e, two), Invalid_outline_error,
                        [](const Invalid_outline_error& x) { return x.defect() == Outline_defect::too_few_vertices; });

  BOOST_CHECK_EXCEPTION(least_work(e, f, {}, Vertex_pair{12, 0}), Invalid_argument_error,
                        [](const Invalid_argument_error& x) {
                          return std::string(x.what()).find("source vertex 12 is out of range") != std::string::npos;
                        });
  BOOST_CHECK_EXCEPTION(least_work(e, f, {}, Vertex_pair{0, 10}), Invalid_argument_error,
                        [](const Invalid_argument_error& x) {
                          return std::string(x.what()).find("target vertex 10 is out of range") != std::string::npos;
                        });
  BOOST_TEST(least_work(e, f, {}, Vertex_pair{11, 9}).pairs.size() == 12u);

  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  const std::vector<Physical_work_weights> bad = {
      {-1.0, 1.0, 0.5, 10.0}, {nan, 1.0, 0.5, 10.0}, {1.0, -0.5, 0.5, 10.0}, {1.0, inf, 0.5, 10.0},
      {1.0, 1.0, 0.0, 10.0},  {1.0, 1.0, 1.5, 10.0}, {1.0, 1.0, nan, 10.0},  {1.0, 1.0, 0.5, -1.0},
      {1.0, 1.0, 0.5, inf}};
  for (const Physical_work_weights& w : bad) BOOST_CHECK_THROW(least_work(e, f, w), Invalid_argument_error);
  for (const double displacement : {-1.0, -1e-300, nan, inf, -inf}) {
    Physical_work_weights w;
    w.displacement = displacement;
    BOOST_CHECK_EXCEPTION(least_work(e, f, w), Invalid_argument_error, [](const Invalid_argument_error& x) {
      return std::string(x.what()).find("displacement (k_d) must be finite and >= 0") != std::string::npos;
    });
    BOOST_CHECK_THROW(check_physical_work_weights(w), Invalid_argument_error);
  }
  BOOST_TEST(least_work(e, f, {0.0, 0.0, 1.0, 0.0}).cost == 0.0);  // no stiffness: no work

  // Too large for the exact search: refused at once, naming the size.
  const auto many = to_polygon<Epick>(regular_polygon(60000, 10.0));
  const auto triangle = to_polygon<Epick>({{0, 0}, {2, 0}, {0, 1}});
  for (const std::optional<Vertex_pair> hint : {std::optional<Vertex_pair>{}, std::optional<Vertex_pair>{Vertex_pair{0, 0}}}) {
    BOOST_CHECK_EXCEPTION(least_work(many, triangle, {}, hint), Invalid_argument_error,
                          [](const Invalid_argument_error& x) {
                            return std::string(x.what()).find("60000 and 3 vertices") != std::string::npos;
                          });
  }
}

BOOST_AUTO_TEST_SUITE_END()

// outlines_coincide: the four generalization pairs of the shared shapes (two
// of them here) coincide; other pairs, turned copies and far copies do not.
BOOST_AUTO_TEST_SUITE(coincidence_rule)

namespace {

/// `ring` turned by `degrees` about its area centroid.
Ring turned_about_centroid(const Ring& ring, double degrees) {
  double area = 0, cx = 0, cy = 0;
  for (std::size_t k = 0; k < ring.size(); ++k) {
    const auto& p = ring[k];
    const auto& q = ring[(k + 1) % ring.size()];
    const double cross = p[0] * q[1] - q[0] * p[1];
    area += cross, cx += (p[0] + q[0]) * cross, cy += (p[1] + q[1]) * cross;
  }
  cx /= 3 * area, cy /= 3 * area;
  const double c = std::cos(degrees * M_PI / 180), s = std::sin(degrees * M_PI / 180);
  Ring out;
  for (const auto& p : ring) {
    const double x = p[0] - cx, y = p[1] - cy;
    out.push_back({cx + c * x - s * y, cy + s * x + c * y});
  }
  return out;
}

Ring shifted(const Ring& ring, double dx, double dy) {
  Ring out;
  for (const auto& p : ring) out.push_back({p[0] + dx, p[1] + dy});
  return out;
}

double diagonal_of(const Ring& ring) {
  double x0 = ring[0][0], x1 = x0, y0 = ring[0][1], y1 = y0;
  for (const auto& p : ring) x0 = std::min(x0, p[0]), x1 = std::max(x1, p[0]), y0 = std::min(y0, p[1]), y1 = std::max(y1, p[1]);
  return std::hypot(x1 - x0, y1 - y0);
}

}  // namespace

BOOST_AUTO_TEST_CASE(two_scales_of_one_coastline_coincide) {
  for (const std::string country : {"country_italy", "country_japan_honshu"}) {
    const Ring coarse = load_ring(country + "_110m"), fine = load_ring(country + "_10m");
    BOOST_TEST(outlines_coincide(coarse, fine), country);
    BOOST_TEST(outlines_coincide(fine, coarse), country);
    BOOST_TEST(outlines_coincide(to_polygon<Epick>(coarse), to_polygon<Epick>(fine)), country);
    const Outline_coincidence c = outline_coincidence(coarse, fine);
    BOOST_TEST(c.coincide);
    BOOST_TEST(!c.turned);
    BOOST_TEST(c.diagonal == std::max(diagonal_of(coarse), diagonal_of(fine)), tt::tolerance(1e-12));
    if (country == "country_italy") {
      // Measured (doc: the header comment).
      BOOST_TEST(c.hausdorff_distance == 0.0234, tt::tolerance(0.02));
      BOOST_TEST(c.mean_distance == 0.0047, tt::tolerance(0.05));
    } else {
      // The 1:110m outline takes Kyushu in: far in one place (0.20 of the
      // diagonal, which a rule on the Hausdorff distance alone would have to
      // let through with every turned copy), close almost everywhere else.
      BOOST_TEST(c.hausdorff_distance == 0.2015, tt::tolerance(0.02));
      BOOST_TEST(c.mean_distance == 0.0243, tt::tolerance(0.05));
      BOOST_TEST(c.mean_distance < coincide_max_mean_distance);
    }
  }
}

BOOST_AUTO_TEST_CASE(other_pairs_do_not_coincide) {
  // Among them the closest of the shared pairs: M and N (mean distance 0.030
  // of the diagonal), the two E (0.034), and a circle and the hexagon in it
  // (0.031: everywhere close, but nowhere on each other).
  const std::vector<std::pair<std::string, std::string>> pairs = {
      {"glyph_sans_E", "glyph_sans_F"}, {"glyph_sans_M", "glyph_sans_N"},    {"glyph_sans_E", "glyph_serif_E"},
      {"glyph_sans_L", "glyph_sans_T"}, {"glyph_sans_Z", "glyph_sans_S"},    {"glyph_sans_V", "glyph_sans_W"},
      {"icon_cow", "icon_deer"},        {"icon_bison", "icon_cow"},          {"icon_chicken", "icon_rooster"},
      {"prim_square", "prim_triangle"}, {"prim_star5", "prim_pentagon"},     {"state_colorado", "state_wyoming"},
      {"country_italy_110m", "country_iceland_110m"}};
  for (const auto& [a, b] : pairs) {
    BOOST_TEST(!outlines_coincide(load_ring(a), load_ring(b)), a << " and " << b);
    BOOST_TEST(!outlines_coincide(load_ring(b), load_ring(a)), b << " and " << a);
  }
  const Ring circle = regular_polygon(64, 100.0), hexagon = load_ring("prim_hexagon");
  const Outline_coincidence c = outline_coincidence(circle, hexagon);
  BOOST_TEST(!c.coincide);
  BOOST_TEST(c.hausdorff_distance < 0.05);  // the Hausdorff distance alone would say yes
  BOOST_TEST(c.mean_distance > coincide_max_mean_distance);
}

BOOST_AUTO_TEST_CASE(a_turned_copy_does_not_coincide) {
  for (const std::string name : {"glyph_sans_E", "glyph_sans_W", "glyph_sans_M", "glyph_sans_S", "glyph_sans_Z",
                                 "icon_cow", "icon_bison", "state_colorado", "country_italy_110m",
                                 "country_iceland_110m", "country_japan_honshu_10m", "prim_hexagon", "prim_pentagon",
                                 "prim_triangle"}) {
    const Ring ring = load_ring(name);
    for (const double degrees : {30.0, -30.0, 45.0, 90.0, 135.0, 180.0}) {
      // A half turn maps the hexagon onto itself, and Colorado, a rectangle,
      // within 0.0005 of the diagonal: there they are in place.
      if ((name == "state_colorado" || name == "prim_hexagon") && degrees == 180.0) continue;
      const Outline_coincidence c = outline_coincidence(ring, turned_about_centroid(ring, degrees));
      BOOST_TEST(!c.coincide, name << " turned by " << degrees << " degrees");
    }
  }
  // The copies that a rule on distances alone lets through, turned back by
  // the turn test: M by a half turn (nearly the W it becomes), S and Z by a
  // half turn, the hexagon by 30 degrees (a vertex where an edge was).
  for (const auto& [name, degrees] : std::vector<std::pair<std::string, double>>{
           {"glyph_sans_M", 180.0}, {"glyph_sans_S", 180.0}, {"glyph_sans_Z", 180.0}, {"prim_hexagon", 30.0}}) {
    const Outline_coincidence c = outline_coincidence(load_ring(name), turned_about_centroid(load_ring(name), degrees));
    BOOST_TEST(c.hausdorff_distance <= coincide_max_hausdorff_distance, name);
    BOOST_TEST(c.mean_distance <= coincide_max_mean_distance, name);
    BOOST_TEST(c.turned, name);
    BOOST_TEST(c.turned_mean_distance < 0.001, name);
    // The hexagon fits as well turned by any of 30 + 60 k degrees.
    const double off = std::fmod(std::abs(c.turn_degrees - degrees), name == "prim_hexagon" ? 60.0 : 360.0);
    BOOST_TEST(std::min(off, (name == "prim_hexagon" ? 60.0 : 360.0) - off) <= 1e-9,
               name << ": turned back by " << c.turn_degrees);
  }
  // A turn that maps a shape onto itself leaves it in place.
  BOOST_TEST(outlines_coincide(load_ring("prim_square"), turned_about_centroid(load_ring("prim_square"), 90.0)));
  BOOST_TEST(outlines_coincide(regular_polygon(64, 100.0), turned_about_centroid(regular_polygon(64, 100.0), 30.0)));
}

BOOST_AUTO_TEST_CASE(a_copy_far_away_does_not_coincide_and_one_nudged_does) {
  for (const std::string name : {"glyph_sans_E", "icon_cow", "country_italy_110m", "prim_star5"}) {
    const Ring ring = load_ring(name);
    const double d = diagonal_of(ring);
    BOOST_TEST(!outlines_coincide(ring, shifted(ring, 3 * d, -2 * d)), name);
    BOOST_TEST(!outlines_coincide(ring, shifted(ring, 0.1 * d, 0)), name);  // mean 0.04 to 0.05 of the diagonal
    BOOST_TEST(outlines_coincide(ring, shifted(ring, 0.02 * d, 0.01 * d)), name);
    BOOST_TEST(outlines_coincide(ring, similarity_transform(ring, 1.1, 0.0, 0.0, 0.0)) ==
                   outlines_coincide(to_polygon<Epeck>(ring), to_polygon<Epeck>(similarity_transform(ring, 1.1, 0.0, 0.0, 0.0))),
               name);
    BOOST_TEST(outlines_coincide(ring, ring), name);
    // Turned by 5 degrees, below the turn test's 10: in place, unless a turn
    // maps the shape onto itself (the star by 72 degrees: then the copy is
    // also the star turned by -139, and seen as turned).
    BOOST_TEST(outlines_coincide(ring, turned_about_centroid(ring, 5.0)) == (name != "prim_star5"), name);
  }
}

BOOST_AUTO_TEST_CASE(outlines_drawn_over_each_other_overlap_and_turned_or_far_copies_do_not) {
  // Overlap is conditions 1 and 3 without the mean distance: whatever
  // coincides overlaps, and so do shapes drawn over each other that are not
  // the same (a glyph in two fonts, two icons in one box, the circle and the
  // hexagon in it).
  for (const auto& [a, b] : std::vector<std::pair<std::string, std::string>>{
           {"country_italy_110m", "country_italy_10m"}, {"country_japan_honshu_110m", "country_japan_honshu_10m"}}) {
    BOOST_TEST(outlines_coincide(load_ring(a), load_ring(b)), a);
    BOOST_TEST(outlines_overlap(load_ring(a), load_ring(b)), a);
  }
  for (const auto& [a, b] : std::vector<std::pair<std::string, std::string>>{
           {"glyph_sans_E", "glyph_serif_E"}, {"glyph_sans_M", "glyph_sans_N"}, {"icon_bison", "icon_cow"}}) {
    const Outline_coincidence c = outline_coincidence(load_ring(a), load_ring(b));
    BOOST_TEST(!c.coincide, a);
    BOOST_TEST(c.overlap, a << ": Hausdorff " << c.hausdorff_distance << ", turned " << c.turned);
    BOOST_TEST(outlines_overlap(to_polygon<Epeck>(load_ring(b)), to_polygon<Epeck>(load_ring(a))), b);
  }
  BOOST_TEST(outlines_overlap(regular_polygon(64, 100.0), load_ring("prim_hexagon")));
  // Apart: more than a quarter of the diagonal somewhere (E and F: the F has
  // no lower bar; the states lie side by side).
  for (const auto& [a, b] : std::vector<std::pair<std::string, std::string>>{
           {"glyph_sans_E", "glyph_sans_F"}, {"state_colorado", "state_wyoming"}, {"prim_square", "prim_triangle"}}) {
    const Outline_coincidence c = outline_coincidence(load_ring(a), load_ring(b));
    BOOST_TEST(c.hausdorff_distance > coincide_max_hausdorff_distance, a);
    BOOST_TEST(!c.overlap, a);
  }
  for (const std::string name : {"glyph_sans_E", "glyph_sans_M", "icon_cow", "country_italy_110m", "prim_pentagon"}) {
    const Ring ring = load_ring(name);
    const double d = diagonal_of(ring);
    BOOST_TEST(outlines_overlap(ring, ring), name);
    BOOST_TEST(!outlines_overlap(ring, shifted(ring, 3 * d, -2 * d)), name);
    // Nudged by a tenth of the diagonal: no longer coinciding, still in place.
    BOOST_TEST(!outlines_coincide(ring, shifted(ring, 0.1 * d, 0)), name);
    BOOST_TEST(outlines_overlap(ring, shifted(ring, 0.1 * d, 0)), name);
    // Turned against each other: the turn test sees it whatever the distances.
    for (const double degrees : {30.0, 90.0, 180.0}) {
      const Outline_coincidence c = outline_coincidence(ring, turned_about_centroid(ring, degrees));
      BOOST_TEST(!c.overlap, name << " turned by " << degrees);
      if (c.hausdorff_distance <= coincide_max_hausdorff_distance) BOOST_TEST(c.turned, name << " turned by " << degrees);
    }
  }
}

// outlines_turned, the rule by which the morph pairs by position: the turn
// test alone, with both outlines centred and scaled to unit area. Shapes drawn
// upright are not turned, wherever they lie and however large; a copy turned
// by 30 degrees or more is, however far it is moved and scaled, unless the
// turn maps the shape onto itself.
BOOST_AUTO_TEST_CASE(only_a_turned_copy_is_turned_wherever_it_lies) {
  for (const auto& [a, b] : std::vector<std::pair<std::string, std::string>>{
           {"country_italy_110m", "country_italy_10m"},
           {"state_colorado", "state_wyoming"},  // side by side: apart, but both upright
           {"prim_square", "prim_triangle"},
           {"glyph_sans_E", "glyph_sans_F"},
           {"icon_cow", "icon_deer"}}) {
    const Outline_turn turn = outline_turn(load_ring(a), load_ring(b));
    BOOST_TEST(!turn.turned, a << ": unturned " << turn.unturned_mean_distance << ", turned by " << turn.turn_degrees
                               << " " << turn.turned_mean_distance);
    BOOST_TEST(!outlines_turned(to_polygon<Epeck>(load_ring(b)), to_polygon<Epeck>(load_ring(a))), b);
  }
  for (const std::string name : {"glyph_sans_E", "glyph_sans_W", "glyph_sans_M", "glyph_sans_S", "glyph_sans_Z",
                                 "icon_cow", "icon_bison", "state_colorado", "country_italy_110m",
                                 "country_iceland_110m", "prim_pentagon", "prim_triangle"}) {
    const Ring ring = load_ring(name);
    const double d = diagonal_of(ring);
    // Moved far and scaled, not turned: nothing changes.
    const Outline_turn moved = outline_turn(ring, similarity_transform(ring, 0.3, 0.0, 40 * d, -7 * d));
    BOOST_TEST(!moved.turned, name);
    BOOST_TEST(moved.unturned_mean_distance < 1e-9, name);
    for (const double degrees : {30.0, -30.0, 45.0, 90.0, 135.0, 180.0}) {
      // A half turn maps Colorado, a rectangle, onto itself within 0.0005
      // of the diagonal: it is in place either way.
      if (name == "state_colorado" && degrees == 180.0) continue;
      const Outline_turn turn = outline_turn(ring, similarity_transform(ring, 2.5, degrees, 10 * d, 3 * d));
      BOOST_TEST(turn.turned, name << " turned by " << degrees);
      BOOST_TEST(turn.turned_mean_distance < 0.001, name << " turned by " << degrees);
    }
  }
  // A turn that maps a shape onto itself leaves it in place.
  BOOST_TEST(!outlines_turned(load_ring("prim_square"), turned_about_centroid(load_ring("prim_square"), 90.0)));
  BOOST_TEST(!outlines_turned(regular_polygon(64, 100.0), turned_about_centroid(regular_polygon(64, 100.0), 30.0)));
  // The rings must enclose an area to be centred and scaled.
  const Ring square = load_ring("prim_square");
  BOOST_CHECK_EXCEPTION(outlines_turned(square, Ring{{0.0, 0.0}, {1.0, 1.0}, {2.0, 2.0}}), Invalid_argument_error,
                        [](const Invalid_argument_error& x) {
                          return std::string(x.what()) == "outlines_turned: the target encloses no area";
                        });
  Ring bad = square;
  bad[1][0] = std::numeric_limits<double>::quiet_NaN();
  BOOST_CHECK_EXCEPTION(outlines_turned(bad, square), Invalid_argument_error, [](const Invalid_argument_error& x) {
    return std::string(x.what()) == "outlines_turned: source point 1 has a non-finite coordinate";
  });
}

BOOST_AUTO_TEST_CASE(bad_rings_are_rejected_with_the_reason) {
  const Ring square = load_ring("prim_square");
  BOOST_CHECK_EXCEPTION(outlines_coincide(Ring{}, square), Invalid_argument_error, [](const Invalid_argument_error& x) {
    return std::string(x.what()) == "outlines_coincide: the source has no points";
  });
  Ring bad = square;
  bad[2][1] = std::numeric_limits<double>::quiet_NaN();
  BOOST_CHECK_EXCEPTION(outlines_coincide(square, bad), Invalid_argument_error, [](const Invalid_argument_error& x) {
    return std::string(x.what()) == "outlines_coincide: target point 2 has a non-finite coordinate";
  });
  bad[2][1] = std::numeric_limits<double>::infinity();
  BOOST_CHECK_THROW(outlines_coincide(bad, square), Invalid_argument_error);
  // Degenerate but finite rings are measured all the same.
  BOOST_TEST(outlines_coincide(Ring{{1.0, 2.0}}, Ring{{1.0, 2.0}}));
  BOOST_TEST(!outlines_coincide(Ring{{1.0, 2.0}}, Ring{{1.0, 3.0}}));
}

BOOST_AUTO_TEST_SUITE_END()
