// read_geojson_polygon: a GeoJSON (RFC 7946) polygon into a CGAL::Polygon_2.
//
// Accepted documents:
// - a `Polygon` geometry object;
// - a `MultiPolygon` geometry object with exactly one polygon;
// - a `Feature` whose geometry is one of the two above;
// - a `FeatureCollection`: the feature a `Feature_selection` names, by its
//   0-based index or by a property; without one, the collection must hold
//   exactly one feature.
// A property selection (key, value) reads the one feature whose `properties`
// has `key` with that value: a string property compares its text with the
// value, any other (number, boolean, null, array, object) its JSON text as
// nlohmann-json writes it, compact (`5`, `-2.5`, `true`, `null`; a number
// written 5.0 or 1e3 is the double 5.0 or 1000.0, whose text is "5.0",
// "1000.0"). None or several matches are errors that say how many matched
// and, for none, some of the values there are. It also applies to a single
// `Feature` (a collection of one), not to a bare geometry.
// Apart from the properties a selection compares, only the selected feature is
// examined, so the other features of a collection may be of any kind. Members
// other than `type`, `features`, `geometry`, `coordinates` and those
// properties (`bbox`, `id`, ...) are ignored.
//
// Positions are `[x, y]` or, with Z (RFC 7946 section 3.1.1), `[x, y, z]`
// and more numbers: read as the nearest double, x and y kept, the rest
// dropped (`Outline_metadata::had_z`). Every position of a polygon has as
// many numbers as its first: a ring mixing 2D and 3D positions is a
// `Parse_error`. The outer ring comes first; further rings are
// holes and are rejected. Every ring is closed, as RFC 7946 section 3.1.6
// requires (its last position repeats the first); the closing position is
// dropped, so vertex k of the result is position k of the ring. A leading
// UTF-8 byte order mark is skipped.
//
// Errors:
// - `Parse_error` for text that is not JSON, with the 1-based line and column
//   of the offending character (columns count UTF-8 characters); for numbers
//   beyond the range of a double, at the number, by the rule of the WKT and
//   SVG readers (std::from_chars': overflow, and non-zero numbers that would
//   round to 0; subnormal numbers are read); for a name that appears twice in
//   one object (anywhere in the document: JSON leaves it undefined which one
//   counts, RFC 8259 section 4), at its second occurrence; for UTF-16 and
//   UTF-32 text (named);
// - `Parse_error` for valid JSON that is not an accepted document, and for a
//   ring that is not closed (with its first and last position). These are
//   reported at line 1, column 1 (the parsed document keeps no positions); the
//   message names the JSON path of the offending value instead, e.g.
//   "expected a number at features[0].geometry.coordinates[0][3][1], found a
//   string";
// - `Invalid_outline_error` (defect `has_holes`) for interior rings;
// - `Feature_selection_error` (an `Invalid_argument_error`, with the reason
//   as a code for callers that name their own options) when the feature index
//   is out of range, is given for a document that is not a FeatureCollection,
//   or no selection is given for a collection of several features; when no
//   feature or several have the property sought.
//
// Kernel requirements: `K::Point_2` constructible from two doubles.
// Depends on nlohmann-json 3.
#ifndef FUZZYMORPH_IO_READ_GEOJSON_POLYGON_H
#define FUZZYMORPH_IO_READ_GEOJSON_POLYGON_H

#include <fuzzymorph/exceptions.h>
#include <fuzzymorph/internal/format_number.h>
#include <fuzzymorph/io/feature_selection.h>
#include <fuzzymorph/io/internal/ring_input.h>

#include <CGAL/Polygon_2.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <charconv>
#include <cstddef>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <string_view>
#include <system_error>
#include <utility>
#include <vector>

namespace fuzzymorph {

/// A feature selection that does not give one feature. `reason()` says why,
/// so that a caller can name its own options (the message names none).
class Feature_selection_error : public Invalid_argument_error {
public:
  enum class Reason {
    none_given,          ///< several features and no selection
    index_out_of_range,  ///< the index is not below `feature_count()`
    not_a_collection,    ///< a selection for a document without features to choose from
    no_match,            ///< no feature has the property
    several_matches      ///< `match_count()` features have it
  };
  Feature_selection_error(Reason reason, std::size_t feature_count, std::size_t match_count,
                          const std::string& message)
      : Invalid_argument_error(message), reason_(reason), feature_count_(feature_count), match_count_(match_count) {}

