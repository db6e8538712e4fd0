// SPDX-License-Identifier: BSD-3-Clause
#include "InsideMesh.h"

#include "Infinity.h"
#include "TriangleGeometry.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numeric>

namespace meshskeleton
{

namespace
{

constexpr double FourPi = 12.566370614359172953850573533118;
/// Triangles per leaf: small enough that opened leaves cost little, large enough for a shallow
/// tree.
constexpr int LeafSize = 8;

/// Signed solid angle of triangle (a, b, c) seen from the origin (Van Oosterom-Strackee):
/// tan(Omega / 2) = a.(b x c) / (|a||b||c| + (a.b)|c| + (b.c)|a| + (c.a)|b|).
double SolidAngle(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c)
{
  const double la = a.norm(), lb = b.norm(), lc = c.norm();
  const double numerator = a.dot(b.cross(c));
  const double denominator = la * lb * lc + a.dot(b) * lc + b.dot(c) * la + c.dot(a) * lb;
  return 2.0 * std::atan2(numerator, denominator);
}

double SquaredDistanceToBox(
  const Eigen::Vector3d& p, const Eigen::Vector3d& lower, const Eigen::Vector3d& upper)
{
  return (lower - p).cwiseMax(p - upper).cwiseMax(0.0).squaredNorm();
}

/// Net directed edges after cancelling each edge against its opposite: (a, b) and (b, a) meet
/// inside the patch; what is left is the patch boundary (with multiplicity at non-manifold
/// edges).
std::vector<std::array<int, 2>> CancelEdges(const std::vector<std::array<int, 2>>& edges)
{
  // Key each edge by (min, max) in 64 bits and its orientation (+1 / -1), sort, sum per key.
  std::vector<std::pair<std::uint64_t, int>> keyed;
  keyed.reserve(edges.size());
  for (const auto& e : edges)
  {
    keyed.emplace_back(UndirectedEdgeKey(e[0], e[1]), e[0] < e[1] ? 1 : -1);
  }
  std::sort(keyed.begin(), keyed.end());
  std::vector<std::array<int, 2>> boundary;
  for (std::size_t i = 0; i < keyed.size();)
  {
    std::size_t j = i;
    int sum = 0;
    for (; j < keyed.size() && keyed[j].first == keyed[i].first; ++j)
    {
      sum += keyed[j].second;
    }
    const int low = static_cast<int>(keyed[i].first >> 32);
    const int high = static_cast<int>(keyed[i].first & 0xffffffffu);
    for (int m = 0; m < std::abs(sum); ++m)
    {
      boundary.push_back(
        sum > 0 ? std::array<int, 2>{ low, high } : std::array<int, 2>{ high, low });
    }
    i = j;
  }
  return boundary;
}

/// CancelEdges of the two lists together, for two lists that CancelEdges made: each is in
/// increasing key order (an edge repeated only with one orientation), so one merge walk gives the
/// keys in the order the sort of their union would, and the same net edges.
std::vector<std::array<int, 2>> CancelSortedEdges(
  const std::vector<std::array<int, 2>>& first, const std::vector<std::array<int, 2>>& second)
{
  std::vector<std::array<int, 2>> boundary;
  boundary.reserve(first.size() + second.size());
  std::size_t i = 0, j = 0;
  auto keyOf = [](const std::array<int, 2>& e) { return UndirectedEdgeKey(e[0], e[1]); };
  while (i < first.size() || j < second.size())
  {
    const std::uint64_t key =
      j == second.size() || (i < first.size() && keyOf(first[i]) <= keyOf(second[j]))
      ? keyOf(first[i])
      : keyOf(second[j]);
    int sum = 0;
    for (; i < first.size() && keyOf(first[i]) == key; ++i)
    {
      sum += first[i][0] < first[i][1] ? 1 : -1;
    }
    for (; j < second.size() && keyOf(second[j]) == key; ++j)
    {
      sum += second[j][0] < second[j][1] ? 1 : -1;
    }
    const int low = static_cast<int>(key >> 32);
    const int high = static_cast<int>(key & 0xffffffffu);
    for (int m = 0; m < std::abs(sum); ++m)
    {
      boundary.push_back(
        sum > 0 ? std::array<int, 2>{ low, high } : std::array<int, 2>{ high, low });
    }
  }
  return boundary;
}

} // namespace

InsideMeshTester::InsideMeshTester(const TriangleMesh& mesh, const ParallelFor& parallelFor)
  : Points(mesh.GetPoints())
  , Triangles(mesh.GetTriangles())
{
  if (this->Triangles.empty())
  {
    return;
  }
  this->Margin = 1e-12 * std::max(mesh.GetBoundingBoxDiagonal(), 1.0);
  std::vector<Eigen::Vector3d> centroids(this->Triangles.size());
  for (std::size_t t = 0; t < this->Triangles.size(); ++t)
  {
    const auto& tri = this->Triangles[t];
    centroids[t] = (this->Points[tri[0]] + this->Points[tri[1]] + this->Points[tri[2]]) / 3.0;
  }
  const int count = static_cast<int>(this->Triangles.size());
  std::vector<std::pair<int, int>> counts;
  this->Nodes.resize(CountNodes(count, counts));
  this->Order.resize(this->Triangles.size());
  std::iota(this->Order.begin(), this->Order.end(), 0);
  // The top levels split the whole range on this thread; their 2^JobDepth subtrees are jobs.
  constexpr int JobDepth = 4;
  std::vector<Subtree> jobs;
  this->Build(0, count, 0, centroids, 0, JobDepth, &jobs, counts);
  RunParallelFor(parallelFor, static_cast<std::int64_t>(jobs.size()),
    [&](std::int64_t first, std::int64_t last)
    {
      std::vector<std::pair<int, int>> jobCounts = counts;
      for (std::int64_t j = first; j < last; ++j)
      {
        Subtree& job = jobs[j];
        this->Build(job.Begin, job.End, job.Index, centroids, 0, -1, nullptr, jobCounts);
      }
    });
  this->UniteTopBounds(0, 0, JobDepth);
  std::vector<Eigen::Vector3d>().swap(centroids);
  std::vector<std::array<int, 3>> ordered(this->Triangles.size());
  for (std::size_t i = 0; i < ordered.size(); ++i)
  {
    ordered[i] = this->Triangles[this->Order[i]];
  }
  this->Triangles.swap(ordered);
  std::vector<int>().swap(this->Order);

  // Boundaries bottom-up: each job's subtree on its own, then the top levels from theirs.
  RunParallelFor(parallelFor, static_cast<std::int64_t>(jobs.size()),
    [&](std::int64_t first, std::int64_t last)
    {
      for (std::int64_t j = first; j < last; ++j)
      {
        jobs[j].Boundary =
          this->ComputeBoundary(jobs[j].Index, jobs[j].Kept, 0, -1, nullptr, nullptr);
      }
    });
  std::size_t keptEdges = 0;
  for (const Subtree& job : jobs)
  {
    keptEdges += job.Kept.size();
  }
  this->BoundaryEdges.reserve(keptEdges);
  for (Subtree& job : jobs)
  {
    const int offset = static_cast<int>(this->BoundaryEdges.size());
    const int end = job.Index + CountNodes(job.End - job.Begin, counts);
    for (int index = job.Index; index < end; ++index)
    {
      Node& node = this->Nodes[index];
      node.EdgeBegin += node.UseBoundary ? offset : 0;
      node.EdgeEnd += node.UseBoundary ? offset : 0;
    }
    this->BoundaryEdges.insert(this->BoundaryEdges.end(), job.Kept.begin(), job.Kept.end());
    std::vector<Edge>().swap(job.Kept);
  }
  std::size_t nextJob = 0;
  this->ComputeBoundary(0, this->BoundaryEdges, 0, JobDepth, &jobs, &nextJob);
}

int InsideMeshTester::CountNodes(int count, std::vector<std::pair<int, int>>& counts)
{
  if (count <= LeafSize)
  {
    return 1;
  }
  for (const std::pair<int, int>& known : counts)
  {
    if (known.first == count)
    {
      return known.second;
    }
  }
  const int nodes = 1 + CountNodes(count / 2, counts) + CountNodes(count - count / 2, counts);
  counts.emplace_back(count, nodes);
  return nodes;
}

void InsideMeshTester::Build(int begin, int end, int index,
  const std::vector<Eigen::Vector3d>& centroids, int depth, int jobDepth,
  std::vector<Subtree>* jobs, std::vector<std::pair<int, int>>& counts)
{
  if (depth == jobDepth)
  {
    Subtree job;
    job.Begin = begin;
    job.End = end;
    job.Index = index;
    jobs->push_back(std::move(job));
    return;
  }
  // Works on the permutation Order[begin, end); Triangles are reordered once at the end.
  Node& node = this->Nodes[index];
  node.TriangleBegin = begin;
  node.TriangleEnd = end;
  if (end - begin <= LeafSize)
  {
    node.Lower = Eigen::Vector3d::Constant(Infinity);
    node.Upper = Eigen::Vector3d::Constant(-Infinity);
    for (int i = begin; i < end; ++i)
    {
      for (int v : this->Triangles[this->Order[i]])
      {
        node.Lower = node.Lower.cwiseMin(this->Points[v]);
        node.Upper = node.Upper.cwiseMax(this->Points[v]);
      }
    }
    return;
  }
  // An inner node's box is its children's (set once they are built, UniteChildBounds): the same
  // minima and maxima without reading every triangle's corners again at each level.
  Eigen::Vector3d centroidLower = Eigen::Vector3d::Constant(Infinity);
  Eigen::Vector3d centroidUpper = Eigen::Vector3d::Constant(-Infinity);
  for (int i = begin; i < end; ++i)
  {
    const Eigen::Vector3d& centroid = centroids[this->Order[i]];
    centroidLower = centroidLower.cwiseMin(centroid);
    centroidUpper = centroidUpper.cwiseMax(centroid);
  }
  // Median split of the centroids along their longest extent (ties by index: deterministic).
  Eigen::Index axis = 0;
  (centroidUpper - centroidLower).maxCoeff(&axis);
  const int middle = (begin + end) / 2;
  std::nth_element(this->Order.begin() + begin, this->Order.begin() + middle,
    this->Order.begin() + end,
    [&](int a, int b)
    {
      return centroids[a](axis) < centroids[b](axis) ||
        (centroids[a](axis) == centroids[b](axis) && a < b);
    });
  node.Children[0] = index + 1;
  node.Children[1] = index + 1 + CountNodes(middle - begin, counts);
  this->Build(begin, middle, node.Children[0], centroids, depth + 1, jobDepth, jobs, counts);
  this->Build(middle, end, node.Children[1], centroids, depth + 1, jobDepth, jobs, counts);
  if (jobDepth < 0) // above the jobs' depth, the children are not built yet: UniteTopBounds
  {
    this->UniteChildBounds(node);
  }
}

void InsideMeshTester::UniteChildBounds(Node& node)
{
  const Node& left = this->Nodes[node.Children[0]];
  const Node& right = this->Nodes[node.Children[1]];
  node.Lower = left.Lower.cwiseMin(right.Lower);
  node.Upper = left.Upper.cwiseMax(right.Upper);
}

void InsideMeshTester::UniteTopBounds(int index, int depth, int jobDepth)
{
  Node& node = this->Nodes[index];
  if (depth == jobDepth || node.Children[0] < 0)
  {
    return;
  }
  this->UniteTopBounds(node.Children[0], depth + 1, jobDepth);
  this->UniteTopBounds(node.Children[1], depth + 1, jobDepth);
  this->UniteChildBounds(node);
}

std::vector<InsideMeshTester::Edge> InsideMeshTester::ComputeBoundary(int index,
  std::vector<Edge>& kept, int depth, int jobDepth, std::vector<Subtree>* jobs,
  std::size_t* nextJob)
{
  if (depth == jobDepth)
  {
    return std::move((*jobs)[(*nextJob)++].Boundary);
  }
  std::vector<Edge> boundary;
  const Node& node = this->Nodes[index];
  if (node.Children[0] < 0)
  {
    std::vector<Edge> edges;
    edges.reserve(3 * static_cast<std::size_t>(node.TriangleEnd - node.TriangleBegin));
    for (int t = node.TriangleBegin; t < node.TriangleEnd; ++t)
    {
      const auto& tri = this->Triangles[t];
      edges.push_back({ tri[0], tri[1] });
      edges.push_back({ tri[1], tri[2] });
      edges.push_back({ tri[2], tri[0] });
    }
    boundary = CancelEdges(edges);
  }
  else
  {
    // The children's boundaries are CancelEdges' own output: merged, not sorted again.
    const int left = node.Children[0], right = node.Children[1];
    const std::vector<Edge> first =
      this->ComputeBoundary(left, kept, depth + 1, jobDepth, jobs, nextJob);
    const std::vector<Edge> second =
      this->ComputeBoundary(right, kept, depth + 1, jobDepth, jobs, nextJob);
    boundary = CancelSortedEdges(first, second);
  }
  // Kept only where the fan is cheaper than the triangles themselves.
  Node& stored = this->Nodes[index];
  const std::size_t triangles = stored.TriangleEnd - stored.TriangleBegin;
  if (boundary.size() < triangles)
  {
    stored.UseBoundary = true;
    stored.EdgeBegin = static_cast<int>(kept.size());
    kept.insert(kept.end(), boundary.begin(), boundary.end());
    stored.EdgeEnd = static_cast<int>(kept.size());
  }
  return boundary;
}

double InsideMeshTester::SumTriangles(const Eigen::Vector3d& point, int begin, int end) const
{
  double sum = 0.0;
  for (int t = begin; t < end; ++t)
  {
    const auto& tri = this->Triangles[t];
    sum += SolidAngle(
      this->Points[tri[0]] - point, this->Points[tri[1]] - point, this->Points[tri[2]] - point);
  }
  return sum;
}

double InsideMeshTester::SumBoundaryFan(const Eigen::Vector3d& point, const Node& node) const
{
  // Fan (center, a, b) over each boundary edge: same boundary as the patch, inside the box.
  const Eigen::Vector3d center = 0.5 * (node.Lower + node.Upper) - point;
  double sum = 0.0;
  for (int e = node.EdgeBegin; e < node.EdgeEnd; ++e)
  {
    const auto& edge = this->BoundaryEdges[e];
    sum += SolidAngle(center, this->Points[edge[0]] - point, this->Points[edge[1]] - point);
  }
  return sum;
}

double InsideMeshTester::ComputeWindingNumber(const Eigen::Vector3d& point) const
{
  if (this->Nodes.empty())
  {
    return 0.0;
  }
  double sum = 0.0;
  int stack[128];
  int top = 0;
  stack[top++] = 0;
  while (top > 0)
  {
    const Node& node = this->Nodes[stack[--top]];
    const bool outside = (point.array() < node.Lower.array() - this->Margin).any() ||
      (point.array() > node.Upper.array() + this->Margin).any();
    if (outside)
    {
      sum += node.UseBoundary ? this->SumBoundaryFan(point, node)
                              : this->SumTriangles(point, node.TriangleBegin, node.TriangleEnd);
    }
    else if (node.Children[0] < 0)
    {
      sum += this->SumTriangles(point, node.TriangleBegin, node.TriangleEnd);
    }
    else
    {
      stack[top++] = node.Children[0];
      stack[top++] = node.Children[1];
    }
  }
  return sum / FourPi;
}

double InsideMeshTester::ComputeWindingNumberBruteForce(const Eigen::Vector3d& point) const
{
  return this->SumTriangles(point, 0, static_cast<int>(this->Triangles.size())) / FourPi;
}

std::vector<double> InsideMeshTester::ComputeWindingNumbers(
  const std::vector<Eigen::Vector3d>& points, const ParallelFor& parallelFor) const
{
  std::vector<double> numbers(points.size());
  RunParallelFor(parallelFor, static_cast<std::int64_t>(points.size()),
    [&](std::int64_t begin, std::int64_t end)
    {
      for (std::int64_t i = begin; i < end; ++i)
      {
        numbers[i] = this->ComputeWindingNumber(points[i]);
      }
    });
  return numbers;
}

double InsideMeshTester::ComputeDistance(
  const Eigen::Vector3d& point, Eigen::Vector3d* closest) const
{
  if (this->Nodes.empty())
  {
    return Infinity;
  }
  double best = Infinity;
  Eigen::Vector3d bestPoint = point;
  int stack[128];
  int top = 0;
  stack[top++] = 0;
  while (top > 0)
  {
    const Node& node = this->Nodes[stack[--top]];
    if (SquaredDistanceToBox(point, node.Lower, node.Upper) >= best)
    {
      continue;
    }
    if (node.Children[0] < 0)
    {
      for (int t = node.TriangleBegin; t < node.TriangleEnd; ++t)
      {
        const auto& tri = this->Triangles[t];
        const Eigen::Vector3d candidate = ComputeClosestPointOnTriangle(
          point, this->Points[tri[0]], this->Points[tri[1]], this->Points[tri[2]]);
        const double distance = (candidate - point).squaredNorm();
        if (distance < best)
        {
          best = distance;
          bestPoint = candidate;
        }
      }
      continue;
    }
    // Visit the nearer child first (pushed last) so that pruning bites early.
    const Node& a = this->Nodes[node.Children[0]];
    const Node& b = this->Nodes[node.Children[1]];
    const bool aFirst = SquaredDistanceToBox(point, a.Lower, a.Upper) <=
      SquaredDistanceToBox(point, b.Lower, b.Upper);
    stack[top++] = aFirst ? node.Children[1] : node.Children[0];
    stack[top++] = aFirst ? node.Children[0] : node.Children[1];
  }
  if (closest)
  {
    *closest = bestPoint;
  }
  return std::sqrt(best);
}

MovePointInsideResult MovePointInside(const InsideMeshTester& tester, const Eigen::Vector3d& point,
  const std::vector<int>& ringVertexIds, const MovePointInsideParameters& parameters,
  const Eigen::Vector3d* hint)
{
  MovePointInsideResult result;
  result.Point = point;
  const std::vector<Eigen::Vector3d>& meshPoints = tester.GetPoints();
  std::vector<Eigen::Vector3d> ring;
  for (int id : ringVertexIds)
  {
    if (id >= 0 && id < static_cast<int>(meshPoints.size()))
    {
      ring.push_back(meshPoints[id]);
    }
  }
  if (ring.size() < 3)
  {
    return result;
  }
  // Ring plane: centroid and least-variance axis.
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d& v : ring)
  {
    centroid += v;
  }
  centroid /= static_cast<double>(ring.size());
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  double meanRadius = 0.0, maximumRadius = 0.0;
  for (const Eigen::Vector3d& v : ring)
  {
    covariance.noalias() += (v - centroid) * (v - centroid).transpose();
    meanRadius += (v - centroid).norm();
    maximumRadius = std::max(maximumRadius, (v - centroid).norm());
  }
  meanRadius /= static_cast<double>(ring.size());
  if (!(maximumRadius > 0.0))
  {
    return result;
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(covariance);
  const Eigen::Vector3d normal = eigen.eigenvectors().col(0);
  const Eigen::Vector3d axisU = eigen.eigenvectors().col(2);
  const Eigen::Vector3d axisV = normal.cross(axisU);
  auto project = [&](const Eigen::Vector3d& p) -> Eigen::Vector3d
  { return p - (p - centroid).dot(normal) * normal; };

  // Score: depth (distance to the surface) of inside points, -1 outside.
  auto score = [&](const Eigen::Vector3d& q, double& winding) -> double
  {
    winding = tester.ComputeWindingNumber(q);
    return winding > 0.5 ? tester.ComputeDistance(q) : -1.0;
  };

  double winding = 0.0;
  const double inputDepth = score(point, winding);
  if (inputDepth >= parameters.MinimumRelativeDepth * meanRadius)
  {
    result.Success = true;
    result.Depth = inputDepth;
    result.WindingNumber = winding;
    return result;
  }

  // What a move is worth: the depth it reaches less MoveCost times its length. Where the depth
  // grows as fast as the move (towards the axis of a round section, across the thickness of a
  // flat one) a point goes all the way; along the ridge of a flat section (a wing's chord, where
  // the depth hardly changes) it stays. Climbing to the deepest ball instead sent successive
  // centers of a thin wing to wherever each section happened to be thickest, a zigzag along
  // the chord.
  const double cost = std::max(0.0, parameters.MoveCost);
  Eigen::Vector3d best = point;
  double bestDepth = inputDepth;
  double bestWinding = winding;
  Eigen::Vector3d anchor = point;
  auto worthOf = [&](const Eigen::Vector3d& q, double depth)
  { return depth - cost * (q - anchor).norm(); };
  if (!(inputDepth > 0.0))
  {
    // Outside: start from the in-plane candidate (on the rays from the projected point and from
    // the centroid to each projected ring vertex) of best worth, measured from the point, or
    // with a `hint` (the previous point of a polyline) from the hint: successive centers round a
    // cavity (an open mouth whose jaws are about as thick) then stay on the hint's side.
    std::vector<Eigen::Vector3d> candidates;
    const Eigen::Vector3d origins[2] = { project(point), centroid };
    const int samples = std::max(1, parameters.SamplesPerRay);
    const std::size_t rays =
      std::min<std::size_t>(ring.size(), std::max(1, parameters.MaximumNumberOfRays));
    candidates.push_back(origins[0]);
    candidates.push_back(origins[1]);
    for (std::size_t r = 0; r < rays; ++r)
    {
      const Eigen::Vector3d target = project(ring[r * ring.size() / rays]);
      for (const Eigen::Vector3d& origin : origins)
      {
        for (int s = 1; s <= samples; ++s)
        {
          candidates.push_back(
            origin + (static_cast<double>(s) / (samples + 1)) * (target - origin));
        }
      }
    }
    anchor = hint ? project(*hint) : origins[0];
    double bestWorth = -Infinity;
    for (const Eigen::Vector3d& candidate : candidates)
    {
      double w = 0.0;
      const double depth = score(candidate, w);
      const double worth = worthOf(candidate, depth);
      if (depth > 0.0 && worth > bestWorth)
      {
        bestWorth = worth;
        best = candidate;
        bestDepth = depth;
        bestWinding = w;
      }
    }
    if (!(bestDepth > 0.0))
    {
      return result;
    }
  }
  // Pattern search in the plane for the best worth: 8 directions, halve the step when none
  // improves.
  double bestWorth = worthOf(best, bestDepth);
  double step = 0.25 * meanRadius;
  const double minimumStep = parameters.RelativeTolerance * meanRadius;
  const double directions[8][2] = { { 1, 0 }, { -1, 0 }, { 0, 1 }, { 0, -1 }, { 0.7071, 0.7071 },
    { -0.7071, 0.7071 }, { 0.7071, -0.7071 }, { -0.7071, -0.7071 } };
  while (step > minimumStep)
  {
    bool improved = false;
    for (const auto& d : directions)
    {
      const Eigen::Vector3d q = best + step * (d[0] * axisU + d[1] * axisV);
      if ((q - centroid).norm() > maximumRadius)
      {
        continue; // stay within the ring: another part of the mesh may be in the same plane
      }
      double w = 0.0;
      const double depth = score(q, w);
      const double worth = depth > 0.0 ? worthOf(q, depth) : -Infinity;
      if (worth > bestWorth)
      {
        bestWorth = worth;
        bestDepth = depth;
        best = q;
        bestWinding = w;
        improved = true;
      }
    }
    if (!improved)
    {
      step *= 0.5;
    }
  }
  result.Success = true;
  result.Moved = (best - point).norm() > 0.0;
  result.Point = best;
  result.Depth = bestDepth;
  result.WindingNumber = bestWinding;
  return result;
}

bool PushPointInside(const InsideMeshTester& tester, Eigen::Vector3d& point, double depth)
{
  Eigen::Vector3d closest;
  const double distance = tester.ComputeDistance(point, &closest);
  if (!std::isfinite(distance) || !(distance > 0.0) || !(depth > 0.0))
  {
    return false;
  }
  const Eigen::Vector3d inward = (closest - point) / distance;
  // The deepest point of the inward segment [closest, closest + depth * inward]: the distance to
  // the surface grows from the surface point up to the middle of the part, then falls, so a
  // ternary search finds it. On a tube of radius r with depth r that is the axis; across a part
  // thinner than 2 depth it is the middle of its thickness, where a push by the whole depth
  // went through the part and out of its far side.
  auto depthAt = [&](double t) { return tester.ComputeDistance(closest + t * inward); };
  double lower = 0.0;
  double upper = depth;
  for (int iteration = 0; iteration < 64 && upper - lower > 1e-3 * depth; ++iteration)
  {
    const double first = lower + (upper - lower) / 3.0;
    const double second = upper - (upper - lower) / 3.0;
    if (depthAt(first) < depthAt(second))
    {
      lower = first;
    }
    else
    {
      upper = second;
    }
  }
  for (double d = 0.5 * (lower + upper); d > 1e-3 * depth; d *= 0.5)
  {
    const Eigen::Vector3d candidate = closest + d * inward;
    if (tester.IsInside(candidate))
    {
      point = candidate;
      return true;
    }
  }
  return false;
}

bool SlidePointInside(const InsideMeshTester& tester, Eigen::Vector3d& point,
  const Eigen::Vector3d& towards, double minimumDepth, double maximumFraction)
{
  constexpr int Steps = 32;
  const Eigen::Vector3d step = (towards - point) / static_cast<double>(Steps);
  const int maximumSteps =
    static_cast<int>(std::floor(std::clamp(maximumFraction, 0.0, 1.0) * Steps));
  for (int k = 1; k <= maximumSteps; ++k)
  {
    const Eigen::Vector3d candidate = point + static_cast<double>(k) * step;
    if (tester.IsInside(candidate) && tester.ComputeDistance(candidate) >= minimumDepth)
    {
      point = candidate;
      return true;
    }
  }
  return false;
}

} // namespace meshskeleton
