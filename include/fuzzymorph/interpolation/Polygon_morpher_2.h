// Polygon_morpher_2: the fuzzy morph of one outline into another (Zhang
// 1996). It computes the vertex correspondence, the control triple and the
// affine transformation once, and then gives the in-between polygon at any t
// in [0, 1].
//
// In-betweens (the paper's "normalized local coordinates"): the control
// triple gives a frame (B; A - B, C - B) on each outline. Every corresponding
// pair (X1, X2) gets affine coordinates (u1, v1) of X1 in the source frame and
// (u2, v2) of X2 in the target frame. At t the frame is carried by T_t
// (`interpolate_transformation`), the coordinates are blended linearly, and
//   X(t) = B_t + u (A_t - B_t) + v (C_t - B_t).
// Equivalently X(t) = T_t((1 - t) X1 + t T^-1 X2).
//
// Other methods take the same correspondence (`Interpolation_method`): linear
// vertex paths and the intrinsic blend of Sederberg et al. 1993 are the
// baselines of the quality benchmark. The correspondence itself may also be
// the physically based one of Sederberg and Greenwood 1992
// (`Correspondence_method::physical`).
//
// Frame t = 0 is the source and t = 1 the target, exactly (their own
// vertices, starting at the first pair, consecutive coincident vertices
// merged). In between there is one vertex per pair. Where several vertices
// of one outline go to one vertex of the other, their paths converge on it
// (`Collapse_rule::converge`, the paper's) or end spread along the edges next
// to it (`Collapse_rule::spread`).
//
// Kernel requirements: those of `compute_vertex_correspondence` and
// `affine_transformation`; `Point_2` constructible from two doubles.
#ifndef FUZZYMORPH_INTERPOLATION_POLYGON_MORPHER_2_H
#define FUZZYMORPH_INTERPOLATION_POLYGON_MORPHER_2_H

#include <fuzzymorph/correspondence/Fuzzy_correspondence_2.h>
#include <fuzzymorph/correspondence/outlines_coincide.h>
#include <fuzzymorph/correspondence/physical_correspondence.h>
#include <fuzzymorph/exceptions.h>
#include <fuzzymorph/internal/format_number.h>
#include <fuzzymorph/interpolation/affine_transformation.h>
#include <fuzzymorph/interpolation/choose_control_triple.h>
#include <fuzzymorph/interpolation/convex_combination_morph.h>
#include <fuzzymorph/interpolation/fit_affine_transformation.h>
#include <fuzzymorph/interpolation/interpolate_transformation.h>
#include <fuzzymorph/interpolation/internal/local_frame.h>
#include <fuzzymorph/interpolation/internal/pull_ring_towards.h>
#include <fuzzymorph/interpolation/intrinsic_in_between.h>
#include <fuzzymorph/interpolation/linear_in_between.h>
#include <fuzzymorph/interpolation/morph_options.h>
#include <fuzzymorph/interpolation/polar_decomposition.h>
#include <fuzzymorph/interpolation/rigid_interpolation.h>
#include <fuzzymorph/polygon/check_outline.h>
#include <fuzzymorph/polygon/normalize_outline.h>
#include <fuzzymorph/triangulation/compatible_triangulation.h>

#include <CGAL/Aff_transformation_2.h>
#include <CGAL/Polygon_2.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <exception>
#include <limits>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace fuzzymorph {
namespace internal {

/// `count` >= 2 polygons of `morpher` at t = k / (count - 1), the last at 1 exactly.
template <class Morpher>
auto sample_frames(const Morpher& morpher, std::size_t count) {
  if (count < 2) throw Invalid_argument_error("a morph needs at least 2 frames, got " + std::to_string(count));
  std::vector<decltype(morpher.polygon_at(0.0))> result;
  result.reserve(count);
  for (std::size_t k = 0; k < count; ++k)
    result.push_back(morpher.polygon_at(k + 1 == count ? 1.0 : static_cast<double>(k) / static_cast<double>(count - 1)));
  return result;
}

}  // namespace internal

template <class K>
class Polygon_morpher_2 {
public:
  using Point = std::array<double, 2>;

