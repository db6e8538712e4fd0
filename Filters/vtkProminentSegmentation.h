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
 * itself with the parameters below, exactly as vtkMeshSkeleton does. Which one is decided by the
 * presence of `OriginalCoordinates` (3 components, one tuple per point).
 *
 * With an MDS input the landmark distance rows that give the geodesic sums are not part of the
 * input: they are recomputed with the geodesic solver of GeodesicMethod on the original
 * coordinates, from the landmarks listed in `LandmarkIds` (from NumberOfLandmarks farthest-point
 * landmarks when that array is missing). The MDS parameters of this filter are then unused. With
 * the same embedding parameters (vtkMDSEmbedding's LandmarksPerRound 1, vtkMeshSkeleton's; its
 * default 8 chooses slightly different landmarks) the result equals that of the plain-mesh path
 * and of vtkMeshSkeleton's port 1: on TOSCA wolf0, every SegmentId; with 8, 85% of them.
 *
 * Each connected component is segmented on its own; components with fewer than
 * MinimumComponentVertices vertices are skipped with a warning (SegmentId -1). Branch ids are
 * unique over components; the cores of all components are segment 0.
 *
 * Output port 0, the segmented mesh in original coordinates (the input's cells and data, without
 * `OriginalCoordinates`): point arrays `SegmentId` (0 core, 1..k branches; the active scalars),
 * `FeaturePoint` (0/1), `ConnectingRing` (the branch whose connecting ring LOOP_i the vertex lies
 * on, on the branch side, else 0), `GeodesicSum` (normalised per component); cell array
 * `SegmentId`. Output port 1, the feature points: vertices with point arrays `PointId` (in the
 * mesh), `SegmentId` and `GeodesicSum`. Both carry the field data `NumberOfFeaturePoints`,
 * `NumberOfBranches`, `GeodesicSeconds`, `MDSSeconds` (the embedding, or the landmark rows for an
 * MDS input), `SegmentationSeconds` (with the refinement) and `RefinementSeconds`.
 */
#ifndef vtkProminentSegmentation_h
#define vtkProminentSegmentation_h

#include "MeshSkeletonFiltersModule.h" // For export macro
#include "vtkPolyDataAlgorithm.h"

class MESHSKELETONFILTERS_EXPORT vtkProminentSegmentation : public vtkPolyDataAlgorithm
{
public:
  static vtkProminentSegmentation* New();
  vtkTypeMacro(vtkProminentSegmentation, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// The geodesic methods, numbered as in vtkMeshGeodesicDistance.
  enum GeodesicMethods
  {
    DIJKSTRA = 0,
    HEAT = 1,
    EXACT = 2,
    FASTMARCHING = 3
  };
  /// The mirrorings of the core extraction, numbered as in vtkMeshSkeleton.
  enum MirrorMethods
  {
    INVERSION = 0,
    FLIPPING = 1
  };

  ///@{
  /// Geodesic method of the solver (landmark rows, MDS, Voronoi split of shared pieces).
  /// Default HEAT, as vtkMeshSkeleton.
  vtkSetClampMacro(GeodesicMethod, int, DIJKSTRA, FASTMARCHING);
  vtkGetMacro(GeodesicMethod, int);
  void SetGeodesicMethodToFastMarching() { this->SetGeodesicMethod(FASTMARCHING); }
  ///@}

  ///@{
  /// MDS of a plain-mesh input (see vtkMDSEmbedding): number of landmarks (default 64; also the
  /// number of farthest-point landmarks for an MDS input without `LandmarkIds`), stress
  /// iterations (default 40) and the seed of the first landmark (default 0).
  vtkSetClampMacro(NumberOfLandmarks, int, 4, 4096);
  vtkGetMacro(NumberOfLandmarks, int);
  vtkSetClampMacro(NumberOfStressIterations, int, 0, 1000);
  vtkGetMacro(NumberOfStressIterations, int);
  vtkSetClampMacro(RandomSeed, int, 0, VTK_INT_MAX);
  vtkGetMacro(RandomSeed, int);
  ///@}

  ///@{
  /// Feature points, as in vtkMeshSkeleton: neighbourhood radius as a fraction of the largest
  /// geodesic distance (default 0.1), least relative prominence (default 0.05), FineFeatures
  /// (default off: a 0.04 radius that finds small features such as ears).
  vtkSetClampMacro(FeatureNeighbourhoodFraction, double, 0.005, 0.5);
  vtkGetMacro(FeatureNeighbourhoodFraction, double);
  vtkSetClampMacro(MinimumProminence, double, 0.0, 1.0);
  vtkGetMacro(MinimumProminence, double);
  vtkSetMacro(FineFeatures, bool);
  vtkGetMacro(FineFeatures, bool);
  vtkBooleanMacro(FineFeatures, bool);
  ///@}

  ///@{
  /// How the core is found: FLIPPING (default), r -> 2R - r with a 0.02 core tolerance and the
  /// separation of feature points that share a piece (see Filters/Core/ProminentSegmentation.h),
  /// which finds the limbs of real meshes (Princeton mean Rand index error 0.17); INVERSION, the
  /// paper's spherical mirroring r -> R^2/r (0.45).
  vtkSetClampMacro(MirrorMethod, int, INVERSION, FLIPPING);
  vtkGetMacro(MirrorMethod, int);
  void SetMirrorMethodToInversion() { this->SetMirrorMethod(INVERSION); }
  void SetMirrorMethodToFlipping() { this->SetMirrorMethod(FLIPPING); }
  ///@}

  ///@{
  /// Boundary refinement (default off): each connecting ring is moved to a minimum cut on
  /// dihedral-angle capacities in a band around it, so that it follows the concave crease where
  /// the branch meets the core (Katz and Tal 2003; Filters/Core/BoundaryRefinement.h). A branch
  /// whose cut would break the segmentation's invariants keeps its unrefined ring.
  /// RefinementBandWidth: half-width of the band as a fraction of the ring's radius (mean
  /// distance of its vertices from their centroid), default 2.
  vtkSetMacro(RefineBoundaries, bool);
  vtkGetMacro(RefineBoundaries, bool);
  vtkBooleanMacro(RefineBoundaries, bool);
  vtkSetClampMacro(RefinementBandWidth, double, 0.05, 4.0);
  vtkGetMacro(RefinementBandWidth, double);
  ///@}

  ///@{
  /// The smallest component that is segmented (default 50 vertices).
  vtkSetClampMacro(MinimumComponentVertices, int, 4, VTK_INT_MAX);
  vtkGetMacro(MinimumComponentVertices, int);
  ///@}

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

  int GeodesicMethod = HEAT;
  int NumberOfLandmarks = 64;
  int NumberOfStressIterations = 40;
  int RandomSeed = 0;
  double FeatureNeighbourhoodFraction = 0.1;
  double MinimumProminence = 0.05;
  bool FineFeatures = false;
  int MirrorMethod = FLIPPING;
  bool RefineBoundaries = false;
  double RefinementBandWidth = 2.0;
  int MinimumComponentVertices = 50;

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
