// Multipolygon_morpher_2: morphs an outline with holes and several parts into
// another, ring by ring.
//
// How a frame is made:
// 1. The parts, and the holes of each pair of parts, are matched by
//    `match_parts` (position and size; an optimal assignment in which a part
//    or hole may stay without a partner).
// 2. Each matched ring (outer ring or hole) morphs by `Polygon_morpher_2`
//    with `Multipolygon_morph_options::ring`, the default polygon method
//    unless asked otherwise.
// 3. A part or hole without a partner shrinks to a point (or grows out of
//    one) by a uniform scale about its anchor (`Unmatched_rule`), while the
//    anchor travels with the nearest point of the nearest matched outer ring
//    (for a hole, of its own part's): an island off a coast keeps to that
//    coast as it moves. A scaled copy of a valid part is valid, so the part
//    itself never folds; an island that only the target has grows in the sea
//    where it will be, not inside another part.
// 4. Every in-between is certified exactly by `check_multipolygon` (OGC's
//    rules: rings simple, holes inside their shells, parts and holes
//    disjoint). Where two rings meet, one is shrunk about a point inside it
//    just enough to part them, or, where no shrinking does, left out of that
//    frame (`frame_at`): a frame is valid whenever each of its rings is, and
//    `frame_at(t).check` says why where one is not.
// Frames at t = 0 and t = 1 are the inputs exactly, as given.
//
// Kernel requirements: those of Polygon_morpher_2 and check_multipolygon.
#ifndef FUZZYMORPH_INTERPOLATION_MULTIPOLYGON_MORPHER_2_H
#define FUZZYMORPH_INTERPOLATION_MULTIPOLYGON_MORPHER_2_H

#include <fuzzymorph/correspondence/match_parts.h>
#include <fuzzymorph/exceptions.h>
#include <fuzzymorph/interpolation/Polygon_morpher_2.h>
#include <fuzzymorph/interpolation/internal/local_frame.h>
#include <fuzzymorph/polygon/Multipolygon_with_holes_2.h>
#include <fuzzymorph/polygon/check_multipolygon.h>
#include <fuzzymorph/quality/hausdorff_distance.h>

#include <CGAL/Polygon_2.h>
#include <CGAL/Polygon_with_holes_2.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

