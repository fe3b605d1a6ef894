# The manual: `cmake --build <dir> --target doc` when doxygen is installed.
# It runs the demo first, so the figures are those the program makes.
find_package(Doxygen QUIET)
if(NOT DOXYGEN_FOUND)
  message(STATUS "doxygen not found: the 'doc' target is not available (apt-get install doxygen)")
  return()
endif()
if(NOT TARGET fuzzymorph_cli)
  message(STATUS "the manual's figures need the CLI (FUZZYMORPH_BUILD_CLI=ON): no 'doc' target")
  return()
endif()

set(FUZZYMORPH_DOC_OUTPUT "${CMAKE_CURRENT_BINARY_DIR}/manual")
set(FUZZYMORPH_DOC_FIGURES "${CMAKE_CURRENT_BINARY_DIR}/gallery")
configure_file(Doxyfile.in "${CMAKE_CURRENT_BINARY_DIR}/Doxyfile" @ONLY)
add_custom_target(doc
  COMMAND "$<TARGET_FILE:fuzzymorph_cli>" demo --out "${FUZZYMORPH_DOC_FIGURES}"
  COMMAND ${CMAKE_COMMAND} -E make_directory "${FUZZYMORPH_DOC_OUTPUT}/html"
  COMMAND ${CMAKE_COMMAND} -E copy_directory "${FUZZYMORPH_DOC_FIGURES}" "${FUZZYMORPH_DOC_OUTPUT}/html/gallery"
  COMMAND Doxygen::doxygen "${CMAKE_CURRENT_BINARY_DIR}/Doxyfile"
  COMMAND ${CMAKE_COMMAND} -E echo "manual: ${FUZZYMORPH_DOC_OUTPUT}/html/index.html"
  DEPENDS fuzzymorph_cli
  WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}"
  COMMENT "Building the manual with doxygen"
  VERBATIM)