  /// Correspondence, control triple and transformation computed here.
  Polygon_morpher_2(const CGAL::Polygon_2<K>& source, const CGAL::Polygon_2<K>& target,
                    const Morph_options& options = {})
      : options_(options) {
    // The automatic choice needs the sizes; the fuzzy worker normalizes itself.
    if (options.correspondence_method != Correspondence_method::fuzzy) {
      source_ = internal::normalize_named(source, "source");
      target_ = internal::normalize_named(target, "target");
      const std::size_t m = std::max(source_.size(), target_.size()), n = std::min(source_.size(), target_.size());
      // The positional search bounds its starts and visits few of them, so
      // it stays fast up to the search's own limit.
      const double cells = internal::physical_correspondence_cells(m, n, options.correspondence.hint.has_value());
      // By position unless one outline is turned against the other (the
      // test only where a physical search is possible at all).
      if (options.position == Position_rule::automatic && cells <= internal::physical_max_cells)
        outline_turn_ = fuzzymorph::outline_turn(source_.polygon, target_.polygon);
      positional_ = options.position == Position_rule::always || (outline_turn_ && !outline_turn_->turned);
      physical_ = options.correspondence_method == Correspondence_method::physical ||
                  cells <= automatic_physical_max_cells || (positional_ && cells <= internal::physical_max_cells);
      if (!physical_) positional_ = false;
    }
    if (physical_) {
      Physical_work_weights work = options.physical_work;
      if (positional_ && !(work.displacement > 0)) work.displacement = positional_displacement_weight;
      correspondence_ = physical_correspondence(source, target, work, options.correspondence.hint);
    } else {
      const Fuzzy_correspondence_2<K> problem(source, target, options.correspondence.weights);
      source_ = problem.source();
      target_ = problem.target();
      // Automatic, beyond `automatic_exact_fuzzy_pairs` (or the exact
      // search's own limit): the multi-resolution search (reported by
      // `used_multiresolution_fallback`), since the caller chose no
      // correspondence in particular.
      Correspondence_options search = options.correspondence;
      const double cells = static_cast<double>(source_.size()) * static_cast<double>(target_.size());
      if (options.correspondence_method == Correspondence_method::automatic && !search.hint &&
          search.solver != Correspondence_solver::multiresolution &&
          cells > std::min(search.max_exact_pairs, automatic_exact_fuzzy_pairs)) {
        search.solver = Correspondence_solver::multiresolution;
        multiresolution_fallback_ = true;
      }
      correspondence_ = problem.solve(search);
    }
    // A search through a known pair (the caller's hint) lists its pairs
    // from that pair, and the positional search from the start it settled
    // on; frame 0 lists the source from its first vertex all the same.
    start_at_source_vertex_zero();
    if (options.transformation == Transformation_rule::control_triple)
      control_ = choose_control_triple(source_, target_, correspondence_.pairs, options.smoothness);
    else
      control_.rule = Control_triple_rule::none;
    prepare();
  }

  /// With the caller's correspondence (`pairs` in input indices, as
  /// `compute_vertex_correspondence` returns them); `control`, if given,
  /// holds three indices into `pairs` for the control triple.
  Polygon_morpher_2(const CGAL::Polygon_2<K>& source, const CGAL::Polygon_2<K>& target,
                    const std::vector<Vertex_pair>& pairs,
                    const std::optional<std::array<std::size_t, 3>>& control = std::nullopt,
                    const Morph_options& options = {})
      : options_(options), source_(normalize_outline(source)), target_(normalize_outline(target)) {
    init_with_pairs(pairs, control);
  }

  const Vertex_correspondence& correspondence() const noexcept { return correspondence_; }
  /// Which correspondence was computed: physical or fuzzy (given pairs: fuzzy).
  /// True where the automatic correspondence was larger than the exact
  /// search takes by default (`automatic_exact_fuzzy_pairs`, or
  /// `Correspondence_options::max_exact_pairs` if lower) and the
  /// multi-resolution solver found it instead.
  bool used_multiresolution_fallback() const noexcept { return multiresolution_fallback_; }

  /// Whether the correspondence weighed where the vertices are
  /// (`Morph_options::position`).
  bool used_positional_correspondence() const noexcept { return positional_; }

  /// The turn test by which `Position_rule::automatic` decided
  /// (`outline_turn`), where it was made: not for the fuzzy correspondence,
  /// `Position_rule::always` or `never`, or outlines beyond the physical
  /// search's size.
  const std::optional<Outline_turn>& outline_turn() const noexcept { return outline_turn_; }

