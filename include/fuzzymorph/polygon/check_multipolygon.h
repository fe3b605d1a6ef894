// check_multipolygon: is a multipolygon valid in the sense of OGC Simple
// Features (06-103r4, 6.1.11.1 and 6.1.14), and if not, why; and
// normalize_orientation, which orients its shells counter-clockwise and its
// holes clockwise.
//
// The rules, checked in this order (the first defect found is returned):
// 1. every ring is an outline by `check_outline`'s rules: finite coordinates
//    within 1e100, at least 3 distinct vertices, non-zero area, simple;
// 2. no two rings cross (`rings_cross`: at a point inside an edge of each,
//    or at a vertex where one ring passes from one side of the other to its
//    other side) and no two rings touch along a segment (`rings_overlap`).
//    Rings MAY touch at finitely many points, as OGC allows (a hole touching
//    its shell at one point, two islands meeting at a vertex);
// 3. the rings of one polygon do not touch in a cycle (`disconnected_interior`:
//    a hole touching its shell at two points, or three holes touching in a
//    ring, cut the interior in pieces; OGC requires it connected);
// 4. every hole lies inside the outer ring of its polygon
//    (`hole_outside_shell`);
// 5. no hole lies inside another hole of the same polygon (`nested_holes`);
// 6. the interiors of two polygons do not overlap (`parts_overlap`): a
//    polygon lying inside another's outer ring must lie in one of its holes
//    (an island in a lake of an island is fine).
// An empty multipolygon is `too_few_vertices`. Orientation is not a defect:
// the readers call `normalize_orientation`.
//
// All decisions use exact predicates (the kernel's, or Epick's on the same
// doubles for a floating-point kernel, as check_outline). Candidate pairs of
// edges come from CGAL::box_self_intersection_d over the edges' boxes, and
// each containment question is one point-in-polygon test, so rings of tens of
// thousands of vertices are checked in a few milliseconds. A point of a ring
// on the boundary of the other is skipped (the next vertex decides); when
// every vertex is on it, an edge's midpoint decides, computed exactly (in
// rationals for Epick, in the kernel otherwise: a kernel with inexact
// constructions other than Epick may misjudge that rare case).
//
// Rings are named in the result and in reasons by part (0-based, the order
// of the multipolygon) and ring (0 the outer ring, k the hole k - 1, the
// order of WKT and GeoJSON); vertex and edge numbers are input indices.
//
// Kernel requirements: those of check_outline, plus `Orientation_2`,
// `Bounded_side_2`.
#ifndef FUZZYMORPH_POLYGON_CHECK_MULTIPOLYGON_H
#define FUZZYMORPH_POLYGON_CHECK_MULTIPOLYGON_H

#include <fuzzymorph/exceptions.h>
#include <fuzzymorph/internal/format_number.h>
#include <fuzzymorph/polygon/Multipolygon_with_holes_2.h>
#include <fuzzymorph/polygon/check_outline.h>
#include <fuzzymorph/polygon/internal/distinct_vertices.h>
#include <fuzzymorph/polygon/internal/predicate_kernel.h>
#include <fuzzymorph/polygon/normalize_outline.h>

#include <CGAL/Bbox_2.h>
#include <CGAL/Cartesian_converter.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Exact_rational.h>
#include <CGAL/Polygon_2_algorithms.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/box_intersection_d.h>

#include <algorithm>
#include <cstddef>
#include <map>
#include <numeric>
#include <optional>
#include <string>
#include <tuple>
#include <type_traits>
#include <utility>
#include <vector>

namespace fuzzymorph {

/// The verdict of `check_multipolygon`.
struct Multipolygon_check {
  Outline_defect defect = Outline_defect::none;
  /// A sentence for the user naming the rings and a location; empty when valid.
  std::string reason;
  /// The ring at fault: its part and ring (0 the outer ring, k the hole k - 1).
  std::size_t part = 0;
  std::size_t ring = 0;
  /// For defects between two rings (2 to 6 of the file comment), the other.
  std::size_t other_part = 0;
  std::size_t other_ring = 0;
  /// Where (rounded to double): the meeting point, or a vertex of the ring at fault.
  double x = 0;
  double y = 0;

