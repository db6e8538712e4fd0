# Runs the real paraview GUI on a recorded test (QtTesting XML) and fails on a failed event, a
# view that differs from its baseline, or an error or warning in the output messages (ParaView
# prints them on the terminal as "ERR|" / "WARN|" lines).
# cmake -DPARAVIEW=... -DSCRIPT=test.xml -DDATA=mesh.off -DBASELINE=image.png -DTEST_DIR=dir
#       -DPLUGIN_DIR=dir -P RunGUITest.cmake
if (NOT DEFINED ENV{DISPLAY} OR "$ENV{DISPLAY}" STREQUAL "")
  message("SKIPPED: the ParaView GUI needs an X display (run under xvfb-run)")
  return ()
endif ()
file(MAKE_DIRECTORY "${TEST_DIR}")
set(ENV{PV_PLUGIN_PATH} "${PLUGIN_DIR}")
execute_process(
  COMMAND "${PARAVIEW}" --dr "--data=${DATA}" "--test-script=${SCRIPT}"
    "--test-directory=${TEST_DIR}" "--test-baseline=${BASELINE}" --test-threshold=10 --exit
  RESULT_VARIABLE status
  OUTPUT_VARIABLE output
  ERROR_VARIABLE output
  TIMEOUT 600)
message("${output}")
if (NOT status EQUAL 0)
  message(FATAL_ERROR "paraview exited with ${status}")
endif ()
if (output MATCHES "(ERR|WARN)\\||critical:")
  message(FATAL_ERROR "the output messages hold an error or a warning")
endif ()
