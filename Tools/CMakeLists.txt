# The command line tool `mesh-skeleton`, built into build/bin and installed, and the picture of a
# skeleton over its mesh (SkeletonView), which the skeleton's image tests use too.
add_library(MeshSkeletonView STATIC SkeletonView.cxx)
target_include_directories(MeshSkeletonView PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(MeshSkeletonView PUBLIC VTK::CommonCore VTK::CommonDataModel
  PRIVATE MeshSkeleton::Filters VTK::FiltersCore VTK::FiltersSources VTK::IOImage VTK::RenderingCore
  VTK::RenderingOpenGL2)
vtk_module_autoinit(TARGETS MeshSkeletonView MODULES VTK::RenderingOpenGL2)

add_executable(mesh-skeleton mesh-skeleton.cxx)
target_link_libraries(mesh-skeleton PRIVATE MeshSkeleton::Filters MeshSkeletonIO MeshSkeletonView VTK::IOXML
  VTK::CommonCore)
vtk_module_autoinit(TARGETS mesh-skeleton MODULES VTK::RenderingOpenGL2)
target_compile_definitions(mesh-skeleton PRIVATE MESHSKELETON_VERSION="${PROJECT_VERSION}")
file(RELATIVE_PATH _meshskeleton_bin_to_lib
  "/prefix/${CMAKE_INSTALL_BINDIR}" "/prefix/${CMAKE_INSTALL_LIBDIR}")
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
