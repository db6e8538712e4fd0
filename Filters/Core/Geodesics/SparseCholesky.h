// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file SparseCholesky.h
 * @brief Sparse Cholesky factorization of symmetric positive definite matrices sharing one
 * sparsity pattern (the heat method's matrices): one fill-reducing ordering and symbolic
 * analysis for all of them, numeric factorizations run concurrently, const thread-safe solves.
 *
 * Two implementations behind this interface, chosen at build time:
 * - CHOLMOD (when found): supernodal LL^T (BLAS-3) with one AMD ordering and one symbolic
 *   analysis shared by every matrix, the numeric factorizations running concurrently on
 *   separate threads (OpenBLAS held to one thread meanwhile). Solves walk the supernodes with
 *   Eigen dense kernels, without calling CHOLMOD or BLAS: const, thread-safe, and no BLAS
 *   threads under MultiSourceGeodesics' row threads.
 * - Without CHOLMOD: Eigen::SimplicialLDLT with a geometric nested-dissection ordering
 *   (header-only, not supernodal, several times slower to set up).
 */
#ifndef MeshSkeleton_SparseCholesky_h
#define MeshSkeleton_SparseCholesky_h

#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <cstdint>
#include <memory>
#include <vector>

namespace meshskeleton
{

/// The matrices factorized: column-major, int indices; only the lower triangle is read.
using SparseMatrix = Eigen::SparseMatrix<double, Eigen::ColMajor, int>;

/// Fill-reducing ordering (and, with CHOLMOD, supernodal symbolic factorization) shared by every
/// matrix with the same pattern.
class SparseCholeskyAnalysis
{
public:
  SparseCholeskyAnalysis();
  ~SparseCholeskyAnalysis();
  SparseCholeskyAnalysis(const SparseCholeskyAnalysis&) = delete;
  SparseCholeskyAnalysis& operator=(const SparseCholeskyAnalysis&) = delete;

  /// Analyzes the pattern of `lower` (lower triangle); `points` holds one position per row
  /// (the geometric ordering of the fallback uses them). Returns false on failure.
  bool Analyze(const SparseMatrix& lower, const std::vector<Eigen::Vector3d>& points);

private:
  friend class SparseCholeskyFactor;
  struct Internals;
  std::unique_ptr<Internals> Impl;
};

/// Cholesky factor of P A P^T, P the analysis' ordering.
class SparseCholeskyFactor
{
public:
  SparseCholeskyFactor();
  ~SparseCholeskyFactor();
  SparseCholeskyFactor(const SparseCholeskyFactor&) = delete;
  SparseCholeskyFactor& operator=(const SparseCholeskyFactor&) = delete;

  /// Factorizes `lower` (lower triangle, the pattern `analysis` was made for; `analysis` must
  /// outlive the factor). Returns false when the matrix is not positive definite or on failure.
  bool Factorize(const SparseMatrix& lower, const SparseCholeskyAnalysis& analysis);

  /// Non-zeros of L, diagonal included (a proxy of the memory and of the cost of a solve).
  std::int64_t GetNumberOfNonZeros() const;

  /// values <- A^{-1} values. Const and thread-safe.
  void Solve(Eigen::VectorXd& values) const;

private:
  struct Internals;
  std::unique_ptr<Internals> Impl;
};

/// One matrix to factorize by FactorizeConcurrently.
struct SparseCholeskyJob
{
  const SparseMatrix* Matrix = nullptr;
  SparseCholeskyFactor* Factor = nullptr;
  bool Succeeded = false; ///< set by FactorizeConcurrently
};

/// Runs the numeric factorizations of `jobs` (all of the pattern of `analysis`) concurrently,
/// BLAS limited to one thread meanwhile so that the two levels of parallelism do not
/// oversubscribe the cores.
void FactorizeConcurrently(
  const SparseCholeskyAnalysis& analysis, std::vector<SparseCholeskyJob>& jobs);

/// The implementation of this build ("CHOLMOD supernodal ..." or "Eigen SimplicialLDLT ...").
const char* GetSparseCholeskyName();

} // namespace meshskeleton

#endif
