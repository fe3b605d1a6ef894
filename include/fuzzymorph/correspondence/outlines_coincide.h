// outlines_coincide: whether two outlines lie on each other, so that where a
// vertex is means something to the correspondence.
//
//   if (fuzzymorph::outlines_coincide(source, target))
//     weights.displacement = fuzzymorph::positional_displacement_weight;
//   fuzzymorph::physical_correspondence(source, target, weights);
//
// Two scales of one coastline, an outline and its edited copy, a shape and
// its slightly moved or resized copy are drawn in one frame of reference and
// lie on each other: a vertex belongs with the other outline's vertices at
// the same place, and a correspondence that ignores position can drift along
// the outline (Italy 1:110m to 1:10m: paired vertices 30% of the diagonal
// apart on average, and a morph along them that turns by 69 degrees). Outlines far apart, of
// different things, or turned against each other are paired by shape alone,
// which is invariant to moving either.
//
// The rule. D is the larger of the two bounding-box diagonals. The outlines
// coincide when all three hold:
//   1. the symmetric Hausdorff distance between the boundaries
//      (`boundary_hausdorff_distance`) is at most 0.25 D: no part of either
//      lies farther than that from the other;
//   2. the symmetric mean distance between the boundaries, the larger of the
//      two directed ones (the distance from a point of one boundary to the
//      other, averaged over its arc length), is at most 0.027 D: most of each
//      lies close to the other;
//   3. they are not turned against each other: no turn of the source by 10
//      degrees or more (every 5 degrees, about the centroid of its boundary,
//      moved onto the target's) brings the mean distance down to half of what
//      the same measure gives unturned, or lower, by at least 0.002 D. A turn
//      that lays the outlines onto each other says the copy was turned, not
//      drawn in place. A shape that a turn maps onto itself is in place
//      either way: the square turned by 90 degrees coincides with the square;
//      but the five-pointed star turned by 5 degrees is also the star turned
//      by -139, and does not.
//
// `outlines_overlap` is the looser verdict of conditions 1 and 3 alone:
// drawn over each other, in place, but not necessarily close on average (a
// glyph in two fonts, two icons drawn in one box). It was the rule by which
// the morph paired by position until 2026-12-24 (16 of the 28 smaller shared
// pairs). `outlines_turned` is condition 3 alone, with both outlines centred
// and scaled to unit area, the frame in which the displacement work compares
// them: the morph now pairs by position unless it holds
// (`Position_rule::automatic`; none of the 31 shared pairs is turned, and
// doc/quality.md gives the detours).
//
// Why these numbers (measured on the 31 pairs of ../shared/shapes/pairs.tsv
// and the 53 shapes of its 28 smaller pairs turned, shifted and scaled; all
// distances are fractions of D):
//   - the Hausdorff distance alone cannot decide. Japan's 1:110m outline of
//     Honshu takes Kyushu in, which the 1:10m one does not: 0.20 there. The
//     circle and the hexagon lie closer (0.047), and so does many a shape
//     against itself turned by 30 degrees (the elephant, 0.105). A quarter of
//     D keeps the four generalization pairs (Italy 0.023, Japan 0.20, Great
//     Britain 0.070, Iceland 0.085) and settles 15 of the other 27 pairs and
//     every copy far away at once, in O(n log n);
//   - the mean distance of the generalization pairs is 0.0047 (Italy),
//     0.0243 (Japan), 0.0125 (Great Britain) and 0.0208 (Iceland); the least
//     among the other pairs is 0.0301 (M to N), then the circle and the
//     hexagon (0.0312) and the two E (0.0339). 0.027 lies between 0.0243 and
//     0.0301;
//   - of the 371 copies turned by 30 degrees or more, 12 pass both distances
//     (M by a half turn, nearly the W it becomes: 0.0238; the hexagon by 30:
//     0.0237; S and Z by a half turn: 0.0176, 0.0091; the hexagon and the
//     pentagon by other angles), and the turn test rejects them all: turned
//     back they fit to within 0.0001. For the generalization pairs no turn
//     fits better than none (the best is 1.03 to 2.1 times worse). The 14
//     left coinciding are their own turned copies (the circle, the square by
//     90 and 180 degrees, the hexagon and N by 180, Colorado and Wyoming by
//     180: means of 0.0005 and less);
//   - every copy shifted by 2% of D coincides (the positional correspondence
//     keeps pairing each vertex with its image there), 18 of 53 shifted by 5%,
//     none by 10% or farther; scaled by 0.9 or 1.1 about the centroid, 45 and
//     46 of the 53.
//
// Cost: the Hausdorff distance, O((m + n) log(m + n)); the mean, only when
// the Hausdorff distance passed, from 512 points of each boundary (equally
// spaced by arc length) against every edge of the other, O(m + n); the turn
// test, also only when the Hausdorff distance passed, on both boundaries resampled to 128
// points, 69 turns. About 0.03 s for the generalization pairs, 0.01 to 0.08 s
// for the 1:10m pairs of 7,000 to 23,000 vertices, which the Hausdorff
// distance settles (-O2). `outline_turn` is the turn test alone, always
// made: O(m + n) to centre and resample, then the 69 turns, those that cannot
// beat the best so far stopped early; 1 to 8 ms, 4.3 ms on average, over the
// 31 shared pairs (-O2, a scratch timing program).
//
// Everything is computed in double on the coordinates as given (a polygon's
// through `CGAL::to_double`); the rings need not be valid outlines, only
// non-empty with finite coordinates (`Invalid_argument_error` otherwise).
#ifndef FUZZYMORPH_CORRESPONDENCE_OUTLINES_COINCIDE_H
#define FUZZYMORPH_CORRESPONDENCE_OUTLINES_COINCIDE_H

