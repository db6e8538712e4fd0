# What vtkMeshPreparation computes on the cleaned mesh: the triangles to drop, the topology
# report, and closed components turned outward (after vtkMeshPreparation made the windings
# consistent with vtkPolyDataNormals).
meshskeleton_add_core_library(Preparation
  SOURCES DroppedTriangles.cxx MeshTopology.cxx TriangleOrientation.cxx
  DEPENDS MeshSkeletonCommon)
