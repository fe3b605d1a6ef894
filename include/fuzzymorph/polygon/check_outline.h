// check_outline: is a ring an outline fuzzymorph can morph, and if not, why.
//
// An outline is a closed ring with finite coordinates of at most 1e100 in
// magnitude, at least 3 distinct vertices spanning at least 1e-100 (width or
// height), non-zero area and no two edges meeting except consecutive edges at
// their shared vertex. Consecutive duplicate vertices and a closing point equal
// to the first are allowed (they are merged by `normalize_outline`). Collinear
// vertices (180-degree angles) are allowed; an edge that doubles back over the
// previous one (a zero-angle spike) is not simple.
//
// All decisions use exact predicates: on the kernel itself when its number
// type is exact, on Epick (same double values) when it is a floating-point
// type. Vertex and edge numbers in the result are input indices.
//
// Kernel requirements: `Point_2` (with `bbox()`), `Segment_2`, `Collinear_2`,
// `Orientation_2`, `Compare_xy_2`, `Less_xy_2`, `Do_intersect_2` (segments),
// `Collinear_are_ordered_along_line_2`, and `FT` convertible with
// `CGAL::to_double`.
#ifndef FUZZYMORPH_POLYGON_CHECK_OUTLINE_H
#define FUZZYMORPH_POLYGON_CHECK_OUTLINE_H

#include <fuzzymorph/exceptions.h>
#include <fuzzymorph/internal/format_number.h>
#include <fuzzymorph/polygon/internal/distinct_vertices.h>
#include <fuzzymorph/polygon/internal/is_simple_ring.h>
#include <fuzzymorph/polygon/internal/predicate_kernel.h>

#include <CGAL/Polygon_2.h>
#include <CGAL/Polygon_2_algorithms.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <numeric>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace fuzzymorph {

/// The verdict of `check_outline`.
struct Outline_check {
  Outline_defect defect = Outline_defect::none;
  /// A sentence for the user; empty when the outline is valid.
  std::string reason;
  /// For `not_simple`: the two edges that meet, each named by the input index
  /// of its first vertex (an edge runs to the next distinct vertex), and a
  /// point where they meet (rounded to double).
  std::size_t first_edge = 0;
  std::size_t second_edge = 0;
  double x = 0;
  double y = 0;

  bool is_valid() const noexcept { return defect == Outline_defect::none; }
};

/// The range of sizes fuzzymorph computes with in double. Squared lengths,
/// cross products and areas multiply two coordinates (differences), the
/// affine solve of the control triple three: within [1e-100, 1e100] every such
/// product stays a normal double, beyond it they overflow to infinity or
/// underflow to zero and the similarities become NaN (the solvers then crashed
/// and the in-betweens came out NaN; found by fuzzing). Outlines outside the
/// range are rejected (`Outline_defect::out_of_range`): scale them first.
constexpr double max_outline_coordinate = 1e100;
constexpr double min_outline_extent = 1e-100;

namespace internal {

/// First pair of edges of a non-simple ring that meet, found by a sweep over
/// x-sorted bounding boxes (only run once the ring is known not to be simple).
template <class P>
std::optional<std::pair<std::size_t, std::size_t>> find_meeting_edges(const std::vector<typename P::Point_2>& q) {
  using Segment = typename P::Segment_2;
  const std::size_t n = q.size();
  std::vector<Segment> edges;
  std::vector<CGAL::Bbox_2> boxes;
  for (std::size_t k = 0; k < n; ++k) {
    edges.emplace_back(q[k], q[(k + 1) % n]);
    boxes.push_back(edges.back().bbox());
  }
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::sort(order.begin(), order.end(),
            [&](std::size_t a, std::size_t b) { return boxes[a].xmin() < boxes[b].xmin(); });
  const auto meet = [&](std::size_t a, std::size_t b) {
    if ((a + 1) % n == b || (b + 1) % n == a) {
      // Consecutive edges meet at their shared vertex; they fail only when
      // the second doubles back over the first.
      const std::size_t first = (a + 1) % n == b ? a : b;
      const auto& u = q[first];
      const auto& v = q[(first + 1) % n];
      const auto& w = q[(first + 2) % n];
      return CGAL::collinear(u, v, w) && !CGAL::collinear_are_ordered_along_line(u, v, w);
    }
    return CGAL::do_intersect(edges[a], edges[b]);
  };
  std::optional<std::pair<std::size_t, std::size_t>> best;
  for (std::size_t s = 0; s < n; ++s) {
    const std::size_t a = order[s];
    for (std::size_t t = s + 1; t < n && boxes[order[t]].xmin() <= boxes[a].xmax(); ++t) {
      const std::size_t b = order[t];
      if (boxes[b].ymin() > boxes[a].ymax() || boxes[b].ymax() < boxes[a].ymin()) continue;
      if (meet(a, b)) {
        const std::pair<std::size_t, std::size_t> pair{std::min(a, b), std::max(a, b)};
        if (!best || pair < *best) best = pair;
      }
    }
  }
  return best;
}

/// A point shared by two meeting segments, in double.
template <class Segment>
std::pair<double, double> meeting_point(const Segment& a, const Segment& b) {
  for (const auto& p : {b.source(), b.target()})
    if (a.has_on(p)) return {CGAL::to_double(p.x()), CGAL::to_double(p.y())};
  for (const auto& p : {a.source(), a.target()})
    if (b.has_on(p)) return {CGAL::to_double(p.x()), CGAL::to_double(p.y())};
  // A proper crossing: intersect the supporting lines in double.
  const double ax = CGAL::to_double(a.source().x()), ay = CGAL::to_double(a.source().y());
  const double dx = CGAL::to_double(a.target().x()) - ax, dy = CGAL::to_double(a.target().y()) - ay;
  const double bx = CGAL::to_double(b.source().x()), by = CGAL::to_double(b.source().y());
  const double ex = CGAL::to_double(b.target().x()) - bx, ey = CGAL::to_double(b.target().y()) - by;
  const double denominator = dx * ey - dy * ex;
  const double s = denominator != 0 ? ((bx - ax) * ey - (by - ay) * ex) / denominator : 0.0;
  return {ax + s * dx, ay + s * dy};
}

}  // namespace internal

