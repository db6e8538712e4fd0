// SPDX-License-Identifier: BSD-3-Clause
#include "EdgeGraphDijkstra.h"

#include "TriangleMesh.h"

#include <functional>
#include <queue>
#include <utility>

namespace meshskeleton
{

void RunEdgeGraphDijkstra(const TriangleMesh& mesh, const std::vector<int>& sources,
  std::vector<double>& distance, const EdgeGraphSearch& search)
{
  const int numberOfVertices = mesh.GetNumberOfVertices();
  using Entry = std::pair<double, int>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> heap;
  for (int source : sources)
  {
    if (source >= 0 && source < numberOfVertices && distance[source] != 0.0)
    {
      if (search.Touched && distance[source] == Infinity)
      {
        search.Touched->push_back(source);
      }
      distance[source] = 0.0;
      heap.emplace(0.0, source);
    }
  }
  if (numberOfVertices == 0)
  {
    return;
  }
  const int* first = mesh.NeighborsBegin(0);
  while (!heap.empty())
  {
    const auto [value, vertex] = heap.top();
    heap.pop();
    if (value > distance[vertex])
    {
      continue; // stale entry
    }
    if (search.Settle && !search.Settle(vertex, value))
    {
      return;
    }
    for (const int* n = mesh.NeighborsBegin(vertex); n != mesh.NeighborsEnd(vertex); ++n)
    {
      const double length = search.EdgeLengths
        ? (*search.EdgeLengths)[static_cast<std::size_t>(n - first)]
        : (mesh.GetPoint(*n) - mesh.GetPoint(vertex)).norm();
      const double candidate = value + length;
      if (candidate < distance[*n] && candidate <= search.MaximumDistance &&
        (!search.CanEnter || search.CanEnter(*n)))
      {
        if (search.Touched && distance[*n] == Infinity)
        {
          search.Touched->push_back(*n);
        }
        if (search.Owner)
        {
          (*search.Owner)[*n] = (*search.Owner)[vertex];
        }
        distance[*n] = candidate;
        heap.emplace(candidate, *n);
      }
    }
  }
}

std::vector<double> ComputeEdgeGraphDistances(
  const TriangleMesh& mesh, const std::vector<int>& sources, double maximumDistance)
{
  std::vector<double> distance(static_cast<std::size_t>(mesh.GetNumberOfVertices()), Infinity);
  EdgeGraphSearch search;
  search.MaximumDistance = maximumDistance;
  RunEdgeGraphDijkstra(mesh, sources, distance, search);
  return distance;
}

std::vector<double> ComputeNeighborEdgeLengths(const TriangleMesh& mesh)
{
  const int numberOfVertices = mesh.GetNumberOfVertices();
  std::vector<double> lengths;
  if (numberOfVertices == 0)
  {
    return lengths;
  }
  lengths.resize(static_cast<std::size_t>(
    mesh.NeighborsEnd(numberOfVertices - 1) - mesh.NeighborsBegin(0)));
  const int* first = mesh.NeighborsBegin(0);
  for (int vertex = 0; vertex < numberOfVertices; ++vertex)
  {
    for (const int* n = mesh.NeighborsBegin(vertex); n != mesh.NeighborsEnd(vertex); ++n)
    {
      lengths[static_cast<std::size_t>(n - first)] =
        (mesh.GetPoint(*n) - mesh.GetPoint(vertex)).norm();
    }
  }
  return lengths;
}

} // namespace meshskeleton
