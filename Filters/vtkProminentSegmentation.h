// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkProminentSegmentation
 * @brief   Segmentation of a closed triangle mesh into a core S_0 and prominent branches S_i, one
 *          per feature point, with the connecting rings between them: the skeleton's second
 *          stage as a filter of its own.
 *
 * The paper's sections 4 and 5.1 (see Filters/Core/ProminentSegmentation.h): feature points are
 * the maxima of the geodesic sum that lie on the convex hull of the MDS embedding S_MDS; the core
 * is what stays on the hull after spherical mirroring; each remaining piece with a feature point
 * is a branch.
 *
 * Input: either the output of vtkMDSEmbedding (points = S_MDS, point array
 * `OriginalCoordinates`, field array `LandmarkIds`), or a plain triangle mesh (run
 * vtkMeshPreparation first), for which this filter computes the geodesics and the embedding
 * itself with the settings of its superclass, vtkSegmentationSettingsAlgorithm, exactly as
 * vtkMeshSkeleton (which shares them) does. Which one is decided by the presence of
 * `OriginalCoordinates` (3 components, one tuple per point).
 *
 * With an MDS input the landmark distance rows that give the geodesic sums are not part of the
 * input: they are recomputed with the geodesic solver of GeodesicMethod on the original
 * coordinates, from the landmarks listed in `LandmarkIds` (from NumberOfLandmarks farthest-point
 * landmarks when that array is missing). The MDS parameters of this filter are then unused. With
 * the same embedding parameters (vtkMDSEmbedding's LandmarksPerRound set to the pipeline's one
 * landmark per round; its own default chooses slightly different landmarks) the result equals
 * that of the plain-mesh path and of vtkMeshSkeleton's port 1 (DESIGN.md, Segmentation).
 *
 * Each connected component is segmented on its own; components with fewer than
 * MinimumComponentVertices vertices are skipped with a warning (SegmentId -1). Branch ids are
 * unique over components; the cores of all components are segment 0.
 *
 * Output port 0, the segmented mesh in original coordinates (the input's cells and data, without
 * `OriginalCoordinates`): point arrays `SegmentId` (0 core, 1..k branches; the active scalars),
 * `FeaturePoint` (0/1), `ConnectingRing` (the branch whose connecting ring LOOP_i the vertex lies
 * on, on the branch side, else 0), `GeodesicSum` (normalized per component),
 * `EmbeddedCoordinates` (S_MDS, 3 components; NaN on unsegmented components), which
 * vtkNodeRingSkeleton cuts the core's central rings on; cell array `SegmentId`. Output port 1, the
 * feature points: vertices with point arrays `PointId` (in the mesh), `SegmentId` and
 * `GeodesicSum`. Both carry the field data `NumberOfFeaturePoints`, `NumberOfBranches`,
 * `GeodesicSeconds`, `MDSSeconds` (the embedding, or the landmark rows for an MDS input),
 * `SegmentationSeconds` (with the refinement) and `RefinementSeconds`.
 *
 * Defaults: those of vtkSegmentationSettingsAlgorithm.
 *
 * @sa vtkMDSEmbedding vtkNodeRingSkeleton vtkMeshSkeleton
 */
#ifndef vtkProminentSegmentation_h
#define vtkProminentSegmentation_h

#include "MeshSkeletonFiltersModule.h" // For export macro
#include "vtkSegmentationSettingsAlgorithm.h"

class MESHSKELETONFILTERS_EXPORT vtkProminentSegmentation : public vtkSegmentationSettingsAlgorithm
{
public:
  static vtkProminentSegmentation* New();
  vtkTypeMacro(vtkProminentSegmentation, vtkSegmentationSettingsAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// Results of the last update: feature points with a branch, branches, and whether the input
  /// was taken as an MDS embedding.
  vtkGetMacro(NumberOfFeaturePoints, int);
  vtkGetMacro(NumberOfBranches, int);
  vtkGetMacro(UsedInputEmbedding, bool);
  /// Branches whose ring the refinement moved, and those that kept theirs because the cut broke
  /// an invariant.
  vtkGetMacro(NumberOfRefinedBranches, int);
  vtkGetMacro(NumberOfRejectedRefinements, int);
  ///@}

protected:
  vtkProminentSegmentation();
  ~vtkProminentSegmentation() override = default;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int NumberOfFeaturePoints = 0;
  int NumberOfBranches = 0;
  bool UsedInputEmbedding = false;
  int NumberOfRefinedBranches = 0;
  int NumberOfRejectedRefinements = 0;

private:
  vtkProminentSegmentation(const vtkProminentSegmentation&) = delete;
  void operator=(const vtkProminentSegmentation&) = delete;
};

#endif