  Correspondence_method correspondence_method() const noexcept {
    return physical_ ? Correspondence_method::physical : Correspondence_method::fuzzy;
  }
  /// The control triple; `rule == Control_triple_rule::none` when T was
  /// fitted to all pairs (`Transformation_rule::least_squares_*`).
  const Control_triple& control_triple() const noexcept { return control_; }
  /// The frames the local coordinates refer to: (A, B, C) on the source and
  /// their images under T on the target (the control points, or a frame at
  /// the source's centroid when T was fitted).
  const internal::Local_frame& source_frame() const noexcept { return frame_; }
  const internal::Local_frame& target_frame() const noexcept { return target_frame_; }
  /// T, taking the source control points onto the target ones.
  const CGAL::Aff_transformation_2<K>& transformation() const noexcept { return transformation_; }
  const Polar_decomposition& decomposition() const noexcept { return decomposition_; }
  /// The point that travels on a straight line (see `Interpolation_pivot`).
  Point pivot() const noexcept { return pivot_; }
  const Morph_options& options() const noexcept { return options_; }
  /// The compatible triangulation of the rigid method (its first points are
  /// the pairs' points, in pair order), or null where it is not used.
  const Compatible_triangulation* triangulation() const noexcept { return triangulation_.get(); }

  /// T_t as a CGAL transformation.
  CGAL::Aff_transformation_2<K> transformation_at(double t) const {
    return interpolate_transformation(map_, t, pivot_, options_.blend).template to_cgal<K>();
  }

  /// One position per pair (no merging), in pair order. At t = 0 and 1 these
  /// are the source and target vertices (spread points with
  /// `Collapse_rule::spread`).
  std::vector<Point> vertices_at(double t) const {
    check_t(t);
    if (t == 0.0) return source_points_;
    if (t == 1.0) return target_points_;
    return checked_in_between(t);
  }

  /// The same, and with `Extrapolation::continued` also at a finite t
  /// outside [0, 1], where the positions continue the formula of
  /// `options().method` (T_t = M_t (X - p) + (1 - t) p + t T(p) with M_t
  /// from `blend_matrix`, and u, v = (1 - t) u1 + t u2 for the fuzzy
  /// method). In [0, 1] the result is exactly `vertices_at(t)`. Outside,
  /// frames are not checked and no fallback replaces them: the fallback is
  /// another method, and switching to it past an end would make the paths
  /// jump there. Just past 0 and 1 a frame is near the end outlines; far
  /// out it may cross itself (a rigid motion stays rigid, with
  /// `Matrix_blend::shoemake_duff`). Far enough out, the intrinsic methods'
  /// blended edge lengths turn negative, and their area is left unscaled
  /// where the blended area is not positive.
  std::vector<Point> vertices_at(double t, Extrapolation extrapolation) const {
    if (extrapolation == Extrapolation::none || (t >= 0.0 && t <= 1.0)) return vertices_at(t);
    if (!std::isfinite(t)) throw Invalid_argument_error("t must be finite, got " + internal::format_number(t));
    return in_between(options_.method, t);
  }

  /// The in-between polygon at t in [0, 1]: exactly the source at 0 and the
  /// target at 1.
  CGAL::Polygon_2<K> polygon_at(double t) const {
    check_t(t);
    CGAL::Polygon_2<K> polygon;
    if (t == 0.0 || t == 1.0) {
      const Normalized_outline<K>& outline = t == 0.0 ? source_ : target_;
      std::vector<std::size_t> vertices;
      for (const Vertex_pair& p : correspondence_.pairs) {
        const std::size_t v = outline.normalized_index[t == 0.0 ? p.source : p.target];
        if (vertices.empty() || vertices.back() != v) vertices.push_back(v);
      }
      while (vertices.size() > 1 && vertices.back() == vertices.front()) vertices.pop_back();
      for (std::size_t v : vertices) polygon.push_back(outline.polygon[v]);
      return polygon;
    }
    return polygon_of_vertices(vertices_at(t));
  }

  /// `polygon_at(t)` for t in (0, 1) from `vertices_at(t)`, for a caller
  /// that needs both and would otherwise compute the frame twice.
  CGAL::Polygon_2<K> polygon_of_vertices(const std::vector<Point>& vertices) const {
    CGAL::Polygon_2<K> polygon;
    for (const Point& p : vertices) polygon.push_back(typename K::Point_2(p[0], p[1]));
    return polygon;
  }

