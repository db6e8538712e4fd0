// SPDX-License-Identifier: BSD-3-Clause
#include "MeshEmbedding.h"

#include "TriangleMesh.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <queue>
#include <random>
#include <utility>

namespace meshskeleton
{

namespace
{

/// Share of the progress range spent on the edge-graph sampling (it is a few Dijkstra sweeps,
/// cheap next to the rows).
constexpr double SamplingProgressShare = 0.05;

DistanceRowFunction MakeRowFunction(const GeodesicSolver& solver, int numberOfVertices)
{
  return [&solver, numberOfVertices](int source, double* rowOut)
  {
    const std::vector<double> distances = solver.Compute({ source });
    std::copy(distances.begin(), distances.begin() + numberOfVertices, rowOut);
  };
}

DistanceRowsFunction MakeRowsFunction(const GeodesicSolver& solver, int numberOfVertices,
  const ParallelFor& parallelFor, const std::function<bool()>& shouldStop)
{
  return [&solver, parallelFor, shouldStop, numberOfVertices](
           const std::vector<int>& sources, Eigen::MatrixXd& out)
  {
    out.resize(static_cast<Eigen::Index>(sources.size()), numberOfVertices);
    if (shouldStop && shouldStop())
    {
      out.setZero(); // The core asks for progress after the rows, and stops then.
      return;
    }
    ForEachSourceDistances(
      solver, sources,
      [&out, numberOfVertices](std::int64_t index, const std::vector<double>& distances)
      {
        for (int vertex = 0; vertex < numberOfVertices; ++vertex)
        {
          out(static_cast<Eigen::Index>(index), vertex) = distances[vertex];
        }
      },
      parallelFor);
  };
}

bool UsesEdgeGraphSampling(int numberOfVertices, const LandmarkMDSParameters& parameters)
{
  if (!parameters.LandmarkIds.empty() || parameters.Method == MDSMethod::FullMatrix ||
    (parameters.Method == MDSMethod::Automatic &&
      numberOfVertices <= parameters.FullMatrixMaximumVertices))
  {
    return false; // fixed landmarks, or every vertex is a source
  }
  switch (parameters.Sampling)
  {
    case LandmarkSampling::Rows:
      return false;
    case LandmarkSampling::EdgeGraph:
      return true;
    case LandmarkSampling::Automatic:
      break;
  }
  return numberOfVertices >= parameters.EdgeGraphSamplingMinimumVertices;
}

} // namespace

std::vector<int> SampleLandmarksOnEdgeGraph(const TriangleMesh& mesh, int numberOfLandmarks,
  std::uint32_t seed, const std::function<bool()>& shouldStop)
{
  const int numberOfVertices = mesh.GetNumberOfVertices();
  std::vector<int> landmarks;
  if (numberOfVertices <= 0 || numberOfLandmarks <= 0)
  {
    return landmarks;
  }
  numberOfLandmarks = std::min(numberOfLandmarks, numberOfVertices);

  // Edge lengths in the mesh's CSR order, computed once: every vertex is relaxed again each
  // time a new landmark's region reaches it (about ln L times on average).
  std::vector<float> edgeLengths;
  edgeLengths.reserve(
    static_cast<std::size_t>(mesh.NeighborsEnd(numberOfVertices - 1) - mesh.NeighborsBegin(0)));
  for (int vertex = 0; vertex < numberOfVertices; ++vertex)
  {
    for (const int* neighbor = mesh.NeighborsBegin(vertex); neighbor != mesh.NeighborsEnd(vertex);
         ++neighbor)
    {
      edgeLengths.push_back(
        static_cast<float>((mesh.GetPoint(*neighbor) - mesh.GetPoint(vertex)).norm()));
    }
  }
  const float* lengthsOfFirst = edgeLengths.data();
  const int* neighborsOfFirst = mesh.NeighborsBegin(0);

  // nearest[v] = edge-graph distance from v to the closest landmark so far. Adding a landmark
  // runs Dijkstra from it, but only through the vertices it brings closer (its Voronoi cell), so
  // the whole sampling costs a few full sweeps instead of L.
  std::vector<double> nearest(numberOfVertices, std::numeric_limits<double>::infinity());
  using Entry = std::pair<double, int>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> heap;
  std::mt19937 generator(seed);
  int next = static_cast<int>(generator() % static_cast<std::uint32_t>(numberOfVertices));
  while (true)
  {
    landmarks.push_back(next);
    nearest[next] = 0.0;
    heap.emplace(0.0, next);
    while (!heap.empty())
    {
      const auto [distance, vertex] = heap.top();
      heap.pop();
      if (distance > nearest[vertex])
      {
        continue; // stale entry
      }
      const int* begin = mesh.NeighborsBegin(vertex);
      const int* end = mesh.NeighborsEnd(vertex);
      const float* length = lengthsOfFirst + (begin - neighborsOfFirst);
      for (const int* neighbor = begin; neighbor != end; ++neighbor, ++length)
      {
        const double candidate = distance + static_cast<double>(*length);
        if (candidate < nearest[*neighbor])
        {
          nearest[*neighbor] = candidate;
          heap.emplace(candidate, *neighbor);
        }
      }
    }
    if (static_cast<int>(landmarks.size()) >= numberOfLandmarks || (shouldStop && shouldStop()))
    {
      return landmarks;
    }
    // Farthest vertex (lowest index among equals). An unreached vertex (+inf: the mesh is
    // disconnected) is taken too; its row then holds +inf and the MDS core reports the error.
    next = static_cast<int>(std::max_element(nearest.begin(), nearest.end()) - nearest.begin());
    if (!(nearest[next] > 0.0))
    {
      return landmarks; // every vertex is a landmark or coincides with one
    }
  }
}

LandmarkMDSResult ComputeMeshEmbedding(const GeodesicSolver& solver, int numberOfVertices,
  const LandmarkMDSParameters& parameters, const ParallelFor& parallelFor,
  const ProgressFunction& progress, const std::function<bool()>& shouldStop)
{
  return ComputeLandmarkMDS(numberOfVertices, MakeRowFunction(solver, numberOfVertices),
    MakeRowsFunction(solver, numberOfVertices, parallelFor, shouldStop), parameters, progress);
}

LandmarkMDSResult ComputeMeshEmbedding(const GeodesicSolver& solver, const TriangleMesh& mesh,
  const LandmarkMDSParameters& parameters, const ParallelFor& parallelFor,
  const ProgressFunction& progress, const std::function<bool()>& shouldStop)
{
  const int numberOfVertices = mesh.GetNumberOfVertices();
  if (!UsesEdgeGraphSampling(numberOfVertices, parameters))
  {
    return ComputeMeshEmbedding(
      solver, numberOfVertices, parameters, parallelFor, progress, shouldStop);
  }
  const auto start = std::chrono::steady_clock::now();
  LandmarkMDSParameters fixed = parameters;
  fixed.LandmarkIds = SampleLandmarksOnEdgeGraph(
    mesh, std::max(4, parameters.NumberOfLandmarks), parameters.RandomSeed, shouldStop);
  const double samplingSeconds =
    std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if ((shouldStop && shouldStop()) || (progress && !progress(SamplingProgressShare)))
  {
    LandmarkMDSResult aborted;
    aborted.Error = "aborted";
    return aborted;
  }
  ProgressFunction scaled;
  if (progress)
  {
    scaled = [&progress](double fraction)
    { return progress(SamplingProgressShare + (1.0 - SamplingProgressShare) * fraction); };
  }
  LandmarkMDSResult result =
    ComputeLandmarkMDS(numberOfVertices, MakeRowFunction(solver, numberOfVertices),
      MakeRowsFunction(solver, numberOfVertices, parallelFor, shouldStop), fixed, scaled);
  result.SelectionSeconds += samplingSeconds;
  return result;
}

} // namespace meshskeleton
