// SPDX-License-Identifier: BSD-3-Clause
#include "FarthestPointSampling.h"

#include "Infinity.h"
#include "Timer.h"
#include "TriangleMesh.h"

#include <algorithm>
#include <functional>
#include <limits>
#include <queue>
#include <random>
#include <utility>

namespace meshskeleton
{

namespace
{

// Farthest-point sampling picks this many landmarks one at a time before LandmarksPerRound
// applies: the triangle-inequality bound needs a few landmarks to be informative.
constexpr int SequentialLandmarks = 8;

/// Index of the largest value (lowest index among equals), skipping `taken` vertices.
int ArgMax(const std::vector<float>& values, const std::vector<char>& taken)
{
  int best = -1;
  for (std::size_t vertex = 0; vertex < values.size(); ++vertex)
  {
    if (!taken[vertex] && (best < 0 || values[vertex] > values[best]))
    {
      best = static_cast<int>(vertex);
    }
  }
  return best;
}

} // namespace

DistanceRowFetcher::DistanceRowFetcher(int numberOfVertices, const DistanceRowFunction& rowFunction,
  const DistanceRowsFunction& rowsFunction, int maximumRowsPerBatch)
  : NumberOfVertices(numberOfVertices)
  , RowFunction(rowFunction)
  , RowsFunction(rowsFunction)
  , MaximumRowsPerBatch(std::max(1, maximumRowsPerBatch))
{
}

std::string DistanceRowFetcher::Fetch(
  const std::vector<int>& sources, const StoreFunction& store, const AfterRowFunction& afterRow)
{
  const bool batched = this->RowsFunction && (sources.size() > 1 || !this->RowFunction);
  if (!batched)
  {
    this->Buffer.resize(this->NumberOfVertices);
    for (std::size_t k = 0; k < sources.size(); ++k)
    {
      const Timer oracle;
      this->RowFunction(sources[k], this->Buffer.data());
      this->OracleSeconds += oracle.GetSeconds();
      std::string error =
        this->Deliver(static_cast<int>(k), sources[k], this->Buffer.data(), 1, store, afterRow);
      if (!error.empty())
      {
        return error;
      }
    }
    return {};
  }
  for (std::size_t first = 0; first < sources.size(); first += this->MaximumRowsPerBatch)
  {
    const std::size_t last = std::min(sources.size(), first + this->MaximumRowsPerBatch);
    const std::vector<int> chunk(sources.begin() + first, sources.begin() + last);
    this->Rows.resize(0, 0);
    const Timer oracle;
    this->RowsFunction(chunk, this->Rows);
    this->OracleSeconds += oracle.GetSeconds();
    if (this->Rows.rows() != static_cast<Eigen::Index>(chunk.size()) ||
      this->Rows.cols() != this->NumberOfVertices)
    {
      return "the batched distance oracle returned a matrix of the wrong size";
    }
    const Eigen::Index stride = this->Rows.rows(); // column-major: row r at data + r, stride
    for (std::size_t r = 0; r < chunk.size(); ++r)
    {
      std::string error = this->Deliver(
        static_cast<int>(first + r), chunk[r], this->Rows.data() + r, stride, store, afterRow);
      if (!error.empty())
      {
        return error;
      }
    }
  }
  return {};
}

std::string DistanceRowFetcher::Deliver(int index, int source, const double* row,
  Eigen::Index stride, const StoreFunction& store, const AfterRowFunction& afterRow) const
{
  for (int vertex = 0; vertex < this->NumberOfVertices; ++vertex)
  {
    const double value = row[vertex * stride];
    // Written so that NaN fails too.
    if (!(value >= 0.0 && value < Infinity))
    {
      return "distance from vertex " + std::to_string(source) + " to vertex " +
        std::to_string(vertex) + " is not finite and non-negative (" + std::to_string(value) +
        "); a disconnected mesh must be embedded one connected component at a time";
    }
  }
  store(index, row, stride);
  return afterRow() ? std::string() : std::string("aborted");
}

int GetFirstLandmark(int numberOfVertices, std::uint32_t seed)
{
  std::mt19937 generator(seed);
  return static_cast<int>(generator() % static_cast<std::uint32_t>(numberOfVertices));
}

// Rounds of more than one landmark: after the first candidate (the true farthest vertex), each
// further candidate maximizes min(distance to the landmarks, lower bound of the distance to the
// candidates of this round), the bound being max_l |D(v, l) - D(c, l)| (triangle inequality),
// so candidates of one round do not cluster although their rows are not known yet.
std::string SampleFarthestPoints(int numberOfVertices, int numberOfLandmarks, std::uint32_t seed,
  int landmarksPerRound, DistanceRowFetcher& fetcher, std::vector<int>& landmarkIds,
  Eigen::MatrixXf& distances, const DistanceRowFetcher::AfterRowFunction& afterRow)
{
  distances.resize(numberOfLandmarks, numberOfVertices);
  std::vector<float> nearestLandmarkDistance(
    numberOfVertices, std::numeric_limits<float>::infinity());
  std::vector<float> approximateDistance;
  std::vector<char> taken(numberOfVertices, 0);
  landmarkIds.clear();

  std::vector<int> round{ GetFirstLandmark(numberOfVertices, seed) };
  while (true)
  {
    const int firstRow = static_cast<int>(landmarkIds.size());
    for (int id : round)
    {
      taken[id] = 1;
      landmarkIds.push_back(id);
    }
    std::string error = fetcher.Fetch(
      round,
      [&](int k, const double* row, Eigen::Index stride)
      {
        for (int vertex = 0; vertex < numberOfVertices; ++vertex)
        {
          const float value = static_cast<float>(row[vertex * stride]);
          distances(firstRow + k, vertex) = value;
          nearestLandmarkDistance[vertex] = std::min(nearestLandmarkDistance[vertex], value);
        }
      },
      afterRow);
    if (!error.empty())
    {
      return error;
    }
    const int chosen = static_cast<int>(landmarkIds.size());
    if (chosen >= numberOfLandmarks)
    {
      return {};
    }

    const int roundSize = chosen < SequentialLandmarks
      ? 1
      : std::min(std::max(1, landmarksPerRound), numberOfLandmarks - chosen);
    round.assign(1, ArgMax(nearestLandmarkDistance, taken));
    if (roundSize > 1)
    {
      approximateDistance = nearestLandmarkDistance;
      std::vector<char> inRound = taken;
      inRound[round[0]] = 1;
      while (static_cast<int>(round.size()) < roundSize)
      {
        const auto candidate = distances.col(round.back()).head(chosen);
        for (int vertex = 0; vertex < numberOfVertices; ++vertex)
        {
          const float bound =
            (distances.col(vertex).head(chosen) - candidate).cwiseAbs().maxCoeff();
          approximateDistance[vertex] = std::min(approximateDistance[vertex], bound);
        }
        const int next = ArgMax(approximateDistance, inRound);
        inRound[next] = 1;
        round.push_back(next);
      }
    }
  }
}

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
  // time a new landmark's region reaches it (about ln L times on average). Float, not
  // RunEdgeGraphDijkstra's double EdgeLengths: these sweeps are bound by memory traffic, and
  // half the bytes per edge keeps them measurably faster on large meshes.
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
  std::vector<double> nearest(numberOfVertices, Infinity);
  using Entry = std::pair<double, int>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> heap;
  int next = GetFirstLandmark(numberOfVertices, seed);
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

} // namespace meshskeleton
