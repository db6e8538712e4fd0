// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file SkeletonMetrics.h
 * @brief Figures of a skeleton (vtkMeshSkeleton's first output) against a synthetic shape with
 *        known axes: ends, junctions, components, cycles, inside fraction and the mean symmetric
 *        distance to the true axes. Shared by TestMeshSkeleton and BenchmarkSkeleton.
 */
#ifndef MeshSkeletonSkeletonMetrics_h
#define MeshSkeletonSkeletonMetrics_h

#include "ArticulatedShapes.h"

#include <vector>

class vtkMeshSkeleton;
class vtkPolyData;

namespace meshskeleton
{
namespace testing
{

struct SkeletonFigures
{
  int Ends = 0;
  int Junctions = 0;
  int Components = 0;
  int Cycles = 0;
  double Inside = 0.0;
  double MeanSymmetricDistance = 0.0; ///< fraction of the bounding-box diagonal
  /// The same against the limb axes carried on inside the body to the body's axis.
  double MeanSymmetricDistanceToJoinedAxes = 0.0;
  int FeaturePoints = 0;
  double TotalLength = 0.0;
  /// Per branch S_i (i = 1..k, index i - 1): its feature point's vertex id (output 2's PointId,
  /// -1 when missing) and the length of the skeleton lines with BranchId i.
  std::vector<int> BranchFeatureVertices;
  std::vector<double> BranchLengths;
};

/// Points of `skeleton` (a skeleton filter's lines) whose point array `name` equals `value`:
/// ends (NodeType 1), junctions (NodeType 2), core points (SegmentId 0). 0 without the array.
int CountPointsWithValue(vtkPolyData* skeleton, const char* name, int value);

/// Figures of `filter`'s skeleton (after an update) against `shape`'s axes.
SkeletonFigures MeasureSkeleton(vtkMeshSkeleton* filter, const synthetic::ArticulatedShape& shape);

/// How two skeletons of one mesh in two poses (same vertex order) compare.
struct PoseComparison
{
  bool SameEnds = false;
  bool SameJunctions = false;
  /// Branches whose feature points are mutual nearest neighbors (positions of pose A), within
  /// 5% of pose A's bounding-box diagonal, and the larger of the two branch counts.
  int MatchedBranches = 0;
  int Branches = 0;
  /// Worst and mean |length in B / length in A - 1| over the matched branches.
  double WorstLengthDeviation = 0.0;
  double MeanLengthDeviation = 0.0;
};

PoseComparison ComparePoses(
  const SkeletonFigures& a, const SkeletonFigures& b, const synthetic::ArticulatedShape& poseA);

} // namespace testing
} // namespace meshskeleton

#endif
