# The Python package's tests (pytest), one CTest entry per file, run against
# the module in the build tree. The CLI, where built, is the reference for
# the correspondence test.
set(environment
  "PYTHONPATH=${FUZZYMORPH_PYTHON_MODULE_DIR}"
  "PYTHONDONTWRITEBYTECODE=1"
  "FUZZYMORPH_TEST_DATA_DIR=${PROJECT_SOURCE_DIR}/test/data")
if(TARGET fuzzymorph_cli)
  list(APPEND environment "FUZZYMORPH_CLI=$<TARGET_FILE:fuzzymorph_cli>")
endif()

foreach(topic inputs frames errors correspondence interpolate)
  add_test(NAME python.${topic}
    COMMAND "${Python3_EXECUTABLE}" -m pytest -q -p no:cacheprovider
            "${CMAKE_CURRENT_SOURCE_DIR}/test_${topic}.py")
  set_tests_properties(python.${topic} PROPERTIES LABELS python ENVIRONMENT "${environment}")
endforeach()

# The installed package imports from where `cmake --install` put it (the
# package tests' scratch prefix).
add_test(NAME python.installed
  COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/check_installed.py"
          "${PROJECT_BINARY_DIR}/test/package/install/${FUZZYMORPH_PYTHON_INSTALL_DIR}"
          "${PROJECT_SOURCE_DIR}/test/data")
set_tests_properties(python.installed PROPERTIES
  LABELS "python;package" FIXTURES_REQUIRED installed_package ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1")
