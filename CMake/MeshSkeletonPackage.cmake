# `find_package(MeshSkeleton)` for C++ users of an installed MeshSkeleton: it finds ParaView (and
# so its VTK) first, then imports the MeshSkeleton::Filters module target.
include(CMakePackageConfigHelpers)
set(_meshskeleton_cmake_dir "${CMAKE_INSTALL_LIBDIR}/cmake/MeshSkeleton")
configure_package_config_file(
  "${CMAKE_SOURCE_DIR}/CMake/MeshSkeletonConfig.cmake.in"
  "${CMAKE_BINARY_DIR}/MeshSkeletonConfig.cmake"
  INSTALL_DESTINATION "${_meshskeleton_cmake_dir}")
write_basic_package_version_file("${CMAKE_BINARY_DIR}/MeshSkeletonConfigVersion.cmake"
  VERSION "${PROJECT_VERSION}" COMPATIBILITY SameMinorVersion)
install(FILES
  "${CMAKE_BINARY_DIR}/MeshSkeletonConfig.cmake"
  "${CMAKE_BINARY_DIR}/MeshSkeletonConfigVersion.cmake"
  DESTINATION "${_meshskeleton_cmake_dir}")
vtk_module_export_find_packages(
  CMAKE_DESTINATION "${_meshskeleton_cmake_dir}"
  FILE_NAME         "MeshSkeleton-vtk-module-find-packages.cmake"
  MODULES           ${meshskeleton_modules})
