// morph_quality: numbers that say how good a morph's in-betweens are, for
// comparing methods on the same pair (the quality benchmark,
// `fuzzymorph bench-quality`, doc/quality.md).
//
// Input: the frames of one morph at increasing t, each the positions of the
// same corresponding points (one per pair, in order, repeats allowed: use
// `vertices_at`, not the merged `polygon_at`), the first at t = 0 and the
// last at t = 1. Every measure compares an in-between with the straight
// blend of the two end frames' own quantities, so it needs no reference
// morph:
//
// - area deviation: max over t of |A(t) - ((1 - t) A0 + t A1)| / max(A0, A1);
// - least area ratio: min over t of A(t) / ((1 - t) A0 + t A1), below 1 when
//   the in-betweens shrink (linear interpolation of a turning shape);
// - edge-length distortion: max over t of sum_k |L_k(t) - blend_k(t)| /
//   sum_k blend_k(t), the relative deviation of the edge lengths from their
//   blends;
// - angle distortion: max over t of the mean over vertices of |theta_k(t) -
//   blend_k(t)| of the turning angles, in degrees;
// - path roughness: max over points and inner frames of the second difference
//   |X(t_{i+1}) - 2 X(t_i) + X(t_{i-1})| divided by the outlines' size (the
//   larger bounding-box diagonal of the end frames); 0 for straight paths at
//   uniform speed;
// - turn: max over t of the angle of the rotation that best takes the straight
//   blend of the end frames, (1 - t) X0 + t X1, onto the in-between (least
//   squares about their centroids), in degrees; 0 for linear in-betweens.
//   Between outlines drawn in one frame (maps, glyphs) it is how far the
//   in-betweens spin; between a shape and a copy turned on purpose it is that
//   turn, as it should be;
// - detour: for each in-between F (not the first frame S, not the last T),
//   (H(F, S) + H(F, T)) / H(S, T), H the Hausdorff distance between the
//   boundaries (hausdorff_distance.h), the denominator at least 1e-3 of the
//   outlines' size; the max over the in-betweens, 1 when there are none. By
//   the triangle inequality it is at least 1 (up to that floor and H's 1e-3
//   tolerance): a morph that goes straight from one outline to the other
//   stays near 1, one that spins, swells or folds on the way is far above.
//   It needs no correspondence, so `morph_detour` takes frames of any point
//   counts (another library's).
//
// Validity is not measured here: `check_frames` decides it exactly.
#ifndef FUZZYMORPH_QUALITY_MORPH_QUALITY_H
#define FUZZYMORPH_QUALITY_MORPH_QUALITY_H

#include <fuzzymorph/exceptions.h>
#include <fuzzymorph/interpolation/internal/local_frame.h>
#include <fuzzymorph/interpolation/intrinsic_in_between.h>
#include <fuzzymorph/quality/hausdorff_distance.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <string>
#include <vector>

