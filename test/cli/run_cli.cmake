# Runs one command and checks its exit code, standard output and standard
# error. Variables (-D): COMMAND (a ;-list), EXPECT_EXIT, and optionally
# EXPECT_STDOUT / EXPECT_STDERR (regular expressions that must match),
# FORBID_STDOUT (a regular expression that must not match).
if(NOT DEFINED COMMAND OR NOT DEFINED EXPECT_EXIT)
  message(FATAL_ERROR "run_cli.cmake needs COMMAND and EXPECT_EXIT")
endif()
string(REPLACE "@@" ";" COMMAND "${COMMAND}")
list(REMOVE_ITEM COMMAND "")
execute_process(COMMAND ${COMMAND}
  RESULT_VARIABLE exit_code
  OUTPUT_VARIABLE out
  ERROR_VARIABLE err
  TIMEOUT 120)
set(report "command: ${COMMAND}\nexit: ${exit_code}\nstdout:\n${out}\nstderr:\n${err}")
if(NOT exit_code STREQUAL EXPECT_EXIT)
  message(FATAL_ERROR "expected exit code ${EXPECT_EXIT}\n${report}")
endif()
if(DEFINED EXPECT_STDOUT AND NOT out MATCHES "${EXPECT_STDOUT}")
  message(FATAL_ERROR "stdout does not match '${EXPECT_STDOUT}'\n${report}")
endif()
if(DEFINED FORBID_STDOUT AND out MATCHES "${FORBID_STDOUT}")
  message(FATAL_ERROR "stdout matches '${FORBID_STDOUT}'\n${report}")
endif()
if(DEFINED EXPECT_STDERR AND NOT err MATCHES "${EXPECT_STDERR}")
  message(FATAL_ERROR "stderr does not match '${EXPECT_STDERR}'\n${report}")
endif()
# An error is one line (plus the usage pointer for usage errors).
if(NOT exit_code EQUAL 0)
  string(REGEX MATCHALL "\n" newlines "${err}")
  list(LENGTH newlines lines)
  if(lines GREATER 2)
    message(FATAL_ERROR "an error message should be one line\n${report}")
  endif()
endif()
