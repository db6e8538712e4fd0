// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file ProminentSegmentation.h
 * @brief Segmentation of a mesh S into a core S_0 and prominent branches S_1..S_k, one per
 *        feature point PF_i, with the connecting rings LOOP_i between them (Sun, Pan, Wei,
 *        sections 4 and 5.1; core by spherical mirroring after Katz, Leifman and Tal 2005).
 *
 * Steps (the paper's notation beside each):
 * 1-2. Geodesic sums and feature points PF_i on the hull of S_MDS (FeaturePoints.h).
 * 3.   Core SC_MDS by spherical mirroring. Center c = area-weighted centroid of S_MDS (the
 *      shape's "middle"; for articulated shapes it lies inside the body), radius
 *      R = MirrorRadiusFactor * max_v |v - c|. Every point is inverted in the sphere:
 *          v_mirror = c + (v - c) R^2 / |v - c|^2,
 *      so near points go far and far points (branch tips) come close to c: the branches fold
 *      into the interior of conv(mirror(S_MDS)) and the central, nearly convex part stays on
 *      its hull. Inversion is unbounded near c: when c lies close to the surface (a thin torso)
 *      that patch alone makes the hull and the core keeps a sliver of the mesh, so the default
 *      is spherical flipping (Katz, Tal and Basri 2007),
 *          v_mirror = c + (v - c)(2R - |v - c|) / |v - c|,
 *      which reverses the order of the radii without amplifying small ones (with inversion R is
 *      only a uniform scale; with flipping R = max distance maps the farthest tip onto the
 *      sphere and a larger R flattens the radial differences). The vertices whose mirror is a
 *      hull vertex are the paper's core; sampling leaves cracks of body vertices just below
 *      the hull that cut it into pieces and let branches swallow parts of the body, so the
 *      vertices whose mirror lies within CoreTolerance (relative radial depth,
 *      ComputeHullGauge) of the hull are core candidates too. The core S_0 is the largest
 *      connected piece of the candidates (mesh edges), its holes filled in step 4.
 * 3b.  Separation (SeparateFeaturePoints): the hull often stops short of the junction of two
 *      limbs, which then share one piece of the complement; the core grows into such a piece
 *      up to the gauge level of the saddle where their feature points' regions meet.
 * 4.   Branches. The other vertices fall into connected pieces. A piece holding exactly one
 *      feature point PF_i becomes branch S_i; a piece holding several is split by geodesic
 *      Voronoi cells of its feature points (distances from the GeodesicSolver when given, else
 *      edge-graph Dijkstra inside the piece), each cell keeping the part connected to its
 *      feature point; pieces without a feature point (holes of the core, fragments) are absorbed
 *      by the neighboring segment they share most edges with (the core on ties), repeatedly.
 *      A branch sharing more edges with another branch than with the core (a cell beyond
 *      another cell, e.g. the tip of a limb folded so tightly that its elbow is a feature point
 *      too) joins that branch. Then each branch absorbs the featureless parts of its
 *      complement that do not reach the core, so that on a genus-0 mesh it is a disk whose
 *      boundary is one loop.
 *      LOOP_i = dS_0 n dS_i is stored on the branch side: the vertices of S_i with a neighbor in
 *      S_0 (ConnectingRing = i). Branches are numbered 1..k in the order of decreasing geodesic
 *      sum of their feature points; PF_i is the feature point of largest sum in S_i, the others
 *      (and those lying in the core) are listed as discarded.
 * 5.   The rings follow the mirror hull's boundary, as the paper's ("we ... leave the jaggy
 *      boundaries"). The optional minimum-cut refinement (Katz & Tal 2003) is a separate step,
 *      BoundaryRefinement.h, run by SegmentationStage after this one.
 *
 * Measured figures behind the defaults: DESIGN.md, Segmentation.
 */
#ifndef MeshSkeleton_ProminentSegmentation_h
#define MeshSkeleton_ProminentSegmentation_h

#include "FeaturePoints.h"

#include <Eigen/Core>
#include <string>
#include <vector>

namespace meshskeleton
{

class GeodesicSolver;
class TriangleMesh;

/// How step 3 maps a point p at distance r = |p - c| from the center (same direction).
enum class MirrorMethod
{
  /// r -> 2R - r (spherical flipping, Katz, Tal, Basri 2007): a reflection of the radius.
  Flipping,
  /// r -> R^2 / r (inversion): unbounded near c, so a patch that passes close to c dominates
  /// the hull (a thin torso keeps a sliver of its vertices as the core).
  Inversion,
};

struct ProminentSegmentationParameters
{
  FeaturePointParameters FeaturePoints;
  /// Default Flipping, with CoreTolerance 0.02 and SeparateFeaturePoints: it finds the limbs of
  /// real meshes that the paper's inversion loses (on the Princeton benchmark and CGAL's man
  /// and armadillo), and the synthetic skeleton targets hold with it as with inversion.
  /// Inversion (the paper's and Katz et al. 2005's mirroring) stays available;
  /// MakeProminentSegmentationParameters gives the settings measured for each.
  MirrorMethod Mirror = MirrorMethod::Flipping;
  /// R = MirrorRadiusFactor * (largest distance from the center); see step 3. With inversion a
  /// scale only; with flipping a larger R flattens the radial differences, so that more of the
  /// body reaches the hull.
  double MirrorRadiusFactor = 1.0;
  /// A vertex is a core candidate when its mirror is a hull vertex or lies within this
  /// relative depth below the hull (gauge >= 1 - CoreTolerance, see ComputeHullGauge). 0 =
  /// hull vertices only, as in the paper. 0.05 with inversion; 0.02 with flipping (chosen on
  /// the Princeton benchmark): a larger tolerance lets the core creep up the limbs; the cracks
  /// a small one leaves are closed by step 3b and by the absorption of featureless pieces in
  /// step 4.
  double CoreTolerance = 0.02;
  /// Step 4: a branch joins the neighboring branch it shares most edges with when it shares
  /// fewer than BranchJoinRatio times as many edges with the core (1: fewer than with the
  /// core).
  double BranchJoinRatio = 1.0;
  /// Step 3b: when a piece of the complement of the core holds several feature points, the
  /// core grows into it up to the gauge level of the saddle where the first two meet (sweeping
  /// the piece by increasing gauge), provided the saddle's distance to the core is at most
  /// SeparationDistanceRatio times its distance to the nearer of those two feature points
  /// (edge graph), or SeparationJunctionRatio times when the piece holds three or more. Why:
  /// the mirror hull often stops short of the junction of two limbs (the legs of a standing
  /// human meet at the crotch below the hull, a saddle close to the core), and the Voronoi
  /// split of the joint piece then leaves two branches that share more edges with each other
  /// than with the core, which step 4 joins into one. A saddle far out between two feature
  /// points is one limb with two bumps (ears on a head, the elbow and tip of a folded limb)
  /// and is left to step 4; a piece with three or more is a second junction (a centaur's head
  /// and arms above the horse), hence the larger ratio. Repeated until no piece grows.
  /// On by default (with flipping); off with inversion, for which it was not tuned.
  bool SeparateFeaturePoints = true;
  double SeparationDistanceRatio = 1.0;
  double SeparationJunctionRatio = 1.5;
};

struct ProminentSegmentationResult
{
  bool Success = false;
  std::string Error;
  /// Per vertex: 0 core S_0, i in 1..k branch S_i.
  std::vector<int> SegmentIds;
  /// Per triangle: the label of at least two of its corners, else the smallest of the three.
  /// After BoundaryRefinement, the faces of a refined band take the side of the cut instead.
  std::vector<int> TriangleSegmentIds;
  /// Per vertex: 1 for feature points.
  std::vector<unsigned char> FeaturePointFlags;
  /// Per vertex: i for the vertices of LOOP_i (branch side), else 0.
  std::vector<int> ConnectingRing;
  /// FeaturePointIds[i - 1] is PF_i, the feature point of branch i; sums normalized (0, 1].
  std::vector<int> FeaturePointIds;
  std::vector<double> FeaturePointSums;
  std::vector<double> FeaturePointProminences;
  /// Feature points without a branch of their own: in the core, or in a branch that did not
  /// meet the core and was joined to its neighbor (the joined branch keeps the larger sum).
  std::vector<int> DiscardedFeaturePointIds;
  /// Per branch i (index i - 1): number of connected pieces of LOOP_i (1 when the branch meets
  /// the core along one ring).
  std::vector<int> NumberOfRings;
  /// Per vertex: normalized geodesic sum.
  std::vector<double> GeodesicSums;
  int NumberOfBranches = 0;
  int NumberOfCoreCandidates = 0; ///< vertices whose mirror is on the hull
  int NumberOfSeparations = 0;    ///< growths of the core by step 3b
  Eigen::Vector3d MirrorCenter = Eigen::Vector3d::Zero();
  double MirrorRadius = 0.0;
  double NeighborhoodRadius = 0.0; ///< rho of the feature points
  double FeatureSeconds = 0.0;     ///< steps 1-2
  double CoreSeconds = 0.0;        ///< step 3
  double BranchSeconds = 0.0;      ///< step 4
};

/// The defaults measured for each mirroring: flipping with CoreTolerance 0.02 and
/// SeparateFeaturePoints (the struct's defaults); inversion with CoreTolerance 0.05 and no
/// separation, the settings its synthetic and Princeton figures were measured with.
ProminentSegmentationParameters MakeProminentSegmentationParameters(MirrorMethod mirror);

/**
 * Runs steps 1-4 on `mesh` (original coordinates), its embedding S_MDS (N x 3) and the landmark
 * rows (L x N, LandmarkMDSResult::LandmarkDistances). `solver` (may be null) supplies the
 * distances of the Voronoi split of step 4. The mesh must be connected.
 */
ProminentSegmentationResult ComputeProminentSegmentation(const TriangleMesh& mesh,
  const Eigen::MatrixX3d& embedding, const Eigen::MatrixXf& landmarkDistances,
  const GeodesicSolver* solver = nullptr, const ProminentSegmentationParameters& parameters = {});

/// Per vertex: i for the vertices of branch i with a neighbor in the core (LOOP_i), else 0
/// (ConnectingRing of per-vertex `labels`, 0 core, i branch S_i).
std::vector<int> ComputeConnectingRings(const TriangleMesh& mesh, const std::vector<int>& labels);

/// Per branch i (index i - 1, i in 1..numberOfBranches): connected pieces of LOOP_i
/// (NumberOfRings).
std::vector<int> CountConnectingRings(
  const TriangleMesh& mesh, const std::vector<int>& connectingRing, int numberOfBranches);

/// Per triangle: the label of at least two of its corners, else the smallest of the three
/// (TriangleSegmentIds).
std::vector<int> ComputeTriangleSegmentIds(
  const TriangleMesh& mesh, const std::vector<int>& vertexLabels);

} // namespace meshskeleton

#endif
