// SPDX-License-Identifier: BSD-3-Clause
#include "LandmarkMDS.h"

#include <Eigen/Eigenvalues>
#include <Eigen/QR>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <random>
#include <thread>
#include <utility>

namespace meshskeleton
{
namespace
{

// Vertices per work block. Fixed (not derived from the thread count) so that every reduction
// sums the same partial results in the same order whatever the number of threads.
constexpr Eigen::Index BlockSize = 256;
// Farthest-point sampling picks this many landmarks one at a time before LandmarksPerRound
// applies: the triangle-inequality bound needs a few landmarks to be informative.
constexpr int SequentialLandmarks = 8;
// Share of the progress range spent on distance rows (they dominate the run time).
constexpr double RowProgressShare = 0.7;

int ResolveThreadCount(int requested)
{
  if (requested > 0)
  {
    return requested;
  }
  return std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
}

Eigen::Index NumberOfBlocks(Eigen::Index count)
{
  return (count + BlockSize - 1) / BlockSize;
}

// Least work (vertex-landmark pairs) worth a thread of its own: starting and joining a thread
// costs tens of microseconds, and far more when the other core is busy, while a pair costs about
// a nanosecond; a 3k-vertex mesh with 64 landmarks (0.2M pairs per pass) runs faster on one.
constexpr double MinimumPairsPerThread = 1 << 20;

/// Calls function(block, threadIndex) for block in [0, numberOfBlocks), interleaved over threads;
/// `pairsPerBlock` (the work of one block) limits the threads to those worth starting.
template <typename Function>
void ParallelForBlocks(
  Eigen::Index numberOfBlocks, int numberOfThreads, double pairsPerBlock, const Function& function)
{
  const double worthwhile =
    std::max(1.0, static_cast<double>(numberOfBlocks) * pairsPerBlock / MinimumPairsPerThread);
  const int threads = static_cast<int>(std::min<double>(
    std::min<Eigen::Index>(std::max(1, numberOfThreads), numberOfBlocks), worthwhile));
  if (threads <= 1)
  {
    for (Eigen::Index block = 0; block < numberOfBlocks; ++block)
    {
      function(block, 0);
    }
    return;
  }
  std::vector<std::thread> workers;
  workers.reserve(threads);
  for (int thread = 0; thread < threads; ++thread)
  {
    workers.emplace_back(
      [&, thread]()
      {
        for (Eigen::Index block = thread; block < numberOfBlocks; block += threads)
        {
          function(block, thread);
        }
      });
  }
  for (auto& worker : workers)
  {
    worker.join();
  }
}

double SecondsSince(std::chrono::steady_clock::time_point start)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

/// Deterministic pseudo-random number in [-0.5, 0.5) (mt19937 is specified bit for bit,
/// unlike the standard distributions).
double NextUniform(std::mt19937& generator)
{
  return static_cast<double>(generator()) / 4294967296.0 - 0.5;
}

/**
 * The `count` algebraically largest eigenpairs of a symmetric matrix, largest first.
 * Small matrices use a dense solver; large ones (the full-matrix path) block subspace
 * iteration with Rayleigh-Ritz, O(n^2) per step instead of O(n^3). Subspace iteration finds
 * the eigenvalues of largest magnitude; the block carries extra vectors so that the few
 * negative eigenvalues of a non-Euclidean distance matrix do not hide the top three.
 */
void ComputeTopEigenpairs(
  const Eigen::MatrixXd& matrix, int count, Eigen::VectorXd& values, Eigen::MatrixXd& vectors)
{
  const Eigen::Index size = matrix.rows();
  count = static_cast<int>(std::min<Eigen::Index>(count, size));
  if (size <= 256) // dense O(n^3) is faster up to here
  {
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> solver(matrix);
    values = solver.eigenvalues().tail(count).reverse();
    vectors = solver.eigenvectors().rightCols(count).rowwise().reverse();
    return;
  }

  const Eigen::Index blockWidth = std::min<Eigen::Index>(size, count + 8);
  std::mt19937 generator(12345u);
  Eigen::MatrixXd basis(size, blockWidth);
  for (Eigen::Index column = 0; column < blockWidth; ++column)
  {
    for (Eigen::Index row = 0; row < size; ++row)
    {
      basis(row, column) = NextUniform(generator);
    }
  }
  auto orthonormalize = [&](const Eigen::MatrixXd& block)
  {
    Eigen::HouseholderQR<Eigen::MatrixXd> qr(block);
    return Eigen::MatrixXd(qr.householderQ() * Eigen::MatrixXd::Identity(size, blockWidth));
  };
  basis = orthonormalize(basis);

  constexpr int MaximumIterations = 1000;
  constexpr double Tolerance = 1e-8;
  for (int iteration = 0; iteration < MaximumIterations; ++iteration)
  {
    const Eigen::MatrixXd image = matrix * basis;
    Eigen::MatrixXd projected = basis.transpose() * image;
    projected = 0.5 * (projected + projected.transpose()).eval();
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> ritz(projected);
    const Eigen::MatrixXd rotation = ritz.eigenvectors().rightCols(count).rowwise().reverse();
    values = ritz.eigenvalues().tail(count).reverse();
    vectors = basis * rotation;
    const double scale = std::max(ritz.eigenvalues().cwiseAbs().maxCoeff(), 1e-300);
    const Eigen::MatrixXd residual = image * rotation - vectors * values.asDiagonal();
    if (residual.colwise().norm().maxCoeff() <= Tolerance * scale)
    {
      return;
    }
    basis = orthonormalize(image);
  }
}

/// Gets distance rows from whichever oracle fits and checks them.
class RowFetcher
{
public:
  RowFetcher(int numberOfVertices, const DistanceRowFunction& rowFunction,
    const DistanceRowsFunction& rowsFunction, int maximumRowsPerBatch)
    : NumberOfVertices(numberOfVertices)
    , RowFunction(rowFunction)
    , RowsFunction(rowsFunction)
    , MaximumRowsPerBatch(std::max(1, maximumRowsPerBatch))
  {
  }

