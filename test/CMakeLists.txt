find_package(Boost 1.74 REQUIRED COMPONENTS unit_test_framework)

# One executable, few translation units: CGAL templates compile slowly.
add_executable(fuzzymorph_tests
  test_main.cpp
  input_tests.cpp
  similarity_tests.cpp
  correspondence_tests.cpp
  interpolation_tests.cpp
  curve_tests.cpp
  io_tests.cpp
  multipolygon_tests.cpp
  triangulation_tests.cpp)
target_link_libraries(fuzzymorph_tests PRIVATE fuzzymorph::fuzzymorph Boost::unit_test_framework)
target_compile_definitions(fuzzymorph_tests PRIVATE
  BOOST_TEST_DYN_LINK
  FUZZYMORPH_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
fuzzymorph_target_defaults(fuzzymorph_tests)
# Each test file compiles the same library templates: two translation units
# (CI has two cores) compile them twice instead of eight times. Files of one
# group share anonymous namespaces and suite names, so a helper several use
# lives in test_support.h, and the physical_correspondence suite stays apart
# from interpolation_tests.cpp, which calls the function of that name.
set_target_properties(fuzzymorph_tests PROPERTIES UNITY_BUILD ON UNITY_BUILD_MODE GROUP)
set_source_files_properties(interpolation_tests.cpp io_tests.cpp similarity_tests.cpp triangulation_tests.cpp
  PROPERTIES UNITY_GROUP tests_a)
set_source_files_properties(correspondence_tests.cpp multipolygon_tests.cpp curve_tests.cpp input_tests.cpp
  PROPERTIES UNITY_GROUP tests_b)

# One CTest entry per top-level suite, so failures are reported by topic.
set(suites
  wkt geojson svg_path svg_path_curves frame_writers outline_validation simplicity normalization
  triangle_similarity_sim_t polygon_similarity_sim_p similarity_graph
  solvers solver_agreement invariance degenerate_outlines reference_cases bad_arguments
  physical_correspondence coincidence_rule
  polar_decomposition_and_blend affine_transformation_of_three_pairs control_triple in_betweens
  interpolation_methods frame_validity quality_measures
  curve_flattening key_points curve_morph kernel_agreement
  compatible_triangulation convex_combination_morph
  multipolygon_readers multipolygon_validity multipolygon_real_data
  part_matching multipolygon_morph multipolygon_frame_writers)
foreach(suite IN LISTS suites)
  add_test(NAME unit.${suite} COMMAND fuzzymorph_tests --run_test=${suite} --log_level=warning)
  set_tests_properties(unit.${suite} PROPERTIES LABELS unit)
endforeach()
# A suite missing from the list above would silently never run.
list(JOIN suites "," suite_list)
add_test(NAME unit.every_suite_registered
  COMMAND ${CMAKE_COMMAND} "-DTEST_BINARY=$<TARGET_FILE:fuzzymorph_tests>" "-DSUITES=${suite_list}"
          -P "${CMAKE_CURRENT_SOURCE_DIR}/check_suites_registered.cmake")
set_tests_properties(unit.every_suite_registered PROPERTIES LABELS unit)

add_subdirectory(cli)
add_subdirectory(package)

# The demo gallery in a real browser (headless Chromium); skipped when
# Chromium is missing outside CI.
add_test(NAME browser.demo_gallery
  COMMAND "${CMAKE_CURRENT_SOURCE_DIR}/browser/check_gallery.sh" "$<TARGET_FILE:fuzzymorph_cli>"
          "${CMAKE_CURRENT_BINARY_DIR}/browser")
set_tests_properties(browser.demo_gallery PROPERTIES LABELS browser SKIP_RETURN_CODE 77 TIMEOUT 600)
