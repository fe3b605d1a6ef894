#include "arguments.h"

#include "exit_codes.h"

#include <fuzzymorph/correspondence/triangle_similarity.h>
#include <fuzzymorph/curve/flatten_curve.h>
#include <fuzzymorph/exceptions.h>
#include <fuzzymorph/internal/format_number.h>
#include <fuzzymorph/io/read_multipolygon_outline.h>
#include <fuzzymorph/io/read_outline.h>
#include <fuzzymorph/io/read_svg_path_curve.h>

#include <iostream>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <optional>

namespace fuzzymorph::cli {
namespace {

std::optional<std::size_t> parse_index(const std::string& text) {
  std::size_t value = 0;
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, value);
  if (text.empty() || ec != std::errc() || ptr != end) return std::nullopt;
  return value;
}

/// One side of a --keys pair: a joint index "K" or a point "X,Y".
Key_point parse_key_point(const std::string& text, const std::string& whole) {
  const auto fail = [&]() -> Key_point {
    throw Command_error("--keys: expected pairs A:B separated by ';' or spaces, each side a joint index (the "
                        "start of segment K, 0-based) or a point X,Y; got '" + whole + "'",
                        exit_usage_error);
  };
  const auto number = [&](const std::string& part, double& value) {
    const char* end = part.data() + part.size();
    const auto [ptr, ec] = std::from_chars(part.data(), end, value);
    return !part.empty() && ec == std::errc() && ptr == end && std::isfinite(value);
  };
  const auto comma = text.find(',');
  if (comma == std::string::npos) {
    std::size_t index = 0;
    const char* end = text.data() + text.size();
    const auto [ptr, ec] = std::from_chars(text.data(), end, index);
    if (text.empty() || ec != std::errc() || ptr != end) return fail();
    return Key_point::at_joint(index);
  }
  double x = 0, y = 0;
  if (!number(text.substr(0, comma), x) || !number(text.substr(comma + 1), y)) return fail();
  return Key_point::near({x, y});
}


/// "300M", "2G", "1048576", "64KiB" -> bytes; nullopt when malformed or
/// beyond 2^64.
std::optional<std::size_t> parse_byte_size(const std::string& text) {
  std::size_t digits = 0;
  while (digits < text.size() && std::isdigit(static_cast<unsigned char>(text[digits]))) ++digits;
  if (digits == 0) return std::nullopt;
  const auto number = parse_index(text.substr(0, digits));
  std::string unit = text.substr(digits);
  std::transform(unit.begin(), unit.end(), unit.begin(), [](unsigned char c) { return static_cast<char>(std::toupper(c)); });
  const std::string units = "KMGT";
  int shift = 0;
  if (!unit.empty()) {
    const auto at = units.find(unit[0]);
    if (at == std::string::npos || !(unit.size() == 1 || unit.substr(1) == "B" || unit.substr(1) == "IB"))
      return unit == "B" && number ? number : std::nullopt;
    shift = 10 * static_cast<int>(at + 1);
  }
  if (!number || (shift > 0 && *number > (~std::size_t{0} >> shift))) return std::nullopt;
  return *number << shift;
}

}  // namespace

CLI::Validator whole_number_in(std::size_t low, std::size_t high) {
  return CLI::Validator(
      [low, high](std::string& text) -> std::string {
        const bool digits = !text.empty() && std::all_of(text.begin(), text.end(), [](unsigned char c) {
          return std::isdigit(c) != 0;
        });
        const auto value = digits ? parse_index(text) : std::nullopt;  // nullopt past 2^64 too
        if (value && *value >= low && *value <= high) return {};
        return "expected a whole number from " + std::to_string(low) + " to " + std::to_string(high) + ", got '" +
               internal::abbreviate_input(text) + "'";
      },
      "[" + std::to_string(low) + ", " + std::to_string(high) + "]");
}

