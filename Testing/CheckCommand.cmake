# Runs COMMAND (a command line) and checks its exit status against EXPECTED_STATUS, and its standard
# output and error against the regular expressions EXPECTED_STDOUT / EXPECTED_STDERR (optional).
# ctest's own WILL_FAIL cannot tell one non-zero status from another; this does.
# REQUIRES_FILE (optional): data from ../shared; when it is missing the test is skipped (ctest
# matches "SKIPPED:"), except under CI=true where it fails.
if (DEFINED REQUIRES_FILE AND NOT EXISTS "${REQUIRES_FILE}")
  if ("$ENV{CI}" STREQUAL "true")
    message(FATAL_ERROR "${REQUIRES_FILE} is missing, and CI=true requires ../shared/data")
  endif ()
  message(STATUS "SKIPPED: ${REQUIRES_FILE} is missing (../shared/data is not beside the checkout)")
  return ()
endif ()
separate_arguments(_command UNIX_COMMAND "${COMMAND}")
execute_process(COMMAND ${_command}
  RESULT_VARIABLE _status OUTPUT_VARIABLE _stdout ERROR_VARIABLE _stderr)
message(STATUS "status ${_status}\nstdout: ${_stdout}\nstderr: ${_stderr}")
if (NOT "${_status}" STREQUAL "${EXPECTED_STATUS}")
  message(FATAL_ERROR "exit status ${_status}, expected ${EXPECTED_STATUS}")
endif ()
if (DEFINED EXPECTED_STDOUT AND NOT _stdout MATCHES "${EXPECTED_STDOUT}")
  message(FATAL_ERROR "standard output does not match '${EXPECTED_STDOUT}'")
endif ()
if (DEFINED EXPECTED_STDERR AND NOT _stderr MATCHES "${EXPECTED_STDERR}")
  message(FATAL_ERROR "standard error does not match '${EXPECTED_STDERR}'")
endif ()
if (DEFINED UNCHANGED_FILE)
  file(READ "${UNCHANGED_FILE}" _content)
  if (NOT _content STREQUAL "${UNCHANGED_CONTENT}")
    message(FATAL_ERROR "${UNCHANGED_FILE} was changed")
  endif ()
endif ()
