// SPDX-License-Identifier: BSD-3-Clause
#include "ParameterMapping.h"

#include "SegmentationStage.h"
#include "SkeletonStage.h"
#include "vtkMeshSkeleton.h"
#include "vtkNodeRingSkeleton.h"
#include "vtkSegmentationSettingsAlgorithm.h"

#include <cstdint>

namespace meshskeleton
{

namespace
{

/// The node-ring settings of `filter`, which vtkNodeRingSkeleton and vtkMeshSkeleton declare
/// alike (one is the skeleton stage, the other the whole pipeline).
template <typename SkeletonFilter>
void CopyNodeRingSettings(SkeletonFilter* filter, SkeletonStageParameters& parameters)
{
  parameters.NodeRings.NumberOfNodeRings = filter->GetNumberOfNodeRings();
  const int method = filter->GetNodeRingMethod();
  parameters.NodeRings.Method = method == SkeletonFilter::VERTEX_BANDS ? NodeRingMethod::VertexBands
    : method == SkeletonFilter::ISO_CONTOURS                           ? NodeRingMethod::IsoContours
                                             : NodeRingMethod::LoopBlendedContours;
  parameters.NodeRings.RingsFromMainTip = filter->GetRingsFromMainTip();
  parameters.NodeRings.Geodesic = ToGeodesicMethod(filter->GetGeodesicMethod());
  parameters.RoundCoreAxisRatio = filter->GetRoundCoreAxisRatio();
  parameters.KeepInside = filter->GetKeepInside();
}

} // namespace

GeodesicMethod ToGeodesicMethod(int method)
{
  switch (method)
  {
    case 0:
      return GeodesicMethod::Dijkstra;
    case 2:
      return GeodesicMethod::Exact;
    case 3:
      return GeodesicMethod::FastMarching;
    default:
      return GeodesicMethod::Heat;
  }
}

GeodesicMethod ChooseGeodesicMethod(GeodesicMethod method, long long numberOfVertices,
  long long heatMaximumVertices, int largeMeshMethod)
{
  return method == GeodesicMethod::Heat && heatMaximumVertices > 0 &&
      numberOfVertices > heatMaximumVertices
    ? ToGeodesicMethod(largeMeshMethod)
    : method;
}

void CopySegmentationSettings(
  vtkSegmentationSettingsAlgorithm* settings, SegmentationStageParameters& parameters)
{
  parameters.Geodesic = ToGeodesicMethod(settings->GetGeodesicMethod());
  parameters.HeatAccuracyTolerance = settings->GetHeatAccuracyTolerance();
  parameters.MDS.NumberOfLandmarks = settings->GetNumberOfLandmarks();
  parameters.MDS.NumberOfIterations = settings->GetNumberOfStressIterations();
  parameters.MDS.RandomSeed = static_cast<std::uint32_t>(settings->GetRandomSeed());
  parameters.Segmentation = MakeProminentSegmentationParameters(
    settings->GetMirrorMethod() == vtkSegmentationSettingsAlgorithm::INVERSION
      ? MirrorMethod::Inversion
      : MirrorMethod::Flipping);
  parameters.Segmentation.FeaturePoints.NeighbourhoodFraction =
    settings->GetFeatureNeighbourhoodFraction();
  parameters.Segmentation.FeaturePoints.MinimumProminence = settings->GetMinimumProminence();
  parameters.Segmentation.FeaturePoints.FineFeatures = settings->GetFineFeatures();
  parameters.RefineBoundaries = settings->GetRefineBoundaries();
  parameters.Refinement.BandWidth = settings->GetRefinementBandWidth();
}

void CopySkeletonSettings(vtkNodeRingSkeleton* filter, SkeletonStageParameters& parameters)
{
  CopyNodeRingSettings(filter, parameters);
}

void CopySkeletonSettings(vtkMeshSkeleton* filter, SkeletonStageParameters& parameters)
{
  CopyNodeRingSettings(filter, parameters);
}

} // namespace meshskeleton
