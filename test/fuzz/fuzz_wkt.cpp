// Fuzz target: bytes -> read_wkt_polygon -> check_outline, and bytes ->
// read_wkt_multipolygon -> check_multipolygon. For a valid
// outline also normalize_outline, and the writer's promise that a polygon
// written and read again is the same polygon.
#include "fuzz_support.h"
#include "fuzz_targets.h"

#include <fuzzymorph/io/read_wkt_multipolygon.h>
#include <fuzzymorph/io/read_wkt_polygon.h>
#include <fuzzymorph/io/write_wkt_polygon.h>
#include <fuzzymorph/polygon/check_multipolygon.h>
#include <fuzzymorph/polygon/check_outline.h>
#include <fuzzymorph/polygon/normalize_outline.h>

#include <cstddef>
#include <cstdint>

using namespace fuzzymorph;
using fuzz::Epick;

int fuzz_wkt(const std::uint8_t* data, std::size_t size) {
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
  // The multipolygon reader returns only what its check accepts.
  fuzz::expecting_errors(text, [&] {
    const Multipolygon_with_holes_2<Epick> multipolygon = read_wkt_multipolygon<Epick>(text);
    FUZZ_CHECK(multipolygon.number_of_polygons_with_holes() >= 1);
    FUZZ_CHECK(check_multipolygon(multipolygon).is_valid());
  });
  return 0;
}