namespace fuzzymorph {

/// Where a part or hole without a partner shrinks to (or grows out of).
enum class Unmatched_rule {
  /// A point deep inside itself (the centre of the widest of its interior
  /// chords on 15 horizontal lines, the one farthest from its boundary): it
  /// shrinks in place.
  shrink,
  /// The point of its outer ring nearest the nearest matched part: it
  /// shrinks toward that part, like a shore receding into it.
  toward_nearest
};

struct Multipolygon_morph_options {
  /// How each matched ring morphs (the polygon morpher's options).
  Morph_options ring{};
  Part_matching_options matching{};
  Unmatched_rule unmatched = Unmatched_rule::shrink;
};

/// A frame in points: for each part its outer ring first, then its holes,
/// each ring counter-clockwise for outer rings, clockwise for holes (OGC).
using Multipolygon_frame_points = std::vector<std::vector<std::vector<std::array<double, 2>>>>;

namespace internal {

using Plane_point_2 = std::array<double, 2>;
using Ring_points_2 = std::vector<Plane_point_2>;

template <class K, class C>
Ring_points_2 ring_points(const CGAL::Polygon_2<K, C>& ring) {
  Ring_points_2 points;
  points.reserve(ring.size());
  for (const auto& p : ring) points.push_back({CGAL::to_double(p.x()), CGAL::to_double(p.y())});
  return points;
}

/// A point of the region bounded by `rings` (the first the outer ring, the
/// others holes) far from its boundary: on 15 horizontal lines across the
/// outer ring's box, the midpoints of the interior chords (even-odd), the
/// one farthest from every ring. Always interior for a valid region: some
/// line meets its interior in a chord whose midpoint is off the boundary.
inline Plane_point_2 deep_interior_point(const std::vector<Ring_points_2>& rings) {
  double y0 = std::numeric_limits<double>::infinity(), y1 = -y0;
  for (const Plane_point_2& p : rings.front()) y0 = std::min(y0, p[1]), y1 = std::max(y1, p[1]);
  const auto boundary_distance = [&](const Plane_point_2& m) {
    double d = std::numeric_limits<double>::infinity();
    for (const Ring_points_2& r : rings)
      for (std::size_t k = 0; k < r.size(); ++k) d = std::min(d, point_segment_distance(m, r[k], r[(k + 1) % r.size()]));
    return d;
  };
  Plane_point_2 best = rings.front().front();
  double best_distance = -1;
  constexpr int lines = 15;
  for (int line = 1; line <= lines; ++line) {
    // Off the vertices' exact heights, so that no vertex lies on the line.
    const double y = y0 + (y1 - y0) * (static_cast<double>(line) - 0.4142) / lines;
    std::vector<double> xs;
    for (const Ring_points_2& r : rings)
      for (std::size_t k = 0; k < r.size(); ++k) {
        const Plane_point_2 &p = r[k], &q = r[(k + 1) % r.size()];
        if ((p[1] > y) != (q[1] > y)) xs.push_back(p[0] + (y - p[1]) / (q[1] - p[1]) * (q[0] - p[0]));
      }
    std::sort(xs.begin(), xs.end());
    for (std::size_t k = 0; k + 1 < xs.size(); k += 2) {
      const Plane_point_2 m = {(xs[k] + xs[k + 1]) / 2, y};
      const double d = boundary_distance(m);
      if (d > best_distance) best_distance = d, best = m;
    }
  }
  return best;
}

}  // namespace internal

template <class K>
class Multipolygon_morpher_2 {
public:
  using Multipolygon = Multipolygon_with_holes_2<K>;
  using Polygon_with_holes = CGAL::Polygon_with_holes_2<K>;
  using Point = std::array<double, 2>;

  /// A ring of the frames: matched (a ring morpher) or without a partner
  /// (scaled about its anchor, carried by a matched outer ring's T_t).
  struct Ring_track {
    std::shared_ptr<const Polygon_morpher_2<K>> morpher;  ///< matched rings only
    bool is_hole = false;
    /// Unmatched rings: their points at the end where they exist, the anchor,
    /// whether that end is the source, and the matched outer ring (index into
    /// tracks()) and its point (index into its vertices_at) that carry the
    /// anchor, if any: the anchor moves as that point moves.
    std::vector<Point> points;
    Point anchor{0, 0};
    bool in_source = true;
    std::optional<std::size_t> carrier;
    std::size_t carrier_point = 0;
    Point carrier_from{0, 0};  ///< where that point is at the ring's end
  };

