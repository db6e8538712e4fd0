// SPDX-License-Identifier: BSD-3-Clause
#include "MeshTopology.h"

#include "DisjointSets.h"
#include "MeshComponents.h"

namespace meshskeleton
{

namespace
{

/// The components of FindMeshComponents, with each vertex that no triangle uses numbered as a
/// component of its own in its place in the vertex order (it is one in the prepared mesh).
void NumberComponents(const TriangleMesh& mesh, MeshTopology& topology)
{
  const MeshComponents components = FindMeshComponents(mesh);
  std::vector<int> numberOfComponent(components.Vertices.size(), -1);
  topology.ComponentOfVertex.resize(mesh.GetNumberOfVertices());
  for (int vertex = 0; vertex < mesh.GetNumberOfVertices(); ++vertex)
  {
    const int component = components.ComponentOfVertex[vertex];
    if (component >= 0 && numberOfComponent[component] < 0)
    {
      numberOfComponent[component] = topology.NumberOfComponents++;
    }
    topology.ComponentOfVertex[vertex] =
      component >= 0 ? numberOfComponent[component] : topology.NumberOfComponents++;
  }
}

/// Counts the edges by their number of triangles, from the adjacency of `mesh`: each edge
/// {vertex, neighbor > vertex} once, with the triangles of `vertex` that cross it from `vertex`
/// to `neighbor` (forward) or back. Boundary edges are joined into loops.
void ClassifyEdges(const TriangleMesh& mesh, MeshTopology& topology)
{
  DisjointSets<int> boundary(mesh.GetNumberOfVertices());
  std::vector<int> boundaryEdges(mesh.GetNumberOfVertices(), 0);
  for (int vertex = 0; vertex < mesh.GetNumberOfVertices(); ++vertex)
  {
    for (const int* neighbor = mesh.NeighborsBegin(vertex); neighbor != mesh.NeighborsEnd(vertex);
         ++neighbor)
    {
      if (*neighbor < vertex)
      {
        continue;
      }
      int forward = 0;
      int backward = 0;
      for (const int* t = mesh.TrianglesBegin(vertex); t != mesh.TrianglesEnd(vertex); ++t)
      {
        const std::array<int, 3>& triangle = mesh.GetTriangle(*t);
        const int corner = triangle[0] == vertex ? 0 : triangle[1] == vertex ? 1 : 2;
        forward += triangle[(corner + 1) % 3] == *neighbor ? 1 : 0;
        backward += triangle[(corner + 2) % 3] == *neighbor ? 1 : 0;
      }
      ++topology.NumberOfEdges;
      const int incidence = forward + backward;
      if (incidence == 1)
      {
        boundary.Union(vertex, *neighbor);
        ++boundaryEdges[vertex];
        ++boundaryEdges[*neighbor];
      }
      else if (incidence == 2)
      {
        topology.NumberOfInconsistentEdges += forward == 1 ? 0 : 1;
      }
      else
      {
        ++topology.NumberOfNonManifoldEdges;
      }
    }
  }
  topology.ComponentIsOpen.assign(topology.NumberOfComponents, 0);
  for (int vertex = 0; vertex < mesh.GetNumberOfVertices(); ++vertex)
  {
    if (boundaryEdges[vertex] > 0)
    {
      topology.ComponentIsOpen[topology.ComponentOfVertex[vertex]] = 1;
      topology.NumberOfBoundaryLoops += boundary.Find(vertex) == vertex ? 1 : 0;
      topology.NumberOfPinchVertices += boundaryEdges[vertex] > 2 ? 1 : 0;
    }
  }
}

} // namespace

MeshTopology AnalyzeMeshTopology(const TriangleMesh& mesh)
{
  MeshTopology topology;
  NumberComponents(mesh, topology);
  ClassifyEdges(mesh, topology);
  topology.EulerCharacteristic =
    mesh.GetNumberOfVertices() - topology.NumberOfEdges + mesh.GetNumberOfTriangles();
  const long long twiceGenus = 2LL * topology.NumberOfComponents - topology.EulerCharacteristic -
    topology.NumberOfBoundaryLoops;
  topology.Genus = (topology.NumberOfNonManifoldEdges > 0 || topology.NumberOfPinchVertices > 0 ||
                     twiceGenus < 0 || twiceGenus % 2 != 0)
    ? -1
    : twiceGenus / 2;
  return topology;
}

} // namespace meshskeleton