  bool is_valid() const noexcept { return defect == Outline_defect::none; }
};

namespace internal {

/// `ring` as the single-ring functions take it (a copy only for another container).
template <class K, class C>
decltype(auto) with_default_container(const CGAL::Polygon_2<K, C>& ring) {
  if constexpr (std::is_same_v<CGAL::Polygon_2<K, C>, CGAL::Polygon_2<K>>) {
    return (ring);
  } else {
    return CGAL::Polygon_2<K>(ring.vertices_begin(), ring.vertices_end());
  }
}

/// A ring as the checks see it: its distinct vertices in the predicate
/// kernel, their input indices, its box and its name in messages.
template <class P>
struct Checked_ring {
  std::vector<typename P::Point_2> points;
  std::vector<std::size_t> input_index;
  CGAL::Bbox_2 box;
  std::size_t part = 0, ring = 0;
  std::string name;  ///< "part 0's hole 2", "subpath 3"
};

template <class K, class C, class P = Predicate_kernel<K>>
Checked_ring<P> make_checked_ring(const CGAL::Polygon_2<K, C>& polygon, std::size_t part, std::size_t ring,
                                  std::string name) {
  Checked_ring<P> result;
  result.input_index = distinct_vertex_indices(with_default_container(polygon));
  for (std::size_t k : result.input_index) {
    result.points.push_back(to_predicate_kernel<K>(polygon[k]));
    result.box += result.points.back().bbox();
  }
  result.part = part;
  result.ring = ring;
  result.name = std::move(name);
  return result;
}

/// "part 1's outer ring", "part 1's hole 0".
inline std::string multipolygon_ring_name(std::size_t part, std::size_t ring) {
  return "part " + std::to_string(part) + (ring == 0 ? "'s outer ring" : "'s hole " + std::to_string(ring - 1));
}

/// A defect between two rings (indices into the ring vector).
struct Ring_pair_defect {
  Outline_defect defect = Outline_defect::none;
  std::size_t first = 0, second = 0;
  double x = 0, y = 0;
  std::string reason;
  /// The order in which defects are reported: by rings, then edges.
  std::tuple<std::size_t, std::size_t, std::size_t, std::size_t> key{};
};

/// Two rings meeting at a single point where neither crosses the other.
template <class P>
struct Ring_touch {
  std::size_t first = 0, second = 0;
  typename P::Point_2 point;
};

template <class P>
bool on_segment(const typename P::Point_2& p, const typename P::Point_2& s, const typename P::Point_2& t) {
  return CGAL::collinear(s, t, p) && CGAL::collinear_are_ordered_along_line(s, p, t);
}

/// True when `d` lies strictly inside the sector swept counter-clockwise from
/// the ray p->u to the ray p->v (d on neither ray).
template <class P>
bool in_ccw_sector(const typename P::Point_2& p, const typename P::Point_2& u, const typename P::Point_2& v,
                   const typename P::Point_2& d) {
  const CGAL::Orientation uv = CGAL::orientation(p, u, v);
  if (uv == CGAL::LEFT_TURN) return CGAL::orientation(p, u, d) == CGAL::LEFT_TURN && CGAL::orientation(p, d, v) == CGAL::LEFT_TURN;
  if (uv == CGAL::RIGHT_TURN)  // the other sector, from v to u, is the convex one
    return !(CGAL::orientation(p, v, d) == CGAL::LEFT_TURN && CGAL::orientation(p, d, u) == CGAL::LEFT_TURN);
  return CGAL::orientation(p, u, d) == CGAL::LEFT_TURN;  // u and v opposite: a half-plane
}

/// True when d and e lie on the same ray from p (both differ from p).
template <class P>
bool same_ray(const typename P::Point_2& p, const typename P::Point_2& d, const typename P::Point_2& e) {
  return CGAL::collinear(p, d, e) && !CGAL::collinear_are_ordered_along_line(d, p, e);
}

/// At a point p where ring A runs from u to v and ring B from x to y (u, v,
/// x, y the neighbours, or the ends of the edge p is inside): does B pass
/// from one side of A to the other? When a direction of B runs along one of
/// A the rings share a segment there, which the pair of those edges reports.
template <class P>
bool crosses_at(const typename P::Point_2& p, const typename P::Point_2& u, const typename P::Point_2& v,
                const typename P::Point_2& x, const typename P::Point_2& y) {
  for (const auto* d : {&x, &y})
    if (same_ray<P>(p, *d, u) || same_ray<P>(p, *d, v)) return false;
  return in_ccw_sector<P>(p, u, v, x) != in_ccw_sector<P>(p, u, v, y);
}

/// The first crossing or overlap between two of `rings` (rings are simple
/// already), and in `touches` the points where two rings touch.
template <class P>
std::optional<Ring_pair_defect> find_ring_contacts(const std::vector<Checked_ring<P>>& rings,
                                                   std::vector<Ring_touch<P>>& touches) {
  using Point = typename P::Point_2;
  using Box = CGAL::Box_intersection_d::Box_with_info_d<double, 2, std::size_t>;
  std::vector<std::pair<std::size_t, std::size_t>> edge_of;  // box info -> (ring, edge)
  std::vector<Box> boxes;
  for (std::size_t r = 0; r < rings.size(); ++r) {
    const auto& q = rings[r].points;
    for (std::size_t k = 0; k < q.size(); ++k) {
      boxes.emplace_back(q[k].bbox() + q[(k + 1) % q.size()].bbox(), edge_of.size());
      edge_of.emplace_back(r, k);
    }
  }
  std::optional<Ring_pair_defect> best;
  const auto report = [&](Ring_pair_defect defect) {
    if (!best || defect.key < best->key) best = std::move(defect);
  };
  const auto callback = [&](const Box& box_a, const Box& box_b) {
    auto [ra, ea] = edge_of[box_a.info()];
    auto [rb, eb] = edge_of[box_b.info()];
    if (ra == rb) return;  // each ring is simple
    if (rb < ra || (rb == ra && eb < ea)) std::swap(ra, rb), std::swap(ea, eb);
    const auto& qa = rings[ra].points;
    const auto& qb = rings[rb].points;
    const std::size_t na = qa.size(), nb = qb.size();
    const Point &a0 = qa[ea], &a1 = qa[(ea + 1) % na], &b0 = qb[eb], &b1 = qb[(eb + 1) % nb];
    if (!CGAL::do_intersect(typename P::Segment_2(a0, a1), typename P::Segment_2(b0, b1))) return;
    // The end points of either edge that lie on the other, without repeats.
    std::vector<Point> shared;
    for (const Point* p : {&a0, &a1})
      if (on_segment<P>(*p, b0, b1)) shared.push_back(*p);
    for (const Point* p : {&b0, &b1})
      if (on_segment<P>(*p, a0, a1) && std::find(shared.begin(), shared.end(), *p) == shared.end())
        shared.push_back(*p);
    const auto edge_name = [&](std::size_t r, std::size_t e) {
      const auto& index = rings[r].input_index;
      return "edge " + std::to_string(index[e]) + "-" + std::to_string(index[(e + 1) % index.size()]);
    };
    Ring_pair_defect defect;
    defect.first = ra;
    defect.second = rb;
    defect.key = {ra, rb, ea, eb};
    const std::string both = rings[ra].name + " (" + edge_name(ra, ea) + ") and " + rings[rb].name + " (" +
                             edge_name(rb, eb) + ")";
    if (shared.size() >= 2) {
      defect.defect = Outline_defect::rings_overlap;
      defect.x = CGAL::to_double(shared[0].x());
      defect.y = CGAL::to_double(shared[0].y());
      defect.reason = both + " touch along a segment from " + format_point(defect.x, defect.y, 12) + " to " +
                      format_point(CGAL::to_double(shared[1].x()), CGAL::to_double(shared[1].y()), 12) +
                      "; rings may touch only at points (OGC Simple Features)";
      report(std::move(defect));
      return;
    }
    if (shared.empty()) {
      const auto [x, y] = meeting_point(typename P::Segment_2(a0, a1), typename P::Segment_2(b0, b1));
      defect.defect = Outline_defect::rings_cross;
      defect.x = x;
      defect.y = y;
      defect.reason = both + " cross at " + format_point(x, y, 12);
      report(std::move(defect));
      return;
    }
    // One point: a vertex of one ring at least. Its neighbours along each ring.
    const Point& p = shared[0];
    const auto around = [&](const std::vector<Point>& q, std::size_t e, const Point& s, const Point& t) {
      const std::size_t n = q.size();
      if (p == s) return std::pair<Point, Point>(q[(e + n - 1) % n], t);
      if (p == t) return std::pair<Point, Point>(s, q[(e + 2) % n]);
      return std::pair<Point, Point>(s, t);
    };
    const auto [u, v] = around(qa, ea, a0, a1);
    const auto [x, y] = around(qb, eb, b0, b1);
    if (crosses_at<P>(p, u, v, x, y)) {
      defect.defect = Outline_defect::rings_cross;
      defect.x = CGAL::to_double(p.x());
      defect.y = CGAL::to_double(p.y());
      defect.reason = both + " cross at " + format_point(defect.x, defect.y, 12) + ", where one passes through a vertex";
      report(std::move(defect));
      return;
    }
    touches.push_back({ra, rb, p});
  };
  CGAL::box_self_intersection_d(boxes.begin(), boxes.end(), callback);
  return best;
}

/// True when the rings `first` and `second` of one polygon (or of several,
/// when `same_group` says so) touch in a cycle: with rings and touching
/// points as the nodes of a graph and an arc between a ring and each point it
/// passes through, a cycle encloses a piece of the interior that the rest
/// cannot reach. Returns the point that closes the first cycle.
template <class P, class Group>
std::optional<Ring_touch<P>> find_touch_cycle(std::size_t ring_count, std::vector<Ring_touch<P>> touches,
                                              Group group_of) {
  using Point = typename P::Point_2;
  const auto less = [](const Point& a, const Point& b) { return CGAL::compare_xy(a, b) == CGAL::SMALLER; };
  // Points, per group, with the rings through them.
  const auto key_less = [less](const std::pair<std::size_t, Point>& a, const std::pair<std::size_t, Point>& b) {
    if (a.first != b.first) return a.first < b.first;
    return less(a.second, b.second);
  };
  std::map<std::pair<std::size_t, Point>, std::vector<std::size_t>, decltype(key_less)> rings_at(key_less);
  std::sort(touches.begin(), touches.end(), [](const auto& a, const auto& b) {
    return std::tie(a.first, a.second) < std::tie(b.first, b.second);
  });
  for (const Ring_touch<P>& touch : touches) {
    if (group_of(touch.first) != group_of(touch.second)) continue;
    auto& list = rings_at[{group_of(touch.first), touch.point}];
    for (std::size_t r : {touch.first, touch.second})
      if (std::find(list.begin(), list.end(), r) == list.end()) list.push_back(r);
  }
  std::vector<std::size_t> parent(ring_count + rings_at.size());
  std::iota(parent.begin(), parent.end(), std::size_t{0});
  const auto find = [&](std::size_t a) {
    while (parent[a] != a) a = parent[a] = parent[parent[a]];
    return a;
  };
  std::size_t node = ring_count;
  for (const auto& [where, list] : rings_at) {
    for (std::size_t r : list) {
      const std::size_t a = find(node), b = find(r);
      if (a == b) return Ring_touch<P>{list.front(), r, where.second};
      parent[a] = b;
    }
    ++node;
  }
  return std::nullopt;
}

/// Is ring `r` inside ring `q`? They neither cross nor share a segment, so
/// any point of r off q's boundary answers.
template <class P>
bool ring_inside(const Checked_ring<P>& r, const Checked_ring<P>& q) {
  if (!CGAL::do_overlap(r.box, q.box)) return false;
  for (const auto& p : r.points) {
    const CGAL::Bounded_side side = CGAL::bounded_side_2(q.points.begin(), q.points.end(), p, P());
    if (side != CGAL::ON_BOUNDARY) return side == CGAL::ON_BOUNDED_SIDE;
  }
  // Every vertex on q: the midpoint of an edge of r that is not on q.
  using Exact = std::conditional_t<std::is_same_v<P, CGAL::Exact_predicates_inexact_constructions_kernel>,
                                   CGAL::Simple_cartesian<CGAL::Exact_rational>, P>;
  std::vector<typename Exact::Point_2> exact_q;
  CGAL::Cartesian_converter<P, Exact> to_exact;
  for (const auto& p : q.points) exact_q.push_back(to_exact(p));
  for (std::size_t k = 0; k < r.points.size(); ++k) {
    const auto m = CGAL::midpoint(to_exact(r.points[k]), to_exact(r.points[(k + 1) % r.points.size()]));
    const CGAL::Bounded_side side = CGAL::bounded_side_2(exact_q.begin(), exact_q.end(), m, Exact());
    if (side != CGAL::ON_BOUNDARY) return side == CGAL::ON_BOUNDED_SIDE;
  }
  return false;  // every vertex and midpoint on q: not reached with simple rings that share no segment
}

inline Multipolygon_check pair_check(Outline_defect defect, std::size_t part, std::size_t ring, std::size_t other_part,
                                     std::size_t other_ring, double x, double y, std::string reason) {
  Multipolygon_check check;
  check.defect = defect;
  check.part = part;
  check.ring = ring;
  check.other_part = other_part;
  check.other_ring = other_ring;
  check.x = x;
  check.y = y;
  check.reason = std::move(reason);
  return check;
}

}  // namespace internal

/// Checks `multipolygon` by the rules of the file comment and returns the
/// first defect found (or a valid verdict).
template <class K, class C>
Multipolygon_check check_multipolygon(const Multipolygon_with_holes_2<K, C>& multipolygon) {
  using P = internal::Predicate_kernel<K>;
  Multipolygon_check result;
  if (multipolygon.is_empty()) {
    result.defect = Outline_defect::too_few_vertices;
    result.reason = "the multipolygon has no polygon";
    return result;
  }
  // 1. Each ring alone.
  std::vector<internal::Checked_ring<P>> rings;
  std::vector<std::size_t> first_ring_of_part;
  std::size_t part = 0;
  for (const auto& polygon : multipolygon) {
    first_ring_of_part.push_back(rings.size());
    std::size_t ring = 0;
    const auto add = [&](const CGAL::Polygon_2<K, C>& boundary) {
      const std::string name = internal::multipolygon_ring_name(part, ring);
      const Outline_check check = check_outline(internal::with_default_container(boundary));
      if (!check.is_valid() && result.is_valid()) {
        result.defect = check.defect;
        result.part = part;
        result.ring = ring;
        result.x = check.x;
        result.y = check.y;
        if (check.defect != Outline_defect::not_simple && boundary.size() > 0) {
          result.x = CGAL::to_double(boundary[0].x());
          result.y = CGAL::to_double(boundary[0].y());
        }
        result.reason = name + ": " + check.reason;
      }
      if (result.is_valid()) rings.push_back(internal::make_checked_ring<K>(boundary, part, ring, name));
      ++ring;
    };
    add(polygon.outer_boundary());
    for (auto hole = polygon.holes_begin(); hole != polygon.holes_end(); ++hole) add(*hole);
    if (!result.is_valid()) return result;
    ++part;
  }
  first_ring_of_part.push_back(rings.size());
  const auto named = [&](Outline_defect defect, std::size_t a, std::size_t b, double x, double y, std::string reason) {
    return internal::pair_check(defect, rings[a].part, rings[a].ring, rings[b].part, rings[b].ring, x, y,
                                std::move(reason));
  };
  // 2. Crossings and shared segments.
  std::vector<internal::Ring_touch<P>> touches;
  if (const auto defect = internal::find_ring_contacts(rings, touches))
    return named(defect->defect, defect->first, defect->second, defect->x, defect->y, defect->reason);
  // 3. Touching points that cut a polygon's interior.
  if (const auto cycle = internal::find_touch_cycle<P>(rings.size(), touches,
                                                      [&](std::size_t r) { return rings[r].part; })) {
    const double x = CGAL::to_double(cycle->point.x()), y = CGAL::to_double(cycle->point.y());
    return named(Outline_defect::disconnected_interior, cycle->first, cycle->second, x, y,
                 "the rings of part " + std::to_string(rings[cycle->first].part) +
                     " touch in a cycle (closed at " + internal::format_point(x, y, 12) + ", where " + rings[cycle->first].name +
                     " and " + rings[cycle->second].name +
                     " meet), which cuts its interior in pieces; OGC requires the interior of a polygon to be "
                     "connected");
  }
  const auto vertex = [&](std::size_t r) {
    return std::pair<double, double>(CGAL::to_double(rings[r].points[0].x()), CGAL::to_double(rings[r].points[0].y()));
  };
  // 4. Holes inside their shell.
  for (std::size_t i = 0; i + 1 < first_ring_of_part.size(); ++i) {
    const std::size_t shell = first_ring_of_part[i];
    for (std::size_t h = shell + 1; h < first_ring_of_part[i + 1]; ++h) {
      if (internal::ring_inside(rings[h], rings[shell])) continue;
      const auto [x, y] = vertex(h);
      return named(Outline_defect::hole_outside_shell, h, shell, x, y,
                   rings[h].name + " is not inside " + rings[shell].name + " (its vertex " +
                       std::to_string(rings[h].input_index[0]) + " " + internal::format_point(x, y, 12) +
                       " lies outside); a hole must lie inside the outer ring of its polygon");
    }
  }
  // 5 and 6 look at rings whose boxes meet.
  using Box = CGAL::Box_intersection_d::Box_with_info_d<double, 2, std::size_t>;
  std::vector<Box> boxes;
  for (std::size_t r = 0; r < rings.size(); ++r)
    boxes.emplace_back(rings[r].box, r);
  std::vector<std::pair<std::size_t, std::size_t>> candidates;
  CGAL::box_self_intersection_d(boxes.begin(), boxes.end(), [&](const Box& a, const Box& b) {
    const std::size_t r = std::min(a.info(), b.info()), s = std::max(a.info(), b.info());
    const bool holes_of_one = rings[r].part == rings[s].part && rings[r].ring != 0 && rings[s].ring != 0;
    const bool shells = rings[r].ring == 0 && rings[s].ring == 0;
    if (holes_of_one || shells) candidates.emplace_back(r, s);
  });
  std::sort(candidates.begin(), candidates.end());
  for (const auto& [r, s] : candidates) {
    if (rings[r].ring == 0) continue;
    for (const auto& [inner, outer] : {std::pair(s, r), std::pair(r, s)}) {
      if (!internal::ring_inside(rings[inner], rings[outer])) continue;
      const auto [x, y] = vertex(inner);
      return named(Outline_defect::nested_holes, inner, outer, x, y,
                   rings[inner].name + " lies inside " + rings[outer].name + " (its vertex " +
                       std::to_string(rings[inner].input_index[0]) + " " + internal::format_point(x, y, 12) +
                       "); the holes of a polygon must be disjoint");
    }
  }
  for (const auto& [r, s] : candidates) {
    if (rings[r].ring != 0) continue;
    for (const auto& [inner, outer] : {std::pair(s, r), std::pair(r, s)}) {
      if (!internal::ring_inside(rings[inner], rings[outer])) continue;
      const std::size_t outer_part = rings[outer].part;
      bool in_hole = false;
      for (std::size_t h = outer + 1; h < first_ring_of_part[outer_part + 1] && !in_hole; ++h)
        in_hole = internal::ring_inside(rings[inner], rings[h]);
      if (in_hole) continue;
      const auto [x, y] = vertex(inner);
      return named(Outline_defect::parts_overlap, inner, outer, x, y,
                   "part " + std::to_string(rings[inner].part) + " lies inside part " + std::to_string(outer_part) +
                       " and not in one of its holes (its vertex " + std::to_string(rings[inner].input_index[0]) +
                       " " + internal::format_point(x, y, 12) +
                       "), so their interiors overlap; the polygons of a multipolygon must have disjoint interiors");
    }
  }
  return result;
}

/// True when `check_multipolygon(multipolygon)` finds no defect; the reason
/// otherwise goes to `*reason` when given.
template <class K, class C>
bool is_valid_multipolygon(const Multipolygon_with_holes_2<K, C>& multipolygon, std::string* reason = nullptr) {
  const Multipolygon_check check = check_multipolygon(multipolygon);
  if (reason) *reason = check.reason;
  return check.is_valid();
}

/// Orients every outer ring counter-clockwise and every hole clockwise, by
/// reversing the rings that are not; vertex 0 of each ring stays first (the
/// others then come in reverse order). The rings must be valid outlines.
template <class K, class C>
void normalize_orientation(Multipolygon_with_holes_2<K, C>& multipolygon) {
  const auto orient = [](CGAL::Polygon_2<K, C>& ring, CGAL::Orientation wanted) {
    if (internal::outline_orientation(internal::with_default_container(ring)) != wanted) ring.reverse_orientation();
  };
  for (auto& polygon : multipolygon) {
    orient(polygon.outer_boundary(), CGAL::COUNTERCLOCKWISE);
    for (auto hole = polygon.holes_begin(); hole != polygon.holes_end(); ++hole) orient(*hole, CGAL::CLOCKWISE);
  }
}

/// Checks `multipolygon` and throws `Invalid_outline_error` with the reason
/// when it is not valid (the readers' behaviour); `role` prefixes the reason.
template <class K, class C>
void require_valid_multipolygon(const Multipolygon_with_holes_2<K, C>& multipolygon, const std::string& role = "") {
  const Multipolygon_check check = check_multipolygon(multipolygon);
  if (!check.is_valid()) throw Invalid_outline_error(check.defect, role + check.reason);
}

namespace internal {

/// What every multipolygon reader returns: `multipolygon` validated (throws
/// `Invalid_outline_error` with the reason) and oriented.
template <class K>
Multipolygon_with_holes_2<K> validated_multipolygon(Multipolygon_with_holes_2<K> multipolygon) {
  require_valid_multipolygon(multipolygon);
  normalize_orientation(multipolygon);
  return multipolygon;
}

}  // namespace internal
}  // namespace fuzzymorph

#endif  // FUZZYMORPH_POLYGON_CHECK_MULTIPOLYGON_H
