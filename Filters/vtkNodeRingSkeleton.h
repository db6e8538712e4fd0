// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkNodeRingSkeleton
 * @brief   The curve skeleton of a segmented mesh: node rings along each branch, a principal
 *          curve through the core, joined into one tree. The skeleton's last stage as a filter of
 *          its own.
 *
 * The paper's sections 5.2 and 5.3 (see Filters/Core/Skeleton/SkeletonStage.h): each branch S_i
 * gets NumberOfNodeRings rings of equal geodesic distance from its feature point PF_i towards its
 * connecting ring LOOP_i, whose centers form the branch's polyline (with RingsFromMainTip, from
 * the top of the branch's largest part instead when PF_i lies on a small appendage of it); the
 * core S_0 gets a principal curve through the centers of central rings; the curves are joined
 * into a tree. With KeepInside, centers outside the mesh are moved inside. GeodesicMethod
 * (vtkMeshSkeletonAlgorithm) measures the distances from PF_i inside each branch; heat falls
 * back to Dijkstra with a warning when its set-up fails.
 *
 * Input: a segmented closed triangle mesh in original coordinates, as vtkProminentSegmentation's
 * output port 0 (or vtkMeshSkeleton's port 1) writes it: point arrays `SegmentId` (0 core, i
 * branch; required), `FeaturePoint` (1 at feature points; required), `ConnectingRing` (optional:
 * recomputed as the branch vertices next to the core when missing) and `GeodesicSum` (optional:
 * when a branch holds several feature points, the one of largest sum is PF_i, else the first)
 * and `EmbeddedCoordinates` (optional: S_MDS, 3 components; when present the core's central
 * rings are cut across its long axis there, so that a bent core keeps its centers on its axis,
 * else in the mesh's own coordinates as the paper does).
 * Each connected component with a core vertex is skeletonized on its own (others are skipped
 * with a warning); a branch without a feature point gets no skeleton (warning).
 *
 * Output: the skeleton as vtkMeshSkeleton's port 0: polylines with point arrays `Radius`,
 * `SegmentId` (the input's ids), `NodeType` (0 interior, 1 end, 2 junction), `ComponentId` and
 * cell array `BranchId`; field data `SkeletonSeconds`, `NumberOfBranches`, `InsideFraction`
 * (samples of the skeleton inside the mesh, length-weighted over components),
 * `NumberOfPointsMovedInside` and `NumberOfCavityRings` (rings left out at branch tips because
 * their centers lie in a cavity, such as an open mouth: with KeepInside, a branch starts at the
 * first of three successive rings whose centers are inside) and `NumberOfMovedRingSources`
 * (branches whose rings start off PF_i, see RingsFromMainTip).
 *
 * Defaults: the constructor takes every setting from a default-constructed
 * SkeletonStageParameters (Filters/Core/Skeleton/SkeletonStage.h and the structs it holds).
 *
 * @sa vtkProminentSegmentation vtkMeshSkeleton
 */
#ifndef vtkNodeRingSkeleton_h
#define vtkNodeRingSkeleton_h

#include "MeshSkeletonFiltersModule.h" // For export macro
#include "vtkMeshSkeletonAlgorithm.h"

class MESHSKELETONFILTERS_EXPORT vtkNodeRingSkeleton : public vtkMeshSkeletonAlgorithm
{
public:
  static vtkNodeRingSkeleton* New();
  vtkTypeMacro(vtkNodeRingSkeleton, vtkMeshSkeletonAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// How the node rings are built (see NodeRingMethod).
  enum NodeRingMethods
  {
    VERTEX_BANDS = 0,         ///< the paper's vertex sets
    ISO_CONTOURS = 1,         ///< iso-lines of the distance from PF_i
    LOOP_BLENDED_CONTOURS = 2 ///< iso-lines blended with the distance from LOOP_i
  };

  ///@{
  /// Node rings per branch (the paper uses 20-30) and how they are built (NodeRings.h):
  /// LOOP_BLENDED_CONTOURS cuts iso-lines of the geodesic distance from the feature point
  /// blended with the distance from the connecting ring, so that the rings reach a ring that is
  /// tilted across its limb; ISO_CONTOURS cuts iso-lines of the distance alone, which stop at
  /// the ring's nearest point; VERTEX_BANDS is the paper's vertex sets.
  vtkSetClampMacro(NumberOfNodeRings, int, 2, 200);
  vtkGetMacro(NumberOfNodeRings, int);
  vtkSetClampMacro(NodeRingMethod, int, VERTEX_BANDS, LOOP_BLENDED_CONTOURS);
  vtkGetMacro(NodeRingMethod, int);
  ///@}

  ///@{
  /// When a branch's feature point PF_i lies on a small appendage of the branch, measure its node
  /// rings from the top of the branch's largest part instead (FindMainTip in
  /// Filters/Core/Skeleton/NodeRings.h). Climbing the distance from the connecting ring, PF_i's
  /// part is kept while it has at least a quarter of the largest part's area at a fork. Why: a
  /// head's PF_i can be the mouth in one pose and an ear in the other (TOSCA cat0 / cat1), and
  /// its skeleton followed it (DESIGN.md, Skeleton).
  vtkSetMacro(RingsFromMainTip, bool);
  vtkGetMacro(RingsFromMainTip, bool);
  vtkBooleanMacro(RingsFromMainTip, bool);
  ///@}

  ///@{
  /// A core whose longest principal axis (area-weighted, in S_MDS when the segmentation left it)
  /// is less than this times the second is round, and its skeleton is its center, where all
  /// branches meet (SkeletonStageParameters::RoundCoreAxisRatio). 1 always fits a curve.
  vtkSetClampMacro(RoundCoreAxisRatio, double, 1.0, 10.0);
  vtkGetMacro(RoundCoreAxisRatio, double);
  ///@}

  ///@{
  /// Move ring centers and core points that fall outside the mesh to the center of the largest
  /// inscribed ball in their ring's plane (the paper's section 7 limitation).
  vtkSetMacro(KeepInside, bool);
  vtkGetMacro(KeepInside, bool);
  vtkBooleanMacro(KeepInside, bool);
  ///@}

  ///@{
  /// Results of the last update (also in the output's field data).
  vtkGetMacro(NumberOfBranches, int);
  vtkGetMacro(NumberOfSkeletonComponents, int);
  vtkGetMacro(InsideFraction, double);
  ///@}

protected:
  vtkNodeRingSkeleton();
  ~vtkNodeRingSkeleton() override;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  // Value-initialized here; the constructor sets the defaults (see the class description).
  int NumberOfNodeRings{};
  int NodeRingMethod{};
  bool RingsFromMainTip{};
  double RoundCoreAxisRatio{};
  bool KeepInside{};

  int NumberOfBranches = 0;
  int NumberOfSkeletonComponents = 0;
  double InsideFraction = 0.0;

private:
  vtkNodeRingSkeleton(const vtkNodeRingSkeleton&) = delete;
  void operator=(const vtkNodeRingSkeleton&) = delete;
};

#endif
