// Parsing and reading shared by the subcommands: vertex pairs, weights, and
// outlines from files, each failure turned into a Command_error that names
// the option or the file.
#ifndef FUZZYMORPH_CLI_ARGUMENTS_H
#define FUZZYMORPH_CLI_ARGUMENTS_H

#include "commands.h"

// The options' headers, not the algorithms': every CLI file includes this one.
#include <fuzzymorph/correspondence/correspondence_options.h>
#include <fuzzymorph/curve/Curved_outline_2.h>
#include <fuzzymorph/curve/curve_morph_options.h>
#include <fuzzymorph/io/feature_selection.h>
#include <fuzzymorph/io/internal/bounded_read.h>
#include <fuzzymorph/io/fill_rule.h>
#include <fuzzymorph/polygon/Multipolygon_with_holes_2.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_2.h>
#include <CLI/CLI.hpp>

#include <functional>
#include <optional>
#include <utility>
#include <string>
#include <vector>

namespace fuzzymorph::cli {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;

struct Outline_input;

/// How to choose the feature of a GeoJSON FeatureCollection in one file, and
/// the options that did, for messages.
struct Feature_choice {
  Feature_selection selection;
  std::string option;  ///< the option that gave `selection` as typed ("--where name=E"); empty: none
  /// "source" or "target": a collection of several features without a
  /// selection names that file's options; empty: the command has none.
  std::string side;
};

/// The arguments every subcommand that corresponds two outlines takes:
/// SRC DST [--hint I:J] [--solver dc|dp|dijkstra] [--weights W1,W2] [--input-format F]
/// [--feature K | --where KEY=VALUE] (and their --source- and --target- forms).
struct Correspondence_arguments {
  std::string source_path;
  std::string target_path;
  std::optional<std::string> hint;     ///< given, even empty (which is an error)
  std::string solver = "dc";
  std::string weights;
  std::string input_format;            ///< empty: by extension
  std::optional<std::size_t> feature;         ///< GeoJSON FeatureCollection member, both files
  std::optional<std::size_t> source_feature;  ///< ... of SRC only
  std::optional<std::size_t> target_feature;  ///< ... of DST only
  std::optional<std::string> where;           ///< KEY=VALUE: the feature with that property, both files
  std::optional<std::string> source_where;    ///< ... of SRC only
  std::optional<std::string> target_where;    ///< ... of DST only
  std::size_t max_input_bytes = default_max_input_bytes;  ///< --max-input-size

  /// Registers them on `command`.
  void add_to(CLI::App& command);
  /// Parses them into library options (a Command_error on bad values).
  Correspondence_options options() const;
  /// A usage error when a feature option names a file that is not GeoJSON, or
  /// when an index and a property both choose the feature of the same files
  /// (--feature with --where, or the --source- or --target- pair; a
  /// --source- or --target- option overrides the one for both files).
  void check_feature_options() const;
  /// The feature options that apply to SRC (`source`) or DST.
  Feature_choice feature_choice(bool source) const;
  /// Reads SRC and DST (either may be "-", standard input) as polygons; a
  /// usage error when their SRIDs differ (see `reconcile_srids`).
  std::pair<CGAL::Polygon_2<Kernel>, CGAL::Polygon_2<Kernel>> read_outlines() const;
  /// The same, keeping curves (SVG inputs with curve commands); both carry the
  /// pair's SRID (`reconcile_srids`). With `multipolygons`, an input with
  /// holes or several parts is read as a multipolygon (SVG: its subpaths by
  /// `fill_rule`, else the document's).
  std::pair<Outline_input, Outline_input> read_outline_inputs(bool multipolygons = false,
                                                              std::optional<Fill_rule> fill_rule = std::nullopt) const;
};

/// An outline as read: a polygon, or a curved outline when an SVG input has
/// curve commands.
struct Outline_input {
  CGAL::Polygon_2<Kernel> polygon;
  std::optional<Curved_outline_2> curve;
  /// An outline with holes or several parts, where the command takes them
  /// (then `polygon` and `curve` are empty).
  std::optional<Multipolygon_with_holes_2<Kernel>> multipolygon;
  /// The SRID of an EWKT input (`SRID=4326;POLYGON ...`), for the outputs to
  /// write; after `reconcile_srids` the pair's.
  std::optional<long> srid;
  bool had_z = false;  ///< the input had Z coordinates, dropped (a warning said so)

