// morph_options: the options of a morph (`Morph_options`, what it holds, and
// the morpher's other choices), apart from the algorithms, so that code which
// only sets options (the command line's option parsing) need not compile the
// whole morph. Polygon_morpher_2.h and the headers of each step include it.
#ifndef FUZZYMORPH_INTERPOLATION_MORPH_OPTIONS_H
#define FUZZYMORPH_INTERPOLATION_MORPH_OPTIONS_H

#include <fuzzymorph/correspondence/correspondence_options.h>
#include <fuzzymorph/interpolation/convex_combination_morph_options.h>
#include <fuzzymorph/triangulation/compatible_triangulation_options.h>

#include <vector>

namespace fuzzymorph {

enum class Matrix_blend {
  shoemake_duff,  ///< R(t theta) ((1 - t) I + t C): rigid motions stay rigid
  paper           ///< (1 - t) I + R(t theta) (t C), as printed in the paper
};

enum class Interpolation_pivot {
  source_centroid,  ///< about the area centroid of the source (position independent)
  origin            ///< about the coordinate origin, as in the paper
};

enum class Area_units {
  normalized,  ///< mean outline area = 10^4 units (scale invariant, default)
  input        ///< the input's own units, as in the paper
};

/// Weights of smooth_a: a, b, c (a + b + c = 1), d > 0, and w1, w2 of S.
struct Smoothness_weights {
  double a = 0.4;
  double b = 0.4;
  double c = 0.2;
  double d = 2.0;
  double w1 = 0.5;
  double w2 = 0.5;
  Area_units area_units = Area_units::normalized;
};

/// What the intrinsic blend corrects to close the outline.
enum class Intrinsic_closure {
  lengths,            ///< the edge lengths, with the weights of Sederberg et al. (as published)
  lengths_and_angles  ///< edge lengths and turning angles, each as much as it changes
};

enum class Collapse_rule {
  converge,  ///< vertices mapped to one vertex meet on it (the paper)
  spread     ///< they end spread along the edges next to it
};

/// How the in-between positions are made from the corresponding pairs.
enum class Interpolation_method {
  fuzzy,     ///< the paper: the control frame carried by T_t, local coordinates blended (default)
  linear,    ///< every vertex on a straight line (baseline)
  intrinsic,  ///< edge lengths and turning angles blended, closed by length corrections (Sederberg et al. 1993)
  /// the fuzzy frame carried by T_t, and inside it the source and the target
  /// mapped back by T^-1 blended intrinsically instead of linearly
  fuzzy_intrinsic,
  /// as rigid as possible: the outlines triangulated compatibly
  /// (`compatible_triangulation`), every triangle's affine map decomposed and
  /// blended as the paper blends T, the vertices placed in least squares
  /// (`Rigid_interpolation`; Alexa et al. 2000). Needs `Collapse_rule::spread`.
  rigid,
  /// the compatible triangulation and a box around both outlines morphed by
  /// convex combinations (`Convex_combination_morph`; Floater and Gotsman
  /// 1999): every frame is an embedding, so the outline cannot cross itself
  /// (up to rounding, which the exact check sees). Needs `Collapse_rule::spread`.
  convex_combination
};

/// Where the correspondence pairs vertices by where they are as well as by
/// shape (`Physical_work_weights::displacement`). The displacement work
/// compares the outlines each moved to its area centroid and scaled to unit
/// area, so where either lies and how large it is change nothing.
enum class Position_rule {
  /// unless one outline is turned against the other (`outlines_turned`): two
  /// scales of one coastline, a glyph in two fonts, two icons, two states
  /// drawn upright side by side pair by position; a copy turned by 30 or 90
  /// degrees pairs by shape alone (default)
  automatic,
  /// always (outlines drawn in one frame of reference, turned or not)
  always,
  never  ///< by shape alone: invariant to moving, turning and scaling either
};

/// Which correspondence the morph uses.
enum class Correspondence_method {
  fuzzy,     ///< the paper's: maximal sim_p
  physical,  ///< least stretching and bending work (Sederberg and Greenwood 1992)
  /// physical where its search stays within `automatic_physical_max_cells`
  /// (a few seconds), or within the search's own limit where it pairs by
  /// position (which bounds the starts it visits); fuzzy beyond, searched
  /// exactly up to `automatic_exact_fuzzy_pairs` and approximately
  /// (multi-resolution) beyond that (default; doc/quality.md says why).
  automatic
};

/// `Correspondence_method::automatic` uses the physical correspondence up to
/// this many cells of dynamic programming (M (M - N + 1) per start, N starts).
constexpr double automatic_physical_max_cells = 5e8;

/// `Correspondence_method::automatic` searches the fuzzy correspondence
/// exactly up to this many vertex pairs (m n: Russia and Canada at 1:10m are
/// 4.6e8, 8 s of the divide and conquer), and by the multi-resolution search
/// beyond (0.8 s there, within 0.1 % of the optimum's sim_p on the large
/// shared pairs; reported by `used_multiresolution_fallback`).
/// `Correspondence_method::fuzzy` keeps the exact search up to
/// `Correspondence_options::max_exact_pairs`.
constexpr double automatic_exact_fuzzy_pairs = 2e8;

/// Where the affine transformation T comes from.
enum class Transformation_rule {
  control_triple,            ///< the paper: exact on three control pairs (smooth_t)
  least_squares_affine,      ///< fitted to every pair (`fit_affine_transformation`)
  least_squares_similarity   ///< the same, restricted to rotation and uniform scale
};

/// How the control triple was chosen (`Control_triple::rule`).
enum class Control_triple_rule {
  smoothness,      ///< maximal smooth_t (the paper's rule)
  largest_frame,   ///< fallback: no valid triple had smooth_t > 0
  given,           ///< chosen by the caller
  none             ///< no control triple: the transformation was fitted to all pairs
};

/// The defaults are the settings the quality benchmark found best over the
/// shared pairs (doc/quality.md); `Morph_options::paper()` gives the paper's
/// method exactly.
struct Morph_options {
  Correspondence_options correspondence{};
  Correspondence_method correspondence_method = Correspondence_method::automatic;
  /// Used by `Correspondence_method::physical`.
  Physical_work_weights physical_work{};
  /// With the physical correspondence (and the automatic one where it takes
  /// the physical one): where the displacement work
  /// `positional_displacement_weight` is added to `physical_work`.
  Position_rule position = Position_rule::automatic;
  Interpolation_method method = Interpolation_method::fuzzy;
  Transformation_rule transformation = Transformation_rule::least_squares_affine;
  /// Methods tried in order at a t where `method` gives a frame that is not
  /// a valid outline (every in-between is then checked exactly, which costs
  /// O(n log n) a frame); the first valid one is used. Empty: no check.
  /// The default is the convex-combination morph alone, guided by the frame
  /// it replaces (`Convex_combination_morph::positions_guided_by`): it cannot
  /// fold, keeps the frame where the frame is an embedding and departs from
  /// it only around its folds. It is built (a compatible triangulation of the
  /// outlines and of a box around them) only where a frame needs it. The
  /// chain of the previous default, tried in order, was intrinsic,
  /// fuzzy-intrinsic, linear, convex combination (`fallback_chain()`).
  std::vector<Interpolation_method> fallback{Interpolation_method::convex_combination};
  /// After the convex-combination fallback has mended a frame, its ring is
  /// pulled back towards the frame it replaces, point by point, wherever the
  /// ring stays simple (exact): the mend keeps the box's triangulation an
  /// embedding and so can move ring points the outline does not need moved.
  /// false: the mended ring as it is.
  bool pull_mended_ring = true;
  Smoothness_weights smoothness{};
  Matrix_blend blend = Matrix_blend::shoemake_duff;
  Interpolation_pivot pivot = Interpolation_pivot::source_centroid;
  Collapse_rule collapse = Collapse_rule::spread;
  /// Intrinsic and fuzzy-intrinsic frames scaled about their centroid to the
  /// blend of the end areas, (1 - t) A0 + t A1: the intrinsic blend keeps
  /// lengths and angles but not area, and a uniform scale keeps a valid frame
  /// valid. false: Sederberg et al. as published.
  bool blend_intrinsic_area = true;
  /// What intrinsic and fuzzy-intrinsic frames correct to close
  /// (`intrinsic_in_between`). The default shares the correction between
  /// lengths and angles: with lengths only, as published, short edges fold
  /// over and more of the shared pairs have invalid frames (doc/quality.md).
  Intrinsic_closure intrinsic_closure = Intrinsic_closure::lengths_and_angles;
  /// How the rigid and convex-combination methods triangulate the outlines:
  /// refined (triangles below 20 degrees split, up to one Steiner point per
  /// ring point), since long thin triangles turn over in frames where the
  /// outline does not (doc/quality.md).
  Compatible_triangulation_options triangulation = refined_triangulation();
  /// How the convex-combination morph (the default fallback, and
  /// `Interpolation_method::convex_combination`) is built: its box, collar,
  /// and whether its annulus is built on a second thread beside the
  /// interior triangulation (`concurrent`; the morph is the same).
  Convex_combination_morph_options convex_combination{};