#include <fuzzymorph/exceptions.h>
#include <fuzzymorph/interpolation/internal/local_frame.h>
#include <fuzzymorph/quality/hausdorff_distance.h>

#include <CGAL/Polygon_2.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <string>
#include <vector>

namespace fuzzymorph {

/// The thresholds of the rule, as fractions of the larger bounding-box
/// diagonal (see the header comment for the measurements behind them).
constexpr double coincide_max_hausdorff_distance = 0.25;
constexpr double coincide_max_mean_distance = 0.027;
/// The turn test: turned when a turn of at least `coincide_least_turn_degrees`
/// leaves at most this share of the unturned mean distance...
constexpr double coincide_turned_mean_share = 0.5;
/// ... and lowers it by at least this much.
constexpr double coincide_turned_mean_drop = 0.002;
constexpr double coincide_least_turn_degrees = 10;

/// The measures the rule decides on, all but `diagonal` as fractions of it.
/// A measure the rule did not need is NaN (the mean and the turn test when
/// the Hausdorff distance already failed).
struct Outline_coincidence {
  /// D: the larger of the two bounding-box diagonals, in input units.
  double diagonal = 0;
  /// The symmetric Hausdorff distance between the boundaries.
  double hausdorff_distance = std::numeric_limits<double>::quiet_NaN();
  /// The symmetric mean distance between the boundaries.
  double mean_distance = std::numeric_limits<double>::quiet_NaN();
  /// The turn test's mean distance without a turn (boundaries resampled,
  /// centroids on each other), and the least over the turns tried, with its
  /// turn in degrees (counter-clockwise, of the source).
  double unturned_mean_distance = std::numeric_limits<double>::quiet_NaN();
  double turned_mean_distance = std::numeric_limits<double>::quiet_NaN();
  double turn_degrees = std::numeric_limits<double>::quiet_NaN();
  /// Whether the turn test found the outlines turned against each other.
  bool turned = false;
  /// The verdict: all three conditions hold.
  bool coincide = false;
  /// Conditions 1 and 3 hold: the outlines are drawn over each other, in
  /// place (`outlines_overlap`).
  bool overlap = false;
};

/// The turn test alone, where moving and scaling either outline change
/// nothing (`outlines_turned`). Distances are fractions of the larger
/// bounding-box diagonal of the two rings so placed.
struct Outline_turn {
  /// The mean distance between the boundaries without a turn, and the least
  /// over the turns of 10 degrees or more tried, with its turn in degrees
  /// (counter-clockwise, of the source).
  double unturned_mean_distance = std::numeric_limits<double>::quiet_NaN();
  double turned_mean_distance = std::numeric_limits<double>::quiet_NaN();
  double turn_degrees = std::numeric_limits<double>::quiet_NaN();
  /// The verdict: some turn lays the outlines onto each other much better
  /// than none (condition 3 of the header comment).
  bool turned = false;
};

namespace internal {

using Coincidence_ring = std::vector<std::array<double, 2>>;

inline void check_coincidence_ring(const Coincidence_ring& ring, const char* role,
                                   const char* function = "outlines_coincide") {
  if (ring.empty()) throw Invalid_argument_error(std::string(function) + ": the " + role + " has no points");
  for (std::size_t k = 0; k < ring.size(); ++k)
    if (!std::isfinite(ring[k][0]) || !std::isfinite(ring[k][1]))
      throw Invalid_argument_error(std::string(function) + ": " + role + " point " + std::to_string(k) +
                                   " has a non-finite coordinate");
}

inline double coincidence_diagonal(const Coincidence_ring& ring) {
  double x0 = ring[0][0], x1 = x0, y0 = ring[0][1], y1 = y0;
  for (const auto& p : ring)
    x0 = std::min(x0, p[0]), x1 = std::max(x1, p[0]), y0 = std::min(y0, p[1]), y1 = std::max(y1, p[1]);
  return std::hypot(x1 - x0, y1 - y0);
}

/// `count` points equally spaced along the closed ring by arc length, from
/// vertex 0 (every point vertex 0 when the ring has no length).
inline Coincidence_ring resample_ring(const Coincidence_ring& ring, std::size_t count) {
  const std::size_t n = ring.size();
  double perimeter = 0;
  for (std::size_t k = 0; k < n; ++k) {
    const auto& p = ring[k];
    const auto& q = ring[(k + 1) % n];
    perimeter += std::hypot(q[0] - p[0], q[1] - p[1]);
  }
  Coincidence_ring out;
  out.reserve(count);
  if (!(perimeter > 0)) {
    out.assign(count, ring[0]);
    return out;
  }
  const double step = perimeter / static_cast<double>(count);
  double walked = 0;  // arc length up to vertex k
  for (std::size_t k = 0; k < n && out.size() < count; ++k) {
    const auto& p = ring[k];
    const auto& q = ring[(k + 1) % n];
    const double length = std::hypot(q[0] - p[0], q[1] - p[1]);
    // The points whose arc length falls on this edge (the last edge takes
    // what rounding left over).
    while (out.size() < count) {
      const double at = step * static_cast<double>(out.size());
      if (at > walked + length && k + 1 < n) break;
      const double f = length > 0 ? std::clamp((at - walked) / length, 0.0, 1.0) : 0.0;
      out.push_back({p[0] + f * (q[0] - p[0]), p[1] + f * (q[1] - p[1])});
    }
    walked += length;
  }
  return out;
}

/// The squared distance from p to the segment a b.
inline double coincidence_squared_distance(const std::array<double, 2>& p, const std::array<double, 2>& a,
                                           const std::array<double, 2>& b) {
  const double ux = b[0] - a[0], uy = b[1] - a[1], wx = p[0] - a[0], wy = p[1] - a[1];
  const double length2 = ux * ux + uy * uy;
  const double f = length2 > 0 ? std::clamp((wx * ux + wy * uy) / length2, 0.0, 1.0) : 0.0;
  const double dx = wx - f * ux, dy = wy - f * uy;
  return dx * dx + dy * dy;
}

/// The mean over `points` of the distance to the closed ring `ring`, every
/// edge tried: O(points x edges), for the few hundred points the rule
/// samples, once the Hausdorff distance has passed.
/// With `stop_above`, the sum stops once the mean must exceed it, and the
/// value returned is then above it but not the mean.
inline double mean_distance_to_ring(const Coincidence_ring& points, const Coincidence_ring& ring,
                                    double stop_above = std::numeric_limits<double>::infinity()) {
  const std::size_t n = ring.size();
  const double stop_sum = stop_above * static_cast<double>(points.size());
  double sum = 0;
  for (const auto& p : points) {
    double nearest = coincidence_squared_distance(p, ring[n - 1], ring[0]);
    for (std::size_t k = 0; k + 1 < n; ++k) nearest = std::min(nearest, coincidence_squared_distance(p, ring[k], ring[k + 1]));
    sum += std::sqrt(nearest);
    if (sum > stop_sum) break;
  }
  return sum / static_cast<double>(points.size());
}

/// The symmetric mean distance between two closed rings, each sampled at
/// `count` points by arc length (midpoint rule).
inline double symmetric_mean_distance(const Coincidence_ring& a, const Coincidence_ring& b, std::size_t count) {
  return std::max(mean_distance_to_ring(resample_ring(a, count), b), mean_distance_to_ring(resample_ring(b, count), a));
}

inline std::array<double, 2> mean_point(const Coincidence_ring& points) {
  double x = 0, y = 0;
  for (const auto& p : points) x += p[0], y += p[1];
  return {x / static_cast<double>(points.size()), y / static_cast<double>(points.size())};
}

/// The turn test of the header comment, on the resampled rings.
inline Outline_turn turn_test(const Coincidence_ring& a, const Coincidence_ring& b, double diagonal) {
  Outline_turn result;
  constexpr std::size_t samples = 128;
  constexpr double pi = 3.14159265358979323846;
  const Coincidence_ring sa = resample_ring(a, samples), sb = resample_ring(b, samples);
  const std::array<double, 2> ca = mean_point(sa), cb = mean_point(sb);
  // Above `stop_above` (a fraction of the diagonal) the value is only known
  // to be above it: the turns that cannot beat the best so far stop early,
  // and the least over the turns is exact all the same.
  const auto mean_at = [&](double degrees, double stop_above) {
    const double c = std::cos(degrees * pi / 180), s = std::sin(degrees * pi / 180);
    Coincidence_ring turned;
    turned.reserve(samples);
    for (const auto& p : sa) {
      const double x = p[0] - ca[0], y = p[1] - ca[1];
      turned.push_back({cb[0] + c * x - s * y, cb[1] + s * x + c * y});
    }
    const double stop = stop_above * diagonal;
    const double one_way = mean_distance_to_ring(turned, sb, stop);
    if (one_way > stop) return one_way / diagonal;
    return std::max(one_way, mean_distance_to_ring(sb, turned, stop)) / diagonal;
  };
  constexpr double unbounded = std::numeric_limits<double>::infinity();
  result.unturned_mean_distance = mean_at(0, unbounded);
  result.turned_mean_distance = unbounded;
  for (int degrees = -175; degrees <= 180; degrees += 5) {
    if (std::abs(degrees) < coincide_least_turn_degrees) continue;
    const double mean = mean_at(degrees, result.turned_mean_distance);
    if (mean < result.turned_mean_distance) {
      result.turned_mean_distance = mean;
      result.turn_degrees = degrees;
    }
  }
  result.turned = result.turned_mean_distance <= coincide_turned_mean_share * result.unturned_mean_distance &&
                  result.unturned_mean_distance - result.turned_mean_distance >= coincide_turned_mean_drop;
  return result;
}

template <class K>
Coincidence_ring coincidence_ring(const CGAL::Polygon_2<K>& polygon) {
  Coincidence_ring ring;
  ring.reserve(polygon.size());
  for (const auto& p : polygon) ring.push_back({CGAL::to_double(p.x()), CGAL::to_double(p.y())});
  return ring;
}

}  // namespace internal

/// The rule's measures and verdict for the closed rings `source` and
/// `target` (each the vertices of a boundary in order, the closing edge
/// implied). Throws `Invalid_argument_error` for an empty ring or a
/// non-finite coordinate.
inline Outline_coincidence outline_coincidence(const std::vector<std::array<double, 2>>& source,
                                               const std::vector<std::array<double, 2>>& target) {
  internal::check_coincidence_ring(source, "source");
  internal::check_coincidence_ring(target, "target");
  Outline_coincidence result;
  const double diagonal = std::max(internal::coincidence_diagonal(source), internal::coincidence_diagonal(target));
  result.diagonal = diagonal;
  const double hausdorff = boundary_hausdorff_distance(source, target);
  if (!(diagonal > 0)) {
    // Two single places: they coincide when they are one.
    result.hausdorff_distance = hausdorff == 0 ? 0.0 : std::numeric_limits<double>::infinity();
    result.coincide = result.overlap = hausdorff == 0;
    return result;
  }
  result.hausdorff_distance = hausdorff / diagonal;
  if (!(result.hausdorff_distance <= coincide_max_hausdorff_distance)) return result;
  result.mean_distance = internal::symmetric_mean_distance(source, target, 512) / diagonal;
  const Outline_turn turn = internal::turn_test(source, target, diagonal);
  result.unturned_mean_distance = turn.unturned_mean_distance;
  result.turned_mean_distance = turn.turned_mean_distance;
  result.turn_degrees = turn.turn_degrees;
  result.turned = turn.turned;
  result.overlap = !result.turned;
  result.coincide = result.overlap && result.mean_distance <= coincide_max_mean_distance;
  return result;
}

/// True when the two rings are drawn over each other, in place: conditions 1
/// and 3 of the header comment (no part of either farther than a quarter of
/// the diagonal from the other, and not turned against each other), whatever
/// their mean distance. Two scales of one coastline, a glyph in two fonts, two
/// icons drawn in one box. The morph pairs such outlines by position as well
/// as by shape (`Position_rule::automatic`).
inline bool outlines_overlap(const std::vector<std::array<double, 2>>& source,
                             const std::vector<std::array<double, 2>>& target) {
  return outline_coincidence(source, target).overlap;
}

/// The same for two polygons (their vertices as given, in double).
template <class K>
bool outlines_overlap(const CGAL::Polygon_2<K>& source, const CGAL::Polygon_2<K>& target) {
  return outlines_overlap(internal::coincidence_ring(source), internal::coincidence_ring(target));
}

/// True when the two rings lie on each other (see the header comment): pair
/// them by position as well as by shape.
inline bool outlines_coincide(const std::vector<std::array<double, 2>>& source,
                              const std::vector<std::array<double, 2>>& target) {
  return outline_coincidence(source, target).coincide;
}

/// The same for two polygons (their vertices as given, in double).
template <class K>
bool outlines_coincide(const CGAL::Polygon_2<K>& source, const CGAL::Polygon_2<K>& target) {
  return outlines_coincide(internal::coincidence_ring(source), internal::coincidence_ring(target));
}

/// The measures for two polygons.
template <class K>
Outline_coincidence outline_coincidence(const CGAL::Polygon_2<K>& source, const CGAL::Polygon_2<K>& target) {
  return outline_coincidence(internal::coincidence_ring(source), internal::coincidence_ring(target));
}

namespace internal {

/// `ring` moved to have its area centroid at the origin and scaled to unit
/// area: the frame in which the physical correspondence's displacement work
/// compares two outlines. Throws `Invalid_argument_error` where the ring
/// encloses no area (or not a finite one).
inline Coincidence_ring centred_at_unit_area(const Coincidence_ring& ring, const char* role) {
  check_coincidence_ring(ring, role, "outlines_turned");
  const double area = signed_area(ring);
  if (!(area != 0) || !std::isfinite(area))
    throw Invalid_argument_error(std::string("outlines_turned: the ") + role + " encloses no area");
  const Frame_point centroid = area_centroid(ring);
  const double unit = 1 / std::sqrt(std::abs(area));
  Coincidence_ring out;
  out.reserve(ring.size());
  for (const auto& p : ring) out.push_back({(p[0] - centroid[0]) * unit, (p[1] - centroid[1]) * unit});
  return out;
}

}  // namespace internal

/// Whether one outline is turned against the other, wherever each lies and
/// however large it is: both are moved to have their area centroid at the
/// origin and scaled to unit area (the frame of the displacement work,
/// `Physical_work_weights::displacement`), and then no turn of 10 degrees or
/// more may lay one onto the other much better than none (the turn test of
/// the header comment: a mean distance at most half of the unturned one, and
/// lower by 0.002 of the diagonal). A turned copy is turned; two different
/// shapes drawn upright (two states, two glyphs, two icons, two scales of
/// one coastline) are not, nor is a shape that the turn maps onto itself.
/// The morph pairs by position unless the outlines are turned
/// (`Position_rule::automatic`). O(m + n) to centre and resample both
/// boundaries to 128 points, then 69 turns of 128 x 128 point-edge distances.
/// Throws `Invalid_argument_error` for an empty ring, a non-finite
/// coordinate or a ring that encloses no area.
inline Outline_turn outline_turn(const std::vector<std::array<double, 2>>& source,
                                 const std::vector<std::array<double, 2>>& target) {
  const internal::Coincidence_ring a = internal::centred_at_unit_area(source, "source");
  const internal::Coincidence_ring b = internal::centred_at_unit_area(target, "target");
  const double diagonal = std::max(internal::coincidence_diagonal(a), internal::coincidence_diagonal(b));
  return internal::turn_test(a, b, diagonal);
}

/// The same for two polygons (their vertices as given, in double).
template <class K>
Outline_turn outline_turn(const CGAL::Polygon_2<K>& source, const CGAL::Polygon_2<K>& target) {
  return outline_turn(internal::coincidence_ring(source), internal::coincidence_ring(target));
}

/// `outline_turn(source, target).turned`.
inline bool outlines_turned(const std::vector<std::array<double, 2>>& source,
                            const std::vector<std::array<double, 2>>& target) {
  return outline_turn(source, target).turned;
}

/// The same for two polygons.
template <class K>
bool outlines_turned(const CGAL::Polygon_2<K>& source, const CGAL::Polygon_2<K>& target) {
  return outline_turn(source, target).turned;
}

}  // namespace fuzzymorph

#endif  // FUZZYMORPH_CORRESPONDENCE_OUTLINES_COINCIDE_H
