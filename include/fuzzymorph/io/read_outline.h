// read_outline: an outline in any input format fuzzymorph reads, chosen by
// the caller or by the file's extension.
//
// | format     | extension           | reader                  |
// | ---------- | ------------------- | ----------------------- |
// | wkt        | .wkt                | read_wkt_polygon        |
// | geojson    | .geojson, .json     | read_geojson_polygon    |
// | svg        | .svg                | first <path d> of an SVG document |
// | svg_path   | .svgpath            | bare SVG path data      |
#ifndef FUZZYMORPH_IO_READ_OUTLINE_H
#define FUZZYMORPH_IO_READ_OUTLINE_H

#include <fuzzymorph/exceptions.h>
#include <fuzzymorph/io/internal/ring_input.h>
#include <fuzzymorph/io/read_geojson_polygon.h>
#include <fuzzymorph/io/read_svg_path_polygon.h>
#include <fuzzymorph/io/read_wkt_polygon.h>

#include <CGAL/Polygon_2.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>
#include <string_view>

namespace fuzzymorph {

enum class Outline_format { wkt, geojson, svg, svg_path };

/// The format named `name` ("wkt", "geojson", "svg", "svgpath"); throws
/// `Invalid_argument_error` for any other name.
inline Outline_format outline_format_named(const std::string& name) {
  if (name == "wkt") return Outline_format::wkt;
  if (name == "geojson" || name == "json") return Outline_format::geojson;
  if (name == "svg") return Outline_format::svg;
  if (name == "svgpath") return Outline_format::svg_path;
  throw Invalid_argument_error("unknown input format '" + name + "' (expected wkt, geojson, svg or svgpath)");
}

/// The format of a file by its extension; throws `Invalid_argument_error`
/// when the extension is not one of the table's.
inline Outline_format outline_format_of(const std::string& path) {
  std::string extension = std::filesystem::path(path).extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (extension == ".wkt") return Outline_format::wkt;
  if (extension == ".geojson" || extension == ".json") return Outline_format::geojson;
  if (extension == ".svg") return Outline_format::svg;
  if (extension == ".svgpath") return Outline_format::svg_path;
  throw Invalid_argument_error("cannot tell the format of '" + path +
                               "' from its extension (.wkt, .geojson, .json, .svg, .svgpath); name it");
}

/// Reads an outline from `text` in `format`. `feature` selects a feature of
/// a GeoJSON FeatureCollection (ignored otherwise). With `metadata`, stores
/// there what the reader found beside the outline (Z or M dropped, an EWKT
/// SRID; nothing for SVG).
template <class K>
CGAL::Polygon_2<K> read_outline(std::string_view text, Outline_format format, const Feature_selection& feature,
                                Outline_metadata* metadata = nullptr) {
  Outline_metadata found;
  CGAL::Polygon_2<K> polygon;
  switch (format) {
    case Outline_format::wkt: polygon = read_wkt_polygon<K>(text, &found); break;
    case Outline_format::geojson: polygon = read_geojson_polygon<K>(text, feature, &found); break;
    case Outline_format::svg: polygon = read_svg_polygon<K>(text); break;
    case Outline_format::svg_path: polygon = read_svg_path_polygon<K>(text); break;
    default: throw Invalid_argument_error("unknown outline format");
  }
  if (metadata) *metadata = found;
  return polygon;
}

/// As above, with the feature by index (or none).
template <class K>
CGAL::Polygon_2<K> read_outline(std::string_view text, Outline_format format,
                                std::optional<std::size_t> feature = std::nullopt) {
  return read_outline<K>(text, format, Feature_selection::from_index(feature));
}

/// Reads the outline in the file at `path`, in `format` or, without one, in
/// the format its extension names.
template <class K>
CGAL::Polygon_2<K> read_outline_file(const std::string& path, std::optional<Outline_format> format,
                                     const Feature_selection& feature, Outline_metadata* metadata = nullptr) {
  const std::string text = internal::read_text_file(path);  // a missing file is reported before its extension
  return read_outline<K>(text, format ? *format : outline_format_of(path), feature, metadata);
}

/// As above, with the feature by index (or none).
template <class K>
CGAL::Polygon_2<K> read_outline_file(const std::string& path, std::optional<Outline_format> format = std::nullopt,
                                     std::optional<std::size_t> feature = std::nullopt) {
  return read_outline_file<K>(path, format, Feature_selection::from_index(feature));
}

}  // namespace fuzzymorph

#endif  // FUZZYMORPH_IO_READ_OUTLINE_H