std::vector<Key_point_pair> parse_key_pairs(const std::string& text) {
  // Pairs are separated by ';' or white space.
  std::vector<Key_point_pair> pairs;
  if (text.find_first_not_of("; \t\n") == std::string::npos)
    throw Command_error("--keys: no key pairs in '" + internal::abbreviate_input(text) +
                            "'; expected pairs A:B separated by ';' or spaces (leave --keys out to choose them "
                            "automatically)",
                        exit_usage_error);
  std::size_t begin = 0;
  while (begin < text.size()) {
    const std::size_t end = std::min(text.find_first_of("; \t\n", begin), text.size());
    const std::string item = text.substr(begin, end - begin);
    begin = end + 1;
    if (item.empty()) continue;
    const auto colon = item.find(':');
    if (colon == std::string::npos || item.find(':', colon + 1) != std::string::npos)
      parse_key_point("", item);  // throws, showing the expected form
    pairs.push_back({parse_key_point(item.substr(0, colon), item), parse_key_point(item.substr(colon + 1), item)});
  }
  return pairs;
}

Vertex_pair parse_vertex_pair(const std::string& text, const std::string& option) {
  const auto colon = text.find(':');
  if (colon != std::string::npos) {
    const auto source = parse_index(text.substr(0, colon));
    const auto target = parse_index(text.substr(colon + 1));
    if (source && target) return Vertex_pair{*source, *target};
  }
  throw Command_error(option + ": expected I:J with two vertex indices (0-based), got '" + text + "'",
                      exit_usage_error);
}

Similarity_weights parse_similarity_weights(const std::string& text) {
  const auto comma = text.find(',');
  if (comma != std::string::npos) {
    try {
      std::size_t used_1 = 0, used_2 = 0;
      const std::string first = text.substr(0, comma), second = text.substr(comma + 1);
      const double w1 = std::stod(first, &used_1);
      const double w2 = std::stod(second, &used_2);
      if (used_1 == first.size() && used_2 == second.size()) {
        Similarity_weights weights{w1, w2};
        check_similarity_weights(weights);
        return weights;
      }
    } catch (const Invalid_argument_error& e) {
      throw Command_error(std::string("--weights: ") + e.what(), exit_usage_error);
    } catch (const std::exception&) {
    }
  }
  throw Command_error("--weights: expected W1,W2 (two numbers in [0, 1] summing to 1), got '" + text + "'",
                      exit_usage_error);
}

void Correspondence_arguments::add_to(CLI::App& command) {
  command.add_option("SRC", source_path, "source outline file (WKT, GeoJSON, SVG, SVG path data; - for stdin)")
      ->required();
  command.add_option("DST", target_path, "target outline file (as SRC)")->required();
  command.add_option("--input-format", input_format,
                     "format of SRC and DST: wkt, geojson, svg, svgpath (default: by extension; needed for -)")
      ->check(CLI::IsMember({"wkt", "geojson", "svg", "svgpath"}));
  const CLI::Validator feature_index = whole_number_in(0, 1000000000);
  command.add_option("--feature", feature, "GeoJSON: the feature of a FeatureCollection to read (0-based), both files")
      ->check(feature_index);
  command.add_option("--source-feature", source_feature, "GeoJSON: the same for SRC only")->check(feature_index);
  command.add_option("--target-feature", target_feature, "GeoJSON: the same for DST only")->check(feature_index);
  const CLI::Validator key_value(
      [](std::string& text) -> std::string {
        const auto equals = text.find('=');
        if (equals != std::string::npos && equals > 0) return {};
        return "expected KEY=VALUE (a property of the GeoJSON features and the value of the one to read), got '" +
               internal::abbreviate_input(text) + "'";
      },
      "");  // no description: the type name says KEY=VALUE
  command
      .add_option("--where", where,
                  "GeoJSON: read the one feature whose property KEY has VALUE, both files; a string property\n"
                  "compares its text, a number, boolean or null its JSON text (--where pop=5, --where capital=true;\n"
                  "a number written 5.0 is 5.0)")
      ->check(key_value)
      ->type_name("KEY=VALUE");
  command.add_option("--source-where", source_where, "GeoJSON: the same for SRC only")
      ->check(key_value)
      ->type_name("KEY=VALUE");
  command.add_option("--target-where", target_where, "GeoJSON: the same for DST only")
      ->check(key_value)
      ->type_name("KEY=VALUE");
  command.add_option("--hint", hint, "a known pair I:J (source vertex I corresponds to target vertex J)");
  command.add_option("--solver", solver,
                     "correspondence search: dc (all starts by divide and conquer, O(mn log n)), dp (one banded\n"
                     "dynamic program per start), dijkstra (Boost.Graph, the paper's search, reference) or\n"
                     "multires (approximate, for the largest outlines: exact on a coarse copy, refined in a band)")
      ->check(CLI::IsMember({"dc", "dp", "dijkstra", "multires"}))
      ->capture_default_str();
  command.add_option("--weights", weights, "sim_t weights W1,W2 for edge ratio and angle (default 0.5,0.5)");
  add_max_input_size_option(command, max_input_bytes);
}