namespace internal {

/// `check_outline`; with `locate` false, a ring that is not simple is only
/// reported so ("the ring is not simple", no edges, no point): finding two
/// edges that meet is a second sweep, which callers wanting the verdict alone
/// (every frame of a checked morph) need not pay for.
template <class K>
Outline_check outline_verdict(const CGAL::Polygon_2<K>& polygon, bool locate) {
  using P = internal::Predicate_kernel<K>;
  Outline_check result;
  for (std::size_t k = 0; k < polygon.size(); ++k) {
    const double x = CGAL::to_double(polygon[k].x()), y = CGAL::to_double(polygon[k].y());
    if (!std::isfinite(x) || !std::isfinite(y)) {
      result.defect = Outline_defect::non_finite_coordinate;
      result.reason = "vertex " + std::to_string(k) + " has a non-finite coordinate";
      return result;
    }
  }
  double xmin = 0, xmax = 0, ymin = 0, ymax = 0;
  for (std::size_t k = 0; k < polygon.size(); ++k) {
    const double x = CGAL::to_double(polygon[k].x()), y = CGAL::to_double(polygon[k].y());
    if (std::abs(x) > max_outline_coordinate || std::abs(y) > max_outline_coordinate) {
      result.defect = Outline_defect::out_of_range;
      result.reason = "vertex " + std::to_string(k) + " " + internal::format_point(x, y, 12) +
                      " has a coordinate beyond 1e100 in magnitude, too large to morph in double; scale the outline";
      return result;
    }
    if (k == 0) xmin = xmax = x, ymin = ymax = y;
    xmin = std::min(xmin, x), xmax = std::max(xmax, x), ymin = std::min(ymin, y), ymax = std::max(ymax, y);
  }
  const std::vector<std::size_t> kept = internal::distinct_vertex_indices(polygon);
  if (kept.size() < 3) {
    result.defect = Outline_defect::too_few_vertices;
    result.reason = "the ring has " + std::to_string(kept.size()) +
                    " distinct vertices; an outline needs at least 3";
    return result;
  }
  if (std::max(xmax - xmin, ymax - ymin) < min_outline_extent) {
    result.defect = Outline_defect::out_of_range;
    result.reason = "the ring spans only " + internal::format_point(xmax - xmin, ymax - ymin, 12) +
                    " (width, height), less than 1e-100, too small to morph in double; scale the outline";
    return result;
  }
  std::vector<typename P::Point_2> q;
  q.reserve(kept.size());
  for (std::size_t k : kept) q.push_back(internal::to_predicate_kernel<K>(polygon[k]));

  const bool all_collinear = std::all_of(q.begin() + 2, q.end(), [&](const auto& p) {
    return CGAL::collinear(q[0], q[1], p);
  });
  if (all_collinear) {
    result.defect = Outline_defect::zero_area;
    result.reason = "the ring has zero area: all " + std::to_string(kept.size()) +
                    " distinct vertices lie on one line";
    return result;
  }
  if (internal::is_simple_ring<P>(q)) return result;

  result.defect = Outline_defect::not_simple;
  const auto edges = locate ? internal::find_meeting_edges<P>(q) : std::nullopt;
  if (!edges) {
    result.reason = "the ring is not simple";
    return result;
  }
  const std::size_t a = edges->first, b = edges->second;
  const std::size_t n = q.size();
  const auto [x, y] = internal::meeting_point(typename P::Segment_2(q[a], q[(a + 1) % n]),
                                              typename P::Segment_2(q[b], q[(b + 1) % n]));
  result.first_edge = kept[a];
  result.second_edge = kept[b];
  result.x = x;
  result.y = y;
  const auto edge_name = [&](std::size_t e) {
    return std::to_string(kept[e]) + "-" + std::to_string(kept[(e + 1) % n]);
  };
  const bool consecutive = (a + 1) % n == b || (b + 1) % n == a;
  result.reason = "the ring is not simple: edge " + edge_name(a) + " and edge " + edge_name(b) +
                  (consecutive ? " overlap (the ring doubles back) near "
                               : " intersect at ") +
                  internal::format_point(x, y, 12);
  return result;
}

}  // namespace internal

/// Checks `polygon` (vertices in input order, either orientation) and returns
/// the first defect found, in this order: non-finite coordinate, coordinate
/// beyond `max_outline_coordinate`, fewer than 3 distinct vertices, extent
/// below `min_outline_extent`, zero area, not simple.
template <class K>
Outline_check check_outline(const CGAL::Polygon_2<K>& polygon) {
  return internal::outline_verdict(polygon, true);
}

/// True when `check_outline(polygon)` finds no defect; the reason otherwise
/// goes to `*reason` when given (without a reason asked for, the meeting edges
/// of a ring that is not simple are not looked for).
template <class K>
bool is_valid_outline(const CGAL::Polygon_2<K>& polygon, std::string* reason = nullptr) {
  Outline_check check = internal::outline_verdict(polygon, reason != nullptr);
  if (reason) *reason = check.reason;
  return check.is_valid();
}

}  // namespace fuzzymorph

#endif  // FUZZYMORPH_POLYGON_CHECK_OUTLINE_H
