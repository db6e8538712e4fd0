// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file NodeRings.h
 * @brief Node rings of one prominent branch S_i (paper section 5.2): level sets of the geodesic
 * distance sp(v) from the feature point PF_i, restricted to the branch, and the center and radius
 * of the connecting ring LOOP_i.
 *
 * With RingsFromMainTip (default), sp is measured from PF_i unless PF_i lies on a small
 * appendage of the branch; then from the top of the branch's largest part (FindMainTip).
 *
 * The geodesic distance is computed on a sub-mesh made of the triangles whose three corners all
 * belong to S_i (so paths cannot leave the branch through the core, as the paper requires: "the
 * shortest path's search is carried on the sub-mesh"). Any GeodesicMethod can be used; the solver
 * is built on the sub-mesh only, so its set-up costs O(|S_i|), not O(|S|).
 *
 * Two definitions of the rings:
 * - VertexBands, the paper's: H_t = { v in S_i : dsp * t <= sp(v) <= asp * t }, t = 1..m, with
 *   asp = sp_max / m, dsp = sp_min / m (paper symbols "angle sp" and "delta sp"), center = mean of
 *   the vertices (the paper's Center(H_t)). The bands have width t (sp_max - sp_min) / m: they
 *   overlap when the loop is tilted and are empty when the loop is a level set (sp_max = sp_min),
 *   and the vertex mean is biased by the mesh density. Implemented exactly, for fidelity.
 * - IsoContours (better conditioned): the iso-line sp = level_t cut across the triangles
 *   (sp linear per triangle), chained into polylines; one piece gives a length-weighted
 *   centroid and a mean radius, independent of the vertex density. When a level splits into
 *   several pieces, the ring is the longest piece that bounds the part of the branch still
 *   leading to LOOP_i (the component of { sp >= level } holding loop vertices); pieces around a
 *   dead end (the cap of a folded elbow, a bump) are skipped. Choosing the longest piece alone
 *   followed the elbow cap of a limb folded by 150 degrees instead of the arm going on to the
 *   core.
 * - LoopBlendedContours (default): the same iso-lines, of the field
 *   b(v) = L sp(v) / (sp(v) + sp_loop(v)), where sp_loop is the geodesic distance to LOOP_i inside
 *   the branch and L = (sp_min + sp_max) / 2; levels L t / (m + 1). b is 0 at PF_i, L on the whole
 *   loop and close to sp near the tip, so its level sets turn from circles round the tip into the
 *   loop's own shape. Why: the levels of sp stop short of sp_min, and a loop tilted across its
 *   limb left the last stretch of the branch without rings: the polyline jumped from the last
 *   ring to the loop center, straight in one pose and across an elbow in another, so that a pose
 *   pair's branch lengths differed. Costs one more geodesic solve per branch, from the loop.
 */
#ifndef MeshSkeleton_NodeRings_h
#define MeshSkeleton_NodeRings_h

#include "GeodesicSolver.h"

#include <Eigen/Core>
#include <string>
#include <vector>

namespace meshskeleton
{

class TriangleMesh;

/// How the node rings H_t are defined.
enum class NodeRingMethod
{
  VertexBands, ///< paper section 5.2: vertex sets dsp*t <= sp(v) <= asp*t, vertex-mean center
  IsoContours, ///< iso-lines of sp across the triangles, length-weighted centroid
  /// iso-lines of the tip-to-loop blend L sp / (sp + sp_loop), which reach the loop (default)
  LoopBlendedContours
};

struct NodeRingParameters
{
  /// Number m of node rings (paper: 20-30).
  int NumberOfNodeRings = 25;
  NodeRingMethod Method = NodeRingMethod::LoopBlendedContours;
  /// Geodesic method on the branch sub-mesh. Heat gives smooth level sets; when its set-up fails
  /// (IsValid() false) the computation falls back to Dijkstra and says so in Warning.
  GeodesicMethod Geodesic = GeodesicMethod::Heat;
  GeodesicSolverParameters GeodesicParameters;
  /// IsoContours only: highest level U = sp_min + ContourLevelBlend * (sp_max - sp_min), levels
  /// U * t / (m + 1), t = 1..m, so the last ring stays one spacing short of the loop (which is
  /// the (m+1)-th point). 0 (default): contours stay below sp_min and are all closed; towards 1
  /// they reach the far side of a tilted loop but are cut open by the branch boundary.
  double ContourLevelBlend = 0.0;
  /// Where the rings start: at PF_i, or (RingsFromMainTip) at the tip of the branch's main
  /// sub-branch (FindMainTip), which does not depend on which of several near-equal tips the
  /// segmentation chose as PF_i.
  bool RingsFromMainTip = true;
  /// FindMainTip: number of levels of the distance from LOOP_i at which the branch is probed,
  /// and how small PF_i's part may be, against the largest part at a fork, to be kept.
  int NumberOfMainTipLevels = 100;
  double MainTipAreaFraction = 0.25;
};

/// One node ring H_t.
struct NodeRing
{
  /// Center: vertex mean (VertexBands) or length-weighted centroid of the largest contour piece.
  Eigen::Vector3d Center = Eigen::Vector3d::Zero();
  /// Mean distance from the center to the ring (vertices, or contour length-weighted).
  double Radius = 0.0;
  /// Level of sp: contour level, or middle of the band [LowerLevel, UpperLevel].
  double Level = 0.0;
  double LowerLevel = 0.0; ///< dsp * t (VertexBands), = Level for contours
  double UpperLevel = 0.0; ///< asp * t (VertexBands), = Level for contours
  /// Connected pieces: contour polylines, or connected components of H_t in the edge graph.
  int NumberOfPieces = 0;
  /// VertexBands: |H_t| (the paper's C). IsoContours: points of the largest piece.
  int NumberOfPoints = 0;
  /// IsoContours: length of the largest piece, and of all pieces together. 0 for VertexBands.
  double Length = 0.0;
  double TotalLength = 0.0;
  /// IsoContours: the largest piece is a closed loop.
  bool Closed = false;
  /// False for an empty ring (no vertex in the band / no contour): Center is meaningless.
  bool Valid = false;
};

/// Node rings and connecting ring of one branch S_i.
struct BranchRings
{
  int SegmentId = -1;
  int FeaturePoint = -1; ///< PF_i (vertex of the full mesh)
  /// The vertex sp(v) is measured from: PF_i, or the main tip (full-mesh index).
  int RingSource = -1;
  /// Vertices of S_i reached from the ring source (full-mesh indices) and their sp(v), parallel
  /// arrays.
  std::vector<int> BranchVertices;
  std::vector<double> BranchDistances;
  /// sp_min, sp_max: extreme sp over LOOP_i (loop vertices unreachable in S_i are ignored).
  double MinimumLoopDistance = 0.0;
  double MaximumLoopDistance = 0.0;
  /// The field whose levels are the rings (sp, or b for LoopBlendedContours), parallel to
  /// BranchVertices; the spacing of the ring levels; the level that stands for LOOP_i.
  std::vector<double> RingField;
  double RingSpacing = 0.0;
  double LoopLevel = 0.0;
  /// m rings ordered by increasing level, i.e. from the tip towards LOOP_i (invalid ones kept).
  std::vector<NodeRing> Rings;
  /// Length-weighted centroid of the S_i / S_0 boundary curve (the polyline through the
  /// midpoints of the S_i-S_0 edges, one segment per mixed triangle) and its mean radius.
  Eigen::Vector3d LoopCenter = Eigen::Vector3d::Zero();
  double LoopRadius = 0.0;
  double LoopLength = 0.0;
  /// The paper's center of LOOP_i: mean of its vertices.
  Eigen::Vector3d LoopVertexCenter = Eigen::Vector3d::Zero();
  int NumberOfLoopVertices = 0;
  GeodesicMethod UsedGeodesic = GeodesicMethod::Dijkstra;
  bool Success = false;
  std::string Error;   ///< why Success is false
  std::string Warning; ///< non-fatal remarks (fallback solver, unreachable loop), "; " between
};

/**
 * LOOP_i as the brief of the segmentation defines it: vertices with SegmentId == segmentId that
 * share an edge with a vertex of SegmentId == 0 (the core S_0). Sorted vertex indices.
 */
std::vector<int> ComputeBranchLoopVertices(
  const TriangleMesh& mesh, const std::vector<int>& segmentIds, int segmentId);

/**
 * Node rings of branch `segmentId` (>= 1) of `mesh`, per-vertex `segmentIds` (0 = core).
 * `featurePoint` is PF_i and must lie in the branch. `loopVertices` is LOOP_i; when empty it is
 * recomputed with ComputeBranchLoopVertices. Result.Success is false (with Error) when PF_i is not
 * in the branch, the solver is unavailable or no loop vertex is reachable from the ring source.
 */
BranchRings ComputeNodeRings(const TriangleMesh& mesh, const std::vector<int>& segmentIds,
  int segmentId, int featurePoint, const std::vector<int>& loopVertices,
  const NodeRingParameters& parameters = {});

/**
 * The tip of the main sub-branch of a branch: the vertex where the distance from the loop
 * `fromLoop` (per vertex of `mesh`, non-finite = unreachable) peaks, choosing a part at every
 * fork. The superlevel sets { fromLoop >= level } are probed at `numberOfLevels` levels up to the
 * maximum; at each level one component inside the previous one is kept, until none is left:
 * the one holding `preferredVertex` (PF_i) while its area (`vertexAreas`) is at least
 * `preferredAreaFraction` times the largest's, else the largest, and from then on the largest.
 * Returns `preferredVertex` when its part was kept to the end, else the vertex of largest
 * fromLoop in the last component; -1 when no vertex is reachable.
 *
 * Why: a branch can end in several tips of near-equal prominence, such as an animal's head with
 * its snout and two ears. The segmentation's PF_i is the one of largest geodesic sum, and a small
 * change of the metric between two poses moves it to another tip, and the branch's skeleton with
 * it. Areas of the parts differ by far more than the sums: past the fork a snout is a small
 * fraction of the skull. PF_i's part is kept when the two are of a size, because the distance
 * from the loop alone can mislead: on a sharply folded limb, the web between the arm and the
 * forearm shortens the way to the tip, and the elbow's part past the fork is slightly larger
 * than the tip's.
 */
int FindMainTip(const TriangleMesh& mesh, const std::vector<double>& fromLoop,
  const std::vector<double>& vertexAreas, int numberOfLevels, int preferredVertex = -1,
  double preferredAreaFraction = 0.25);

/// A piece of an iso-contour: points in order; Closed when the last point joins the first.
struct ContourPolyline
{
  std::vector<Eigen::Vector3d> Points;
  /// Per point, the end of its crossed edge that lies above the level (field >= level).
  std::vector<int> AboveVertices;
  bool Closed = false;
};

/**
 * Iso-line field == level of a piecewise-linear per-vertex field on `mesh`, chained into
 * polylines. A vertex with field >= level counts as above, so every triangle is cut zero or two
 * times and the pieces never branch. Triangles with a non-finite corner value are skipped.
 * `triangles` (optional, increasing indices) holds the only triangles that can cross the level:
 * the same pieces as from all of them, without scanning the rest.
 */
std::vector<ContourPolyline> ExtractIsoContours(const TriangleMesh& mesh,
  const std::vector<double>& field, double level, const std::vector<int>* triangles = nullptr);

/// Length-weighted centroid of a polyline (closing segment included when Closed), its mean
/// distance to the centroid (Simpson rule per segment) and length. Returns false for length 0.
bool ComputePolylineCentroid(
  const ContourPolyline& polyline, Eigen::Vector3d& center, double& radius, double& length);

} // namespace meshskeleton

#endif
