# The command line tool `mesh-skeleton`, built into build/bin and installed.
add_executable(mesh-skeleton mesh-skeleton.cxx)
target_link_libraries(mesh-skeleton PRIVATE MeshSkeleton::Filters VTK::IOXML VTK::CommonCore)
target_compile_definitions(mesh-skeleton PRIVATE MESHSKELETON_VERSION="${PROJECT_VERSION}")
file(RELATIVE_PATH _meshskeleton_bin_to_lib
  "/prefix/${CMAKE_INSTALL_BINDIR}" "/prefix/${CMAKE_INSTALL_LIBDIR}")
set_target_properties(mesh-skeleton PROPERTIES INSTALL_RPATH "$ORIGIN/${_meshskeleton_bin_to_lib}")
install(TARGETS mesh-skeleton RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