Correspondence_options Correspondence_arguments::options() const {
  Correspondence_options result;
  if (hint) result.hint = parse_vertex_pair(*hint, "--hint");
  if (!weights.empty()) result.weights = parse_similarity_weights(weights);
  result.solver = solver == "dijkstra"   ? Correspondence_solver::dijkstra
                  : solver == "dp"       ? Correspondence_solver::dynamic_programming
                  : solver == "multires" ? Correspondence_solver::multiresolution
                                         : Correspondence_solver::divide_and_conquer;
  return result;
}

void Correspondence_arguments::check_feature_options() const {
  const auto is_geojson = [&](const std::string& path) {
    try {
      return (input_format.empty() ? outline_format_of(path) : outline_format_named(input_format)) ==
             Outline_format::geojson;
    } catch (const Error&) {
      return true;  // an unknown extension is reported when the file is read
    }
  };
  const auto refuse = [](const std::string& option, const std::string& files) {
    throw Command_error(option + " selects a feature of a GeoJSON FeatureCollection, and " + files +
                            "; leave it out",
                        exit_usage_error);
  };
  const auto both = [](const std::string& index, const std::string& property, const std::string& files) {
    throw Command_error(index + " and " + property + " both choose the feature of " + files + "; give one of them",
                        exit_usage_error);
  };
  if (feature && where) both("--feature", "--where", "SRC and DST");
  if (source_feature && source_where) both("--source-feature", "--source-where", "SRC");
  if (target_feature && target_where) both("--target-feature", "--target-where", "DST");
  if (source_feature && !is_geojson(source_path)) refuse("--source-feature", "SRC is not GeoJSON");
  if (target_feature && !is_geojson(target_path)) refuse("--target-feature", "DST is not GeoJSON");
  if (source_where && !is_geojson(source_path)) refuse("--source-where", "SRC is not GeoJSON");
  if (target_where && !is_geojson(target_path)) refuse("--target-where", "DST is not GeoJSON");
  if (feature && !is_geojson(source_path) && !is_geojson(target_path))
    refuse("--feature", "neither SRC nor DST is GeoJSON");
  if (where && !is_geojson(source_path) && !is_geojson(target_path))
    refuse("--where", "neither SRC nor DST is GeoJSON");
}

Feature_choice Correspondence_arguments::feature_choice(bool source) const {
  const std::optional<std::size_t>& own_index = source ? source_feature : target_feature;
  const std::optional<std::string>& own_where = source ? source_where : target_where;
  const std::string own = source ? "--source-" : "--target-";
  Feature_choice choice;
  choice.side = source ? "source" : "target";
  // The option for one file first, as --source-feature overrides --feature.
  if (own_index) {
    choice.selection = Feature_selection::by_index(*own_index);
    choice.option = own + "feature " + std::to_string(*own_index);
  } else if (own_where) {
    choice.selection = parse_property_selection(*own_where, own + "where");
    choice.option = own + "where " + internal::abbreviate_input(*own_where);
  } else if (feature) {
    choice.selection = Feature_selection::by_index(*feature);
    choice.option = "--feature " + std::to_string(*feature);
  } else if (where) {
    choice.selection = parse_property_selection(*where, "--where");
    choice.option = "--where " + internal::abbreviate_input(*where);
  }
  return choice;
}

