// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file MeshEmbedding.h
 * @brief The MDS embedding S_MDS of one connected mesh with a geodesic solver as the distance
 *        oracle: the glue between GeodesicSolver and ComputeLandmarkMDS that vtkMDSEmbedding and
 *        the whole-pipeline core share.
 */
#ifndef MeshSkeleton_MeshEmbedding_h
#define MeshSkeleton_MeshEmbedding_h

#include "GeodesicSolver.h"
#include "LandmarkMDS.h"
#include "MultiSourceGeodesics.h"

#include <cstdint>
#include <functional>
#include <vector>

namespace meshskeleton
{

/**
 * Landmark MDS of the `numberOfVertices` vertices that `solver` measures: single rows for the
 * farthest-point sampling, batches of rows in parallel through `parallelFor` (empty: the default
 * std::thread one). `shouldStop` (may be empty) is asked before each batch; when it answers
 * true the batch is skipped and the core's next progress call (`progress`) should abort.
 */
LandmarkMDSResult ComputeMeshEmbedding(const GeodesicSolver& solver, int numberOfVertices,
  const LandmarkMDSParameters& parameters, const ParallelFor& parallelFor = ParallelFor(),
  const ProgressFunction& progress = ProgressFunction(),
  const std::function<bool()>& shouldStop = std::function<bool()>());

/**
 * Same on `mesh` (the mesh `solver` measures), which also allows parameters.Sampling to choose
 * the landmarks on the edge graph (SampleLandmarksOnEdgeGraph) and then to compute all their rows
 * at once, in parallel, instead of sampling on the solver's rows one round after the other.
 * The result's SelectionSeconds includes the sampling.
 */
LandmarkMDSResult ComputeMeshEmbedding(const GeodesicSolver& solver, const TriangleMesh& mesh,
  const LandmarkMDSParameters& parameters, const ParallelFor& parallelFor = ParallelFor(),
  const ProgressFunction& progress = ProgressFunction(),
  const std::function<bool()>& shouldStop = std::function<bool()>());

/**
 * `numberOfLandmarks` (clamped to the vertex count) farthest-point landmarks of the edge-graph
 * metric (shortest paths along edges): the first is vertex mt19937(seed)() mod N, as in
 * ComputeLandmarkMDS, and each further one is the vertex farthest from all landmarks so far
 * (lowest index among equals), so any prefix is a farthest-point sample too. Adding a landmark
 * runs Dijkstra only through the vertices it brings closer, so the whole sampling costs a few
 * Dijkstra sweeps, not L. Deterministic. `shouldStop` (may be empty) is asked after each landmark.
 */
std::vector<int> SampleLandmarksOnEdgeGraph(const TriangleMesh& mesh, int numberOfLandmarks,
  std::uint32_t seed, const std::function<bool()>& shouldStop = std::function<bool()>());

} // namespace meshskeleton

#endif
