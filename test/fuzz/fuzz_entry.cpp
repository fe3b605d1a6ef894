// The libFuzzer entry of one target's binary: FUZZYMORPH_FUZZ_ENTRY is the
// target's function (fuzz_targets.h), set for each binary by CMakeLists.txt.
#include "fuzz_targets.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return FUZZYMORPH_FUZZ_ENTRY(data, size);
}
