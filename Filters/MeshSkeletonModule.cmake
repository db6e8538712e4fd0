# Declaration of the MeshSkeleton::Filters module, read by the top-level CMakeLists.txt when
# vtk_module_build adds the module. Paths are absolute because the module directory may be the
# stand-in one that the standalone build writes into its build tree.
set(_meshskeleton_filters_dir "${CMAKE_CURRENT_LIST_DIR}")

# The numerical cores (Filters/Core/<Stage>, one static library per stage), linked privately:
# the module's public headers expose no core type.
add_subdirectory("${_meshskeleton_filters_dir}/Core" "${CMAKE_CURRENT_BINARY_DIR}/Core")

set(_meshskeleton_classes
  vtkErrorMessageObserver
  vtkMDSEmbedding
  vtkMeshPreparation
  vtkMeshSkeleton
  vtkMeshSkeletonAlgorithm
  vtkMeshFileReader
  vtkMeshGeodesicDistance
  vtkNodeRingSkeleton
  vtkProminentSegmentation
  vtkSegmentationSettingsAlgorithm
  vtkOFFReader
  vtkSkeletonGraphWriter
  vtkSkeletonSWCWriter
  vtkSkeletonTGFWriter
  vtkSkeletonTubes
  vtkSkeletonWriter)

set(_meshskeleton_sources)
set(_meshskeleton_headers)
foreach (_meshskeleton_class IN LISTS _meshskeleton_classes)
  list(APPEND _meshskeleton_sources "${_meshskeleton_filters_dir}/${_meshskeleton_class}.cxx")
  list(APPEND _meshskeleton_headers "${_meshskeleton_filters_dir}/${_meshskeleton_class}.h")
endforeach ()

# Private/: the glue between the filters and the cores (conversion, the per-component driver,
# the SMP parallel-for, the output arrays, the settings-to-parameters mapping, the gathering of a
# mesh split across MPI ranks). Internal, as VTK's Private directories: compiled into the module,
# never installed, included by bare name from the module's own sources only.
set(_meshskeleton_private_classes
  ComponentDriver
  DataArrays
  DistributedMesh
  HoleFilling
  MeshConversion
  MeshSimplification
  ParameterMapping
  PartContact
  PolyDataInputGate
  PolygonMeshConversion
  SegmentationArrays
  SegmentationFigures
  SegmentationTransfer
  SkeletonFigures
  SkeletonGraphConversion
  SkeletonPolylines
  SMPParallelFor
  SurfaceRefinement
  SurfaceRepair
  SurfaceWrap)
set(_meshskeleton_private_dir "${_meshskeleton_filters_dir}/Private")
foreach (_meshskeleton_class IN LISTS _meshskeleton_private_classes)
  list(APPEND _meshskeleton_sources "${_meshskeleton_private_dir}/${_meshskeleton_class}.cxx")
  list(APPEND _meshskeleton_private_headers "${_meshskeleton_private_dir}/${_meshskeleton_class}.h")
endforeach ()

vtk_module_add_module(MeshSkeleton::Filters
  SOURCES ${_meshskeleton_sources}
  HEADERS ${_meshskeleton_headers}
  PRIVATE_HEADERS ${_meshskeleton_private_headers})
vtk_module_include(MeshSkeleton::Filters
  PUBLIC "$<BUILD_INTERFACE:${_meshskeleton_filters_dir}>"
  PRIVATE "$<BUILD_INTERFACE:${_meshskeleton_private_dir}>")
# meshoptimizer simplifies large meshes into the proxies of the intrinsic analysis.
find_package(meshoptimizer REQUIRED)
vtk_module_link(MeshSkeleton::Filters
  PRIVATE "$<BUILD_INTERFACE:MeshSkeletonCore>" meshoptimizer::meshoptimizer)