  /// `count` >= 2 frames at t = k / (count - 1).
  std::vector<CGAL::Polygon_2<K>> frames(std::size_t count) const { return internal::sample_frames(*this, count); }

private:
  /// The body of the constructor with the caller's correspondence.
  void init_with_pairs(const std::vector<Vertex_pair>& pairs, const std::optional<std::array<std::size_t, 3>>& control) {
    if (pairs.size() < 3) throw Invalid_argument_error("a correspondence needs at least 3 pairs");
    correspondence_.pairs = pairs;
    correspondence_.start = pairs.front();
    correspondence_.source_vertices = source_.size();
    correspondence_.target_vertices = target_.size();
    const internal::Pair_frames<K> frames =
        internal::pair_frames(source_, target_, pairs, options_.smoothness);
    double cost = 0;
    for (const Vertex_pair& p : pairs)
      cost += 1 - triangle_similarity(vertex_triangle_of(source_, p.source),
                                      vertex_triangle_of(target_, p.target), options_.correspondence.weights);
    correspondence_.cost = cost;
    correspondence_.similarity = 1 - cost / static_cast<double>(pairs.size());
    if (control) {
      for (std::size_t k : *control)
        if (k >= pairs.size())
          throw Invalid_argument_error("control triple index " + std::to_string(k) + " is out of range");
      const auto& c = *control;
      if (c[0] == c[1] || c[1] == c[2] || c[0] == c[2] || !frames.is_valid(c[0], c[1], c[2]))
        throw Invalid_argument_error(
            "the given control triple is degenerate: its source or target points are collinear (or so nearly "
            "that double rounding makes them so), or their orientations differ");
      control_ = internal::make_control_triple(frames, pairs, *control, Control_triple_rule::given);
    } else if (options_.transformation == Transformation_rule::control_triple) {
      control_ = choose_control_triple(source_, target_, pairs, options_.smoothness);
    } else {
      control_.rule = Control_triple_rule::none;
    }
    prepare();
  }

  /// Turns the pairs to begin at the first pair (in cyclic order) on the
  /// source's normalized vertex 0.
  void start_at_source_vertex_zero() {
    auto& pairs = correspondence_.pairs;
    const std::size_t count = pairs.size();
    const auto on_zero = [&](std::size_t k) { return source_.normalized_index[pairs[k % count].source] == 0; };
    for (std::size_t k = 0; k < count; ++k)
      if (on_zero(k) && !on_zero(k + count - 1)) {
        std::rotate(pairs.begin(), pairs.begin() + static_cast<std::ptrdiff_t>(k), pairs.end());
        break;
      }
    correspondence_.start = pairs.front();
  }

  struct Local {
    double u1, v1, u2, v2;
  };

  /// The frame at t in (0, 1), replaced by the first valid fallback where it
  /// is not a valid outline (as it is where none is, or without a fallback).
  std::vector<Point> checked_in_between(double t) const {
    std::vector<Point> out = in_between(options_.method, t);
    if (options_.fallback.empty() || is_valid_frame(out)) return out;
    for (const Interpolation_method method : options_.fallback) {
      std::vector<Point> candidate;
      const bool guided = method == Interpolation_method::convex_combination && method != options_.method;
      try {
        // The convex-combination fallback keeps the frame where it is an
        // embedding and departs from it only around its folds.
        candidate = guided ? convex_morph().ring_guided_by(t, guide_at(t, out)) : in_between(method, t);
      } catch (const std::exception&) {
        // A method that cannot be built here (a triangulation too large, or
        // failing at the limits of double) gives no frame: the frame stays
        // as it is and is reported invalid, as before the fallback.
        continue;
      }
      if (!is_valid_frame(candidate)) continue;
      if (guided) {
        // The mend keeps the box's triangulation an embedding, which can move
        // ring points the outline does not need moved: drawn back to the
        // frame wherever the ring stays simple, and certified again. Only
        // where the mend was local (some ring point still where the frame
        // has it): a frame solved over the whole box is the morph's own, every
        // point moved, and drawn back to a frame it does not follow it keeps
        // the points the folds pin far out, as spikes (USA to China).
        if (options_.pull_mended_ring && keeps_a_point_of(candidate, out)) {
          std::vector<Point> pulled = candidate;
          if (internal::pull_ring_towards(pulled, out) > 0 && is_valid_frame(pulled))
            return pulled;
        }
        return candidate;
      }
      // Placed where the frame it replaces is, so the vertex paths do not
      // jump to where the other method puts its frames; checked again, as
      // rounding can make a frame that nearly touches itself cross.
      std::vector<Point> placed = fitted_onto(candidate, out);
      return is_valid_frame(placed) ? placed : candidate;
    }
    return out;  // no method gives a valid frame here
  }

