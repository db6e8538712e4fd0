// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file SkeletonGraph.h
 * @brief The skeleton as a plain graph (nodes with their arrays, edges with their branch) and the
 *        same graph rooted as a forest, which the tree formats (SWC, TGF) are written from.
 */
#ifndef MeshSkeleton_SkeletonGraph_h
#define MeshSkeleton_SkeletonGraph_h

#include <array>
#include <vector>

namespace meshskeleton
{

/// Nodes and edges of a skeleton, with the arrays the skeleton filters write (one value each).
struct SkeletonGraph
{
  std::vector<std::array<double, 3>> Points;
  std::vector<double> Radii;     ///< point array Radius
  std::vector<int> NodeTypes;    ///< point array NodeType (0 interior, 1 end, 2 junction)
  std::vector<int> SegmentIds;   ///< point array SegmentId (0 core, i branch S_i)
  std::vector<int> ComponentIds; ///< point array ComponentId (the mesh's connected component)
  std::vector<std::array<int, 2>> Edges;
  std::vector<int> EdgeBranchIds; ///< cell array BranchId of the polyline holding the edge

  int GetNumberOfNodes() const { return static_cast<int>(this->Points.size()); }
  int GetNumberOfEdges() const { return static_cast<int>(this->Edges.size()); }
  double GetEdgeLength(int edge) const;
};

/// The graph as a forest: one tree per connected piece, rooted at the center of its core.
struct RootedSkeletonGraph
{
  /// Every node once, each after its parent; a tree's nodes follow its root in depth-first order,
  /// so that a branch's nodes are consecutive.
  std::vector<int> Order;
  std::vector<int> Parents; ///< per node: its parent, or -1 for a root
  std::vector<int> Roots;   ///< in the order of their trees in Order
  /// Edges left out because they close a cycle (0 for the skeletons of the filters, which are
  /// trees); a tree format cannot hold them.
  int NumberOfDroppedEdges = 0;
};

/**
 * Roots each connected piece of `graph` at the node of its core (SegmentId 0) nearest the mean of
 * its core nodes, the center of the core's curve, or, when the piece has no core node, at its node
 * nearest the mean of all of its nodes. The trees are then grown breadth-first from the roots,
 * which keeps every node at its fewest edges from the root when cycles have to be broken.
 */
RootedSkeletonGraph RootSkeletonGraph(const SkeletonGraph& graph);

} // namespace meshskeleton

#endif
