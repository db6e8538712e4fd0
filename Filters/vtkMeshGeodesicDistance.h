// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkMeshGeodesicDistance
 * @brief   Geodesic distance on a triangle mesh from one or several seeds, and shortest paths on
 *          the surface from the seeds to target vertices.
 *
 * The distance of every vertex to the nearest seed is computed by one of the four methods of
 * GeodesicMethod (vtkMeshSkeletonAlgorithm; the measurements behind these remarks are in
 * DESIGN.md, Geodesics):
 * - FASTMARCHING (the default, FilterDefaults::DistanceMethod in
 *   Filters/Core/Pipeline/FilterDefaults.h): fast marching on triangles (Kimmel-Sethian) with the
 *   obtuse-angle treatment and point-source updates; no factorization, and the most accurate
 *   method for its cost (exact to round-off on flat meshes).
 * - HEAT: the heat method of Crane, Weischedel and Wardetzky (2013) on the intrinsic Delaunay
 *   cotangent Laplacian; one sparse factorization per mesh, then two back-substitutions per
 *   query. Smooth and fast on large meshes; a slight over-smoothing near the seed. Edges much
 *   longer than the mean edge (long thin triangles, as decimation makes) are split first; fast
 *   marching stays the accurate choice on such meshes.
 * - EXACT: exact polyhedral geodesics by window propagation (the paper's reference [26]).
 * - DIJKSTRA: shortest paths along edges; the fastest, but over-estimates distances
 *   (metrication).
 *
 * Input port 0: a triangle mesh (see vtkMeshPreparation). Input port 1 (optional): a data set
 * whose points are seeds, each snapped to its nearest mesh vertex; used together with SeedIds.
 *
 * Output port 0: the mesh with the point array `GeodesicDistance` (double). Vertices that no seed
 * reaches (another connected component) get NaN, which VTK's ranges and ParaView's color maps
 * skip (shown in the NaN color). Field data: `GeodesicSetupSeconds`, `GeodesicSolveSeconds`.
 *
 * Output port 1: for each id of TargetIds, the shortest path on the surface from the nearest seed
 * to that vertex, as one polyline (points from seed to target) across the triangles, with the cell
 * array `TargetId` and the point array `GeodesicDistance` (the field interpolated along the path).
 * Paths are traced by descending the distance field, so their accuracy follows the method's.
 *
 * With no seed (neither SeedIds nor seed points), the filter reports an error. Seed ids outside
 * the mesh are an error too.
 *
 * @sa vtkMeshSkeletonAlgorithm vtkMDSEmbedding
 */
#ifndef vtkMeshGeodesicDistance_h
#define vtkMeshGeodesicDistance_h

#include "MeshSkeletonFiltersModule.h" // For export macro
#include "vtkMeshSkeletonAlgorithm.h"
#include "vtkSmartPointer.h" // For the id lists

class vtkIdList;

class MESHSKELETONFILTERS_EXPORT vtkMeshGeodesicDistance : public vtkMeshSkeletonAlgorithm
{
public:
  static vtkMeshGeodesicDistance* New();
  vtkTypeMacro(vtkMeshGeodesicDistance, vtkMeshSkeletonAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// Heat method: the time step is HeatTimeFactor times the squared mean edge length (the
  /// default, GeodesicSolverParameters::HeatTimeFactor's, is the paper's choice). Smaller is
  /// sharper but less stable on irregular meshes.
  vtkSetClampMacro(HeatTimeFactor, double, 0.01, 100.0);
  vtkGetMacro(HeatTimeFactor, double);
  ///@}

  ///@{
  /// Seed vertices (point ids of input 0). Copied on set.
  void SetSeedIds(vtkIdList* ids);
  vtkIdList* GetSeedIds() { return this->SeedIds; }
  void AddSeedId(vtkIdType id);
  void RemoveAllSeedIds();
  ///@}

  ///@{
  /// Target vertices of the shortest paths written to output port 1. Default none.
  void SetTargetIds(vtkIdList* ids);
  vtkIdList* GetTargetIds() { return this->TargetIds; }
  void AddTargetId(vtkIdType id);
  void RemoveAllTargetIds();
  ///@}

  /// Convenience for input port 1: points used as seeds (snapped to the nearest vertex).
  void SetSeedPointsConnection(vtkAlgorithmOutput* output) { this->SetInputConnection(1, output); }

protected:
  vtkMeshGeodesicDistance();
  ~vtkMeshGeodesicDistance() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  double HeatTimeFactor; // the constructor sets the default (see SetHeatTimeFactor)
  vtkSmartPointer<vtkIdList> SeedIds;
  vtkSmartPointer<vtkIdList> TargetIds;

private:
  vtkMeshGeodesicDistance(const vtkMeshGeodesicDistance&) = delete;
  void operator=(const vtkMeshGeodesicDistance&) = delete;
};

#endif
