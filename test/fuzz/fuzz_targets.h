// The fuzz targets' entries, one per fuzz_<target>.cpp. The targets compile
// together into one object library (a unity build of two batches, so the
// morph's templates are instantiated twice for all six instead of once per
// target); fuzz_entry.cpp gives each target's binary the libFuzzer entry
// that calls its own.
#ifndef FUZZYMORPH_TEST_FUZZ_FUZZ_TARGETS_H
#define FUZZYMORPH_TEST_FUZZ_FUZZ_TARGETS_H

#include <cstddef>
#include <cstdint>

int fuzz_wkt(const std::uint8_t* data, std::size_t size);
int fuzz_geojson(const std::uint8_t* data, std::size_t size);
int fuzz_svg_path(const std::uint8_t* data, std::size_t size);
int fuzz_pipeline(const std::uint8_t* data, std::size_t size);
int fuzz_pairs_file(const std::uint8_t* data, std::size_t size);
int fuzz_multipolygon(const std::uint8_t* data, std::size_t size);

#endif
