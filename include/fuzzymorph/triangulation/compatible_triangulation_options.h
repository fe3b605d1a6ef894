// compatible_triangulation_options: the options of `compatible_triangulation`,
// apart from its algorithm, so that `Morph_options` (which holds them) stays
// cheap to include.
#ifndef FUZZYMORPH_TRIANGULATION_COMPATIBLE_TRIANGULATION_OPTIONS_H
#define FUZZYMORPH_TRIANGULATION_COMPATIBLE_TRIANGULATION_OPTIONS_H

#include <cstddef>

namespace fuzzymorph {

struct Compatible_triangulation_options {
  /// Refuse (Invalid_argument_error) rather than add more Steiner points.
  std::size_t max_steiner_points = 2'000'000;
  /// Edge flips and Steiner point smoothing after the construction.
  bool improve = true;
};

}  // namespace fuzzymorph

#endif  // FUZZYMORPH_TRIANGULATION_COMPATIBLE_TRIANGULATION_OPTIONS_H
