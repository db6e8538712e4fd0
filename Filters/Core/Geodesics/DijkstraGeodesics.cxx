// SPDX-License-Identifier: BSD-3-Clause
#include "DijkstraGeodesics.h"

#include "TriangleMesh.h"

#include <chrono>
#include <cstdint>
#include <functional>
#include <limits>
#include <queue>
#include <utility>

namespace meshskeleton
{

DijkstraGeodesicSolver::DijkstraGeodesicSolver(const TriangleMesh& mesh)
  : Mesh(mesh)
{
  const auto start = std::chrono::steady_clock::now();
  const int numberOfVertices = mesh.GetNumberOfVertices();
  if (numberOfVertices > 0)
  {
    const int* base = mesh.NeighborsBegin(0);
    this->EdgeLengths.resize(
      static_cast<std::size_t>(mesh.NeighborsEnd(numberOfVertices - 1) - base));
    for (int vertex = 0; vertex < numberOfVertices; ++vertex)
    {
      for (const int* neighbor = mesh.NeighborsBegin(vertex); neighbor != mesh.NeighborsEnd(vertex);
           ++neighbor)
      {
        this->EdgeLengths[static_cast<std::size_t>(neighbor - base)] =
          (mesh.GetPoint(*neighbor) - mesh.GetPoint(vertex)).norm();
      }
    }
  }
  this->SetupSeconds =
    std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

std::vector<double> DijkstraGeodesicSolver::Compute(const std::vector<int>& seeds) const
{
  return this->Compute(seeds, std::numeric_limits<double>::infinity());
}

std::vector<double> DijkstraGeodesicSolver::Compute(
  const std::vector<int>& seeds, double maximumDistance) const
{
  const int numberOfVertices = this->Mesh.GetNumberOfVertices();
  std::vector<double> distances(
    static_cast<std::size_t>(numberOfVertices), std::numeric_limits<double>::infinity());
  if (numberOfVertices == 0)
  {
    return distances;
  }

  // Lazy-deletion binary heap: stale entries are skipped when popped, which is cheaper than a
  // decrease-key heap for mesh graphs (degree ~6).
  using HeapEntry = std::pair<double, int>;
  std::priority_queue<HeapEntry, std::vector<HeapEntry>, std::greater<HeapEntry>> heap;
  for (int seed : seeds)
  {
    if (seed >= 0 && seed < numberOfVertices && distances[seed] != 0.0)
    {
      distances[seed] = 0.0;
      heap.emplace(0.0, seed);
    }
  }

  const int* base = this->Mesh.NeighborsBegin(0);
  while (!heap.empty())
  {
    const auto [distance, vertex] = heap.top();
    heap.pop();
    if (distance > distances[vertex])
    {
      continue;
    }
    for (const int* neighbor = this->Mesh.NeighborsBegin(vertex);
         neighbor != this->Mesh.NeighborsEnd(vertex); ++neighbor)
    {
      const double candidate =
        distance + this->EdgeLengths[static_cast<std::size_t>(neighbor - base)];
      if (candidate < distances[*neighbor] && candidate <= maximumDistance)
      {
        distances[*neighbor] = candidate;
        heap.emplace(candidate, *neighbor);
      }
    }
  }
  return distances;
}

std::vector<double> ComputeDijkstraDistances(
  const TriangleMesh& mesh, const std::vector<int>& seeds)
{
  return DijkstraGeodesicSolver(mesh).Compute(seeds);
}

} // namespace meshskeleton
