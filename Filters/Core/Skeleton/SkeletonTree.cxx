// SPDX-License-Identifier: BSD-3-Clause
#include "SkeletonTree.h"

#include "BranchSkeleton.h"
#include "DisjointSets.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <numeric>
#include <set>
#include <utility>

namespace meshskeleton
{

namespace
{

/// At most this many pieces per link (a link is rarely over ten ring spacings long).
constexpr int MaximumLinkPieces = 32;

struct WorkNode
{
  Eigen::Vector3d Position;
  double Radius = 0.0;
  int SegmentId = 0;
  bool IsCore = false;
  /// First point of a branch: the end at its feature point, never pruned.
  bool IsTip = false;
  bool Removed = false;
};

struct WorkEdge
{
  int A = -1;
  int B = -1;
  int SegmentId = 0;
  bool IsCore = false;
  bool Removed = false;
};

/// The graph being joined: the trunk's and the branches' nodes and edges, before merging.
struct WorkGraph
{
  std::vector<WorkNode> Nodes;
  std::vector<WorkEdge> Edges;

  int AddNode(const Eigen::Vector3d& position, double radius, int segmentId, bool isCore)
  {
    WorkNode node;
    node.Position = position;
    node.Radius = radius;
    node.SegmentId = segmentId;
    node.IsCore = isCore;
    this->Nodes.push_back(node);
    return static_cast<int>(this->Nodes.size()) - 1;
  }
  void AddEdge(int a, int b, int segmentId, bool isCore)
  {
    WorkEdge edge;
    edge.A = a;
    edge.B = b;
    edge.SegmentId = segmentId;
    edge.IsCore = isCore;
    this->Edges.push_back(edge);
  }
};

/// The radius of point i of `curve` (0 when the curve has no radii).
double RadiusOf(const SkeletonCurve& curve, std::size_t i)
{
  return curve.Radii.size() == curve.Points.size() ? curve.Radii[i] : 0.0;
}

double MergeDistance(double radiusA, double radiusB, const SkeletonTreeParameters& parameters)
{
  const double radius = std::min(radiusA, radiusB);
  return std::max(
    parameters.MinimumMergeDistance, parameters.MergeRadiusFraction * std::max(0.0, radius));
}

std::vector<std::vector<int>> BuildIncidence(int numberOfNodes, const std::vector<WorkEdge>& edges)
{
  std::vector<std::vector<int>> incidence(numberOfNodes);
  for (int e = 0; e < static_cast<int>(edges.size()); ++e)
  {
    if (!edges[e].Removed)
    {
      incidence[edges[e].A].push_back(e);
      incidence[edges[e].B].push_back(e);
    }
  }
  return incidence;
}

int OtherEnd(const WorkEdge& edge, int node)
{
  return edge.A == node ? edge.B : edge.A;
}

/// Step 3: removes short core ends hanging past a junction.
void PruneCoreSpurs(std::vector<WorkNode>& nodes, std::vector<WorkEdge>& edges,
  const std::vector<char>& isAttachment, double spurFraction)
{
  const auto incidence = BuildIncidence(static_cast<int>(nodes.size()), edges);
  for (int start = 0; start < static_cast<int>(nodes.size()); ++start)
  {
    if (nodes[start].Removed || !nodes[start].IsCore || isAttachment[start] ||
      incidence[start].size() != 1)
    {
      continue;
    }
    std::vector<int> path{ start };
    std::vector<int> pathEdges;
    double length = 0.0;
    int previous = start;
    int edge = incidence[start][0];
    int current = OtherEnd(edges[edge], start);
    bool onlyCore = edges[edge].IsCore;
    pathEdges.push_back(edge);
    length += (nodes[current].Position - nodes[previous].Position).norm();
    while (incidence[current].size() == 2 && nodes[current].IsCore && !isAttachment[current])
    {
      path.push_back(current);
      edge =
        incidence[current][0] != pathEdges.back() ? incidence[current][0] : incidence[current][1];
      onlyCore = onlyCore && edges[edge].IsCore;
      pathEdges.push_back(edge);
      previous = current;
      current = OtherEnd(edges[edge], current);
      length += (nodes[current].Position - nodes[previous].Position).norm();
    }
    if (onlyCore && incidence[current].size() >= 3 && length < spurFraction * nodes[current].Radius)
    {
      for (int node : path)
      {
        nodes[node].Removed = true;
      }
      for (int e : pathEdges)
      {
        edges[e].Removed = true;
      }
    }
  }
}

/// After merging: removes the short ends that the merge and the spanning tree leave (a branch
/// polyline passing a core node, the core running on past the last attachment) wherever they
/// are, not only on the core. An end that is not a branch tip is pruned with its path up to the
/// nearest junction when that path, or the end's straight distance to the junction, is shorter
/// than `spurFraction` times the largest radius on it (the junction's included). Repeats until
/// stable, then compacts the tree; `isTip` and `isAttachment` are compacted with it.
void PruneTreeSpurs(SkeletonTree& tree, std::vector<char>& isTip, std::vector<char>& isAttachment,
  double spurFraction)
{
  const int numberOfNodes = tree.GetNumberOfNodes();
  std::vector<char> removedNode(numberOfNodes, 0);
  std::vector<char> removedEdge(tree.Edges.size(), 0);
  bool changed = true;
  while (changed)
  {
    changed = false;
    std::vector<std::vector<int>> incidence(numberOfNodes);
    for (std::size_t e = 0; e < tree.Edges.size(); ++e)
    {
      if (!removedEdge[e])
      {
        incidence[tree.Edges[e][0]].push_back(static_cast<int>(e));
        incidence[tree.Edges[e][1]].push_back(static_cast<int>(e));
      }
    }
    for (int start = 0; start < numberOfNodes; ++start)
    {
      if (removedNode[start] || isTip[start] || incidence[start].size() != 1)
      {
        continue;
      }
      std::vector<int> path{ start };
      std::vector<int> pathEdges{ incidence[start][0] };
      double length = 0.0;
      double largestRadius = tree.Radii[start];
      int previous = start;
      int current = tree.Edges[pathEdges.back()][0] == start ? tree.Edges[pathEdges.back()][1]
                                                             : tree.Edges[pathEdges.back()][0];
      length += (tree.Points[current] - tree.Points[previous]).norm();
      while (incidence[current].size() == 2 && !isTip[current])
      {
        largestRadius = std::max(largestRadius, tree.Radii[current]);
        path.push_back(current);
        const int edge =
          incidence[current][0] != pathEdges.back() ? incidence[current][0] : incidence[current][1];
        pathEdges.push_back(edge);
        previous = current;
        current = tree.Edges[edge][0] == current ? tree.Edges[edge][1] : tree.Edges[edge][0];
        length += (tree.Points[current] - tree.Points[previous]).norm();
      }
      largestRadius = std::max(largestRadius, tree.Radii[current]);
      // The straight distance as well as the path: ring centers that crowd where a branch
      // widens into the body (a cat's tail root) zigzag, and their path overstates the spur.
      const double reach = std::min(length, (tree.Points[current] - tree.Points[start]).norm());
      if (incidence[current].size() >= 3 && reach < spurFraction * largestRadius)
      {
        for (int node : path)
        {
          removedNode[node] = 1;
        }
        for (int e : pathEdges)
        {
          removedEdge[e] = 1;
        }
        changed = true;
        break; // degrees changed: rebuild the incidence
      }
    }
  }
  std::vector<int> newIndex(numberOfNodes, -1);
  SkeletonTree pruned;
  std::vector<char> prunedTip, prunedAttachment;
  for (int v = 0; v < numberOfNodes; ++v)
  {
    if (!removedNode[v])
    {
      newIndex[v] = pruned.GetNumberOfNodes();
      pruned.Points.push_back(tree.Points[v]);
      pruned.Radii.push_back(tree.Radii[v]);
      pruned.SegmentIds.push_back(tree.SegmentIds[v]);
      prunedTip.push_back(isTip[v]);
      prunedAttachment.push_back(isAttachment[v]);
    }
  }
  for (std::size_t e = 0; e < tree.Edges.size(); ++e)
  {
    if (!removedEdge[e])
    {
      pruned.Edges.push_back({ newIndex[tree.Edges[e][0]], newIndex[tree.Edges[e][1]] });
      pruned.EdgeSegmentIds.push_back(tree.EdgeSegmentIds[e]);
    }
  }
  tree = std::move(pruned);
  isTip = std::move(prunedTip);
  isAttachment = std::move(prunedAttachment);
}

/// Step 1: the trunk, the core curve or, without one, a single core node at the mean of the
/// branches' loop centers. False when there is no point at all.
bool AddTrunk(
  const std::vector<SkeletonCurve>& branches, const SkeletonCurve& core, WorkGraph& graph)
{
  if (!core.Points.empty())
  {
    for (std::size_t i = 0; i < core.Points.size(); ++i)
    {
      graph.AddNode(core.Points[i], RadiusOf(core, i), core.SegmentId, true);
      if (i > 0)
      {
        graph.AddEdge(static_cast<int>(i) - 1, static_cast<int>(i), core.SegmentId, true);
      }
    }
    return true;
  }
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  double radiusSum = 0.0;
  int count = 0;
  for (const SkeletonCurve& branch : branches)
  {
    if (!branch.Points.empty())
    {
      sum += branch.Points.back();
      radiusSum += RadiusOf(branch, branch.Points.size() - 1);
      ++count;
    }
  }
  if (count == 0)
  {
    return false;
  }
  graph.AddNode(sum / count, radiusSum / count, core.SegmentId, true);
  return true;
}

/// The point of the trunk nearest to a loop center: on core edge Edge (-1: the trunk has no
/// edge, the point is node 0) at Parameter (0 at its end A, 1 at B).
struct TrunkPoint
{
  int Edge = -1;
  double Parameter = 0.0;
};

TrunkPoint FindNearestTrunkPoint(const WorkGraph& graph, const Eigen::Vector3d& loopCenter)
{
  TrunkPoint nearest;
  double bestDistance = (graph.Nodes[0].Position - loopCenter).norm();
  for (int e = 0; e < static_cast<int>(graph.Edges.size()); ++e)
  {
    const WorkEdge& edge = graph.Edges[e];
    if (edge.Removed || !edge.IsCore)
    {
      continue;
    }
    const Eigen::Vector3d& a = graph.Nodes[edge.A].Position;
    const Eigen::Vector3d direction = graph.Nodes[edge.B].Position - a;
    const double squaredLength = direction.squaredNorm();
    const double parameter = squaredLength > 0.0
      ? std::clamp((loopCenter - a).dot(direction) / squaredLength, 0.0, 1.0)
      : 0.0;
    const double distance = (a + parameter * direction - loopCenter).norm();
    if (nearest.Edge < 0 || distance < bestDistance)
    {
      bestDistance = distance;
      nearest.Edge = e;
      nearest.Parameter = parameter;
    }
  }
  return nearest;
}

/// A loop beyond an end of the core's curve: the curve goes on along its end edge to the loop
/// center's projection, so that the branch meets the core where its loop lies along the core's
/// axis rather than where the principal curve happened to stop, which changes with the pose.
/// Moves `nearest` to the end of the added edge when it extends the curve.
void ExtendTrunkEnd(const Eigen::Vector3d& loopCenter, const SkeletonTreeParameters& parameters,
  WorkGraph& graph, TrunkPoint& nearest)
{
  if (nearest.Edge < 0 || !(parameters.MaximumCoreExtensionRadiusFraction > 0.0) ||
    !(nearest.Parameter == 0.0 || nearest.Parameter == 1.0))
  {
    return;
  }
  const WorkEdge& endEdge = graph.Edges[nearest.Edge];
  const int endNode = nearest.Parameter == 0.0 ? endEdge.A : endEdge.B;
  const int innerNode = nearest.Parameter == 0.0 ? endEdge.B : endEdge.A;
  int coreDegree = 0;
  for (const WorkEdge& edge : graph.Edges)
  {
    coreDegree += !edge.Removed && edge.IsCore && (edge.A == endNode || edge.B == endNode);
  }
  const Eigen::Vector3d direction = graph.Nodes[endNode].Position - graph.Nodes[innerNode].Position;
  const double length = direction.norm();
  if (coreDegree != 1 || !(length > 0.0))
  {
    return;
  }
  const Eigen::Vector3d unit = direction / length;
  const double extension = std::min((loopCenter - graph.Nodes[endNode].Position).dot(unit),
    parameters.MaximumCoreExtensionRadiusFraction * graph.Nodes[endNode].Radius);
  const double endRadius = graph.Nodes[endNode].Radius;
  if (extension > MergeDistance(endRadius, endRadius, parameters))
  {
    const int segmentId = endEdge.SegmentId;
    const int extended =
      graph.AddNode(graph.Nodes[endNode].Position + extension * unit, endRadius, segmentId, true);
    graph.AddEdge(endNode, extended, segmentId, true);
    nearest.Edge = static_cast<int>(graph.Edges.size()) - 1;
    nearest.Parameter = 1.0;
  }
}

/// The trunk node at `point`: an end of its edge when within the merge distance, else a new
/// node splitting the edge; node 0 for a trunk without edges.
int SplitTrunkAt(
  const TrunkPoint& point, const SkeletonTreeParameters& parameters, WorkGraph& graph)
{
  if (point.Edge < 0)
  {
    return 0;
  }
  const WorkEdge split = graph.Edges[point.Edge];
  const WorkNode& a = graph.Nodes[split.A];
  const WorkNode& b = graph.Nodes[split.B];
  const Eigen::Vector3d position = a.Position + point.Parameter * (b.Position - a.Position);
  const double radius = (1.0 - point.Parameter) * a.Radius + point.Parameter * b.Radius;
  if ((position - a.Position).norm() <= MergeDistance(a.Radius, radius, parameters))
  {
    return split.A;
  }
  if ((position - b.Position).norm() <= MergeDistance(b.Radius, radius, parameters))
  {
    return split.B;
  }
  const int attachment = graph.AddNode(position, radius, split.SegmentId, true);
  graph.Edges[point.Edge].Removed = true;
  graph.AddEdge(split.A, attachment, split.SegmentId, true);
  graph.AddEdge(attachment, split.B, split.SegmentId, true);
  return attachment;
}

/// Step 2: attaches `branch` (not empty) at the point of the trunk nearest to its loop center,
/// trimming the part of the branch inside the junction ball. Returns the attachment node.
int AttachBranch(
  const SkeletonCurve& branch, const SkeletonTreeParameters& parameters, WorkGraph& graph)
{
  const Eigen::Vector3d& loopCenter = branch.Points.back();
  const double loopRadius = RadiusOf(branch, branch.Points.size() - 1);
  TrunkPoint nearest = FindNearestTrunkPoint(graph, loopCenter);
  ExtendTrunkEnd(loopCenter, parameters, graph, nearest);
  const int attachment = SplitTrunkAt(nearest, parameters, graph);
  if (!(graph.Nodes[attachment].Radius > 0.0))
  {
    graph.Nodes[attachment].Radius = loopRadius;
  }
  const Eigen::Vector3d junction = graph.Nodes[attachment].Position;
  const double junctionRadius = std::max(graph.Nodes[attachment].Radius, loopRadius);

  // Trim the part of the branch inside the junction ball; keep the tip-side point at least.
  std::size_t kept = branch.Points.size();
  while (kept > 1 &&
    (branch.Points[kept - 1] - junction).norm() < parameters.TrimRadiusFraction * junctionRadius)
  {
    --kept;
  }
  int previous = -1;
  for (std::size_t i = 0; i < kept; ++i)
  {
    const int node = graph.AddNode(branch.Points[i], RadiusOf(branch, i), branch.SegmentId, false);
    graph.Nodes[node].IsTip = i == 0;
    if (previous >= 0)
    {
      graph.AddEdge(previous, node, branch.SegmentId, false);
    }
    previous = node;
  }
  graph.AddEdge(previous, attachment, branch.SegmentId, false);
  return attachment;
}

/// Step 4's clustering: the representative of every node that is not removed (-1 for removed
/// ones). Greedy around the earliest node (core first), not transitive closure: a densely
/// sampled polyline must not collapse link by link. Attachment points closer than
/// JunctionMergeRadiusFraction times the larger radius are one junction: two limbs leaving the
/// body side by side meet the core at one node, whichever of the two points the pose happened
/// to give first.
std::vector<int> ClusterNodes(const std::vector<WorkNode>& nodes,
  const std::vector<char>& isAttachment, const SkeletonTreeParameters& parameters)
{
  const int numberOfNodes = static_cast<int>(nodes.size());
  std::vector<int> representative(numberOfNodes, -1);
  for (int i = 0; i < numberOfNodes; ++i)
  {
    if (nodes[i].Removed || representative[i] >= 0)
    {
      continue;
    }
    representative[i] = i;
    for (int j = i + 1; j < numberOfNodes; ++j)
    {
      if (nodes[j].Removed || representative[j] >= 0)
      {
        continue;
      }
      double limit = MergeDistance(nodes[i].Radius, nodes[j].Radius, parameters);
      if (isAttachment[i] && isAttachment[j])
      {
        limit = std::max(limit,
          parameters.JunctionMergeRadiusFraction * std::max(nodes[i].Radius, nodes[j].Radius));
      }
      if ((nodes[i].Position - nodes[j].Position).norm() < limit)
      {
        representative[j] = i;
      }
    }
  }
  return representative;
}

/// Step 4's merged tree: one node per cluster (at its representative, or at the mean of its
/// attachment points when it holds two or more), and the minimum spanning forest of the edges
/// between clusters (no cycles). `treeIndex` gets each work node's tree node (-1 for removed
/// ones).
SkeletonTree MergeClusters(const WorkGraph& graph, const std::vector<int>& representative,
  const std::vector<char>& isAttachment, std::vector<int>& treeIndex)
{
  const std::vector<WorkNode>& nodes = graph.Nodes;
  const int numberOfNodes = static_cast<int>(nodes.size());
  std::vector<int> newIndex(numberOfNodes, -1);
  SkeletonTree tree;
  for (int v = 0; v < numberOfNodes; ++v)
  {
    if (!nodes[v].Removed && representative[v] == v)
    {
      newIndex[v] = static_cast<int>(tree.Points.size());
      tree.Points.push_back(nodes[v].Position);
      tree.Radii.push_back(nodes[v].Radius);
      tree.SegmentIds.push_back(nodes[v].SegmentId);
    }
  }
  treeIndex.assign(numberOfNodes, -1);
  for (int v = 0; v < numberOfNodes; ++v)
  {
    if (!nodes[v].Removed)
    {
      treeIndex[v] = newIndex[representative[v]];
    }
  }
  std::vector<Eigen::Vector3d> attachmentSum(tree.Points.size(), Eigen::Vector3d::Zero());
  std::vector<int> attachmentCount(tree.Points.size(), 0);
  for (int v = 0; v < numberOfNodes; ++v)
  {
    if (!nodes[v].Removed && isAttachment[v])
    {
      attachmentSum[treeIndex[v]] += nodes[v].Position;
      ++attachmentCount[treeIndex[v]];
    }
  }
  for (std::size_t t = 0; t < tree.Points.size(); ++t)
  {
    if (attachmentCount[t] >= 2)
    {
      tree.Points[t] = attachmentSum[t] / attachmentCount[t];
    }
  }
  struct CandidateEdge
  {
    int A, B, SegmentId;
    double Length;
  };
  std::vector<CandidateEdge> candidates;
  std::set<std::pair<int, int>> seen;
  for (const WorkEdge& edge : graph.Edges)
  {
    if (edge.Removed)
    {
      continue;
    }
    const int a = treeIndex[edge.A];
    const int b = treeIndex[edge.B];
    if (a == b || !seen.insert({ std::min(a, b), std::max(a, b) }).second)
    {
      continue;
    }
    candidates.push_back({ a, b, edge.SegmentId, (tree.Points[a] - tree.Points[b]).norm() });
  }
  std::stable_sort(candidates.begin(), candidates.end(),
    [](const CandidateEdge& x, const CandidateEdge& y) { return x.Length < y.Length; });
  DisjointSets<int> forest(tree.GetNumberOfNodes());
  for (const CandidateEdge& candidate : candidates)
  {
    if (forest.Union(candidate.A, candidate.B))
    {
      tree.Edges.push_back({ candidate.A, candidate.B });
      tree.EdgeSegmentIds.push_back(candidate.SegmentId);
    }
  }
  return tree;
}

/// Step 5 on one arm of `junction`, the one starting with `linkEdge` to `first`, whose next node
/// is `second`: cuts the link into pieces about as long as the arm's next edge (a branch's link
/// only; core arms keep their principal-curve nodes), smooths the chain with the junction and
/// the far end fixed, and keeps the link's pieces next to the corner as nodes.
void RoundArmCorner(int junction, int first, int second, int linkEdge,
  const std::function<int(int node, int previous)>& nextAlong,
  const SkeletonTreeParameters& parameters, SkeletonTree& tree)
{
  const int neighborhood = std::max(0, parameters.JunctionSmoothingNeighborhood);
  const Eigen::Vector3d start = tree.Points[junction];
  const Eigen::Vector3d end = tree.Points[first];
  const double linkLength = (end - start).norm();
  const double spacing = (tree.Points[second] - end).norm();
  const bool isLink = tree.EdgeSegmentIds[linkEdge] != tree.SegmentIds[junction];
  const int pieces = isLink && spacing > 0.0 && linkLength > 1.5 * spacing
    ? std::min(MaximumLinkPieces, static_cast<int>(std::ceil(linkLength / spacing)))
    : 1;
  // The arm: its first node and `neighborhood` more, the far end fixed.
  std::vector<int> arm;
  int previous = junction;
  int current = first;
  for (int step = 0; step <= neighborhood && current >= 0; ++step)
  {
    arm.push_back(current);
    const int next = nextAlong(current, previous);
    previous = current;
    current = next;
  }
  // Positions along the chain: the junction, the link's pieces, the arm.
  std::vector<Eigen::Vector3d> positions{ start };
  std::vector<double> radii{ tree.Radii[junction] };
  for (int piece = 1; piece < pieces; ++piece)
  {
    const double t = static_cast<double>(piece) / pieces;
    positions.push_back((1.0 - t) * start + t * end);
    radii.push_back((1.0 - t) * tree.Radii[junction] + t * tree.Radii[first]);
  }
  for (int node : arm)
  {
    positions.push_back(tree.Points[node]);
    radii.push_back(tree.Radii[node]);
  }
  if (positions.size() < 3)
  {
    return;
  }
  SmoothPolyline(positions, radii, parameters.JunctionSmoothingIterations,
    parameters.JunctionSmoothingFactor, true);
  const std::size_t firstArm = positions.size() - arm.size();
  for (std::size_t i = 0; i + 1 < arm.size(); ++i)
  {
    tree.Points[arm[i]] = positions[firstArm + i];
    tree.Radii[arm[i]] = radii[firstArm + i];
  }
  // Only the link's pieces next to the corner bend; the rest stays one straight edge, so that a
  // long link does not become a row of nodes for the outside repair to push apart.
  const std::size_t keptPieces = std::min<std::size_t>(firstArm - 1, neighborhood);
  if (keptPieces == 0)
  {
    return;
  }
  const int segmentId = tree.EdgeSegmentIds[linkEdge];
  int last = junction;
  for (std::size_t i = firstArm - keptPieces; i < firstArm; ++i)
  {
    const int node = tree.GetNumberOfNodes();
    tree.Points.push_back(positions[i]);
    tree.Radii.push_back(radii[i]);
    tree.SegmentIds.push_back(segmentId);
    if (last == junction)
    {
      tree.Edges[linkEdge] = { junction, node };
    }
    else
    {
      tree.Edges.push_back({ last, node });
      tree.EdgeSegmentIds.push_back(segmentId);
    }
    last = node;
  }
  tree.Edges.push_back({ last, first });
  tree.EdgeSegmentIds.push_back(segmentId);
}

/// Step 5: rounds the corner where each arm of an attachment point meets its link. The link
/// (the attachment point to the arm's first node, e.g. a loop center) can be ten ring spacings
/// long; cut into pieces about as long as the arm's next edge, the smoothing bends the corner
/// over a few spacings instead of dragging the loop center towards the junction.
void RoundJunctionCorners(const std::vector<char>& isAttachment,
  const SkeletonTreeParameters& parameters, SkeletonTree& tree)
{
  std::vector<std::vector<std::pair<int, int>>> incident(tree.Points.size()); // (node, edge)
  for (int e = 0; e < static_cast<int>(tree.Edges.size()); ++e)
  {
    incident[tree.Edges[e][0]].push_back({ tree.Edges[e][1], e });
    incident[tree.Edges[e][1]].push_back({ tree.Edges[e][0], e });
  }
  // The nodes added by the rounding are past the tree's first nodes and have no incidence.
  const int numberOfTreeNodes = tree.GetNumberOfNodes();
  const std::function<int(int, int)> nextAlong = [&](int node, int previous)
  {
    if (node >= numberOfTreeNodes || incident[node].size() != 2 || isAttachment[node])
    {
      return -1;
    }
    return incident[node][0].first != previous ? incident[node][0].first : incident[node][1].first;
  };
  const std::vector<int> junctions = tree.AttachmentNodes;
  for (int junction : junctions)
  {
    const auto arms = incident[junction];
    for (const auto& [first, linkEdge] : arms)
    {
      const int second = nextAlong(first, junction);
      if (second >= 0)
      {
        RoundArmCorner(junction, first, second, linkEdge, nextAlong, parameters, tree);
      }
    }
  }
}

} // namespace

void SkeletonTree::UpdateNodeTypes()
{
  std::vector<int> degree(this->Points.size(), 0);
  for (const auto& edge : this->Edges)
  {
    ++degree[edge[0]];
    ++degree[edge[1]];
  }
  this->NodeTypes.resize(this->Points.size());
  for (std::size_t v = 0; v < this->Points.size(); ++v)
  {
    this->NodeTypes[v] = degree[v] <= 1
      ? SkeletonNodeEnd
      : (degree[v] >= 3 ? SkeletonNodeJunction : SkeletonNodeInterior);
  }
}

SkeletonTree JoinSkeleton(const std::vector<SkeletonCurve>& branches, const SkeletonCurve& core,
  const SkeletonTreeParameters& parameters)
{
  WorkGraph graph;
  if (!AddTrunk(branches, core, graph))
  {
    return SkeletonTree();
  }
  std::vector<int> attachments;
  for (const SkeletonCurve& branch : branches)
  {
    if (!branch.Points.empty())
    {
      attachments.push_back(AttachBranch(branch, parameters, graph));
    }
  }
  std::vector<char> isAttachmentNode(graph.Nodes.size(), 0);
  for (int a : attachments)
  {
    isAttachmentNode[a] = 1;
  }
  PruneCoreSpurs(graph.Nodes, graph.Edges, isAttachmentNode, parameters.SpurRadiusFraction);

  std::vector<int> treeIndex;
  SkeletonTree tree = MergeClusters(
    graph, ClusterNodes(graph.Nodes, isAttachmentNode, parameters), isAttachmentNode, treeIndex);
  std::vector<char> isTip(tree.Points.size(), 0);
  std::vector<char> isAttachment(tree.Points.size(), 0);
  for (std::size_t v = 0; v < graph.Nodes.size(); ++v)
  {
    if (!graph.Nodes[v].Removed && graph.Nodes[v].IsTip)
    {
      isTip[treeIndex[v]] = 1;
    }
  }
  for (int a : attachments)
  {
    isAttachment[treeIndex[a]] = 1;
  }
  PruneTreeSpurs(tree, isTip, isAttachment, parameters.SpurRadiusFraction);
  for (int v = 0; v < tree.GetNumberOfNodes(); ++v)
  {
    if (isAttachment[v])
    {
      tree.AttachmentNodes.push_back(v);
    }
  }
  RoundJunctionCorners(isAttachment, parameters, tree);
  tree.UpdateNodeTypes();
  return tree;
}

SkeletonTreeStatistics ComputeSkeletonTreeStatistics(
  const SkeletonTree& tree, const SkeletonTreeParameters& parameters)
{
  SkeletonTreeStatistics statistics;
  statistics.NumberOfNodes = tree.GetNumberOfNodes();
  statistics.NumberOfEdges = static_cast<int>(tree.Edges.size());
  std::vector<int> degree(tree.Points.size(), 0);
  DisjointSets<int> components(tree.GetNumberOfNodes());
  for (const auto& edge : tree.Edges)
  {
    ++degree[edge[0]];
    ++degree[edge[1]];
    components.Union(edge[0], edge[1]);
    statistics.TotalLength += (tree.Points[edge[0]] - tree.Points[edge[1]]).norm();
    const double radiusA = tree.Radii.size() == tree.Points.size() ? tree.Radii[edge[0]] : 0.0;
    const double radiusB = tree.Radii.size() == tree.Points.size() ? tree.Radii[edge[1]] : 0.0;
    if ((tree.Points[edge[0]] - tree.Points[edge[1]]).norm() <
      MergeDistance(radiusA, radiusB, parameters))
    {
      ++statistics.NumberOfNearCoincidentPairs;
    }
  }
  for (int v = 0; v < tree.GetNumberOfNodes(); ++v)
  {
    statistics.NumberOfEnds += degree[v] == 1 ? 1 : 0;
    statistics.NumberOfJunctions += degree[v] >= 3 ? 1 : 0;
    statistics.NumberOfIsolatedNodes += degree[v] == 0 ? 1 : 0;
    statistics.NumberOfComponents += components.Find(v) == v ? 1 : 0;
  }
  statistics.NumberOfCycles =
    statistics.NumberOfEdges - statistics.NumberOfNodes + statistics.NumberOfComponents;
  return statistics;
}

SkeletonSamples ResampleSkeletonTree(const SkeletonTree& tree, double spacing)
{
  SkeletonSamples samples;
  const bool withRadii = tree.Radii.size() == tree.Points.size();
  for (int v = 0; v < tree.GetNumberOfNodes(); ++v)
  {
    samples.Points.push_back(tree.Points[v]);
    samples.Radii.push_back(withRadii ? tree.Radii[v] : 0.0);
    samples.SegmentIds.push_back(
      tree.SegmentIds.size() == tree.Points.size() ? tree.SegmentIds[v] : 0);
    samples.EdgeIndices.push_back(-1);
  }
  if (!(spacing > 0.0))
  {
    return samples;
  }
  for (int e = 0; e < static_cast<int>(tree.Edges.size()); ++e)
  {
    const int a = tree.Edges[e][0];
    const int b = tree.Edges[e][1];
    const double length = (tree.Points[b] - tree.Points[a]).norm();
    const int numberOfPieces = std::max(1, static_cast<int>(std::ceil(length / spacing)));
    for (int k = 1; k < numberOfPieces; ++k)
    {
      const double s = static_cast<double>(k) / numberOfPieces;
      samples.Points.push_back((1.0 - s) * tree.Points[a] + s * tree.Points[b]);
      samples.Radii.push_back(withRadii ? (1.0 - s) * tree.Radii[a] + s * tree.Radii[b] : 0.0);
      samples.SegmentIds.push_back(
        tree.EdgeSegmentIds.size() == tree.Edges.size() ? tree.EdgeSegmentIds[e] : 0);
      samples.EdgeIndices.push_back(e);
    }
  }
  return samples;
}

} // namespace meshskeleton
