// SPDX-License-Identifier: BSD-3-Clause
#include "MeshSimplification.h"

#include "DisjointSets.h"
#include "EdgeGraphDijkstra.h"
#include "MeshTopology.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cstdint>
#include <meshoptimizer.h>
#include <unordered_map>

namespace meshskeleton
{

namespace
{

/// The triangles of `indices` (3 per triangle) without the pairs that cover the same three
/// vertices: an edge collapse can fold two triangles onto each other, a fin with no inside.
std::vector<std::array<int, 3>> RemoveCoincidentTriangles(const std::vector<unsigned int>& indices)
{
  auto key = [&indices](std::size_t t)
  {
    std::array<std::uint64_t, 3> corners = { indices[3 * t], indices[3 * t + 1],
      indices[3 * t + 2] };
    std::sort(corners.begin(), corners.end());
    return (corners[0] << 42) | (corners[1] << 21) | corners[2];
  };
  const std::size_t count = indices.size() / 3;
  std::unordered_map<std::uint64_t, int> uses;
  uses.reserve(count);
  for (std::size_t t = 0; t < count; ++t)
  {
    ++uses[key(t)];
  }
  std::vector<std::array<int, 3>> triangles;
  triangles.reserve(count);
  for (std::size_t t = 0; t < count; ++t)
  {
    if (uses[key(t)] == 1)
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
  std::unordered_map<std::uint64_t, std::vector<int>> edgeTriangles;
  edgeTriangles.reserve(3 * triangles.size() / 2);
  for (int t = 0; t < count; ++t)
  {
    for (int k = 0; k < 3; ++k)
    {
      edgeTriangles[UndirectedEdgeKey(triangles[t][k], triangles[t][(k + 1) % 3])].push_back(t);
    }
  }
  DisjointSets<int> pieces(count);
  for (const auto& edge : edgeTriangles)
  {
    if (edge.second.size() == 2)
    {
      pieces.Union(edge.second[0], edge.second[1]);
    }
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
  std::unordered_map<int, int> next;
  for (int vertex = 0; vertex < mesh.GetNumberOfVertices(); ++vertex)
  {
    next.clear();
    for (const int* t = mesh.TrianglesBegin(vertex); t != mesh.TrianglesEnd(vertex); ++t)
    {
      const std::array<int, 3>& corners = mesh.GetTriangle(*t);
      const int k = corners[0] == vertex ? 0 : (corners[1] == vertex ? 1 : 2);
      if (!next.emplace(corners[(k + 1) % 3], corners[(k + 2) % 3]).second)
      {
        return false;
      }
    }
    if (next.empty())
    {
      return false;
    }
    // Walk the link from one neighbor: a single fan comes back after visiting all of them.
    const int first = next.begin()->first;
    int current = first;
    std::size_t steps = 0;
    do
    {
      const auto found = next.find(current);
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

/// True when a triangle of `mesh` has (almost) no area: its corners on one line, which the
/// geodesic solvers' matrices cannot take.
bool HasFlatTriangle(const TriangleMesh& mesh)
{
  // Relative to the squared mean edge length; far below any triangle a collapse means to keep.
  constexpr double FlatRatio = 1e-12;
  const double threshold = FlatRatio * mesh.GetMeanEdgeLength() * mesh.GetMeanEdgeLength();
  for (const std::array<int, 3>& corners : mesh.GetTriangles())
  {
    const Eigen::Vector3d& a = mesh.GetPoint(corners[0]);
    if ((mesh.GetPoint(corners[1]) - a).cross(mesh.GetPoint(corners[2]) - a).norm() <= threshold)
    {
      return true;
    }
  }
  return false;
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
      proxyPoints.push_back(points[v]);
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

  // Each vertex of the mesh goes to the proxy vertex nearest along the mesh's edges: the proxy's
  // vertices are the mesh's own, so one search from all of them finds it.
  proxy.NearestProxyVertex.assign(sourceVertices, -1);
  for (int p = 0; p < proxy.Mesh.GetNumberOfVertices(); ++p)
  {
    proxy.NearestProxyVertex[proxy.NearestMeshVertex[p]] = p;
  }
  std::vector<double> distances(sourceVertices, Infinity);
  EdgeGraphSearch search;
  search.Owner = &proxy.NearestProxyVertex;
  RunEdgeGraphDijkstra(mesh, proxy.NearestMeshVertex, distances, search);
  return true;
}

} // namespace meshskeleton
