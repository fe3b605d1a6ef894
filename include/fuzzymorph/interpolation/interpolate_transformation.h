// interpolate_transformation: the in-between affine map T_t, from the
// identity at t = 0 to T at t = 1.
//
// With T(X) = A X + a, A = R(theta) C its polar decomposition and p the
// pivot, T_t(X) = M_t (X - p) + (1 - t) p + t T(p), where M_t is
//
//   shoemake_duff (default): R(t theta) ((1 - t) I + t C)
//   paper:                   (1 - t) I + R(t theta) (t C)
//
// The first is Shoemake and Duff's scheme, which the paper cites: a rigid
// motion stays rigid. The second is the paper's formula as printed; under a
// rotation by 180 degrees it shrinks the shape to 0.71 of its size at t = 0.5
// (see doc/interpolation.md). The pivot travels on a straight line while the
// shape turns and stretches about it. With the source's area centroid as
// pivot (default) the in-betweens do not depend on where the outlines sit in
// the plane; with the origin (the paper's choice) they swing around it.
#ifndef FUZZYMORPH_INTERPOLATION_INTERPOLATE_TRANSFORMATION_H
#define FUZZYMORPH_INTERPOLATION_INTERPOLATE_TRANSFORMATION_H

#include <fuzzymorph/exceptions.h>
#include <fuzzymorph/internal/format_number.h>
#include <fuzzymorph/interpolation/morph_options.h>
#include <fuzzymorph/interpolation/polar_decomposition.h>

#include <CGAL/Aff_transformation_2.h>

#include <array>
#include <cmath>
#include <string>

namespace fuzzymorph {

/// An affine map in double: X -> linear X + translation.
struct Affine_map_2 {
  Matrix_2 linear{{{1, 0}, {0, 1}}};
  std::array<double, 2> translation{0, 0};

  std::array<double, 2> operator()(double x, double y) const {
    return {linear[0][0] * x + linear[0][1] * y + translation[0],
            linear[1][0] * x + linear[1][1] * y + translation[1]};
  }

  template <class K>
  static Affine_map_2 from(const CGAL::Aff_transformation_2<K>& t) {
    Affine_map_2 map;
    map.linear = linear_part(t);
    map.translation = {CGAL::to_double(t.cartesian(0, 2)), CGAL::to_double(t.cartesian(1, 2))};
    return map;
  }

  template <class K>
  CGAL::Aff_transformation_2<K> to_cgal() const {
    return CGAL::Aff_transformation_2<K>(linear[0][0], linear[0][1], translation[0], linear[1][0],
                                         linear[1][1], translation[1]);
  }

  /// The inverse map; the linear part must be invertible.
  Affine_map_2 inverse() const {
    const double det = linear[0][0] * linear[1][1] - linear[0][1] * linear[1][0];
    Affine_map_2 r;
    r.linear = {{{linear[1][1] / det, -linear[0][1] / det}, {-linear[1][0] / det, linear[0][0] / det}}};
    r.translation = {-(r.linear[0][0] * translation[0] + r.linear[0][1] * translation[1]),
                     -(r.linear[1][0] * translation[0] + r.linear[1][1] * translation[1])};
    return r;
  }
};

/// M_t of the blend (see the file comment). t is not range-checked here.
inline Matrix_2 blend_matrix(const Polar_decomposition& d, double t, Matrix_blend blend) {
  const Matrix_2 rotation = rotation_matrix(t * d.theta);
  const Matrix_2& c = d.stretch;
  if (blend == Matrix_blend::shoemake_duff) {
    const Matrix_2 stretch{{{(1 - t) + t * c[0][0], t * c[0][1]}, {t * c[1][0], (1 - t) + t * c[1][1]}}};
    return multiply(rotation, stretch);
  }
  const Matrix_2 scaled{{{t * c[0][0], t * c[0][1]}, {t * c[1][0], t * c[1][1]}}};
  Matrix_2 m = multiply(rotation, scaled);
  m[0][0] += 1 - t;
  m[1][1] += 1 - t;
  return m;
}

/// T_t for T = `transformation` about `pivot`, t in [0, 1]. Throws
/// `Invalid_argument_error` for t outside [0, 1] (or NaN) and for a
/// transformation that reverses orientation.
inline Affine_map_2 interpolate_transformation(const Affine_map_2& transformation, double t,
                                               const std::array<double, 2>& pivot,
                                               Matrix_blend blend = Matrix_blend::shoemake_duff) {
  if (!(t >= 0.0 && t <= 1.0))
    throw Invalid_argument_error("t must lie in [0, 1], got " + internal::format_number(t));
  const Polar_decomposition d = polar_decomposition(transformation.linear);
  Affine_map_2 result;
  result.linear = blend_matrix(d, t, blend);
  const std::array<double, 2> image = transformation(pivot[0], pivot[1]);
  // T_t(X) = M_t X + ((1 - t) p + t T(p) - M_t p).
  const double px = pivot[0], py = pivot[1];
  result.translation = {(1 - t) * px + t * image[0] - (result.linear[0][0] * px + result.linear[0][1] * py),
                        (1 - t) * py + t * image[1] - (result.linear[1][0] * px + result.linear[1][1] * py)};
  return result;
}

/// The same for a CGAL transformation, returning one.
template <class K>
CGAL::Aff_transformation_2<K> interpolate_transformation(const CGAL::Aff_transformation_2<K>& transformation,
                                                         double t, const typename K::Point_2& pivot,
                                                         Matrix_blend blend = Matrix_blend::shoemake_duff) {
  return interpolate_transformation(Affine_map_2::from(transformation), t,
                                    {CGAL::to_double(pivot.x()), CGAL::to_double(pivot.y())}, blend)
      .template to_cgal<K>();
}

}  // namespace fuzzymorph

#endif  // FUZZYMORPH_INTERPOLATION_INTERPOLATE_TRANSFORMATION_H
