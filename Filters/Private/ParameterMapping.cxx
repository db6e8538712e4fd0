// SPDX-License-Identifier: BSD-3-Clause
#include "ParameterMapping.h"

#include "FilterDefaults.h"
#include "LandmarkMDS.h"
#include "SegmentationStage.h"
#include "SkeletonStage.h"
#include "vtkMDSEmbedding.h"
#include "vtkMeshSkeleton.h"
#include "vtkNodeRingSkeleton.h"
#include "vtkSegmentationSettingsAlgorithm.h"

#include <array>
#include <cstdint>
#include <utility>

namespace meshskeleton
{

namespace
{

/// The filters' numbering of the geodesic methods and the cores' enumeration.
constexpr std::array<std::pair<int, GeodesicMethod>, 4> GeodesicMethodPairs = { {
  { vtkMeshSkeletonAlgorithm::DIJKSTRA, GeodesicMethod::Dijkstra },
  { vtkMeshSkeletonAlgorithm::HEAT, GeodesicMethod::Heat },
  { vtkMeshSkeletonAlgorithm::EXACT, GeodesicMethod::Exact },
  { vtkMeshSkeletonAlgorithm::FASTMARCHING, GeodesicMethod::FastMarching },
} };

// vtkNodeRingSkeleton and vtkMeshSkeleton (the skeleton stage and the whole pipeline) declare the
// node-ring settings alike, as vtkMDSEmbedding and vtkMeshSkeleton do the large-mesh switch; one
// template each serves the two overloads of the header.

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

template <typename SkeletonFilter>
void SetNodeRingSettings(SkeletonFilter* filter, const SkeletonStageParameters& parameters)
{
  filter->SetNumberOfNodeRings(parameters.NodeRings.NumberOfNodeRings);
  const NodeRingMethod method = parameters.NodeRings.Method;
  filter->SetNodeRingMethod(method == NodeRingMethod::VertexBands ? SkeletonFilter::VERTEX_BANDS
      : method == NodeRingMethod::IsoContours                     ? SkeletonFilter::ISO_CONTOURS
                                              : SkeletonFilter::LOOP_BLENDED_CONTOURS);
  filter->SetRingsFromMainTip(parameters.NodeRings.RingsFromMainTip);
  filter->SetRoundCoreAxisRatio(parameters.RoundCoreAxisRatio);
  filter->SetKeepInside(parameters.KeepInside);
}

template <typename LargeMeshFilter>
LargeMeshGeodesics GetLargeMesh(LargeMeshFilter* filter)
{
  LargeMeshGeodesics largeMesh;
  largeMesh.HeatMaximumVertices = filter->GetHeatMaximumVertices();
  largeMesh.Method = ToGeodesicMethod(filter->GetLargeMeshGeodesicMethod());
  return largeMesh;
}

template <typename LargeMeshFilter>
void SetLargeMesh(LargeMeshFilter* filter, const LargeMeshGeodesics& largeMesh)
{
  filter->SetHeatMaximumVertices(largeMesh.HeatMaximumVertices);
  filter->SetLargeMeshGeodesicMethod(ToGeodesicMethodSetting(largeMesh.Method));
}

} // namespace

GeodesicMethod ToGeodesicMethod(int method)
{
  for (const auto& pair : GeodesicMethodPairs)
  {
    if (pair.first == method)
    {
      return pair.second;
    }
  }
  return GeodesicMethod::Heat;
}

int ToGeodesicMethodSetting(GeodesicMethod method)
{
  for (const auto& pair : GeodesicMethodPairs)
  {
    if (pair.second == method)
    {
      return pair.first;
    }
  }
  return vtkMeshSkeletonAlgorithm::HEAT;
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
  parameters.Segmentation.FeaturePoints.NeighborhoodFraction =
    settings->GetFeatureNeighborhoodFraction();
  parameters.Segmentation.FeaturePoints.MinimumProminence = settings->GetMinimumProminence();
  parameters.Segmentation.FeaturePoints.FineFeatures = settings->GetFineFeatures();
  parameters.RefineBoundaries = settings->GetRefineBoundaries();
  parameters.Refinement.BandWidth = settings->GetRefinementBandWidth();
}

void SetSegmentationSettings(
  vtkSegmentationSettingsAlgorithm* settings, const SegmentationStageParameters& parameters)
{
  settings->SetGeodesicMethod(ToGeodesicMethodSetting(parameters.Geodesic));
  settings->SetHeatAccuracyTolerance(parameters.HeatAccuracyTolerance);
  settings->SetNumberOfLandmarks(parameters.MDS.NumberOfLandmarks);
  settings->SetNumberOfStressIterations(parameters.MDS.NumberOfIterations);
  settings->SetRandomSeed(static_cast<int>(parameters.MDS.RandomSeed));
  settings->SetMirrorMethod(parameters.Segmentation.Mirror == MirrorMethod::Inversion
      ? vtkSegmentationSettingsAlgorithm::INVERSION
      : vtkSegmentationSettingsAlgorithm::FLIPPING);
  settings->SetFeatureNeighborhoodFraction(
    parameters.Segmentation.FeaturePoints.NeighborhoodFraction);
  settings->SetMinimumProminence(parameters.Segmentation.FeaturePoints.MinimumProminence);
  settings->SetFineFeatures(parameters.Segmentation.FeaturePoints.FineFeatures);
  settings->SetRefineBoundaries(parameters.RefineBoundaries);
  settings->SetRefinementBandWidth(parameters.Refinement.BandWidth);
}

void CopySkeletonSettings(vtkNodeRingSkeleton* filter, SkeletonStageParameters& parameters)
{
  CopyNodeRingSettings(filter, parameters);
}

void CopySkeletonSettings(vtkMeshSkeleton* filter, SkeletonStageParameters& parameters)
{
  CopyNodeRingSettings(filter, parameters);
}

void SetSkeletonSettings(vtkNodeRingSkeleton* filter, const SkeletonStageParameters& parameters)
{
  SetNodeRingSettings(filter, parameters);
}

void SetSkeletonSettings(vtkMeshSkeleton* filter, const SkeletonStageParameters& parameters)
{
  SetNodeRingSettings(filter, parameters);
}

LargeMeshGeodesics GetLargeMeshSettings(vtkMDSEmbedding* filter)
{
  return GetLargeMesh(filter);
}

LargeMeshGeodesics GetLargeMeshSettings(vtkMeshSkeleton* filter)
{
  return GetLargeMesh(filter);
}

void SetLargeMeshSettings(vtkMDSEmbedding* filter, const LargeMeshGeodesics& largeMesh)
{
  SetLargeMesh(filter, largeMesh);
}

void SetLargeMeshSettings(vtkMeshSkeleton* filter, const LargeMeshGeodesics& largeMesh)
{
  SetLargeMesh(filter, largeMesh);
}

void CopyEmbeddingSettings(vtkMDSEmbedding* filter, LandmarkMDSParameters& parameters)
{
  parameters.Method = MDSMethod::Automatic;
  parameters.FullMatrixMaximumVertices = filter->GetFullMatrixMaximumVertices();
  parameters.NumberOfLandmarks = filter->GetNumberOfLandmarks();
  parameters.NumberOfIterations = filter->GetNumberOfStressIterations();
  parameters.RandomSeed = static_cast<std::uint32_t>(filter->GetRandomSeed());
  parameters.LandmarksPerRound = filter->GetLandmarksPerRound();
  const int sampling = filter->GetLandmarkSampling();
  parameters.Sampling = sampling == vtkMDSEmbedding::ROW_SAMPLING ? LandmarkSampling::Rows
    : sampling == vtkMDSEmbedding::EDGE_GRAPH_SAMPLING            ? LandmarkSampling::EdgeGraph
                                                                  : LandmarkSampling::Automatic;
}

void SetEmbeddingSettings(vtkMDSEmbedding* filter, const LandmarkMDSParameters& parameters)
{
  filter->SetFullMatrixMaximumVertices(parameters.FullMatrixMaximumVertices);
  filter->SetNumberOfLandmarks(parameters.NumberOfLandmarks);
  filter->SetNumberOfStressIterations(parameters.NumberOfIterations);
  filter->SetRandomSeed(static_cast<int>(parameters.RandomSeed));
  filter->SetLandmarksPerRound(parameters.LandmarksPerRound);
  filter->SetLandmarkSampling(parameters.Sampling == LandmarkSampling::Rows
      ? vtkMDSEmbedding::ROW_SAMPLING
      : parameters.Sampling == LandmarkSampling::EdgeGraph ? vtkMDSEmbedding::EDGE_GRAPH_SAMPLING
                                                           : vtkMDSEmbedding::AUTOMATIC_SAMPLING);
}

} // namespace meshskeleton
