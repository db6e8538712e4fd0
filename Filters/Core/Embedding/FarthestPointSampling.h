// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file FarthestPointSampling.h
 * @brief Step 1 of S_MDS (see LandmarkMDS.h): farthest-point landmarks, on the rows of a
 *        geodesic distance oracle or on a mesh's edge graph, and the fetching and checking of the
 *        oracle's rows that every path of the embedding shares.
 */
#ifndef MeshSkeleton_FarthestPointSampling_h
#define MeshSkeleton_FarthestPointSampling_h

#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace meshskeleton
{

class TriangleMesh;

/// Writes the distances from vertex `source` to all N vertices into rowOut[0..N).
using DistanceRowFunction = std::function<void(int source, double* rowOut)>;
/// Fills rows (resized by the callee to sources.size() x N) with the distances from each
/// source to all vertices; lets the caller compute several rows in parallel.
using DistanceRowsFunction =
  std::function<void(const std::vector<int>& sources, Eigen::MatrixXd& rows)>;

/// Gets distance rows from whichever oracle fits, in batches of at most MaximumRowsPerBatch, and
/// checks that they are finite and non-negative.
class DistanceRowFetcher
{
public:
  /// Receives the row of sources[index]: row[j * stride] = distance to vertex j.
  using StoreFunction = std::function<void(int index, const double* row, Eigen::Index stride)>;
  /// Called after each stored row; returning false aborts.
  using AfterRowFunction = std::function<bool()>;

  DistanceRowFetcher(int numberOfVertices, const DistanceRowFunction& rowFunction,
    const DistanceRowsFunction& rowsFunction, int maximumRowsPerBatch);

  /// Calls `store` for the row of each of `sources`, in order. Returns an error message ("aborted"
  /// when `afterRow` says so), or an empty string.
  std::string Fetch(
    const std::vector<int>& sources, const StoreFunction& store, const AfterRowFunction& afterRow);

  /// Wall-clock seconds spent inside the oracles so far.
  double GetOracleSeconds() const { return this->OracleSeconds; }

private:
  /// Checks the row of `source` (finite, non-negative), then stores it and calls `afterRow`.
  std::string Deliver(int index, int source, const double* row, Eigen::Index stride,
    const StoreFunction& store, const AfterRowFunction& afterRow) const;

  int NumberOfVertices;
  const DistanceRowFunction& RowFunction;
  const DistanceRowsFunction& RowsFunction;
  std::size_t MaximumRowsPerBatch;
  std::vector<double> Buffer;
  Eigen::MatrixXd Rows;
  double OracleSeconds = 0.0;
};

/// The first landmark of every farthest-point sampling: vertex mt19937(seed)() mod N (mt19937 is
/// specified bit for bit, so the same seed gives the same vertex everywhere).
int GetFirstLandmark(int numberOfVertices, std::uint32_t seed);

/**
 * Farthest-point sampling of `numberOfLandmarks` landmarks on the oracle's rows: the first is
 * GetFirstLandmark, each further one the vertex farthest from all landmarks so far
 * (lowest index among equals). Fills `landmarkIds` and the rows of `distances` (L x N) in
 * selection order, so each row serves both the sampling and the embedding. Rounds of more than
 * one landmark (`landmarksPerRound`, after the first few landmarks) request their rows in one
 * batch; see LandmarkMDSParameters::LandmarksPerRound. Returns the fetcher's error, or an empty
 * string.
 */
std::string SampleFarthestPoints(int numberOfVertices, int numberOfLandmarks, std::uint32_t seed,
  int landmarksPerRound, DistanceRowFetcher& fetcher, std::vector<int>& landmarkIds,
  Eigen::MatrixXf& distances, const DistanceRowFetcher::AfterRowFunction& afterRow);

/**
 * `numberOfLandmarks` (clamped to the vertex count) farthest-point landmarks of the edge-graph
 * metric (shortest paths along edges, each edge length rounded to float): the first is
 * GetFirstLandmark, as on the rows, and each further one is the vertex farthest from all
 * landmarks so far (lowest index among equals), so any prefix is a farthest-point sample too.
 * Adding a landmark runs Dijkstra only through the vertices it brings closer, so the whole
 * sampling costs a few Dijkstra sweeps, not L. Deterministic. `shouldStop` (may be empty) is
 * asked after each landmark.
 */
std::vector<int> SampleLandmarksOnEdgeGraph(const TriangleMesh& mesh, int numberOfLandmarks,
  std::uint32_t seed, const std::function<bool()>& shouldStop = std::function<bool()>());

} // namespace meshskeleton

#endif
