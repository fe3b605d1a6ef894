# Options, and the warning set used for the project's own targets.
include(GNUInstallDirs)

option(FUZZYMORPH_BUILD_CLI "Build the fuzzymorph command-line tool" ON)
# Tests are for developers of fuzzymorph, never for projects that consume it.
option(FUZZYMORPH_BUILD_TESTS "Build the test suite" OFF)
option(FUZZYMORPH_BUILD_BENCHMARKS "Build the benchmarks (Google Benchmark)" OFF)
option(FUZZYMORPH_BUILD_FUZZERS "Build the libFuzzer targets (clang only; see test/fuzz)" OFF)
option(FUZZYMORPH_WARNINGS_AS_ERRORS "Treat compiler warnings as errors" OFF)
set(FUZZYMORPH_SANITIZERS "" CACHE STRING "Sanitizers for the project's own targets, e.g. address,undefined")

function(fuzzymorph_target_defaults target)
  target_compile_options(${target} PRIVATE
    -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor -Wold-style-cast -Wcast-align
    -Woverloaded-virtual -Wdouble-promotion -Wformat=2 -Wimplicit-fallthrough)
  if(FUZZYMORPH_WARNINGS_AS_ERRORS)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
  if(FUZZYMORPH_SANITIZERS)
    # -Wmaybe-uninitialized: GCC reports false positives inside CGAL's
    # headers once the sanitizers' instrumentation changes inlining.
    target_compile_options(${target} PRIVATE -fsanitize=${FUZZYMORPH_SANITIZERS} -fno-omit-frame-pointer
      -fno-sanitize-recover=all -Wno-maybe-uninitialized)
    target_link_options(${target} PRIVATE -fsanitize=${FUZZYMORPH_SANITIZERS})
  endif()
endfunction()

# The Python module (src/python, pybind11). It needs a python3 with numpy,
# its headers and pybind11's CMake package: on by default where they are
# found. Off by default in sanitizer and fuzz builds, whose instrumented
# module an uninstrumented python3 cannot load.
macro(fuzzymorph_find_python)
  # A python3 first on PATH (pyenv, a venv) may lack numpy while the
  # distribution's has it: take the first with numpy, unless one is named.
  if(NOT DEFINED Python3_EXECUTABLE)
    function(fuzzymorph_python_has_numpy result candidate)
      execute_process(COMMAND "${candidate}" -c "import numpy" RESULT_VARIABLE status OUTPUT_QUIET ERROR_QUIET)
      if(NOT status EQUAL 0)
        set(${result} FALSE PARENT_SCOPE)
      endif()
    endfunction()
    find_program(FUZZYMORPH_PYTHON3_WITH_NUMPY NAMES python3 VALIDATOR fuzzymorph_python_has_numpy
      DOC "python3 for the Python module (the first on PATH that imports numpy)")
    if(FUZZYMORPH_PYTHON3_WITH_NUMPY)
      set(Python3_EXECUTABLE "${FUZZYMORPH_PYTHON3_WITH_NUMPY}")
    endif()
  endif()
  find_package(Python3 3.7 QUIET COMPONENTS Interpreter Development.Module)
  if(Python3_FOUND)
    find_package(pybind11 2.6 CONFIG QUIET)
  endif()
  set(fuzzymorph_python_missing "")
  set(fuzzymorph_numpy_status 1)
  if(Python3_FOUND)
    execute_process(COMMAND "${Python3_EXECUTABLE}" -c "import numpy" RESULT_VARIABLE fuzzymorph_numpy_status
      OUTPUT_QUIET ERROR_QUIET)
  endif()
  if(NOT Python3_FOUND)
    set(fuzzymorph_python_missing "python3 and its headers (python3-dev)")
  elseif(NOT fuzzymorph_numpy_status EQUAL 0)
    set(fuzzymorph_python_missing "numpy for ${Python3_EXECUTABLE} (python3-numpy)")
  elseif(NOT pybind11_FOUND)
    set(fuzzymorph_python_missing "pybind11 (pybind11-dev)")
  endif()
endmacro()

# The default is decided once, at the first configure; the reason it is off
# is kept for the message of later ones.
if(NOT DEFINED CACHE{FUZZYMORPH_PYTHON})
  set(fuzzymorph_python_default OFF)
  if(FUZZYMORPH_SANITIZERS OR FUZZYMORPH_BUILD_FUZZERS)
    set(FUZZYMORPH_PYTHON_OFF_REASON "a sanitizer or fuzz build" CACHE INTERNAL "")
  else()
    fuzzymorph_find_python()
    if(fuzzymorph_python_missing)
      set(FUZZYMORPH_PYTHON_OFF_REASON "${fuzzymorph_python_missing} not found" CACHE INTERNAL "")
    else()
      set(fuzzymorph_python_default ON)
    endif()
  endif()
  option(FUZZYMORPH_PYTHON "Build the Python module fuzzymorph (pybind11)" ${fuzzymorph_python_default})
endif()
if(FUZZYMORPH_PYTHON)
  fuzzymorph_find_python()
  if(fuzzymorph_python_missing)
    message(FATAL_ERROR "FUZZYMORPH_PYTHON is ON, and ${fuzzymorph_python_missing} was not found "
                        "(apt-get install python3-dev python3-numpy pybind11-dev, or -DFUZZYMORPH_PYTHON=OFF)")
  endif()
elseif(FUZZYMORPH_PYTHON_OFF_REASON)
  message(STATUS "fuzzymorph: the Python module is off (${FUZZYMORPH_PYTHON_OFF_REASON}; -DFUZZYMORPH_PYTHON=ON for it)")
else()
  message(STATUS "fuzzymorph: the Python module is off (FUZZYMORPH_PYTHON)")
endif()