  /// Matching and ring morphers computed here. Throws Invalid_outline_error
  /// when an input is not a valid multipolygon (with check_multipolygon's
  /// reason), Invalid_argument_error on a bad hint.
  Multipolygon_morpher_2(const Multipolygon& source, const Multipolygon& target,
                         const Multipolygon_morph_options& options = {})
      : source_(source), target_(target), options_(options) {
    require_valid_multipolygon(source, "source");
    require_valid_multipolygon(target, "target");
    Multipolygon a = source, b = target;  // oriented copies: CCW shells, CW holes
    normalize_orientation(a);
    normalize_orientation(b);
    matching_ = match_parts(a, b, options.matching);
    const auto& pa = a.polygons_with_holes();
    const auto& pb = b.polygons_with_holes();
    const auto hole = [](const Polygon_with_holes& p, std::size_t k) -> const CGAL::Polygon_2<K>& {
      return *std::next(p.holes_begin(), static_cast<std::ptrdiff_t>(k));
    };
    // Matched rings first, so that unmatched ones can name their carrier.
    std::vector<std::vector<std::optional<std::size_t>>> ring_track(matching_.parts.size());
    for (std::size_t m = 0; m < matching_.parts.size(); ++m) {
      const Part_match& part = matching_.parts[m];
      ring_track[m].assign(1 + part.holes.size(), std::nullopt);
      if (!part.is_matched()) continue;
      ring_track[m][0] = add_matched(pa[*part.source].outer_boundary(), pb[*part.target].outer_boundary(), false);
      for (std::size_t h = 0; h < part.holes.size(); ++h)
        if (part.holes[h].is_matched())
          ring_track[m][1 + h] =
              add_matched(hole(pa[*part.source], *part.holes[h].source), hole(pb[*part.target], *part.holes[h].target), true);
    }
    for (std::size_t m = 0; m < matching_.parts.size(); ++m) {
      const Part_match& part = matching_.parts[m];
      if (part.is_matched()) {
        // Holes without a partner inside a matched part: carried by its outer ring.
        for (std::size_t h = 0; h < part.holes.size(); ++h) {
          const Ring_match& r = part.holes[h];
          if (r.is_matched()) continue;
          const bool in_source = r.source.has_value();
          const CGAL::Polygon_2<K>& ring = in_source ? hole(pa[*part.source], *r.source) : hole(pb[*part.target], *r.target);
          const internal::Ring_points_2 points = internal::ring_points(ring);
          // A hole's region is the inside of its ring: it shrinks in itself.
          const Point anchor = internal::deep_interior_point({points});
          ring_track[m][1 + h] =
              add_unmatched(points, true, in_source, anchor, nearest_point(*ring_track[m][0], anchor, in_source));
        }
        continue;
      }
      const bool in_source = part.source.has_value();
      const Polygon_with_holes& p = in_source ? pa[*part.source] : pb[*part.target];
      std::vector<internal::Ring_points_2> rings{internal::ring_points(p.outer_boundary())};
      for (auto h = p.holes_begin(); h != p.holes_end(); ++h) rings.push_back(internal::ring_points(*h));
      const auto [anchor, carrier] = unmatched_anchor(rings, in_source, ring_track);
      const std::optional<std::pair<std::size_t, std::size_t>> carried =
          carrier ? nearest_point(*carrier, anchor, in_source) : std::nullopt;
      ring_track[m][0] = add_unmatched(rings[0], false, in_source, anchor, carried);
      for (std::size_t h = 1; h < rings.size(); ++h) add_unmatched(rings[h], true, in_source, anchor, carried);
    }
    // The frame's structure: parts in matching order, each its outer ring,
    // then its holes.
    for (std::size_t m = 0; m < matching_.parts.size(); ++m) {
      const Part_match& part = matching_.parts[m];
      std::vector<std::size_t> rings;
      if (part.is_matched()) {
        for (const auto& t : ring_track[m]) rings.push_back(*t);
      } else {
        const std::size_t first = *ring_track[m][0];
        const Polygon_with_holes& p = part.source ? pa[*part.source] : pb[*part.target];
        for (std::size_t k = 0; k <= p.number_of_holes(); ++k) rings.push_back(first + k);
      }
      parts_.push_back(std::move(rings));
    }
  }

  const Part_matching& matching() const noexcept { return matching_; }
  const Multipolygon_morph_options& options() const noexcept { return options_; }
  /// Every ring of the frames; parts() says which form each part.
  const std::vector<Ring_track>& tracks() const noexcept { return tracks_; }
  /// For each part of the frames (matching order), its tracks: the outer ring first.
  const std::vector<std::vector<std::size_t>>& parts() const noexcept { return parts_; }

  /// A frame and its certificate.
  struct Frame {
    Multipolygon multipolygon;
    /// check_multipolygon's verdict on it: valid unless the repair below
    /// could not make it so.
    Multipolygon_check check;
    /// Rings (parts or holes) shrunk, and rings left out, to keep the frame
    /// valid; of those left out, how many have a partner (rings that no
    /// shrinking parts from another).
    std::size_t rings_shrunk = 0, rings_dropped = 0, matched_rings_dropped = 0;
  };

