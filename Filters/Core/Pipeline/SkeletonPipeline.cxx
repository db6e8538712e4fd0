// SPDX-License-Identifier: BSD-3-Clause
#include "SkeletonPipeline.h"

#include "Parallel.h"
#include "Timer.h"
#include "TriangleMesh.h"
#include "UnitScale.h"

#include <algorithm>
#include <cmath>

namespace meshskeleton
{

namespace
{

/// Multiplies every length that `result` holds by 2^`exponent`: positions, radii, geodesic
/// levels, the embedding and its mirror, and the lengths of the figures.
void ScaleLengths(SkeletonPipelineResult& result, int exponent)
{
  auto scale = [exponent](double& value) { value = std::ldexp(value, exponent); };
  auto scaleAll = [&scale](auto& values)
  {
    for (auto& value : values)
    {
      scale(value);
    }
  };
  auto scalePoints = [&scale](std::vector<Eigen::Vector3d>& points)
  {
    for (Eigen::Vector3d& point : points)
    {
      for (int axis = 0; axis < 3; ++axis)
      {
        scale(point[axis]);
      }
    }
  };
  SegmentationStageResult& segmentation = result.Segmentation;
  for (Eigen::Index i = 0; i < segmentation.Embedding.size(); ++i)
  {
    scale(segmentation.Embedding.data()[i]);
  }
  // The geodesic sums are normalized: they have no unit to map back.
  for (int axis = 0; axis < 3; ++axis)
  {
    scale(segmentation.Segmentation.MirrorCenter[axis]);
  }
  scale(segmentation.Segmentation.MirrorRadius);
  scale(segmentation.Segmentation.NeighborhoodRadius);
  SkeletonStageResult& skeleton = result.Skeleton;
  for (BranchPolyline& branch : skeleton.Branches)
  {
    scalePoints(branch.Points);
    scaleAll(branch.Radii);
    scaleAll(branch.Levels);
    for (int axis = 0; axis < 3; ++axis)
    {
      scale(branch.FeaturePointPosition[axis]);
    }
  }
  scalePoints(skeleton.Core.Points);
  scaleAll(skeleton.Core.Radii);
  scalePoints(skeleton.Tree.Points);
  scaleAll(skeleton.Tree.Radii);
  scale(skeleton.TreeStatistics.TotalLength);
}

} // namespace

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
  const ProgressFunction& progress, const MeshProxy* proxy)
{
  // Scale-free (UnitScale.h): the stages run on the mesh scaled into [-1, 1], and the lengths of
  // their results are mapped back.
  double largestMagnitude = 0.0;
  for (const Eigen::Vector3d& point : mesh.GetPoints())
  {
    largestMagnitude = std::max(largestMagnitude, point.cwiseAbs().maxCoeff());
  }
  const int exponent = UnitScaleExponent(largestMagnitude);
  if (exponent != 0)
  {
    MeshProxy scaledProxy;
    if (proxy)
    {
      scaledProxy = { proxy->Mesh.Scaled(exponent), proxy->NearestMeshVertex };
    }
    SkeletonPipelineResult result = ComputeSkeletonPipeline(
      mesh.Scaled(exponent), parameters, parallelFor, progress, proxy ? &scaledProxy : nullptr);
    ScaleLengths(result, -exponent);
    result.Segmentation.Solver.reset(); // It refers to the scaled mesh, gone here.
    return result;
  }

  SkeletonPipelineResult result;
  if (mesh.GetNumberOfVertices() < 4 || mesh.GetNumberOfTriangles() < 4)
  {
    result.Error = "The mesh is too small for a skeleton (fewer than 4 vertices or triangles).";
    return result;
  }

  // Geodesics, S_MDS and the segmentation into S_0 and S_i (sections 3, 4 and 5.1): the first
  // 70% of the progress.
  constexpr double SegmentationShare = 0.7, SkeletonShare = 0.3;
  const ProgressFunction segmentationProgress = [&](double fraction)
  { return !progress || progress(SegmentationShare * fraction); };
  if (!proxy)
  {
    result.Segmentation =
      ComputeSegmentationStage(mesh, parameters.Segmentation, parallelFor, segmentationProgress);
  }
  else
  {
    // The search for each vertex's proxy vertex needs only the proxy's vertices, not its
    // segmentation: it runs beside it, on the core that the segmentation's one-after-the-other
    // landmark rows leave idle. Its seconds count in the proxy's although they overlap.
    std::vector<int> nearestProxyVertex;
    double searchSeconds = 0.0;
    RunConcurrently({ [&]()
                      {
                        result.Segmentation = ComputeSegmentationStage(
                          proxy->Mesh, parameters.Segmentation, parallelFor, segmentationProgress);
                      },
                      [&]()
                      {
                        const Timer searchTimer;
                        nearestProxyVertex = FindNearestProxyVertices(mesh, *proxy);
                        searchSeconds = searchTimer.GetSeconds();
                      } },
      parallelFor);
    result.ProxyVertices = proxy->Mesh.GetNumberOfVertices();
    // The proxy's solver and landmark rows are not needed on the mesh: freed here.
    result.Segmentation.Solver.reset();
    if (result.Segmentation.Success)
    {
      const Timer transferTimer;
      Eigen::MatrixX3d embedding;
      result.Segmentation.Segmentation = TransferProxySegmentation(mesh, *proxy, nearestProxyVertex,
        result.Segmentation.Segmentation, result.Segmentation.Embedding, embedding, parallelFor);
      result.Segmentation.Embedding = std::move(embedding);
      result.ProxyTransferSeconds = searchSeconds + transferTimer.GetSeconds();
    }
  }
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
    &result.Segmentation.Embedding, parallelFor);
  result.Segmentation.Solver.reset();
  result.Success = result.Skeleton.Success;
  result.Error = result.Skeleton.Error;
  return result;
}

} // namespace meshskeleton
