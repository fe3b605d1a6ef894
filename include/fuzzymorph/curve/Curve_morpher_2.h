// Curve_morpher_2: the fuzzy morph of one curved outline into another
// (Zhang 1996, "In-betweening of curved shapes").
//
// 1. Both outlines are flattened within a tolerance (`flatten_curve`) and
//    turned counter-clockwise.
// 2. Key points: given by the caller as corresponding pairs (joints or points
//    on each outline, in the same order along both), or chosen on each
//    outline (`choose_key_points`). They form two key polygons.
// 3. On the key polygons, exactly as for polygons (`Polygon_morpher_2`): the
//    fuzzy vertex correspondence (given pairs are the correspondence), the
//    control triple, the affine transformation T and its interpolation T_t.
// 4. Every flattened point gets local coordinates in the frame of its
//    outline's control triple. Between two consecutive anchors (key pairs
//    that are one to one: every given pair; automatic keys sharing a partner
//    are not anchors), each source point is paired with the target point of
//    the partner stretch whose local coordinates are nearest: kept in order
//    (`Point_pairing::ordered`, default: every point of both outlines is
//    paired, so the end frames are the whole outlines), or literally
//    (`Point_pairing::nearest`: the target points nobody picks are left out).
//    Key points pair with their partners.
// 5. In-betweens from the blended local coordinates in the frame carried by
//    T_t, as for polygons; the pivot is the area centroid of the flattened
//    source (or the origin, `Interpolation_pivot::origin`). With
//    `Interpolation_method::linear` or `intrinsic` the same point pairs are
//    blended by that method instead.
//
// Frame t = 0 is the flattened source and t = 1 the flattened target (the
// points paired, starting at the first key pair, consecutive repeats
// merged). `Morph_options::collapse` does not apply: points are dense.
//
// Kernel requirements: those of `Polygon_morpher_2` and `check_outline`.
#ifndef FUZZYMORPH_CURVE_CURVE_MORPHER_2_H
#define FUZZYMORPH_CURVE_CURVE_MORPHER_2_H

#include <fuzzymorph/curve/Curved_outline_2.h>
#include <fuzzymorph/curve/choose_key_points.h>
#include <fuzzymorph/curve/curve_morph_options.h>
#include <fuzzymorph/curve/flatten_curve.h>
#include <fuzzymorph/curve/internal/point_pairing.h>
#include <fuzzymorph/exceptions.h>
#include <fuzzymorph/internal/format_number.h>
#include <fuzzymorph/interpolation/Polygon_morpher_2.h>
#include <fuzzymorph/interpolation/internal/local_frame.h>
#include <fuzzymorph/polygon/check_outline.h>
#include <fuzzymorph/polygon/normalize_outline.h>

#include <CGAL/Polygon_2.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace fuzzymorph {

template <class K>
class Curve_morpher_2 {
public:
  using Point = Plane_point;

  /// Key points chosen automatically on both outlines.
  Curve_morpher_2(const Curved_outline_2& source, const Curved_outline_2& target,
                  const Curve_morph_options& options = {})
      : options_(options) {
    source_ = prepare_side(source, {}, "source");
    target_ = prepare_side(target, {}, "target");
    source_.keys = automatic_keys(source, source_, "source");
    target_.keys = automatic_keys(target, target_, "target");
    key_morpher_.emplace(key_polygon(source_), key_polygon(target_), options.morph);
    finish();
  }

  /// The caller's key pairs: at least 3, in the same order along both
  /// outlines (either direction of travel), no key used twice.
  Curve_morpher_2(const Curved_outline_2& source, const Curved_outline_2& target,
                  const std::vector<Key_point_pair>& keys, const Curve_morph_options& options = {})
      : options_(options) {
    if (keys.size() < 3)
      throw Invalid_argument_error("a curved morph needs at least 3 key point pairs, got " +
                                   std::to_string(keys.size()));
    std::vector<Key_point> source_keys, target_keys;
    for (const Key_point_pair& k : keys) source_keys.push_back(k.source), target_keys.push_back(k.target);
    source_ = prepare_side(source, source_keys, "source");
    target_ = prepare_side(target, target_keys, "target");
    order_given_keys();
    check_key_polygon(source_, "source");
    check_key_polygon(target_, "target");
    std::vector<Vertex_pair> pairs;
    for (std::size_t k = 0; k < source_.keys.size(); ++k) pairs.push_back({k, k});
    key_morpher_.emplace(key_polygon(source_), key_polygon(target_), pairs, std::nullopt, options.morph);
    finish();
  }

