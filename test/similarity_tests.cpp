// sim_t, sim_p and the similarity graph.
#include "test_support.h"

#include <fuzzymorph/correspondence/compute_vertex_correspondence.h>
#include <fuzzymorph/correspondence/polygon_similarity.h>
#include <fuzzymorph/correspondence/similarity_graph.h>
#include <fuzzymorph/correspondence/triangle_similarity.h>

#include <boost/graph/dijkstra_shortest_paths.hpp>
#include <boost/graph/topological_sort.hpp>
#include <boost/test/unit_test.hpp>

#include <random>
#include <string>
#include <vector>

using namespace fuzzymorph;
using namespace fuzzymorph::test;
namespace tt = boost::test_tools;

BOOST_AUTO_TEST_SUITE(triangle_similarity_sim_t)

BOOST_AUTO_TEST_CASE(is_exactly_one_for_proportional_edges_and_equal_angles) {
  const Vertex_triangle a{3, 5, 72.5};
  const Vertex_triangle b{6, 10, 72.5};
  const Vertex_triangle c{0.75, 1.25, 72.5};
  BOOST_TEST(triangle_similarity(a, b) == 1.0);
  BOOST_TEST(triangle_similarity(a, c) == 1.0);
  BOOST_TEST(triangle_similarity(a, a) == 1.0);
}

BOOST_AUTO_TEST_CASE(matches_the_formula) {
  const Vertex_triangle a{2, 1, 90};
  const Vertex_triangle b{1, 1, 180};
  // w1 (1 - |2*1 - 1*1| / (2*1 + 1*1)) + w2 (1 - 90 / 360)
  const double expected = 0.5 * (1 - 1.0 / 3.0) + 0.5 * (1 - 0.25);
  BOOST_TEST(triangle_similarity(a, b) == expected, tt::tolerance(1e-15));
  BOOST_TEST(triangle_similarity(a, b, {1.0, 0.0}) == 1 - 1.0 / 3.0, tt::tolerance(1e-15));
  BOOST_TEST(triangle_similarity(a, b, {0.0, 1.0}) == 0.75, tt::tolerance(1e-15));
}

BOOST_AUTO_TEST_CASE(lies_in_unit_interval_and_is_symmetric) {
  std::mt19937 random(7);
  std::uniform_real_distribution<double> length(1e-6, 1e6), angle(1e-9, 360 - 1e-9);
  for (int k = 0; k < 10000; ++k) {
    const Vertex_triangle a{length(random), length(random), angle(random)};
    const Vertex_triangle b{length(random), length(random), angle(random)};
    const double s = triangle_similarity(a, b);
    BOOST_TEST(s >= 0.0);
    BOOST_TEST(s <= 1.0);
    BOOST_TEST(s == triangle_similarity(b, a));
  }
}

BOOST_AUTO_TEST_CASE(decreases_with_angle_and_edge_ratio_differences) {
  const Vertex_triangle base{1, 1, 90};
  double previous = 1.0;
  for (double angle : {95.0, 120.0, 180.0, 270.0, 359.0}) {
    const double s = triangle_similarity(base, {1, 1, angle});
    BOOST_TEST(s < previous);
    previous = s;
  }
  previous = 1.0;
  for (double ratio : {1.1, 2.0, 5.0, 100.0}) {
    const double s = triangle_similarity(base, {ratio, 1, 90});
    BOOST_TEST(s < previous);
    previous = s;
  }
}

BOOST_AUTO_TEST_CASE_TEMPLATE(of_similar_geometric_triangles_is_one, K, Kernels) {
  using Point = typename K::Point_2;
  const Ring triangle = {{0.3, 0.1}, {2.0, 0.4}, {1.1, 1.9}};
  std::mt19937 random(11);
  std::uniform_real_distribution<double> scale(1e-3, 1e3), degrees(-180, 180), shift(-1e4, 1e4);
  for (int k = 0; k < 50; ++k) {
    const Ring image = similarity_transform(triangle, scale(random), degrees(random), shift(random), shift(random));
    const Point a0(triangle[0][0], triangle[0][1]), b0(triangle[1][0], triangle[1][1]), c0(triangle[2][0], triangle[2][1]);
    const Point a1(image[0][0], image[0][1]), b1(image[1][0], image[1][1]), c1(image[2][0], image[2][1]);
    BOOST_TEST(triangle_similarity(a0, b0, c0, a1, b1, c1) == 1.0, tt::tolerance(1e-12));
    // Moving c halfway to a changes the angle at b and the edge ratio.
    const Point c2((image[0][0] + image[2][0]) / 2, (image[0][1] + image[2][1]) / 2);
    BOOST_TEST(triangle_similarity(a0, b0, c0, a1, b1, c2) < 0.95);
  }
}

