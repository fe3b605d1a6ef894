// Which kernel decides the predicates for inputs of kernel K.
//
// Decisions about the input (distinct vertices, collinearity, orientation,
// simplicity) must be exact. A kernel whose number type is a floating-point
// type (CGAL::Simple_cartesian<double>) is not, so its points are converted to
// Epick, whose filtered predicates are exact on the very same double values.
// Every other kernel (Epick, Epeck, Simple_cartesian<Exact_rational>) is used
// as it is.
#ifndef FUZZYMORPH_POLYGON_INTERNAL_PREDICATE_KERNEL_H
#define FUZZYMORPH_POLYGON_INTERNAL_PREDICATE_KERNEL_H

#include <CGAL/Cartesian_converter.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <type_traits>

namespace fuzzymorph {
namespace internal {

template <class K>
using Predicate_kernel =
    std::conditional_t<std::is_floating_point_v<typename K::FT>,
                       CGAL::Exact_predicates_inexact_constructions_kernel, K>;

/// Converts a point of K to its predicate kernel (identity where they agree).
template <class K>
typename Predicate_kernel<K>::Point_2 to_predicate_kernel(const typename K::Point_2& p) {
  if constexpr (std::is_same_v<Predicate_kernel<K>, K>) {
    return p;
  } else {
    return CGAL::Cartesian_converter<K, Predicate_kernel<K>>()(p);
  }
}

}  // namespace internal
}  // namespace fuzzymorph

#endif  // FUZZYMORPH_POLYGON_INTERNAL_PREDICATE_KERNEL_H