  /// Calls store(k, row, stride) for the row of sources[k] (row[j * stride] = distance to j).
  /// Returns an error message, or an empty string. `afterRow` returning false aborts.
  template <typename Store, typename AfterRow>
  std::string Fetch(const std::vector<int>& sources, const Store& store, const AfterRow& afterRow)
  {
    const bool batched = this->RowsFunction && (sources.size() > 1 || !this->RowFunction);
    if (!batched)
    {
      this->Buffer.resize(this->NumberOfVertices);
      for (std::size_t k = 0; k < sources.size(); ++k)
      {
        const auto start = std::chrono::steady_clock::now();
        this->RowFunction(sources[k], this->Buffer.data());
        this->OracleSeconds += SecondsSince(start);
        std::string error = this->Check(sources[k], this->Buffer.data(), 1);
        if (!error.empty())
        {
          return error;
        }
        store(static_cast<int>(k), this->Buffer.data(), Eigen::Index(1));
        if (!afterRow())
        {
          return "aborted";
        }
      }
      return {};
    }
    for (std::size_t first = 0; first < sources.size(); first += this->MaximumRowsPerBatch)
    {
      const std::size_t last = std::min(sources.size(), first + this->MaximumRowsPerBatch);
      const std::vector<int> chunk(sources.begin() + first, sources.begin() + last);
      this->Rows.resize(0, 0);
      const auto start = std::chrono::steady_clock::now();
      this->RowsFunction(chunk, this->Rows);
      this->OracleSeconds += SecondsSince(start);
      if (this->Rows.rows() != static_cast<Eigen::Index>(chunk.size()) ||
        this->Rows.cols() != this->NumberOfVertices)
      {
        return "the batched distance oracle returned a matrix of the wrong size";
      }
      const Eigen::Index stride = this->Rows.rows(); // column-major: row r at data + r, stride
      for (std::size_t r = 0; r < chunk.size(); ++r)
      {
        const double* row = this->Rows.data() + r;
        std::string error = this->Check(chunk[r], row, stride);
        if (!error.empty())
        {
          return error;
        }
        store(static_cast<int>(first + r), row, stride);
        if (!afterRow())
        {
          return "aborted";
        }
      }
    }
    return {};
  }

  /// Wall-clock seconds spent inside the oracles so far.
  double GetOracleSeconds() const { return this->OracleSeconds; }

private:
  std::string Check(int source, const double* row, Eigen::Index stride) const
  {
    for (int vertex = 0; vertex < this->NumberOfVertices; ++vertex)
    {
      const double value = row[vertex * stride];
      // Written so that NaN fails too.
      if (!(value >= 0.0 && value < std::numeric_limits<double>::infinity()))
      {
        return "distance from vertex " + std::to_string(source) + " to vertex " +
          std::to_string(vertex) + " is not finite and non-negative (" + std::to_string(value) +
          "); a disconnected mesh must be embedded one connected component at a time";
      }
    }
    return {};
  }

