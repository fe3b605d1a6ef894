# The Python package fuzzymorph: the pybind11 module fuzzymorph/_core beside
# the pure-Python fuzzymorph/__init__.py, laid out in the build tree as
# installed, so PYTHONPATH=<build>/src/python imports it from there.
set(FUZZYMORPH_PYTHON_MODULE_DIR "${CMAKE_CURRENT_BINARY_DIR}" CACHE INTERNAL
  "The folder to put on PYTHONPATH to import fuzzymorph from the build tree")

pybind11_add_module(fuzzymorph_python MODULE fuzzymorph_module.cpp)
set_target_properties(fuzzymorph_python PROPERTIES
  OUTPUT_NAME _core
  LIBRARY_OUTPUT_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}/fuzzymorph")
target_link_libraries(fuzzymorph_python PRIVATE fuzzymorph::fuzzymorph)
fuzzymorph_target_defaults(fuzzymorph_python)
# A change to the Python part re-runs the configure step, which copies it.
configure_file(fuzzymorph/__init__.py "${CMAKE_CURRENT_BINARY_DIR}/fuzzymorph/__init__.py" COPYONLY)

# Where that python3 installs packages for the install prefix: its platlib
# (on Debian lib/python3.X/dist-packages, which /usr/local's python3 reads).
# A prefix it does not read needs PYTHONPATH=<prefix>/<this folder>.
if(NOT DEFINED FUZZYMORPH_PYTHON_INSTALL_DIR)
  execute_process(
    COMMAND "${Python3_EXECUTABLE}" -c
      "import sysconfig, sys; p = sysconfig.get_path('platlib'); b = sys.argv[1].rstrip('/') + '/'; print(p[len(b):] if p.startswith(b) else sysconfig.get_path('platlib', 'posix_prefix', {'platbase': '', 'base': ''}).lstrip('/'))"
      "${CMAKE_INSTALL_PREFIX}"
    OUTPUT_VARIABLE platlib OUTPUT_STRIP_TRAILING_WHITESPACE COMMAND_ERROR_IS_FATAL ANY)
  set(FUZZYMORPH_PYTHON_INSTALL_DIR "${platlib}" CACHE STRING
    "Where the Python package is installed, relative to the install prefix")
endif()
install(TARGETS fuzzymorph_python
  LIBRARY DESTINATION "${FUZZYMORPH_PYTHON_INSTALL_DIR}/fuzzymorph" COMPONENT fuzzymorph_python)
install(FILES fuzzymorph/__init__.py
  DESTINATION "${FUZZYMORPH_PYTHON_INSTALL_DIR}/fuzzymorph" COMPONENT fuzzymorph_python)
message(STATUS "fuzzymorph: the Python module for ${Python3_EXECUTABLE}, installed into "
               "<prefix>/${FUZZYMORPH_PYTHON_INSTALL_DIR}")
