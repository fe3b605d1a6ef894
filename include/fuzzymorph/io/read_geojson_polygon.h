// read_geojson_polygon: a GeoJSON (RFC 7946) polygon into a CGAL::Polygon_2.
//
// Accepted documents:
// - a `Polygon` geometry object;
// - a `MultiPolygon` geometry object with exactly one polygon;
// - a `Feature` whose geometry is one of the two above;
// - a `FeatureCollection`: with a feature index, that feature (0-based);
//   without one, the collection must hold exactly one feature.
// Only the selected feature is examined, so the other features of a
// collection may be of any kind. Members other than `type`, `features`,
// `geometry` and `coordinates` (`properties`, `bbox`, `id`, ...) are ignored.
//
// Positions must be `[x, y]`: two numbers, read as the nearest double (a
// third coordinate is rejected). The outer ring comes first; further rings are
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
// - `Invalid_argument_error` when the feature index is out of range, is given
//   for a document that is not a FeatureCollection, or is missing for a
//   collection of several features.
//
// Kernel requirements: `K::Point_2` constructible from two doubles.
// Depends on nlohmann-json 3.
#ifndef FUZZYMORPH_IO_READ_GEOJSON_POLYGON_H
#define FUZZYMORPH_IO_READ_GEOJSON_POLYGON_H

#include <fuzzymorph/exceptions.h>
#include <fuzzymorph/internal/format_number.h>
#include <fuzzymorph/io/internal/ring_input.h>

#include <CGAL/Polygon_2.h>

#include <nlohmann/json.hpp>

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
namespace internal {

/// A ring as read: the positions exactly as written, closing point included.
using Geojson_ring = Plain_ring;

class Geojson_polygon_reader {
public:
  Geojson_polygon_reader(std::string_view text, std::optional<std::size_t> feature)
      : text_(text), feature_(feature) {}

  /// Outer ring first, then the holes.
  std::vector<Geojson_ring> read() {
    const nlohmann::json document = parse();
    if (!document.is_object()) fail("a GeoJSON object", "", describe(document));
    const std::string type = type_of(document, "");
    if (type == "FeatureCollection") return read_collection(document);
    if (type != "Feature" && type != "Polygon" && type != "MultiPolygon")
      fail("a Polygon, MultiPolygon, Feature or FeatureCollection", "",
           "type '" + abbreviate_input(type) + "'");
    if (feature_)
      throw Invalid_argument_error("a feature index (" + std::to_string(*feature_) +
                                   ") was given, but the GeoJSON document is a " + abbreviate_input(type) +
                                   ", not a FeatureCollection");
    if (type == "Feature") return read_feature(document, "");
    return read_geometry(document, type, "");
  }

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

  std::vector<Geojson_ring> read_collection(const Json& collection) const {
    const Json& features = member(collection, "features", "");
    if (!features.is_array()) fail("an array", "features", describe(features));
    const std::size_t count = features.size();
    std::size_t index = 0;
    if (feature_) {
      if (*feature_ >= count)
        throw Invalid_argument_error("feature index " + std::to_string(*feature_) +
                                     " is out of range: the FeatureCollection has " +
                                     feature_count(count));
      index = *feature_;
    } else if (count == 0) {
      fail("a FeatureCollection with a feature", "features", "an empty array");
    } else if (count > 1) {
      throw Invalid_argument_error("the FeatureCollection has " + feature_count(count) +
                                   "; pass a feature index (0 to " + std::to_string(count - 1) +
                                   ") to choose the one to read");
    }
    const std::string path = "features[" + std::to_string(index) + "]";
    const Json& feature = features[index];
    if (!feature.is_object()) fail("a Feature object", path, describe(feature));
    const std::string type = type_of(feature, path);
    if (type != "Feature") fail("a Feature", path, "type '" + abbreviate_input(type) + "'");
    return read_feature(feature, path);
  }

  std::vector<Geojson_ring> read_feature(const Json& feature, const std::string& path) const {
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

  std::vector<Geojson_ring> read_geometry(const Json& geometry, const std::string& type,
                                          const std::string& path) const {
    const std::string coordinates_path = join(path, "coordinates");
    const Json& coordinates = member(geometry, "coordinates", path);
    if (type == "Polygon") return read_rings(coordinates, coordinates_path);
    if (!coordinates.is_array())
      fail("an array of polygons", coordinates_path, describe(coordinates));
    if (coordinates.empty())
      fail("a MultiPolygon with one polygon", coordinates_path, "an empty array");
    if (coordinates.size() > 1)
      fail("a MultiPolygon with one polygon", coordinates_path,
           std::to_string(coordinates.size()) + " polygons (pass the one to morph)");
    return read_rings(coordinates[0], coordinates_path + "[0]");
  }

  std::vector<Geojson_ring> read_rings(const Json& rings, const std::string& path) const {
    if (!rings.is_array()) fail("an array of linear rings", path, describe(rings));
    if (rings.empty()) fail("a polygon with at least one linear ring", path, "an empty array");
    std::vector<Geojson_ring> result;
    for (std::size_t i = 0; i < rings.size(); ++i)
      result.push_back(read_ring(rings[i], path + "[" + std::to_string(i) + "]"));
    return result;
  }

  Geojson_ring read_ring(const Json& ring, const std::string& path) const {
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

  std::array<double, 2> read_position(const Json& position, const std::string& path) const {
    if (!position.is_array()) fail("a position [x, y]", path, describe(position));
    if (position.size() > 2)
      fail("2D coordinates", path,
           std::to_string(position.size()) + " values (a third coordinate is not supported)");
    if (position.size() < 2)
      fail("a position [x, y]", path, position.empty() ? "an empty array" : "1 value");
    std::array<double, 2> point{};
    for (std::size_t j = 0; j < 2; ++j) {
      const Json& value = position[j];
      if (!value.is_number())
        fail("a number", path + "[" + std::to_string(j) + "]", describe(value));
      point[j] = value.get<double>();
    }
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
  std::optional<std::size_t> feature_;
};

}  // namespace internal

/// Reads the GeoJSON text `text` (see the file comment for what is accepted);
/// `feature` selects a feature of a FeatureCollection. Throws `Parse_error`,
/// `Invalid_outline_error` (holes) or `Invalid_argument_error` (feature
/// index). The result is not validated: pass it to `check_outline()`.
template <class Kernel>
CGAL::Polygon_2<Kernel> read_geojson_polygon(std::string_view text,
                                             std::optional<std::size_t> feature = std::nullopt) {
  return internal::polygon_from_rings<Kernel>(internal::Geojson_polygon_reader(text, feature).read());
}

/// Reads a GeoJSON polygon from the file at `path`. Throws `Error` when the
/// file cannot be read, and as `read_geojson_polygon` otherwise.
template <class Kernel>
CGAL::Polygon_2<Kernel> read_geojson_polygon_file(
    const std::string& path, std::optional<std::size_t> feature = std::nullopt) {
  return read_geojson_polygon<Kernel>(internal::read_text_file(path), feature);
}

}  // namespace fuzzymorph

#endif  // FUZZYMORPH_IO_READ_GEOJSON_POLYGON_H
