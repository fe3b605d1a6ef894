// affine_transformation: the unique affine map taking three points onto
// three others, as a CGAL::Aff_transformation_2.
//
// Computed in the kernel's number type (exactly, for Epeck), from
// A [s2 - s1, s3 - s1] = [d2 - d1, d3 - d1] and t = d1 - A s1.
//
// Kernel requirements: `Point_2`, `Vector_2`, `FT` with field operations,
// `Aff_transformation_2`, `Orientation_2`.
#ifndef FUZZYMORPH_INTERPOLATION_AFFINE_TRANSFORMATION_H
#define FUZZYMORPH_INTERPOLATION_AFFINE_TRANSFORMATION_H

#include <fuzzymorph/exceptions.h>
#include <fuzzymorph/polygon/internal/predicate_kernel.h>

#include <CGAL/Aff_transformation_2.h>

#include <array>

namespace fuzzymorph {

/// The affine map with T(source[k]) = target[k], k = 0, 1, 2. Throws
/// `Invalid_argument_error` when the source points are collinear (no such
/// unique map).
template <class K>
CGAL::Aff_transformation_2<K> affine_transformation(const std::array<typename K::Point_2, 3>& source,
                                                    const std::array<typename K::Point_2, 3>& target) {
  if (CGAL::collinear(internal::to_predicate_kernel<K>(source[0]),
                      internal::to_predicate_kernel<K>(source[1]),
                      internal::to_predicate_kernel<K>(source[2])))
    throw Invalid_argument_error("the three source points of an affine transformation are collinear");
  using FT = typename K::FT;
  const auto u1 = source[1] - source[0], u2 = source[2] - source[0];
  const auto v1 = target[1] - target[0], v2 = target[2] - target[0];
  const FT det = u1.x() * u2.y() - u1.y() * u2.x();
  // U^-1 = [[u2.y, -u2.x], [-u1.y, u1.x]] / det; A = V U^-1.
  const FT a00 = (v1.x() * u2.y() - v2.x() * u1.y()) / det;
  const FT a01 = (v2.x() * u1.x() - v1.x() * u2.x()) / det;
  const FT a10 = (v1.y() * u2.y() - v2.y() * u1.y()) / det;
  const FT a11 = (v2.y() * u1.x() - v1.y() * u2.x()) / det;
  const FT t0 = target[0].x() - (a00 * source[0].x() + a01 * source[0].y());
  const FT t1 = target[0].y() - (a10 * source[0].x() + a11 * source[0].y());
  return CGAL::Aff_transformation_2<K>(a00, a01, t0, a10, a11, t1);
}

}  // namespace fuzzymorph

#endif  // FUZZYMORPH_INTERPOLATION_AFFINE_TRANSFORMATION_H