  static Compatible_triangulation_options refined_triangulation() {
    Compatible_triangulation_options o;
    o.refine_below_degrees = 20;
    o.refine_budget_fraction = 1;
    return o;
  }

  /// The fallback of the previous default: the first valid frame of these.
  static std::vector<Interpolation_method> fallback_chain() {
    return {Interpolation_method::intrinsic, Interpolation_method::fuzzy_intrinsic, Interpolation_method::linear,
            Interpolation_method::convex_combination};
  }

  /// Zhang 1996 as printed: the fuzzy correspondence, T through the control
  /// triple of largest smooth_t, collapsed vertices converging, every frame
  /// from the blended local coordinates (no check, no fallback).
  static Morph_options paper() {
    Morph_options o;
    o.correspondence_method = Correspondence_method::fuzzy;
    o.transformation = Transformation_rule::control_triple;
    o.collapse = Collapse_rule::converge;
    o.fallback.clear();
    o.blend_intrinsic_area = false;
    o.intrinsic_closure = Intrinsic_closure::lengths;
    return o;
  }
};

/// What `Polygon_morpher_2::vertices_at(t, Extrapolation)` does with t
/// outside [0, 1] (easings that overshoot, as flubber's interpolators allow).
enum class Extrapolation {
  none,      ///< t must lie in [0, 1]: `Invalid_argument_error` otherwise
  /// the in-between method's formula continued past the ends, linear in t
  /// where the method is: T_t and the blended local coordinates (fuzzy),
  /// the vertex paths (linear), the blended lengths, turns and area
  /// (intrinsic, fuzzy-intrinsic)
  continued
};

}  // namespace fuzzymorph

#endif  // FUZZYMORPH_INTERPOLATION_MORPH_OPTIONS_H