  bool is_curved() const { return curve.has_value(); }
  /// The outline as segments (a polygon's are lines).
  Curved_outline_2 as_curve() const;
};

/// The outline as a polygon: a polygon as read, a curve flattened within
/// `flattening` (`flatten_curve`); errors start with `role` ("source: ").
CGAL::Polygon_2<Kernel> flattened_polygon(const Outline_input& input, const Flattening_options& flattening,
                                          const char* role);

/// Reads a polygon or a curved outline; notes on standard error when an SVG
/// path has more subpaths than the first (which is the outline), and warns
/// when Z coordinates or M values were dropped ("fuzzymorph: warning: FILE:
/// Z coordinates dropped (fuzzymorph morphs in 2D)"). Inputs beyond
/// `max_input_bytes` are refused (exit 3) before they are read whole. A
/// feature selection that fails is a usage error naming the option (and, for
/// a collection of several features without one, the options of `side`).
Outline_input read_outline_input(const std::string& path, const std::string& format, const Feature_choice& feature,
                                 std::size_t max_input_bytes = default_max_input_bytes);

/// The same, reading an input with holes or several parts (WKT, GeoJSON, or
/// an SVG path of several subpaths, by `fill_rule` or the document's) as a
/// multipolygon; one part without holes is read as above.
Outline_input read_outline_or_multipolygon_input(const std::string& path, const std::string& format,
                                                 const Feature_choice& feature, std::optional<Fill_rule> fill_rule,
                                                 std::size_t max_input_bytes = default_max_input_bytes);

/// As above, with the feature by index (or none) and no options to name.
Outline_input read_outline_input(const std::string& path, const std::string& format = "",
                                 std::optional<std::size_t> feature = std::nullopt,
                                 std::size_t max_input_bytes = default_max_input_bytes);

/// One SRID for the pair: a usage error when SRC and DST have different ones
/// ("SRC has SRID 4326 and DST SRID 3857: reproject one of them first");
/// when only one has an SRID, both get it.
void reconcile_srids(Outline_input& source, Outline_input& target);

/// "KEY=VALUE" (split at the first '=', KEY not empty) -> a property
/// selection; `option` names the flag in messages.
Feature_selection parse_property_selection(const std::string& text, const std::string& option);

/// The whole file at `path` ("-": standard input), at most `max_bytes`;
/// throws the library's `Error`s (`Input_too_large_error` past the cap).
std::string read_input_text(const std::string& path, std::size_t max_bytes);

/// Registers --max-input-size on `command`, writing bytes to `max_bytes`.
void add_max_input_size_option(CLI::App& command, std::size_t& max_bytes);

/// A CLI11 check: the text is a whole number (decimal digits only, so "-1"
/// never wraps around) in [low, high]; the message says so in a sentence.
CLI::Validator whole_number_in(std::size_t low, std::size_t high);

/// "I:J" -> the pair (I, J); `option` names the flag in messages.
Vertex_pair parse_vertex_pair(const std::string& text, const std::string& option);

/// "A:B;A:B;..." (each side a joint index K or a point X,Y) -> key pairs
/// for curved morphs; a text with no pair (empty, ";;;") is a usage error.
std::vector<Key_point_pair> parse_key_pairs(const std::string& text);

/// "W1,W2" -> sim_t weights (checked).
Similarity_weights parse_similarity_weights(const std::string& text);

/// Reads an outline (format by extension unless named; "-" is standard
/// input and needs a named format); errors name the file. A curved outline
/// is an error here (the commands that take curves use read_outline_input).
CGAL::Polygon_2<Kernel> read_outline(const std::string& path, const std::string& format = "",
                                     std::optional<std::size_t> feature = std::nullopt,
                                     std::size_t max_input_bytes = default_max_input_bytes);

/// Runs `compute`, turning library errors into Command_errors: an invalid
/// outline names its file (the message starts with "source: " or
/// "target: "), a bad argument is a usage error.
void run_reporting_files(const std::function<void()>& compute, const std::string& source_path,
                         const std::string& target_path);

}  // namespace fuzzymorph::cli

#endif  // FUZZYMORPH_CLI_ARGUMENTS_H
