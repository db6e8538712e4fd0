// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file Smacof.h
 * @brief Step 3 of S_MDS (see LandmarkMDS.h for the update rules and why they never increase
 *        the stress): SMACOF stress refinement, standard on the full matrix or bipartite on the
 *        vertex-landmark pairs, and the normalized stress they are measured by.
 */
#ifndef MeshSkeleton_Smacof_h
#define MeshSkeleton_Smacof_h

#include "Parallel.h"

#include <Eigen/Core>
#include <vector>

namespace meshskeleton
{

/**
 * Normalized stress sum_{i, l} (||p_i - p_{sources[l]}|| - delta_il)^2 / sum delta_il^2, where
 * delta_il = distances(l, i) (sources.size() x N, e.g. LandmarkDistances). With sources = all
 * vertices this is the usual full-matrix normalized stress (each pair counted twice on both
 * sides of the fraction, which cancels). Runs through `parallelFor` (empty: the default).
 */
double ComputeNormalizedStress(const Eigen::MatrixX3d& points, const std::vector<int>& sources,
  const Eigen::MatrixXf& distances, const ParallelFor& parallelFor = ParallelFor());

/// One standard SMACOF step with unit weights on the full symmetric matrix: X <- B(Z) Z / N,
/// i.e. x_i <- (1/N) sum_{j != i} (delta_ij / d_ij) (z_i - z_j). Returns the stress of the
/// configuration the step started from, divided by `squaredDistanceSum` (sum delta_ij^2).
double IterateFullSmacof(const Eigen::MatrixXd& distances, double squaredDistanceSum,
  Eigen::MatrixX3d& points, const ParallelFor& parallelFor);

/**
 * Bipartite SMACOF on the vertex-landmark pairs (see LandmarkMDS.h). Each iteration runs the
 * vertex half-step and the landmark half-step in one pass over the distances: a vertex's new
 * position only depends on the landmark copies, which stay fixed until the pass ends, so the
 * vertex can add its share of the landmark update right away. The distances are vertex-major
 * (L x N, column-major), so the pass streams through memory once and the arithmetic is
 * vectorised over the landmarks. It is float (4-wide SIMD with plain SSE2); sums over vertices
 * are accumulated per block, then in double.
 */
class BipartiteSmacof
{
public:
  /// `distances` (L x N, row l from landmarkIds[l]) must outlive the refinement; `initial` gives
  /// the vertex positions x_i and the landmark copies y_l = x_{landmarkIds[l]}.
  BipartiteSmacof(const Eigen::MatrixXf& distances, const std::vector<int>& landmarkIds,
    const Eigen::MatrixX3d& initial, const ParallelFor& parallelFor);

  /// One iteration; returns the normalized stress of the configuration it started from.
  double Iterate();

  /// Normalized objective of the current configuration (no update).
  double Stress();

  /// The vertex positions x_i.
  Eigen::MatrixX3d GetPoints() const;

private:
  /// Runs UpdateBlock over every block, with per-chunk sums.
  void UpdateBlocks(bool update);
  /// The block's stress into BlockStress and, when `update`, both half-steps' sums into
  /// BlockLandmarkSums; `sum` is scratch of NumberOfLandmarks floats per axis.
  void UpdateBlock(Eigen::Index block, Eigen::ArrayXf (&sum)[3], bool update);

  const Eigen::MatrixXf& Distances; // L x N
  ParallelFor Runner;
  Eigen::Index NumberOfVertices;
  Eigen::Index NumberOfLandmarks;
  Eigen::Index Blocks;
  Eigen::ArrayXf Coordinates[3]; // x_i, one array per axis
  Eigen::ArrayXf Landmarks[3];   // y_l, one array per axis
  double SquaredDistanceSum = 1.0;
  float MinimumDistance = 0.0f;
  Eigen::ArrayXd BlockStress;
  Eigen::MatrixXd BlockLandmarkSums; // (3 * L) x blocks, axis-major
};

} // namespace meshskeleton

#endif
