// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file MeshSkeletonFilterUtilities.h
 * @brief Glue between the VTK filters and the numerical cores (internal, not installed): the
 *        conversion of a vtkPolyData into the cores' TriangleMesh, and the vtkSMPTools
 *        parallel-for the cores take.
 */
#ifndef MeshSkeletonFilterUtilities_h
#define MeshSkeletonFilterUtilities_h

#include "GeodesicSolver.h"
#include "MultiSourceGeodesics.h"
#include "NodeRings.h"
#include "ProminentSegmentation.h"
#include "SkeletonTree.h"
#include "TriangleMesh.h"
#include "vtkSegmentationSettingsAlgorithm.h"

#include <cstdint>
#include <initializer_list>
#include <string>
#include <vector>

class vtkFieldData;
class vtkPolyData;

namespace meshskeleton
{

/// Copies the points and triangles of `input` into `mesh`. Fails, with `error` set, when the
/// input has no points, a cell that is not a triangle (run vtkMeshPreparation first), or more
/// points than the cores index (2^31 - 1).
bool ConvertToTriangleMesh(vtkPolyData* input, TriangleMesh& mesh, std::string& error);

/// A ParallelFor running on vtkSMPTools. VTK's default SMP backend is Sequential; when it is,
/// and VTK_SMP_BACKEND_IN_USE does not ask for it, this selects STDThread.
ParallelFor MakeSMPParallelFor();

/// Adds a double array `name` with `values` (one tuple each) to `fieldData`: the filters' timings
/// and counts.
void AddFieldValues(
  vtkFieldData* fieldData, const char* name, std::initializer_list<double> values);
/// The same for one value.
inline void AddFieldValue(vtkFieldData* fieldData, const char* name, double value)
{
  AddFieldValues(fieldData, name, { value });
}

/// The filters' method numbering (DIJKSTRA 0, HEAT 1, EXACT 2, FASTMARCHING 3) as the cores'
/// enumeration.
GeodesicMethod ToGeodesicMethod(int method);

/// The method that measures a component of `numberOfVertices`: `method`, except that HEAT gives
/// way to `largeMeshMethod` above `heatMaximumVertices` (0: never), since heat's set-up grows
/// faster than the mesh. The rule of vtkMDSEmbedding and vtkMeshSkeleton.
inline GeodesicMethod ChooseGeodesicMethod(GeodesicMethod method, long long numberOfVertices,
  long long heatMaximumVertices, int largeMeshMethod)
{
  return method == GeodesicMethod::Heat && heatMaximumVertices > 0 &&
      numberOfVertices > heatMaximumVertices
    ? ToGeodesicMethod(largeMeshMethod)
    : method;
}

/**
 * Copies the settings of `settings` (a vtkProminentSegmentation or vtkMeshSkeleton: geodesic
 * method, MDS landmarks, iterations and seed, feature points, the mirroring with the defaults
 * measured for it, boundary refinement) onto the cores' `parameters`: one mapping for both
 * filters. A template on the parameters only, because the cores keep these fields in two structs
 * (SegmentationStageParameters, SkeletonPipelineParameters) that share no base.
 */
template <typename Parameters>
void CopySegmentationSettings(vtkSegmentationSettingsAlgorithm* settings, Parameters& parameters)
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

/**
 * Copies the skeleton-stage settings that vtkNodeRingSkeleton and vtkMeshSkeleton both declare
 * (number, method and source of the node rings, the round-core ratio, KeepInside) onto the cores'
 * `parameters` (SkeletonStageParameters or SkeletonPipelineParameters): one mapping for both, as
 * CopySegmentationSettings is for the segmentation's.
 */
template <typename Filter, typename Parameters>
void CopySkeletonSettings(Filter* filter, Parameters& parameters)
{
  parameters.NodeRings.NumberOfNodeRings = filter->GetNumberOfNodeRings();
  const int method = filter->GetNodeRingMethod();
  parameters.NodeRings.Method = method == Filter::VERTEX_BANDS ? NodeRingMethod::VertexBands
    : method == Filter::ISO_CONTOURS                           ? NodeRingMethod::IsoContours
                                     : NodeRingMethod::LoopBlendedContours;
  parameters.NodeRings.RingsFromMainTip = filter->GetRingsFromMainTip();
  parameters.RoundCoreAxisRatio = filter->GetRoundCoreAxisRatio();
  parameters.KeepInside = filter->GetKeepInside();
}

/**
 * Per-vertex segmentation arrays of the segmented mesh, filled for the vertices `vertices` (the
 * component's vertices in the full mesh; local index k is vertices[k]) from `segmentation`.
 * Branch ids are offset by `branchOffset` so that they are unique over several components (the
 * core stays 0). The arrays must already have one value per mesh vertex / triangle.
 */
struct SegmentationArrays
{
  SegmentationArrays(int numberOfVertices, int numberOfTriangles);

