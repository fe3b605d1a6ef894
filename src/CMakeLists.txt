find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)

add_executable(fuzzymorph_cli
  cli/main.cpp
  cli/arguments.cpp
  cli/correspond_command.cpp
  cli/morph_command.cpp)
set_target_properties(fuzzymorph_cli PROPERTIES
  OUTPUT_NAME fuzzymorph
  RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}")
target_link_libraries(fuzzymorph_cli PRIVATE fuzzymorph::fuzzymorph CLI11::CLI11 nlohmann_json::nlohmann_json)
fuzzymorph_target_defaults(fuzzymorph_cli)

install(TARGETS fuzzymorph_cli RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}" COMPONENT fuzzymorph_runtime)