  /// The frame at t in [0, 1], certified. Exactly the source at 0 and the
  /// target at 1 (as given, orientation included). In between, every part
  /// and hole of the frame's structure; those without a partner at their
  /// size there. Where two rings of it meet (a coast running into an island,
  /// a hole into its shell), one of them is shrunk about a point deep inside
  /// it, just enough (bisection) for the two to be apart: a ring without a
  /// partner before a matched one, a hole before an outer ring (an outer
  /// ring with its holes), the smaller before the larger. A ring that even a
  /// thousandth of its size would not part from the other is left out of
  /// that frame (one without a partner first; a matched one only where the
  /// other ring runs through the point it would shrink to). A scaled copy of
  /// a valid ring is valid, and a part or hole left out cannot make a valid
  /// frame invalid, so a frame is valid whenever each of its rings is
  /// (`Polygon_morpher_2`'s fallback sees to that); otherwise `check` says
  /// why.
  Frame frame_at(double t) const {
    check_t(t);
    Frame frame;
    if (t == 0.0 || t == 1.0) {
      frame.multipolygon = t == 0.0 ? source_ : target_;
      frame.check = check_multipolygon(frame.multipolygon);
      return frame;
    }
    Ring_state state = repaired_rings(t, frame);
    frame.multipolygon = assemble(state).first;
    return frame;
  }

  /// The in-between at t: `frame_at(t).multipolygon`.
  Multipolygon multipolygon_at(double t) const { return frame_at(t).multipolygon; }

  /// Every ring at t in the frames' structure, as `frame_at` makes them, one
  /// point per corresponding pair (unmatched rings: one per vertex, all at
  /// the anchor at the end where the ring does not exist, or where a frame
  /// leaves it out), so every t has the same point counts (for animation).
  /// Outer rings counter-clockwise, holes clockwise.
  Multipolygon_frame_points rings_at(double t) const {
    check_t(t);
    Ring_state state;
    if (t == 0.0 || t == 1.0) {
      state = base_rings(t);
    } else {
      Frame unused;
      state = repaired_rings(t, unused);
    }
    Multipolygon_frame_points frame;
    for (std::size_t m = 0; m < parts_.size(); ++m) {
      std::vector<std::vector<Point>> rings;
      for (std::size_t r = 0; r < parts_[m].size(); ++r) {
        const bool kept = state.scale[m][0] > 0 && (r == 0 || state.scale[m][r] > 0);
        rings.push_back(kept ? state.shown(m, r) : std::vector<Point>(state.points[m][r].size(), state.anchor(m, r)));
      }
      frame.push_back(std::move(rings));
    }
    return frame;
  }

  /// `count` >= 2 frames at t = k / (count - 1).
  std::vector<Multipolygon> frames(std::size_t count) const {
    if (count < 2) throw Invalid_argument_error("a morph needs at least 2 frames, got " + std::to_string(count));
    std::vector<Multipolygon> result;
    for (std::size_t k = 0; k < count; ++k)
      result.push_back(multipolygon_at(k + 1 == count ? 1.0 : static_cast<double>(k) / static_cast<double>(count - 1)));
    return result;
  }

  /// The exact verdict on the frame at t (OGC validity, check_multipolygon).
  Multipolygon_check check_frame(double t) const { return frame_at(t).check; }

private:
  static void check_t(double t) {
    if (!(t >= 0.0 && t <= 1.0)) throw Invalid_argument_error("t must lie in [0, 1], got " + internal::format_number(t));
  }

  static CGAL::Polygon_2<K> to_polygon(const std::vector<Point>& points) {
    CGAL::Polygon_2<K> polygon;
    for (const Point& p : points) polygon.push_back(typename K::Point_2(p[0], p[1]));
    return polygon;
  }

  std::size_t add_matched(const CGAL::Polygon_2<K>& source, const CGAL::Polygon_2<K>& target, bool is_hole) {
    Ring_track track;
    track.morpher = std::make_shared<const Polygon_morpher_2<K>>(source, target, options_.ring);
    track.is_hole = is_hole;
    tracks_.push_back(std::move(track));
    return tracks_.size() - 1;
  }

