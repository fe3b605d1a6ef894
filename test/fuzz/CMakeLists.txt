# libFuzzer targets (FUZZYMORPH_BUILD_FUZZERS, the `fuzz` preset): the readers
# and the morph, under AddressSanitizer and UndefinedBehaviorSanitizer.
# run_fuzzers.sh runs them with their seeds and limits; the CTest entries
# fuzz.<target> run that script for FUZZYMORPH_FUZZ_SECONDS each.

# libFuzzer ships with clang's compiler-rt; GCC has no equivalent.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR
    "FUZZYMORPH_BUILD_FUZZERS needs clang (libFuzzer is part of clang's compiler-rt), but the C++ compiler "
    "is ${CMAKE_CXX_COMPILER_ID} (${CMAKE_CXX_COMPILER}). Use the fuzz preset (cmake --preset fuzz) or "
    "configure a fresh build directory with -DCMAKE_CXX_COMPILER=clang++.")
endif()

set(fuzz_flags -fsanitize=fuzzer,address,undefined)
# A fuzzer is clang, but its runtime is a separate package on Debian
# (libclang-rt-14-dev): say so at configure time rather than at link time.
include(CheckCXXSourceCompiles)
set(CMAKE_REQUIRED_FLAGS "${fuzz_flags}")
set(CMAKE_REQUIRED_LINK_OPTIONS ${fuzz_flags})
check_cxx_source_compiles([[
#include <cstddef>
#include <cstdint>
extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t*, std::size_t) { return 0; }
]] FUZZYMORPH_HAVE_LIBFUZZER)
unset(CMAKE_REQUIRED_FLAGS)
unset(CMAKE_REQUIRED_LINK_OPTIONS)
if(NOT FUZZYMORPH_HAVE_LIBFUZZER)
  message(FATAL_ERROR
    "clang cannot link with -fsanitize=fuzzer,address,undefined: install clang's runtime libraries "
    "(Debian: libclang-rt-14-dev; .ci/install-dependencies --dev does)")
endif()

set(FUZZYMORPH_FUZZ_SECONDS 20 CACHE STRING "Seconds each fuzz.<target> CTest entry fuzzes")

# The targets compile together: one object library, a unity build of two
# batches of three (each morph target in its own batch with a reader), so the
# morph's templates are compiled twice in all instead of once per target;
# each binary is that library and fuzz_entry.cpp, whose libFuzzer entry calls
# the target's own function (fuzz_targets.h).
set(fuzz_targets pipeline svg_path wkt multipolygon geojson pairs_file)
list(TRANSFORM fuzz_targets PREPEND fuzz_ OUTPUT_VARIABLE fuzz_target_sources)
list(TRANSFORM fuzz_target_sources APPEND .cpp)
# The pairs file target fuzzes the command line tool's batch planning, which
# it compiles in (the fuzz build has no CLI target); CLI11 for its errors.
find_package(CLI11 REQUIRED)
set(cli_pairs_file "${PROJECT_SOURCE_DIR}/src/cli/pairs_file.cpp")
add_library(fuzzymorph_fuzz_targets OBJECT ${fuzz_target_sources} "${cli_pairs_file}")
set_source_files_properties("${cli_pairs_file}" PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
set_target_properties(fuzzymorph_fuzz_targets PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 3)
target_link_libraries(fuzzymorph_fuzz_targets PUBLIC fuzzymorph::fuzzymorph CLI11::CLI11)
fuzzymorph_target_defaults(fuzzymorph_fuzz_targets)
# -fno-sanitize-recover: undefined behaviour aborts, so libFuzzer keeps the
# input as a crash instead of printing a report and carrying on.
target_compile_options(fuzzymorph_fuzz_targets PUBLIC ${fuzz_flags} -fno-sanitize-recover=undefined
                       -fno-omit-frame-pointer)
foreach(name IN LISTS fuzz_targets)
  add_executable(fuzz_${name} fuzz_entry.cpp)
  target_compile_definitions(fuzz_${name} PRIVATE FUZZYMORPH_FUZZ_ENTRY=fuzz_${name})
  target_link_libraries(fuzz_${name} PRIVATE fuzzymorph_fuzz_targets)
  fuzzymorph_target_defaults(fuzz_${name})
  target_link_options(fuzz_${name} PRIVATE ${fuzz_flags})

  add_test(NAME fuzz.${name}
    COMMAND "${CMAKE_CURRENT_SOURCE_DIR}/run_fuzzers.sh" "${PROJECT_BINARY_DIR}" "${FUZZYMORPH_FUZZ_SECONDS}" ${name})
  # The script replays the regressions, loads the seeds and may take a
  # minute beyond the fuzzing time on a busy machine.
  math(EXPR timeout "${FUZZYMORPH_FUZZ_SECONDS} + 180")
  set_tests_properties(fuzz.${name} PROPERTIES LABELS fuzz TIMEOUT ${timeout})
endforeach()