  /// The guide of the convex-combination fallback for the frame `ring` at t:
  /// the ring, and with the rigid method its Steiner points as well.
  std::vector<Point> guide_at(double t, const std::vector<Point>& ring) const {
    if (options_.method != Interpolation_method::rigid || !rigid_) return ring;
    return rigid_->positions_at(t);
  }

  /// Whether some point of `ring` is exactly where `frame` has it.
  static bool keeps_a_point_of(const std::vector<Point>& ring, const std::vector<Point>& frame) {
    for (std::size_t k = 0; k < ring.size(); ++k)
      if (ring[k] == frame[k]) return true;
    return false;
  }

  /// `moving` turned and shifted onto `fixed`, in least squares over the
  /// corresponding points (the same count).
  static std::vector<Point> fitted_onto(std::vector<Point> moving, const std::vector<Point>& fixed) {
    const internal::Rigid_fit fit = internal::best_rigid_fit(moving, fixed);
    for (Point& p : moving) {
      const double x = p[0] - fit.moving_centroid[0], y = p[1] - fit.moving_centroid[1];
      p = {fit.fixed_centroid[0] + fit.cos * x - fit.sin * y, fit.fixed_centroid[1] + fit.sin * x + fit.cos * y};
    }
    return moving;
  }

  /// The frame at t in (0, 1) by `method`.
  std::vector<Point> in_between(Interpolation_method method, double t) const {
    if (method == Interpolation_method::linear) return linear_in_between(source_points_, target_points_, t);
    if (method == Interpolation_method::rigid) {
      std::vector<Point> out = rigid_->positions_at(t);
      out.resize(source_points_.size());  // the outline; Steiner points follow it
      return out;
    }
    if (method == Interpolation_method::convex_combination) return convex_morph().ring_at(t);
    if (method == Interpolation_method::intrinsic)
      return with_blended_area(intrinsic_between(source_points_, target_points_, intrinsic_outlines().target, t), t);
    const Matrix_2 m = blend_matrix(decomposition_, t, options_.blend);
    const std::array<double, 2> image = map_(pivot_[0], pivot_[1]);
    const Point moved_pivot{(1 - t) * pivot_[0] + t * image[0], (1 - t) * pivot_[1] + t * image[1]};
    const auto carry = [&](const Point& x) {
      const double dx = x[0] - pivot_[0], dy = x[1] - pivot_[1];
      return Point{moved_pivot[0] + m[0][0] * dx + m[0][1] * dy, moved_pivot[1] + m[1][0] * dx + m[1][1] * dy};
    };
    if (method == Interpolation_method::fuzzy_intrinsic) {
      std::vector<Point> out =
          intrinsic_between(source_points_, aligned_target_points_, intrinsic_outlines().aligned_target, t);
      for (Point& x : out) x = carry(x);
      return with_blended_area(std::move(out), t);
    }
    const Point a = carry(frame_[0]), b = carry(frame_[1]), c = carry(frame_[2]);
    const internal::Local_frame frame{a, b, c};
    std::vector<Point> out;
    out.reserve(local_.size());
    for (const Local& l : local_)
      out.push_back(internal::point_in_frame((1 - t) * l.u1 + t * l.u2, (1 - t) * l.v1 + t * l.v2, frame));
    return out;
  }

  /// `frame` scaled about its area centroid to (1 - t) A0 + t A1, when
  /// `blend_intrinsic_area` is set and both areas are positive.
  std::vector<Point> with_blended_area(std::vector<Point> frame, double t) const {
    if (!options_.blend_intrinsic_area) return frame;
    const double area = internal::signed_area(frame);
    const double wanted = (1 - t) * source_area_ + t * target_area_;
    if (!(area > 0) || !(wanted > 0)) return frame;
    const double scale = std::sqrt(wanted / area);
    const Point c = internal::area_centroid(frame);
    for (Point& p : frame) p = {c[0] + scale * (p[0] - c[0]), c[1] + scale * (p[1] - c[1])};
    return frame;
  }

