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
 * principal curve, and the joining into one tree (see Filters/Core/Pipeline/SkeletonPipeline.h). The stages
 * share their work: the landmark rows of the MDS give the geodesic sums of the segmentation.
 *
 * Input: a closed surface mesh (any polygons; it is prepared first). Components with fewer than
 * MinimumComponentVertices vertices are skipped with a warning.
 *
 * The settings of the segmentation (geodesic method, MDS, feature points, mirroring, boundary
 * refinement, MinimumComponentVertices) are the superclass's, vtkSegmentationSettingsAlgorithm,
 * shared with vtkProminentSegmentation; this class adds those of the node rings, the large-mesh
 * switch of the geodesics, KeepInside and the preparation.
 *
 * Output port 0, the skeleton: polylines (one per chain between ends and junctions), point arrays
 * `Radius` (mean distance from a ring centre to its ring: the local thickness), `SegmentId` (0
 * core, i branch), `NodeType` (0 interior, 1 end, 2 junction), `ComponentId`; cell array
 * `BranchId`. Field data: `PreparationSeconds`, `GeodesicSeconds`, `MDSSeconds`,
 * `SegmentationSeconds` (with the boundary refinement), `RefinementSeconds`, `SkeletonSeconds`,
 * `TotalSeconds`, `NumberOfFeaturePoints`,
 * `NumberOfBranches`, `InsideFraction` (samples of the skeleton inside the mesh),
 * `NumberOfPointsMovedInside`, `NumberOfCavityRings` (rings left out at branch tips because their
 * centres lie in a cavity, such as an open mouth), `NumberOfMovedRingSources` (branches whose
 * rings start off PF_i, see RingsFromMainTip). Output port 1, the segmented mesh (prepared,
 * original coordinates): point arrays `SegmentId`, `FeaturePoint`, `ConnectingRing`, `GeodesicSum`,
 * `EmbeddedCoordinates` (S_MDS), `ComponentId`; cell array `SegmentId`. Output port 2, the feature
 * points: vertices with point arrays `PointId` (in the segmented mesh), `SegmentId` and
 * `GeodesicSum`. Branch ids are unique over components; the cores of all components are segment 0.
 */
#ifndef vtkMeshSkeleton_h
#define vtkMeshSkeleton_h

#include "MeshSkeletonFiltersModule.h" // For export macro
#include "vtkSegmentationSettingsAlgorithm.h"

class MESHSKELETONFILTERS_EXPORT vtkMeshSkeleton : public vtkSegmentationSettingsAlgorithm
{
public:
  static vtkMeshSkeleton* New();
  vtkTypeMacro(vtkMeshSkeleton, vtkSegmentationSettingsAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// How the node rings are built (see NodeRingMethod). GeodesicMethods and MirrorMethods are
  /// the superclass's.
  enum NodeRingMethods
  {
    VERTEX_BANDS = 0,
    ISO_CONTOURS = 1,
    LOOP_BLENDED_CONTOURS = 2
  };

  ///@{
  /// Node rings per branch (default 25; the paper uses 20-30) and how they are built:
  /// LOOP_BLENDED_CONTOURS (default) cuts iso-lines of the geodesic distance from the feature
  /// point blended with the distance from the connecting ring, so that the rings reach a ring
  /// that is tilted across its limb; ISO_CONTOURS cuts iso-lines of the distance alone, which
  /// stop at the ring's nearest point; VERTEX_BANDS is the paper's vertex sets.
  vtkSetClampMacro(NumberOfNodeRings, int, 2, 200);
  vtkGetMacro(NumberOfNodeRings, int);
  vtkSetClampMacro(NodeRingMethod, int, VERTEX_BANDS, LOOP_BLENDED_CONTOURS);
  vtkGetMacro(NodeRingMethod, int);
  ///@}

  ///@{
  /// When a branch's feature point PF_i lies on a small appendage of the branch, measure its node
  /// rings from the top of the branch's largest part instead (default on; FindMainTip in
  /// Filters/Core/NodeRings.h). Climbing the distance from the connecting ring, PF_i's part is
  /// kept while it has at least a quarter of the largest part's area at a fork. Why: a head's
  /// PF_i can be the mouth in one pose and an ear in the other (TOSCA cat0 / cat1), and its
  /// skeleton followed it: lengths 30% apart, 1.5% with this option.
  vtkSetMacro(RingsFromMainTip, bool);
  vtkGetMacro(RingsFromMainTip, bool);
  vtkBooleanMacro(RingsFromMainTip, bool);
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
  /// A core whose longest principal axis (area-weighted, in S_MDS when the segmentation left it)
  /// is less than this times the second is round, and its skeleton is its centre, where all
  /// branches meet (default 1.15: spherical bodies measure 1.01-1.03, the CGAL hand's palm 1.13,
  /// elongated bodies 1.2 and more). 1 always fits a curve.
  vtkSetClampMacro(RoundCoreAxisRatio, double, 1.0, 10.0);
  vtkGetMacro(RoundCoreAxisRatio, double);
  ///@}

  ///@{
  /// Move ring centres and core points that fall outside the mesh to the centre of the largest
  /// inscribed ball in their ring's plane (default on; the paper's section 7 limitation).
  vtkSetMacro(KeepInside, bool);
  vtkGetMacro(KeepInside, bool);
  vtkBooleanMacro(KeepInside, bool);
  ///@}

  ///@{
  /// Preparation: merge tolerance (see vtkMeshPreparation, default 0). The smallest component
  /// that gets a skeleton is the superclass's MinimumComponentVertices.
  vtkSetClampMacro(MergeTolerance, double, 0.0, 0.1);
  vtkGetMacro(MergeTolerance, double);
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

  int NumberOfNodeRings = 25;
  int NodeRingMethod = LOOP_BLENDED_CONTOURS;
  bool RingsFromMainTip = true;
  vtkIdType HeatMaximumVertices = 200000;
  int LargeMeshGeodesicMethod = DIJKSTRA;
  double RoundCoreAxisRatio = 1.15;
  bool KeepInside = true;
  double MergeTolerance = 0.0;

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
