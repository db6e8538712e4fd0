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

#include <functional>
#include <vector>

namespace meshskeleton
{

/**
 * Landmark MDS of the `numberOfVertices` vertices that `solver` measures: single rows for the
 * farthest-point sampling, batches of rows in parallel through `parallelFor` (empty: the default
 * std::thread one), which also runs the embedding's own loops. `shouldStop` (may be empty) is
 * asked before each batch; when it answers true the batch is skipped and the core's next
 * progress call (`progress`) should abort.
 */
LandmarkMDSResult ComputeMeshEmbedding(const GeodesicSolver& solver, int numberOfVertices,
  const LandmarkMDSParameters& parameters, const ParallelFor& parallelFor = ParallelFor(),
  const ProgressFunction& progress = ProgressFunction(),
  const std::function<bool()>& shouldStop = std::function<bool()>());

/**
 * Same on `mesh` (the mesh `solver` measures), which also allows parameters.Sampling to choose
 * the landmarks on the edge graph (SampleLandmarksOnEdgeGraph, FarthestPointSampling.h) and then to
 * compute all their rows at once, in parallel, instead of sampling on the solver's rows one round
 * after the other. The result's SelectionSeconds includes the sampling.
 */
LandmarkMDSResult ComputeMeshEmbedding(const GeodesicSolver& solver, const TriangleMesh& mesh,
  const LandmarkMDSParameters& parameters, const ParallelFor& parallelFor = ParallelFor(),
  const ProgressFunction& progress = ProgressFunction(),
  const std::function<bool()>& shouldStop = std::function<bool()>());

} // namespace meshskeleton

#endif
