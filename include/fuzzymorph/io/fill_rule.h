// Fill_rule: which regions of an SVG path are filled, so which subpaths are
// holes (read_svg_path_multipolygon.h). Its own header so that option
// parsing can name it without the readers.
#ifndef FUZZYMORPH_IO_FILL_RULE_H
#define FUZZYMORPH_IO_FILL_RULE_H

namespace fuzzymorph {

/// SVG's fill rules (SVG 2, 13.4.2); nonzero is SVG's default.
enum class Fill_rule { nonzero, evenodd };

}  // namespace fuzzymorph

#endif  // FUZZYMORPH_IO_FILL_RULE_H
