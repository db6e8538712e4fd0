# What vtkMeshPreparation computes on the cleaned mesh: the triangles to drop, the topology
# report, and closed components turned outward (after vtkMeshPreparation made the windings
# consistent with vtkPolyDataNormals); and the repair stage's decisions and voxel and patch work.
meshskeleton_add_core_library(Preparation
  SOURCES DroppedTriangles.cxx EnclosedVoxels.cxx MeshTopology.cxx PatchFairing.cxx
    RepairPlan.cxx TriangleOrientation.cxx VoxelDilation.cxx
  DEPENDS MeshSkeletonCommon)
