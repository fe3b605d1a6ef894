// Fuzz target: the multipolygon morph on two small multipolygons decoded from
// the bytes.
//
// Layout, for each multipolygon: a byte whose low 2 bits give the parts (1 + b
// % 4, so 1..4); for each part, a count byte (3 + b % 14 vertices, so 3..16)
// and that many vertices as two little-endian int16 coordinates, then a byte
// whose low bit says whether a hole follows (a count byte and vertices, as
// above). Then an optional options byte: bit 0 the toward-nearest rule, bit 1
// a part hint 0:0, bit 2 rigid rings, bit 3 linear rings. Small integers make
// valid rings common and every number type holds them exactly.
//
// Checked: check_multipolygon on both; when both are valid,
// Multipolygon_morpher_2 with every part matched at most once, the end frames
// the inputs exactly, the frame at t = 0.5 finite and, where its check says
// valid, valid by a fresh check_multipolygon; rings_at keeps one structure
// (the same rings and point counts) at t = 0, 0.5 and 1.
#include "fuzz_support.h"
#include "fuzz_targets.h"

#include <fuzzymorph/interpolation/Multipolygon_morpher_2.h>
#include <fuzzymorph/polygon/check_multipolygon.h>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <set>

using namespace fuzzymorph;
using fuzz::Epick;
using Multipolygon = Multipolygon_with_holes_2<Epick>;

namespace {

using fuzz::Byte_reader;

std::optional<Multipolygon> read_multipolygon(Byte_reader& in) {
  std::uint8_t parts = 0;
  if (!in.byte(parts)) return std::nullopt;
  Multipolygon m;
  for (int p = 0; p < 1 + parts % 4; ++p) {
    const auto shell = in.ring(14);
    std::uint8_t flags = 0;
    if (!shell || !in.byte(flags)) return std::nullopt;
    CGAL::Polygon_with_holes_2<Epick> part(*shell);
    if (flags & 1) {
      const auto hole = in.ring(14);
      if (!hole) return std::nullopt;
      part.add_hole(*hole);
    }
    m.add_polygon_with_holes(part);
  }
  return m;
}

bool same_structure(const Multipolygon_frame_points& a, const Multipolygon_frame_points& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t p = 0; p < a.size(); ++p) {
    if (a[p].size() != b[p].size()) return false;
    for (std::size_t r = 0; r < a[p].size(); ++r)
      if (a[p][r].size() != b[p][r].size()) return false;
  }
  return true;
}

bool same_rings(const Multipolygon& a, const Multipolygon& b) {
  if (a.number_of_polygons_with_holes() != b.number_of_polygons_with_holes()) return false;
  for (std::size_t k = 0; k < a.number_of_polygons_with_holes(); ++k) {
    const auto &pa = a.polygons_with_holes()[k], &pb = b.polygons_with_holes()[k];
    if (pa.outer_boundary().container() != pb.outer_boundary().container()) return false;
    if (pa.number_of_holes() != pb.number_of_holes()) return false;
  }
  return true;
}

void check_morph(const Multipolygon& source, const Multipolygon& target, const Multipolygon_morph_options& options) {
  const Multipolygon_morpher_2<Epick> morph(source, target, options);
  const Part_matching& matching = morph.matching();
  std::set<std::size_t> sources, targets;
  for (const Part_match& p : matching.parts) {
    FUZZ_CHECK(p.source || p.target);
    if (p.source) FUZZ_CHECK(sources.insert(*p.source).second && *p.source < source.number_of_polygons_with_holes());
    if (p.target) FUZZ_CHECK(targets.insert(*p.target).second && *p.target < target.number_of_polygons_with_holes());
  }
  FUZZ_CHECK(sources.size() == source.number_of_polygons_with_holes());
  FUZZ_CHECK(targets.size() == target.number_of_polygons_with_holes());
  FUZZ_CHECK(same_rings(morph.multipolygon_at(0.0), source));
  FUZZ_CHECK(same_rings(morph.multipolygon_at(1.0), target));
  const auto frame = morph.frame_at(0.5);
  for (const auto& part : frame.multipolygon) {
    for (const auto& p : part.outer_boundary()) FUZZ_CHECK(std::isfinite(p.x()) && std::isfinite(p.y()));
    for (auto h = part.holes_begin(); h != part.holes_end(); ++h)
      for (const auto& p : *h) FUZZ_CHECK(std::isfinite(p.x()) && std::isfinite(p.y()));
  }
  if (frame.check.is_valid()) FUZZ_CHECK(check_multipolygon(frame.multipolygon).is_valid());
  const auto r0 = morph.rings_at(0.0), r5 = morph.rings_at(0.5), r1 = morph.rings_at(1.0);
  FUZZ_CHECK(same_structure(r0, r5) && same_structure(r5, r1));
}

}  // namespace

int fuzz_multipolygon(const std::uint8_t* data, std::size_t size) {
  Byte_reader in(data, size);
  const auto source = read_multipolygon(in);
  if (!source) return 0;
  const auto target = read_multipolygon(in);
  if (!target) return 0;
  std::uint8_t flags = 0;
  (void)in.byte(flags);
  if (!check_multipolygon(*source).is_valid() || !check_multipolygon(*target).is_valid()) return 0;
  Multipolygon_morph_options options;
  if (flags & 1) options.unmatched = Unmatched_rule::toward_nearest;
  if (flags & 2) options.matching.hints = {{0, 0}};
  if (flags & 4) options.ring.method = Interpolation_method::rigid;
  if (flags & 8) options.ring.method = Interpolation_method::linear;
  const std::string_view no_text;
  fuzz::expecting_errors(no_text, [&] { check_morph(*source, *target, options); });
  return 0;
}