  /// The matched track `track` and the index of its point nearest `p` at
  /// the source (or the target) end.
  std::optional<std::pair<std::size_t, std::size_t>> nearest_point(std::size_t track, const Point& p,
                                                                   bool in_source) const {
    const auto end = tracks_[track].morpher->vertices_at(in_source ? 0.0 : 1.0);
    std::size_t best = 0;
    double best_distance = std::numeric_limits<double>::infinity();
    for (std::size_t k = 0; k < end.size(); ++k) {
      const double d = std::hypot(end[k][0] - p[0], end[k][1] - p[1]);
      if (d < best_distance) best_distance = d, best = k;
    }
    return std::make_pair(track, best);
  }

  std::size_t add_unmatched(const internal::Ring_points_2& points, bool is_hole, bool in_source, const Point& anchor,
                            std::optional<std::pair<std::size_t, std::size_t>> carrier) {
    Ring_track track;
    track.points = points;
    track.is_hole = is_hole;
    track.in_source = in_source;
    track.anchor = anchor;
    if (carrier) {
      track.carrier = carrier->first, track.carrier_point = carrier->second;
      track.carrier_from = tracks_[carrier->first].morpher->vertices_at(in_source ? 0.0 : 1.0)[carrier->second];
    }
    tracks_.push_back(std::move(track));
    return tracks_.size() - 1;
  }

  /// The anchor of a part without a partner (`rings` at the end where it
  /// exists) and the matched outer ring that carries it: the one nearest it
  /// at that end.
  std::pair<Point, std::optional<std::size_t>> unmatched_anchor(
      const std::vector<internal::Ring_points_2>& rings, bool in_source,
      const std::vector<std::vector<std::optional<std::size_t>>>& ring_track) const {
    const Point inside = internal::deep_interior_point(rings);
    std::optional<std::size_t> carrier;
    double nearest = std::numeric_limits<double>::infinity();
    Point shore = rings.front().front();
    for (std::size_t m = 0; m < matching_.parts.size(); ++m) {
      if (!matching_.parts[m].is_matched()) continue;
      const std::size_t track = *ring_track[m][0];
      const auto end = tracks_[track].morpher->vertices_at(in_source ? 0.0 : 1.0);
      const internal::Ring_distance_2 to_part(end, "a matched outer ring");
      if (options_.unmatched == Unmatched_rule::shrink) {
        const double d = to_part.nearest(inside).distance;
        if (d < nearest) nearest = d, carrier = track;
      } else {
        std::size_t hint = 0;
        for (const Point& p : rings.front()) {
          const auto found = to_part.nearest(p, hint);
          hint = found.segment;
          if (found.distance < nearest) nearest = found.distance, carrier = track, shore = p;
        }
      }
    }
    return {options_.unmatched == Unmatched_rule::shrink || !carrier ? inside : shore, carrier};
  }

  /// The rings of a frame before assembly: each ring's points as its track
  /// gives them, and the extra scale the repair applied (per part to its
  /// outer ring and holes, per hole to itself; 0: left out) about a point.
  struct Ring_state {
    std::vector<std::vector<std::vector<Point>>> points;  // [part][ring]
    std::vector<std::vector<double>> scale;               // [part][ring]
    std::vector<std::vector<Point>> centre;               // [part][ring]: where ring r (0: the part) shrinks to

    Point anchor(std::size_t m, std::size_t r) const { return centre[m][r]; }
    static Point scaled(const Point& p, const Point& c, double f) {
      return {c[0] + f * (p[0] - c[0]), c[1] + f * (p[1] - c[1])};
    }
    std::vector<Point> shown(std::size_t m, std::size_t r) const {
      std::vector<Point> out = points[m][r];
      for (Point& p : out) {
        if (r > 0 && scale[m][r] != 1.0) p = scaled(p, centre[m][r], scale[m][r]);
        if (scale[m][0] != 1.0) p = scaled(p, centre[m][0], scale[m][0]);
      }
      return out;
    }
  };

  Ring_state base_rings(double t) const {
    const auto matched = matched_at(t);
    Ring_state state;
    for (std::size_t m = 0; m < parts_.size(); ++m) {
      std::vector<std::vector<Point>> rings;
      std::vector<Point> centres;
      for (std::size_t track : parts_[m]) {
        rings.push_back(track_at(track, t, matched));
        centres.push_back(tracks_[track].morpher ? Point{0, 0} : anchor_at(tracks_[track], matched));
      }
      state.points.push_back(std::move(rings));
      state.scale.emplace_back(parts_[m].size(), 1.0);
      state.centre.push_back(std::move(centres));
    }
    return state;
  }

