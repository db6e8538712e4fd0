// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file SkeletonStage.h
 * @brief The second half of the skeleton pipeline on one connected triangle mesh: from a
 *        segmentation into core S_0 and branches S_i to the joined skeleton tree (the paper's
 *        sections 5.2, 5.3 and 7). Used by ComputeSkeletonPipeline (SkeletonPipeline.h) and by
 *        vtkNodeRingSkeleton.
 *
 * Branches: node rings from the feature point PF_i towards LOOP_i (NodeRings.h), their centers
 * joined into a polyline (BranchSkeleton.h). Core: a principal curve through the centers of
 * central rings cut along its longest PCA axis (in S_MDS when the embedding is given), weighted
 * by their vertex counts, or its centroid when it is too small for rings or round
 * (RoundCoreAxisRatio; see SkeletonPipeline.h).
 *
 * With KeepInside, a branch starts at its first three successive rings whose centers are inside
 * (FindFirstSolidRing: the rings before them encircle a cavity, such as an open mouth), and
 * every ring center and core point outside the mesh, or nearer to the surface
 * than 0.3 of its ring's radius, is moved to the center of the largest inscribed ball in its
 * ring's plane; an end of the core's curve that lies outside first slides back along the curve
 * (SlidePointInside). The curves are joined
 * into one tree (SkeletonTree.h), which can be faired (SkeletonFairing.h: each chain between tips
 * and junctions a smooth curve inside the mesh; off by default) and whose samples are tested
 * against the mesh for InsideFraction.
 */
#ifndef MeshSkeleton_SkeletonStage_h
#define MeshSkeleton_SkeletonStage_h

#include "BranchSkeleton.h"
#include "CentralRings.h"
#include "NodeRings.h"
#include "Parallel.h"
#include "PrincipalCurve.h"
#include "Progress.h"
#include "ProminentSegmentation.h"
#include "SkeletonFairing.h"
#include "SkeletonTree.h"
#include "TrunkPieces.h"

#include <string>
#include <vector>

namespace meshskeleton
{

class TriangleMesh;

struct SkeletonStageParameters
{
  NodeRingParameters NodeRings;
  BranchSkeletonParameters Branches;
  CentralRingsParameters CentralRings;
  TrunkPiecesParameters Trunk;
  PrincipalCurveParameters CoreCurve;
  SkeletonTreeParameters Tree;
  /// Fairing of the joined tree's chains (SkeletonFairing.h): bends sharper than the part's own
  /// radius are smoothed out, every node kept inside.
  SkeletonFairingParameters Fairing;
  /// A core whose longest principal axis (area-weighted standard deviation of its vertices along
  /// it, see ComputePrincipalAxes) is less than this times the second one is round, and its
  /// skeleton is its center: a ball has no axis of its own. The default lies between the ratios
  /// measured on spherical bodies and on elongated ones (DESIGN.md, Skeleton); 1 always fits a
  /// curve.
  double RoundCoreAxisRatio = 1.15;
  /// Move ring centers and core-curve points that fall outside the mesh to its inside.
  bool KeepInside = true;
  /// Spacing of the samples along the skeleton for the inside fraction, as a fraction of the
  /// bounding-box diagonal.
  double InsideSampleSpacing = 0.005;
};

struct SkeletonStageResult
{
  bool Success = false;
  std::string Error;
  /// Non-fatal remarks (a branch without a skeleton, a fallback solver, ...).
  std::vector<std::string> Warnings;
  /// One per branch S_i that got a skeleton (invalid ones are left out, with a warning).
  std::vector<BranchPolyline> Branches;
  /// The core's curve before joining.
  SkeletonCurve Core;
  /// The core's center of gravity (area-weighted) lies inside the mesh.
  bool CoreCenterInside = false;
  SkeletonTree Tree;
  SkeletonTreeStatistics TreeStatistics;
  /// Ring centers and core points moved inside, and samples of the final tree inside the mesh.
  int NumberOfPointsMovedInside = 0;
  /// Rings left out at branch tips because they encircle a cavity (FindFirstSolidRing).
  int NumberOfCavityRings = 0;
  /// Branches whose rings start at the tip of another part than PF_i's (FindMainTip).
  int NumberOfMovedRingSources = 0;
  double InsideFraction = 0.0;
  double SkeletonSeconds = 0.0;
};

/**
 * The skeleton tree of `mesh` (one connected closed triangle mesh) from its segmentation. Only
 * these fields of `segmentation` are read: SegmentIds (per vertex, 0 core, 1..NumberOfBranches),
 * ConnectingRing (per vertex, the branch whose LOOP_i the vertex is on, else 0), FeaturePointIds
 * (PF_i of branch i at index i - 1; a negative id leaves the branch out with a warning) and
 * NumberOfBranches. `embedding` (optional: S_MDS, one row per vertex of `mesh`) cuts the core's
 * central rings across its intrinsic long axis and decides whether it is round (see
 * CentralRings.h); without it the rings are cut in `mesh`'s own coordinates, as the paper does.
 * The branches are computed concurrently through `parallelFor` (empty: the std::thread default)
 * and gathered in their order, so that the result does not depend on the threads. `progress`
 * receives the fraction done after the branches and at the end, and returns false to abort
 * (Error "aborted").
 */
SkeletonStageResult ComputeSkeletonStage(const TriangleMesh& mesh,
  const ProminentSegmentationResult& segmentation, const SkeletonStageParameters& parameters,
  const ProgressFunction& progress = ProgressFunction(),
  const Eigen::MatrixX3d* embedding = nullptr, const ParallelFor& parallelFor = ParallelFor());

} // namespace meshskeleton

#endif
