// morph for outlines with holes or several parts: the matching, the frames
// in every output format, --explain. Its own file, so that the multipolygon
// morpher compiles beside the polygon one.
#ifndef FUZZYMORPH_CLI_MULTIPOLYGON_MORPH_H
#define FUZZYMORPH_CLI_MULTIPOLYGON_MORPH_H

#include "arguments.h"
#include "frames_output.h"

#include <fuzzymorph/correspondence/match_parts.h>
#include <fuzzymorph/interpolation/Polygon_morpher_2.h>
#include <fuzzymorph/polygon/Multipolygon_with_holes_2.h>

#include <string>
#include <string_view>
#include <vector>

namespace fuzzymorph::cli {

struct Multipolygon_morph_request {
  Multipolygon_with_holes_2<Kernel> source, target;
  std::string source_path, target_path;
  Morph_options ring;                ///< how each matched ring morphs
  std::vector<Part_hint> hints;      ///< --part-hint
  std::string unmatched = "shrink";  ///< --unmatched
  std::vector<double> ts;
  std::string format = "wkt";
  Render_options render;
  bool explain = false, strict = false;
  std::string output;
};

/// Morphs, checks every frame exactly (a warning, or exit 5 with `strict`)
/// and writes the frames, or the explanation.
void run_multipolygon_morph(const Multipolygon_morph_request& request);

/// The frames of `request` (not its explanation) as text in its format, with
/// the count of frames that are not valid and the first one's reason; throws
/// nothing about validity (batch decides).
struct Multipolygon_frames_text {
  std::string text;
  std::size_t invalid = 0;
  std::string first_invalid;  ///< "the first at t = T: REASON"
};
Multipolygon_frames_text render_multipolygon_morph(const Multipolygon_morph_request& request);

/// The number of vertices of every ring of `multipolygon`.
std::size_t vertex_count(const Multipolygon_with_holes_2<Kernel>& multipolygon);

/// "I:J" (a source and a target part, from 0) as a hint; a usage error
/// naming --part-hint otherwise.
Part_hint parse_part_hint(const std::string& text);

/// One pair of the quality benchmark with holes or several parts.
struct Multipolygon_bench_pair {
  std::string id;
  Multipolygon_with_holes_2<Kernel> source, target;
};

/// The quality benchmark's section for `pairs`: per pair and method (the
/// default, rings morphed rigidly or linearly, unmatched parts toward the
/// nearest), invalid frames, rings shrunk and left out, detour over all
/// rings, and time, with medians per method; as markdown, and as CSV in
/// `csv` (one row per pair and method).
std::string multipolygon_bench_report(const std::vector<Multipolygon_bench_pair>& pairs, const std::vector<double>& ts,
                                      std::string& csv);

/// A demo morph of two multipolygons (WKT texts): its filmstrip (9
/// frames), animation (41), frames as WKT (11) and a line of facts.
struct Multipolygon_demo {
  std::string filmstrip, animation, wkt, facts;
};
Multipolygon_demo multipolygon_demo(std::string_view source_wkt, std::string_view target_wkt);

/// The matching of the parts and holes of `source` and `target` as compact
/// JSON (what correspond prints for them).
std::string part_matching_json(const Multipolygon_with_holes_2<Kernel>& source,
                               const Multipolygon_with_holes_2<Kernel>& target);

/// A polygon as a multipolygon of one part without holes.
Multipolygon_with_holes_2<Kernel> as_multipolygon(const CGAL::Polygon_2<Kernel>& polygon);

}  // namespace fuzzymorph::cli

#endif  // FUZZYMORPH_CLI_MULTIPOLYGON_MORPH_H
