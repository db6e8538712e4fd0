// SPDX-License-Identifier: BSD-3-Clause
#include "DijkstraGeodesics.h"

#include "EdgeGraphDijkstra.h"
#include "Infinity.h"
#include "Timer.h"
#include "TriangleMesh.h"

namespace meshskeleton
{

DijkstraGeodesicSolver::DijkstraGeodesicSolver(const TriangleMesh& mesh)
  : Mesh(mesh)
{
  const Timer timer;
  this->EdgeLengths = ComputeNeighborEdgeLengths(mesh);
  this->SetupSeconds = timer.GetSeconds();
}

std::vector<double> DijkstraGeodesicSolver::Compute(const std::vector<int>& seeds) const
{
  return this->Compute(seeds, Infinity);
}

std::vector<double> DijkstraGeodesicSolver::Compute(
  const std::vector<int>& seeds, double maximumDistance) const
{
  std::vector<double> distances(
    static_cast<std::size_t>(this->Mesh.GetNumberOfVertices()), Infinity);
  EdgeGraphSearch search;
  search.MaximumDistance = maximumDistance;
  search.EdgeLengths = &this->EdgeLengths;
  RunEdgeGraphDijkstra(this->Mesh, seeds, distances, search);
  return distances;
}

std::vector<double> ComputeDijkstraDistances(
  const TriangleMesh& mesh, const std::vector<int>& seeds)
{
  return DijkstraGeodesicSolver(mesh).Compute(seeds);
}

} // namespace meshskeleton
