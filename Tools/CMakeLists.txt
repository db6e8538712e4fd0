# The command line tool `mesh-skeleton`, built into build/bin and installed, and the picture of a
# skeleton over its mesh (SkeletonView), which the skeleton's image tests use too.
file(RELATIVE_PATH _meshskeleton_bin_to_lib
  "/prefix/${CMAKE_INSTALL_BINDIR}" "/prefix/${CMAKE_INSTALL_LIBDIR}")

# The picture is a shared library with all of VTK's rendering: the image tests link it, and
# mesh-skeleton loads it (SkeletonViewLoader) only for --png, so that a run without a picture loads
# no rendering or OpenGL library. It is installed beside MeshSkeletonFilters, which it links.
add_library(MeshSkeletonView SHARED SkeletonView.cxx)
target_include_directories(MeshSkeletonView PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(MeshSkeletonView PUBLIC VTK::CommonCore VTK::CommonDataModel
  PRIVATE MeshSkeleton::Filters VTK::FiltersCore VTK::FiltersSources VTK::IOImage VTK::RenderingCore
  VTK::RenderingOpenGL2)
vtk_module_autoinit(TARGETS MeshSkeletonView MODULES VTK::RenderingOpenGL2)
set_target_properties(MeshSkeletonView PROPERTIES INSTALL_RPATH "$ORIGIN")
install(TARGETS MeshSkeletonView LIBRARY DESTINATION "${CMAKE_INSTALL_LIBDIR}")

add_executable(mesh-skeleton mesh-skeleton.cxx HugePageRestart.cxx SkeletonViewLoader.cxx)
target_link_libraries(mesh-skeleton PRIVATE MeshSkeleton::Filters MeshSkeletonIO VTK::IOXML
  VTK::CommonCore VTK::CommonMisc ${CMAKE_DL_LIBS})
# Built after the picture library it loads, whose file name it is given, and the way from its
# own folder to the library's (the same in the build tree, which mirrors the installed layout).
add_dependencies(mesh-skeleton MeshSkeletonView)
target_compile_definitions(mesh-skeleton PRIVATE MESHSKELETON_VERSION="${PROJECT_VERSION}"
  MESHSKELETON_VIEW_LIBRARY="$<TARGET_FILE_NAME:MeshSkeletonView>"
  MESHSKELETON_BIN_TO_LIB="${_meshskeleton_bin_to_lib}")
set_target_properties(mesh-skeleton PROPERTIES INSTALL_RPATH "$ORIGIN/${_meshskeleton_bin_to_lib}")
install(TARGETS mesh-skeleton RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")

# The batch driver `mesh-skeleton-batch.py` (pvbatch, or /usr/bin/python3 on one process) and its
# package, copied beside mesh-skeleton in build/bin, which it runs for each mesh, and installed
# there too.
set(_batch_files mesh-skeleton-batch.py meshskeleton_batch/__init__.py
  meshskeleton_batch/collection.py meshskeleton_batch/contact_sheet.py
  meshskeleton_batch/distribution.py meshskeleton_batch/progress.py
  meshskeleton_batch/runner.py meshskeleton_batch/summary.py)
set(_batch_copies)
foreach (_file IN LISTS _batch_files)
  set(_copy "${CMAKE_RUNTIME_OUTPUT_DIRECTORY}/${_file}")
  add_custom_command(OUTPUT "${_copy}"
    COMMAND "${CMAKE_COMMAND}" -E copy "${CMAKE_CURRENT_SOURCE_DIR}/${_file}" "${_copy}"
    DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/${_file}")
  list(APPEND _batch_copies "${_copy}")
endforeach ()
add_custom_target(mesh-skeleton-batch ALL DEPENDS ${_batch_copies} mesh-skeleton)
install(PROGRAMS mesh-skeleton-batch.py DESTINATION "${CMAKE_INSTALL_BINDIR}")
list(FILTER _batch_files INCLUDE REGEX "^meshskeleton_batch/")
install(FILES ${_batch_files} DESTINATION "${CMAKE_INSTALL_BINDIR}/meshskeleton_batch")
