// SPDX-License-Identifier: BSD-3-Clause
#include "SkeletonPipeline.h"

#include "TriangleMesh.h"

namespace meshskeleton
{

std::vector<std::string> SkeletonPipelineResult::GetWarnings() const
{
  std::vector<std::string> warnings;
  if (!this->Segmentation.HeatCheck.Warning.empty())
  {
    warnings.push_back(this->Segmentation.HeatCheck.Warning);
  }
  warnings.insert(warnings.end(), this->Skeleton.Warnings.begin(), this->Skeleton.Warnings.end());
  return warnings;
}

SkeletonPipelineResult ComputeSkeletonPipeline(const TriangleMesh& mesh,
  const SkeletonPipelineParameters& parameters, const ParallelFor& parallelFor,
  const ProgressFunction& progress)
{
  SkeletonPipelineResult result;
  if (mesh.GetNumberOfVertices() < 4 || mesh.GetNumberOfTriangles() < 4)
  {
    result.Error = "The mesh is too small for a skeleton (fewer than 4 vertices or triangles).";
    return result;
  }

  // Geodesics, S_MDS and the segmentation into S_0 and S_i (sections 3, 4 and 5.1): the first
  // 70% of the progress.
  constexpr double SegmentationShare = 0.7, SkeletonShare = 0.3;
  result.Segmentation = ComputeSegmentationStage(mesh, parameters.Segmentation, parallelFor,
    [&](double fraction) { return !progress || progress(SegmentationShare * fraction); });
  if (!result.Segmentation.Success)
  {
    result.Error = result.Segmentation.Error;
    return result;
  }

  // Node rings, branch polylines, the core's curve and the tree (sections 5.2, 5.3 and 7).
  result.Skeleton = ComputeSkeletonStage(
    mesh, result.Segmentation.Segmentation, parameters.Skeleton,
    [&](double fraction)
    { return !progress || progress(SegmentationShare + SkeletonShare * fraction); },
    &result.Segmentation.Embedding);
  result.Segmentation.Solver.reset();
  result.Success = result.Skeleton.Success;
  result.Error = result.Skeleton.Error;
  return result;
}

} // namespace meshskeleton
