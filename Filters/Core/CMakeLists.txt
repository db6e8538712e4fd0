# The numerical cores: plain C++17 and Eigen, no VTK. One static library per stage, each with the
# stages it depends on declared (as TTK's core/base modules), so that the build enforces the
# layering: a core can include only the headers of the libraries it links.
#
#   IO (file parsing, on its own)
#   Common ◄── Preparation
#     ▲
#   Geodesics ◄── Embedding ◄── Segmentation ◄── Skeleton ◄── Pipeline
#
#   Export (the skeleton's file formats) stands alone.
#
# MeshSkeletonCore is all of them, for the filters, tests and benchmarks.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Threads REQUIRED)

# meshskeleton_add_core_library(<Stage> SOURCES <file.cxx>... [DEPENDS <target>...]
#   [PRIVATE_DEPENDS <target>...]) adds the static library MeshSkeleton<Stage> from the sources of
# the folder <Stage>, whose headers its users include by name.
function (meshskeleton_add_core_library stage)
  cmake_parse_arguments(PARSE_ARGV 1 _arg "" "" "SOURCES;DEPENDS;PRIVATE_DEPENDS")
  set(_target "MeshSkeleton${stage}")
  list(TRANSFORM _arg_SOURCES PREPEND "${CMAKE_CURRENT_SOURCE_DIR}/")
  add_library(${_target} STATIC ${_arg_SOURCES})
  target_include_directories(${_target} PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
  # PUBLIC: the libraries are static, so their users link what they use.
  target_link_libraries(${_target} PUBLIC ${_arg_DEPENDS} PRIVATE ${_arg_PRIVATE_DEPENDS})
  set_target_properties(${_target} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  target_compile_features(${_target} PUBLIC cxx_std_17)
endfunction ()

if (NOT TARGET MeshSkeletonCore)
  foreach (_stage IN ITEMS Common IO Preparation Geodesics Embedding Segmentation Skeleton Pipeline
      Export)
    add_subdirectory("${CMAKE_CURRENT_SOURCE_DIR}/${_stage}"
      "${CMAKE_CURRENT_BINARY_DIR}/${_stage}")
  endforeach ()
  add_library(MeshSkeletonCore INTERFACE)
  target_link_libraries(MeshSkeletonCore INTERFACE MeshSkeletonIO MeshSkeletonPreparation
    MeshSkeletonPipeline MeshSkeletonExport)
endif ()