  /// The flattened outlines, counter-clockwise, key points included.
  const std::vector<Point>& source_points() const noexcept { return source_.points; }
  const std::vector<Point>& target_points() const noexcept { return target_.points; }
  double source_tolerance() const noexcept { return source_.tolerance; }
  double target_tolerance() const noexcept { return target_.tolerance; }
  /// Key points as indices into `source_points()` / `target_points()`,
  /// ascending; key k is vertex k of the key polygon.
  const std::vector<std::size_t>& source_keys() const noexcept { return source_.keys; }
  const std::vector<std::size_t>& target_keys() const noexcept { return target_.keys; }
  /// The morph of the key polygons: correspondence (pairs of key indices),
  /// control triple, T, its decomposition.
  const Polygon_morpher_2<K>& key_morph() const noexcept { return *key_morpher_; }
  /// The paired points (indices into the flattened outlines), in order.
  const std::vector<std::pair<std::size_t, std::size_t>>& point_pairs() const noexcept { return pairs_; }
  Point pivot() const noexcept { return pivot_; }

  /// One position per point pair, in order; at t = 0 and 1 the flattened
  /// points themselves.
  std::vector<Point> vertices_at(double t) const {
    check_t(t);
    std::vector<Point> out;
    out.reserve(pairs_.size());
    if (t == 0.0 || t == 1.0) {
      for (const auto& p : pairs_) out.push_back(t == 0.0 ? source_.points[p.first] : target_.points[p.second]);
      return out;
    }
    const Interpolation_method method = options_.morph.method;
    if (method == Interpolation_method::linear || method == Interpolation_method::intrinsic) {
      std::vector<Point> a, b;
      a.reserve(pairs_.size()), b.reserve(pairs_.size());
      for (const auto& p : pairs_) a.push_back(source_.points[p.first]), b.push_back(target_.points[p.second]);
      return method == Interpolation_method::linear ? linear_in_between(a, b, t) : intrinsic_in_between(a, b, t);
    }
    const Affine_map_2 tt = interpolate_transformation(map_, t, pivot_, options_.morph.blend);
    if (method == Interpolation_method::fuzzy_intrinsic) {
      const Affine_map_2 back = map_.inverse();
      std::vector<Point> a, b;
      a.reserve(pairs_.size()), b.reserve(pairs_.size());
      for (const auto& p : pairs_) {
        a.push_back(source_.points[p.first]);
        b.push_back(back(target_.points[p.second][0], target_.points[p.second][1]));
      }
      std::vector<Point> blended = intrinsic_in_between(a, b, t);
      for (Point& x : blended) x = tt(x[0], x[1]);
      return blended;
    }
    internal::Local_frame frame;
    for (int k = 0; k < 3; ++k) frame[k] = tt(source_frame_[k][0], source_frame_[k][1]);
    for (std::size_t k = 0; k < pairs_.size(); ++k) {
      const auto& a = source_local_[pairs_[k].first];
      const auto& b = target_local_[pairs_[k].second];
      out.push_back(internal::point_in_frame((1 - t) * a[0] + t * b[0], (1 - t) * a[1] + t * b[1], frame));
    }
    return out;
  }

  /// The in-between polygon at t in [0, 1]: exactly the flattened source at
  /// 0 and the paired target points at 1.
  CGAL::Polygon_2<K> polygon_at(double t) const { return polygon_of_vertices(vertices_at(t)); }

  /// `polygon_at(t)` from `vertices_at(t)`, for a caller that needs both and
  /// would otherwise compute the frame twice.
  CGAL::Polygon_2<K> polygon_of_vertices(std::vector<Point> points) const {
    points.erase(std::unique(points.begin(), points.end()), points.end());
    while (points.size() > 1 && points.back() == points.front()) points.pop_back();
    return as_polygon(points);
  }

  /// `count` >= 2 frames at t = k / (count - 1).
  std::vector<CGAL::Polygon_2<K>> frames(std::size_t count) const { return internal::sample_frames(*this, count); }

private:
  struct Side {
    std::vector<Point> points;
    std::vector<Curve_location> locations;
    std::vector<std::size_t> keys;  // indices into points
    double tolerance = 0;
  };

  static void check_t(double t) {
    if (!(t >= 0.0 && t <= 1.0))
      throw Invalid_argument_error("t must lie in [0, 1], got " + internal::format_number(t));
  }

