// polar_decomposition: A = B C with B a rotation and C a stretch, by the
// paper's closed form (Zhang 1996, after Shoemake and Duff 1992):
//
//   B = A + sign(det A) [[a22, -a21], [-a12, a11]], columns scaled to unit length,
//   C = B^-1 A.
//
// Matrices here map column vectors, as CGAL::Aff_transformation_2 does:
// (x', y') = [[m00, m01], [m10, m11]] (x, y) + (m02, m12). The paper
// multiplies row vectors, (u', v') = (u, v) A + (a31, a32); its A is our
// matrix transposed, and the closed form above is the same in both (the
// cofactor matrix commutes with transposition).
#ifndef FUZZYMORPH_INTERPOLATION_POLAR_DECOMPOSITION_H
#define FUZZYMORPH_INTERPOLATION_POLAR_DECOMPOSITION_H

#include <fuzzymorph/exceptions.h>

#include <CGAL/Aff_transformation_2.h>
#include <CGAL/number_utils.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <string>

namespace fuzzymorph {

/// A 2x2 matrix, row-major, acting on column vectors.
using Matrix_2 = std::array<std::array<double, 2>, 2>;

struct Polar_decomposition {
  /// The rotation B = R(theta), theta in degrees in (-180, 180].
  double theta = 0;
  /// The stretch C = B^-1 A (symmetric, positive definite when det A > 0).
  Matrix_2 stretch{{{1, 0}, {0, 1}}};
};

inline Matrix_2 rotation_matrix(double degrees) {
  const double radians = degrees * (M_PI / 180.0);
  const double c = std::cos(radians), s = std::sin(radians);
  return {{{c, -s}, {s, c}}};
}

inline Matrix_2 multiply(const Matrix_2& a, const Matrix_2& b) {
  Matrix_2 r{};
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 2; ++j) r[i][j] = a[i][0] * b[0][j] + a[i][1] * b[1][j];
  return r;
}

/// Polar decomposition of the 2x2 matrix `a`. Throws
/// `Invalid_argument_error` unless det(a) > 0: a reflection (or a collapse)
/// has no rotation to interpolate.
inline Polar_decomposition polar_decomposition(const Matrix_2& a) {
  // The sign of det(a) is decided on a scaled by its largest entry: a map
  // that scales by 1e156 has a determinant of 1e312, beyond double, and one
  // that scales by 1e-156 one that underflows to 0, yet both are rotations
  // and stretches like any other.
  const double largest = std::max(std::max(std::abs(a[0][0]), std::abs(a[0][1])),
                                  std::max(std::abs(a[1][0]), std::abs(a[1][1])));
  if (!std::isfinite(largest))
    throw Invalid_argument_error("the affine transformation has an entry that is not a finite number");
  const double det = largest > 0 ? (a[0][0] / largest) * (a[1][1] / largest) - (a[0][1] / largest) * (a[1][0] / largest)
                                 : 0.0;
  if (!(det > 0))
    throw Invalid_argument_error(std::string("the affine transformation ") +
                                 (det < 0 ? "reverses orientation (a reflection)" : "is degenerate (it collapses the plane)") +
                                 "; it has no rotation to interpolate");
  // B = A + [[a11, -a10], [-a01, a00]] (det > 0); both columns of this sum
  // have the same length, so it is that length times a rotation.
  const double b00 = a[0][0] + a[1][1];
  const double b10 = a[1][0] - a[0][1];
  Polar_decomposition result;
  result.theta = std::atan2(b10, b00) * (180.0 / M_PI);
  if (result.theta <= -180.0) result.theta = 180.0;
  result.stretch = multiply(rotation_matrix(-result.theta), a);
  // C is symmetric in exact arithmetic; make it so in floating point.
  const double off_diagonal = 0.5 * (result.stretch[0][1] + result.stretch[1][0]);
  result.stretch[0][1] = result.stretch[1][0] = off_diagonal;
  return result;
}

/// The linear part of a CGAL affine transformation, in double.
template <class K>
Matrix_2 linear_part(const CGAL::Aff_transformation_2<K>& t) {
  return {{{CGAL::to_double(t.cartesian(0, 0)), CGAL::to_double(t.cartesian(0, 1))},
           {CGAL::to_double(t.cartesian(1, 0)), CGAL::to_double(t.cartesian(1, 1))}}};
}

template <class K>
Polar_decomposition polar_decomposition(const CGAL::Aff_transformation_2<K>& t) {
  return polar_decomposition(linear_part(t));
}

}  // namespace fuzzymorph

#endif  // FUZZYMORPH_INTERPOLATION_POLAR_DECOMPOSITION_H
