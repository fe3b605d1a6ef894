// Writing the frames of a multipolygon morph (outlines with holes and several
// parts): WKT lines (POLYGON with its holes where a frame has one part,
// MULTIPOLYGON where it has several), a GeoJSON FeatureCollection (Polygon or
// MultiPolygon), an SVG filmstrip and an animated SVG, both drawn with
// fill-rule="evenodd" so that holes show.
//
// A frame is `Multipolygon_frame_points`: for each part its outer ring, then
// its holes, each ring's points without the closing repeat, y up.
#ifndef FUZZYMORPH_IO_WRITE_MULTIPOLYGON_FRAMES_H
#define FUZZYMORPH_IO_WRITE_MULTIPOLYGON_FRAMES_H

#include <fuzzymorph/exceptions.h>
#include <fuzzymorph/io/write_frames.h>
#include <fuzzymorph/polygon/Multipolygon_with_holes_2.h>

#include <nlohmann/json.hpp>

#include <array>
#include <cstdio>
#include <string>
#include <vector>

namespace fuzzymorph {

/// For each part its outer ring, then its holes (as in
/// Multipolygon_morpher_2.h, which defines the same type).
using Multipolygon_frame_points = std::vector<std::vector<std::vector<std::array<double, 2>>>>;

/// The rings of a multipolygon, in double.
template <class K, class C>
Multipolygon_frame_points multipolygon_frame_points(const Multipolygon_with_holes_2<K, C>& multipolygon) {
  Multipolygon_frame_points frame;
  for (const auto& part : multipolygon.polygons_with_holes()) {
    std::vector<Frame_points> rings{frame_points(part.outer_boundary())};
    for (auto h = part.holes_begin(); h != part.holes_end(); ++h) rings.push_back(frame_points(*h));
    frame.push_back(std::move(rings));
  }
  return frame;
}

namespace internal {

inline void check_multipolygon_frame(const Multipolygon_frame_points& frame, const char* writer) {
  if (frame.empty()) throw Invalid_argument_error(std::string(writer) + ": a frame has no parts");
  for (const auto& part : frame) {
    if (part.empty()) throw Invalid_argument_error(std::string(writer) + ": a part has no outer ring");
    for (const Frame_points& ring : part)
      if (ring.empty()) throw Invalid_argument_error(std::string(writer) + ": a ring has no points");
  }
}

inline void append_wkt_ring(std::string& out, const Frame_points& ring, const Frame_text_options& options) {
  out += '(';
  for (std::size_t k = 0; k <= ring.size(); ++k) {
    const auto& p = ring[k % ring.size()];
    append_number(out, rounded_to_digits(p[0], options.significant_digits));
    out += ' ';
    append_number(out, rounded_to_digits(p[1], options.significant_digits));
    if (k < ring.size()) out += ", ";
  }
  out += ')';
}

inline void append_wkt_part(std::string& out, const std::vector<Frame_points>& part, const Frame_text_options& options) {
  out += '(';
  for (std::size_t r = 0; r < part.size(); ++r) {
    if (r) out += ", ";
    append_wkt_ring(out, part[r], options);
  }
  out += ')';
}

}  // namespace internal

/// One WKT geometry per line: `POLYGON ((shell), (hole), ...)` for a frame
/// of one part, `MULTIPOLYGON (((...)), ((...)))` for several (EWKT with an
/// SRID).
inline std::string write_wkt_multipolygon_frames(const std::vector<Multipolygon_frame_points>& frames,
                                                 const Frame_text_options& options = {}) {
  std::string out;
  const std::string srid = options.srid ? "SRID=" + std::to_string(*options.srid) + ";" : "";
  for (const Multipolygon_frame_points& frame : frames) {
    internal::check_multipolygon_frame(frame, "write_wkt_multipolygon_frames");
    out += srid;
    if (frame.size() == 1) {
      out += "POLYGON ";
      internal::append_wkt_part(out, frame.front(), options);
    } else {
      out += "MULTIPOLYGON (";
      for (std::size_t k = 0; k < frame.size(); ++k) {
        if (k) out += ", ";
        internal::append_wkt_part(out, frame[k], options);
      }
      out += ')';
    }
    out += '\n';
  }
  return out;
}

/// A FeatureCollection with one Feature per frame (Polygon for one part,
/// MultiPolygon for several; properties `frame` and `t`).
inline std::string write_geojson_multipolygon_frames(const std::vector<Multipolygon_frame_points>& frames,
                                                     const std::vector<double>& ts,
                                                     const Frame_text_options& options = {}) {
  if (frames.size() != ts.size()) throw Invalid_argument_error("write_geojson_multipolygon_frames: one t per frame");
  const auto number = [&](double v) { return internal::rounded_to_digits(v, options.significant_digits); };
  const auto part_json = [&](const std::vector<Frame_points>& part) {
    nlohmann::json rings = nlohmann::json::array();
    for (const Frame_points& ring : part) {
      nlohmann::json points = nlohmann::json::array();
      for (const auto& p : ring) points.push_back({number(p[0]), number(p[1])});
      points.push_back({number(ring.front()[0]), number(ring.front()[1])});
      rings.push_back(std::move(points));
    }
    return rings;
  };
  nlohmann::json features = nlohmann::json::array();
  for (std::size_t k = 0; k < frames.size(); ++k) {
    internal::check_multipolygon_frame(frames[k], "write_geojson_multipolygon_frames");
    nlohmann::json geometry;
    if (frames[k].size() == 1) {
      geometry = {{"type", "Polygon"}, {"coordinates", part_json(frames[k].front())}};
    } else {
      nlohmann::json parts = nlohmann::json::array();
      for (const auto& part : frames[k]) parts.push_back(part_json(part));
      geometry = {{"type", "MultiPolygon"}, {"coordinates", parts}};
    }
    features.push_back({{"type", "Feature"}, {"properties", {{"frame", k}, {"t", ts[k]}}}, {"geometry", geometry}});
  }
  nlohmann::json collection = {{"type", "FeatureCollection"}, {"features", features}};
  if (options.srid)
    collection["crs"] = {{"type", "name"},
                         {"properties", {{"name", "urn:ogc:def:crs:EPSG::" + std::to_string(*options.srid)}}}};
  return collection.dump() + "\n";
}

namespace internal {

inline std::vector<const Frame_points*> all_rings(const std::vector<const Multipolygon_frame_points*>& frames) {
  std::vector<const Frame_points*> rings;
  for (const Multipolygon_frame_points* frame : frames)
    for (const auto& part : *frame)
      for (const Frame_points& ring : part) rings.push_back(&ring);
  return rings;
}

/// Every ring of `frame` as subpaths of one SVG path, shifted by `dx`.
inline std::string multipolygon_path(const Svg_viewport& view, const Multipolygon_frame_points& frame, double dx = 0) {
  std::string out;
  for (const auto& part : frame)
    for (const Frame_points& ring : part) {
      if (!out.empty()) out += ' ';
      out += 'M';
      for (std::size_t k = 0; k < ring.size(); ++k) out += (k ? " L" : "") + view.point(ring[k], dx);
      out += " Z";
    }
  return out;
}

}  // namespace internal

/// A static filmstrip, as write_svg_filmstrip: each frame over faint
/// outlines of the source and the target, holes drawn as holes (evenodd).
inline std::string write_svg_multipolygon_filmstrip(const std::vector<Multipolygon_frame_points>& frames,
                                                    const Multipolygon_frame_points& source,
                                                    const Multipolygon_frame_points& target,
                                                    const std::vector<double>& ts, const Svg_style& style = {}) {
  if (frames.empty() || frames.size() != ts.size())
    throw Invalid_argument_error("write_svg_multipolygon_filmstrip: frames and one t per frame needed");
  std::vector<const Multipolygon_frame_points*> all{&source, &target};
  for (const auto& f : frames) all.push_back(&f);
  for (const auto* f : all) internal::check_multipolygon_frame(*f, "write_svg_multipolygon_filmstrip");
  const internal::Svg_viewport view(internal::all_rings(all), style.cell_size);
  const double cell = style.cell_size;
  std::string out = internal::svg_header(cell * static_cast<double>(frames.size()), cell + 24);
  double dx = 0;
  for (std::size_t k = 0; k < frames.size(); ++k, dx += cell) {
    out += "<g class=\"frame\">\n";
    out += "<path d=\"" + internal::multipolygon_path(view, source, dx) + "\" fill=\"none\" stroke=\"" +
           style.source_color + "\" stroke-opacity=\"0.35\"/>\n";
    out += "<path d=\"" + internal::multipolygon_path(view, target, dx) + "\" fill=\"none\" stroke=\"" +
           style.target_color + "\" stroke-opacity=\"0.35\"/>\n";
    out += "<path d=\"" + internal::multipolygon_path(view, frames[k], dx) + "\" fill=\"" + style.fill +
           "\" fill-rule=\"evenodd\" fill-opacity=\"0.8\" stroke=\"" + style.stroke + "\"/>\n";
    char label[64];
    std::snprintf(label, sizeof label, "t = %.3g", ts[k]);
    out += "<text x=\"" + std::to_string(static_cast<int>(dx + 4)) + "\" y=\"" +
           std::to_string(static_cast<int>(cell + 18)) + "\" font-family=\"sans-serif\" font-size=\"13\">" + label +
           "</text>\n</g>\n";
  }
  return out + "</svg>\n";
}

/// One SVG whose rings animate through the frames (SMIL, as
/// write_svg_animation), drawn evenodd. Every frame must have the same
/// parts, rings and point counts (`Multipolygon_morpher_2::rings_at`).
inline std::string write_svg_multipolygon_animation(const std::vector<Multipolygon_frame_points>& frames,
                                                    const Svg_style& style = {}) {
  if (frames.size() < 2) throw Invalid_argument_error("write_svg_multipolygon_animation: at least 2 frames needed");
  for (const auto& f : frames) {
    internal::check_multipolygon_frame(f, "write_svg_multipolygon_animation");
    bool same = f.size() == frames.front().size();
    for (std::size_t p = 0; same && p < f.size(); ++p) {
      same = f[p].size() == frames.front()[p].size();
      for (std::size_t r = 0; same && r < f[p].size(); ++r) same = f[p][r].size() == frames.front()[p][r].size();
    }
    if (!same)
      throw Invalid_argument_error(
          "write_svg_multipolygon_animation: every frame needs the same parts, rings and point counts");
  }
  // The single-ring animation, written over one flattened ring list, keeps
  // one timing code path: its path data is replaced by the whole frame's.
  std::vector<const Multipolygon_frame_points*> all;
  for (const auto& f : frames) all.push_back(&f);
  const internal::Svg_viewport view(internal::all_rings(all), style.cell_size);
  std::vector<std::string> paths;
  for (const auto& f : frames) paths.push_back(internal::multipolygon_path(view, f));
  return internal::svg_path_animation(paths, style, "evenodd");
}

}  // namespace fuzzymorph

#endif  // FUZZYMORPH_IO_WRITE_MULTIPOLYGON_FRAMES_H
