# The whole pipeline on one connected mesh, sharing the stages' work.
meshskeleton_add_core_library(Pipeline
  SOURCES CurveSkeleton.cxx
  DEPENDS MeshSkeletonSkeleton)