  static bool location_less(const Curve_location& a, const Curve_location& b) {
    return a.segment != b.segment ? a.segment < b.segment : a.u < b.u;
  }

  /// Flattens, inserts the given key points, checks the result is an outline
  /// and turns it counter-clockwise. Given keys end up in `keys`, in the
  /// order given.
  Side prepare_side(const Curved_outline_2& outline, const std::vector<Key_point>& given, const char* which) const {
    // Errors about one outline start with its role ("source: "), as the
    // polygon morpher's do, so a caller can name the file.
    const std::string role = std::string(which) + ": ";
    if (outline.size() == 0)
      throw Invalid_outline_error(Outline_defect::too_few_vertices, role + "the outline is empty");
    const Flattened_curve flat = [&] {
      try {
        return flatten_curve(outline, options_.flattening);
      } catch (const Invalid_outline_error& e) {
        throw Invalid_outline_error(e.defect(), role + e.what());
      } catch (const Invalid_argument_error& e) {
        throw Invalid_argument_error(role + e.what());
      }
    }();
    Side side;
    side.points = flat.points;
    side.locations = flat.locations;
    side.tolerance = flat.tolerance;

    std::vector<Curve_location> wanted;
    for (const Key_point& key : given) {
      if (key.joint) {
        if (*key.joint >= outline.size())
          throw Invalid_argument_error(std::string("key point: the ") + which + " outline has " +
                                       std::to_string(outline.size()) + " segments, there is no joint " +
                                       std::to_string(*key.joint));
        wanted.push_back({*key.joint, 0.0});
      } else {
        if (!std::isfinite(key.point[0]) || !std::isfinite(key.point[1]))
          throw Invalid_argument_error("a key point has a coordinate that is not a finite number");
        wanted.push_back(nearest_location(outline, side, key.point));
      }
    }
    // Insert the new locations (those not already points).
    for (const Curve_location& w : wanted) {
      const auto at = std::lower_bound(side.locations.begin(), side.locations.end(), w, location_less);
      if (at != side.locations.end() && at->segment == w.segment && at->u == w.u) continue;
      const std::size_t index = static_cast<std::size_t>(at - side.locations.begin());
      side.locations.insert(at, w);
      side.points.insert(side.points.begin() + static_cast<std::ptrdiff_t>(index),
                         outline.segments[w.segment].point_at(w.u));
    }
    for (const Curve_location& w : wanted)
      side.keys.push_back(static_cast<std::size_t>(
          std::lower_bound(side.locations.begin(), side.locations.end(), w, location_less) -
          side.locations.begin()));

    CGAL::Polygon_2<K> polygon = as_polygon(side.points);
    const Outline_check check = check_outline(polygon);
    if (!check.is_valid())
      throw Invalid_outline_error(check.defect, role + "the outline, flattened within " +
                                                    internal::format_number(side.tolerance, 6) + ": " + check.reason);
    // Not polygon.orientation(): flattened points may repeat (a polygon's
    // repeated vertex, a curve through one point twice), see outline_orientation.
    if (internal::outline_orientation(polygon) == CGAL::CLOCKWISE) {
      // Keep point 0 first; point k becomes point n - k.
      const std::size_t n = side.points.size();
      std::reverse(side.points.begin() + 1, side.points.end());
      std::reverse(side.locations.begin() + 1, side.locations.end());
      for (std::size_t& k : side.keys) k = (n - k) % n;
    }
    return side;
  }