namespace {

/// The polygon of `input`; a curved outline is an error (this command takes polygons).
CGAL::Polygon_2<Kernel> polygon_of(const Outline_input& input, const std::string& path) {
  if (input.is_curved())
    throw Command_error((path == "-" ? std::string("standard input") : path) +
                            ": the outline has curves; this command takes polygons ('fuzzymorph morph' takes curves)",
                        exit_input_error);
  return input.polygon;
}

}  // namespace

std::pair<CGAL::Polygon_2<Kernel>, CGAL::Polygon_2<Kernel>> Correspondence_arguments::read_outlines() const {
  check_feature_options();
  if (source_path == "-" && target_path == "-")
    throw Command_error("only one of SRC and DST can be read from standard input", exit_usage_error);
  Outline_input source = read_outline_input(source_path, input_format, feature_choice(true), max_input_bytes);
  CGAL::Polygon_2<Kernel> source_polygon = polygon_of(source, source_path);
  Outline_input target = read_outline_input(target_path, input_format, feature_choice(false), max_input_bytes);
  CGAL::Polygon_2<Kernel> target_polygon = polygon_of(target, target_path);
  reconcile_srids(source, target);
  return {std::move(source_polygon), std::move(target_polygon)};
}

std::pair<Outline_input, Outline_input> Correspondence_arguments::read_outline_inputs(
    bool multipolygons, std::optional<Fill_rule> fill_rule) const {
  check_feature_options();
  if (source_path == "-" && target_path == "-")
    throw Command_error("only one of SRC and DST can be read from standard input", exit_usage_error);
  const auto read = [&](const std::string& path, bool source) {
    return multipolygons
               ? read_outline_or_multipolygon_input(path, input_format, feature_choice(source), fill_rule, max_input_bytes)
               : read_outline_input(path, input_format, feature_choice(source), max_input_bytes);
  };
  Outline_input source = read(source_path, true);
  Outline_input target = read(target_path, false);
  reconcile_srids(source, target);
  return {std::move(source), std::move(target)};
}

void reconcile_srids(Outline_input& source, Outline_input& target) {
  if (source.srid && target.srid && *source.srid != *target.srid)
    throw Command_error("SRC has SRID " + std::to_string(*source.srid) + " and DST SRID " +
                            std::to_string(*target.srid) + ": reproject one of them first",
                        exit_usage_error);
  if (!source.srid) source.srid = target.srid;
  if (!target.srid) target.srid = source.srid;
}

Feature_selection parse_property_selection(const std::string& text, const std::string& option) {
  const auto equals = text.find('=');
  if (equals == std::string::npos || equals == 0)
    throw Command_error(option + ": expected KEY=VALUE (a property of the GeoJSON features and the value of the one "
                                 "to read), got '" + internal::abbreviate_input(text) + "'",
                        exit_usage_error);
  return Feature_selection::by_property(text.substr(0, equals), text.substr(equals + 1));
}

Curved_outline_2 Outline_input::as_curve() const {
  return curve ? *curve : curved_outline_from_polygon(polygon);
}

CGAL::Polygon_2<Kernel> flattened_polygon(const Outline_input& input, const Flattening_options& flattening,
                                          const char* role) {
  if (!input.curve) return input.polygon;
  const Flattened_curve flat = [&] {
    try {
      return flatten_curve(*input.curve, flattening);
    } catch (const Invalid_outline_error& e) {
      throw Invalid_outline_error(e.defect(), std::string(role) + ": " + e.what());
    } catch (const Invalid_argument_error& e) {
      throw Invalid_argument_error(std::string(role) + ": " + e.what());
    }
  }();
  CGAL::Polygon_2<Kernel> polygon;
  for (const auto& p : flat.points) polygon.push_back(Kernel::Point_2(p[0], p[1]));
  return polygon;
}

std::string read_input_text(const std::string& path, std::size_t max_bytes) {
  if (path == "-") return internal::read_stream_bounded(std::cin, max_bytes, "standard input");
  return internal::read_text_file(path, max_bytes);
}

