# The CGAL peer of BenchmarkScaling.py: CGAL's mean-curvature-flow skeleton with its defaults, built
# by the benchmark in a scratch folder (not part of MeshSkeleton's build; needs libcgal-dev).
cmake_minimum_required(VERSION 3.12)
project(MeshSkeletonCGALPeer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
if (NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif ()
find_package(CGAL REQUIRED)
find_package(Eigen3 3.2 REQUIRED NO_MODULE)
include(CGAL_Eigen3_support)
add_executable(CGALSkeleton CGALSkeleton.cxx)
target_link_libraries(CGALSkeleton PRIVATE CGAL::CGAL CGAL::Eigen3_support)
