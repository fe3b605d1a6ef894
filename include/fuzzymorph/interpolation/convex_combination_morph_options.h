// convex_combination_morph_options: the options of `Convex_combination_morph`,
// apart from the construction, so that `Morph_options` (which holds them)
// stays cheap to include.
#ifndef FUZZYMORPH_INTERPOLATION_CONVEX_COMBINATION_MORPH_OPTIONS_H
#define FUZZYMORPH_INTERPOLATION_CONVEX_COMBINATION_MORPH_OPTIONS_H

#include <cstddef>

namespace fuzzymorph {

struct Convex_combination_morph_options {
  /// The box around both rings is their bounding rectangle grown by this
  /// fraction of its diagonal on every side; positive and finite.
  double margin = 0.1;
  /// Points of the collar, a regular polygon between ring and box that takes
  /// up a turn of the ring against the box (see step 2 at the top of
  /// convex_combination_morph.h); used only where it adds fewer points than
  /// none. 0: never; else at least 3.
  std::size_t collar_points = 8;
  /// Triangulate each cut annulus by `compatible_triangulation` where that
  /// adds fewer points than the overlay (see the top of
  /// convex_combination_morph.h); false: always the overlay.
  bool use_compatible_triangulation = true;
  /// Where the morph triangulates the rings' interior itself (the
  /// constructors without an interior triangulation) and the rings have at
  /// least `concurrent_from_points` points: the annulus (ring to box) is built
  /// on a second thread meanwhile. The two do not depend on each other and
  /// take about as long; the morph is the same either way. false: one thread.
  bool concurrent = true;
  std::size_t concurrent_from_points = 2000;
};

}  // namespace fuzzymorph

#endif  // FUZZYMORPH_INTERPOLATION_CONVEX_COMBINATION_MORPH_OPTIONS_H
