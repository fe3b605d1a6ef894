// feature_selection: which feature of a GeoJSON FeatureCollection to read
// (`read_geojson_polygon`), apart from the reader, so that code which only
// parses options need not compile the JSON reader.
#ifndef FUZZYMORPH_IO_FEATURE_SELECTION_H
#define FUZZYMORPH_IO_FEATURE_SELECTION_H

#include <cstddef>
#include <optional>
#include <string>
#include <utility>

namespace fuzzymorph {

/// Which feature of a GeoJSON FeatureCollection to read: none (the collection
/// must hold one), the one at a 0-based index, or the one whose property
/// `key` has `value` (compared as read_geojson_polygon.h says).
class Feature_selection {
public:
  enum class Kind { none, index, property };

  /// No selection.
  Feature_selection() = default;
  static Feature_selection by_index(std::size_t index) {
    Feature_selection selection;
    selection.kind_ = Kind::index;
    selection.index_ = index;
    return selection;
  }
  static Feature_selection by_property(std::string key, std::string value) {
    Feature_selection selection;
    selection.kind_ = Kind::property;
    selection.key_ = std::move(key);
    selection.value_ = std::move(value);
    return selection;
  }
  /// By index when `index` is given, otherwise none (the older signatures' form).
  static Feature_selection from_index(std::optional<std::size_t> index) {
    return index ? by_index(*index) : Feature_selection();
  }

  Kind kind() const { return kind_; }
  std::size_t index() const { return index_; }        ///< for `Kind::index`
  const std::string& key() const { return key_; }     ///< for `Kind::property`
  const std::string& value() const { return value_; }  ///< for `Kind::property`

private:
  Kind kind_ = Kind::none;
  std::size_t index_ = 0;
  std::string key_, value_;
};

}  // namespace fuzzymorph

#endif  // FUZZYMORPH_IO_FEATURE_SELECTION_H