  /// The boundary location nearest to p (through the flattened polyline,
  /// then onto the curve by the parameter of the projection).
  static Curve_location nearest_location(const Curved_outline_2& outline, const Side& side, const Point& p) {
    const std::size_t n = side.points.size();
    double best = std::numeric_limits<double>::infinity();
    std::size_t chord = 0;
    double fraction = 0;
    for (std::size_t k = 0; k < n; ++k) {
      const Point& a = side.points[k];
      const Point& b = side.points[(k + 1) % n];
      const double dx = b[0] - a[0], dy = b[1] - a[1], length2 = dx * dx + dy * dy;
      const double s = length2 > 0 ? std::clamp(((p[0] - a[0]) * dx + (p[1] - a[1]) * dy) / length2, 0.0, 1.0) : 0;
      const double d = std::hypot(p[0] - (a[0] + s * dx), p[1] - (a[1] + s * dy));
      if (d < best) best = d, chord = k, fraction = s;
    }
    const Curve_location& from = side.locations[chord];
    const Curve_location& to = side.locations[(chord + 1) % n];
    if (from.u == 0.0 && fraction == 0.0) return from;
    // On the chord's piece of the curve: the parameter nearest to p, by a
    // golden-section search (the distance is unimodal on a flat piece).
    const Curve_segment& segment = outline.segments[from.segment];
    const auto distance = [&](double u) {
      const Point q = segment.point_at(u);
      return std::hypot(q[0] - p[0], q[1] - p[1]);
    };
    double lo = from.u, hi = to.segment == from.segment ? to.u : 1.0;
    const double ratio = 0.5 * (std::sqrt(5.0) - 1);
    for (int step = 0; step < 80 && hi - lo > 1e-15; ++step) {
      const double m1 = hi - ratio * (hi - lo), m2 = lo + ratio * (hi - lo);
      if (distance(m1) <= distance(m2)) hi = m2;
      else lo = m1;
    }
    double u = 0.5 * (lo + hi);
    // An end of the piece may be nearer than its inside.
    const double u_end = to.segment == from.segment ? to.u : 1.0;
    if (distance(from.u) <= distance(u)) u = from.u;
    if (distance(u_end) < distance(u)) u = u_end;
    if (u >= 1.0) return {(from.segment + 1) % outline.size(), 0.0};
    return {from.segment, u};
  }

  static CGAL::Polygon_2<K> as_polygon(const std::vector<Point>& points) {
    CGAL::Polygon_2<K> polygon;
    for (const Point& p : points) polygon.push_back(typename K::Point_2(p[0], p[1]));
    return polygon;
  }

  CGAL::Polygon_2<K> key_polygon(const Side& side) const {
    std::vector<Point> points;
    for (std::size_t k : side.keys) points.push_back(side.points[k]);
    return as_polygon(points);
  }

