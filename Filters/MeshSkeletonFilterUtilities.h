// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file MeshSkeletonFilterUtilities.h
 * @brief Glue between the VTK filters and the numerical cores (internal, not installed): the
 *        conversion of a vtkPolyData into the cores' TriangleMesh, and the vtkSMPTools
 *        parallel-for the cores take.
 */
#ifndef MeshSkeletonFilterUtilities_h
#define MeshSkeletonFilterUtilities_h

#include "Core/GeodesicSolver.h"
#include "Core/MultiSourceGeodesics.h"
#include "Core/ProminentSegmentation.h"
#include "Core/SkeletonTree.h"
#include "Core/TriangleMesh.h"
#include "vtkIndent.h"

#include <cstdint>
#include <initializer_list>
#include <ostream>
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
 * Copies the settings that vtkProminentSegmentation and vtkMeshSkeleton share (geodesic method,
 * MDS landmarks, iterations and seed, feature points, the mirroring with the defaults measured
 * for it, boundary refinement) from `filter` onto the cores' `parameters`
 * (SegmentationStageParameters or CurveSkeletonParameters): one mapping for both filters.
 */
template <typename Filter, typename Parameters>
void CopySegmentationSettings(Filter* filter, Parameters& parameters)
{
  parameters.Geodesic = ToGeodesicMethod(filter->GetGeodesicMethod());
  parameters.MDS.NumberOfLandmarks = filter->GetNumberOfLandmarks();
  parameters.MDS.NumberOfIterations = filter->GetNumberOfStressIterations();
  parameters.MDS.RandomSeed = static_cast<std::uint32_t>(filter->GetRandomSeed());
  parameters.Segmentation = MakeProminentSegmentationParameters(
    filter->GetMirrorMethod() == Filter::INVERSION ? MirrorMethod::Inversion
                                                   : MirrorMethod::Flipping);
  parameters.Segmentation.FeaturePoints.NeighbourhoodFraction =
    filter->GetFeatureNeighbourhoodFraction();
  parameters.Segmentation.FeaturePoints.MinimumProminence = filter->GetMinimumProminence();
  parameters.Segmentation.FeaturePoints.FineFeatures = filter->GetFineFeatures();
  parameters.RefineBoundaries = filter->GetRefineBoundaries();
  parameters.Refinement.BandWidth = filter->GetRefinementBandWidth();
}

/// PrintSelf lines of the settings CopySegmentationSettings maps (the two filters print them
/// alike).
template <typename Filter>
void PrintSegmentationSettings(Filter* filter, std::ostream& os, vtkIndent indent)
{
  os << indent << "GeodesicMethod: " << filter->GetGeodesicMethod() << "\n";
  os << indent << "NumberOfLandmarks: " << filter->GetNumberOfLandmarks() << "\n";
  os << indent << "NumberOfStressIterations: " << filter->GetNumberOfStressIterations() << "\n";
  os << indent << "RandomSeed: " << filter->GetRandomSeed() << "\n";
  os << indent << "FeatureNeighbourhoodFraction: " << filter->GetFeatureNeighbourhoodFraction()
     << "\n";
  os << indent << "MinimumProminence: " << filter->GetMinimumProminence() << "\n";
  os << indent << "FineFeatures: " << filter->GetFineFeatures() << "\n";
  os << indent << "MirrorMethod: "
     << (filter->GetMirrorMethod() == Filter::INVERSION ? "Inversion" : "Flipping") << "\n";
  os << indent << "RefineBoundaries: " << filter->GetRefineBoundaries() << "\n";
  os << indent << "RefinementBandWidth: " << filter->GetRefinementBandWidth() << "\n";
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
  /// The feature points of every component: mesh vertex, branch id, geodesic sum.
  std::vector<int> FeaturePointIds;
  std::vector<int> FeaturePointSegments;
  std::vector<double> FeaturePointSums;
};
void StoreSegmentation(const ProminentSegmentationResult& segmentation,
  const std::vector<int>& vertices, const std::vector<int>& triangles, int branchOffset,
  SegmentationArrays& arrays);

/// The feature points of `arrays` as vertices at their positions in `mesh`, with point arrays
/// PointId, SegmentId and GeodesicSum.
void WriteFeaturePoints(
  const TriangleMesh& mesh, const SegmentationArrays& arrays, vtkPolyData* featurePoints);

/// Adds the arrays of `arrays` to `mesh` (point SegmentId, FeaturePoint, ConnectingRing,
/// GeodesicSum; cell SegmentId), and makes SegmentId the active scalars.
void AddSegmentationArrays(vtkPolyData* mesh, const SegmentationArrays& arrays);

/**
 * Appends `tree` to `skeleton` as polylines, one per chain of edges between ends and junctions
 * that come from the same curve, with point arrays Radius, SegmentId, NodeType, ComponentId and
 * cell array BranchId (segment id of the chain; branch ids offset by `branchOffset`).
 */
void AppendSkeletonTree(
  const SkeletonTree& tree, int branchOffset, int component, vtkPolyData* skeleton);

} // namespace meshskeleton

#endif
