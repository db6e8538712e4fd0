// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file SegmentationFigures.h
 * @brief The figures of a segmentation of several connected components, for
 *        vtkProminentSegmentation and vtkMeshSkeleton alike (internal to MeshSkeleton::Filters).
 */
#ifndef MeshSkeleton_SegmentationFigures_h
#define MeshSkeleton_SegmentationFigures_h

class vtkFieldData;

namespace meshskeleton
{

struct SegmentationStageResult;

/// Sums the counts and timings of each component's segmentation stage.
class SegmentationFiguresAccumulator
{
public:
  void Add(const SegmentationStageResult& result);

  int GetNumberOfFeaturePoints() const { return this->FeaturePoints; }
  /// Also the offset that makes the next component's branch ids unique.
  int GetNumberOfBranches() const { return this->Branches; }
  int GetNumberOfRefinedBranches() const { return this->RefinedBranches; }
  int GetNumberOfRejectedRefinements() const { return this->RejectedRefinements; }

  /// Field data NumberOfFeaturePoints and NumberOfBranches.
  void WriteCounts(vtkFieldData* fieldData) const;
  /// Field data GeodesicSeconds, MDSSeconds, SegmentationSeconds (with the boundary refinement)
  /// and RefinementSeconds.
  void WriteTimings(vtkFieldData* fieldData) const;

private:
  int FeaturePoints = 0;
  int Branches = 0;
  int RefinedBranches = 0;
  int RejectedRefinements = 0;
  double GeodesicSeconds = 0.0;
  double MDSSeconds = 0.0;
  double SegmentationSeconds = 0.0;
  double RefinementSeconds = 0.0;
};

} // namespace meshskeleton

#endif
