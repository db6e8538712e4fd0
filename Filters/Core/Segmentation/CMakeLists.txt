# Feature points and the core/branch segmentation, with the minimum-cut boundary refinement.
# qhull's reentrant library computes the convex hulls of S_MDS and of its mirror image;
# Boost.Graph's boykov_kolmogorov_max_flow (header-only) cuts the refinement's bands.
find_package(Qhull CONFIG REQUIRED)
find_package(Boost REQUIRED)
meshskeleton_add_core_library(Segmentation
  SOURCES
    ConvexHull.cxx FeaturePoints.cxx ProminentSegmentation.cxx BoundaryRefinement.cxx
    SegmentationStage.cxx
  DEPENDS MeshSkeletonEmbedding
  PRIVATE_DEPENDS Qhull::qhull_r Boost::headers)