  /// Given keys: sorted along the source, the target in the same cyclic order.
  void order_given_keys() {
    const std::size_t count = source_.keys.size();
    std::vector<std::size_t> order(count);
    for (std::size_t k = 0; k < count; ++k) order[k] = k;
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return source_.keys[a] < source_.keys[b]; });
    std::vector<std::size_t> s, t;
    for (std::size_t k : order) s.push_back(source_.keys[k]), t.push_back(target_.keys[k]);
    for (std::size_t k = 1; k < count; ++k)
      if (s[k] == s[k - 1])
        throw Invalid_argument_error("key pairs " + std::to_string(order[k - 1] + 1) + " and " +
                                     std::to_string(order[k] + 1) + " name the same source point");
    // The target keys must rise cyclically: rotate so the smallest is first.
    const std::size_t first = static_cast<std::size_t>(std::min_element(t.begin(), t.end()) - t.begin());
    for (std::size_t k = 1; k < count; ++k) {
      const std::size_t a = (first + k - 1) % count, b = (first + k) % count;
      if (t[b] == t[a])
        throw Invalid_argument_error("key pairs " + std::to_string(order[a] + 1) + " and " +
                                     std::to_string(order[b] + 1) + " name the same target point");
      if (t[b] < t[a])
        throw Invalid_argument_error("the key points are not in the same order along both outlines (key pair " +
                                     std::to_string(order[b] + 1) + " is out of order)");
    }
    source_.keys = s;
    target_.keys = t;
  }

  void check_key_polygon(const Side& side, const char* which) const {
    const CGAL::Polygon_2<K> polygon = key_polygon(side);
    const Outline_check check = check_outline(polygon);
    if (!check.is_valid())
      throw Invalid_argument_error(std::string("the ") + which + " key points do not form a simple polygon: " +
                                   check.reason);
    if (internal::outline_orientation(polygon) != CGAL::COUNTERCLOCKWISE)
      throw Invalid_argument_error(std::string("the ") + which +
                                   " key points, in order, turn clockwise around the outline's inside; "
                                   "choose points that follow the outline more closely");
  }

  /// Automatic key points; while they do not form a simple counter-clockwise
  /// polygon, the stretch that turns most is split again.
  std::vector<std::size_t> automatic_keys(const Curved_outline_2& outline, Side& side, const char* which) const {
    Flattened_curve flat;
    flat.points = side.points;
    flat.locations = side.locations;
    flat.tolerance = side.tolerance;
    // The side may run the other way than `outline`: corners and turning do
    // not depend on the direction, and locations still name its segments.
    std::vector<std::size_t> keys = choose_key_points(outline, flat, options_.key_points);
    for (int attempt = 0;; ++attempt) {
      side.keys = keys;
      const CGAL::Polygon_2<K> polygon = key_polygon(side);
      if (check_outline(polygon).is_valid() && internal::outline_orientation(polygon) == CGAL::COUNTERCLOCKWISE)
        return keys;
      if (attempt == 64 || keys.size() == side.points.size())
        throw Invalid_argument_error(std::string("no simple key polygon found on the ") + which +
                                     " outline; give the key points (--keys)");
      internal::Key_point_splitter splitter(side.points, {keys.begin(), keys.end()});
      const auto stretches = splitter.stretches();
      const auto widest = std::max_element(stretches.begin(), stretches.end(), [](const auto& a, const auto& b) {
        return a.count == 0 || (b.count > 0 && (a.turning != b.turning ? a.turning < b.turning : a.length < b.length));
      });
      const auto p = splitter.split_point(*widest);
      if (!p) throw Invalid_argument_error(std::string("no simple key polygon found on the ") + which +
                                           " outline; give the key points (--keys)");
      keys.insert(std::upper_bound(keys.begin(), keys.end(), *p), *p);
    }
  }

  void finish() {
    const Polygon_morpher_2<K>& km = *key_morpher_;
    map_ = Affine_map_2::from(km.transformation());
    // The key morph's frames (its control points, or a fitted frame), in
    // the same coordinates as the flattened points.
    source_frame_ = km.source_frame();
    const internal::Local_frame target_frame = km.target_frame();
    pivot_ = options_.morph.pivot == Interpolation_pivot::source_centroid ? internal::area_centroid(source_.points)
                                                                          : Point{0, 0};
    source_local_.clear();
    target_local_.clear();
    for (const Point& p : source_.points) source_local_.push_back(internal::local_coordinates(p, source_frame_));
    for (const Point& p : target_.points) target_local_.push_back(internal::local_coordinates(p, target_frame));

    // Stretch by stretch between consecutive anchors: the key pairs that are
    // one to one. Where several keys of one outline share a partner the
    // correspondence of key points is not sharp, and the points in between are
    // left to the nearest rule rather than drawn onto one key.
    const auto& key_pairs = km.correspondence().pairs;
    const std::size_t count = key_pairs.size();
    std::vector<std::size_t> anchors;
    for (std::size_t k = 0; k < count; ++k) {
      const Vertex_pair& before = key_pairs[(k + count - 1) % count];
      const Vertex_pair& here = key_pairs[k];
      const Vertex_pair& after = key_pairs[(k + 1) % count];
      if (before.source != here.source && before.target != here.target && after.source != here.source &&
          after.target != here.target)
        anchors.push_back(k);
    }
    if (anchors.size() < 3) {
      anchors.clear();
      for (std::size_t k = 0; k < count; ++k) anchors.push_back(k);
    }
    const std::size_t ns = source_.points.size(), nt = target_.points.size();
    pairs_.clear();
    for (std::size_t k = 0; k < anchors.size(); ++k) {
      const Vertex_pair& here = key_pairs[anchors[k]];
      const Vertex_pair& next = key_pairs[anchors[(k + 1) % anchors.size()]];
      const std::size_t s0 = source_.keys[here.source], s1 = source_.keys[next.source];
      const std::size_t t0 = target_.keys[here.target], t1 = target_.keys[next.target];
      const std::size_t ls = (s1 + ns - s0) % ns, lt = (t1 + nt - t0) % nt;
      std::vector<internal::Local_point> a, b;
      for (std::size_t i = 0; i <= ls; ++i) a.push_back(source_local_[(s0 + i) % ns]);
      for (std::size_t j = 0; j <= lt; ++j) b.push_back(target_local_[(t0 + j) % nt]);
      const internal::Index_pairs stretch = options_.pairing == Point_pairing::ordered
                                                ? internal::ordered_pairing(a, b)
                                                : internal::nearest_pairing(a, b);
      for (const auto& p : stretch) pairs_.emplace_back((s0 + p.first) % ns, (t0 + p.second) % nt);
    }
  }

  Curve_morph_options options_;
  Side source_, target_;
  std::optional<Polygon_morpher_2<K>> key_morpher_;
  Affine_map_2 map_;
  internal::Local_frame source_frame_{};
  Point pivot_{0, 0};
  std::vector<internal::Local_point> source_local_, target_local_;
  std::vector<std::pair<std::size_t, std::size_t>> pairs_;
};

}  // namespace fuzzymorph

#endif  // FUZZYMORPH_CURVE_CURVE_MORPHER_2_H
