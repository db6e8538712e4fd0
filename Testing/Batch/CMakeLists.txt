# The batch driver (Tools/mesh-skeleton-batch.py) on collections the tests generate: 1 rank and 2
# MPI ranks give the same outputs, faults are recorded while the batch goes on, a killed and an
# interrupted batch resume, a rank that dies or hangs is reported. FaultyMeshSkeleton.py stands in
# for mesh-skeleton to hang or crash.
find_program(MESHSKELETON_PVBATCH pvbatch HINTS "${ParaView_PREFIX_PATH}/bin")
find_program(MESHSKELETON_MPIEXEC NAMES mpiexec mpirun)
set(_batch_arguments --bin "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_BINDIR}"
  --data "${CMAKE_CURRENT_SOURCE_DIR}/../Data")
add_test(NAME MeshSkeleton.BatchCollection
  COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/TestBatchCollection.py"
    "${CMAKE_CURRENT_BINARY_DIR}/BatchCollection")
add_test(NAME MeshSkeleton.BatchResume
  COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/TestBatchResume.py"
    ${_batch_arguments} --work "${CMAKE_CURRENT_BINARY_DIR}/BatchResume")
if (MESHSKELETON_PVBATCH AND MESHSKELETON_MPIEXEC)
  add_test(NAME MeshSkeleton.BatchRanks
    COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/TestBatchRanks.py"
      ${_batch_arguments} --work "${CMAKE_CURRENT_BINARY_DIR}/BatchRanks"
      --pvbatch "${MESHSKELETON_PVBATCH}" --mpiexec "${MESHSKELETON_MPIEXEC}")
  # A rank's pvbatch killed or hung while it runs a mesh: reported, and the batch ends.
  add_test(NAME MeshSkeleton.BatchLostRank
    COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/TestBatchLostRank.py"
      ${_batch_arguments} --work "${CMAKE_CURRENT_BINARY_DIR}/BatchLostRank"
      --pvbatch "${MESHSKELETON_PVBATCH}" --mpiexec "${MESHSKELETON_MPIEXEC}")
  # Two ranks take both cores; the contact sheet needs the display like the image tests.
  set_tests_properties(MeshSkeleton.BatchRanks PROPERTIES RUN_SERIAL TRUE
    RESOURCE_LOCK xdisplay LABELS Rendering)
  set_tests_properties(MeshSkeleton.BatchLostRank PROPERTIES RUN_SERIAL TRUE)
endif ()
