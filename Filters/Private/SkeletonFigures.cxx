// SPDX-License-Identifier: BSD-3-Clause
#include "SkeletonFigures.h"

#include "DataArrays.h"
#include "SkeletonStage.h"

namespace meshskeleton
{

void SkeletonFiguresAccumulator::Add(const SkeletonStageResult& result)
{
  const double length = result.TreeStatistics.TotalLength;
  this->Weighted += result.InsideFraction * length;
  this->TotalLength += length;
  this->Sum += result.InsideFraction;
  ++this->Count;
  this->MovedInside += result.NumberOfPointsMovedInside;
  this->CavityRings += result.NumberOfCavityRings;
  this->MovedSources += result.NumberOfMovedRingSources;
}

double SkeletonFiguresAccumulator::GetInsideFraction() const
{
  return this->TotalLength > 0.0 ? this->Weighted / this->TotalLength
    : this->Count > 0            ? this->Sum / this->Count
                                 : 0.0;
}

void SkeletonFiguresAccumulator::WriteFieldData(vtkFieldData* fieldData) const
{
  AddFieldValue(fieldData, "InsideFraction", this->GetInsideFraction());
  AddFieldValue(fieldData, "NumberOfPointsMovedInside", this->MovedInside);
  AddFieldValue(fieldData, "NumberOfCavityRings", this->CavityRings);
  AddFieldValue(fieldData, "NumberOfMovedRingSources", this->MovedSources);
}

} // namespace meshskeleton
