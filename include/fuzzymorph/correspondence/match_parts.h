// match_parts: which part of one multipolygon becomes which part of another,
// and which hole which hole, by position and size: an optimal assignment in
// which a part (or hole) may also stay without a partner.
//
// The rule. Each multipolygon is seen in its own normalized frame: moved so
// that its area centroid is the origin and scaled to unit area, so that a
// copy moved or scaled as a whole matches itself part by part. A part is then
// a centroid c and an equivalent radius r = sqrt(area / pi). Turning part i
// into part j costs |c_i - c_j| + |r_i - r_j|, about how far its boundary
// has to travel; a part without a partner shrinks to a point or grows out of
// one, which costs r. The matching is the assignment of least total cost
// (the Hungarian method), so two parts are paired only where that is cheaper
// than letting both go: where their centroids are closer than the diameter
// of the smaller. Holes are matched the same way inside each pair of matched
// parts, in the frame of the part's outer ring. Rotation is not undone: parts
// are matched where they lie.
//
// Traits used: K::Point_2 with x() and y() convertible by CGAL::to_double.
#ifndef FUZZYMORPH_CORRESPONDENCE_MATCH_PARTS_H
#define FUZZYMORPH_CORRESPONDENCE_MATCH_PARTS_H

#include <fuzzymorph/correspondence/internal/min_cost_assignment.h>
#include <fuzzymorph/exceptions.h>
#include <fuzzymorph/polygon/Multipolygon_with_holes_2.h>

#include <CGAL/Polygon_2.h>
#include <CGAL/Polygon_with_holes_2.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace fuzzymorph {

/// One pairing: a source and a target index (a part, or a hole of the
/// parts paired), or only one of them for a part or hole without a partner.
struct Ring_match {
  std::optional<std::size_t> source, target;
  double cost = 0;  ///< its share of the total cost (see the header comment)
  bool is_matched() const noexcept { return source && target; }
};

/// A pairing of parts, with the pairing of their holes (empty when the part
/// has no partner: its holes go with it).
struct Part_match : Ring_match {
  std::vector<Ring_match> holes;
};

/// Every part of both multipolygons, each once. Order: the source's parts in
/// their order (with their partners), then the target's parts without one.
/// Holes in the same order within each pair.
struct Part_matching {
  std::vector<Part_match> parts;
  double cost = 0;
  std::size_t matched_parts() const {
    return static_cast<std::size_t>(std::count_if(parts.begin(), parts.end(), [](const Part_match& p) { return p.is_matched(); }));
  }
};

/// Source part `source` becomes target part `target`, whatever the costs.
struct Part_hint {
  std::size_t source, target;
};

struct Part_matching_options {
  /// Pairings fixed by the caller; the rest is matched around them.
  std::vector<Part_hint> hints;
};

