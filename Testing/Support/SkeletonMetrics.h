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

class vtkMeshSkeleton;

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
};

/// Figures of `filter`'s skeleton (after an update) against `shape`'s axes.
SkeletonFigures MeasureSkeleton(vtkMeshSkeleton* filter, const synthetic::ArticulatedShape& shape);

} // namespace testing
} // namespace meshskeleton

#endif