BOOST_AUTO_TEST_CASE_TEMPLATE(vertex_triangle_measures_interior_angles, K, Kernels) {
  using Point = typename K::Point_2;
  const auto angle = [](Point p, Point v, Point n) { return vertex_triangle(p, v, n).angle; };
  // Counter-clockwise: a convex corner is 90, straight on is exactly 180,
  // a reflex corner 270.
  BOOST_TEST(angle(Point(0, 0), Point(1, 0), Point(1, 1)) == 90.0, tt::tolerance(1e-13));
  BOOST_TEST(angle(Point(0, 0), Point(1, 0), Point(2, 0)) == 180.0);
  BOOST_TEST(angle(Point(0, 0), Point(0.1, 0.3), Point(0.2, 0.6)) == 180.0);
  // Nearly straight is not straight, even where the angle rounds to 180.
  BOOST_TEST(angle(Point(0, 0), Point(1, 0), Point(2, 1e-300)) < 180.0);
  BOOST_TEST(angle(Point(0, 0), Point(1, 0), Point(2, -1e-300)) > 180.0);
  BOOST_TEST(angle(Point(0, 0), Point(1, 0), Point(1, -1)) == 270.0, tt::tolerance(1e-13));
  // Spikes close to 0 and to 360 degrees stay inside (0, 360).
  const double thin = angle(Point(10, 1e-4), Point(0, 0), Point(10, 0));
  BOOST_TEST(thin > 0.0);
  BOOST_TEST(thin < 1e-3);
  const double notch = angle(Point(10, 0), Point(0, 0), Point(10, 1e-4));
  BOOST_TEST(notch < 360.0);
  BOOST_TEST(notch > 360.0 - 1e-3);
  const Vertex_triangle t = vertex_triangle(Point(0, 0), Point(3, 0), Point(3, 4));
  BOOST_TEST(t.previous_edge == 3.0);
  BOOST_TEST(t.next_edge == 4.0);
}

