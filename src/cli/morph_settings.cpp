#include "morph_settings.h"

#include <fuzzymorph/interpolation/option_names.h>

namespace fuzzymorph::cli {

void Morph_method_arguments::add_to(CLI::App& command) {
  command.add_option("--matrix-blend", blend,
                     "shoemake-duff: R(t theta)((1-t)I + tC), rigid stays rigid; paper: (1-t)I + R(t theta)(tC)")
      ->check(CLI::IsMember({"shoemake-duff", "paper"}))
      ->capture_default_str();
  command.add_option("--pivot", pivot,
                     "centroid: turn about the source's area centroid; origin: about (0, 0), as in the paper")
      ->check(CLI::IsMember({"centroid", "origin"}))
      ->capture_default_str();
  command.add_option("--collapse", collapse,
                     "vertices sharing a partner: converge on it (the paper), or spread along its edges (default)")
      ->check(CLI::IsMember({"converge", "spread"}));
  command.add_option("--area-units", area_units,
                     "smooth_a area term: normalized (scale invariant) or input (the paper's literal units)")
      ->check(CLI::IsMember({"normalized", "input"}))
      ->capture_default_str();
  command.add_option("--method", method,
                     "in-betweens: fuzzy (the paper, default), linear (straight vertex paths), intrinsic (edge\n"
                     "lengths and turning angles blended, Sederberg et al. 1993), fuzzy-intrinsic (the fuzzy\n"
                     "frame, the shapes inside it blended intrinsically), rigid (as rigid as possible on\n"
                     "compatible triangulations, Alexa et al. 2000), convex-combination (the triangulations in a\n"
                     "box morphed by convex combinations, Floater and Gotsman 1999: never folds); all take the\n"
                     "same correspondence")
      ->check(CLI::IsMember({"fuzzy", "linear", "intrinsic", "fuzzy-intrinsic", "rigid", "convex-combination"}));
  command.add_option("--intrinsic-closure", intrinsic_closure,
                     "what intrinsic frames correct to close: lengths-and-angles (default: each as much as it\n"
                     "changes between the outlines) or lengths (Sederberg et al. 1993 as published; --paper)")
      ->check(CLI::IsMember({"lengths", "lengths-and-angles"}));
  command.add_option("--correspondence", correspondence_method,
                     "auto (default: physical up to 5e8 cells of search, or up to 2e9 where it pairs by\n"
                     "position; fuzzy beyond), fuzzy (the paper: maximal sim_p) or physical (least stretching\n"
                     "and bending work over all starts, Sederberg and Greenwood 1992)")
      ->check(CLI::IsMember({"auto", "fuzzy", "physical"}));
  command.add_option("--position", position,
                     "where the physical correspondence also pairs by position, both outlines centred and scaled\n"
                     "to one area: auto (default: unless one is turned against the other), always, or never (by\n"
                     "shape alone, invariant to moving, turning and scaling either)")
      ->check(CLI::IsMember({"auto", "always", "never"}));
  command.add_option("--transformation", transformation,
                     "T: affine (default: least squares over every pair), similarity (least squares,\n"
                     "rotation and uniform scale only), triple (the paper: exact on the control triple)")
      ->check(CLI::IsMember({"triple", "affine", "similarity"}));
  command.add_flag("--no-fallback", no_fallback,
                   "keep every frame of --method even where it is not a valid outline (by default such a\n"
                   "frame is replaced by the convex-combination morph guided by it, which cannot fold and\n"
                   "departs from the frame only around its folds)");
  command.add_flag("--paper", paper,
                   "Zhang 1996 as printed: fuzzy correspondence, control triple, converging collapse, no\n"
                   "fallback (options given as well still apply)");
}

Morph_options Morph_method_arguments::settings(bool curved,
                                               const Correspondence_options& correspondence_options) const {
  Morph_options settings = paper || curved ? Morph_options::paper() : Morph_options{};
  settings.correspondence = correspondence_options;
  settings.blend = blend == "paper" ? Matrix_blend::paper : Matrix_blend::shoemake_duff;
  settings.pivot = pivot == "origin" ? Interpolation_pivot::origin : Interpolation_pivot::source_centroid;
  if (collapse) settings.collapse = *collapse == "spread" ? Collapse_rule::spread : Collapse_rule::converge;
  settings.smoothness.area_units = area_units == "input" ? Area_units::input : Area_units::normalized;
  if (method) settings.method = method_named(*method);
  if (transformation)
    settings.transformation = *transformation == "affine"       ? Transformation_rule::least_squares_affine
                              : *transformation == "similarity" ? Transformation_rule::least_squares_similarity
                                                                : Transformation_rule::control_triple;
  if (correspondence_method)
    settings.correspondence_method = *correspondence_method == "physical" ? Correspondence_method::physical
                                     : *correspondence_method == "fuzzy"  ? Correspondence_method::fuzzy
                                                                          : Correspondence_method::automatic;
  if (intrinsic_closure)
    settings.intrinsic_closure =
        *intrinsic_closure == "lengths" ? Intrinsic_closure::lengths : Intrinsic_closure::lengths_and_angles;
  if (position) settings.position = position_rule_named(*position);
  if (no_fallback) settings.fallback.clear();
  return settings;
}

}  // namespace fuzzymorph::cli