  Reason reason() const noexcept { return reason_; }
  /// The number of features in the collection (0 for `not_a_collection`).
  std::size_t feature_count() const noexcept { return feature_count_; }
  /// The number that have the property (`no_match`, `several_matches`).
  std::size_t match_count() const noexcept { return match_count_; }

private:
  Reason reason_;
  std::size_t feature_count_;
  std::size_t match_count_;
};

namespace internal {

/// A ring as read: the positions exactly as written, closing point included.
using Geojson_ring = Plain_ring;
/// A polygon as read: its outer ring, then its holes.
using Geojson_polygon = std::vector<Geojson_ring>;

class Geojson_polygon_reader {
public:
  Geojson_polygon_reader(std::string_view text, Feature_selection feature, Polygon_count count = Polygon_count::one)
      : text_(text), feature_(std::move(feature)), count_(count) {}

  /// Outer ring first, then the holes (of the only polygon, with `Polygon_count::one`).
  std::vector<Geojson_ring> read() { return read_parts().front(); }

  /// The polygons, each its outer ring first, then its holes; never empty.
  std::vector<Geojson_polygon> read_parts() {
    const nlohmann::json document = parse();
    if (!document.is_object()) fail("a GeoJSON object", "", describe(document));
    const std::string type = type_of(document, "");
    if (type == "FeatureCollection") return read_collection(document);
    if (type != "Feature" && type != "Polygon" && type != "MultiPolygon")
      fail("a Polygon, MultiPolygon, Feature or FeatureCollection", "",
           "type '" + abbreviate_input(type) + "'");
    if (feature_.kind() == Feature_selection::Kind::index)
      throw Feature_selection_error(Feature_selection_error::Reason::not_a_collection, 0, 0,
                                    "a feature index (" + std::to_string(feature_.index()) +
                                        ") was given, but the GeoJSON document is a " + abbreviate_input(type) +
                                        ", not a FeatureCollection");
    if (feature_.kind() == Feature_selection::Kind::property) {
      if (type != "Feature")
        throw Feature_selection_error(Feature_selection_error::Reason::not_a_collection, 0, 0,
                                      "a property (" + sought() + ") was given to choose a feature, but the GeoJSON "
                                      "document is a " + abbreviate_input(type) + ", which has no properties");
      // A single Feature is a collection of one.
      const Json features = Json::array({document});
      select_by_property(features);
    }
    if (type == "Feature") return read_feature(document, "");
    return read_geometry(document, type, "");
  }

  /// What `read()` found beside the rings (Z dropped).
  const Outline_metadata& metadata() const { return metadata_; }

private:
  using Json = nlohmann::json;

  /// Iterates over the text for the SAX parser and records how far it has
  /// read: the SAX interface gives positions only with syntax errors, and
  /// this finds those of numbers and member names.
  class Reading_iterator {
  public:
    using iterator_category = std::forward_iterator_tag;
    using value_type = char;
    using difference_type = std::ptrdiff_t;
    using pointer = const char*;
    using reference = const char&;

    Reading_iterator(std::string_view text, std::size_t at, std::size_t* read) : text_(text), at_(at), read_(read) {}
    reference operator*() const { return text_[at_]; }
    Reading_iterator& operator++() {
      *read_ = ++at_;
      return *this;
    }
    Reading_iterator operator++(int) {
      Reading_iterator before = *this;
      ++*this;
      return before;
    }
    bool operator==(const Reading_iterator& other) const { return at_ == other.at_; }
    bool operator!=(const Reading_iterator& other) const { return at_ != other.at_; }

  private:
    std::string_view text_;
    std::size_t at_;
    std::size_t* read_;
  };

  /// A SAX handler that finds the first problem of the text in reading
  /// order: a syntax error, a number beyond the range of a double, a name
  /// repeated in an object. It builds nothing; the DOM parser reads the text
  /// once it has passed.
  class Document_checker : public nlohmann::json_sax<Json> {
  public:
    explicit Document_checker(std::string_view text) : text_(text) {}

