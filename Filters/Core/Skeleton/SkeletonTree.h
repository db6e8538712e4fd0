// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file SkeletonTree.h
 * @brief Joins the branch polylines and the core curve into one skeleton tree, with trimmed and
 * smoothed junctions (the paper joins them "without trimming strategy", section 7).
 *
 * Joining, in order:
 * 1. The core curve (or a single core center) is the trunk. Without any core point, the mean of
 *    the branch loop centers is used.
 * 2. Each branch (tip first, loop center last) is attached at the point of the core curve
 *    nearest to its loop center; the core edge is split there unless a core node is within the
 *    merge distance. Branch points inside the junction ball (TrimRadiusFraction times the
 *    junction radius around the attachment point) are trimmed (at least the first point stays),
 *    and the last remaining one is joined to the attachment point: no gap, no kink inside the
 *    core.
 *    A loop center beyond an end of the core's curve (its nearest point is that end) gets the
 *    curve carried on along its end edge to the loop center's projection (at most
 *    MaximumCoreExtensionRadiusFraction end radii): the branch then meets the core where its
 *    loop lies along the core's axis, not where the principal curve happened to stop.
 * 3. Core spurs (core ends whose path to the nearest junction is shorter than
 *    SpurRadiusFraction times the junction radius) are pruned; after step 4 every other end that
 *    is not a branch tip is pruned by the same rule (with the largest radius along its path),
 *    since merging and the spanning tree can leave short pieces of branches hanging.
 * 4. Attachment points closer than JunctionMergeRadiusFraction times the larger radius become
 *    one junction at their mean. Nodes closer than MergeRadiusFraction times the smaller of
 *    their radii (or MinimumMergeDistance) are merged, greedily around the earliest node (core
 * first, then the branches in order; no transitive chaining, so a densely sampled polyline does not
 * collapse). Cycles this could create are broken by keeping the minimum spanning forest of the
 * edges, so the result is a tree.
 * 5. Around every attachment point, the corner where each branch arm meets its link is rounded:
 *    a link longer than 1.5 times the arm's next edge is cut into pieces of that edge's length,
 *    and the link and the arm's first JunctionSmoothingNeighborhood + 1 nodes are
 *    Laplacian-smoothed with the junction and the far end fixed. Of the link's pieces, the
 *    JunctionSmoothingNeighborhood next to the corner stay as nodes (SegmentId of the branch);
 *    the rest of the link is one straight edge. Core arms are smoothed without cutting.
 *
 * Merging compares all node pairs: O(n^2) in the number of skeleton nodes (a few hundred).
 */
#ifndef MeshSkeleton_SkeletonTree_h
#define MeshSkeleton_SkeletonTree_h

#include <Eigen/Core>
#include <array>
#include <vector>

namespace meshskeleton
{

/// An ordered polyline with optional per-point radius (empty or one per point).
struct SkeletonCurve
{
  std::vector<Eigen::Vector3d> Points;
  std::vector<double> Radii;
  int SegmentId = 0;
};

/// Node types of the skeleton (point array NodeType).
enum SkeletonNodeType
{
  SkeletonNodeInterior = 0,
  SkeletonNodeEnd = 1,
  SkeletonNodeJunction = 2
};

struct SkeletonTree
{
  std::vector<Eigen::Vector3d> Points;
  std::vector<double> Radii;
  std::vector<int> SegmentIds; ///< 0 core, i for branch S_i
  std::vector<int> NodeTypes;  ///< SkeletonNodeType from the degree: <= 1 end, >= 3 junction
  std::vector<std::array<int, 2>> Edges;
  std::vector<int> EdgeSegmentIds; ///< cell BranchId: segment of the curve the edge comes from
  /// Nodes where a branch was attached to the core.
  std::vector<int> AttachmentNodes;

  int GetNumberOfNodes() const { return static_cast<int>(this->Points.size()); }
  /// Recomputes NodeTypes from the edges.
  void UpdateNodeTypes();
};

struct SkeletonTreeParameters
{
  /// Merge nodes closer than this fraction of the smaller radius of the two. Small, because ring
  /// centers are legitimately ~0.1-0.2 radius apart (sp_min / (m + 1) along a thick branch).
  double MergeRadiusFraction = 0.05;
  /// Absolute merge distance, used as well (nodes without radius only merge by this).
  double MinimumMergeDistance = 0.0;
  /// A branch whose loop center lies beyond an end of the core's curve attaches to the curve
  /// carried on along its end edge to the loop center's projection, by at most this fraction of
  /// the end's radius (0: attach at the end).
  double MaximumCoreExtensionRadiusFraction = 2.0;
  /// Trim branch points closer to the attachment point than this fraction of the junction
  /// radius (max of the core radius there and the branch's loop radius).
  double TrimRadiusFraction = 0.5;
  /// Prune ends that are not branch tips (core ends, pieces the merging leaves) whose path to a
  /// junction is shorter than this fraction of the largest radius along it. 3: such an end lies
  /// in the blob around the junction, not along a part of the shape (smaller values leave spurs
  /// as extra ends, and the core running on past the head's attachment).
  double SpurRadiusFraction = 3.0;
  /// Attachment points closer than this fraction of the larger of their radii become one
  /// junction at their mean (limbs leaving the body side by side, whose attachment points
  /// otherwise differ in number from pose to pose).
  double JunctionMergeRadiusFraction = 1.5;
  /// Nodes smoothed on each arm of an attachment point beyond its first (also the link pieces
  /// kept by the corner), iterations and factor.
  int JunctionSmoothingNeighborhood = 3;
  int JunctionSmoothingIterations = 5;
  double JunctionSmoothingFactor = 0.5;
};

/// Joins `branches` (each ordered tip -> loop center) and `core` into one tree (see file doc).
SkeletonTree JoinSkeleton(const std::vector<SkeletonCurve>& branches, const SkeletonCurve& core,
  const SkeletonTreeParameters& parameters = {});

struct SkeletonTreeStatistics
{
  int NumberOfNodes = 0;
  int NumberOfEdges = 0;
  int NumberOfEnds = 0;      ///< degree 1 (isolated nodes are counted apart)
  int NumberOfJunctions = 0; ///< degree >= 3
  int NumberOfIsolatedNodes = 0;
  int NumberOfComponents = 0;
  /// Independent cycles: edges - nodes + components (0 for a forest).
  int NumberOfCycles = 0;
  /// Edges joining nodes closer than the merge rule of the parameters (should be 0).
  int NumberOfNearCoincidentPairs = 0;
  double TotalLength = 0.0;
  bool IsTree() const { return this->NumberOfComponents == 1 && this->NumberOfCycles == 0; }
};

/// Degrees, components and cycles of `tree`; near-coincident pairs with `parameters`' merge rule.
SkeletonTreeStatistics ComputeSkeletonTreeStatistics(
  const SkeletonTree& tree, const SkeletonTreeParameters& parameters = {});

/// Points along the edges of a tree, at most `spacing` apart (nodes included once).
struct SkeletonSamples
{
  std::vector<Eigen::Vector3d> Points;
  std::vector<double> Radii;    ///< interpolated along the edges
  std::vector<int> SegmentIds;  ///< node segment at nodes, edge segment in between
  std::vector<int> EdgeIndices; ///< -1 at nodes
};

SkeletonSamples ResampleSkeletonTree(const SkeletonTree& tree, double spacing);

} // namespace meshskeleton

#endif