  /// `intrinsic_in_between` of the source points and `target` (the target
  /// points or their image under T^-1), from their intrinsic quantities
  /// computed once (`intrinsic_outlines`): the same frame, without redoing
  /// the t-independent part at every frame.
  std::vector<Point> intrinsic_between(const std::vector<Point>& source, const std::vector<Point>& target,
                                       const internal::Intrinsic_outline& target_outline, double t) const {
    if (t == 0.0) return source;
    if (t == 1.0) return target;
    return internal::intrinsic_in_between(intrinsic_outlines().source, target_outline, t, options_.intrinsic_closure);
  }

  /// Whether the frame is a valid outline, decided exactly (`check_outline`;
  /// the verdict only, which for a frame that is not simple saves the search
  /// for where it meets itself).
  static bool is_valid_frame(const std::vector<Point>& points) {
    CGAL::Polygon_2<K> polygon;
    for (const Point& p : points) polygon.push_back(typename K::Point_2(p[0], p[1]));
    return is_valid_outline(polygon);
  }


  static Point plain(const typename K::Point_2& p) { return {CGAL::to_double(p.x()), CGAL::to_double(p.y())}; }

  static Vertex_triangle vertex_triangle_of(const Normalized_outline<K>& o, std::size_t input_index) {
    if (input_index >= o.normalized_index.size())
      throw Invalid_argument_error("a corresponding pair names vertex " + std::to_string(input_index) +
                                   ", out of range");
    const std::size_t n = o.size(), k = o.normalized_index[input_index];
    return vertex_triangle(o.polygon[(k + n - 1) % n], o.polygon[k], o.polygon[(k + 1) % n]);
  }

  static void check_t(double t) {
    if (!(t >= 0.0 && t <= 1.0)) throw Invalid_argument_error("t must lie in [0, 1], got " + internal::format_number(t));
  }

  void prepare() {
    const auto& pairs = correspondence_.pairs;
    std::vector<Point> x1, x2;
    for (const Vertex_pair& p : pairs) {
      x1.push_back(plain(source_.polygon[source_.normalized_index[p.source]]));
      x2.push_back(plain(target_.polygon[target_.normalized_index[p.target]]));
    }
    if (options_.collapse == Collapse_rule::spread) {
      spread_collapsed(x2, [&](const Vertex_pair& p) { return target_.normalized_index[p.target]; }, target_);
      spread_collapsed(x1, [&](const Vertex_pair& p) { return source_.normalized_index[p.source]; }, source_);
    }
    std::optional<Affine_map_2> fitted;
    if (control_.rule == Control_triple_rule::none)
      fitted = fit_affine_transformation(x1, x2,
                                         options_.transformation == Transformation_rule::least_squares_similarity
                                             ? Affine_fit::similarity
                                             : Affine_fit::affine);
    if (control_.rule == Control_triple_rule::none && !fitted)  // nothing to fit: the paper's triple
      control_ = choose_control_triple(source_, target_, pairs, options_.smoothness);
    if (fitted) {
      map_ = *fitted;
      transformation_ = map_.to_cgal<K>();
      // A frame at the source's centroid, as large as the outline; the
      // target frame is its image.
      const Point c = area_centroid(source_.polygon);
      double extent = 0;
      for (const Point& p : x1) extent = std::max({extent, std::abs(p[0] - c[0]), std::abs(p[1] - c[1])});
      frame_ = {Point{c[0] + extent, c[1]}, c, Point{c[0], c[1] + extent}};
      for (int k = 0; k < 3; ++k) target_frame_[k] = map_(frame_[k][0], frame_[k][1]);
    } else {
      std::array<typename K::Point_2, 3> s, d;
      for (int k = 0; k < 3; ++k) {
        s[k] = source_.polygon[source_.normalized_index[control_.pairs[k].source]];
        d[k] = target_.polygon[target_.normalized_index[control_.pairs[k].target]];
      }
      transformation_ = affine_transformation<K>(s, d);
      map_ = Affine_map_2::from(transformation_);
      // The paper's frames: B is the middle pair of the triple.
      frame_ = {plain(s[0]), plain(s[1]), plain(s[2])};
      target_frame_ = {plain(d[0]), plain(d[1]), plain(d[2])};
    }
    decomposition_ = polar_decomposition(map_.linear);  // throws on a reflection
    if (options_.pivot == Interpolation_pivot::source_centroid) {
      pivot_ = area_centroid(source_.polygon);
    } else {
      pivot_ = {0.0, 0.0};
    }
    local_.clear();
    for (std::size_t k = 0; k < pairs.size(); ++k) {
      const auto l1 = internal::local_coordinates(x1[k], frame_);
      const auto l2 = internal::local_coordinates(x2[k], target_frame_);
      local_.push_back({l1[0], l1[1], l2[0], l2[1]});
    }
    aligned_target_points_.clear();
    {
      const Affine_map_2 back = map_.inverse();
      for (const Point& x : x2) aligned_target_points_.push_back(back(x[0], x[1]));
    }
    source_area_ = internal::signed_area(x1);
    target_area_ = internal::signed_area(x2);
    source_points_ = std::move(x1);
    target_points_ = std::move(x2);
    intrinsic_ = std::make_shared<Lazy_intrinsic_outlines>();
    prepare_rigid();
  }

