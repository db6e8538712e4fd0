# The MDS embedding S_MDS of the geodesic metric: landmarks, classical MDS, SMACOF.
meshskeleton_add_core_library(Embedding
  SOURCES FarthestPointSampling.cxx ClassicalMDS.cxx Smacof.cxx LandmarkMDS.cxx MeshEmbedding.cxx
    ProcrustesAlignment.cxx
  DEPENDS MeshSkeletonGeodesics)
