// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file SegmentationStage.h
 * @brief The first half of the skeleton pipeline on one connected triangle mesh: geodesic solver,
 *        MDS embedding S_MDS and prominent segmentation, sharing one solver and the landmark rows.
 *        Used by ComputeSkeletonPipeline (SkeletonPipeline.h) and by vtkProminentSegmentation.
 *
 * Two entry points:
 * - ComputeSegmentationStage runs the three steps from the mesh alone (the landmark rows of the
 *   MDS give the geodesic sums of the segmentation, as in the paper's pipeline).
 * - ComputeSegmentationFromEmbedding starts from an embedding computed elsewhere (the output of
 *   vtkMDSEmbedding): the landmark rows are not part of that output, so they are recomputed with
 *   the geodesic solver on the original coordinates, from the given landmark ids (the embedding's
 *   own, when known: then the result equals ComputeSegmentationStage's for the same solver) or,
 *   when none are given, from NumberOfLandmarks farthest-point landmarks.
 */
#ifndef MeshSkeleton_SegmentationStage_h
#define MeshSkeleton_SegmentationStage_h

#include "BoundaryRefinement.h"
#include "GeodesicSolver.h"
#include "LandmarkMDS.h"
#include "MultiSourceGeodesics.h"
#include "ProminentSegmentation.h"

#include <memory>
#include <string>
#include <vector>

namespace meshskeleton
{

class TriangleMesh;

struct SegmentationStageParameters
{
  GeodesicMethod Geodesic = GeodesicMethod::Heat;
  GeodesicSolverParameters GeodesicParameters;
  /// Heat only: a warning when its distances from vertex MDS.RandomSeed mod N deviate from fast
  /// marching's by more than this (CheckHeatAccuracy); 0 never checks.
  double HeatAccuracyTolerance = 0.05;
  LandmarkMDSParameters MDS;
  ProminentSegmentationParameters Segmentation;
  /// After the segmentation, move each connecting ring to a minimum cut in a band around it
  /// (BoundaryRefinement.h). Off by default (see DESIGN.md, Segmentation, for the measurements).
  bool RefineBoundaries = false;
  BoundaryRefinementParameters Refinement;
};

struct SegmentationStageResult
{
  bool Success = false;
  /// Why it failed ("aborted" when `progress` asked to stop); empty on success.
  std::string Error;

  /// The solver set up on the mesh (which it refers to), for later stages; null on failure.
  std::unique_ptr<GeodesicSolver> Solver;
  /// Heat's deviation from fast marching (-1 when not checked) and the warning above tolerance.
  HeatAccuracyCheck HeatCheck;
  /// S_MDS, one row per vertex (the given embedding for ComputeSegmentationFromEmbedding).
  Eigen::MatrixX3d Embedding;
  /// Sources of the landmark rows used for the geodesic sums.
  std::vector<int> LandmarkIds;
  double NormalizedStressBefore = 0.0; ///< MDS diagnostics (0 when the embedding was given)
  double NormalizedStressAfter = 0.0;

  ProminentSegmentationResult Segmentation;
  /// Counts and ring lengths of the boundary refinement (Success false when it did not run).
  BoundaryRefinementResult Refinement;

  double GeodesicSeconds = 0.0;     ///< solver set-up and heat's accuracy check
  double MDSSeconds = 0.0;          ///< embedding, or the landmark rows when it was given
  double SegmentationSeconds = 0.0; ///< ComputeProminentSegmentation and the refinement
  double RefinementSeconds = 0.0;   ///< the boundary refinement alone (0 when off)
};

/**
 * Solver, S_MDS and segmentation of `mesh` (one connected triangle mesh, original coordinates).
 * `progress` receives the fraction done (solver 1/7, embedding up to 6/7, segmentation 1) and
 * returns false to abort.
 */
SegmentationStageResult ComputeSegmentationStage(const TriangleMesh& mesh,
  const SegmentationStageParameters& parameters, const ParallelFor& parallelFor = ParallelFor(),
  const ProgressFunction& progress = ProgressFunction());

/**
 * Segmentation of `mesh` (original coordinates) from a given `embedding` (N x 3). The geodesic
 * sums come from the rows of `landmarkIds` (vertex indices of `mesh`), computed here with the
 * solver of `parameters.Geodesic`; when `landmarkIds` is empty, parameters.MDS.NumberOfLandmarks
 * farthest-point landmarks are chosen from vertex RandomSeed mod N. parameters.MDS is otherwise
 * unused.
 */
SegmentationStageResult ComputeSegmentationFromEmbedding(const TriangleMesh& mesh,
  const Eigen::MatrixX3d& embedding, const std::vector<int>& landmarkIds,
  const SegmentationStageParameters& parameters, const ParallelFor& parallelFor = ParallelFor(),
  const ProgressFunction& progress = ProgressFunction());

} // namespace meshskeleton

#endif
