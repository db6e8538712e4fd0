// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkMeshSkeleton
 * @brief   The curve skeleton of a closed triangle mesh by prominent segmentation: the whole
 *          pipeline in one filter.
 *
 * Runs, on each connected component of the input: mesh preparation (vtkMeshPreparation),
 * geodesic distances (one solver set up once), the MDS embedding S_MDS (landmark MDS with stress
 * refinement), the prominent segmentation into a core S_0 and branches S_i (feature points on the
 * convex hull of S_MDS, core by spherical mirroring), node rings and branch polylines, the core's
 * principal curve, and the joining into one tree (see Filters/Core/CurveSkeleton.h). The stages
 * share their work: the landmark rows of the MDS give the geodesic sums of the segmentation.
 *
 * Input: a closed surface mesh (any polygons; it is prepared first). Components with fewer than
 * MinimumComponentVertices vertices are skipped with a warning.
 *
 * Output port 0, the skeleton: polylines (one per chain between ends and junctions), point arrays
 * `Radius` (mean distance from a ring centre to its ring: the local thickness), `SegmentId` (0
 * core, i branch), `NodeType` (0 interior, 1 end, 2 junction), `ComponentId`; cell array
 * `BranchId`. Field data: `PreparationSeconds`, `GeodesicSeconds`, `MDSSeconds`,
 * `SegmentationSeconds` (with the boundary refinement), `RefinementSeconds`, `SkeletonSeconds`,
 * `TotalSeconds`, `NumberOfFeaturePoints`,
 * `NumberOfBranches`, `InsideFraction` (samples of the skeleton inside the mesh),
 * `NumberOfPointsMovedInside`. Output port 1, the segmented mesh (prepared, original coordinates):
 * point arrays `SegmentId`, `FeaturePoint`, `ConnectingRing`, `GeodesicSum`, `ComponentId`; cell
 * array `SegmentId`. Output port 2, the feature points: vertices with point arrays `PointId` (in
 * the segmented mesh), `SegmentId` and `GeodesicSum`. Branch ids are unique over components; the
 * cores of all components are segment 0.
 */
#ifndef vtkMeshSkeleton_h
#define vtkMeshSkeleton_h

#include "MeshSkeletonFiltersModule.h" // For export macro
#include "vtkPolyDataAlgorithm.h"

