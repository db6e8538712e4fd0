// SPDX-License-Identifier: BSD-3-Clause
#include "SkeletonFairing.h"

#include "InsideMesh.h"

#include <Eigen/Geometry>
#include <Eigen/Sparse>
#include <algorithm>
#include <cmath>

namespace meshskeleton
{

namespace
{

/// Rounds of pinning the nodes the smoothing takes outside (see FairSkeletonTree).
constexpr int MaximumPinRounds = 8;
/// Times the spacing of a chain is measured on its smoothed path (see FairSkeletonTree).
constexpr int NumberOfSpacingEstimates = 3;

constexpr double Pi = 3.14159265358979323846;

/// A run of nodes moved inside goes this many of its radii deeper than the surface, the depth
/// MovePointInside asks of a ring center (MovePointInsideParameters::MinimumRelativeDepth).
constexpr double OutsideRunDepthRadii = 0.3;

/// Cuts every edge longer than `spacing` into equal pieces; radii are interpolated and the new
/// nodes take the edge's segment. Returns the number of nodes added.
int RefineEdges(SkeletonTree& tree, double spacing)
{
  int added = 0;
  const std::size_t numberOfEdges = tree.Edges.size();
  for (std::size_t edge = 0; edge < numberOfEdges; ++edge)
  {
    const int a = tree.Edges[edge][0];
    const int b = tree.Edges[edge][1];
    const Eigen::Vector3d pointA = tree.Points[a];
    const Eigen::Vector3d pointB = tree.Points[b];
    const int pieces =
      std::min(1000, static_cast<int>(std::ceil((pointB - pointA).norm() / spacing)));
    int previous = a;
    for (int k = 1; k < pieces; ++k)
    {
      const double t = static_cast<double>(k) / pieces;
      const int node = tree.GetNumberOfNodes();
      tree.Points.push_back(pointA + t * (pointB - pointA));
      if (!tree.Radii.empty())
      {
        tree.Radii.push_back((1.0 - t) * tree.Radii[a] + t * tree.Radii[b]);
      }
      tree.SegmentIds.push_back(tree.EdgeSegmentIds[edge]);
      tree.NodeTypes.push_back(SkeletonNodeInterior);
      if (previous == a)
      {
        tree.Edges[edge] = { a, node };
      }
      else
      {
        tree.Edges.push_back({ previous, node });
        tree.EdgeSegmentIds.push_back(tree.EdgeSegmentIds[edge]);
      }
      previous = node;
      ++added;
    }
    if (previous != a)
    {
      tree.Edges.push_back({ previous, b });
      tree.EdgeSegmentIds.push_back(tree.EdgeSegmentIds[edge]);
    }
  }
  return added;
}

/// The chains of `neighbors`: node paths between nodes of degree != 2, through nodes of degree 2
/// (closed loops of degree-2 nodes are left out: they have no fixed end).
std::vector<std::vector<int>> FindChains(const std::vector<std::vector<int>>& neighbors)
{
  std::vector<std::vector<int>> chains;
  std::vector<char> visited(neighbors.size(), 0);
  for (std::size_t start = 0; start < neighbors.size(); ++start)
  {
    if (neighbors[start].size() == 2)
    {
      continue;
    }
    for (int first : neighbors[start])
    {
      if (neighbors[first].size() == 2 && visited[first])
      {
        continue; // walked from its other end
      }
      std::vector<int> chain{ static_cast<int>(start), first };
      while (neighbors[chain.back()].size() == 2 && chain.back() != static_cast<int>(start))
      {
        visited[chain.back()] = 1;
        const auto& around = neighbors[chain.back()];
        chain.push_back(around[0] == chain[chain.size() - 2] ? around[1] : around[0]);
      }
      if (chain.size() > 2)
      {
        chains.push_back(std::move(chain));
      }
    }
  }
  return chains;
}

/// Minimizes sum |p_i - q_i|^2 + stiffness * sum |p_{i-1} - 2 p_i + p_{i+1}|^2 over the interior
/// points of `points` (q: their positions on entry; the first and the last fixed). The bending
/// term, unlike a length term, leaves a limb's own gentle bend nearly as it is: the smoothing
/// damps a wave of w nodes by about stiffness (2 pi / w)^4, so it removes zigzags of a few
/// spacings but hardly shortens a bent limb (a length term shortened the limbs by how much they
/// bend, which differs from pose to pose).
void SmoothChain(std::vector<Eigen::Vector3d>& points, const std::vector<double>& stiffnesses)
{
  const int n = static_cast<int>(points.size());
  if (n < 3)
  {
    return;
  }
  // Normal equations of the energy on all points, then the fixed ends moved to the right side.
  const int m = n - 2;
  std::vector<Eigen::Triplet<double>> entries;
  Eigen::MatrixX3d right(m, 3);
  for (int i = 0; i < m; ++i)
  {
    right.row(i) = points[i + 1].transpose();
    entries.emplace_back(i, i, 1.0);
  }
  // Second difference r = p_{c-1} - 2 p_c + p_{c+1}, for c = 1..n-2: stiffness * D^T D.
  const double weights[3] = { 1.0, -2.0, 1.0 };
  for (int c = 1; c + 1 < n; ++c)
  {
    const double stiffness = stiffnesses[c];
    for (int a = 0; a < 3; ++a)
    {
      const int row = c - 1 + a; // point index
      if (row == 0 || row == n - 1)
      {
        continue;
      }
      for (int b = 0; b < 3; ++b)
      {
        const int column = c - 1 + b;
        const double value = stiffness * weights[a] * weights[b];
        if (column == 0 || column == n - 1)
        {
          right.row(row - 1) -= value * points[column].transpose();
        }
        else
        {
          entries.emplace_back(row - 1, column - 1, value);
        }
      }
    }
  }
  Eigen::SparseMatrix<double> system(m, m);
  system.setFromTriplets(entries.begin(), entries.end());
  const Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(system);
  if (solver.info() != Eigen::Success)
  {
    return;
  }
  const Eigen::MatrixX3d solution = solver.solve(right);
  for (int i = 0; i < m; ++i)
  {
    points[i + 1] = solution.row(i).transpose();
  }
}

/// Cuts the folds of one chain (see SkeletonFairingParameters::FoldRadii): from node i, the
/// farthest later node j back within its ball after a path more than `pathRatio` times as long
/// as the way back. The chain between the last node before i and the first node after j outside
/// that ball becomes a straight line, nodes evenly by their path: the chain goes through the
/// ball from where it entered to where it finally leaves, as if it had never turned back (a
/// chord from i to j would point anywhere). A cut whose line leaves the mesh where the chain
/// was inside is not made: pinning some of its nodes back would make a zigzag of the rest.
void CutFolds(std::vector<Eigen::Vector3d>& points, const std::vector<double>& radii,
  const InsideMeshTester& tester, double foldRadii, double pathRatio)
{
  const int n = static_cast<int>(points.size());
  std::vector<double> path(n, 0.0); // path length from the first node
  for (int k = 1; k < n; ++k)
  {
    path[k] = path[k - 1] + (points[k] - points[k - 1]).norm();
  }
  int settled = 0; // nodes before it are final
  for (int i = 0; i + 2 < n;)
  {
    const double ball = foldRadii * radii[i];
    int fold = -1;
    for (int j = n - 1; j > i + 1 && fold < 0; --j)
    {
      const double back = (points[j] - points[i]).norm();
      if (back <= ball && path[j] - path[i] > pathRatio * back)
      {
        fold = j;
      }
    }
    if (fold < 0)
    {
      ++i;
      continue;
    }
    int entry = i;
    while (entry > settled && (points[entry] - points[i]).norm() <= ball)
    {
      --entry;
    }
    const int exit = std::min(n - 1, fold + 1);
    const double span = path[exit] - path[entry];
    const Eigen::Vector3d from = points[entry];
    const Eigen::Vector3d to = points[exit];
    std::vector<Eigen::Vector3d> line;
    bool leaves = false;
    for (int k = entry + 1; k < exit && !leaves; ++k)
    {
      const double t = span > 0.0 ? (path[k] - path[entry]) / span : 0.0;
      line.push_back(from + t * (to - from));
      leaves = !tester.IsInside(line.back()) && tester.IsInside(points[k]);
    }
    if (leaves)
    {
      ++i;
      continue;
    }
    std::copy(line.begin(), line.end(), points.begin() + entry + 1);
    settled = exit;
    i = exit;
  }
}

/// Moves each run of a chain's inner nodes that lie outside the mesh (a link drawn straight
/// across the gap between two fingers or two thighs) inside, before the smoothing: along the
/// direction across the chain in which the inside is nearest to the run's middle node (16
/// directions, searched up to `maximumOffsetRadii` of its radius), by the largest distance to
/// the inside along it that a node of the run has, plus as much again, at most `depthRadii` of
/// its radius. One direction for the whole run keeps its nodes on one side of the gap: pushed
/// each to its nearest surface, they went to the two sides and left one edge across it. Nodes
/// that no direction brings inside with the whole detour stay where they are.
void BendOutsideRunsInside(std::vector<Eigen::Vector3d>& points, const std::vector<double>& radii,
  const InsideMeshTester& tester, double maximumOffsetRadii, double depthRadii,
  double shortestTaper)
{
  constexpr int Directions = 16;
  constexpr int StepsPerDirection = 24;
  const int n = static_cast<int>(points.size());
  for (int k = 1; k + 1 < n;)
  {
    if (tester.IsInside(points[k]))
    {
      ++k;
      continue;
    }
    const int first = k;
    while (k + 1 < n && !tester.IsInside(points[k]))
    {
      ++k;
    }
    const int last = k - 1; // the run is first..last, between two inside nodes or chain ends
    Eigen::Vector3d along = points[last + 1] - points[first - 1];
    const int middle = (first + last) / 2;
    const double reach = maximumOffsetRadii * radii[middle];
    if (!(along.norm() > 0.0) || !(reach > 0.0))
    {
      continue;
    }
    along.normalize();
    const Eigen::Vector3d across = along.unitOrthogonal();
    const Eigen::Vector3d other = along.cross(across);
    auto distanceInside = [&](const Eigen::Vector3d& from, const Eigen::Vector3d& direction)
    {
      for (int step = 1; step <= StepsPerDirection; ++step)
      {
        // Finer near the chain: most runs are just outside (a link grazing a crease).
        const double fraction = static_cast<double>(step) / StepsPerDirection;
        const double t = reach * fraction * fraction;
        if (tester.IsInside(from + t * direction))
        {
          return t;
        }
      }
      return -1.0;
    };
    // The directions in which the middle node finds the inside, nearest first.
    std::vector<std::pair<double, Eigen::Vector3d>> directions;
    for (int d = 0; d < Directions; ++d)
    {
      const double angle = 2.0 * Pi * d / Directions;
      const Eigen::Vector3d candidate = std::cos(angle) * across + std::sin(angle) * other;
      const double t = distanceInside(points[middle], candidate);
      if (t > 0.0)
      {
        directions.emplace_back(t, candidate);
      }
    }
    std::sort(directions.begin(), directions.end(),
      [](const auto& a, const auto& b) { return a.first < b.first; });
    const double spacing = (points[last + 1] - points[first - 1]).norm() / (last - first + 2);
    int end = last;
    for (const auto& nearestFirst : directions)
    {
      const Eigen::Vector3d& direction = nearestFirst.second;
      // The run's nodes all go by the largest offset any of them needs, and the nodes beside it
      // by a raised cosine down to 0 over three times that distance along the chain (at least
      // twice the shortest reach): a detour with gentle sides rather than a step (moved each by
      // its own offset, the run made corners that turned by 60-90 degrees).
      double offset = 0.0;
      bool reached = true;
      for (int node = first; node <= last && reached; ++node)
      {
        const double t = distanceInside(points[node], direction);
        reached = t > 0.0;
        offset = std::max(offset, t + std::min(t, depthRadii * radii[node]));
      }
      if (!reached)
      {
        continue;
      }
      const double taperLength = std::max(3.0 * offset, 2.0 * shortestTaper);
      const int taper = spacing > 0.0 ? static_cast<int>(std::ceil(taperLength / spacing)) : 0;
      const int begin = std::max(1, first - taper);
      end = std::min(n - 2, last + taper);
      std::vector<Eigen::Vector3d> moved(points.begin() + begin, points.begin() + end + 1);
      bool inside = true;
      for (int node = begin; node <= end && inside; ++node)
      {
        double weight = 1.0;
        if (node < first)
        {
          weight = 0.5 - 0.5 * std::cos(Pi * (node - begin + 1) / (first - begin + 1));
        }
        else if (node > last)
        {
          weight = 0.5 - 0.5 * std::cos(Pi * (end - node + 1) / (end - last + 1));
        }
        moved[node - begin] = points[node] + weight * offset * direction;
        inside = tester.IsInside(moved[node - begin]);
      }
      // The whole detour inside, or the next direction: a detour whose sides leave the mesh
      // (a side node kept where it was) made a step in the chain.
      if (inside)
      {
        std::copy(moved.begin(), moved.end(), points.begin() + begin);
        break;
      }
      end = last;
    }
    k = std::max(k, end + 1);
  }
}

/// Widens the radii of a chain's cap at its first node, a tip: the rings there are sections of
/// the end's rounded cap, whose radii fall to zero at the tip although the part is as thick as
/// the ball that ends it. Nodes nearer the tip (along the chain) than their own radius lie in
/// that ball; they take the radius of the first node beyond it, so that the smoothing reaches as
/// far there as on the rest of the part (with the cap's radii it reached a few hundredths of
/// the part and kept the hook that the last ring centers make).
void WidenTipCap(const std::vector<Eigen::Vector3d>& points, std::vector<double>& radii)
{
  double path = 0.0;
  std::size_t boundary = 0;
  while (boundary + 1 < points.size() && radii[boundary] > path)
  {
    ++boundary;
    path += (points[boundary] - points[boundary - 1]).norm();
  }
  for (std::size_t k = 0; k < boundary; ++k)
  {
    radii[k] = std::max(radii[k], radii[boundary]);
  }
}

} // namespace

int FairSkeletonTree(SkeletonTree& tree, const InsideMeshTester& tester, double diagonal,
  const SkeletonFairingParameters& parameters, const ParallelFor& parallelFor)
{
  const double smoothingRadii = parameters.SmoothingRadii;
  if (smoothingRadii <= 0.0 || tree.Edges.empty())
  {
    return 0;
  }
  const double shortestReach = std::max(0.0, parameters.MinimumReach) * diagonal;
  const int added = parameters.Spacing > 0.0 ? RefineEdges(tree, parameters.Spacing * diagonal) : 0;
  const int numberOfNodes = tree.GetNumberOfNodes();
  std::vector<std::vector<int>> neighbors(numberOfNodes);
  for (const auto& edge : tree.Edges)
  {
    if (edge[0] != edge[1])
    {
      neighbors[edge[0]].push_back(edge[1]);
      neighbors[edge[1]].push_back(edge[0]);
    }
  }
  const std::vector<std::vector<int>> chains = FindChains(neighbors);
  auto fairChain = [&](const std::vector<int>& chain)
  {
    std::vector<Eigen::Vector3d> points;
    double length = 0.0;
    for (std::size_t k = 0; k < chain.size(); ++k)
    {
      points.push_back(tree.Points[chain[k]]);
      length += k > 0 ? (points[k] - points[k - 1]).norm() : 0.0;
    }
    // The stiffness of each node for a smoothing length of SmoothingRadii times its radius
    // along the faired chain: a zigzag's path is much longer than its axis (on a zigzag across
    // a part, several times), so the spacing is measured again on the smoothed chain, a few
    // times.
    // A node's radius is capped at the chain's median: the nodes of a branch's link to the core
    // take the core's radius near the junction, and smoothing a limb's root at the scale of the
    // body cut the corner between limb and body by as much as the limb's angle to the body,
    // which differs from pose to pose.
    std::vector<double> radii(chain.size(), 0.0);
    for (std::size_t k = 0; k < chain.size(); ++k)
    {
      radii[k] = chain[k] < static_cast<int>(tree.Radii.size()) ? tree.Radii[chain[k]] : 0.0;
    }
    std::vector<double> sortedRadii(radii);
    std::nth_element(
      sortedRadii.begin(), sortedRadii.begin() + sortedRadii.size() / 2, sortedRadii.end());
    const double medianRadius = sortedRadii[sortedRadii.size() / 2];
    std::vector<double> cappedRadii(radii);
    for (double& radius : cappedRadii)
    {
      radius = std::min(radius, medianRadius);
    }
    if (neighbors[chain.front()].size() == 1)
    {
      WidenTipCap(points, cappedRadii);
    }
    if (neighbors[chain.back()].size() == 1)
    {
      std::reverse(points.begin(), points.end());
      std::reverse(cappedRadii.begin(), cappedRadii.end());
      WidenTipCap(points, cappedRadii);
      std::reverse(points.begin(), points.end());
      std::reverse(cappedRadii.begin(), cappedRadii.end());
    }
    if (parameters.FoldRadii > 0.0)
    {
      CutFolds(points, cappedRadii, tester, parameters.FoldRadii, parameters.FoldPathRatio);
      length = 0.0;
      for (std::size_t k = 1; k < points.size(); ++k)
      {
        length += (points[k] - points[k - 1]).norm();
      }
    }
    if (parameters.OutsideRunOffsetRadii > 0.0)
    {
      BendOutsideRunsInside(points, cappedRadii, tester, parameters.OutsideRunOffsetRadii,
        OutsideRunDepthRadii, shortestReach);
    }
    std::vector<double> stiffnesses(chain.size(), 0.0);
    bool stiff = false;
    for (int estimate = 0; estimate < NumberOfSpacingEstimates && length > 0.0; ++estimate)
    {
      const double spacing = length / static_cast<double>(chain.size() - 1);
      stiff = false;
      for (std::size_t k = 0; k < chain.size(); ++k)
      {
        const double reach = std::max(smoothingRadii * cappedRadii[k], shortestReach) / spacing;
        stiffnesses[k] = reach * reach * reach * reach;
        stiff = stiff || stiffnesses[k] > 0.0;
      }
      std::vector<Eigen::Vector3d> smoothed(points);
      SmoothChain(smoothed, stiffnesses);
      length = 0.0;
      for (std::size_t k = 1; k < smoothed.size(); ++k)
      {
        length += (smoothed[k] - smoothed[k - 1]).norm();
      }
    }
    if (!stiff)
    {
      return;
    }
    // A node that the smoothing takes out of the mesh is pinned at the nearest inside point
    // towards where it was, and the pieces between pins are smoothed again: the curve bends
    // round the surface like a string, rather than going back to its zigzag at one node.
    std::vector<char> pinned(chain.size(), 0);
    pinned.front() = pinned.back() = 1;
    // A node that was outside already is left where the smoothing takes it (it has no inside
    // point to go back to); its test does not change from round to round.
    std::vector<char> originallyInside(chain.size(), 0);
    for (std::size_t k = 1; k + 1 < chain.size(); ++k)
    {
      originallyInside[k] = tester.IsInside(points[k]) ? 1 : 0;
    }
    std::vector<Eigen::Vector3d> pins(points);
    for (int round = 0; round < MaximumPinRounds; ++round)
    {
      std::vector<Eigen::Vector3d> smoothed(points);
      for (std::size_t begin = 0; begin + 1 < chain.size();)
      {
        std::size_t end = begin + 1;
        while (!pinned[end])
        {
          ++end;
        }
        std::vector<Eigen::Vector3d> piece(points.begin() + begin, points.begin() + end + 1);
        piece.front() = pins[begin];
        piece.back() = pins[end];
        SmoothChain(
          piece, std::vector<double>(stiffnesses.begin() + begin, stiffnesses.begin() + end + 1));
        std::copy(piece.begin(), piece.end(), smoothed.begin() + begin);
        begin = end;
      }
      bool newPins = false;
      for (std::size_t k = 1; k + 1 < chain.size(); ++k)
      {
        const Eigen::Vector3d& original = points[k];
        if (pinned[k] || !originallyInside[k] || tester.IsInside(smoothed[k]))
        {
          tree.Points[chain[k]] = pinned[k] ? pins[k] : smoothed[k];
          continue;
        }
        // The inside point nearest to the smoothed one towards where the node was.
        pins[k] = original;
        for (double weight = 0.5; weight > 0.1; weight *= 0.5)
        {
          const Eigen::Vector3d candidate = original + weight * (smoothed[k] - original);
          if (tester.IsInside(candidate))
          {
            pins[k] = candidate;
            break;
          }
        }
        pinned[k] = 1;
        newPins = true;
        tree.Points[chain[k]] = pins[k];
      }
      if (!newPins)
      {
        break;
      }
    }
  };
  RunParallelFor(parallelFor, static_cast<std::int64_t>(chains.size()),
    [&](std::int64_t begin, std::int64_t end)
    {
      for (std::int64_t chain = begin; chain < end; ++chain)
      {
        fairChain(chains[static_cast<std::size_t>(chain)]);
      }
    });
  tree.UpdateNodeTypes();
  return added;
}

} // namespace meshskeleton