namespace fuzzymorph {

struct Morph_quality {
  double area_deviation = 0;
  double least_area_ratio = 1;
  double edge_length_distortion = 0;
  double angle_distortion_degrees = 0;
  double path_roughness = 0;
  double turn_degrees = 0;
  double detour = 1;
};

namespace internal {

inline double bounding_diagonal(const std::vector<std::array<double, 2>>& p) {
  double x0 = p[0][0], x1 = p[0][0], y0 = p[0][1], y1 = p[0][1];
  for (const auto& q : p) x0 = std::min(x0, q[0]), x1 = std::max(x1, q[0]), y0 = std::min(y0, q[1]), y1 = std::max(y1, q[1]);
  return std::hypot(x1 - x0, y1 - y0);
}

}  // namespace internal

/// The detour above of `frames` (at least 2, the first at t = 0 and the last
/// at t = 1, each a closed ring of at least one point; the point counts may
/// differ). If S and T are one and the same point the denominator is 0: the
/// ratio is then infinite, or 0 for a frame at that point too.
inline double morph_detour(const std::vector<std::vector<std::array<double, 2>>>& frames) {
  if (frames.size() < 2) throw Invalid_argument_error("morph_detour: needs a first and a last frame");
  const auto& first = frames.front();
  const auto& last = frames.back();
  const internal::Ring_distance_2 to_first(first, "morph_detour: the first frame");
  const internal::Ring_distance_2 to_last(last, "morph_detour: the last frame");
  if (frames.size() == 2) return 1;
  // The floor keeps a morph between nearly equal outlines from dividing by
  // almost nothing.
  const double apart = std::max(internal::boundary_hausdorff_distance(to_first, first, to_last, last),
                                1e-3 * std::max(to_first.diagonal(), to_last.diagonal()));
  double detour = -std::numeric_limits<double>::infinity();
  for (std::size_t f = 1; f + 1 < frames.size(); ++f) {
    const internal::Ring_distance_2 to_frame(frames[f], "morph_detour: frame " + std::to_string(f));
    const double way = internal::boundary_hausdorff_distance(to_frame, frames[f], to_first, first) +
                       internal::boundary_hausdorff_distance(to_frame, frames[f], to_last, last);
    const double ratio = apart > 0 ? way / apart : (way > 0 ? std::numeric_limits<double>::infinity() : 0.0);
    detour = std::max(detour, ratio);
  }
  return detour;
}

/// The detour of a morph of outlines with holes or several parts: each
/// frame is every ring of every part (holes included), its boundary their
/// union; the ring counts may differ from frame to frame.
inline double multipolygon_detour(const std::vector<std::vector<std::vector<std::array<double, 2>>>>& frames) {
  using Rings = std::vector<std::vector<std::array<double, 2>>>;
  if (frames.size() < 2) throw Invalid_argument_error("multipolygon_detour: needs a first and a last frame");
  const Rings &first = frames.front(), &last = frames.back();
  const internal::Ring_distance_2 to_first(first, "multipolygon_detour: the first frame");
  const internal::Ring_distance_2 to_last(last, "multipolygon_detour: the last frame");
  if (frames.size() == 2) return 1;
  const auto directed = [](const internal::Ring_distance_2& to, const Rings& from, double size) {
    double d = 0;
    for (const auto& ring : from) d = std::max(d, to.directed_from(ring, size, "multipolygon_detour"));
    return d;
  };
  const auto distance = [&](const internal::Ring_distance_2& pa, const Rings& a, const internal::Ring_distance_2& pb,
                            const Rings& b) {
    const double size = std::max(pa.diagonal(), pb.diagonal());
    return std::max(directed(pb, a, size), directed(pa, b, size));
  };
  const double apart = std::max(distance(to_first, first, to_last, last),
                                1e-3 * std::max(to_first.diagonal(), to_last.diagonal()));
  double detour = -std::numeric_limits<double>::infinity();
  for (std::size_t f = 1; f + 1 < frames.size(); ++f) {
    const internal::Ring_distance_2 to_frame(frames[f], "multipolygon_detour: frame " + std::to_string(f));
    const double way = distance(to_frame, frames[f], to_first, first) + distance(to_frame, frames[f], to_last, last);
    detour = std::max(detour, apart > 0 ? way / apart : (way > 0 ? std::numeric_limits<double>::infinity() : 0.0));
  }
  return detour;
}

/// The measures above for `frames` at `ts` (same sizes; ts increasing from 0
/// to 1; every frame with the same number >= 3 of points).
inline Morph_quality morph_quality(const std::vector<std::vector<std::array<double, 2>>>& frames,
                                   const std::vector<double>& ts) {
  if (frames.size() != ts.size() || frames.size() < 2 || ts.front() != 0.0 || ts.back() != 1.0)
    throw Invalid_argument_error("morph_quality: needs frames at t = 0, ..., 1, one per t");
  const std::size_t n = frames.front().size();
  for (const auto& f : frames)
    if (f.size() != n || n < 3)
      throw Invalid_argument_error("morph_quality: every frame needs the same number (>= 3) of points");
  constexpr double degrees = 180.0 / 3.14159265358979323846;
  const auto& first = frames.front();
  const auto& last = frames.back();
  const double a0 = internal::signed_area(first), a1 = internal::signed_area(last);
  const internal::Intrinsic_outline i0(first), i1(last);
  const double size = std::max(internal::bounding_diagonal(first), internal::bounding_diagonal(last));

  Morph_quality q;
  for (std::size_t f = 1; f + 1 < frames.size(); ++f) {
    const double t = ts[f];
    const auto& frame = frames[f];
    const double area = internal::signed_area(frame), blend = (1 - t) * a0 + t * a1;
    q.area_deviation = std::max(q.area_deviation, std::abs(area - blend) / std::max(std::abs(a0), std::abs(a1)));
    q.least_area_ratio = std::min(q.least_area_ratio, area / blend);
    const internal::Intrinsic_outline here(frame);
    double deviation = 0, total = 0, angles = 0;
    for (std::size_t k = 0; k < n; ++k) {
      const double length = (1 - t) * i0.length[k] + t * i1.length[k];
      deviation += std::abs(here.length[k] - length);
      total += length;
      angles += std::abs(internal::wrap_angle(here.turning[k] - ((1 - t) * i0.turning[k] + t * i1.turning[k])));
    }
    q.edge_length_distortion = std::max(q.edge_length_distortion, total > 0 ? deviation / total : 0.0);
    q.angle_distortion_degrees = std::max(q.angle_distortion_degrees, angles / static_cast<double>(n) * degrees);
    {
      std::vector<std::array<double, 2>> straight(n);
      for (std::size_t k = 0; k < n; ++k)
        straight[k] = {(1 - t) * first[k][0] + t * last[k][0], (1 - t) * first[k][1] + t * last[k][1]};
      const internal::Rigid_fit fit = internal::best_rigid_fit(straight, frame);
      // A blend collapsed to a point (up to rounding) has no orientation to
      // turn from.
      if (fit.spread > 1e-9 * size) q.turn_degrees = std::max(q.turn_degrees, std::abs(fit.angle) * degrees);
    }
    for (std::size_t k = 0; k < n; ++k) {
      const auto &a = frames[f - 1][k], &b = frame[k], &c = frames[f + 1][k];
      // Uneven steps in t: the second difference of the path sampled at ts,
      // scaled to what it would be at even steps.
      const double h0 = t - ts[f - 1], h1 = ts[f + 1] - t, h = (h0 + h1) / 2;
      const double wx = ((c[0] - b[0]) / h1 - (b[0] - a[0]) / h0) * h, wy = ((c[1] - b[1]) / h1 - (b[1] - a[1]) / h0) * h;
      q.path_roughness = std::max(q.path_roughness, size > 0 ? std::hypot(wx, wy) / size : 0.0);
    }
  }
  if (!std::isfinite(q.least_area_ratio)) q.least_area_ratio = std::numeric_limits<double>::quiet_NaN();
  q.detour = morph_detour(frames);
  return q;
}

}  // namespace fuzzymorph

#endif  // FUZZYMORPH_QUALITY_MORPH_QUALITY_H
