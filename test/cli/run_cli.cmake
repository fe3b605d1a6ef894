# Runs one command and checks its exit code, standard output and standard
# error. Variables (-D): COMMAND (a ;-list), EXPECT_EXIT, and optionally
# EXPECT_STDOUT / EXPECT_STDERR (regular expressions that must match),
# FORBID_STDOUT (a regular expression that must not match), STDIN_FILE (fed
# to standard input), EXPECT_FILE with EXPECT_FILE_CONTENT (a file the
# command must have written, and a regular expression its text must match).
if(NOT DEFINED COMMAND OR NOT DEFINED EXPECT_EXIT)
  message(FATAL_ERROR "run_cli.cmake needs COMMAND and EXPECT_EXIT")
endif()
string(REPLACE "@@" ";" COMMAND "${COMMAND}")
list(REMOVE_ITEM COMMAND "")
set(input_option "")
if(DEFINED STDIN_FILE)
  set(input_option INPUT_FILE "${STDIN_FILE}")
endif()
if(DEFINED EXPECT_FILE)
  file(REMOVE "${EXPECT_FILE}")
endif()
execute_process(COMMAND ${COMMAND}
  ${input_option}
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
if(DEFINED EXPECT_FILE)
  if(NOT EXISTS "${EXPECT_FILE}")
    message(FATAL_ERROR "the command did not write ${EXPECT_FILE}\n${report}")
  endif()
  file(READ "${EXPECT_FILE}" written)
  if(DEFINED EXPECT_FILE_CONTENT AND NOT written MATCHES "${EXPECT_FILE_CONTENT}")
    message(FATAL_ERROR "${EXPECT_FILE} does not match '${EXPECT_FILE_CONTENT}'\n${report}")
  endif()
endif()
# An error is one line (plus the usage pointer for usage errors).
if(NOT exit_code EQUAL 0)
  string(REGEX MATCHALL "\n" newlines "${err}")
  list(LENGTH newlines lines)
  if(lines GREATER 2)
    message(FATAL_ERROR "an error message should be one line\n${report}")
  endif()
endif()
