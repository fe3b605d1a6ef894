# Options, and the warning set used for the project's own targets.
include(GNUInstallDirs)

option(FUZZYMORPH_BUILD_CLI "Build the fuzzymorph command-line tool" ON)
# Tests are for developers of fuzzymorph, never for projects that consume it.
option(FUZZYMORPH_BUILD_TESTS "Build the test suite" OFF)
option(FUZZYMORPH_BUILD_BENCHMARKS "Build the benchmarks (Google Benchmark)" OFF)
option(FUZZYMORPH_BUILD_FUZZERS "Build the libFuzzer targets (clang only; see test/fuzz)" OFF)
option(FUZZYMORPH_WARNINGS_AS_ERRORS "Treat compiler warnings as errors" OFF)
set(FUZZYMORPH_SANITIZERS "" CACHE STRING "Sanitizers for the project's own targets, e.g. address,undefined")

function(fuzzymorph_target_defaults target)
  target_compile_options(${target} PRIVATE
    -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor -Wold-style-cast -Wcast-align
    -Woverloaded-virtual -Wdouble-promotion -Wformat=2 -Wimplicit-fallthrough)
  if(FUZZYMORPH_WARNINGS_AS_ERRORS)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
  if(FUZZYMORPH_SANITIZERS)
    # -Wmaybe-uninitialized: GCC reports false positives inside CGAL's
    # headers once the sanitizers' instrumentation changes inlining.
    target_compile_options(${target} PRIVATE -fsanitize=${FUZZYMORPH_SANITIZERS} -fno-omit-frame-pointer
      -fno-sanitize-recover=all -Wno-maybe-uninitialized)
    target_link_options(${target} PRIVATE -fsanitize=${FUZZYMORPH_SANITIZERS})
  endif()
endfunction()
