// Fuzz target: bytes -> read_geojson_polygon (without a feature index, and
// with feature 0) -> check_outline.
#include "fuzz_support.h"
#include "fuzz_targets.h"

#include <fuzzymorph/io/read_geojson_polygon.h>
#include <fuzzymorph/polygon/check_outline.h>

#include <cstddef>
#include <cstdint>
#include <optional>

using namespace fuzzymorph;
using fuzz::Epick;

int fuzz_geojson(const std::uint8_t* data, std::size_t size) {
  const auto text = fuzz::text_of(data, size);
  for (const std::optional<std::size_t> feature : {std::optional<std::size_t>{}, std::optional<std::size_t>{0}}) {
    fuzz::expecting_errors(text, [&] {
      const CGAL::Polygon_2<Epick> polygon = read_geojson_polygon<Epick>(text, feature);
      const Outline_check check = check_outline(polygon);
      FUZZ_CHECK(check.is_valid() == check.reason.empty());
    });
  }
  return 0;
}
