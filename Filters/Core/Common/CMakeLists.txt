# What every stage uses: the triangle-mesh view and its components, disjoint sets, the
# edge-graph Dijkstra, points on a triangle, a vertex grid, the parallel-for, progress, timing.
meshskeleton_add_core_library(Common
  SOURCES TriangleMesh.cxx TriangleGeometry.cxx MeshComponents.cxx EdgeGraphDijkstra.cxx Parallel.cxx
  DEPENDS Eigen3::Eigen Threads::Threads)