    bool null() override { return value(); }
    bool boolean(bool) override { return value(); }
    bool number_integer(number_integer_t) override { return value(); }
    bool number_unsigned(number_unsigned_t) override { return value(); }
    bool number_float(number_float_t number, const string_t& raw) override {
      // nlohmann reads 1e-400 as 0; the other readers refuse it (from_chars).
      double ignored = 0;
      if (std::from_chars(raw.data(), raw.data() + raw.size(), ignored).ec == std::errc::result_out_of_range) {
        // The parser has read one character past the number (unless it ends the text).
        const std::size_t length = raw.size();
        std::size_t start = read_ >= length ? read_ - length : 0;
        if (read_ >= length + 1 && text_.substr(read_ - 1 - length, length) == raw) start = read_ - 1 - length;
        return problem(start, "a number within the range of a double, found '" + abbreviate_input(raw) + "'" +
                                  (number == 0 ? " (not zero, but it would be read as 0)" : ""));
      }
      return value();
    }
    bool string(string_t&) override { return value(); }
    bool binary(binary_t&) override { return value(); }
    bool start_object(std::size_t) override {
      frames_.push_back(Frame{false, 0, {}, {}});
      return true;
    }
    bool key(string_t& name) override {
      Frame& object = frames_.back();
      if (!object.names.insert(name).second) {
        // The parser has read the name's closing quote; its opening quote is
        // the previous '"' not escaped by an odd run of backslashes.
        std::size_t start = read_ >= 2 ? read_ - 2 : 0;
        for (; start > 0; --start) {
          if (text_[start] != '"') continue;
          std::size_t backslashes = 0;
          while (backslashes < start && text_[start - 1 - backslashes] == '\\') ++backslashes;
          if (backslashes % 2 == 0) break;
        }
        const std::string path = container_path();
        return problem(start, "each name once in an object (JSON leaves it undefined which of two counts, "
                              "RFC 8259 section 4), found '" + abbreviate_input(name) + "' a second time in " +
                                  (path.empty() ? std::string("the top-level object") : "the object at " + path));
      }
      object.name = name;
      return true;
    }
    bool end_object() override { return end_container(); }
    bool start_array(std::size_t) override {
      frames_.push_back(Frame{true, 0, {}, {}});
      return true;
    }
    bool end_array() override { return end_container(); }
    bool parse_error(std::size_t position, const std::string& last_token, const Json::exception& error) override {
      if (error.id == 406) {
        // A number beyond the range of a double; the position is just past it.
        const std::size_t length = last_token.size();
        return problem(position >= length ? position - length : 0,
                       "a number within the range of a double, found '" + abbreviate_input(last_token) + "'");
      }
      // Syntax errors: the position is the 1-based index of the offending byte.
      const std::string what = error.what();
      const std::size_t dash = what.find(" - ");
      std::string reason = dash == std::string::npos ? what : what.substr(dash + 3);
      return problem(position > 0 ? position - 1 : 0, "valid JSON: " + abbreviate_last_read(reason));
    }

    /// nlohmann's message quotes the token it last read, which may be a
    /// whole line of input: abbreviated.
    static std::string abbreviate_last_read(const std::string& reason) {
      const std::string opening = "last read: '";
      const std::size_t begin = reason.find(opening);
      if (begin == std::string::npos) return reason;
      const std::size_t first = begin + opening.size();
      std::size_t last = reason.rfind("'; expected ");
      if (last == std::string::npos || last < first) last = reason.size() - 1;
      if (last < first || reason[last] != '\'') return reason;
      return reason.substr(0, first) + abbreviate_input(std::string_view(reason).substr(first, last - first)) +
             reason.substr(last);
    }

    /// How far the parser has read (set by the Reading_iterator).
    std::size_t read_ = 0;
    std::optional<std::pair<std::size_t, std::string>> problem_;  ///< where, and what was expected

  private:
    struct Frame {
      bool array;
      std::size_t index;           ///< arrays: the element being read
      std::string name;            ///< objects: the member being read
      std::set<std::string> names;  ///< objects: the names so far
    };

    bool value() {
      if (!frames_.empty() && frames_.back().array) ++frames_.back().index;
      return true;
    }
    bool end_container() {
      frames_.pop_back();
      return value();
    }
    bool problem(std::size_t where, std::string expected) {
      problem_.emplace(where, std::move(expected));
      return false;
    }
    /// The JSON path of the innermost open container, as the structural errors write it.
    std::string container_path() const {
      std::string path;
      for (std::size_t k = 0; k + 1 < frames_.size(); ++k) {
        const Frame& parent = frames_[k];
        if (parent.array) path += "[" + std::to_string(parent.index) + "]";
        else path += (path.empty() ? "" : ".") + abbreviate_input(parent.name);
      }
      return path;
    }

    std::string_view text_;
    std::vector<Frame> frames_;
  };

