# What vtkMeshPreparation computes on the cleaned mesh: the triangles to drop, the topology
# report, and the windings made consistent and outward.
meshskeleton_add_core_library(Preparation
  SOURCES DroppedTriangles.cxx MeshTopology.cxx TriangleOrientation.cxx
  DEPENDS MeshSkeletonCommon)
