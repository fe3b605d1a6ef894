// Rendering a morph in the output formats, and writing it to a file or to
// standard output. Shared by morph, demo and batch.
#ifndef FUZZYMORPH_CLI_FRAMES_OUTPUT_H
#define FUZZYMORPH_CLI_FRAMES_OUTPUT_H

#include "arguments.h"

#include <fuzzymorph/interpolation/Polygon_morpher_2.h>

#include <string>
#include <vector>

namespace fuzzymorph::cli {

/// The formats of --format, in the order shown in --help.
inline const std::vector<std::string> frame_formats = {"wkt", "geojson", "svg", "svg-anim"};

/// The morph at `ts` in `format`; `lines` adds the correspondence to svg.
std::string render_frames(const Polygon_morpher_2<Kernel>& morpher, const std::string& format,
                          const std::vector<double>& ts, bool lines = false);

/// t = k / (count - 1), k = 0..count-1.
std::vector<double> frame_times(std::size_t count);

/// Writes `text` to `path`, or to standard output when `path` is empty or
/// "-"; a Command_error (exit 4) when it cannot.
void write_output(const std::string& text, const std::string& path);

}  // namespace fuzzymorph::cli

#endif  // FUZZYMORPH_CLI_FRAMES_OUTPUT_H
