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
  /// With `improve`: interior edges of triangles whose smallest angle (the
  /// worse of the two embeddings) is below this many degrees are split at
  /// their midpoints in both, then smoothed and flipped, in rounds; 0: none.
  /// Finer triangles keep a morph's frames closer to the outlines' motion
  /// where long thin ones would turn over.
  double refine_below_degrees = 0;
  /// At most this fraction of the ring's points (plus 16) are added so.
  double refine_budget_fraction = 0.25;
};

}  // namespace fuzzymorph

#endif  // FUZZYMORPH_TRIANGULATION_COMPATIBLE_TRIANGULATION_OPTIONS_H
