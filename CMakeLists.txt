# MeshSkeleton: curve skeletons of closed triangle meshes, as a VTK module with a ParaView plugin.
#
# This file plays two roles, because vtk.module sits beside it:
#  - when `vtk_module_build` adds the module (inside a VTK source tree as a remote module, or from
#    the standalone build below), `_vtk_build_module` is defined and only the module is declared;
#  - otherwise it is the standalone project: it finds ParaView 5.11 (and its VTK), builds the
#    module, its Python package `meshskeleton`, the ParaView plugin, the tool, examples and tests.
cmake_minimum_required(VERSION 3.12)

if (DEFINED _vtk_build_module)
  include("${CMAKE_CURRENT_LIST_DIR}/Filters/MeshSkeletonModule.cmake")
  return ()
endif ()

# C is needed too: ParaView's HDF5 probe compiles C.
project(MeshSkeleton VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if (NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif ()

include(GNUInstallDirs)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_BINDIR}")
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")

option(BUILD_SHARED_LIBS "Build shared libraries (ParaView plugins and Python need them)" ON)
option(BUILD_TESTING "Build the tests" ON)
option(MESHSKELETON_BUILD_PLUGIN "Build the ParaView plugin" ON)
option(MESHSKELETON_WRAP_PYTHON "Build the Python package meshskeleton" ON)
option(MESHSKELETON_BUILD_EXAMPLES "Build the examples" ON)
if (NOT BUILD_SHARED_LIBS)
  message(FATAL_ERROR "MeshSkeleton must be built with BUILD_SHARED_LIBS=ON: the ParaView plugin "
    "and the Python package load the module at run time.")
endif ()

find_package(ParaView 5.11 REQUIRED)
if (NOT PARAVIEW_USE_PYTHON)
  set(MESHSKELETON_WRAP_PYTHON OFF)
endif ()

# The module declaration lives in Filters/MeshSkeletonModule.cmake and is read from this file when
# vtk_module_build adds the module directory. vtk_module_build cannot add the top-level source
# directory to itself, so the standalone build hands it a stand-in module directory in the build
# tree, holding a copy of vtk.module and a CMakeLists.txt that includes this file.
set(_meshskeleton_module_dir "${CMAKE_BINARY_DIR}/MeshSkeletonModule")
configure_file("${CMAKE_SOURCE_DIR}/vtk.module" "${_meshskeleton_module_dir}/vtk.module" COPYONLY)
file(WRITE "${_meshskeleton_module_dir}/CMakeLists.txt.in"
  "include(\"${CMAKE_SOURCE_DIR}/CMakeLists.txt\")\n")
configure_file("${_meshskeleton_module_dir}/CMakeLists.txt.in"
  "${_meshskeleton_module_dir}/CMakeLists.txt" COPYONLY)

vtk_module_scan(
  MODULE_FILES        "${_meshskeleton_module_dir}/vtk.module"
  REQUEST_MODULES     MeshSkeleton::Filters
  PROVIDES_MODULES    meshskeleton_modules
  ENABLE_TESTS        OFF)

vtk_module_build(
  MODULES             ${meshskeleton_modules}
  INSTALL_EXPORT      MeshSkeleton
  TARGET_NAMESPACE    MeshSkeleton
  CMAKE_DESTINATION   "${CMAKE_INSTALL_LIBDIR}/cmake/MeshSkeleton"
  HEADERS_DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}/MeshSkeleton"
  VERSION             "${PROJECT_VERSION}"
  SOVERSION           "0"
  TEST_DIRECTORY_NAME "NONE")

if (MESHSKELETON_WRAP_PYTHON)
  include("${CMAKE_SOURCE_DIR}/CMake/MeshSkeletonPython.cmake")
endif ()

if (MESHSKELETON_BUILD_PLUGIN)
  paraview_plugin_scan(
    PLUGIN_FILES      "${CMAKE_SOURCE_DIR}/ParaViewPlugin/paraview.plugin"
    PROVIDES_PLUGINS  meshskeleton_plugins
    ENABLE_BY_DEFAULT ON)
  paraview_plugin_build(
    PLUGINS           ${meshskeleton_plugins}
    TARGET            MeshSkeletonParaViewPlugins
    LIBRARY_SUBDIRECTORY "paraview-5.11/plugins"
    PLUGINS_FILE_NAME "meshskeleton.plugins.xml"
    AUTOLOAD          "")
endif ()

add_subdirectory(Tools)

if (MESHSKELETON_BUILD_EXAMPLES)
  add_subdirectory(Examples)
endif ()

if (BUILD_TESTING)
  include(CTest)
  add_subdirectory(Testing)
endif ()

include("${CMAKE_SOURCE_DIR}/CMake/MeshSkeletonPackage.cmake")