  Json parse() const {
    check_utf8_encoding(text_);
    if (text_.find_first_not_of(" \t\n\r") == std::string_view::npos ||
        (has_utf8_byte_order_mark(text_) && text_.find_first_not_of(" \t\n\r", 3) == std::string_view::npos))
      fail_at(text_.size(), "a GeoJSON object, found empty input");
    Document_checker checker(text_);
    Json::sax_parse(Reading_iterator(text_, 0, &checker.read_), Reading_iterator(text_, text_.size(), &checker.read_),
                    &checker);
    if (checker.problem_) fail_at(checker.problem_->first, checker.problem_->second);
    return Json::parse(text_.begin(), text_.end());
  }

  std::vector<Geojson_polygon> read_collection(const Json& collection) {
    const Json& features = member(collection, "features", "");
    if (!features.is_array()) fail("an array", "features", describe(features));
    const std::size_t count = features.size();
    std::size_t index = 0;
    if (feature_.kind() == Feature_selection::Kind::index) {
      if (feature_.index() >= count)
        throw Feature_selection_error(Feature_selection_error::Reason::index_out_of_range, count, 0,
                                      "feature index " + std::to_string(feature_.index()) +
                                          " is out of range: the FeatureCollection has " + feature_count(count));
      index = feature_.index();
    } else if (feature_.kind() == Feature_selection::Kind::property) {
      index = select_by_property(features);
    } else if (count == 0) {
      fail("a FeatureCollection with a feature", "features", "an empty array");
    } else if (count > 1) {
      throw Feature_selection_error(Feature_selection_error::Reason::none_given, count, 0,
                                    "the FeatureCollection has " + feature_count(count) +
                                        "; choose the one to read by its index (0 to " + std::to_string(count - 1) +
                                        ") or by a property");
    }
    const std::string path = "features[" + std::to_string(index) + "]";
    const Json& feature = features[index];
    if (!feature.is_object()) fail("a Feature object", path, describe(feature));
    const std::string type = type_of(feature, path);
    if (type != "Feature") fail("a Feature", path, "type '" + abbreviate_input(type) + "'");
    return read_feature(feature, path);
  }

  /// "name = 'Italy'", as messages show the selection.
  std::string sought() const {
    return abbreviate_input(feature_.key()) + " = '" + abbreviate_input(feature_.value()) + "'";
  }

  /// The property `key` of `feature` as the selection compares it (the text
  /// of a string, the JSON text of anything else); none when it has none.
  static std::optional<std::string> property_text(const Json& feature, const std::string& key) {
    if (!feature.is_object()) return std::nullopt;
    const auto properties = feature.find("properties");
    if (properties == feature.end() || !properties->is_object()) return std::nullopt;
    const auto value = properties->find(key);
    if (value == properties->end()) return std::nullopt;
    return value->is_string() ? value->get<std::string>() : value->dump();
  }

  /// Texts seen, the first few in order: "'E', 'F' and 3 more".
  struct Distinct_texts {
    std::set<std::string> all;
    std::vector<std::string> first;
    void add(const std::string& text) {
      if (all.insert(text).second && first.size() < 5) first.push_back(text);
    }
    std::string listed() const {
      std::string list;
      for (std::size_t k = 0; k < first.size(); ++k) list += (k ? ", '" : "'") + abbreviate_input(first[k]) + "'";
      if (all.size() > first.size()) list += " and " + std::to_string(all.size() - first.size()) + " more";
      return list;
    }
  };

  /// The index of the one feature of `features` with the property sought.
  std::size_t select_by_property(const Json& features) const {
    const std::size_t count = features.size();
    std::vector<std::size_t> matches;
    Distinct_texts values;  // a few are shown when none matches
    for (std::size_t k = 0; k < count; ++k) {
      const auto text = property_text(features[k], feature_.key());
      if (!text) continue;
      if (*text == feature_.value()) matches.push_back(k);
      values.add(*text);
    }
    if (matches.size() == 1) return matches.front();
    if (matches.empty()) {
      std::string message = "no feature has the property " + sought() + " (0 of " + std::to_string(count) + " match)";
      if (count == 0) {
        message += ": the FeatureCollection has no features";
      } else if (!values.all.empty()) {
        message += "; the values of " + abbreviate_input(feature_.key()) + " are " + values.listed();
      } else {
        // No feature has the key: show the keys there are.
        Distinct_texts keys;
        for (const Json& feature : features) {
          if (!feature.is_object()) continue;
          const auto properties = feature.find("properties");
          if (properties == feature.end() || !properties->is_object()) continue;
          for (const auto& item : properties->items()) keys.add(item.key());
        }
        message += keys.all.empty() ? "; the features have no properties"
                                    : "; no feature has a property '" + abbreviate_input(feature_.key()) +
                                          "', the properties are " + keys.listed();
      }
      throw Feature_selection_error(Feature_selection_error::Reason::no_match, count, 0, message);
    }
    std::string indices;
    for (std::size_t k = 0; k < matches.size() && k < 5; ++k) indices += (k ? ", " : "") + std::to_string(matches[k]);
    if (matches.size() > 5) indices += ", ...";
    throw Feature_selection_error(Feature_selection_error::Reason::several_matches, count, matches.size(),
                                  std::to_string(matches.size()) + " of the " + feature_count(count) +
                                      " have the property " + sought() + " (features " + indices +
                                      "); choose by a property whose value is unique, or by index");
  }