void add_max_input_size_option(CLI::App& command, std::size_t& max_bytes) {
  command
      .add_option_function<std::string>(
          "--max-input-size",
          [&max_bytes](const std::string& text) {
            const auto bytes = parse_byte_size(text);
            if (!bytes)
              throw CLI::ValidationError("--max-input-size",
                                         "expected a size such as 300M, 2G or 1048576 (bytes), got '" + internal::abbreviate_input(text) +
                                             "'");
            max_bytes = *bytes;
          },
          "refuse inputs larger than this (default 256M; suffixes K, M, G, T are powers of 1024)")
      ->type_name("SIZE");
}

namespace {

/// A failed feature selection as the CLI says it: with the option that made
/// it, or with the options that would make one.
std::string feature_selection_message(const Feature_selection_error& e, const Feature_choice& feature) {
  if (e.reason() == Feature_selection_error::Reason::none_given && !feature.side.empty()) {
    const std::string own = feature.side == "source" ? "--source-" : "--target-";
    return "the FeatureCollection has " + std::to_string(e.feature_count()) +
           " features; pass a feature index (--feature K or " + own + "feature K, K from 0 to " +
           std::to_string(e.feature_count() - 1) + ") or a property (--where KEY=VALUE or " + own +
           "where KEY=VALUE) to choose the one to read";
  }
  return (feature.option.empty() ? std::string() : feature.option + ": ") + e.what();
}

}  // namespace

Outline_input read_outline_input(const std::string& path, const std::string& format,
                                 std::optional<std::size_t> feature, std::size_t max_input_bytes) {
  return read_outline_input(path, format, Feature_choice{Feature_selection::from_index(feature), "", ""},
                            max_input_bytes);
}

Outline_input read_outline_input_as(const std::string& path, const std::string& format, const Feature_choice& feature,
                                    std::size_t max_input_bytes, bool multipolygons,
                                    std::optional<Fill_rule> fill_rule);

Outline_input read_outline_input(const std::string& path, const std::string& format, const Feature_choice& feature,
                                 std::size_t max_input_bytes) {
  return read_outline_input_as(path, format, feature, max_input_bytes, false, std::nullopt);
}

Outline_input read_outline_or_multipolygon_input(const std::string& path, const std::string& format,
                                                 const Feature_choice& feature, std::optional<Fill_rule> fill_rule,
                                                 std::size_t max_input_bytes) {
  return read_outline_input_as(path, format, feature, max_input_bytes, true, fill_rule);
}

namespace {

/// The SRID and Z flag a reader found, kept for the outputs; a warning when
/// Z or M values were dropped.
void keep_metadata(Outline_input& input, const Outline_metadata& metadata, const std::string& name) {
  input.srid = metadata.srid;
  input.had_z = metadata.had_z;
  if (metadata.had_z || metadata.had_m)
    std::cerr << "fuzzymorph: warning: " << name << ": "
              << (metadata.had_z && metadata.had_m ? "Z coordinates and M values"
                  : metadata.had_z                 ? "Z coordinates"
                                                   : "M values")
              << " dropped (fuzzymorph morphs in 2D)\n";
}

/// Whether the defect is one that only outlines of several rings have.
bool is_multipolygon_defect(Outline_defect defect) {
  switch (defect) {
    case Outline_defect::rings_cross:
    case Outline_defect::rings_overlap:
    case Outline_defect::hole_outside_shell:
    case Outline_defect::nested_holes:
    case Outline_defect::parts_overlap:
    case Outline_defect::disconnected_interior: return true;
    default: return false;
  }
}

}  // namespace

