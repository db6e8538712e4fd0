// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file CurveSkeleton.h
 * @brief The whole skeleton pipeline on one connected triangle mesh, calling the cores in turn
 *        and sharing their work: one geodesic solver set up once; the landmark rows of the MDS
 *        embedding reused for the geodesic sums of the segmentation.
 *
 * Stages (the paper's sections): geodesic solver (3); landmark MDS embedding S_MDS (4);
 * prominent segmentation into core S_0 and branches S_i with connecting rings LOOP_i (4, 5.1);
 * node rings and branch polylines (5.2); the core's curve (5.3); joining into one tree.
 *
 * The core's curve: the paper fits a KS principal curve to the connecting-ring centres and the
 * core centre, and, when the core's centre of gravity lies outside it, to the centres of central
 * rings cut along its longest PCA axis. Here the second construction is used for every core,
 * because it follows the core's own shape whether or not its centre is inside (the centre is
 * still tested and reported): the principal curve is fitted to the central-ring centres weighted
 * by their vertex counts. A core too small for central rings, or round (its longest principal
 * axis less than 1.15 times the second: a ball has no axis of its own), is represented by its
 * centroid.
 *
 * Staying inside (paper section 7): every ring centre and core-curve point is tested with the
 * generalised winding number of the mesh; one that lies outside, or nearer to the surface than
 * 0.3 of its ring's radius, is moved to the centre of the largest inscribed ball in its ring's
 * plane (MovePointInside), and the moves are counted. An end of the core's curve that lies
 * outside slides back along the curve first (SlidePointInside), so that a straight curve through
 * a bent core is not swung across it.
 */
#ifndef MeshSkeleton_CurveSkeleton_h
#define MeshSkeleton_CurveSkeleton_h

#include "BoundaryRefinement.h"
#include "BranchSkeleton.h"
#include "CentralRings.h"
#include "GeodesicSolver.h"
#include "LandmarkMDS.h"
#include "MultiSourceGeodesics.h"
#include "NodeRings.h"
#include "PrincipalCurve.h"
#include "ProminentSegmentation.h"
#include "SkeletonTree.h"

#include <string>
#include <vector>

namespace meshskeleton
{

class TriangleMesh;

struct CurveSkeletonParameters
{
  GeodesicMethod Geodesic = GeodesicMethod::Heat;
  GeodesicOptions GeodesicParameters;
  /// Heat's accuracy warning (SegmentationStageParameters::HeatAccuracyTolerance).
  double HeatAccuracyTolerance = 0.05;
  LandmarkMDSParameters MDS;
  ProminentSegmentationParameters Segmentation;
  /// Minimum-cut refinement of the connecting rings (BoundaryRefinement.h); off by default.
  bool RefineBoundaries = false;
  BoundaryRefinementParameters Refinement;
  NodeRingOptions NodeRings;
  BranchSkeletonOptions Branches;
  CentralRingsParameters CentralRings;
  /// A core whose longest principal axis is less than this times the second is round and
  /// represented by its centre (see SkeletonStage.h).
  double RoundCoreAxisRatio = 1.15;
  PrincipalCurveParameters CoreCurve;
  SkeletonTreeOptions Tree;
  /// Move ring centres and core-curve points that fall outside the mesh to its inside.
  bool KeepInside = true;
  /// Spacing of the samples along the skeleton for the inside fraction, as a fraction of the
  /// bounding-box diagonal.
  double InsideSampleSpacing = 0.005;
};

struct CurveSkeletonResult
{
  bool Success = false;
  std::string Error;
  /// Non-fatal remarks (a branch without a skeleton, a fallback solver, ...).
  std::vector<std::string> Warnings;
  /// Heat's measured deviation from fast marching (-1: unchecked) and its warning.
  HeatAccuracyCheck HeatCheck;

  /// S_MDS, one row per vertex, and the MDS diagnostics.
  Eigen::MatrixX3d Embedding;
  std::vector<int> LandmarkIds;
  double NormalizedStressBefore = 0.0;
  double NormalizedStressAfter = 0.0;

  ProminentSegmentationResult Segmentation;
  /// The boundary refinement's counts and ring lengths (Success false when it did not run).
  BoundaryRefinementResult Refinement;
  /// One per branch S_i that got a skeleton (invalid ones are left out, with a warning).
  std::vector<BranchPolyline> Branches;
  /// The core's curve before joining.
  SkeletonCurve Core;
  /// The core's centre of gravity (area-weighted) lies inside the mesh.
  bool CoreCenterInside = false;

  SkeletonTree Tree;
  SkeletonTreeStatistics TreeStatistics;
  /// Ring centres and core points moved inside, and samples of the final tree inside the mesh.
  int NumberOfPointsMovedInside = 0;
  /// Rings left out at branch tips because they encircle a cavity (FindFirstSolidRing).
  int NumberOfCavityRings = 0;
  /// Branches whose rings start at the tip of another part than PF_i's (FindMainTip).
  int NumberOfMovedRingSources = 0;
  double InsideFraction = 0.0;

  double GeodesicSeconds = 0.0; ///< solver set-up
  double MDSSeconds = 0.0;
  double SegmentationSeconds = 0.0; ///< including the boundary refinement
  double RefinementSeconds = 0.0;
  double SkeletonSeconds = 0.0;
};

/**
 * Runs every stage on `mesh`, which must be one connected closed triangle mesh (see
 * MeshComponents.h to split a mesh first). `parallelFor` runs the geodesic rows (empty: the
 * std::thread default); `progress` receives the fraction done and returns false to abort (the
 * result then fails with Error "aborted").
 */
CurveSkeletonResult ComputeCurveSkeleton(const TriangleMesh& mesh,
  const CurveSkeletonParameters& parameters = {}, const ParallelFor& parallelFor = ParallelFor(),
  const ProgressFunction& progress = ProgressFunction());

} // namespace meshskeleton

#endif
