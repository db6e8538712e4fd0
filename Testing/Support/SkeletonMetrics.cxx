// SPDX-License-Identifier: BSD-3-Clause
#include "SkeletonMetrics.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkMeshSkeleton.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <vector>

namespace meshskeleton
{
namespace testing
{
namespace
{

double DistanceToSegment(
  const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b)
{
  const Eigen::Vector3d ab = b - a;
  const double t = std::clamp((p - a).dot(ab) / std::max(ab.squaredNorm(), 1e-300), 0.0, 1.0);
  return (a + t * ab - p).norm();
}

double DistanceToPolylines(
  const Eigen::Vector3d& p, const std::vector<std::vector<Eigen::Vector3d>>& polylines)
{
  double best = std::numeric_limits<double>::infinity();
  for (const auto& line : polylines)
  {
    for (std::size_t i = 0; i + 1 < line.size(); ++i)
    {
      best = std::min(best, DistanceToSegment(p, line[i], line[i + 1]));
    }
  }
  return best;
}

/// Points along polylines, at most `spacing` apart.
std::vector<Eigen::Vector3d> Sample(
  const std::vector<std::vector<Eigen::Vector3d>>& polylines, double spacing)
{
  std::vector<Eigen::Vector3d> samples;
  for (const auto& line : polylines)
  {
    for (std::size_t i = 0; i + 1 < line.size(); ++i)
    {
      const int steps =
        std::max(1, static_cast<int>(std::ceil((line[i + 1] - line[i]).norm() / spacing)));
      for (int k = 0; k < steps; ++k)
      {
        samples.push_back(line[i] + (line[i + 1] - line[i]) * (static_cast<double>(k) / steps));
      }
    }
    if (!line.empty())
    {
      samples.push_back(line.back());
    }
  }
  return samples;
}

} // namespace

int CountPointsWithValue(vtkPolyData* skeleton, const char* name, int value)
{
  int count = 0;
  vtkDataArray* array = skeleton->GetPointData()->GetArray(name);
  for (vtkIdType i = 0; array && i < array->GetNumberOfTuples(); ++i)
  {
    count += array->GetTuple1(i) == value ? 1 : 0;
  }
  return count;
}

SkeletonFigures MeasureSkeleton(vtkMeshSkeleton* filter, const synthetic::ArticulatedShape& shape)
{
  SkeletonFigures figures;
  vtkPolyData* skeleton = filter->GetOutput(0);
  figures.Ends = CountPointsWithValue(skeleton, "NodeType", 1);
  figures.Junctions = CountPointsWithValue(skeleton, "NodeType", 2);
  // Components and cycles of the graph of the polylines' segments.
  const vtkIdType numberOfPoints = skeleton->GetNumberOfPoints();
  std::vector<vtkIdType> parent(numberOfPoints);
  std::iota(parent.begin(), parent.end(), 0);
  auto find = [&parent](vtkIdType v)
  {
    while (parent[v] != v)
    {
      v = parent[v] = parent[parent[v]];
    }
    return v;
  };
  std::vector<std::vector<Eigen::Vector3d>> polylines;
  vtkIdType edges = 0;
  vtkIdType size;
  const vtkIdType* ids;
  skeleton->GetLines()->InitTraversal();
  while (skeleton->GetLines()->GetNextCell(size, ids))
  {
    std::vector<Eigen::Vector3d> line;
    for (vtkIdType k = 0; k < size; ++k)
    {
      Eigen::Vector3d p;
      skeleton->GetPoint(ids[k], p.data());
      line.push_back(p);
      if (k > 0)
      {
        ++edges;
        parent[find(ids[k])] = find(ids[k - 1]);
      }
    }
    for (std::size_t k = 1; k < line.size(); ++k)
    {
      figures.TotalLength += (line[k] - line[k - 1]).norm();
    }
    polylines.push_back(line);
  }
  for (vtkIdType v = 0; v < numberOfPoints; ++v)
  {
    figures.Components += find(v) == v ? 1 : 0;
  }
  figures.Cycles = static_cast<int>(edges - numberOfPoints + figures.Components);

  // Per-branch lengths (cell BranchId) and feature vertices (output 2).
  vtkPolyData* features = filter->GetOutput(2);
  vtkDataArray* featureSegments = features->GetPointData()->GetArray("SegmentId");
  vtkDataArray* featureVertices = features->GetPointData()->GetArray("PointId");
  vtkDataArray* branchIds = skeleton->GetCellData()->GetArray("BranchId");
  for (vtkIdType i = 0; featureSegments && featureVertices && i < features->GetNumberOfPoints();
       ++i)
  {
    const int branch = static_cast<int>(featureSegments->GetTuple1(i));
    if (branch >= 1 && branch <= 1000)
    {
      if (static_cast<int>(figures.BranchFeatureVertices.size()) < branch)
      {
        figures.BranchFeatureVertices.resize(branch, -1);
        figures.BranchLengths.resize(branch, 0.0);
      }
      figures.BranchFeatureVertices[branch - 1] = static_cast<int>(featureVertices->GetTuple1(i));
    }
  }
  for (vtkIdType cell = 0; branchIds && cell < static_cast<vtkIdType>(polylines.size()); ++cell)
  {
    const int branch = static_cast<int>(branchIds->GetTuple1(cell));
    if (branch >= 1 && branch <= static_cast<int>(figures.BranchLengths.size()))
    {
      const std::vector<Eigen::Vector3d>& line = polylines[cell];
      for (std::size_t k = 1; k < line.size(); ++k)
      {
        figures.BranchLengths[branch - 1] += (line[k] - line[k - 1]).norm();
      }
    }
  }
  figures.Inside = filter->GetInsideFraction();
  figures.FeaturePoints = filter->GetNumberOfFeaturePoints();

  // Mean symmetric distance between the skeleton and the true axes (body axis and limb axes).
  double bounds[6];
  shape.PolyData->GetBounds(bounds);
  const double diagonal = std::sqrt((bounds[1] - bounds[0]) * (bounds[1] - bounds[0]) +
    (bounds[3] - bounds[2]) * (bounds[3] - bounds[2]) +
    (bounds[5] - bounds[4]) * (bounds[5] - bounds[4]));
  const double spacing = 0.002 * diagonal;
  const std::vector<Eigen::Vector3d> skeletonSamples = Sample(polylines, spacing);
  auto meanSymmetricDistance = [&](const std::vector<std::vector<Eigen::Vector3d>>& axes)
  {
    const std::vector<Eigen::Vector3d> axisSamples = Sample(axes, spacing);
    if (skeletonSamples.empty() || axisSamples.empty())
    {
      return 1.0;
    }
    double toAxes = 0.0, toSkeleton = 0.0;
    for (const auto& p : skeletonSamples)
    {
      toAxes += DistanceToPolylines(p, axes);
    }
    for (const auto& p : axisSamples)
    {
      toSkeleton += DistanceToPolylines(p, polylines);
    }
    return 0.5 * (toAxes / skeletonSamples.size() + toSkeleton / axisSamples.size()) / diagonal;
  };
  figures.MeanSymmetricDistance = meanSymmetricDistance(shape.Axes);

  // The same with every limb axis carried on inside the body to the nearest point of the body
  // axis: the curve skeleton of the whole shape, whose links inside the body the figure above
  // counts as errors.
  std::vector<std::vector<Eigen::Vector3d>> joined = shape.Axes;
  if (!joined.empty() && !joined[0].empty())
  {
    const Eigen::Vector3d a = joined[0].front();
    const Eigen::Vector3d b = joined[0].back();
    for (std::size_t axis = 1; axis < joined.size(); ++axis)
    {
      if (joined[axis].empty())
      {
        continue;
      }
      const Eigen::Vector3d root = joined[axis].front();
      const double squared = (b - a).squaredNorm();
      const double t = squared > 0.0 ? std::clamp((root - a).dot(b - a) / squared, 0.0, 1.0) : 0.0;
      joined[axis].insert(joined[axis].begin(), a + t * (b - a));
    }
  }
  figures.MeanSymmetricDistanceToJoinedAxes = meanSymmetricDistance(joined);
  return figures;
}

PoseComparison ComparePoses(
  const SkeletonFigures& a, const SkeletonFigures& b, const synthetic::ArticulatedShape& poseA)
{
  PoseComparison comparison;
  comparison.SameEnds = a.Ends == b.Ends;
  comparison.SameJunctions = a.Junctions == b.Junctions;
  comparison.Branches =
    static_cast<int>(std::max(a.BranchFeatureVertices.size(), b.BranchFeatureVertices.size()));
  vtkPolyData* mesh = poseA.PolyData;
  const vtkIdType numberOfPoints = mesh->GetNumberOfPoints();
  auto position = [&](int vertex)
  {
    Eigen::Vector3d p = Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());
    if (vertex >= 0 && vertex < numberOfPoints)
    {
      mesh->GetPoint(vertex, p.data());
    }
    return p;
  };
  double bounds[6];
  mesh->GetBounds(bounds);
  const double limit = 0.05 *
    Eigen::Vector3d(bounds[1] - bounds[0], bounds[3] - bounds[2], bounds[5] - bounds[4]).norm();
  // Nearest branch of `to` for branch i of `from`, by feature positions on pose A (-1: none).
  auto nearest = [&](const SkeletonFigures& from, std::size_t i, const SkeletonFigures& to)
  {
    int best = -1;
    double bestDistance = std::numeric_limits<double>::infinity();
    const Eigen::Vector3d p = position(from.BranchFeatureVertices[i]);
    for (std::size_t j = 0; j < to.BranchFeatureVertices.size(); ++j)
    {
      const double distance = (position(to.BranchFeatureVertices[j]) - p).norm();
      if (distance < bestDistance)
      {
        bestDistance = distance;
        best = static_cast<int>(j);
      }
    }
    return bestDistance <= limit ? best : -1;
  };
  double sum = 0.0;
  for (std::size_t i = 0; i < a.BranchFeatureVertices.size(); ++i)
  {
    const int j = nearest(a, i, b);
    if (j < 0 || nearest(b, j, a) != static_cast<int>(i) || !(a.BranchLengths[i] > 0.0))
    {
      continue;
    }
    const double deviation = std::abs(b.BranchLengths[j] / a.BranchLengths[i] - 1.0);
    comparison.WorstLengthDeviation = std::max(comparison.WorstLengthDeviation, deviation);
    sum += deviation;
    ++comparison.MatchedBranches;
  }
  comparison.MeanLengthDeviation =
    comparison.MatchedBranches > 0 ? sum / comparison.MatchedBranches : 0.0;
  return comparison;
}

} // namespace testing
} // namespace meshskeleton
