# What the tests and benchmarks share.
# Synthetic meshes (spheres, planes, tori) on the cores alone.
add_library(MeshSkeletonTestSupport STATIC SyntheticMeshes.cxx)
target_include_directories(MeshSkeletonTestSupport PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(MeshSkeletonTestSupport PUBLIC MeshSkeletonCore)
# Synthetic articulated shapes with known axes (VTK contours an implicit union of limbs).
add_library(MeshSkeletonTestShapes STATIC ArticulatedShapes.cxx OFFWriting.cxx RepairShapes.cxx
  SkeletonMetrics.cxx)
target_link_libraries(MeshSkeletonTestShapes PUBLIC MeshSkeletonTestSupport
  VTK::CommonCore VTK::CommonDataModel VTK::CommonExecutionModel VTK::FiltersCore
  VTK::FiltersGeneral VTK::FiltersModeling VTK::FiltersSources MeshSkeleton::Filters)
add_executable(WriteArticulatedShape WriteArticulatedShape.cxx)
target_link_libraries(WriteArticulatedShape PRIVATE MeshSkeletonTestShapes)
# Meshes that need the repair (soups of boxes, holed and low-poly shapes), for tests and pictures.
add_executable(WriteRepairShape WriteRepairShape.cxx)
target_link_libraries(WriteRepairShape PRIVATE MeshSkeletonTestShapes)
