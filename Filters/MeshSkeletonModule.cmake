# Declaration of the MeshSkeleton::Filters module, read by the top-level CMakeLists.txt when
# vtk_module_build adds the module. Paths are absolute because the module directory may be the
# stand-in one that the standalone build writes into its build tree.
set(_meshskeleton_filters_dir "${CMAKE_CURRENT_LIST_DIR}")

# The numerical cores: plain C++17 and Eigen, no VTK. A static library of their own, so that the
# core tests and benchmarks link them without the pipeline.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
# qhull's reentrant library computes the convex hulls of S_MDS and of its mirror image.
find_package(Qhull CONFIG REQUIRED)
# Boost.Graph's boykov_kolmogorov_max_flow (header-only) cuts the bands of the boundary
# refinement (BoundaryRefinement.h).
find_package(Boost REQUIRED)
set(_meshskeleton_core_sources
  Core/TriangleMesh.cxx
  Core/DijkstraGeodesics.cxx
  Core/HeatGeodesics.cxx
  Core/LongEdgeSplitting.cxx
  Core/ExactGeodesics.cxx
  Core/FastMarchingGeodesics.cxx
  Core/GeodesicSolver.cxx
  Core/MultiSourceGeodesics.cxx
  Core/SurfacePaths.cxx
  Core/LandmarkMDS.cxx
  Core/ProcrustesAlignment.cxx
  Core/NodeRings.cxx
  Core/BranchSkeleton.cxx
  Core/SkeletonTree.cxx
  Core/MeshComponents.cxx
  Core/MeshEmbedding.cxx
  Core/ConvexHull.cxx
  Core/FeaturePoints.cxx
  Core/ProminentSegmentation.cxx
  Core/BoundaryRefinement.cxx
  Core/PrincipalCurve.cxx
  Core/CentralRings.cxx
  Core/InsideMesh.cxx
  Core/SegmentationStage.cxx
  Core/SkeletonStage.cxx
  Core/CurveSkeleton.cxx)
list(TRANSFORM _meshskeleton_core_sources PREPEND "${_meshskeleton_filters_dir}/")
if (NOT TARGET MeshSkeletonCore)
  add_library(MeshSkeletonCore STATIC ${_meshskeleton_core_sources})
  target_include_directories(MeshSkeletonCore PUBLIC "${_meshskeleton_filters_dir}/Core")
  # PUBLIC: the core is static, so its users link what it uses.
  target_link_libraries(MeshSkeletonCore PUBLIC Eigen3::Eigen Qhull::qhull_r)
  target_link_libraries(MeshSkeletonCore PRIVATE Boost::headers)
  find_package(Threads REQUIRED)
  target_link_libraries(MeshSkeletonCore PUBLIC Threads::Threads)
  set_target_properties(MeshSkeletonCore PROPERTIES POSITION_INDEPENDENT_CODE ON)
  target_compile_features(MeshSkeletonCore PUBLIC cxx_std_17)
  target_compile_definitions(MeshSkeletonCore PRIVATE MESHSKELETON_HAVE_EXACT)
  # CHOLMOD's supernodal Cholesky makes the heat method's set-up several times faster than
  # Eigen's SimplicialLDLT, which stays as the fallback. Debian's SuiteSparse ships no CMake
  # config, hence the plain find_path/find_library.
  find_path(MESHSKELETON_CHOLMOD_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse)
  find_library(MESHSKELETON_CHOLMOD_LIBRARY cholmod)
  mark_as_advanced(MESHSKELETON_CHOLMOD_INCLUDE_DIR MESHSKELETON_CHOLMOD_LIBRARY)
  if (MESHSKELETON_CHOLMOD_INCLUDE_DIR AND MESHSKELETON_CHOLMOD_LIBRARY)
    target_compile_definitions(MeshSkeletonCore PRIVATE MESHSKELETON_HAVE_CHOLMOD)
    target_include_directories(MeshSkeletonCore SYSTEM PRIVATE "${MESHSKELETON_CHOLMOD_INCLUDE_DIR}")
    target_link_libraries(MeshSkeletonCore PRIVATE "${MESHSKELETON_CHOLMOD_LIBRARY}" ${CMAKE_DL_LIBS})
  else ()
    message(STATUS "MeshSkeleton: CHOLMOD not found; the heat method factorises with Eigen (slower)")
  endif ()
endif ()

set(_meshskeleton_classes
  vtkErrorMessageObserver
  vtkMDSEmbedding
  vtkMeshPreparation
  vtkMeshSkeleton
  vtkMeshFileReader
  vtkMeshGeodesicDistance
  vtkNodeRingSkeleton
  vtkProminentSegmentation
  vtkSegmentationSettingsAlgorithm
  vtkOFFReader)

set(_meshskeleton_sources)
set(_meshskeleton_headers)
foreach (_meshskeleton_class IN LISTS _meshskeleton_classes)
  list(APPEND _meshskeleton_sources "${_meshskeleton_filters_dir}/${_meshskeleton_class}.cxx")
  list(APPEND _meshskeleton_headers "${_meshskeleton_filters_dir}/${_meshskeleton_class}.h")
endforeach ()

vtk_module_add_module(MeshSkeleton::Filters
  SOURCES ${_meshskeleton_sources}
    "${_meshskeleton_filters_dir}/MeshSkeletonFilterUtilities.cxx"
  HEADERS ${_meshskeleton_headers}
  PRIVATE_HEADERS "${_meshskeleton_filters_dir}/MeshSkeletonFilterUtilities.h")
vtk_module_include(MeshSkeleton::Filters
  PUBLIC "$<BUILD_INTERFACE:${_meshskeleton_filters_dir}>")
vtk_module_link(MeshSkeleton::Filters
  PRIVATE "$<BUILD_INTERFACE:MeshSkeletonCore>")
