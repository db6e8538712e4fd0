# The whole pipeline on one connected mesh, sharing the stages' work, and the filters' defaults
# that no stage holds.
meshskeleton_add_core_library(Pipeline
  SOURCES FilterDefaults.cxx MeshProxy.cxx SkeletonPipeline.cxx
  DEPENDS MeshSkeletonSkeleton)