  std::vector<Geojson_polygon> read_feature(const Json& feature, const std::string& path) {
    const std::string geometry_path = join(path, "geometry");
    const Json& geometry = member(feature, "geometry", path);
    if (geometry.is_null())
      fail("a Polygon or MultiPolygon geometry", geometry_path, "null (a Feature without geometry)");
    if (!geometry.is_object()) fail("a geometry object", geometry_path, describe(geometry));
    const std::string type = type_of(geometry, geometry_path);
    if (type != "Polygon" && type != "MultiPolygon")
      fail("a Polygon or MultiPolygon geometry", geometry_path, "type '" + abbreviate_input(type) + "'");
    return read_geometry(geometry, type, geometry_path);
  }

  std::vector<Geojson_polygon> read_geometry(const Json& geometry, const std::string& type,
                                             const std::string& path) {
    const std::string coordinates_path = join(path, "coordinates");
    const Json& coordinates = member(geometry, "coordinates", path);
    if (type == "Polygon") return {read_rings(coordinates, coordinates_path)};
    if (!coordinates.is_array())
      fail("an array of polygons", coordinates_path, describe(coordinates));
    const bool one = count_ == Polygon_count::one;
    if (coordinates.empty())
      fail(one ? "a MultiPolygon with one polygon" : "a MultiPolygon with at least one polygon", coordinates_path,
           "an empty array");
    if (one && coordinates.size() > 1)
      fail("a MultiPolygon with one polygon", coordinates_path,
           std::to_string(coordinates.size()) + " polygons (pass the one to morph)");
    std::vector<Geojson_polygon> parts;
    for (std::size_t k = 0; k < coordinates.size(); ++k)
      parts.push_back(read_rings(coordinates[k], coordinates_path + "[" + std::to_string(k) + "]"));
    return parts;
  }

  std::vector<Geojson_ring> read_rings(const Json& rings, const std::string& path) {
    if (!rings.is_array()) fail("an array of linear rings", path, describe(rings));
    if (rings.empty()) fail("a polygon with at least one linear ring", path, "an empty array");
    first_position_.reset();
    std::vector<Geojson_ring> result;
    for (std::size_t i = 0; i < rings.size(); ++i)
      result.push_back(read_ring(rings[i], path + "[" + std::to_string(i) + "]"));
    return result;
  }

  Geojson_ring read_ring(const Json& ring, const std::string& path) {
    if (!ring.is_array()) fail("a linear ring (an array of positions)", path, describe(ring));
    if (ring.empty()) fail("a linear ring with positions", path, "an empty array");
    Geojson_ring result;
    for (std::size_t k = 0; k < ring.size(); ++k)
      result.push_back(read_position(ring[k], path + "[" + std::to_string(k) + "]"));
    if (result.front() != result.back()) {
      const auto position = [](const std::array<double, 2>& p) {
        return "[" + format_number(p[0]) + ", " + format_number(p[1]) + "]";
      };
      throw Parse_error("the linear ring at " + path + " is not closed: its first position is " +
                            position(result.front()) + " and its last " + position(result.back()) +
                            "; RFC 7946 section 3.1.6 requires the last position of a ring to repeat the "
                            "first; add " + position(result.front()) + " at its end",
                        1, 1);
    }
    return result;
  }

  /// x and y of a position; a Z (and any further number) is checked and dropped.
  std::array<double, 2> read_position(const Json& position, const std::string& path) {
    if (!position.is_array()) fail("a position [x, y]", path, describe(position));
    const std::size_t size = position.size();
    if (size < 2) fail("a position [x, y]", path, position.empty() ? "an empty array" : "1 value");
    if (!first_position_) {
      first_position_.emplace(size, path);
    } else if (size != first_position_->first) {
      const std::size_t first = first_position_->first;
      fail(std::to_string(first) + " values (as in the polygon's first position, " + first_position_->second +
               ": a ring does not mix 2D and 3D positions)",
           path, std::to_string(size) + " values");
    }
    std::array<double, 2> point{};
    for (std::size_t j = 0; j < size; ++j) {
      const Json& value = position[j];
      if (!value.is_number())
        fail("a number", path + "[" + std::to_string(j) + "]", describe(value));
      if (j < 2) point[j] = value.get<double>();
    }
    if (size > 2) metadata_.had_z = true;
    return point;
  }

