// Exact predicates and angle measures on double points for the compatible
// triangulation (see fuzzymorph/triangulation/compatible_triangulation.h).
//
// Every decision (orientation, containment, segment intersection) is made by
// Epick's filtered predicates, which are exact on the very double values the
// caller stores: a triangle is "positive" when CGAL::orientation returns
// LEFT_TURN for its three stored points, with no tolerance. Angles only rank
// candidates, so they are computed in plain double.
#ifndef FUZZYMORPH_TRIANGULATION_INTERNAL_TRIANGULATION_GEOMETRY_H
#define FUZZYMORPH_TRIANGULATION_INTERNAL_TRIANGULATION_GEOMETRY_H

#include <fuzzymorph/exceptions.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace fuzzymorph {

/// The compatible triangulation could not be completed although the input was
/// valid: an internal consistency check failed, or the rounding of Steiner
/// points to double turned a triangle over and no repair was found. Documented
/// in fuzzymorph/triangulation/compatible_triangulation.h.
class Compatible_triangulation_error : public Error {
public:
  using Error::Error;
};

namespace internal {

using Ct_point = std::array<double, 2>;
using Ct_triangle = std::array<std::size_t, 3>;
using Ct_kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Ct_edge = std::pair<std::size_t, std::size_t>;

inline Ct_kernel::Point_2 ct_cgal_point(const Ct_point& p) { return {p[0], p[1]}; }

inline CGAL::Orientation ct_orientation(const Ct_point& a, const Ct_point& b, const Ct_point& c) {
  return CGAL::orientation(ct_cgal_point(a), ct_cgal_point(b), ct_cgal_point(c));
}

inline bool ct_left_turn(const Ct_point& a, const Ct_point& b, const Ct_point& c) {
  return ct_orientation(a, b, c) == CGAL::LEFT_TURN;
}

/// `p` in the closed counter-clockwise triangle (a, b, c).
inline bool ct_in_closed_triangle(const Ct_point& a, const Ct_point& b, const Ct_point& c,
                                  const Ct_point& p) {
  return ct_orientation(a, b, p) != CGAL::RIGHT_TURN && ct_orientation(b, c, p) != CGAL::RIGHT_TURN &&
         ct_orientation(c, a, p) != CGAL::RIGHT_TURN;
}

/// Closed segments [a, b] and [c, d] meet.
inline bool ct_segments_meet(const Ct_point& a, const Ct_point& b, const Ct_point& c, const Ct_point& d) {
  return CGAL::do_intersect(Ct_kernel::Segment_2(ct_cgal_point(a), ct_cgal_point(b)),
                            Ct_kernel::Segment_2(ct_cgal_point(c), ct_cgal_point(d)));
}

/// The smallest angle of triangle (a, b, c) in radians (0 when degenerate).
/// It is the angle opposite the shortest edge, so one atan2 suffices.
inline double ct_smallest_angle(const Ct_point& a, const Ct_point& b, const Ct_point& c) {
  const std::array<const Ct_point*, 3> p{&a, &b, &c};
  std::size_t apex = 0;
  double shortest = 0;
  for (std::size_t k = 0; k < 3; ++k) {
    const Ct_point& u = *p[(k + 1) % 3];
    const Ct_point& v = *p[(k + 2) % 3];
    const double length = (u[0] - v[0]) * (u[0] - v[0]) + (u[1] - v[1]) * (u[1] - v[1]);
    if (k == 0 || length < shortest) shortest = length, apex = k;
  }
  const Ct_point& o = *p[apex];
  const Ct_point& u = *p[(apex + 1) % 3];
  const Ct_point& v = *p[(apex + 2) % 3];
  const double ux = u[0] - o[0], uy = u[1] - o[1], vx = v[0] - o[0], vy = v[1] - o[1];
  const double angle = std::atan2(std::abs(ux * vy - uy * vx), ux * vx + uy * vy);
  return std::isfinite(angle) ? angle : 0.0;
}

/// Worst of the two embeddings: the quality the flips and ears maximise.
inline double ct_smallest_angle(const std::vector<Ct_point>& source, const std::vector<Ct_point>& target,
                                const Ct_triangle& t) {
  return std::min(ct_smallest_angle(source[t[0]], source[t[1]], source[t[2]]),
                  ct_smallest_angle(target[t[0]], target[t[1]], target[t[2]]));
}

inline bool ct_positive(const std::vector<Ct_point>& points, const Ct_triangle& t) {
  return ct_left_turn(points[t[0]], points[t[1]], points[t[2]]);
}

/// Key of the directed edge (u, v) among `count` vertices.
inline std::uint64_t ct_edge_key(std::size_t u, std::size_t v, std::size_t count) {
  return static_cast<std::uint64_t>(u) * static_cast<std::uint64_t>(count) + static_cast<std::uint64_t>(v);
}

[[noreturn]] inline void ct_internal_error(const std::string& what) {
  throw Compatible_triangulation_error("compatible triangulation: internal error: " + what);
}

}  // namespace internal
}  // namespace fuzzymorph

#endif  // FUZZYMORPH_TRIANGULATION_INTERNAL_TRIANGULATION_GEOMETRY_H
