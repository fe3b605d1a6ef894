# install(): headers, the CLI, and a package config so that consumers can
# find_package(fuzzymorph) and link fuzzymorph::fuzzymorph.
include(CMakePackageConfigHelpers)

set(FUZZYMORPH_CONFIG_DIR "${CMAKE_INSTALL_LIBDIR}/cmake/fuzzymorph")

install(DIRECTORY "${PROJECT_SOURCE_DIR}/include/fuzzymorph"
  DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}" COMPONENT fuzzymorph_development)
install(FILES "${PROJECT_BINARY_DIR}/include/fuzzymorph/version.h"
  DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}/fuzzymorph" COMPONENT fuzzymorph_development)

install(TARGETS fuzzymorph EXPORT fuzzymorphTargets)
install(EXPORT fuzzymorphTargets
  NAMESPACE fuzzymorph::
  DESTINATION "${FUZZYMORPH_CONFIG_DIR}" COMPONENT fuzzymorph_development)

configure_package_config_file(cmake/fuzzymorphConfig.cmake.in
  "${PROJECT_BINARY_DIR}/fuzzymorphConfig.cmake"
  INSTALL_DESTINATION "${FUZZYMORPH_CONFIG_DIR}")
# Header-only: any architecture can use the installed package.
write_basic_package_version_file("${PROJECT_BINARY_DIR}/fuzzymorphConfigVersion.cmake"
  COMPATIBILITY SameMinorVersion ARCH_INDEPENDENT)
install(FILES
  "${PROJECT_BINARY_DIR}/fuzzymorphConfig.cmake"
  "${PROJECT_BINARY_DIR}/fuzzymorphConfigVersion.cmake"
  DESTINATION "${FUZZYMORPH_CONFIG_DIR}" COMPONENT fuzzymorph_development)
