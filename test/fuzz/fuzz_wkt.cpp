// Fuzz target: bytes -> read_wkt_polygon -> check_outline. For a valid
// outline also normalize_outline, and the writer's promise that a polygon
// written and read again is the same polygon.
#include "fuzz_support.h"

#include <fuzzymorph/io/read_wkt_polygon.h>
#include <fuzzymorph/io/write_wkt_polygon.h>
#include <fuzzymorph/polygon/check_outline.h>
#include <fuzzymorph/polygon/normalize_outline.h>

#include <cstddef>
#include <cstdint>

using namespace fuzzymorph;
using fuzz::Epick;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto text = fuzz::text_of(data, size);
  fuzz::expecting_errors(text, [&] {
    const CGAL::Polygon_2<Epick> polygon = read_wkt_polygon<Epick>(text);
    const Outline_check check = check_outline(polygon);
    FUZZ_CHECK(check.is_valid() == check.reason.empty());
    if (!check.is_valid()) return;
    const Normalized_outline<Epick> normalized = normalize_outline(polygon);
    FUZZ_CHECK(normalized.size() >= 3 && normalized.size() <= polygon.size());
    const CGAL::Polygon_2<Epick> again = read_wkt_polygon<Epick>(write_wkt_polygon(polygon));
    FUZZ_CHECK(again.size() == polygon.size());
    for (std::size_t k = 0; k < polygon.size(); ++k) FUZZ_CHECK(again[k] == polygon[k]);
  });
  return 0;
}
