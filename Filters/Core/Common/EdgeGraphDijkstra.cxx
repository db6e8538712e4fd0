// SPDX-License-Identifier: BSD-3-Clause
#include "EdgeGraphDijkstra.h"

#include "TriangleMesh.h"

#include <algorithm>
#include <functional>
#include <utility>

namespace meshskeleton
{

namespace
{

using Entry = std::pair<double, int>;

/// A 4-ary min-heap of (distance, vertex) entries, ordered as pairs: half the depth of a binary
/// heap, so a pop moves fewer entries through memory. The entries are distinct (a vertex is pushed
/// again only with a strictly smaller distance), so they are popped in the one order their
/// comparison gives, whatever the heap's shape.
class MinimumHeap
{
public:
  bool empty() const { return this->Entries.empty(); }
  const Entry& top() const { return this->Entries.front(); }

  void emplace(double distance, int vertex)
  {
    const Entry entry(distance, vertex);
    std::size_t index = this->Entries.size();
    this->Entries.push_back(entry);
    while (index > 0)
    {
      const std::size_t parent = (index - 1) / Arity;
      if (!(entry < this->Entries[parent]))
      {
        break;
      }
      this->Entries[index] = this->Entries[parent];
      index = parent;
    }
    this->Entries[index] = entry;
  }

  void pop()
  {
    const Entry last = this->Entries.back();
    this->Entries.pop_back();
    const std::size_t size = this->Entries.size();
    if (size == 0)
    {
      return;
    }
    std::size_t index = 0;
    for (;;)
    {
      const std::size_t first = Arity * index + 1;
      if (first >= size)
      {
        break;
      }
      std::size_t smallest = first;
      const std::size_t end = std::min(first + Arity, size);
      for (std::size_t child = first + 1; child < end; ++child)
      {
        if (this->Entries[child] < this->Entries[smallest])
        {
          smallest = child;
        }
      }
      if (!(this->Entries[smallest] < last))
      {
        break;
      }
      this->Entries[index] = this->Entries[smallest];
      index = smallest;
    }
    this->Entries[index] = last;
  }

private:
  static constexpr std::size_t Arity = 4;
  std::vector<Entry> Entries;
};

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
