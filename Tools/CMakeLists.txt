# The command line tool `mesh-skeleton`, built into build/bin and installed, and the picture of a
# skeleton over its mesh (SkeletonView), which the skeleton's image tests use too.
add_library(MeshSkeletonView STATIC SkeletonView.cxx)
target_include_directories(MeshSkeletonView PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(MeshSkeletonView PUBLIC VTK::CommonCore VTK::CommonDataModel
  PRIVATE VTK::FiltersCore VTK::FiltersSources VTK::IOImage VTK::RenderingCore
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
