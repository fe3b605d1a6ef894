// triangle_similarity: the paper's sim_t, the fuzzy similarity of two polygon
// angles ("vertex triangles").
//
// A vertex triangle is a polygon vertex with its two adjacent edges: the
// length e1 of the edge arriving at the vertex, the length e2 of the edge
// leaving it, and the interior angle between them in degrees, in (0, 360) for
// a counter-clockwise ring. For two vertex triangles (Zhang 1996):
//
//   sim_t = w1 (1 - |e1' e2'' - e1'' e2'| / (e1' e2'' + e1'' e2'))
//         + w2 (1 - |a' - a''| / 360)
//
// sim_t lies in [0, 1], is 1 exactly when the triangles are similar (same
// angle, proportional edges), is symmetric, and is invariant to scaling,
// rotating and translating either triangle.
//
// Kernel requirements (geometric overloads): `Point_2`, `Vector_2`,
// `Compute_squared_distance_2`, `FT` convertible with `CGAL::to_double`.
#ifndef FUZZYMORPH_CORRESPONDENCE_TRIANGLE_SIMILARITY_H
#define FUZZYMORPH_CORRESPONDENCE_TRIANGLE_SIMILARITY_H

#include <fuzzymorph/correspondence/correspondence_options.h>
#include <fuzzymorph/exceptions.h>
#include <fuzzymorph/internal/format_number.h>
#include <fuzzymorph/polygon/internal/predicate_kernel.h>

#include <CGAL/Kernel_traits.h>
#include <CGAL/Polygon_2.h>

#include <cmath>
#include <cstddef>
#include <string>
#include <type_traits>
#include <vector>

namespace fuzzymorph {

/// Throws `Invalid_argument_error` unless both weights are finite, in [0, 1],
/// and sum to 1 (within 1e-9).
inline void check_similarity_weights(const Similarity_weights& w) {
  const bool in_range = std::isfinite(w.edge_ratio) && std::isfinite(w.angle) &&
                        w.edge_ratio >= 0 && w.edge_ratio <= 1 && w.angle >= 0 && w.angle <= 1;
  if (!in_range || std::abs(w.edge_ratio + w.angle - 1.0) > 1e-9)
    throw Invalid_argument_error("similarity weights must lie in [0, 1] and sum to 1, got " +
                                 internal::format_number(w.edge_ratio) + " and " + internal::format_number(w.angle));
}

/// A polygon angle with its adjacent edges.
struct Vertex_triangle {
  double previous_edge = 0;  ///< e1: length of the edge arriving at the vertex
  double next_edge = 0;      ///< e2: length of the edge leaving the vertex
  double angle = 0;          ///< interior angle in degrees, (0, 360)
};

/// sim_t of two vertex triangles. Edge lengths must be positive.
inline double triangle_similarity(const Vertex_triangle& a, const Vertex_triangle& b,
                                  const Similarity_weights& w = {}) {
  const double cross_1 = a.previous_edge * b.next_edge;
  const double cross_2 = b.previous_edge * a.next_edge;
  const double edge_term = 1.0 - std::abs(cross_1 - cross_2) / (cross_1 + cross_2);
  const double angle_term = 1.0 - std::abs(a.angle - b.angle) / 360.0;
  return w.edge_ratio * edge_term + w.angle * angle_term;
}

/// The vertex triangle at `vertex` of a counter-clockwise ring, between the
/// previous and the next vertex. The angle is measured counter-clockwise from
/// the leaving edge to the arriving edge (the interior side of a CCW ring);
/// exactly 180 when the three points are exactly collinear and the ring goes
/// straight on.
template <class Point>
Vertex_triangle vertex_triangle(const Point& previous, const Point& vertex, const Point& next) {
  using K = typename CGAL::Kernel_traits<Point>::Kernel;
  const auto to_previous = previous - vertex;
  const auto to_next = next - vertex;
  Vertex_triangle t;
  t.previous_edge = std::sqrt(CGAL::to_double(to_previous.squared_length()));
  t.next_edge = std::sqrt(CGAL::to_double(to_next.squared_length()));
  // Straight on and spikes are decided by exact predicates (on Epick for a
  // floating-point kernel): a rounded cross product would call nearly
  // collinear vertices collinear, or miss exactly collinear ones.
  const auto p = internal::to_predicate_kernel<K>(previous);
  const auto v = internal::to_predicate_kernel<K>(vertex);
  const auto n = internal::to_predicate_kernel<K>(next);
  if (CGAL::orientation(p, v, n) == CGAL::COLLINEAR) {
    t.angle = CGAL::angle(p, v, n) == CGAL::OBTUSE ? 180.0 : 0.0;
    return t;
  }
  // Named number types, not auto: with GMP's expression templates
  // (Exact_rational) auto would keep references to temporaries.
  using FT = typename K::FT;
  const FT cross = to_next.x() * to_previous.y() - to_next.y() * to_previous.x();
  const FT dot = to_next.x() * to_previous.x() + to_next.y() * to_previous.y();
  constexpr double degrees_per_radian = 57.295779513082320876798;
  t.angle = std::atan2(CGAL::to_double(cross), CGAL::to_double(dot)) * degrees_per_radian;
  if (t.angle < 0) t.angle += 360.0;
  // Rounding cannot turn a strict left or right turn into 0 or 180 here, but
  // a nearly straight one can round to exactly 180: keep it off the value
  // reserved for exact collinearity.
  if (t.angle == 180.0) t.angle = CGAL::orientation(p, v, n) == CGAL::LEFT_TURN ? std::nextafter(180.0, 0.0)
                                                                               : std::nextafter(180.0, 360.0);
  if (t.angle == 0.0 || t.angle == 360.0) t.angle = t.angle == 0.0 ? std::nextafter(0.0, 1.0) : std::nextafter(360.0, 0.0);
  return t;
}

/// sim_t of the angle (a0, b0, c0) against the angle (a1, b1, c1), each given
/// as previous vertex, vertex, next vertex of a counter-clockwise ring.
template <class Point>
double triangle_similarity(const Point& a0, const Point& b0, const Point& c0, const Point& a1,
                           const Point& b1, const Point& c1, const Similarity_weights& w = {}) {
  return triangle_similarity(vertex_triangle(a0, b0, c0), vertex_triangle(a1, b1, c1), w);
}

/// The vertex triangle of every vertex of a counter-clockwise ring of
/// distinct vertices (see `normalize_outline`).
template <class K>
std::vector<Vertex_triangle> vertex_triangles(const CGAL::Polygon_2<K>& ring) {
  const std::size_t n = ring.size();
  std::vector<Vertex_triangle> triangles;
  triangles.reserve(n);
  for (std::size_t k = 0; k < n; ++k)
    triangles.push_back(vertex_triangle(ring[(k + n - 1) % n], ring[k], ring[(k + 1) % n]));
  return triangles;
}

}  // namespace fuzzymorph

#endif  // FUZZYMORPH_CORRESPONDENCE_TRIANGLE_SIMILARITY_H
