# A C++ user of MeshSkeleton. Standalone:
#   cmake -S Examples/Cxx -B build-example -DCMAKE_PREFIX_PATH=/path/to/install
cmake_minimum_required(VERSION 3.12)
if (CMAKE_SOURCE_DIR STREQUAL CMAKE_CURRENT_SOURCE_DIR)
  project(MeshSkeletonExamples LANGUAGES C CXX)
  set(CMAKE_CXX_STANDARD 17)
  find_package(MeshSkeleton REQUIRED)
endif ()

add_executable(PrepareMesh PrepareMesh.cxx)
target_link_libraries(PrepareMesh PRIVATE MeshSkeleton::Filters)

add_executable(SkeletonByStages SkeletonByStages.cxx)
target_link_libraries(SkeletonByStages PRIVATE MeshSkeleton::Filters VTK::IOXML)