  std::vector<int> SegmentId;      ///< point SegmentId (-1 where no component was segmented)
  std::vector<int> FeaturePoint;   ///< point FeaturePoint (0/1)
  std::vector<int> ConnectingRing; ///< point ConnectingRing (branch id, 0 elsewhere)
  std::vector<double> GeodesicSum; ///< point GeodesicSum (normalised, per component)
  std::vector<int> CellSegmentId;  ///< cell SegmentId
  /// point EmbeddedCoordinates: S_MDS, 3 per vertex (NaN where no component was segmented); left
  /// empty until a component stores an embedding.
  std::vector<double> EmbeddedCoordinates;
  /// The feature points of every component: mesh vertex, branch id, geodesic sum.
  std::vector<int> FeaturePointIds;
  std::vector<int> FeaturePointSegments;
  std::vector<double> FeaturePointSums;
};
void StoreSegmentation(const ProminentSegmentationResult& segmentation,
  const std::vector<int>& vertices, const std::vector<int>& triangles, int branchOffset,
  SegmentationArrays& arrays, const Eigen::MatrixX3d* embedding = nullptr);

/// The rows of point array EmbeddedCoordinates (3 components) for `vertices`, or an empty matrix
/// when `mesh` has no such array or a row is not finite.
Eigen::MatrixX3d ReadEmbeddedCoordinates(vtkPolyData* mesh, const std::vector<int>& vertices);

/// The feature points of `arrays` as vertices at their positions in `mesh`, with point arrays
/// PointId, SegmentId and GeodesicSum.
void WriteFeaturePoints(
  const TriangleMesh& mesh, const SegmentationArrays& arrays, vtkPolyData* featurePoints);

/// Adds the arrays of `arrays` to `mesh` (point SegmentId, FeaturePoint, ConnectingRing,
/// GeodesicSum and, when stored, EmbeddedCoordinates; cell SegmentId), and makes SegmentId the
/// active scalars.
void AddSegmentationArrays(vtkPolyData* mesh, const SegmentationArrays& arrays);

/**
 * Appends `tree` to `skeleton` as polylines, one per chain of edges between ends and junctions
 * that come from the same curve, with point arrays Radius, SegmentId, NodeType, ComponentId and
 * cell array BranchId (segment id of the chain; branch ids offset by `branchOffset`).
 */
void AppendSkeletonTree(
  const SkeletonTree& tree, int branchOffset, int component, vtkPolyData* skeleton);

/**
 * The figures of a skeleton of several components, gathered from each component's result
 * (SkeletonStageResult) for vtkNodeRingSkeleton and vtkMeshSkeleton alike.
 * The inside fraction is the components' fractions weighted by their lengths, or their plain mean
 * when every component is a single point (a round shape without branches, whose skeleton is its
 * centre); the counts are summed.
 */
class SkeletonFiguresAccumulator
{
public:
  template <typename Result>
  void Add(const Result& result)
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
  double GetInsideFraction() const
  {
    return this->TotalLength > 0.0 ? this->Weighted / this->TotalLength
      : this->Count > 0            ? this->Sum / this->Count
                                   : 0.0;
  }
  /// Field data InsideFraction, NumberOfPointsMovedInside, NumberOfCavityRings (rings left out
  /// at branch tips inside a cavity) and NumberOfMovedRingSources (branches whose rings start off
  /// PF_i's part, FindMainTip).
  void WriteFieldData(vtkFieldData* fieldData) const
  {
    AddFieldValue(fieldData, "InsideFraction", this->GetInsideFraction());
    AddFieldValue(fieldData, "NumberOfPointsMovedInside", this->MovedInside);
    AddFieldValue(fieldData, "NumberOfCavityRings", this->CavityRings);
    AddFieldValue(fieldData, "NumberOfMovedRingSources", this->MovedSources);
  }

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
