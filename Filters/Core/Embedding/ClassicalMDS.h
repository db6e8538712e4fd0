// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file ClassicalMDS.h
 * @brief Step 2 of S_MDS (see LandmarkMDS.h): classical MDS (double centring, top three
 *        eigenpairs) of the full matrix, or of the landmark block followed by the Nystrom
 *        triangulation of every vertex; and the fixed vertex blocks over which every parallel
 *        loop of the embedding runs.
 */
#ifndef MeshSkeleton_ClassicalMDS_h
#define MeshSkeleton_ClassicalMDS_h

#include "Parallel.h"

#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <vector>

namespace meshskeleton
{

/// Vertices per work block. Fixed (not derived from the thread count) so that every reduction
/// sums the same per-block partial results in the same order whatever runs the blocks.
constexpr Eigen::Index VertexBlockSize = 256;

/// Number of VertexBlockSize blocks covering `numberOfVertices` vertices.
Eigen::Index GetNumberOfVertexBlocks(Eigen::Index numberOfVertices);

/**
 * Calls body(firstBlock, endBlock) over chunks covering the blocks [0, numberOfBlocks) through
 * `parallelFor` (empty: the default), or once over all of them on the calling thread when the
 * work (numberOfBlocks * pairsPerBlock vertex-landmark pairs) is too small to be worth a second
 * thread. Scratch space a block needs is allocated per chunk, inside the body.
 */
void ForEachVertexBlock(const ParallelFor& parallelFor, Eigen::Index numberOfBlocks,
  double pairsPerBlock, const std::function<void(std::int64_t, std::int64_t)>& body);

/// Classical MDS of a symmetric N x N distance matrix: B = -1/2 J Delta^2 J, X = V_3
/// Lambda_3^(1/2); dimensions with lambda <= 0 stay 0.
Eigen::MatrixX3d ComputeClassicalMDS(const Eigen::MatrixXd& distances);

/**
 * Classical MDS of the landmark block of `distances` (L x N, row l from landmarkIds[l];
 * symmetrised), then Nystrom triangulation of every vertex (de Silva & Tenenbaum 2004):
 * x_i = -1/2 pinv(L_k)^T (delta_i^2 - mean landmark column of Delta^2).
 */
Eigen::MatrixX3d EmbedByLandmarks(const std::vector<int>& landmarkIds,
  const Eigen::MatrixXf& distances, const ParallelFor& parallelFor);

} // namespace meshskeleton

#endif