namespace internal {

/// A part or hole as the matching sees it: centroid and equivalent radius in
/// the normalized frame.
struct Matched_shape {
  std::array<double, 2> centroid;
  double radius;
};

struct Ring_moments {
  double area = 0;           // signed, positive counter-clockwise
  double x = 0, y = 0;       // area times centroid
};

template <class K, class C>
Ring_moments ring_moments(const CGAL::Polygon_2<K, C>& ring) {
  Ring_moments m;
  const std::size_t n = ring.size();
  if (n == 0) return m;
  // About the first vertex, for accuracy far from the origin.
  const double ox = CGAL::to_double(ring[0].x()), oy = CGAL::to_double(ring[0].y());
  for (std::size_t k = 0; k < n; ++k) {
    const auto& p = ring[k];
    const auto& q = ring[(k + 1) % n];
    const double px = CGAL::to_double(p.x()) - ox, py = CGAL::to_double(p.y()) - oy;
    const double qx = CGAL::to_double(q.x()) - ox, qy = CGAL::to_double(q.y()) - oy;
    const double cross = px * qy - qx * py;
    m.area += cross / 2;
    m.x += (px + qx) * cross / 6;
    m.y += (py + qy) * cross / 6;
  }
  m.x += ox * m.area;
  m.y += oy * m.area;
  return m;
}

/// Unsigned area and area centroid of a region (a ring, or a ring less its
/// holes).
struct Region {
  double area;
  std::array<double, 2> centroid;
};

template <class K, class C>
Region region_of(const CGAL::Polygon_2<K, C>& ring) {
  const Ring_moments m = ring_moments(ring);
  const double a = std::abs(m.area);
  if (!(a > 0)) return {0, {CGAL::to_double(ring[0].x()), CGAL::to_double(ring[0].y())}};
  return {a, {m.x / m.area, m.y / m.area}};
}

template <class K, class C>
Region region_of(const CGAL::Polygon_with_holes_2<K, C>& part) {
  Ring_moments total = ring_moments(part.outer_boundary());
  if (total.area < 0) total.area = -total.area, total.x = -total.x, total.y = -total.y;
  for (auto h = part.holes_begin(); h != part.holes_end(); ++h) {
    Ring_moments m = ring_moments(*h);
    if (m.area > 0) m.area = -m.area, m.x = -m.x, m.y = -m.y;  // holes subtract
    total.area += m.area, total.x += m.x, total.y += m.y;
  }
  if (!(total.area > 0)) return region_of(part.outer_boundary());
  return {total.area, {total.x / total.area, total.y / total.area}};
}

/// The shapes of `regions` in the frame that puts `frame`'s centroid at the
/// origin and its area at 1: the regions' joint region for the parts of a
/// multipolygon, the shell for the holes of a part.
inline std::vector<Matched_shape> normalized_shapes(const std::vector<Region>& regions, const Region& frame) {
  const double scale = frame.area > 0 ? 1 / std::sqrt(frame.area) : 1.0;
  const double pi = 3.14159265358979323846;
  std::vector<Matched_shape> shapes;
  for (const Region& r : regions)
    shapes.push_back({{(r.centroid[0] - frame.centroid[0]) * scale, (r.centroid[1] - frame.centroid[1]) * scale},
                      std::sqrt(r.area / pi) * scale});
  return shapes;
}

inline Region joint_region(const std::vector<Region>& regions) {
  Region joint{0, {0, 0}};
  for (const Region& r : regions) {
    joint.area += r.area;
    joint.centroid[0] += r.area * r.centroid[0];
    joint.centroid[1] += r.area * r.centroid[1];
  }
  if (joint.area > 0) joint.centroid = {joint.centroid[0] / joint.area, joint.centroid[1] / joint.area};
  return joint;
}

/// The least-cost matching of `a` with `b` (the rule of the header comment),
/// with `pinned` pairs (a index, b index) fixed.
inline std::vector<Ring_match> match_shapes(const std::vector<Matched_shape>& a, const std::vector<Matched_shape>& b,
                                            const std::vector<Part_hint>& pinned = {}) {
  const std::size_t na = a.size(), nb = b.size(), n = na + nb;
  const auto pair_cost = [&](std::size_t i, std::size_t j) {
    return std::hypot(a[i].centroid[0] - b[j].centroid[0], a[i].centroid[1] - b[j].centroid[1]) +
           std::abs(a[i].radius - b[j].radius);
  };
  double largest = 1;
  for (std::size_t i = 0; i < na; ++i) largest = std::max(largest, a[i].radius);
  for (std::size_t j = 0; j < nb; ++j) largest = std::max(largest, b[j].radius);
  for (std::size_t i = 0; i < na; ++i)
    for (std::size_t j = 0; j < nb; ++j) largest = std::max(largest, pair_cost(i, j));
  // Forbidden entries cost more than any assignment of allowed ones.
  const double forbidden = 1e6 * largest * static_cast<double>(n + 1);
  std::vector<std::optional<std::size_t>> pin_of_a(na), pin_of_b(nb);
  for (const Part_hint& p : pinned) pin_of_a[p.source] = p.target, pin_of_b[p.target] = p.source;
  // Rows: a's shapes, then one slot per b shape for "b unmatched". Columns:
  // b's shapes, then one slot per a shape for "a unmatched".
  std::vector<double> cost(n * n, 0.0);
  for (std::size_t i = 0; i < na; ++i) {
    for (std::size_t j = 0; j < nb; ++j) {
      const bool allowed = (!pin_of_a[i] || *pin_of_a[i] == j) && (!pin_of_b[j] || *pin_of_b[j] == i);
      cost[i * n + j] = allowed ? (pin_of_a[i] ? 0.0 : pair_cost(i, j)) : forbidden;
    }
    for (std::size_t k = 0; k < na; ++k) cost[i * n + nb + k] = k == i && !pin_of_a[i] ? a[i].radius : forbidden;
  }
  for (std::size_t k = 0; k < nb; ++k)
    for (std::size_t j = 0; j < nb; ++j) cost[(na + k) * n + j] = k == j && !pin_of_b[j] ? b[j].radius : forbidden;
  const std::vector<std::size_t> column = min_cost_assignment(cost, n);
  std::vector<Ring_match> result;
  std::vector<bool> b_matched(nb, false);
  for (std::size_t i = 0; i < na; ++i) {
    if (column[i] < nb) {
      result.push_back({i, column[i], pin_of_a[i] ? pair_cost(i, column[i]) : cost[i * n + column[i]]});
      b_matched[column[i]] = true;
    } else {
      result.push_back({i, std::nullopt, a[i].radius});
    }
  }
  for (std::size_t j = 0; j < nb; ++j)
    if (!b_matched[j]) result.push_back({std::nullopt, j, b[j].radius});
  return result;
}

}  // namespace internal

