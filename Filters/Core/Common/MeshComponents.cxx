// SPDX-License-Identifier: BSD-3-Clause
#include "MeshComponents.h"

#include "DisjointSets.h"

#include <algorithm>
#include <numeric>

namespace meshskeleton
{

std::vector<int> CountLabelPieces(
  const TriangleMesh& mesh, const std::vector<int>& labels, int firstLabel, int lastLabel)
{
  std::vector<int> pieces(static_cast<std::size_t>(std::max(0, lastLabel - firstLabel + 1)), 0);
  const int count = mesh.GetNumberOfVertices();
  std::vector<char> seen(count, 0);
  std::vector<int> stack;
  for (int seed = 0; seed < count; ++seed)
  {
    const int label = labels[seed];
    if (label < firstLabel || label > lastLabel || seen[seed])
    {
      continue;
    }
    ++pieces[label - firstLabel];
    seen[seed] = 1;
    stack.push_back(seed);
    while (!stack.empty())
    {
      const int v = stack.back();
      stack.pop_back();
      for (const int* n = mesh.NeighborsBegin(v); n != mesh.NeighborsEnd(v); ++n)
      {
        if (labels[*n] == label && !seen[*n])
        {
          seen[*n] = 1;
          stack.push_back(*n);
        }
      }
    }
  }
  return pieces;
}

int CountLabelPieces(const TriangleMesh& mesh, const std::vector<int>& labels, int label)
{
  return CountLabelPieces(mesh, labels, label, label).front();
}

MeshComponents FindMeshComponents(const TriangleMesh& mesh)
{
  const int numberOfVertices = mesh.GetNumberOfVertices();
  DisjointSets<int> sets(numberOfVertices); // roots are the smallest vertex ids
  std::vector<char> used(numberOfVertices, 0);
  for (const std::array<int, 3>& triangle : mesh.GetTriangles())
  {
    for (int corner = 0; corner < 3; ++corner)
    {
      used[triangle[corner]] = 1;
      sets.Union(triangle[corner], triangle[(corner + 1) % 3]);
    }
  }
  MeshComponents components;
  components.ComponentOfVertex.assign(numberOfVertices, -1);
  std::vector<int> componentOfRoot(numberOfVertices, -1);
  for (int vertex = 0; vertex < numberOfVertices; ++vertex)
  {
    if (!used[vertex])
    {
      continue;
    }
    const int root = sets.Find(vertex);
    if (componentOfRoot[root] < 0)
    {
      componentOfRoot[root] = static_cast<int>(components.Vertices.size());
      components.Vertices.emplace_back();
    }
    components.ComponentOfVertex[vertex] = componentOfRoot[root];
    components.Vertices[componentOfRoot[root]].push_back(vertex);
  }
  components.Triangles.resize(components.Vertices.size());
  for (int triangle = 0; triangle < mesh.GetNumberOfTriangles(); ++triangle)
  {
    components.Triangles[components.ComponentOfVertex[mesh.GetTriangle(triangle)[0]]].push_back(
      triangle);
  }
  return components;
}

TriangleMesh ExtractMeshComponent(const TriangleMesh& mesh, const MeshComponents& components,
  int component, std::vector<int>& localIndex)
{
  const std::vector<int>& vertices = components.Vertices[component];
  localIndex.resize(mesh.GetNumberOfVertices());
  std::vector<Eigen::Vector3d> points;
  points.reserve(vertices.size());
  for (std::size_t k = 0; k < vertices.size(); ++k)
  {
    localIndex[vertices[k]] = static_cast<int>(k);
    points.push_back(mesh.GetPoint(vertices[k]));
  }
  std::vector<std::array<int, 3>> triangles;
  for (const std::array<int, 3>& triangle : mesh.GetTriangles())
  {
    if (components.ComponentOfVertex[triangle[0]] == component)
    {
      triangles.push_back(
        { localIndex[triangle[0]], localIndex[triangle[1]], localIndex[triangle[2]] });
    }
  }
  return TriangleMesh(std::move(points), std::move(triangles));
}

} // namespace meshskeleton
