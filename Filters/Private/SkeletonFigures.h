// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file SkeletonFigures.h
 * @brief The figures of a skeleton of several connected components, for vtkNodeRingSkeleton and
 *        vtkMeshSkeleton alike (internal to MeshSkeleton::Filters).
 */
#ifndef MeshSkeleton_SkeletonFigures_h
#define MeshSkeleton_SkeletonFigures_h

class vtkFieldData;

namespace meshskeleton
{

struct SkeletonStageResult;

/**
 * Gathers the figures of each component's skeleton stage. The inside fraction is the components'
 * fractions weighted by their lengths, or their plain mean when every component is a single
 * point (a round shape without branches, whose skeleton is its center); the counts are summed.
 */
class SkeletonFiguresAccumulator
{
public:
  void Add(const SkeletonStageResult& result);
  double GetInsideFraction() const;
  /// Field data InsideFraction, NumberOfPointsMovedInside, NumberOfCavityRings (rings left out
  /// at branch tips inside a cavity) and NumberOfMovedRingSources (branches whose rings start off
  /// PF_i's part, FindMainTip).
  void WriteFieldData(vtkFieldData* fieldData) const;

private:
  double Weighted = 0.0;
  double TotalLength = 0.0;
  double Sum = 0.0;
  int Count = 0;
  int MovedInside = 0;
  int CavityRings = 0;
  int MovedSources = 0;
};

} // namespace meshskeleton

#endif
