// curve_morph_options: the options of `Curve_morpher_2` and of the steps it
// runs (flattening, key points), apart from the algorithms, so that code
// which only sets options (the command line's option parsing) need not
// compile the whole morph. Curve_morpher_2.h, flatten_curve.h and
// choose_key_points.h include it.
#ifndef FUZZYMORPH_CURVE_CURVE_MORPH_OPTIONS_H
#define FUZZYMORPH_CURVE_CURVE_MORPH_OPTIONS_H

#include <fuzzymorph/curve/Curved_outline_2.h>
#include <fuzzymorph/interpolation/morph_options.h>

#include <cstddef>
#include <optional>

namespace fuzzymorph {

struct Flattening_options {
  /// Absolute distance tolerance; 0 means `relative_tolerance` times the
  /// outline's size.
  double tolerance = 0;
  double relative_tolerance = 1e-3;
  /// More points than this is an error (a tolerance far too small for the
  /// outline) rather than an allocation that never ends.
  std::size_t max_points = 2'000'000;
};

struct Key_point_options {
  /// A joint whose tangent turns by more than this (degrees) is a corner.
  double corner_angle = 25;
  /// A stretch between key points turning more than this (degrees) is split.
  double max_turning = 90;
  std::size_t minimum = 3;
};

enum class Point_pairing {
  ordered,  ///< nearest local coordinates, in boundary order (every point paired)
  nearest   ///< each source point with its nearest target point, as in the paper
};

struct Curve_morph_options {
  /// Correspondence, smoothness, blend and pivot, used on the key polygons;
  /// the method blends the point pairs. The paper's settings: the polygon
  /// defaults (physical correspondence, fitted T, fallback) were chosen on
  /// polygons, and on the few key points of a curve the paper's rules did as
  /// well or better (doc/quality.md); the fallback does not apply to curves.
  Morph_options morph = Morph_options::paper();
  Flattening_options flattening{};
  Key_point_options key_points{};
  Point_pairing pairing = Point_pairing::ordered;
};

/// A key point the caller gives: the joint at the start of segment `joint`,
/// or the boundary point nearest to `point`.
struct Key_point {
  std::optional<std::size_t> joint;
  Plane_point point{0, 0};

  static Key_point at_joint(std::size_t segment) { return {segment, {0, 0}}; }
  static Key_point near(const Plane_point& p) { return {std::nullopt, p}; }
};

struct Key_point_pair {
  Key_point source;
  Key_point target;
};

}  // namespace fuzzymorph

#endif  // FUZZYMORPH_CURVE_CURVE_MORPH_OPTIONS_H
