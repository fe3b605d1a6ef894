# Benchmarks (Google Benchmark, Debian libbenchmark-dev), built with the
# bench preset; never part of the test suite: speed is measured, not tested.
find_package(benchmark REQUIRED)
add_executable(fuzzymorph_benchmarks correspondence_benchmark.cpp kernel_benchmark.cpp rigid_benchmark.cpp)
target_link_libraries(fuzzymorph_benchmarks PRIVATE fuzzymorph::fuzzymorph benchmark::benchmark)
target_compile_definitions(fuzzymorph_benchmarks PRIVATE
  FUZZYMORPH_BENCHMARK_DATA_DIR="${PROJECT_SOURCE_DIR}/test/benchmark/data")
fuzzymorph_target_defaults(fuzzymorph_benchmarks)
