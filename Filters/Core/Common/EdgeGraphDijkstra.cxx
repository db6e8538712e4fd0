// SPDX-License-Identifier: BSD-3-Clause
#include "EdgeGraphDijkstra.h"

#include "TriangleMesh.h"

#include <functional>
#include <queue>
#include <utility>

namespace meshskeleton
{

namespace
{

using Entry = std::pair<double, int>;
using MinimumHeap = std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>>;

/// The search of RunEdgeGraphDijkstra. Lean (edge lengths precomputed, no callback, no output
/// but the distances: the Dijkstra geodesics) compiles the loop without the tests of the
/// optional members, which it would otherwise make per edge.
template <bool Lean>
void Search(const TriangleMesh& mesh, const std::vector<int>& sources,
  std::vector<double>& distance, const EdgeGraphSearch& search)
{
  const int numberOfVertices = mesh.GetNumberOfVertices();
  MinimumHeap heap;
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
  const double* lengths = search.EdgeLengths ? search.EdgeLengths->data() : nullptr;
  const double maximumDistance = search.MaximumDistance;
  while (!heap.empty())
  {
    const auto [value, vertex] = heap.top();
    heap.pop();
    if (value > distance[vertex])
    {
      continue; // stale entry
    }
    if constexpr (!Lean)
    {
      if (search.Settle && !search.Settle(vertex, value))
      {
        return;
      }
    }
    const int* end = mesh.NeighborsEnd(vertex); // not reloaded after each store
    for (const int* n = mesh.NeighborsBegin(vertex); n != end; ++n)
    {
      double length;
      if constexpr (Lean)
      {
        length = lengths[n - first];
      }
      else
      {
        length = lengths ? lengths[n - first] : (mesh.GetPoint(*n) - mesh.GetPoint(vertex)).norm();
      }
      const double candidate = value + length;
      if (!(candidate < distance[*n] && candidate <= maximumDistance))
      {
        continue;
      }
      if constexpr (!Lean)
      {
        if (search.CanEnter && !search.CanEnter(*n, candidate))
        {
          continue;
        }
        if (search.Touched && distance[*n] == Infinity)
        {
          search.Touched->push_back(*n);
        }
        if (search.Owner)
        {
          (*search.Owner)[*n] = (*search.Owner)[vertex];
        }
      }
      distance[*n] = candidate;
      heap.emplace(candidate, *n);
    }
  }
}

} // namespace

void RunEdgeGraphDijkstra(const TriangleMesh& mesh, const std::vector<int>& sources,
  std::vector<double>& distance, const EdgeGraphSearch& search)
{
  const bool lean =
    search.EdgeLengths && !search.Settle && !search.CanEnter && !search.Owner && !search.Touched;
  if (lean)
  {
    Search<true>(mesh, sources, distance, search);
  }
  else
  {
    Search<false>(mesh, sources, distance, search);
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
  lengths.resize(
    static_cast<std::size_t>(mesh.NeighborsEnd(numberOfVertices - 1) - mesh.NeighborsBegin(0)));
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
