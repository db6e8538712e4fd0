# Tests of the numerical cores (Filters/Core), one executable per stage's concerns, on the core
# libraries without the VTK pipeline (the segmentation's tests build their shapes with VTK).
foreach (_core_test IN ITEMS TestGeodesicCore TestExactGeodesics TestMDSCore TestBranchSkeleton
    TestSkeletonCurveCores TestProminentSegmentation TestBoundaryRefinement TestMeshTopology
    TestOutputFile)
  add_executable(${_core_test} ${_core_test}.cxx)
  target_link_libraries(${_core_test} PRIVATE MeshSkeletonTestSupport)
  if (_core_test MATCHES "^Test(ProminentSegmentation|BoundaryRefinement)$")
    target_link_libraries(${_core_test} PRIVATE MeshSkeletonTestShapes)
  endif ()
endforeach ()
add_test(NAME MeshSkeleton.Core.MeshTopology COMMAND TestMeshTopology)
add_test(NAME MeshSkeleton.Core.OutputFile COMMAND TestOutputFile "${_temp}/output-file")
add_test(NAME MeshSkeleton.Core.Geodesics COMMAND TestGeodesicCore)
# --quick leaves out the 163,842-vertex timing, which is a benchmark's job.
add_test(NAME MeshSkeleton.Core.ExactGeodesics COMMAND TestExactGeodesics --quick)
add_test(NAME MeshSkeleton.Core.MDS COMMAND TestMDSCore "${MESHSKELETON_SHARED_DATA_DIR}")
add_test(NAME MeshSkeleton.Core.BranchSkeleton COMMAND TestBranchSkeleton)
add_test(NAME MeshSkeleton.Core.SkeletonCurves COMMAND TestSkeletonCurveCores)
add_test(NAME MeshSkeleton.Core.ProminentSegmentation COMMAND TestProminentSegmentation)
add_test(NAME MeshSkeleton.Core.BoundaryRefinement COMMAND TestBoundaryRefinement)
