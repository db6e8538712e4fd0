// SPDX-License-Identifier: BSD-3-Clause
#include "ClassicalMDS.h"

#include <Eigen/Eigenvalues>
#include <Eigen/QR>
#include <algorithm>
#include <cmath>
#include <random>
#include <utility>

namespace meshskeleton
{

namespace
{

// Least work (vertex-landmark pairs) worth a thread of its own: starting and joining a thread
// costs far more than a pair, so small meshes run faster on one (figures in DESIGN.md).
constexpr double MinimumPairsPerThread = 1 << 20;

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

/// The top three eigenpairs of B = -1/2 J Delta^2 J (double centring) of the squared distances
/// Delta^2 (centered in place); returns the column means of Delta^2.
Eigen::VectorXd ComputeClassicalEigenpairs(
  Eigen::MatrixXd centered, Eigen::VectorXd& eigenvalues, Eigen::MatrixXd& eigenvectors)
{
  Eigen::VectorXd mean = centered.colwise().mean().transpose();
  const double grandMean = mean.mean();
  centered.colwise() -= mean;
  centered.rowwise() -= mean.transpose();
  centered = (-0.5 * (centered.array() + grandMean)).matrix();
  ComputeTopEigenpairs(centered, 3, eigenvalues, eigenvectors);
  return mean;
}

} // namespace

Eigen::Index GetNumberOfVertexBlocks(Eigen::Index numberOfVertices)
{
  return (numberOfVertices + VertexBlockSize - 1) / VertexBlockSize;
}

void ForEachVertexBlock(const ParallelFor& parallelFor, Eigen::Index numberOfBlocks,
  double pairsPerBlock, const std::function<void(std::int64_t, std::int64_t)>& body)
{
  if (numberOfBlocks < 2 ||
    static_cast<double>(numberOfBlocks) * pairsPerBlock < 2.0 * MinimumPairsPerThread)
  {
    body(0, numberOfBlocks);
    return;
  }
  RunParallelFor(parallelFor, numberOfBlocks, body);
}

Eigen::MatrixX3d ComputeClassicalMDS(const Eigen::MatrixXd& distances)
{
  Eigen::VectorXd eigenvalues;
  Eigen::MatrixXd eigenvectors;
  ComputeClassicalEigenpairs(distances.array().square().matrix(), eigenvalues, eigenvectors);
  Eigen::MatrixX3d points = Eigen::MatrixX3d::Zero(distances.rows(), 3);
  for (Eigen::Index k = 0; k < eigenvalues.size(); ++k)
  {
    if (eigenvalues(k) > 0.0)
    {
      points.col(k) = eigenvectors.col(k) * std::sqrt(eigenvalues(k));
    }
  }
  return points;
}

Eigen::MatrixX3d EmbedByLandmarks(const std::vector<int>& landmarkIds,
  const Eigen::MatrixXf& distances, const ParallelFor& parallelFor)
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
  Eigen::VectorXd eigenvalues;
  Eigen::MatrixXd eigenvectors;
  const Eigen::VectorXd columnMean =
    ComputeClassicalEigenpairs(std::move(squared), eigenvalues, eigenvectors);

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
  ForEachVertexBlock(parallelFor, GetNumberOfVertexBlocks(numberOfVertices),
    static_cast<double>(VertexBlockSize) * numberOfLandmarks,
    [&](std::int64_t firstBlock, std::int64_t endBlock)
    {
      for (std::int64_t block = firstBlock; block < endBlock; ++block)
      {
        const Eigen::Index begin = block * VertexBlockSize;
        const Eigen::Index count = std::min(VertexBlockSize, numberOfVertices - begin);
        Eigen::MatrixXd shifted =
          distances.middleCols(begin, count).cast<double>().array().square().matrix();
        shifted.colwise() -= columnMean;
        points.middleRows(begin, count) = shifted.transpose() * projection;
      }
    });
  return points;
}

} // namespace meshskeleton
