# Node rings and branch polylines, the core's curve, staying inside, the joined tree.
meshskeleton_add_core_library(Skeleton
  SOURCES
    NodeRings.cxx BranchSkeleton.cxx CentralRings.cxx PrincipalCurve.cxx InsideMesh.cxx
    SkeletonTree.cxx SkeletonFairing.cxx TrunkPieces.cxx SkeletonStage.cxx
  DEPENDS MeshSkeletonSegmentation)
