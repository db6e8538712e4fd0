# Builds MeshSkeleton the way a VTK source tree builds a remote module: another project scans
# MeshSkeleton's vtk.module and vtk_module_build adds MeshSkeleton's top-level directory as the
# module's directory. Used by the MeshSkeleton.AsVTKModule test:
#   cmake -S Testing/ModuleBuild -B /tmp/module-build -DMESHSKELETON_SOURCE_DIR=$PWD
cmake_minimum_required(VERSION 3.12)
project(MeshSkeletonAsModule LANGUAGES C CXX)
set(CMAKE_CXX_STANDARD 17)
include(GNUInstallDirs)
find_package(ParaView 5.11 REQUIRED)
vtk_module_scan(
  MODULE_FILES     "${MESHSKELETON_SOURCE_DIR}/vtk.module"
  REQUEST_MODULES  MeshSkeleton::Filters
  PROVIDES_MODULES _modules)
vtk_module_build(MODULES ${_modules})
add_executable(UseModule UseModule.cxx)
target_link_libraries(UseModule PRIVATE MeshSkeleton::Filters)