  static const Json& member(const Json& object, const char* name, const std::string& path) {
    const auto it = object.find(name);
    if (it == object.end()) fail(std::string("a member '") + name + "'", path, "");
    return *it;
  }

  static std::string type_of(const Json& object, const std::string& path) {
    const Json& type = member(object, "type", path);
    if (!type.is_string()) fail("a string", join(path, "type"), describe(type));
    return type.get<std::string>();
  }

  static std::string join(const std::string& path, const char* name) {
    return path.empty() ? std::string(name) : path + "." + name;
  }

  static std::string feature_count(std::size_t count) {
    if (count == 0) return "no features";
    return std::to_string(count) + (count == 1 ? " feature" : " features");
  }

  static std::string describe(const Json& value) {
    switch (value.type()) {
      case Json::value_t::object: return "an object";
      case Json::value_t::array: return "an array";
      case Json::value_t::string: return "a string";
      case Json::value_t::boolean: return "a boolean";
      case Json::value_t::null: return "null";
      default: return "a number";
    }
  }

  /// A structural error: `expected` at the JSON `path`, having `found`.
  [[noreturn]] static void fail(const std::string& expected, const std::string& path,
                                const std::string& found) {
    std::string message = "expected " + expected + " at " + (path.empty() ? "the top level" : path);
    if (!found.empty()) message += ", found " + found;
    throw Parse_error(message, 1, 1);
  }

  [[noreturn]] void fail_at(std::size_t where, const std::string& expected) const {
    const auto [line, column] = position_of(where);
    throw Parse_error("expected " + expected, line, column);
  }

  std::pair<std::size_t, std::size_t> position_of(std::size_t where) const {
    return utf8_line_and_column(text_, where);
  }

  std::string_view text_;
  Feature_selection feature_;
  Polygon_count count_;
  Outline_metadata metadata_;
  /// The number of values of the current polygon's first position, and its path.
  std::optional<std::pair<std::size_t, std::string>> first_position_;
};

}  // namespace internal

/// Reads the GeoJSON text `text` (see the file comment for what is accepted);
/// `feature` selects a feature of a FeatureCollection. With `metadata`,
/// stores there whether Z coordinates were dropped. Throws `Parse_error`,
/// `Invalid_outline_error` (holes) or `Feature_selection_error` (the
/// selection). The result is not validated: pass it to `check_outline()`.
template <class Kernel>
CGAL::Polygon_2<Kernel> read_geojson_polygon(std::string_view text, const Feature_selection& feature,
                                             Outline_metadata* metadata = nullptr) {
  internal::Geojson_polygon_reader reader(text, feature);
  CGAL::Polygon_2<Kernel> polygon = internal::polygon_from_rings<Kernel>(reader.read());
  if (metadata) *metadata = reader.metadata();
  return polygon;
}

/// As above, with the feature by index (or none).
template <class Kernel>
CGAL::Polygon_2<Kernel> read_geojson_polygon(std::string_view text,
                                             std::optional<std::size_t> feature = std::nullopt) {
  return read_geojson_polygon<Kernel>(text, Feature_selection::from_index(feature));
}

/// Reads a GeoJSON polygon from the file at `path`. Throws `Error` when the
/// file cannot be read, and as `read_geojson_polygon` otherwise.
template <class Kernel>
CGAL::Polygon_2<Kernel> read_geojson_polygon_file(const std::string& path, const Feature_selection& feature,
                                                  Outline_metadata* metadata = nullptr) {
  return read_geojson_polygon<Kernel>(internal::read_text_file(path), feature, metadata);
}

/// As above, with the feature by index (or none).
template <class Kernel>
CGAL::Polygon_2<Kernel> read_geojson_polygon_file(
    const std::string& path, std::optional<std::size_t> feature = std::nullopt) {
  return read_geojson_polygon_file<Kernel>(path, Feature_selection::from_index(feature));
}

}  // namespace fuzzymorph

#endif  // FUZZYMORPH_IO_READ_GEOJSON_POLYGON_H
