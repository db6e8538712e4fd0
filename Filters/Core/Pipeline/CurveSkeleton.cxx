// SPDX-License-Identifier: BSD-3-Clause
#include "CurveSkeleton.h"

#include "SegmentationStage.h"
#include "SkeletonStage.h"
#include "TriangleMesh.h"

#include <utility>

namespace meshskeleton
{

CurveSkeletonResult ComputeCurveSkeleton(const TriangleMesh& mesh,
  const CurveSkeletonParameters& parameters, const ParallelFor& parallelFor,
  const ProgressFunction& progress)
{
  CurveSkeletonResult result;
  auto fail = [&result](const std::string& error)
  {
    result.Success = false;
    result.Error = error;
    return result;
  };
  if (mesh.GetNumberOfVertices() < 4 || mesh.GetNumberOfTriangles() < 4)
  {
    return fail("The mesh is too small for a skeleton (fewer than 4 vertices or triangles).");
  }

  // Geodesics, S_MDS and the segmentation into S_0 and S_i (sections 3, 4 and 5.1): the first
  // 70% of the progress.
  SegmentationStageParameters segmentationParameters;
  segmentationParameters.Geodesic = parameters.Geodesic;
  segmentationParameters.GeodesicParameters = parameters.GeodesicParameters;
  segmentationParameters.HeatAccuracyTolerance = parameters.HeatAccuracyTolerance;
  segmentationParameters.MDS = parameters.MDS;
  segmentationParameters.Segmentation = parameters.Segmentation;
  segmentationParameters.RefineBoundaries = parameters.RefineBoundaries;
  segmentationParameters.Refinement = parameters.Refinement;
  SegmentationStageResult segmentation = ComputeSegmentationStage(mesh, segmentationParameters,
    parallelFor, [&](double fraction) { return !progress || progress(0.7 * fraction); });
  result.GeodesicSeconds = segmentation.GeodesicSeconds;
  result.MDSSeconds = segmentation.MDSSeconds;
  result.SegmentationSeconds = segmentation.SegmentationSeconds;
  result.RefinementSeconds = segmentation.RefinementSeconds;
  if (!segmentation.Success)
  {
    return fail(segmentation.Error);
  }
  result.Embedding = std::move(segmentation.Embedding);
  result.LandmarkIds = std::move(segmentation.LandmarkIds);
  result.NormalizedStressBefore = segmentation.NormalizedStressBefore;
  result.NormalizedStressAfter = segmentation.NormalizedStressAfter;
  result.Segmentation = std::move(segmentation.Segmentation);
  result.Refinement = std::move(segmentation.Refinement);

  // Node rings, branch polylines, the core's curve and the tree (sections 5.2, 5.3 and 7).
  SkeletonStageParameters skeletonParameters;
  skeletonParameters.NodeRings = parameters.NodeRings;
  skeletonParameters.Branches = parameters.Branches;
  skeletonParameters.CentralRings = parameters.CentralRings;
  skeletonParameters.RoundCoreAxisRatio = parameters.RoundCoreAxisRatio;
  skeletonParameters.CoreCurve = parameters.CoreCurve;
  skeletonParameters.Tree = parameters.Tree;
  skeletonParameters.KeepInside = parameters.KeepInside;
  skeletonParameters.InsideSampleSpacing = parameters.InsideSampleSpacing;
  SkeletonStageResult skeleton = ComputeSkeletonStage(
    mesh, result.Segmentation, skeletonParameters,
    [&](double fraction) { return !progress || progress(0.7 + 0.3 * fraction); },
    &result.Embedding);
  result.Warnings = std::move(skeleton.Warnings);
  result.HeatCheck = segmentation.HeatCheck;
  if (!result.HeatCheck.Warning.empty())
  {
    result.Warnings.insert(result.Warnings.begin(), result.HeatCheck.Warning);
  }
  result.SkeletonSeconds = skeleton.SkeletonSeconds;
  if (!skeleton.Success)
  {
    return fail(skeleton.Error);
  }
  result.Branches = std::move(skeleton.Branches);
  result.Core = std::move(skeleton.Core);
  result.CoreCenterInside = skeleton.CoreCenterInside;
  result.Tree = std::move(skeleton.Tree);
  result.TreeStatistics = skeleton.TreeStatistics;
  result.NumberOfPointsMovedInside = skeleton.NumberOfPointsMovedInside;
  result.NumberOfCavityRings = skeleton.NumberOfCavityRings;
  result.NumberOfMovedRingSources = skeleton.NumberOfMovedRingSources;
  result.InsideFraction = skeleton.InsideFraction;
  result.Success = true;
  return result;
}

} // namespace meshskeleton