/// The matching of the parts of `source` with those of `target`, and of the
/// holes of each matched pair (the rule of the header comment). Throws
/// Invalid_argument_error on a hint that names a part that is not there or a
/// part twice.
template <class K, class C>
Part_matching match_parts(const Multipolygon_with_holes_2<K, C>& source, const Multipolygon_with_holes_2<K, C>& target,
                          const Part_matching_options& options = {}) {
  const auto& a = source.polygons_with_holes();
  const auto& b = target.polygons_with_holes();
  std::vector<bool> a_pinned(a.size(), false), b_pinned(b.size(), false);
  for (const Part_hint& h : options.hints) {
    if (h.source >= a.size() || h.target >= b.size())
      throw Invalid_argument_error("part hint " + std::to_string(h.source) + ":" + std::to_string(h.target) +
                                   ": the source has " + std::to_string(a.size()) + " part(s) and the target " +
                                   std::to_string(b.size()) + " (numbered from 0)");
    if (a_pinned[h.source] || b_pinned[h.target])
      throw Invalid_argument_error("part hint " + std::to_string(h.source) + ":" + std::to_string(h.target) +
                                   ": that part is already in another hint");
    a_pinned[h.source] = b_pinned[h.target] = true;
  }
  std::vector<internal::Region> ra, rb;
  for (const auto& p : a) ra.push_back(internal::region_of(p));
  for (const auto& p : b) rb.push_back(internal::region_of(p));
  const std::vector<Ring_match> parts = internal::match_shapes(
      internal::normalized_shapes(ra, internal::joint_region(ra)),
      internal::normalized_shapes(rb, internal::joint_region(rb)), options.hints);
  Part_matching matching;
  for (const Ring_match& m : parts) {
    Part_match part;
    static_cast<Ring_match&>(part) = m;
    matching.cost += m.cost;
    if (m.is_matched()) {
      const auto& pa = a[*m.source];
      const auto& pb = b[*m.target];
      std::vector<internal::Region> ha, hb;
      for (auto h = pa.holes_begin(); h != pa.holes_end(); ++h) ha.push_back(internal::region_of(*h));
      for (auto h = pb.holes_begin(); h != pb.holes_end(); ++h) hb.push_back(internal::region_of(*h));
      if (!ha.empty() || !hb.empty()) {
        part.holes = internal::match_shapes(internal::normalized_shapes(ha, internal::region_of(pa.outer_boundary())),
                                            internal::normalized_shapes(hb, internal::region_of(pb.outer_boundary())));
        for (const Ring_match& h : part.holes) matching.cost += h.cost;
      }
    }
    matching.parts.push_back(std::move(part));
  }
  return matching;
}

}  // namespace fuzzymorph

#endif  // FUZZYMORPH_CORRESPONDENCE_MATCH_PARTS_H
