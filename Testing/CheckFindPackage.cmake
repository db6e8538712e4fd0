# Installs the build tree into a scratch prefix, then configures and builds Examples/Cxx on its own
# against it with find_package(MeshSkeleton), and runs the example: what a C++ user does.
file(REMOVE_RECURSE "${WORK_DIR}")
execute_process(COMMAND "${CMAKE_COMMAND}" --install "${BUILD_DIR}" --prefix "${WORK_DIR}/prefix"
  RESULT_VARIABLE _status OUTPUT_QUIET)
if (_status)
  message(FATAL_ERROR "install failed: ${_status}")
endif ()
execute_process(COMMAND "${CMAKE_COMMAND}" -S "${SOURCE_DIR}/Examples/Cxx" -B "${WORK_DIR}/example"
    "-DCMAKE_PREFIX_PATH=${WORK_DIR}/prefix" -DCMAKE_BUILD_TYPE=Release
  RESULT_VARIABLE _status)
if (_status)
  message(FATAL_ERROR "configuring the example with find_package(MeshSkeleton) failed")
endif ()
execute_process(COMMAND "${CMAKE_COMMAND}" --build "${WORK_DIR}/example" RESULT_VARIABLE _status)
if (_status)
  message(FATAL_ERROR "building the example failed")
endif ()
execute_process(COMMAND "${WORK_DIR}/example/PrepareMesh" "${MESH}"
  RESULT_VARIABLE _status OUTPUT_VARIABLE _output)
message(STATUS "${_output}")
if (_status OR NOT _output MATCHES "^8 vertices, 12 triangles, 1 component\\(s\\), genus 0")
  message(FATAL_ERROR "the installed example did not report the cube: ${_output}")
endif ()
