# Fails when the test binary has a top-level suite that test/CMakeLists.txt
# does not register with CTest (or the other way round).
execute_process(COMMAND "${TEST_BINARY}" --list_content
  OUTPUT_VARIABLE out ERROR_VARIABLE err RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "${TEST_BINARY} --list_content failed: ${err}")
endif()
string(REGEX MATCHALL "(^|\n)[A-Za-z_0-9]+\\*" lines "${out}${err}")
set(found "")
foreach(line IN LISTS lines)
  string(REGEX REPLACE "[\n*]" "" name "${line}")
  list(APPEND found "${name}")
endforeach()
string(REPLACE "," ";" registered "${SUITES}")
list(SORT found)
list(SORT registered)
if(NOT found STREQUAL registered)
  message(FATAL_ERROR "suites in the binary: ${found}\nregistered with CTest: ${registered}")
endif()
