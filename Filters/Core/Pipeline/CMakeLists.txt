# The whole pipeline on one connected mesh, sharing the stages' work.
meshskeleton_add_core_library(Pipeline
  SOURCES SkeletonPipeline.cxx
  DEPENDS MeshSkeletonSkeleton)