class MESHSKELETONFILTERS_EXPORT vtkMeshSkeleton : public vtkPolyDataAlgorithm
{
public:
  static vtkMeshSkeleton* New();
  vtkTypeMacro(vtkMeshSkeleton, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum GeodesicMethods
  {
    DIJKSTRA = 0,
    HEAT = 1,
    EXACT = 2,
    FASTMARCHING = 3
  };
  enum MirrorMethods
  {
    INVERSION = 0,
    FLIPPING = 1
  };
  enum NodeRingMethods
  {
    VERTEX_BANDS = 0,
    ISO_CONTOURS = 1
  };

  ///@{
  /// Geodesic method of every stage. Default HEAT: the stages' parameters were measured with it
  /// and it embeds the TOSCA poses the most pose-invariantly (vtkMDSEmbedding); FASTMARCHING has
  /// ten times smaller errors (vtkMeshGeodesicDistance) but, with the same parameters, finds 4
  /// feature points on CGAL's armadillo where heat finds 8. Above HeatMaximumVertices, see below.
  vtkSetClampMacro(GeodesicMethod, int, DIJKSTRA, FASTMARCHING);
  vtkGetMacro(GeodesicMethod, int);
  void SetGeodesicMethodToFastMarching() { this->SetGeodesicMethod(FASTMARCHING); }
  ///@}

  ///@{
  /// MDS: number of landmarks (default 64) and stress iterations (default 40, the paper's 30-50),
  /// and the seed of the first landmark (default 0).
  vtkSetClampMacro(NumberOfLandmarks, int, 4, 4096);
  vtkGetMacro(NumberOfLandmarks, int);
  vtkSetClampMacro(NumberOfStressIterations, int, 0, 1000);
  vtkGetMacro(NumberOfStressIterations, int);
  vtkSetClampMacro(RandomSeed, int, 0, VTK_INT_MAX);
  vtkGetMacro(RandomSeed, int);
  ///@}

  ///@{
  /// Feature points: radius of the neighbourhood in which a feature point is the maximum of the
  /// geodesic sum, as a fraction of the largest geodesic distance (default 0.1); least relative
  /// prominence (default 0.05); FineFeatures (default off) uses a 0.04 radius to find small
  /// features such as ears that larger neighbours mask (the paper's section 6).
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
  /// which finds the limbs of real meshes (Princeton mean Rand index error 0.17, CGAL man 5
  /// feature points); INVERSION, the paper's spherical mirroring r -> R^2/r (0.45, man 1).
  vtkSetClampMacro(MirrorMethod, int, INVERSION, FLIPPING);
  vtkGetMacro(MirrorMethod, int);
  ///@}

  ///@{
  /// Boundary refinement (default off): each connecting ring is moved to a minimum cut on
  /// dihedral-angle capacities in a band around it, so that it follows the concave crease where
  /// the branch meets the core (Katz and Tal 2003; Filters/Core/BoundaryRefinement.h); a branch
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
  /// Node rings per branch (default 25; the paper uses 20-30) and how they are built:
  /// ISO_CONTOURS (default) cuts iso-lines of the geodesic distance across the triangles;
  /// VERTEX_BANDS is the paper's vertex sets.
  vtkSetClampMacro(NumberOfNodeRings, int, 2, 200);
  vtkGetMacro(NumberOfNodeRings, int);
  vtkSetClampMacro(NodeRingMethod, int, VERTEX_BANDS, ISO_CONTOURS);
  vtkGetMacro(NodeRingMethod, int);
  ///@}

  ///@{
  /// When GeodesicMethod is HEAT, a component with more vertices than HeatMaximumVertices
  /// (default 200,000; 0 never switches) is measured with LargeMeshGeodesicMethod (default
  /// DIJKSTRA) for the embedding and the segmentation, and with FASTMARCHING for its node rings:
  /// the heat set-up grows faster than the mesh (36 s and 3 GB of the 174 s a 1M-vertex star took
  /// with heat everywhere), while the rows of the landmarks only need to be cheap
  /// (vtkMDSEmbedding makes the same switch) and the rings smooth and accurate.
  vtkSetClampMacro(HeatMaximumVertices, vtkIdType, 0, VTK_ID_MAX);
  vtkGetMacro(HeatMaximumVertices, vtkIdType);
  vtkSetClampMacro(LargeMeshGeodesicMethod, int, DIJKSTRA, FASTMARCHING);
  vtkGetMacro(LargeMeshGeodesicMethod, int);
  ///@}

  ///@{
  /// Move ring centres and core points that fall outside the mesh to the centre of the largest
  /// inscribed ball in their ring's plane (default on; the paper's section 7 limitation).
  vtkSetMacro(KeepInside, bool);
  vtkGetMacro(KeepInside, bool);
  vtkBooleanMacro(KeepInside, bool);
  ///@}

  ///@{
  /// Preparation: merge tolerance (see vtkMeshPreparation, default 0) and the smallest
  /// component that gets a skeleton (default 50 vertices).
  vtkSetClampMacro(MergeTolerance, double, 0.0, 0.1);
  vtkGetMacro(MergeTolerance, double);
  vtkSetClampMacro(MinimumComponentVertices, int, 4, VTK_INT_MAX);
  vtkGetMacro(MinimumComponentVertices, int);
  ///@}

  ///@{
  /// Results of the last update (also in the skeleton's field data).
  vtkGetMacro(NumberOfFeaturePoints, int);
  vtkGetMacro(NumberOfBranches, int);
  vtkGetMacro(NumberOfSkeletonComponents, int);
  vtkGetMacro(InsideFraction, double);
  /// Branches whose ring the refinement moved, and those that kept theirs because the cut broke
  /// an invariant.
  vtkGetMacro(NumberOfRefinedBranches, int);
  vtkGetMacro(NumberOfRejectedRefinements, int);
  ///@}

protected:
  vtkMeshSkeleton();
  ~vtkMeshSkeleton() override = default;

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
  int NumberOfNodeRings = 25;
  int NodeRingMethod = ISO_CONTOURS;
  vtkIdType HeatMaximumVertices = 200000;
  int LargeMeshGeodesicMethod = DIJKSTRA;
  bool KeepInside = true;
  double MergeTolerance = 0.0;
  int MinimumComponentVertices = 50;

  int NumberOfFeaturePoints = 0;
  int NumberOfBranches = 0;
  int NumberOfSkeletonComponents = 0;
  double InsideFraction = 0.0;
  int NumberOfRefinedBranches = 0;
  int NumberOfRejectedRefinements = 0;

private:
  vtkMeshSkeleton(const vtkMeshSkeleton&) = delete;
  void operator=(const vtkMeshSkeleton&) = delete;
};

#endif