BOOST_AUTO_TEST_CASE(weights_are_checked) {
  BOOST_CHECK_NO_THROW(check_similarity_weights({0.5, 0.5}));
  BOOST_CHECK_NO_THROW(check_similarity_weights({1.0, 0.0}));
  BOOST_CHECK_THROW(check_similarity_weights({0.6, 0.6}), Invalid_argument_error);
  BOOST_CHECK_THROW(check_similarity_weights({-0.5, 1.5}), Invalid_argument_error);
  BOOST_CHECK_THROW(check_similarity_weights({std::nan(""), 0.5}), Invalid_argument_error);
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(polygon_similarity_sim_p)

// A real outline against a rotated, scaled, translated and re-indexed copy of
// itself: sim_p is 1 and the shift is recovered exactly.
BOOST_AUTO_TEST_CASE_TEMPLATE(recovers_the_shift_of_a_similar_copy, K, Kernels) {
  const std::vector<std::string> shapes = {"glyph_sans_E", "glyph_sans_F",      "glyph_serif_E",
                                           "icon_cow",     "country_italy_110m", "icon_bison",
                                           "country_iceland_110m"};
  std::size_t shift = 3;
  for (const std::string& name : shapes) {
    const Ring ring = load_ring(name);
    shift = (shift * 7 + 5) % ring.size();
    const Ring copy = cyclic_shift(similarity_transform(ring, 3.7, 141.0, -250.0, 1e3), shift);
    const auto source = to_polygon<K>(ring);
    const auto target = to_polygon<K>(copy);
    const Vertex_correspondence c = compute_vertex_correspondence(source, target);
    BOOST_TEST(c.similarity == 1.0, name << tt::tolerance(1e-12));
    BOOST_TEST_REQUIRE(c.pairs.size() == ring.size());
    bool all_shifted = true;
    for (const Vertex_pair& p : c.pairs)
      all_shifted = all_shifted && p.target == (p.source + ring.size() - shift) % ring.size();
    BOOST_TEST(all_shifted, name << " shift " << shift);
    BOOST_TEST(polygon_similarity(source, target, c.pairs) == c.similarity, tt::tolerance(1e-12));
  }
}

BOOST_AUTO_TEST_CASE_TEMPLATE(is_lower_for_a_different_outline_and_a_worse_map, K, Kernels) {
  const auto e = load<K>("glyph_sans_E");
  const auto f = load<K>("glyph_sans_F");
  const Vertex_correspondence best = compute_vertex_correspondence(e, f);
  BOOST_TEST(best.similarity < 1.0);
  BOOST_TEST(best.similarity > 0.0);
  BOOST_TEST(polygon_similarity(e, f, best.pairs) == best.similarity, tt::tolerance(1e-12));
  // Any other legal map scores no better.
  for (std::size_t j = 0; j < 10; ++j) {
    Correspondence_options options;
    options.hint = Vertex_pair{0, j};
    const Vertex_correspondence other = compute_vertex_correspondence(e, f, options);
    BOOST_TEST(other.similarity <= best.similarity + 1e-12);
    BOOST_TEST(polygon_similarity(e, f, other.pairs) == other.similarity, tt::tolerance(1e-12));
  }
}

BOOST_AUTO_TEST_CASE(rejects_bad_pairs) {
  const auto e = load<Epick>("glyph_sans_E");
  BOOST_CHECK_THROW(polygon_similarity(e, e, {}), Invalid_argument_error);
  BOOST_CHECK_THROW(polygon_similarity(e, e, {{12, 0}}), Invalid_argument_error);
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(similarity_graph)

BOOST_AUTO_TEST_CASE(is_a_dag_with_the_paper_layout) {
  const auto e = load<Epick>("glyph_sans_E");
  const auto f = load<Epick>("glyph_sans_F");
  const Fuzzy_correspondence_2<Epick> problem(e, f);
  const Similarity_matrix& s = problem.similarity_matrix();
  BOOST_TEST(s.rows() == 12u);
  BOOST_TEST(s.columns() == 10u);
  for (const bool extended : {false, true}) {
    const Similarity_graph g = problem.similarity_graph(Similarity_graph_kind::similarity, extended);
    const Similarity_graph gc = problem.similarity_graph(Similarity_graph_kind::complement, extended);
    const std::size_t width = extended ? 20 : 11;  // 2N or N + 1 columns
    BOOST_TEST(boost::num_vertices(g) == 13 * width);  // rows 0..M
    std::vector<std::size_t> order;
    BOOST_CHECK_NO_THROW(boost::topological_sort(g, std::back_inserter(order)));
    for (std::size_t v = 0; v < boost::num_vertices(g); ++v) {
      const Similarity_node& node = g[v];
      BOOST_TEST(node.weight == s.similarity(node.row % 12, node.column % 10));
      BOOST_TEST(gc[v].weight == 1.0 - node.weight);
    }
    // Only east and north-east steps.
    for (auto [it, end] = boost::edges(g); it != end; ++it) {
      const Similarity_node& from = g[boost::source(*it, g)];
      const Similarity_node& to = g[boost::target(*it, g)];
      BOOST_TEST(to.row == from.row + 1);
      BOOST_TEST((to.column == from.column || to.column == from.column + 1));
    }
  }
}

BOOST_AUTO_TEST_CASE(shortest_path_in_the_complement_is_the_best_correspondence) {
  // Run Dijkstra here on the public graph, independently of the solver.
  const auto e = load<Epick>("glyph_sans_E");
  const auto f = load<Epick>("glyph_sans_F");
  const Fuzzy_correspondence_2<Epick> problem(e, f);
  const Similarity_graph g = problem.similarity_graph(Similarity_graph_kind::complement, true);
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t s = 0; s < 10; ++s) {
    std::vector<double> distance(boost::num_vertices(g));
    boost::dijkstra_shortest_paths(g, similarity_graph_node(0, s, 10, true),
                                   boost::distance_map(distance.data()));
    const double cost = distance[similarity_graph_node(12, s + 10, 10, true)] +
                        g[similarity_graph_node(0, s, 10, true)].weight;
    best = std::min(best, cost);
  }
  BOOST_TEST(best == compute_vertex_correspondence(e, f).cost, tt::tolerance(1e-12));
}

BOOST_AUTO_TEST_SUITE_END()
