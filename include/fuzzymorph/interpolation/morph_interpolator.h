// morph_interpolator: flubber's interpolate(a, b) for fuzzymorph, a callable
// from t to the frame, for animation code that wants a function of time.
//
//   const auto frame = fuzzymorph::morph_interpolator(a, b);
//   for (double t : eased_times) draw(frame(t));   // one vertex per pair, every frame
//
// Each call gives the frame's paired vertices (`Polygon_morpher_2::
// vertices_at`): the same count at every t, the ends included (their
// repeated or spread vertices kept), so tweening, WebGL buffers and SMIL
// path animation can take them as they are. With `Extrapolation::continued`
// a t outside [0, 1] continues the morph (overshooting easings); otherwise
// it is an `Invalid_argument_error`. The callable shares one morph: copying
// it is cheap, and calls from several threads are safe (the morph is const).
#ifndef FUZZYMORPH_INTERPOLATION_MORPH_INTERPOLATOR_H
#define FUZZYMORPH_INTERPOLATION_MORPH_INTERPOLATOR_H

#include <fuzzymorph/interpolation/Polygon_morpher_2.h>

#include <CGAL/Polygon_2.h>

#include <array>
#include <functional>
#include <memory>
#include <vector>

namespace fuzzymorph {

/// t -> the frame's vertices, one per corresponding pair.
using Morph_interpolator = std::function<std::vector<std::array<double, 2>>(double)>;

/// The morph of `source` into `target` (as `Polygon_morpher_2` makes it
/// with `options`) as a function of t.
template <class K>
Morph_interpolator morph_interpolator(const CGAL::Polygon_2<K>& source, const CGAL::Polygon_2<K>& target,
                                      const Morph_options& options = {},
                                      Extrapolation extrapolation = Extrapolation::none) {
  const auto morph = std::make_shared<const Polygon_morpher_2<K>>(source, target, options);
  return [morph, extrapolation](double t) { return morph->vertices_at(t, extrapolation); };
}

}  // namespace fuzzymorph

#endif  // FUZZYMORPH_INTERPOLATION_MORPH_INTERPOLATOR_H
