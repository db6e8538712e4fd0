# Configures and builds Testing/ModuleBuild (MeshSkeleton as a module of another project, as in
# a VTK source tree) and runs its program on a mesh.
file(REMOVE_RECURSE "${WORK_DIR}")
execute_process(COMMAND "${CMAKE_COMMAND}" -S "${SOURCE_DIR}/Testing/ModuleBuild" -B "${WORK_DIR}"
    "-DMESHSKELETON_SOURCE_DIR=${SOURCE_DIR}" -DCMAKE_BUILD_TYPE=Release
  RESULT_VARIABLE _status)
if (_status)
  message(FATAL_ERROR "configuring MeshSkeleton as a module of another project failed")
endif ()
execute_process(COMMAND "${CMAKE_COMMAND}" --build "${WORK_DIR}" --parallel 2 RESULT_VARIABLE _status)
if (_status)
  message(FATAL_ERROR "building MeshSkeleton as a module of another project failed")
endif ()
execute_process(COMMAND "${WORK_DIR}/UseModule" "${MESH}" RESULT_VARIABLE _status)
if (_status)
  message(FATAL_ERROR "the program linked to the module failed: ${_status}")
endif ()