  /// The frame's multipolygon, and for each of its parts and rings the part
  /// and ring of the structure (those left out are skipped). With `only`,
  /// just the parts and holes it lists (a part's outer ring always).
  std::pair<Multipolygon, std::vector<std::pair<std::size_t, std::vector<std::size_t>>>> assemble(
      const Ring_state& state, const std::vector<std::pair<std::size_t, std::size_t>>& only = {}) const {
    Multipolygon result;
    std::vector<std::pair<std::size_t, std::vector<std::size_t>>> index;
    const auto wanted = [&](std::size_t m, std::size_t r) {
      if (only.empty()) return true;
      return std::any_of(only.begin(), only.end(), [&](const auto& o) { return o.first == m && (r == 0 || o.second == r); });
    };
    for (std::size_t m = 0; m < parts_.size(); ++m) {
      if (!(state.scale[m][0] > 0) || !wanted(m, 0)) continue;
      Polygon_with_holes polygon(to_polygon(state.shown(m, 0)));
      std::vector<std::size_t> rings{0};
      for (std::size_t r = 1; r < parts_[m].size(); ++r)
        if (state.scale[m][r] > 0 && wanted(m, r)) polygon.add_hole(to_polygon(state.shown(m, r))), rings.push_back(r);
      result.add_polygon_with_holes(std::move(polygon));
      index.push_back({m, std::move(rings)});
    }
    return {std::move(result), std::move(index)};
  }

  /// The rings at t with the repair of frame_at applied; `frame` gets the
  /// final check and the counts.
  Ring_state repaired_rings(double t, Frame& frame) const {
    Ring_state state = base_rings(t);
    const auto is_unmatched = [&](std::size_t m, std::size_t r) { return !tracks_[parts_[m][r]].morpher; };
    const auto area_of = [&](std::size_t m, std::size_t r) { return std::abs(internal::signed_area(state.shown(m, r))); };
    // Where ring r of part m shrinks to: an unmatched ring's own anchor (it
    // already shrinks about it), else a point deep inside it at t.
    const auto set_centre = [&](std::size_t m, std::size_t r) {
      if (!tracks_[parts_[m][r]].morpher) return;  // its anchor, already in centre
      std::vector<internal::Ring_points_2> rings{state.points[m][r]};
      if (r == 0)
        for (std::size_t h = 1; h < parts_[m].size(); ++h) rings.push_back(state.points[m][h]);
      state.centre[m][r] = internal::deep_interior_point(rings);
    };
    std::vector<std::vector<bool>> centred(parts_.size());
    for (std::size_t m = 0; m < parts_.size(); ++m) centred[m].assign(parts_[m].size(), false);
    const std::size_t ring_count = tracks_.size();
    for (std::size_t round = 0; round < 3 * ring_count + 4; ++round) {
      auto [multipolygon, index] = assemble(state);
      frame.check = check_multipolygon(multipolygon);
      if (frame.check.is_valid()) break;
      const Multipolygon_check& c = frame.check;
      const bool pair = c.defect == Outline_defect::rings_cross || c.defect == Outline_defect::rings_overlap ||
                        c.defect == Outline_defect::hole_outside_shell || c.defect == Outline_defect::nested_holes ||
                        c.defect == Outline_defect::parts_overlap || c.defect == Outline_defect::disconnected_interior;
      if (!pair) break;  // a ring's own defect: shrinking does not mend it
      const std::size_t m1 = index[c.part].first, r1 = index[c.part].second[c.ring];
      const std::size_t m2 = index[c.other_part].first, r2 = index[c.other_part].second[c.other_ring];
      // Which to shrink: unmatched first, then a hole, then the smaller.
      const auto rank = [&](std::size_t m, std::size_t r) {
        return std::make_tuple(is_unmatched(m, r) ? 0 : 1, r > 0 ? 0 : 1, area_of(m, r));
      };
      const bool first = rank(m1, r1) <= rank(m2, r2);
      const std::size_t m = first ? m1 : m2, r = first ? r1 : r2;
      if (!centred[m][r]) set_centre(m, r), centred[m][r] = true;
      // The two rings alone (with their outer rings): whether they are apart.
      const std::vector<std::pair<std::size_t, std::size_t>> only{{m1, r1}, {m2, r2}};
      const auto apart = [&](double f) {
        const double kept = state.scale[m][r];
        state.scale[m][r] = f;
        const bool valid = check_multipolygon(assemble(state, only).first).is_valid();
        state.scale[m][r] = kept;
        return valid;
      };
      double low = 0, high = state.scale[m][r];
      for (int step = 0; step < 14; ++step) {
        const double mid = (low + high) / 2;
        (apart(mid) ? low : high) = mid;
      }
      constexpr double smallest = 1e-3;
      if (low >= smallest && apart(low)) {
        if (state.scale[m][r] == 1.0) ++frame.rings_shrunk;
        state.scale[m][r] = low;
      } else {
        // No shrinking parts them (the other ring runs through the point it
        // shrinks to): left out of this frame, matched or not, so that the
        // frame stays valid.
        if (state.scale[m][r] != 1.0) --frame.rings_shrunk;
        state.scale[m][r] = 0;
        ++frame.rings_dropped;
        if (!is_unmatched(m, r)) ++frame.matched_rings_dropped;
      }
    }
    return state;
  }

