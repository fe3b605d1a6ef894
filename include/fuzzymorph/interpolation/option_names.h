// option_names: the names of the morph's choices as the command line, the
// Python package and their JSON explanations spell them ("fuzzy-intrinsic",
// "affine", ...), one table for all of them.
#ifndef FUZZYMORPH_INTERPOLATION_OPTION_NAMES_H
#define FUZZYMORPH_INTERPOLATION_OPTION_NAMES_H

#include <fuzzymorph/interpolation/morph_options.h>

#include <string>

namespace fuzzymorph {

inline const char* method_name(Interpolation_method method) {
  switch (method) {
    case Interpolation_method::fuzzy: return "fuzzy";
    case Interpolation_method::linear: return "linear";
    case Interpolation_method::intrinsic: return "intrinsic";
    case Interpolation_method::fuzzy_intrinsic: return "fuzzy-intrinsic";
    case Interpolation_method::rigid: return "rigid";
    case Interpolation_method::convex_combination: return "convex-combination";
  }
  return "";
}

/// The method named `name`; names other than method_name's give `fuzzy`
/// (callers check the name against the list first).
inline Interpolation_method method_named(const std::string& name) {
  return name == "linear"            ? Interpolation_method::linear
         : name == "intrinsic"       ? Interpolation_method::intrinsic
         : name == "fuzzy-intrinsic" ? Interpolation_method::fuzzy_intrinsic
         : name == "rigid"           ? Interpolation_method::rigid
         : name == "convex-combination" ? Interpolation_method::convex_combination
                                     : Interpolation_method::fuzzy;
}

inline const char* position_rule_name(Position_rule rule) {
  switch (rule) {
    case Position_rule::automatic: return "auto";
    case Position_rule::always: return "always";
    case Position_rule::never: return "never";
  }
  return "";
}

inline Position_rule position_rule_named(const std::string& name) {
  return name == "always" ? Position_rule::always : name == "never" ? Position_rule::never : Position_rule::automatic;
}

inline const char* transformation_name(Transformation_rule rule) {
  switch (rule) {
    case Transformation_rule::control_triple: return "triple";
    case Transformation_rule::least_squares_affine: return "affine";
    case Transformation_rule::least_squares_similarity: return "similarity";
  }
  return "";
}

/// How the control triple was chosen, as a phrase for explanations.
inline const char* control_triple_rule_name(Control_triple_rule rule) {
  switch (rule) {
    case Control_triple_rule::smoothness: return "smoothness";
    case Control_triple_rule::largest_frame: return "largest-frame fallback (no valid triple had smooth_t > 0)";
    case Control_triple_rule::given: return "given";
    case Control_triple_rule::none: return "none (T fitted to all pairs)";
  }
  return "";
}

}  // namespace fuzzymorph

#endif  // FUZZYMORPH_INTERPOLATION_OPTION_NAMES_H