Outline_input read_outline_input_as(const std::string& path, const std::string& format, const Feature_choice& feature,
                                    std::size_t max_input_bytes, bool multipolygons,
                                    std::optional<Fill_rule> fill_rule) {
  const std::string name = path == "-" ? "standard input" : path;
  try {
    std::string text;
    Outline_format chosen{};
    if (path == "-") {
      if (format.empty())
        throw Command_error("reading standard input needs --input-format (wkt, geojson, svg, svgpath)",
                            exit_usage_error);
      text = read_input_text(path, max_input_bytes);
      chosen = outline_format_named(format);
    } else {
      text = read_input_text(path, max_input_bytes);  // a missing file is reported before its extension
      chosen = format.empty() ? outline_format_of(path) : outline_format_named(format);
    }
    Outline_input input;
    const auto several = [](const Multipolygon_with_holes_2<Kernel>& m) {
      return m.number_of_polygons_with_holes() > 1 || m.polygons_with_holes().front().has_holes();
    };
    if (chosen == Outline_format::svg || chosen == Outline_format::svg_path) {
      const Svg_curve read = chosen == Outline_format::svg ? read_svg_curve(text) : read_svg_path_curve(text);
      if (multipolygons && read.ignored_subpaths > 0) {
        // Several subpaths: parts and holes by the fill rule, curves flattened.
        Multipolygon_with_holes_2<Kernel> m =
            chosen == Outline_format::svg
                ? read_svg_multipolygon<Kernel>(text, fill_rule)
                : read_svg_path_multipolygon<Kernel>(text, fill_rule.value_or(Fill_rule::nonzero));
        if (several(m)) {
          input.multipolygon = std::move(m);
          return input;
        }
      }
      if (read.ignored_subpaths > 0)
        std::cerr << "fuzzymorph: note: " << name << ": the outline is the first subpath; " << read.ignored_subpaths
                  << " more ignored\n";
      if (!read.outline.is_polygonal()) {
        input.curve = read.outline;
        return input;
      }
    }
    if (multipolygons && (chosen == Outline_format::wkt || chosen == Outline_format::geojson)) {
      Outline_metadata metadata;
      std::optional<Multipolygon_with_holes_2<Kernel>> m;
      try {
        m = read_multipolygon_outline<Kernel>(text, chosen, feature.selection, &metadata);
      } catch (const Invalid_outline_error& e) {
        if (is_multipolygon_defect(e.defect())) throw;
        // One ring's defect: the polygon reader says it as before, unless the
        // input has several rings, which only this reader's message names.
        try {
          (void)fuzzymorph::read_outline<Kernel>(text, chosen, feature.selection, nullptr);
        } catch (const Invalid_outline_error& single) {
          if (single.defect() == Outline_defect::has_holes) throw e;
        } catch (const Parse_error&) {
          throw e;
        }
      } catch (const Parse_error&) {
        // Malformed: the polygon reader below gives its message.
      }
      if (m && several(*m)) {
        input.multipolygon = std::move(*m);
        keep_metadata(input, metadata, name);
        return input;
      }
    }
    // Polygons are read by the polygon readers, so vertex numbers are as written.
    Outline_metadata metadata;
    input.polygon = fuzzymorph::read_outline<Kernel>(text, chosen, feature.selection, &metadata);
    keep_metadata(input, metadata, name);
    return input;
  } catch (const Feature_selection_error& e) {
    throw Command_error(name + ": " + feature_selection_message(e, feature), exit_usage_error);
  } catch (const Invalid_argument_error& e) {
    throw Command_error(name + ": " + e.what(), exit_usage_error);
  } catch (const Input_too_large_error& e) {
    throw Command_error(name + ": " + e.what() + "; --max-input-size raises it", exit_input_error);
  } catch (const Error& e) {
    throw Command_error(name + ": " + e.what(), exit_input_error);
  }
}

CGAL::Polygon_2<Kernel> read_outline(const std::string& path, const std::string& format,
                                     std::optional<std::size_t> feature, std::size_t max_input_bytes) {
  return polygon_of(read_outline_input(path, format, feature, max_input_bytes), path);
}

void run_reporting_files(const std::function<void()>& compute, const std::string& source_path,
                         const std::string& target_path) {
  // The library starts a message about one outline with its role.
  const auto with_file = [&](const std::string& message) {
    const auto name = [](const std::string& path) { return path == "-" ? std::string("standard input") : path; };
    if (message.rfind("source: ", 0) == 0) return name(source_path) + ": " + message.substr(8);
    if (message.rfind("target: ", 0) == 0) return name(target_path) + ": " + message.substr(8);
    return message;
  };
  try {
    compute();
  } catch (const Invalid_outline_error& e) {
    throw Command_error(with_file(e.what()), exit_input_error);
  } catch (const Invalid_argument_error& e) {
    throw Command_error(with_file(e.what()), exit_usage_error);
  }
}

}  // namespace fuzzymorph::cli
