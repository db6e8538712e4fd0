# The Python package `meshskeleton`: the wrapped classes of MeshSkeleton::Filters, importable beside
# ParaView's `vtkmodules` in /usr/bin/python3 and in pvpython.
set(MESHSKELETON_PYTHON_DESTINATION
  "${CMAKE_INSTALL_LIBDIR}/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/dist-packages"
  CACHE STRING "Where the meshskeleton Python package goes, relative to the prefix and build tree")
mark_as_advanced(MESHSKELETON_PYTHON_DESTINATION)

vtk_module_wrap_python(
  MODULES             MeshSkeleton::Filters
  TARGET              MeshSkeleton::Python
  PYTHON_PACKAGE      "meshskeleton"
  MODULE_DESTINATION  "${MESHSKELETON_PYTHON_DESTINATION}"
  CMAKE_DESTINATION   "${CMAKE_INSTALL_LIBDIR}/cmake/MeshSkeleton"
  LIBRARY_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  INSTALL_HEADERS     OFF
  BUILD_STATIC        OFF)

# The extension module finds libMeshSkeletonFilters beside the installed prefix's lib directory.
file(RELATIVE_PATH _meshskeleton_python_to_lib
  "/prefix/${MESHSKELETON_PYTHON_DESTINATION}/meshskeleton" "/prefix/${CMAKE_INSTALL_LIBDIR}")
set_target_properties(MeshSkeletonFiltersPython PROPERTIES
  INSTALL_RPATH "$ORIGIN/${_meshskeleton_python_to_lib}")

# The package's pure-Python modules: Filters/meshskeleton_<module>.py -> meshskeleton/<module>.py.
foreach (_meshskeleton_module IN ITEMS init convenience)
  set(_meshskeleton_file "${_meshskeleton_module}.py")
  if (_meshskeleton_module STREQUAL "init")
    set(_meshskeleton_file "__init__.py")
  endif ()
  set(_meshskeleton_file
    "${CMAKE_BINARY_DIR}/${MESHSKELETON_PYTHON_DESTINATION}/meshskeleton/${_meshskeleton_file}")
  configure_file("${CMAKE_SOURCE_DIR}/Filters/meshskeleton_${_meshskeleton_module}.py"
    "${_meshskeleton_file}" COPYONLY)
  install(FILES "${_meshskeleton_file}"
    DESTINATION "${MESHSKELETON_PYTHON_DESTINATION}/meshskeleton")
endforeach ()
