// read_multipolygon_outline: an outline with holes and several parts in any
// input format fuzzymorph reads, chosen by the caller or by the file's
// extension (the table of read_outline.h).
//
// | format     | reader                                         |
// | ---------- | ---------------------------------------------- |
// | wkt        | read_wkt_multipolygon                          |
// | geojson    | read_geojson_multipolygon (`feature` applies)  |
// | svg        | read_svg_multipolygon (`fill_rule` or the document's) |
// | svg_path   | read_svg_path_multipolygon (`fill_rule`, nonzero by default) |
//
// Every result is valid by check_multipolygon (OGC Simple Features) and
// oriented: outer rings counter-clockwise, holes clockwise. A single polygon
// is a multipolygon of one part without holes.
#ifndef FUZZYMORPH_IO_READ_MULTIPOLYGON_OUTLINE_H
#define FUZZYMORPH_IO_READ_MULTIPOLYGON_OUTLINE_H

#include <fuzzymorph/curve/flatten_curve.h>
#include <fuzzymorph/exceptions.h>
#include <fuzzymorph/io/internal/ring_input.h>
#include <fuzzymorph/io/read_geojson_multipolygon.h>
#include <fuzzymorph/io/read_outline.h>
#include <fuzzymorph/io/read_svg_path_multipolygon.h>
#include <fuzzymorph/io/read_wkt_multipolygon.h>
#include <fuzzymorph/polygon/Multipolygon_with_holes_2.h>

#include <optional>
#include <string>
#include <string_view>

namespace fuzzymorph {

/// Reads a multipolygon from `text` in `format`. `feature` selects a feature
/// of a GeoJSON FeatureCollection (ignored otherwise); `fill_rule` decides
/// the holes of SVG paths (ignored otherwise); `flattening` how curved SVG
/// subpaths become rings. With `metadata`, stores there what the reader found
/// beside the outline (Z or M dropped, an EWKT SRID; nothing for SVG).
template <class K>
Multipolygon_with_holes_2<K> read_multipolygon_outline(std::string_view text, Outline_format format,
                                                       const Feature_selection& feature = Feature_selection(),
                                                       Outline_metadata* metadata = nullptr,
                                                       std::optional<Fill_rule> fill_rule = std::nullopt,
                                                       const Flattening_options& flattening = {}) {
  Outline_metadata found;
  Multipolygon_with_holes_2<K> multipolygon;
  switch (format) {
    case Outline_format::wkt: multipolygon = read_wkt_multipolygon<K>(text, &found); break;
    case Outline_format::geojson: multipolygon = read_geojson_multipolygon<K>(text, feature, &found); break;
    case Outline_format::svg: multipolygon = read_svg_multipolygon<K>(text, fill_rule, flattening); break;
    case Outline_format::svg_path:
      multipolygon = read_svg_path_multipolygon<K>(text, fill_rule.value_or(Fill_rule::nonzero), flattening);
      break;
    default: throw Invalid_argument_error("unknown outline format");
  }
  if (metadata) *metadata = found;
  return multipolygon;
}

/// Reads the multipolygon in the file at `path`, in `format` or, without
/// one, in the format its extension names; the other arguments as above.
template <class K>
Multipolygon_with_holes_2<K> read_multipolygon_outline_file(const std::string& path,
                                                            std::optional<Outline_format> format = std::nullopt,
                                                            const Feature_selection& feature = Feature_selection(),
                                                            Outline_metadata* metadata = nullptr,
                                                            std::optional<Fill_rule> fill_rule = std::nullopt,
                                                            const Flattening_options& flattening = {}) {
  const std::string text = internal::read_text_file(path);  // a missing file is reported before its extension
  return read_multipolygon_outline<K>(text, format ? *format : outline_format_of(path), feature, metadata, fill_rule,
                                      flattening);
}

}  // namespace fuzzymorph

#endif  // FUZZYMORPH_IO_READ_MULTIPOLYGON_OUTLINE_H
