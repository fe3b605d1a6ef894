find_package(CLI11 REQUIRED)

include("${PROJECT_SOURCE_DIR}/cmake/embed-files.cmake")
# The demo's outlines travel inside the program, so `fuzzymorph demo` runs
# anywhere, installed or not.
set(demo_dir "${PROJECT_SOURCE_DIR}/demo/data")
fuzzymorph_embed_files(
  OUTPUT "${CMAKE_CURRENT_BINARY_DIR}/demo_data.cpp"
  NAMESPACE fuzzymorph::cli
  FILES
    ${demo_dir}/glyph_sans_E.wkt ${demo_dir}/glyph_sans_F.wkt
    ${demo_dir}/icon_cow.wkt ${demo_dir}/icon_deer.wkt
    ${demo_dir}/icon_chicken.wkt ${demo_dir}/icon_rooster.wkt
    ${demo_dir}/icon_high_kick.wkt ${demo_dir}/icon_body_balance.wkt
    ${demo_dir}/prim_circle64.svgpath ${demo_dir}/prim_hexagon.wkt
    ${demo_dir}/glyph_sans_C.svgpath ${demo_dir}/glyph_sans_G.svgpath
    ${demo_dir}/country_italy_110m.wkt ${demo_dir}/country_italy_10m.wkt
    ${demo_dir}/glyph_sans_P.wkt ${demo_dir}/glyph_sans_R.wkt
    ${demo_dir}/country_denmark_110m.wkt ${demo_dir}/country_denmark_50m.wkt
    ${demo_dir}/SOURCES.md)

add_executable(fuzzymorph_cli
  cli/main.cpp
  cli/arguments.cpp
  cli/atomic_file.cpp
  cli/correspond_command.cpp
  cli/morph_command.cpp
  cli/multipolygon_morph.cpp
  cli/morph_settings.cpp
  cli/frames_output.cpp
  cli/demo_command.cpp
  cli/batch_command.cpp
  cli/bench_quality_command.cpp
  cli/pairs_file.cpp
  "${CMAKE_CURRENT_BINARY_DIR}/demo_data.cpp")
set_target_properties(fuzzymorph_cli PROPERTIES
  OUTPUT_NAME fuzzymorph
  RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}")
target_link_libraries(fuzzymorph_cli PRIVATE fuzzymorph::fuzzymorph CLI11::CLI11)
# The commands that morph each compile the same morpher templates: as one
# translation unit they compile them once (dev: 113 s of CPU instead of 470).
# The other files include light headers and stay apart.
set_target_properties(fuzzymorph_cli PROPERTIES UNITY_BUILD ON UNITY_BUILD_MODE GROUP)
set_source_files_properties(cli/morph_command.cpp cli/batch_command.cpp cli/demo_command.cpp
  cli/bench_quality_command.cpp cli/correspond_command.cpp cli/multipolygon_morph.cpp
  PROPERTIES UNITY_GROUP morphing_commands)
fuzzymorph_target_defaults(fuzzymorph_cli)

install(TARGETS fuzzymorph_cli RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}" COMPONENT fuzzymorph_runtime)
