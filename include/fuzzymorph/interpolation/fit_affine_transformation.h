// fit_affine_transformation: the affine map that best takes every source
// point onto its corresponding target point (weighted least squares), an
// alternative to the paper's map through three control pairs.
//
// The paper's T is exact on its three control pairs and extrapolated
// everywhere else: when the pairs are close together (the smoothest angles
// are often neighbours), a small difference between the outlines there
// becomes a large rotation or shear of the whole frame, and the in-betweens
// fold (the quality benchmark, doc/quality.md). A fit over all pairs uses
// the whole outline:
//
//   minimize sum_k w_k |A x_k + b - y_k|^2,
//
// with w_k the arc length around pair k on both outlines (half the two
// adjacent edges, each outline's lengths divided by its perimeter), so
// densely sampled stretches do not outweigh sparse ones. `affine` solves for
// the full 2 x 2 A; `similarity` restricts A to a rotation times a scale
// (orthogonal Procrustes). An affine fit that reverses orientation or is
// nearly singular (smallest singular value below 1e-6 of the largest) falls
// back to the similarity; `std::nullopt` when neither exists (all points
// coincide on one side).
#ifndef FUZZYMORPH_INTERPOLATION_FIT_AFFINE_TRANSFORMATION_H
#define FUZZYMORPH_INTERPOLATION_FIT_AFFINE_TRANSFORMATION_H

#include <fuzzymorph/exceptions.h>
#include <fuzzymorph/interpolation/interpolate_transformation.h>

#include <array>
#include <cmath>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace fuzzymorph {

enum class Affine_fit {
  affine,     ///< any orientation-preserving affine map (falls back to similarity)
  similarity  ///< a rotation, a uniform scale and a translation
};

/// The fitted map with T(source[k]) ~ target[k]; both sequences closed
/// outlines in corresponding order, of the same length >= 3.
inline std::optional<Affine_map_2> fit_affine_transformation(const std::vector<std::array<double, 2>>& source,
                                                             const std::vector<std::array<double, 2>>& target,
                                                             Affine_fit fit = Affine_fit::affine) {
  const std::size_t n = source.size();
  if (n != target.size() || n < 3)
    throw Invalid_argument_error("fit_affine_transformation: needs two sequences of the same length >= 3, got " +
                                 std::to_string(source.size()) + " and " + std::to_string(target.size()));
  const auto arc_weights = [n](const std::vector<std::array<double, 2>>& p) {
    std::vector<double> edge(n), w(n);
    double perimeter = 0;
    for (std::size_t k = 0; k < n; ++k) {
      edge[k] = std::hypot(p[(k + 1) % n][0] - p[k][0], p[(k + 1) % n][1] - p[k][1]);
      perimeter += edge[k];
    }
    for (std::size_t k = 0; k < n; ++k) w[k] = perimeter > 0 ? (edge[(k + n - 1) % n] + edge[k]) / (2 * perimeter) : 0;
    return w;
  };
  const std::vector<double> ws = arc_weights(source), wt = arc_weights(target);
  std::vector<double> w(n);
  double total = 0;
  std::array<double, 2> xm{0, 0}, ym{0, 0};
  for (std::size_t k = 0; k < n; ++k) {
    w[k] = (ws[k] + wt[k]) / 2;
    total += w[k];
  }
  if (!(total > 0)) return std::nullopt;
  // Means about the first points, for precision far from the origin.
  const std::array<double, 2> xo = source[0], yo = target[0];
  for (std::size_t k = 0; k < n; ++k)
    for (int c = 0; c < 2; ++c) {
      xm[c] += w[k] * (source[k][c] - xo[c]) / total;
      ym[c] += w[k] * (target[k][c] - yo[c]) / total;
    }
  double sxx = 0, sxy = 0, syy = 0;     // source second moments
  double c00 = 0, c01 = 0, c10 = 0, c11 = 0;  // cross moments: target (row) by source (column)
  for (std::size_t k = 0; k < n; ++k) {
    const double x0 = source[k][0] - xo[0] - xm[0], x1 = source[k][1] - xo[1] - xm[1];
    const double y0 = target[k][0] - yo[0] - ym[0], y1 = target[k][1] - yo[1] - ym[1];
    sxx += w[k] * x0 * x0, sxy += w[k] * x0 * x1, syy += w[k] * x1 * x1;
    c00 += w[k] * y0 * x0, c01 += w[k] * y0 * x1, c10 += w[k] * y1 * x0, c11 += w[k] * y1 * x1;
  }
  Affine_map_2 map;
  bool have_linear = false;
  if (fit == Affine_fit::affine) {
    const double det = sxx * syy - sxy * sxy;
    if (det > 0 && std::isfinite(det)) {
      // A = C S^-1.
      const double i00 = syy / det, i01 = -sxy / det, i11 = sxx / det;
      const Matrix_2 a{{{c00 * i00 + c01 * i01, c00 * i01 + c01 * i11}, {c10 * i00 + c11 * i01, c10 * i01 + c11 * i11}}};
      const double d = a[0][0] * a[1][1] - a[0][1] * a[1][0];
      // Singular values: s1 s2 = |d|, s1^2 + s2^2 = the squared Frobenius norm.
      const double f = a[0][0] * a[0][0] + a[0][1] * a[0][1] + a[1][0] * a[1][0] + a[1][1] * a[1][1];
      const double root = std::sqrt(std::max(0.0, f * f - 4 * d * d));
      const double s_max = std::sqrt((f + root) / 2), s_min = std::sqrt(std::max(0.0, (f - root) / 2));
      if (d > 0 && std::isfinite(d) && s_min > 1e-6 * s_max) {
        map.linear = a;
        have_linear = true;
      }
    }
  }
  if (!have_linear) {
    const double dot = c00 + c11, cross = c10 - c01, norm = sxx + syy;
    if (!(norm > 0) || !(std::hypot(dot, cross) > 0)) return std::nullopt;
    map.linear = {{{dot / norm, -cross / norm}, {cross / norm, dot / norm}}};
  }
  // b = y_mean - A x_mean, in absolute coordinates.
  const double mx0 = xo[0] + xm[0], mx1 = xo[1] + xm[1];
  map.translation = {yo[0] + ym[0] - (map.linear[0][0] * mx0 + map.linear[0][1] * mx1),
                     yo[1] + ym[1] - (map.linear[1][0] * mx0 + map.linear[1][1] * mx1)};
  return map;
}

}  // namespace fuzzymorph

#endif  // FUZZYMORPH_INTERPOLATION_FIT_AFFINE_TRANSFORMATION_H
