// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkMeshSkeleton
 * @brief   The curve skeleton of a closed triangle mesh by prominent segmentation: the whole
 *          pipeline in one filter.
 *
 * Runs, on each connected component of the input (the components at the same time, through the
 * one parallel-for, each giving the skeleton it would alone; stored in component order): mesh
 * preparation (vtkMeshPreparation), geodesic distances (one solver set up once), the MDS embedding
 * S_MDS (landmark MDS with stress refinement), the prominent segmentation into a core S_0 and
 * branches S_i (feature points on the convex hull of S_MDS, core by spherical mirroring), node
 * rings and branch polylines, the core's principal curve, and the joining into one tree (see
 * Filters/Core/Pipeline/SkeletonPipeline.h). The stages share their work: the landmark rows of the
 * MDS give the geodesic sums of the segmentation.
 *
 * Input: a surface mesh (any polygons; it is prepared first, and repaired as the preparation's
 * Repair setting says: holes filled, part soups wrapped, low-poly parts refined; see
 * vtkMeshPreparation). Components with fewer than MinimumComponentVertices vertices are skipped
 * with a warning. Optional input port 1: that preparation already done, vtkMeshPreparation's
 * output for port 0's mesh (as mesh-skeleton has it for its report), which the filter then uses
 * instead of preparing port 0 again (MergeTolerance and Repair are then the given preparation's;
 * PreparationSeconds counts only the conversion; a distributed input is still prepared here).
 *
 * Settings: those of the segmentation (geodesic method, MDS, feature points, mirroring, boundary
 * refinement, MinimumComponentVertices) are the superclass's, vtkSegmentationSettingsAlgorithm,
 * shared with vtkProminentSegmentation. This class adds the node-ring settings and KeepInside,
 * as vtkNodeRingSkeleton's settings of the same names (documented there); the large-mesh switch
 * of the geodesics, as vtkMDSEmbedding's (documented there), except that a switched component's
 * node rings are measured with FASTMARCHING, which gives them smooth, accurate level sets; the
 * preparation's MergeTolerance; and ProxyVertices, the working size above which a component's
 * geodesics, S_MDS and segmentation are computed on a simplification of it (MeshProxy.h), whose
 * segmentation is carried onto the component for the node rings and the rest of the skeleton.
 *
 * Defaults: the constructor takes every setting from the cores' default-constructed parameters:
 * SkeletonPipelineParameters (Filters/Core/Pipeline/SkeletonPipeline.h) and FilterDefaults
 * (Filters/Core/Pipeline/FilterDefaults.h) for the large-mesh switch, PreparationParameters
 * (Filters/Core/Preparation/PreparationParameters.h) for MergeTolerance, RepairParameters
 * (Filters/Core/Preparation/RepairParameters.h) for Repair.
 *
 * Output port 0, the skeleton: polylines (one per chain between ends and junctions), point arrays
 * `Radius` (mean distance from a ring center to its ring: the local thickness), `SegmentId` (0
 * core, i branch), `NodeType` (0 interior, 1 end, 2 junction), `ComponentId`; cell array
 * `BranchId`. Field data: `PreparationSeconds`, `GeodesicSeconds`, `MDSSeconds`,
 * `SegmentationSeconds` (with the boundary refinement), `RefinementSeconds`, `SkeletonSeconds`,
 * `TotalSeconds`, `NumberOfFeaturePoints`,
 * `NumberOfBranches`, `InsideFraction` (samples of the skeleton inside the mesh),
 * `NumberOfPointsMovedInside`, `Repair`, `NumberOfFilledHoles`, `NumberOfOpenBoundaryLoops`,
 * `RepairSeconds` (the preparation's), `ProxyVertices` (vertices of the proxies, summed over
 * the components that took one; 0 when none did), `ProxySeconds` (their simplification and
 * transfer), `NumberOfCavityRings` (rings left out at branch tips because
 * their centers lie in a cavity, such as an open mouth), `NumberOfMovedRingSources` (branches whose
 * rings start off PF_i, see RingsFromMainTip). Output port 1, the segmented mesh (prepared,
 * original coordinates; when the preparation repaired the mesh, the input itself, each point and
 * cell with the arrays of the nearest point of the repaired surface, which the skeleton was
 * computed on): point arrays `SegmentId`, `FeaturePoint`, `ConnectingRing`, `GeodesicSum`,
 * `EmbeddedCoordinates` (S_MDS), `ComponentId`; cell array `SegmentId`. Output port 2, the feature
 * points: vertices with point arrays `PointId` (in the segmented mesh), `SegmentId` and
 * `GeodesicSum`. Branch ids are unique over components; the cores of all components are segment 0.
 *
 * @sa vtkProminentSegmentation vtkNodeRingSkeleton vtkMDSEmbedding vtkMeshPreparation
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

  /// How the node rings are built: see vtkNodeRingSkeleton::NodeRingMethods. GeodesicMethods and
  /// MirrorMethods are the superclasses'.
  enum NodeRingMethods
  {
    VERTEX_BANDS = 0,
    ISO_CONTOURS = 1,
    LOOP_BLENDED_CONTOURS = 2
  };

  ///@{
  /// The skeleton stage (in alphabetical order): see vtkNodeRingSkeleton's settings of the same
  /// names.
  vtkSetMacro(KeepInside, bool);
  vtkGetMacro(KeepInside, bool);
  vtkBooleanMacro(KeepInside, bool);
  vtkSetClampMacro(NodeRingMethod, int, VERTEX_BANDS, LOOP_BLENDED_CONTOURS);
  vtkGetMacro(NodeRingMethod, int);
  vtkSetClampMacro(NumberOfNodeRings, int, 2, 200);
  vtkGetMacro(NumberOfNodeRings, int);
  vtkSetMacro(RingsFromMainTip, bool);
  vtkGetMacro(RingsFromMainTip, bool);
  vtkBooleanMacro(RingsFromMainTip, bool);
  vtkSetClampMacro(RoundCoreAxisRatio, double, 1.0, 10.0);
  vtkGetMacro(RoundCoreAxisRatio, double);
  ///@}

  ///@{
  /// The large-mesh switch of the geodesics: see vtkMDSEmbedding's settings of the same names.
  /// Here it applies to the embedding and the segmentation, and a switched component's node
  /// rings are measured with FASTMARCHING.
  vtkSetClampMacro(HeatMaximumVertices, vtkIdType, 0, VTK_ID_MAX);
  vtkGetMacro(HeatMaximumVertices, vtkIdType);
  vtkSetClampMacro(LargeMeshGeodesicMethod, int, DIJKSTRA, FASTMARCHING);
  vtkGetMacro(LargeMeshGeodesicMethod, int);
  ///@}

  ///@{
  /// The working size: a component with more vertices is segmented on a simplification of about
  /// this many vertices, and its skeleton computed on the component itself; 0 never simplifies.
  /// A simplification that is not one closed manifold surface of the component's genus is not
  /// used (with a warning). The large-mesh switch above counts the vertices that are segmented.
  vtkSetClampMacro(ProxyVertices, int, 0, VTK_INT_MAX);
  vtkGetMacro(ProxyVertices, int);
  ///@}

  ///@{
  /// The merge tolerance and the repair of the preparation (see vtkMeshPreparation, whose
  /// RepairModes Repair takes). The smallest component that gets a skeleton is the
  /// superclass's MinimumComponentVertices.
  vtkSetClampMacro(MergeTolerance, double, 0.0, 0.1);
  vtkGetMacro(MergeTolerance, double);
  vtkSetClampMacro(Repair, int, 0, 3);
  vtkGetMacro(Repair, int);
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
  ~vtkMeshSkeleton() override;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int FillInputPortInformation(int port, vtkInformation* info) override;

  // Value-initialized here; the constructor sets the defaults (see the class description).
  vtkIdType HeatMaximumVertices{};
  bool KeepInside{};
  int LargeMeshGeodesicMethod{};
  double MergeTolerance{};
  int ProxyVertices{};
  int Repair{};
  int NodeRingMethod{};
  int NumberOfNodeRings{};
  bool RingsFromMainTip{};
  double RoundCoreAxisRatio{};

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
