# Geodesic distances on the surface: one solver interface, its methods, many sources at once.
meshskeleton_add_core_library(Geodesics
  SOURCES
    GeodesicSolver.cxx DijkstraGeodesics.cxx HeatGeodesics.cxx IntrinsicDelaunay.cxx
    SparseCholesky.cxx LongEdgeSplitting.cxx FastMarchingGeodesics.cxx ExactGeodesics.cxx
    MultiSourceGeodesics.cxx SurfacePaths.cxx
  DEPENDS MeshSkeletonCommon)
# CHOLMOD's supernodal Cholesky makes the heat method's set-up several times faster than Eigen's
# SimplicialLDLT, which stays as the fallback. Debian's SuiteSparse ships no CMake config, hence
# the plain find_path/find_library. Only SparseCholesky.cxx sees CHOLMOD.
find_path(MESHSKELETON_CHOLMOD_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse)
find_library(MESHSKELETON_CHOLMOD_LIBRARY cholmod)
mark_as_advanced(MESHSKELETON_CHOLMOD_INCLUDE_DIR MESHSKELETON_CHOLMOD_LIBRARY)
if (MESHSKELETON_CHOLMOD_INCLUDE_DIR AND MESHSKELETON_CHOLMOD_LIBRARY)
  set_source_files_properties(SparseCholesky.cxx PROPERTIES
    COMPILE_DEFINITIONS MESHSKELETON_HAVE_CHOLMOD
    INCLUDE_DIRECTORIES "${MESHSKELETON_CHOLMOD_INCLUDE_DIR}")
  target_link_libraries(MeshSkeletonGeodesics PRIVATE "${MESHSKELETON_CHOLMOD_LIBRARY}"
    ${CMAKE_DL_LIBS})
else ()
  message(STATUS "MeshSkeleton: CHOLMOD not found; the heat method factorizes with Eigen (slower)")
endif ()
