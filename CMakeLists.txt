cmake_minimum_required(VERSION 3.25)

project(fuzzymorph
  VERSION 0.1.0
  DESCRIPTION "Fuzzy morphing of 2D outlines (Zhang 1996) on CGAL"
  LANGUAGES CXX)

include(cmake/project-options.cmake)

find_package(CGAL 5.5 REQUIRED)
find_package(Boost 1.74 REQUIRED COMPONENTS graph)
find_package(nlohmann_json 3.10 REQUIRED)
# The rigid morph's sparse least squares (Cholesky factorization).
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
# The convex-combination morph builds its two parts on two threads.
find_package(Threads REQUIRED)

configure_file(cmake/version.h.in "${PROJECT_BINARY_DIR}/include/fuzzymorph/version.h" @ONLY)

# The library is header-only: its algorithms are templates on the CGAL kernel.
add_library(fuzzymorph INTERFACE)
add_library(fuzzymorph::fuzzymorph ALIAS fuzzymorph)
target_include_directories(fuzzymorph INTERFACE
  "$<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>"
  "$<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/include>"
  "$<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>")
target_compile_features(fuzzymorph INTERFACE cxx_std_17)
target_link_libraries(fuzzymorph INTERFACE CGAL::CGAL Boost::graph nlohmann_json::nlohmann_json Eigen3::Eigen
  Threads::Threads)

if(FUZZYMORPH_BUILD_CLI)
  add_subdirectory(src)
endif()

if(FUZZYMORPH_PYTHON)
  add_subdirectory(src/python)
endif()

include(cmake/install-rules.cmake)

if(PROJECT_IS_TOP_LEVEL)
  add_subdirectory(doc)
endif()

if(FUZZYMORPH_BUILD_TESTS)
  enable_testing()
  add_subdirectory(test)
  if(FUZZYMORPH_PYTHON)
    add_subdirectory(test/python)
  endif()
endif()

if(FUZZYMORPH_BUILD_BENCHMARKS)
  add_subdirectory(test/benchmark)
endif()

# Apart from the unit tests: the fuzz build is clang-only and instrumented
# throughout, so it has a build directory (the fuzz preset) of its own.
if(FUZZYMORPH_BUILD_FUZZERS)
  enable_testing()
  add_subdirectory(test/fuzz)
endif()