  int NumberOfVertices;
  const DistanceRowFunction& RowFunction;
  const DistanceRowsFunction& RowsFunction;
  std::size_t MaximumRowsPerBatch;
  std::vector<double> Buffer;
  Eigen::MatrixXd Rows;
  double OracleSeconds = 0.0;
};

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

/**
 * Farthest-point sampling. Fills the rows of `distances` (L x N) in selection order.
 * Rounds of more than one landmark: after the first candidate (the true farthest vertex), each
 * further candidate maximises min(distance to the landmarks, lower bound of the distance to the
 * candidates of this round), the bound being max_l |D(v, l) - D(c, l)| (triangle inequality),
 * so candidates of one round do not cluster although their rows are not known yet.
 */
std::string SampleFarthestPoints(int numberOfVertices, int numberOfLandmarks, std::uint32_t seed,
  int landmarksPerRound, RowFetcher& fetcher, std::vector<int>& landmarkIds,
  Eigen::MatrixXf& distances, const ProgressFunction& progress)
{
  distances.resize(numberOfLandmarks, numberOfVertices);
  std::vector<float> nearestLandmarkDistance(
    numberOfVertices, std::numeric_limits<float>::infinity());
  std::vector<float> approximateDistance;
  std::vector<char> taken(numberOfVertices, 0);
  landmarkIds.clear();

  std::mt19937 generator(seed);
  std::vector<int> round{ static_cast<int>(
    generator() % static_cast<std::uint32_t>(numberOfVertices)) };
  while (true)
  {
    const int firstRow = static_cast<int>(landmarkIds.size());
    int rowsDone = firstRow;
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
      [&]()
      {
        return !progress ||
          progress(RowProgressShare * static_cast<double>(++rowsDone) / numberOfLandmarks);
      });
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

/// Classical MDS of the landmark block + Nystrom triangulation of every vertex (de Silva &
/// Tenenbaum 2004): x_i = -1/2 pinv(L_k)^T (delta_i^2 - mean landmark column of Delta^2).
Eigen::MatrixX3d EmbedByLandmarks(
  const std::vector<int>& landmarkIds, const Eigen::MatrixXf& distances, int numberOfThreads)
{
  const int numberOfLandmarks = static_cast<int>(landmarkIds.size());
  const Eigen::Index numberOfVertices = distances.cols();
  // Squared, symmetrised landmark-landmark distances (Delta_L^2).
  Eigen::MatrixXd squared(numberOfLandmarks, numberOfLandmarks);
  for (int a = 0; a < numberOfLandmarks; ++a)
  {
    for (int b = 0; b < numberOfLandmarks; ++b)
    {
      const double value =
        0.5 * (double(distances(b, landmarkIds[a])) + double(distances(a, landmarkIds[b])));
      squared(a, b) = value * value;
    }
  }
  const Eigen::VectorXd columnMean = squared.colwise().mean().transpose();
  // Double centring B = -1/2 J Delta^2 J.
  const double grandMean = columnMean.mean();
  Eigen::MatrixXd centred(numberOfLandmarks, numberOfLandmarks);
  for (int a = 0; a < numberOfLandmarks; ++a)
  {
    for (int b = 0; b < numberOfLandmarks; ++b)
    {
      centred(a, b) = -0.5 * (squared(a, b) - columnMean(a) - columnMean(b) + grandMean);
    }
  }
  Eigen::VectorXd eigenvalues;
  Eigen::MatrixXd eigenvectors;
  ComputeTopEigenpairs(centred, 3, eigenvalues, eigenvectors);

  // Rows of pinv(L_k)^T: v_k / sqrt(lambda_k); dimensions with lambda <= 0 (flat shapes) stay 0.
  Eigen::Matrix<double, Eigen::Dynamic, 3> projection =
    Eigen::Matrix<double, Eigen::Dynamic, 3>::Zero(numberOfLandmarks, 3);
  const double largest = eigenvalues.size() > 0 ? eigenvalues(0) : 0.0;
  for (Eigen::Index k = 0; k < eigenvalues.size(); ++k)
  {
    if (eigenvalues(k) > 1e-12 * largest && eigenvalues(k) > 0.0)
    {
      projection.col(k) = -0.5 * eigenvectors.col(k) / std::sqrt(eigenvalues(k));
    }
  }

  Eigen::MatrixX3d points(numberOfVertices, 3);
  ParallelForBlocks(NumberOfBlocks(numberOfVertices), numberOfThreads,
    static_cast<double>(BlockSize) * numberOfLandmarks,
    [&](Eigen::Index block, int)
    {
      const Eigen::Index begin = block * BlockSize;
      const Eigen::Index count = std::min(BlockSize, numberOfVertices - begin);
      Eigen::MatrixXd shifted =
        distances.middleCols(begin, count).cast<double>().array().square().matrix();
      shifted.colwise() -= columnMean;
      points.middleRows(begin, count) = shifted.transpose() * projection;
    });
  return points;
}

/**
 * Bipartite SMACOF (see the header). Each iteration runs the vertex half-step and the landmark
 * half-step in one pass over the distances: a vertex's new position only depends on the
 * landmark copies, which stay fixed until the pass ends, so the vertex can add its share of the
 * landmark update right away. The distances are vertex-major (L x N, column-major), so the pass
 * streams through memory once and the arithmetic is vectorised over the landmarks. It is float
 * (4-wide SIMD with plain SSE2); sums over vertices are accumulated per block, then in double.
 */
class BipartiteRefinement
{
public:
  BipartiteRefinement(const Eigen::MatrixXf& distances, const std::vector<int>& landmarkIds,
    const Eigen::MatrixX3d& initial, int numberOfThreads)
    : Distances(distances)
    , NumberOfVertices(distances.cols())
    , NumberOfLandmarks(distances.rows())
    , NumberOfThreads(numberOfThreads)
    , Blocks(NumberOfBlocks(distances.cols()))
  {
    for (int k = 0; k < 3; ++k)
    {
      this->Coordinates[k] = initial.col(k).cast<float>().array();
      this->Landmarks[k].resize(this->NumberOfLandmarks);
      for (Eigen::Index l = 0; l < this->NumberOfLandmarks; ++l)
      {
        this->Landmarks[k](l) = static_cast<float>(initial(landmarkIds[l], k));
      }
    }
    this->SquaredDistanceSum =
      std::max(distances.cast<double>().squaredNorm(), std::numeric_limits<double>::min());
    // Coincident points get this distance in the ratio delta/d: finite, and dx = 0 there anyway.
    this->MinimumDistance = std::max(1e-18f, 1e-7f * distances.maxCoeff());
    this->BlockStress.resize(this->Blocks);
    this->BlockLandmarkSums.resize(3 * this->NumberOfLandmarks, this->Blocks);
    this->Scratch.resize(this->NumberOfThreads);
    for (auto& work : this->Scratch)
    {
      work.Resize(this->NumberOfLandmarks);
    }
  }

  /// One iteration; returns the normalised stress of the configuration it started from.
  double Iterate()
  {
    ParallelForBlocks(this->Blocks, this->NumberOfThreads, this->PairsPerBlock(),
      [this](Eigen::Index block, int thread)
      { this->UpdateBlock(block, this->Scratch[thread], true); });
    for (int k = 0; k < 3; ++k)
    {
      this->Landmarks[k] =
        (this->BlockLandmarkSums.middleRows(k * this->NumberOfLandmarks, this->NumberOfLandmarks)
            .rowwise()
            .sum() /
          static_cast<double>(this->NumberOfVertices))
          .cast<float>()
          .array();
    }
    return this->SumBlockStress();
  }

  /// Normalised objective of the current configuration (no update).
  double Stress()
  {
    ParallelForBlocks(this->Blocks, this->NumberOfThreads, this->PairsPerBlock(),
      [this](Eigen::Index block, int thread)
      { this->UpdateBlock(block, this->Scratch[thread], false); });
    return this->SumBlockStress();
  }

  Eigen::MatrixX3d GetPoints() const
  {
    Eigen::MatrixX3d points(this->NumberOfVertices, 3);
    for (int k = 0; k < 3; ++k)
    {
      points.col(k) = this->Coordinates[k].cast<double>().matrix();
    }
    return points;
  }

private:
  /// Landmarks per step of the inner loops: fixed-size arrays of this many floats stay in
  /// registers (two SSE or one AVX vector), so one pass over a vertex's column computes the
  /// distances, the stress and the Guttman sums without temporaries; a scalar loop takes the
  /// remainder when L is not a multiple.
  static constexpr Eigen::Index ChunkSize = 8;
  using Chunk = Eigen::Array<float, ChunkSize, 1>;

  /// Per-thread sums over the block's vertices, one array per axis over the landmarks.
  struct Workspace
  {
    Eigen::ArrayXf Sum[3];
    void Resize(Eigen::Index size)
    {
      for (int k = 0; k < 3; ++k)
      {
        this->Sum[k].resize(size);
      }
    }
  };

  double PairsPerBlock() const
  {
    return static_cast<double>(BlockSize) * static_cast<double>(this->NumberOfLandmarks);
  }

  double SumBlockStress() const { return this->BlockStress.sum() / this->SquaredDistanceSum; }

  void UpdateBlock(Eigen::Index block, Workspace& work, bool update)
  {
    const Eigen::Index begin = block * BlockSize;
    const Eigen::Index end = std::min(this->NumberOfVertices, begin + BlockSize);
    const Eigen::Index count = this->NumberOfLandmarks;
    const Eigen::Index chunkEnd = count - count % ChunkSize;
    const float minimumSquaredDistance = this->MinimumDistance * this->MinimumDistance;
    const float inverseCount = 1.0f / static_cast<float>(count);
    const float* landmark[3];
    float* sum[3];
    float landmarkSum[3];
    double positionSum[3] = { 0.0, 0.0, 0.0 };
    for (int k = 0; k < 3; ++k)
    {
      landmark[k] = this->Landmarks[k].data();
      landmarkSum[k] = this->Landmarks[k].sum();
      work.Sum[k].setZero();
      sum[k] = work.Sum[k].data();
    }
    double stress = 0.0;
    for (Eigen::Index i = begin; i < end; ++i)
    {
      const float* delta = this->Distances.data() + i * count; // column i: delta_il over l
      const float x[3] = { this->Coordinates[0](i), this->Coordinates[1](i),
        this->Coordinates[2](i) };
      // Vertex half-step: x_i <- mean_l [ y_l + delta_il (x_i - y_l) / ||x_i - y_l|| ].
      // One reciprocal square root r gives both d = s r (s = squared distance) and delta / d.
      Chunk stressChunk = Chunk::Zero();
      Chunk guttman[3] = { Chunk::Zero(), Chunk::Zero(), Chunk::Zero() };
      for (Eigen::Index l = 0; l < chunkEnd; l += ChunkSize)
      {
        const Eigen::Map<const Chunk> target(delta + l);
        const Chunk offset0 = x[0] - Eigen::Map<const Chunk>(landmark[0] + l);
        const Chunk offset1 = x[1] - Eigen::Map<const Chunk>(landmark[1] + l);
        const Chunk offset2 = x[2] - Eigen::Map<const Chunk>(landmark[2] + l);
        const Chunk squared = offset0 * offset0 + offset1 * offset1 + offset2 * offset2;
        const Chunk inverse = squared.max(minimumSquaredDistance).rsqrt();
        const Chunk residual = squared * inverse - target;
        stressChunk += residual * residual;
        const Chunk ratio = target * inverse;
        guttman[0] += ratio * offset0;
        guttman[1] += ratio * offset1;
        guttman[2] += ratio * offset2;
      }
      float vertexStress = stressChunk.sum();
      float vertexGuttman[3] = { guttman[0].sum(), guttman[1].sum(), guttman[2].sum() };
      for (Eigen::Index l = chunkEnd; l < count; ++l)
      {
        const float offset[3] = { x[0] - landmark[0][l], x[1] - landmark[1][l],
          x[2] - landmark[2][l] };
        const float squared = offset[0] * offset[0] + offset[1] * offset[1] + offset[2] * offset[2];
        const float inverse = 1.0f / std::sqrt(std::max(squared, minimumSquaredDistance));
        const float residual = squared * inverse - delta[l];
        vertexStress += residual * residual;
        for (int k = 0; k < 3; ++k)
        {
          vertexGuttman[k] += delta[l] * inverse * offset[k];
        }
      }
      stress += static_cast<double>(vertexStress);
      if (!update)
      {
        continue;
      }
      float position[3];
      for (int k = 0; k < 3; ++k)
      {
        position[k] = (landmarkSum[k] + vertexGuttman[k]) * inverseCount;
        this->Coordinates[k](i) = position[k];
        positionSum[k] += static_cast<double>(position[k]);
      }

      // This vertex's share of the landmark half-step:
      // y_l <- (1/N) sum_i [ x_i + delta_il (y_l - x_i) / ||y_l - x_i|| ]; the x_i part is
      // summed once per block (positionSum).
      for (Eigen::Index l = 0; l < chunkEnd; l += ChunkSize)
      {
        const Eigen::Map<const Chunk> target(delta + l);
        const Chunk offset0 = Eigen::Map<const Chunk>(landmark[0] + l) - position[0];
        const Chunk offset1 = Eigen::Map<const Chunk>(landmark[1] + l) - position[1];
        const Chunk offset2 = Eigen::Map<const Chunk>(landmark[2] + l) - position[2];
        const Chunk ratio = (offset0 * offset0 + offset1 * offset1 + offset2 * offset2)
                              .max(minimumSquaredDistance)
                              .rsqrt() *
          target;
        Eigen::Map<Chunk>(sum[0] + l) += ratio * offset0;
        Eigen::Map<Chunk>(sum[1] + l) += ratio * offset1;
        Eigen::Map<Chunk>(sum[2] + l) += ratio * offset2;
      }
      for (Eigen::Index l = chunkEnd; l < count; ++l)
      {
        const float offset[3] = { landmark[0][l] - position[0], landmark[1][l] - position[1],
          landmark[2][l] - position[2] };
        const float ratio = delta[l] /
          std::sqrt(std::max(offset[0] * offset[0] + offset[1] * offset[1] + offset[2] * offset[2],
            minimumSquaredDistance));
        for (int k = 0; k < 3; ++k)
        {
          sum[k][l] += ratio * offset[k];
        }
      }
    }
    this->BlockStress(block) = stress;
    if (update)
    {
      for (int k = 0; k < 3; ++k)
      {
        this->BlockLandmarkSums.col(block).segment(k * count, count) =
          (work.Sum[k].cast<double>() + positionSum[k]).matrix();
      }
    }
  }

  const Eigen::MatrixXf& Distances; // L x N
  Eigen::Index NumberOfVertices;
  Eigen::Index NumberOfLandmarks;
  int NumberOfThreads;
  Eigen::Index Blocks;
  Eigen::ArrayXf Coordinates[3]; // x_i, one array per axis
  Eigen::ArrayXf Landmarks[3];   // y_l, one array per axis
  double SquaredDistanceSum = 1.0;
  float MinimumDistance = 0.0f;
  Eigen::ArrayXd BlockStress;
  Eigen::MatrixXd BlockLandmarkSums; // (3 * L) x blocks, axis-major
  std::vector<Workspace> Scratch;
};

/// Standard SMACOF with unit weights on the full symmetric matrix: X <- B(Z) Z / N, i.e.
/// x_i <- (1/N) sum_{j != i} (delta_ij / d_ij) (z_i - z_j). Returns the normalised stress of
/// the configuration the step started from.
double IterateFullSMACOF(const Eigen::MatrixXd& distances, Eigen::MatrixX3d& points,
  int numberOfThreads, double squaredSum)
{
  const Eigen::Index size = distances.rows();
  const Eigen::MatrixX3d previous = points;
  const double minimumDistance = std::max(1e-300, 1e-12 * distances.maxCoeff());
  Eigen::VectorXd rowStress(size);
  ParallelForBlocks(NumberOfBlocks(size), numberOfThreads,
    static_cast<double>(BlockSize) * static_cast<double>(size),
    [&](Eigen::Index block, int)
    {
      const Eigen::Index end = std::min(size, (block + 1) * BlockSize);
      Eigen::ArrayXd dx(size), dy(size), dz(size), distance(size), ratio(size);
      for (Eigen::Index i = block * BlockSize; i < end; ++i)
      {
        const auto delta = distances.col(i).array();
        dx = previous(i, 0) - previous.col(0).array();
        dy = previous(i, 1) - previous.col(1).array();
        dz = previous(i, 2) - previous.col(2).array();
        distance = (dx.square() + dy.square() + dz.square()).sqrt();
        rowStress(i) = (distance - delta).square().sum();
        ratio = delta / distance.max(minimumDistance);
        points(i, 0) = (ratio * dx).sum() / static_cast<double>(size);
        points(i, 1) = (ratio * dy).sum() / static_cast<double>(size);
        points(i, 2) = (ratio * dz).sum() / static_cast<double>(size);
      }
    });
  return rowStress.sum() / squaredSum;
}

LandmarkMDSResult Fail(LandmarkMDSResult result, std::string error)
{
  result.Success = false;
  result.Error = std::move(error);
  return result;
}

bool AppendStress(LandmarkMDSResult& result, double stress, double tolerance)
{
  const bool converged = !result.StressHistory.empty() &&
    result.StressHistory.back() - stress < tolerance * result.StressHistory.back();
  result.StressHistory.push_back(stress);
  return converged;
}

LandmarkMDSResult RunFullMatrix(int numberOfVertices, RowFetcher& fetcher,
  const LandmarkMDSParameters& parameters, int numberOfThreads, const ProgressFunction& progress)
{
  const auto start = std::chrono::steady_clock::now();
  LandmarkMDSResult result;
  result.UsedFullMatrix = true;
  result.LandmarkIds.resize(numberOfVertices);
  for (int vertex = 0; vertex < numberOfVertices; ++vertex)
  {
    result.LandmarkIds[vertex] = vertex;
  }
  Eigen::MatrixXd distances(numberOfVertices, numberOfVertices);
  int rowsDone = 0;
  std::string error = fetcher.Fetch(
    result.LandmarkIds,
    [&](int k, const double* row, Eigen::Index stride)
    {
      for (int vertex = 0; vertex < numberOfVertices; ++vertex)
      {
        distances(vertex, k) = row[vertex * stride];
      }
    },
    [&]()
    {
      ++rowsDone;
      return !progress || progress(RowProgressShare * rowsDone / numberOfVertices);
    });
  if (!error.empty())
  {
    return Fail(std::move(result), error);
  }
  result.RowsSeconds = fetcher.GetOracleSeconds();
  result.SelectionSeconds = SecondsSince(start) - result.RowsSeconds;
  const auto embeddingStart = std::chrono::steady_clock::now();
  distances = 0.5 * (distances + distances.transpose()).eval();
  result.LandmarkDistances = distances.cast<float>();

  // Classical MDS: B = -1/2 J Delta^2 J, X = V_3 Lambda_3^(1/2).
  Eigen::VectorXd eigenvalues;
  Eigen::MatrixXd eigenvectors;
  {
    Eigen::MatrixXd centred = distances.array().square().matrix();
    const Eigen::VectorXd mean = centred.colwise().mean().transpose();
    const double grandMean = mean.mean();
    centred.colwise() -= mean;
    centred.rowwise() -= mean.transpose();
    centred = (-0.5 * (centred.array() + grandMean)).matrix();
    ComputeTopEigenpairs(centred, 3, eigenvalues, eigenvectors);
  }
  result.Points = Eigen::MatrixX3d::Zero(numberOfVertices, 3);
  for (Eigen::Index k = 0; k < eigenvalues.size(); ++k)
  {
    if (eigenvalues(k) > 0.0)
    {
      result.Points.col(k) = eigenvectors.col(k) * std::sqrt(eigenvalues(k));
    }
  }

  result.NormalizedStressBefore =
    ComputeNormalizedStress(result.Points, result.LandmarkIds, result.LandmarkDistances);
  result.EmbeddingSeconds = SecondsSince(embeddingStart);
  const auto refinementStart = std::chrono::steady_clock::now();
  const double squaredSum = std::max(distances.squaredNorm(), std::numeric_limits<double>::min());
  for (int iteration = 0; iteration < parameters.NumberOfIterations; ++iteration)
  {
    const double stress = IterateFullSMACOF(distances, result.Points, numberOfThreads, squaredSum);
    result.IterationsDone = iteration + 1;
    if (AppendStress(result, stress, parameters.RelativeTolerance))
    {
      break;
    }
    if (progress &&
      !progress(RowProgressShare +
        (1.0 - RowProgressShare) * (iteration + 1) / parameters.NumberOfIterations))
    {
      return Fail(std::move(result), "aborted");
    }
  }
  result.NormalizedStressAfter =
    ComputeNormalizedStress(result.Points, result.LandmarkIds, result.LandmarkDistances);
  result.StressHistory.push_back(result.NormalizedStressAfter);
  result.RefinementSeconds = SecondsSince(refinementStart);
  result.Success = true;
  return result;
}

LandmarkMDSResult RunLandmarks(int numberOfVertices, RowFetcher& fetcher,
  const LandmarkMDSParameters& parameters, int numberOfThreads, const ProgressFunction& progress)
{
  const auto start = std::chrono::steady_clock::now();
  LandmarkMDSResult result;
  std::string error;
  if (!parameters.LandmarkIds.empty())
  {
    for (int id : parameters.LandmarkIds)
    {
      if (id < 0 || id >= numberOfVertices)
      {
        return Fail(std::move(result), "landmark id " + std::to_string(id) + " out of range");
      }
    }
    result.LandmarkIds = parameters.LandmarkIds;
    const Eigen::Index count = static_cast<Eigen::Index>(result.LandmarkIds.size());
    result.LandmarkDistances.resize(count, numberOfVertices);
    int rowsDone = 0;
    error = fetcher.Fetch(
      result.LandmarkIds,
      [&](int k, const double* row, Eigen::Index stride)
      {
        for (int vertex = 0; vertex < numberOfVertices; ++vertex)
        {
          result.LandmarkDistances(k, vertex) = static_cast<float>(row[vertex * stride]);
        }
      },
      [&]()
      {
        ++rowsDone;
        return !progress || progress(RowProgressShare * rowsDone / static_cast<double>(count));
      });
  }
  else
  {
    const int numberOfLandmarks =
      std::min(numberOfVertices, std::max(4, parameters.NumberOfLandmarks));
    error = SampleFarthestPoints(numberOfVertices, numberOfLandmarks, parameters.RandomSeed,
      parameters.LandmarksPerRound, fetcher, result.LandmarkIds, result.LandmarkDistances,
      progress);
  }
  result.RowsSeconds = fetcher.GetOracleSeconds();
  result.SelectionSeconds = SecondsSince(start) - result.RowsSeconds;
  if (!error.empty())
  {
    return Fail(std::move(result), error);
  }

  const auto embeddingStart = std::chrono::steady_clock::now();
  result.Points = EmbedByLandmarks(result.LandmarkIds, result.LandmarkDistances, numberOfThreads);
  result.NormalizedStressBefore =
    ComputeNormalizedStress(result.Points, result.LandmarkIds, result.LandmarkDistances);
  result.EmbeddingSeconds = SecondsSince(embeddingStart);
  if (parameters.NumberOfIterations <= 0)
  {
    result.NormalizedStressAfter = result.NormalizedStressBefore;
    result.Success = true;
    return result;
  }

  const auto refinementStart = std::chrono::steady_clock::now();
  BipartiteRefinement refinement(
    result.LandmarkDistances, result.LandmarkIds, result.Points, numberOfThreads);
  for (int iteration = 0; iteration < parameters.NumberOfIterations; ++iteration)
  {
    const double stress = refinement.Iterate();
    result.IterationsDone = iteration + 1;
    if (AppendStress(result, stress, parameters.RelativeTolerance))
    {
      break;
    }
    if (progress &&
      !progress(RowProgressShare +
        (1.0 - RowProgressShare) * (iteration + 1) / parameters.NumberOfIterations))
    {
      return Fail(std::move(result), "aborted");
    }
  }
  result.StressHistory.push_back(refinement.Stress());
  result.Points = refinement.GetPoints();
  result.NormalizedStressAfter =
    ComputeNormalizedStress(result.Points, result.LandmarkIds, result.LandmarkDistances);
  result.RefinementSeconds = SecondsSince(refinementStart);
  result.Success = true;
  return result;
}

} // namespace

LandmarkMDSResult ComputeLandmarkMDS(int numberOfVertices, const DistanceRowFunction& rowFunction,
  const DistanceRowsFunction& rowsFunction, const LandmarkMDSParameters& parameters,
  const ProgressFunction& progress)
{
  LandmarkMDSResult result;
  if (numberOfVertices < 0)
  {
    return Fail(std::move(result), "negative number of vertices");
  }
  if (!rowFunction && !rowsFunction)
  {
    return Fail(std::move(result), "no distance oracle given");
  }
  if (numberOfVertices == 0)
  {
    result.Success = true;
    return result;
  }
  const int numberOfThreads = ResolveThreadCount(parameters.NumberOfThreads);
  RowFetcher fetcher(numberOfVertices, rowFunction, rowsFunction, parameters.MaximumRowsPerBatch);
  const bool full = parameters.Method == MDSMethod::FullMatrix ||
    (parameters.Method == MDSMethod::Automatic &&
      numberOfVertices <= parameters.FullMatrixMaximumVertices && parameters.LandmarkIds.empty());
  result = full ? RunFullMatrix(numberOfVertices, fetcher, parameters, numberOfThreads, progress)
                : RunLandmarks(numberOfVertices, fetcher, parameters, numberOfThreads, progress);
  if (result.Success && progress)
  {
    progress(1.0);
  }
  return result;
}

double ComputeNormalizedStress(
  const Eigen::MatrixX3d& points, const std::vector<int>& sources, const Eigen::MatrixXf& distances)
{
  const Eigen::Index numberOfVertices = points.rows();
  const Eigen::Index numberOfSources = static_cast<Eigen::Index>(sources.size());
  Eigen::ArrayXd sourcePoints[3];
  for (int k = 0; k < 3; ++k)
  {
    sourcePoints[k].resize(numberOfSources);
    for (Eigen::Index l = 0; l < numberOfSources; ++l)
    {
      sourcePoints[k](l) = points(sources[l], k);
    }
  }
  const Eigen::Index blocks = NumberOfBlocks(numberOfVertices);
  Eigen::ArrayXd stress = Eigen::ArrayXd::Zero(blocks);
  Eigen::ArrayXd squared = Eigen::ArrayXd::Zero(blocks);
  ParallelForBlocks(blocks, ResolveThreadCount(0),
    static_cast<double>(BlockSize) * static_cast<double>(numberOfSources),
    [&](Eigen::Index block, int)
    {
      Eigen::ArrayXd squaredDistance(numberOfSources), delta(numberOfSources);
      const Eigen::Index end = std::min(numberOfVertices, (block + 1) * BlockSize);
      for (Eigen::Index i = block * BlockSize; i < end; ++i)
      {
        squaredDistance = (points(i, 0) - sourcePoints[0]).square() +
          (points(i, 1) - sourcePoints[1]).square() + (points(i, 2) - sourcePoints[2]).square();
        delta = distances.col(i).cast<double>().array();
        stress(block) += (squaredDistance.sqrt() - delta).square().sum();
        squared(block) += delta.square().sum();
      }
    });
  return stress.sum() / std::max(squared.sum(), std::numeric_limits<double>::min());
}

} // namespace meshskeleton