  /// Where an unmatched ring's anchor is at t: moved as its carrier point.
  Point anchor_at(const Ring_track& track, const std::vector<std::vector<Point>>& matched) const {
    if (!track.carrier) return track.anchor;
    const Point& here = matched[*track.carrier][track.carrier_point];
    return {track.anchor[0] + here[0] - track.carrier_from[0], track.anchor[1] + here[1] - track.carrier_from[1]};
  }

  /// The points of every matched track at t (empty for the others), each
  /// computed once: unmatched rings read their carrier's.
  std::vector<std::vector<Point>> matched_at(double t) const {
    std::vector<std::vector<Point>> points(tracks_.size());
    for (std::size_t k = 0; k < tracks_.size(); ++k)
      if (tracks_[k].morpher) points[k] = tracks_[k].morpher->vertices_at(t);
    return points;
  }

  std::vector<Point> track_at(std::size_t index, double t, const std::vector<std::vector<Point>>& matched) const {
    const Ring_track& track = tracks_[index];
    std::vector<Point> points;
    if (track.morpher) {
      points = matched[index];
    } else {
      // The scale: 1 where the ring exists, 0 at the other end.
      const double s = track.in_source ? 1 - t : t;
      // The anchor moves as its carrier point does.
      const Point centre = anchor_at(track, matched);
      points.reserve(track.points.size());
      for (const Point& p : track.points)
        points.push_back({centre[0] + s * (p[0] - track.anchor[0]), centre[1] + s * (p[1] - track.anchor[1])});
    }
    // Ring morphers give counter-clockwise rings; OGC wants holes clockwise.
    // A ring whose points have met (area 0) keeps its order.
    const double area = internal::signed_area(points);
    if ((track.is_hole && area > 0) || (!track.is_hole && area < 0)) std::reverse(points.begin(), points.end());
    return points;
  }

  Multipolygon source_, target_;
  Multipolygon_morph_options options_;
  Part_matching matching_;
  std::vector<Ring_track> tracks_;
  std::vector<std::vector<std::size_t>> parts_;
};

/// `count` >= 2 frames of the morph of `source` into `target`.
template <class K>
std::vector<Multipolygon_with_holes_2<K>> morph_multipolygon_frames(const Multipolygon_with_holes_2<K>& source,
                                                                    const Multipolygon_with_holes_2<K>& target,
                                                                    std::size_t count,
                                                                    const Multipolygon_morph_options& options = {}) {
  return Multipolygon_morpher_2<K>(source, target, options).frames(count);
}

}  // namespace fuzzymorph

#endif  // FUZZYMORPH_INTERPOLATION_MULTIPOLYGON_MORPHER_2_H
