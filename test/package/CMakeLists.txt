# The installed package: install into a scratch prefix, then configure, build
# and run a consumer project that only does find_package(fuzzymorph).
set(prefix "${CMAKE_CURRENT_BINARY_DIR}/install")

add_test(NAME package.install
  COMMAND ${CMAKE_COMMAND} --install "${PROJECT_BINARY_DIR}" --prefix "${prefix}")
set_tests_properties(package.install PROPERTIES FIXTURES_SETUP installed_package LABELS package)

add_test(NAME package.consumer
  COMMAND ${CMAKE_CTEST_COMMAND}
    --build-and-test "${CMAKE_CURRENT_SOURCE_DIR}/consumer" "${CMAKE_CURRENT_BINARY_DIR}/consumer"
    --build-generator "${CMAKE_GENERATOR}"
    --build-noclean
    --build-options "-DCMAKE_PREFIX_PATH=${prefix}" -DCMAKE_BUILD_TYPE=Release
                    -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF
    --test-command consumer "${PROJECT_SOURCE_DIR}/demo/data/glyph_sans_E.wkt"
                            "${PROJECT_SOURCE_DIR}/demo/data/glyph_sans_F.wkt")
set_tests_properties(package.consumer PROPERTIES
  FIXTURES_REQUIRED installed_package
  LABELS package
  PASS_REGULAR_EXPRESSION "0 -> 0\n1 -> 1\n2 -> 1\n.*POLYGON \\(\\(.*sim_p = 0\\.897")

# The installed CLI runs.
add_test(NAME package.installed_cli
  COMMAND "${prefix}/${CMAKE_INSTALL_BINDIR}/fuzzymorph" --version)
set_tests_properties(package.installed_cli PROPERTIES
  FIXTURES_REQUIRED installed_package LABELS package
  PASS_REGULAR_EXPRESSION "^fuzzymorph ${PROJECT_VERSION}")

# CI runs the README's Quick start commands.
add_test(NAME package.ci_runs_readme_commands
  COMMAND ${CMAKE_COMMAND} -DREADME=${PROJECT_SOURCE_DIR}/README.md
          -DCI_SCRIPT=${PROJECT_SOURCE_DIR}/.ci/run
          -P "${CMAKE_CURRENT_SOURCE_DIR}/check_readme_commands.cmake")
set_tests_properties(package.ci_runs_readme_commands PROPERTIES LABELS package)
