// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file BoundaryRefinement.h
 * @brief Optional refinement of the connecting rings LOOP_i: each ring between a branch S_i and
 *        the core S_0 is moved to a short, concave cut found by a two-terminal minimum cut on the
 *        dual graph of a band of faces around it (after Katz and Tal 2003, "Hierarchical mesh
 *        decomposition using fuzzy clustering and cuts"). The paper leaves the rings where the
 *        mirrored hull puts them ("we ... leave the jaggy boundaries", sections 6-7).
 *
 * For each branch i in turn (1..k, on the labels left by the previous ones):
 * 1. Ring and scale. r_i = the mean distance of the vertices of LOOP_i from their centroid, the
 *    scale of the junction, so the band depends neither on units nor on the mesh resolution
 *    (L_i / (2 pi), L_i the ring's length, would grow with the jaggedness to be removed).
 * 2. Band. Edge-graph distances d from LOOP_i (multi-source Dijkstra over the vertices of S_i
 *    and S_0 only, stopped at the band's edge, so the cost is proportional to the band, not to
 *    the mesh). The band holds the faces of S_i and S_0 whose three corners lie within
 *    w = max(BandWidth * r_i, MinimumBandEdges * mean edge length) of the ring; on the branch
 *    side at most BranchFraction times the distance from the ring to the feature point PF_i (the
 *    cut stays between the junction and the tip), on the core side at most half the core's
 *    extent from the ring (the sink keeps faces).
 * 3. Cut. Nodes are the band's faces; the faces of S_i outside the band are contracted into the
 *    source, those of S_0 into the sink (faces of other branches are left out, so a cut along a
 *    shared branch-branch edge costs nothing). The dual edge across mesh edge e between faces f
 *    and g has the capacity
 *        c(e) = |e| / (1 + AngDist(e) / mean AngDist),   AngDist(e) = eta (1 - cos alpha_e),
 *    alpha_e the angle between the normals, eta = 1 for a concave edge (the opposite corner of
 *    g lies above f's plane) and ConvexWeight for a convex one (Katz and Tal: concave creases
 *    are where parts meet); the mean is over the band's edges. The minimum cut therefore
 *    prefers short loops along creases. A data term (beyond Katz and Tal) ties each band face
 *    to its initial side with capacity DisplacementCost / r_i times its area: without it the
 *    cut on a smooth, tapering limb (or a sphere's cap) slides to the band's end, the shortest
 *    loop there. Solved with Boost.Graph's boykov_kolmogorov_max_flow; the faces of the source
 *    tree form the refined branch.
 * 4. Labels. Faces take the side of the cut. A vertex none of whose faces changed side keeps
 *    its label; any other vertex of the band is branch i when one of its faces is (the vertices
 *    on the cut belong to the branch, so LOOP_i, the branch vertices with a core neighbor, is
 *    the cut itself).
 * 5. Invariants. The refinement of branch i is kept only when afterwards S_i is connected and
 *    holds PF_i and no other branch's feature point, S_0 is one connected piece, LOOP_i is one
 *    ring (or no more pieces than before) and no other branch's ring count changed; otherwise
 *    the branch keeps its unrefined labels and is counted in NumberOfRejectedBranches.
 *
 * Measured effect, on the synthetic tests, the Princeton benchmark and in time: DESIGN.md,
 * Segmentation.
 */
#ifndef MeshSkeleton_BoundaryRefinement_h
#define MeshSkeleton_BoundaryRefinement_h

#include <string>
#include <vector>

namespace meshskeleton
{

class TriangleMesh;
struct ProminentSegmentationResult;

struct BoundaryRefinementParameters
{
  /// Half-width of the band on each side of the ring, as a fraction of the ring's radius r_i.
  /// 2 (chosen on the Princeton benchmark with the flipping core): wider bands change nothing
  /// more, as the data term and BranchFraction hold the cut; the band must still reach from a
  /// jagged ring down to the crease it should move to.
  double BandWidth = 2.0;
  /// Least half-width in mean edge lengths, so that a tiny ring still gets a band of a few
  /// face rings to move in.
  double MinimumBandEdges = 3.0;
  /// On the branch side the band stops at this fraction of the distance from the ring to the
  /// branch's feature point.
  double BranchFraction = 0.5;
  /// eta of convex edges in AngDist (Katz and Tal use 0.1-0.2; concave edges have eta = 1).
  double ConvexWeight = 0.1;
  /// kappa of the data term (step 3): a face that changes side costs kappa / r_i times its
  /// area. Moving a ring of radius r by delta costs about 2 pi kappa delta, and shortens it by
  /// at most 2 pi delta on a smooth surface (a sphere's parallels), so with kappa = 0.5 only a
  /// cap of polar angle below 60 degrees (a steep taper) shrinks, while a crease, where the cut
  /// costs a few percent of its length, is reached from up to r / kappa away. 0 = the plain
  /// minimum cut of Katz and Tal, which on a smooth tapering limb slides to the band's end.
  double DisplacementCost = 0.5;
};

struct BoundaryRefinementResult
{
  bool Success = false;
  std::string Error;
  /// Branches whose ring was moved (the cut differs from the initial boundary).
  int NumberOfRefinedBranches = 0;
  /// Branches whose cut broke an invariant and that kept their unrefined labels.
  int NumberOfRejectedBranches = 0;
  /// Per branch i (index i - 1): length of the face boundary between S_i and S_0, before and
  /// after (equal for a rejected or unchanged branch).
  std::vector<double> RingLengthsBefore;
  std::vector<double> RingLengthsAfter;
  double Seconds = 0.0;
};

/**
 * Refines the boundaries of `vertexLabels` (per vertex: 0 core, 1..k branch) and
 * `triangleLabels` (per triangle, the same labels; ComputeTriangleSegmentIds of the vertex labels
 * when empty) in place. `featurePointIds[i - 1]`
 * is PF_i, the vertex of branch i. The mesh must be a triangle mesh with the labels' sizes.
 */
BoundaryRefinementResult RefineBoundaries(const TriangleMesh& mesh,
  const std::vector<int>& featurePointIds, std::vector<int>& vertexLabels,
  std::vector<int>& triangleLabels, const BoundaryRefinementParameters& parameters = {});

/**
 * RefineBoundaries on a segmentation's SegmentIds and TriangleSegmentIds, then recomputes its
 * ConnectingRing and NumberOfRings (FeaturePointIds and the rest are unchanged).
 */
BoundaryRefinementResult RefineSegmentationBoundaries(const TriangleMesh& mesh,
  ProminentSegmentationResult& segmentation, const BoundaryRefinementParameters& parameters = {});

} // namespace meshskeleton

#endif