  bool uses(Interpolation_method method) const {
    return options_.method == method ||
           std::find(options_.fallback.begin(), options_.fallback.end(), method) != options_.fallback.end();
  }

  /// The compatible triangulation and the factored least squares of the
  /// rigid method, where it is used.
  void prepare_rigid() {
    triangulation_.reset();
    rigid_.reset();
    convex_ = std::make_shared<Lazy_convex_combination>();
    const bool rigid = uses(Interpolation_method::rigid);
    // As a fallback the convex-combination morph waits for a frame that needs it.
    const bool convex = options_.method == Interpolation_method::convex_combination;
    if (!rigid && !convex) return;
    if (options_.collapse != Collapse_rule::spread)
      throw Invalid_argument_error(std::string("the ") + (rigid ? "rigid" : "convex-combination") +
                                   " method needs the spread collapse: vertices converging on one point leave no "
                                   "triangle between them");
    auto triangulation = std::make_shared<Compatible_triangulation>(
        compatible_triangulation(source_points_, target_points_, options_.triangulation));
    if (rigid)
      rigid_ = std::make_shared<const Rigid_interpolation>(triangulation->source, triangulation->target,
                                                           triangulation->triangles);
    triangulation_ = std::move(triangulation);
    if (convex) convex_morph();
  }

  /// Runs of consecutive pairs on one vertex of `outline`: the middle pair
  /// keeps the vertex, the others move along the incoming (before) and
  /// outgoing (after) edges, at most halfway, in order.
  template <class Vertex_of>
  void spread_collapsed(std::vector<Point>& points, const Vertex_of& vertex_of, const Normalized_outline<K>& outline) {
    const auto& pairs = correspondence_.pairs;
    const std::size_t count = pairs.size(), n = outline.size();
    // Start the scan at a pair that begins a run.
    std::size_t first = 0;
    while (first < count && vertex_of(pairs[first]) == vertex_of(pairs[(first + count - 1) % count])) ++first;
    if (first == count) return;  // every pair on one vertex: nothing sensible to spread
    for (std::size_t start = first, scanned = 0; scanned < count;) {
      std::size_t length = 1;
      while (length < count && vertex_of(pairs[(start + length) % count]) == vertex_of(pairs[start])) ++length;
      if (length > 1) {
        const std::size_t v = vertex_of(pairs[start]);
        const Point here = plain(outline.polygon[v]);
        const Point before = plain(outline.polygon[(v + n - 1) % n]);
        const Point after = plain(outline.polygon[(v + 1) % n]);
        const std::size_t middle = (length - 1) / 2;
        for (std::size_t k = 0; k < length; ++k) {
          Point& p = points[(start + k) % count];
          if (k < middle) {
            const double f = 0.5 * static_cast<double>(middle - k) / static_cast<double>(middle + 1);
            p = {here[0] + f * (before[0] - here[0]), here[1] + f * (before[1] - here[1])};
          } else if (k > middle) {
            const double f = 0.5 * static_cast<double>(k - middle) / static_cast<double>(length - middle);
            p = {here[0] + f * (after[0] - here[0]), here[1] + f * (after[1] - here[1])};
          }
        }
      }
      start = (start + length) % count;
      scanned += length;
    }
  }

