// SPDX-License-Identifier: BSD-3-Clause
#include "MeshSimplification.h"

#include "DisjointSets.h"
#include "MeshTopology.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cstdint>
#include <iterator>
#include <meshoptimizer.h>
#include <unordered_map>
#include <utility>

namespace meshskeleton
{

namespace
{

/// The triangles of `indices` (3 per triangle) without the pairs that cover the same three
/// vertices: an edge collapse can fold two triangles onto each other, a fin with no inside.
std::vector<std::array<int, 3>> RemoveCoincidentTriangles(const std::vector<unsigned int>& indices)
{
  const std::size_t count = indices.size() / 3;
  // (sorted corners, triangle), sorted: the triangles on the same three vertices are adjacent.
  std::vector<std::pair<std::uint64_t, std::size_t>> keys(count);
  for (std::size_t t = 0; t < count; ++t)
  {
    std::array<std::uint64_t, 3> corners = { indices[3 * t], indices[3 * t + 1],
      indices[3 * t + 2] };
    std::sort(corners.begin(), corners.end());
    keys[t] = { (corners[0] << 42) | (corners[1] << 21) | corners[2], t };
  }
  std::sort(keys.begin(), keys.end());
  std::vector<char> repeated(count, 0);
  for (std::size_t k = 0; k + 1 < count; ++k)
  {
    if (keys[k].first == keys[k + 1].first)
    {
      repeated[keys[k].second] = repeated[keys[k + 1].second] = 1;
    }
  }
  std::vector<std::array<int, 3>> triangles;
  triangles.reserve(count);
  for (std::size_t t = 0; t < count; ++t)
  {
    if (!repeated[t])
    {
      triangles.push_back({ { static_cast<int>(indices[3 * t]),
        static_cast<int>(indices[3 * t + 1]), static_cast<int>(indices[3 * t + 2]) } });
    }
  }
  return triangles;
}

/// The largest set of `triangles` connected through edges of exactly two triangles: collapses
/// can also close small pockets (a tetrahedron's four faces) onto an edge of the surface, which
/// this leaves out.
std::vector<std::array<int, 3>> KeepLargestManifoldPiece(
  const std::vector<std::array<int, 3>>& triangles)
{
  const int count = static_cast<int>(triangles.size());
  // (edge, triangle) for every side, sorted: the triangles on one edge are adjacent.
  std::vector<std::pair<std::uint64_t, int>> sides;
  sides.reserve(3 * triangles.size());
  for (int t = 0; t < count; ++t)
  {
    for (int k = 0; k < 3; ++k)
    {
      sides.emplace_back(UndirectedEdgeKey(triangles[t][k], triangles[t][(k + 1) % 3]), t);
    }
  }
  std::sort(sides.begin(), sides.end());
  DisjointSets<int> pieces(count);
  for (std::size_t first = 0; first < sides.size();)
  {
    std::size_t end = first + 1;
    while (end < sides.size() && sides[end].first == sides[first].first)
    {
      ++end;
    }
    if (end - first == 2)
    {
      pieces.Union(sides[first].second, sides[first + 1].second);
    }
    first = end;
  }
  std::vector<int> size(count, 0);
  int largest = 0;
  for (int t = 0; t < count; ++t)
  {
    const int root = pieces.Find(t);
    if (++size[root] > size[largest])
    {
      largest = root;
    }
  }
  std::vector<std::array<int, 3>> kept;
  kept.reserve(count);
  for (int t = 0; t < count; ++t)
  {
    if (pieces.Find(t) == largest)
    {
      kept.push_back(triangles[t]);
    }
  }
  return kept;
}

/// True when the triangles around every vertex of `mesh` form one fan closed around it (no two
/// surface sheets meet at a vertex).
bool HasManifoldVertices(const TriangleMesh& mesh)
{
  // (corner after the vertex, corner before it) per triangle around the vertex: a few, so a
  // linear search.
  std::vector<std::pair<int, int>> next;
  auto find = [&next](int from)
  {
    return std::find_if(next.begin(), next.end(),
      [from](const std::pair<int, int>& link) { return link.first == from; });
  };
  for (int vertex = 0; vertex < mesh.GetNumberOfVertices(); ++vertex)
  {
    next.clear();
    for (const int* t = mesh.TrianglesBegin(vertex); t != mesh.TrianglesEnd(vertex); ++t)
    {
      const std::array<int, 3>& corners = mesh.GetTriangle(*t);
      const int k = corners[0] == vertex ? 0 : (corners[1] == vertex ? 1 : 2);
      if (find(corners[(k + 1) % 3]) != next.end())
      {
        return false;
      }
      next.emplace_back(corners[(k + 1) % 3], corners[(k + 2) % 3]);
    }
    if (next.empty())
    {
      return false;
    }
    // Walk the link from one neighbor: a single fan comes back after visiting all of them.
    const int first = next.front().first;
    int current = first;
    std::size_t steps = 0;
    do
    {
      const auto found = find(current);
      if (found == next.end())
      {
        return false;
      }
      current = found->second;
      ++steps;
    } while (current != first && steps <= next.size());
    if (current != first || steps != next.size())
    {
      return false;
    }
  }
  return true;
}

/// Twice the area at or below which a triangle with edges of mean length `meanEdgeLength` is flat
/// (its corners on one line), which the geodesic solvers' matrices cannot take. Relative to the
/// squared mean edge length; far below any triangle a collapse means to keep.
double FlatAreaThreshold(double meanEdgeLength)
{
  constexpr double FlatRatio = 1e-12;
  return FlatRatio * meanEdgeLength * meanEdgeLength;
}

/// FlatAreaThreshold for the surface `triangles` whose vertex `v` lies at `position(v)`: from the
/// mean length of their edges (each interior edge counted from both sides, as often as any other).
template <typename Position>
double FlatAreaThresholdOf(const std::vector<std::array<int, 3>>& triangles, Position&& position)
{
  double lengths = 0.0;
  for (const std::array<int, 3>& c : triangles)
  {
    for (int k = 0; k < 3; ++k)
    {
      lengths += (position(c[k]) - position(c[(k + 1) % 3])).norm();
    }
  }
  return FlatAreaThreshold(lengths / (3.0 * static_cast<double>(triangles.size())));
}

bool IsFlat(
  const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c, double threshold)
{
  return (b - a).cross(c - a).norm() <= threshold;
}

/// True when a triangle of `mesh` is flat (FlatAreaThreshold).
bool HasFlatTriangle(const TriangleMesh& mesh)
{
  const double threshold = FlatAreaThreshold(mesh.GetMeanEdgeLength());
  for (const std::array<int, 3>& corners : mesh.GetTriangles())
  {
    if (IsFlat(mesh.GetPoint(corners[0]), mesh.GetPoint(corners[1]), mesh.GetPoint(corners[2]),
          threshold))
    {
      return true;
    }
  }
  return false;
}

/**
 * Removes the flat triangles that collapses leave in `triangles` (a closed manifold surface on
 * `points`) by flipping their longest edge: the corner opposite it lies on it, so the two
 * triangles that the flip makes with the neighbor across it have the neighbor's orientation and
 * an area, and no vertex moves (the proxy's vertices stay the mesh's own). A flip that would
 * repeat an edge is not done: that triangle stays, and the proxy is refused.
 */
void FlipFlatTriangles(
  std::vector<std::array<int, 3>>& triangles, const std::vector<Eigen::Vector3d>& points)
{
  const int count = static_cast<int>(triangles.size());
  std::unordered_map<std::uint64_t, std::array<int, 2>> edgeTriangles;
  edgeTriangles.reserve(3 * triangles.size() / 2);
  for (int t = 0; t < count; ++t)
  {
    for (int k = 0; k < 3; ++k)
    {
      const int a = triangles[t][k], b = triangles[t][(k + 1) % 3];
      auto inserted = edgeTriangles.emplace(UndirectedEdgeKey(a, b), std::array<int, 2>{ t, -1 });
      if (!inserted.second)
      {
        inserted.first->second[1] = t;
      }
    }
  }
  if (count == 0)
  {
    return;
  }
  const double threshold = FlatAreaThresholdOf(
    triangles, [&points](int v) -> const Eigen::Vector3d& { return points[v]; });
  auto flat = [&](int t)
  {
    const std::array<int, 3>& c = triangles[t];
    return IsFlat(points[c[0]], points[c[1]], points[c[2]], threshold);
  };
  // The triangle across edge (a, b) from t.
  auto across = [&](int t, int a, int b)
  {
    const std::array<int, 2>& pair = edgeTriangles.at(UndirectedEdgeKey(a, b));
    return pair[0] == t ? pair[1] : pair[0];
  };
  auto replace = [&](int a, int b, int from, int to)
  {
    std::array<int, 2>& pair = edgeTriangles.at(UndirectedEdgeKey(a, b));
    pair[pair[0] == from ? 0 : 1] = to;
  };
  // A flip can make its neighbor flat in turn, when that one's far corner is on the line too.
  std::vector<int> pending;
  for (int t = 0; t < count; ++t)
  {
    if (flat(t))
    {
      pending.push_back(t);
    }
  }
  for (std::size_t flips = 0; !pending.empty() && flips < 3 * triangles.size();)
  {
    const int t = pending.back();
    pending.pop_back();
    if (!flat(t))
    {
      continue;
    }
    // (a, b, m): m opposite the longest edge (a, b).
    std::array<int, 3> corners = triangles[t];
    int longest = 0;
    for (int k = 1; k < 3; ++k)
    {
      const double length = (points[corners[k]] - points[corners[(k + 1) % 3]]).squaredNorm();
      if (length > (points[corners[longest]] - points[corners[(longest + 1) % 3]]).squaredNorm())
      {
        longest = k;
      }
    }
    const int a = corners[longest], b = corners[(longest + 1) % 3], m = corners[(longest + 2) % 3];
    const int neighbor = across(t, a, b);
    if (neighbor < 0)
    {
      continue;
    }
    const std::array<int, 3>& other = triangles[neighbor];
    const int d = other[0] != a && other[0] != b
      ? other[0]
      : (other[1] != a && other[1] != b ? other[1] : other[2]);
    if (d == m || edgeTriangles.count(UndirectedEdgeKey(m, d)) != 0)
    {
      continue;
    }
    // The quad a -> d -> b -> m: (a, b, m) and (b, a, d) become (a, d, m) and (d, b, m).
    triangles[t] = { { a, d, m } };
    triangles[neighbor] = { { d, b, m } };
    edgeTriangles.erase(UndirectedEdgeKey(a, b));
    edgeTriangles.emplace(UndirectedEdgeKey(m, d), std::array<int, 2>{ t, neighbor });
    replace(a, d, neighbor, t);
    replace(b, m, t, neighbor);
    ++flips;
    for (const int changed : { t, neighbor })
    {
      if (flat(changed))
      {
        pending.push_back(changed);
      }
    }
  }
}

/**
 * Removes the flat triangles that flips could not (FlipFlatTriangles: the new edge was there
 * already, or the neighbor is on the line too) by collapsing their shortest edge: the corner
 * between the other two goes onto the nearer one, whose position it takes. Done only where the
 * surface stays a manifold (the two ends share no neighbor but the two triangles' far corners)
 * and no triangle around turns over or becomes flat; where neither end can take it, the corner
 * moves instead to the mean of its neighbors, on the same conditions, else one of the two other
 * corners does (nearer first), and the new position goes into `moved`. Each step scans the
 * triangles: they are few.
 */
void CollapseFlatTriangles(std::vector<std::array<int, 3>>& triangles,
  const std::vector<Eigen::Vector3d>& source, std::unordered_map<int, Eigen::Vector3d>& moved)
{
  auto position = [&](int v) -> const Eigen::Vector3d&
  {
    const auto found = moved.find(v);
    return found == moved.end() ? source[v] : found->second;
  };
  if (triangles.empty())
  {
    return;
  }
  const double threshold = FlatAreaThresholdOf(triangles, position);
  auto normal = [&position](const std::array<int, 3>& c)
  { return (position(c[1]) - position(c[0])).cross(position(c[2]) - position(c[0])); };
  // Moves `from` onto `to` (an edge of the surface); false, with nothing changed, when invalid.
  auto collapse = [&](int from, int to)
  {
    std::vector<int> fromNeighbors, toNeighbors;
    int shared = 0;
    for (const std::array<int, 3>& c : triangles)
    {
      const bool hasFrom = c[0] == from || c[1] == from || c[2] == from;
      const bool hasTo = c[0] == to || c[1] == to || c[2] == to;
      shared += hasFrom && hasTo ? 1 : 0;
      for (const int v : c)
      {
        if (hasFrom && v != from)
        {
          fromNeighbors.push_back(v);
        }
        if (hasTo && v != to)
        {
          toNeighbors.push_back(v);
        }
      }
    }
    std::sort(fromNeighbors.begin(), fromNeighbors.end());
    fromNeighbors.erase(
      std::unique(fromNeighbors.begin(), fromNeighbors.end()), fromNeighbors.end());
    std::sort(toNeighbors.begin(), toNeighbors.end());
    toNeighbors.erase(std::unique(toNeighbors.begin(), toNeighbors.end()), toNeighbors.end());
    std::vector<int> common;
    std::set_intersection(fromNeighbors.begin(), fromNeighbors.end(), toNeighbors.begin(),
      toNeighbors.end(), std::back_inserter(common));
    if (shared != 2 || common.size() != 2)
    {
      return false;
    }
    std::vector<std::size_t> moved;
    for (std::size_t t = 0; t < triangles.size(); ++t)
    {
      std::array<int, 3> c = triangles[t];
      const bool hasTo = c[0] == to || c[1] == to || c[2] == to;
      for (int& v : c)
      {
        if (v == from && !hasTo)
        {
          v = to;
          // A triangle that was flat has no orientation to keep.
          const std::array<int, 3>& before = triangles[t];
          if (IsFlat(position(c[0]), position(c[1]), position(c[2]), threshold) ||
            (!IsFlat(position(before[0]), position(before[1]), position(before[2]), threshold) &&
              normal(c).dot(normal(before)) <= 0.0))
          {
            return false;
          }
          moved.push_back(t);
        }
      }
    }
    for (const std::size_t t : moved)
    {
      for (int& v : triangles[t])
      {
        v = v == from ? to : v;
      }
    }
    triangles.erase(std::remove_if(triangles.begin(), triangles.end(),
                      [from](const std::array<int, 3>& c)
                      { return c[0] == from || c[1] == from || c[2] == from; }),
      triangles.end());
    return true;
  };
  // Moves `vertex` to the mean of its neighbors; false, with nothing changed, when invalid.
  auto relax = [&](int vertex)
  {
    if (moved.count(vertex) != 0)
    {
      return false;
    }
    std::vector<std::size_t> around;
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    for (std::size_t t = 0; t < triangles.size(); ++t)
    {
      const std::array<int, 3>& c = triangles[t];
      for (int k = 0; k < 3; ++k)
      {
        if (c[k] == vertex)
        {
          around.push_back(t);
          sum += position(c[(k + 1) % 3]);
        }
      }
    }
    if (around.empty())
    {
      return false;
    }
    std::vector<Eigen::Vector3d> before;
    for (const std::size_t t : around)
    {
      before.push_back(normal(triangles[t]));
    }
    moved[vertex] = sum / static_cast<double>(around.size());
    for (std::size_t k = 0; k < around.size(); ++k)
    {
      const std::array<int, 3>& c = triangles[around[k]];
      if (IsFlat(position(c[0]), position(c[1]), position(c[2]), threshold) ||
        (before[k].norm() > threshold && normal(c).dot(before[k]) <= 0.0))
      {
        moved.erase(vertex);
        return false;
      }
    }
    return true;
  };
  for (bool changed = true; changed;)
  {
    changed = false;
    for (std::size_t t = 0; t < triangles.size() && !changed; ++t)
    {
      const std::array<int, 3> c = triangles[t];
      if (!IsFlat(position(c[0]), position(c[1]), position(c[2]), threshold))
      {
        continue;
      }
      // m: the corner opposite the longest edge, between the other two.
      int m = 0;
      double longest = -1.0;
      for (int k = 0; k < 3; ++k)
      {
        const double length = (position(c[(k + 1) % 3]) - position(c[(k + 2) % 3])).squaredNorm();
        if (length > longest)
        {
          longest = length;
          m = k;
        }
      }
      const int middle = c[m], first = c[(m + 1) % 3], second = c[(m + 2) % 3];
      const bool firstNearer = (position(first) - position(middle)).squaredNorm() <=
        (position(second) - position(middle)).squaredNorm();
      const int nearer = firstNearer ? first : second, farther = firstNearer ? second : first;
      // The ends move last: when the middle can neither go onto an end (a three-edge cycle
      // through them that is not a triangle) nor off the line, an end can still leave it.
      changed = collapse(middle, nearer) || collapse(middle, farther) || relax(middle) ||
        relax(nearer) || relax(farther);
    }
  }
}

} // namespace

bool MakeMeshProxy(
  const TriangleMesh& mesh, int numberOfVertices, MeshProxy& proxy, std::string& reason)
{
  const int sourceVertices = mesh.GetNumberOfVertices();
  const std::vector<Eigen::Vector3d>& points = mesh.GetPoints();
  std::vector<float> positions(3 * static_cast<std::size_t>(sourceVertices));
  for (int v = 0; v < sourceVertices; ++v)
  {
    for (int axis = 0; axis < 3; ++axis)
    {
      positions[3 * static_cast<std::size_t>(v) + axis] = static_cast<float>(points[v][axis]);
    }
  }
  std::vector<unsigned int> indices;
  indices.reserve(3 * static_cast<std::size_t>(mesh.GetNumberOfTriangles()));
  for (const std::array<int, 3>& triangle : mesh.GetTriangles())
  {
    indices.insert(indices.end(), triangle.begin(), triangle.end());
  }
  // A closed surface has about two triangles per vertex. The error bound 1 (the whole extent)
  // leaves the count alone to stop the collapses.
  const std::size_t targetIndices = 6 * static_cast<std::size_t>(numberOfVertices);
  std::vector<unsigned int> simplified(indices.size());
  simplified.resize(meshopt_simplify(simplified.data(), indices.data(), indices.size(),
    positions.data(), positions.size() / 3, 3 * sizeof(float), targetIndices, 1.0f));
  positions = std::vector<float>();
  indices = std::vector<unsigned int>();

  // Keep the vertices the triangles use, numbered in the source's order.
  std::vector<std::array<int, 3>> triangles =
    KeepLargestManifoldPiece(RemoveCoincidentTriangles(simplified));
  FlipFlatTriangles(triangles, points);
  std::unordered_map<int, Eigen::Vector3d> moved;
  CollapseFlatTriangles(triangles, points, moved);
  std::vector<int> proxyIndex(sourceVertices, -1);
  for (const std::array<int, 3>& triangle : triangles)
  {
    for (int corner : triangle)
    {
      proxyIndex[corner] = 0;
    }
  }
  proxy.NearestMeshVertex.clear();
  std::vector<Eigen::Vector3d> proxyPoints;
  for (int v = 0; v < sourceVertices; ++v)
  {
    if (proxyIndex[v] == 0)
    {
      proxyIndex[v] = static_cast<int>(proxyPoints.size());
      const auto relaxed = moved.find(v);
      proxyPoints.push_back(relaxed == moved.end() ? points[v] : relaxed->second);
      proxy.NearestMeshVertex.push_back(v);
    }
  }
  for (std::array<int, 3>& triangle : triangles)
  {
    for (int& corner : triangle)
    {
      corner = proxyIndex[corner];
    }
  }
  proxy.Mesh = TriangleMesh(std::move(proxyPoints), std::move(triangles));

  // A closed manifold surface has E = 3F / 2, so chi = V - F / 2.
  const long long sourceEuler = sourceVertices - mesh.GetNumberOfTriangles() / 2;
  const MeshTopology topology = AnalyzeMeshTopology(proxy.Mesh);
  std::string defect;
  if (topology.NumberOfComponents != 1)
  {
    defect = std::to_string(topology.NumberOfComponents) + " components";
  }
  else if (topology.NumberOfBoundaryLoops != 0 || topology.NumberOfNonManifoldEdges != 0 ||
    topology.NumberOfInconsistentEdges != 0)
  {
    defect = "open, non-manifold or inconsistently wound edges";
  }
  else if (topology.EulerCharacteristic != sourceEuler)
  {
    defect = "Euler characteristic " + std::to_string(topology.EulerCharacteristic) +
      " instead of " + std::to_string(sourceEuler);
  }
  else if (!HasManifoldVertices(proxy.Mesh))
  {
    defect = "a vertex where two sheets meet";
  }
  else if (HasFlatTriangle(proxy.Mesh))
  {
    defect = "a triangle without area";
  }
  if (!defect.empty())
  {
    reason = "its simplification to " + std::to_string(proxy.Mesh.GetNumberOfVertices()) +
      " vertices is not one closed manifold surface of its genus (" + defect + ")";
    return false;
  }

  return true;
}

} // namespace meshskeleton
