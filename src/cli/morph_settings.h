// The options that choose how a morph is made (correspondence,
// transformation, in-between method, blend), shared by morph and batch.
#ifndef FUZZYMORPH_CLI_MORPH_SETTINGS_H
#define FUZZYMORPH_CLI_MORPH_SETTINGS_H

#include <fuzzymorph/interpolation/morph_options.h>

#include <CLI/CLI.hpp>

#include <optional>
#include <string>

namespace fuzzymorph::cli {

struct Morph_method_arguments {
  std::string blend = "shoemake-duff";
  std::string pivot = "centroid";
  std::optional<std::string> collapse;
  std::string area_units = "normalized";
  std::optional<std::string> method;
  std::optional<std::string> correspondence_method;
  std::optional<std::string> transformation;
  std::optional<std::string> intrinsic_closure;
  std::optional<std::string> position;
  bool paper = false;
  bool no_fallback = false;

  /// Registers --matrix-blend, --pivot, --collapse, --area-units, --method,
  /// --intrinsic-closure, --correspondence, --position, --transformation, --no-fallback
  /// and --paper on `command`.
  void add_to(CLI::App& command);
  /// The library's options: its defaults (the paper's for curves, as
  /// Curve_morph_options has them, or with --paper), then what was given.
  Morph_options settings(bool curved, const Correspondence_options& correspondence_options) const;
};

}  // namespace fuzzymorph::cli

#endif  // FUZZYMORPH_CLI_MORPH_SETTINGS_H