  static Point area_centroid(const CGAL::Polygon_2<K>& polygon) {
    std::vector<Point> points;
    points.reserve(polygon.size());
    for (const auto& p : polygon) points.push_back(plain(p));
    return internal::area_centroid(points);
  }

  Morph_options options_;
  bool physical_ = false;
  bool positional_ = false;
  std::optional<Outline_turn> outline_turn_;
  bool multiresolution_fallback_ = false;
  Normalized_outline<K> source_;
  Normalized_outline<K> target_;
  Vertex_correspondence correspondence_;
  Control_triple control_;
  CGAL::Aff_transformation_2<K> transformation_;
  Affine_map_2 map_;
  Polar_decomposition decomposition_;
  Point pivot_{0, 0};
  internal::Local_frame frame_{};
  internal::Local_frame target_frame_{};
  std::vector<Local> local_;
  std::vector<Point> source_points_, target_points_;
  std::vector<Point> aligned_target_points_;  // T^-1 of the target points (fuzzy_intrinsic)
  double source_area_ = 0, target_area_ = 0;
  // Shared: a morpher is copied freely, and these do not change once made.
  std::shared_ptr<const Compatible_triangulation> triangulation_;
  std::shared_ptr<const Rigid_interpolation> rigid_;
  /// Built once, on first use, by whichever copy of the morpher needs it.
  struct Lazy_convex_combination {
    std::once_flag once;
    std::unique_ptr<const Convex_combination_morph> morph;
    std::exception_ptr error;
  };
  std::shared_ptr<Lazy_convex_combination> convex_ = std::make_shared<Lazy_convex_combination>();
  /// The intrinsic quantities of the source, target and T^-1 target points,
  /// made on the first intrinsic or fuzzy-intrinsic frame (only a fallback by
  /// default, so most morphs never need them), shared like the above.
  struct Lazy_intrinsic_outlines {
    std::once_flag once;
    std::optional<internal::Intrinsic_outline> source, target, aligned_target;
  };
  std::shared_ptr<Lazy_intrinsic_outlines> intrinsic_ = std::make_shared<Lazy_intrinsic_outlines>();

  struct Intrinsic_outlines {
    const internal::Intrinsic_outline &source, &target, &aligned_target;
  };
  Intrinsic_outlines intrinsic_outlines() const {
    std::call_once(intrinsic_->once, [&] {
      intrinsic_->source.emplace(source_points_);
      intrinsic_->target.emplace(target_points_);
      intrinsic_->aligned_target.emplace(aligned_target_points_);
    });
    return {*intrinsic_->source, *intrinsic_->target, *intrinsic_->aligned_target};
  }

  const Convex_combination_morph& convex_morph() const {
    std::call_once(convex_->once, [&] {
      try {
        if (options_.collapse != Collapse_rule::spread)
          throw Invalid_argument_error(
              "the convex-combination method needs the spread collapse: vertices converging on one point leave no "
              "triangle between them");
        // The rigid method's triangulation where there is one; else the
        // morph triangulates the interior itself (beside its annulus).
        convex_->morph =
            triangulation_ ? std::make_unique<const Convex_combination_morph>(source_points_, target_points_,
                                                                              *triangulation_, options_.convex_combination)
                           : std::make_unique<const Convex_combination_morph>(
                                 source_points_, target_points_, options_.triangulation, options_.convex_combination);
      } catch (...) {
        convex_->error = std::current_exception();
      }
    });
    if (convex_->error) std::rethrow_exception(convex_->error);
    return *convex_->morph;
  }
};

/// The frames of the fuzzy morph of `source` into `target`, at
/// t = k / (count - 1), k = 0..count-1.
template <class K>
std::vector<CGAL::Polygon_2<K>> morph_frames(const CGAL::Polygon_2<K>& source, const CGAL::Polygon_2<K>& target,
                                             std::size_t count, const Morph_options& options = {}) {
  return Polygon_morpher_2<K>(source, target, options).frames(count);
}

}  // namespace fuzzymorph

#endif  // FUZZYMORPH_INTERPOLATION_POLYGON_MORPHER_2_H
