// SPDX-License-Identifier: BSD-3-Clause
#include "SegmentationFigures.h"

#include "DataArrays.h"
#include "SegmentationStage.h"

namespace meshskeleton
{

void SegmentationFiguresAccumulator::Add(const SegmentationStageResult& result)
{
  this->FeaturePoints += static_cast<int>(result.Segmentation.FeaturePointIds.size());
  this->Branches += result.Segmentation.NumberOfBranches;
  this->RefinedBranches += result.Refinement.NumberOfRefinedBranches;
  this->RejectedRefinements += result.Refinement.NumberOfRejectedBranches;
  this->GeodesicSeconds += result.GeodesicSeconds;
  this->MDSSeconds += result.MDSSeconds;
  this->SegmentationSeconds += result.SegmentationSeconds;
  this->RefinementSeconds += result.RefinementSeconds;
}

void SegmentationFiguresAccumulator::WriteCounts(vtkFieldData* fieldData) const
{
  AddFieldValue(fieldData, "NumberOfFeaturePoints", this->FeaturePoints);
  AddFieldValue(fieldData, "NumberOfBranches", this->Branches);
}

void SegmentationFiguresAccumulator::WriteTimings(vtkFieldData* fieldData) const
{
  AddFieldValue(fieldData, "GeodesicSeconds", this->GeodesicSeconds);
  AddFieldValue(fieldData, "MDSSeconds", this->MDSSeconds);
  AddFieldValue(fieldData, "SegmentationSeconds", this->SegmentationSeconds);
  AddFieldValue(fieldData, "RefinementSeconds", this->RefinementSeconds);
}

} // namespace meshskeleton
