// SPDX-License-Identifier: BSD-3-Clause
#include "SkeletonGraph.h"

#include <cmath>
#include <limits>
#include <queue>

namespace meshskeleton
{

double SkeletonGraph::GetEdgeLength(int edge) const
{
  const auto& a = this->Points[this->Edges[edge][0]];
  const auto& b = this->Points[this->Edges[edge][1]];
  return std::sqrt(
    (a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]));
}

namespace
{

/// The node of `nodes` nearest the mean of those of them that `counts` marks, or of all of them
/// when it marks none.
int NearestToMean(
  const SkeletonGraph& graph, const std::vector<int>& nodes, const std::vector<char>& counts)
{
  bool any = false;
  for (int node : nodes)
  {
    any = any || counts[node];
  }
  auto used = [&](int node) { return !any || counts[node]; };
  std::array<double, 3> mean{ 0.0, 0.0, 0.0 };
  int number = 0;
  for (int node : nodes)
  {
    if (used(node))
    {
      for (int k = 0; k < 3; ++k)
      {
        mean[k] += graph.Points[node][k];
      }
      ++number;
    }
  }
  for (double& value : mean)
  {
    value /= number;
  }
  int best = -1;
  double bestDistance = std::numeric_limits<double>::infinity();
  for (int node : nodes)
  {
    double distance = 0.0;
    for (int k = 0; k < 3; ++k)
    {
      distance += (graph.Points[node][k] - mean[k]) * (graph.Points[node][k] - mean[k]);
    }
    if (used(node) && distance < bestDistance)
    {
      best = node;
      bestDistance = distance;
    }
  }
  return best;
}

} // namespace

RootedSkeletonGraph RootSkeletonGraph(const SkeletonGraph& graph)
{
  const int n = graph.GetNumberOfNodes();
  std::vector<std::vector<int>> neighbors(n);
  for (const auto& edge : graph.Edges)
  {
    neighbors[edge[0]].push_back(edge[1]);
    neighbors[edge[1]].push_back(edge[0]);
  }
  RootedSkeletonGraph rooted;
  rooted.Parents.assign(n, -1);
  std::vector<char> reached(n, 0), inTree(n, 0), ordered(n, 0);
  int treeEdges = 0;
  std::vector<char> isCore(n, 0);
  for (int node = 0; node < n && node < static_cast<int>(graph.SegmentIds.size()); ++node)
  {
    isCore[node] = graph.SegmentIds[node] == 0;
  }
  for (int start = 0; start < n; ++start)
  {
    if (reached[start])
    {
      continue;
    }
    // The piece holding `start`, then its root.
    std::vector<int> piece{ start };
    reached[start] = 1;
    for (std::size_t i = 0; i < piece.size(); ++i)
    {
      for (int next : neighbors[piece[i]])
      {
        if (!reached[next])
        {
          reached[next] = 1;
          piece.push_back(next);
        }
      }
    }
    const int root = NearestToMean(graph, piece, isCore);
    rooted.Roots.push_back(root);

    // Parents breadth-first from the root.
    std::queue<int> queue;
    queue.push(root);
    inTree[root] = 1;
    while (!queue.empty())
    {
      const int node = queue.front();
      queue.pop();
      for (int next : neighbors[node])
      {
        if (!inTree[next])
        {
          inTree[next] = 1;
          rooted.Parents[next] = node;
          ++treeEdges;
          queue.push(next);
        }
      }
    }
    // Depth-first order over the tree, children in the order of their edges.
    std::vector<int> stack{ root };
    while (!stack.empty())
    {
      const int node = stack.back();
      stack.pop_back();
      if (ordered[node])
      {
        continue; // a neighbor listed twice (a repeated edge)
      }
      ordered[node] = 1;
      rooted.Order.push_back(node);
      for (auto next = neighbors[node].rbegin(); next != neighbors[node].rend(); ++next)
      {
        if (rooted.Parents[*next] == node && !ordered[*next])
        {
          stack.push_back(*next);
        }
      }
    }
  }
  rooted.NumberOfDroppedEdges = graph.GetNumberOfEdges() - treeEdges;
  return rooted;
}

} // namespace meshskeleton
