// SPDX-License-Identifier: BSD-3-Clause
#include "vtkSegmentationSettingsAlgorithm.h"

#include "FilterDefaults.h"
#include "ParameterMapping.h"
#include "SegmentationStage.h"

vtkSegmentationSettingsAlgorithm::vtkSegmentationSettingsAlgorithm()
  : vtkMeshSkeletonAlgorithm(
      meshskeleton::ToGeodesicMethodSetting(meshskeleton::SegmentationStageParameters().Geodesic))
  , MinimumComponentVertices(meshskeleton::FilterDefaults().MinimumComponentVertices)
{
  meshskeleton::SetSegmentationSettings(this, meshskeleton::SegmentationStageParameters());
}

vtkSegmentationSettingsAlgorithm::~vtkSegmentationSettingsAlgorithm() = default;

// The shared settings, printed here once for both filters; their PrintSelf calls this one first
// and adds their own settings and results.
void vtkSegmentationSettingsAlgorithm::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "HeatAccuracyTolerance: " << this->HeatAccuracyTolerance << "\n";
  os << indent << "NumberOfLandmarks: " << this->NumberOfLandmarks << "\n";
  os << indent << "NumberOfStressIterations: " << this->NumberOfStressIterations << "\n";
  os << indent << "RandomSeed: " << this->RandomSeed << "\n";
  os << indent << "FeatureNeighborhoodFraction: " << this->FeatureNeighborhoodFraction << "\n";
  os << indent << "MinimumProminence: " << this->MinimumProminence << "\n";
  os << indent << "FineFeatures: " << this->FineFeatures << "\n";
  os << indent << "MirrorMethod: " << (this->MirrorMethod == INVERSION ? "Inversion" : "Flipping")
     << "\n";
  os << indent << "RefineBoundaries: " << this->RefineBoundaries << "\n";
  os << indent << "RefinementBandWidth: " << this->RefinementBandWidth << "\n";
  os << indent << "MinimumComponentVertices: " << this->MinimumComponentVertices << "\n";
}
