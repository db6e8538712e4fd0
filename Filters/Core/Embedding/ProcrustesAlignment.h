// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file ProcrustesAlignment.h
 * @brief Least-squares rigid (optionally similarity) alignment of two point sets with the same
 *        ordering; used to measure how pose-invariant an embedding is.
 *
 * Finds s, R, t minimizing sum_i ||s R m_i + t - f_i||^2 for moving points m_i and fixed
 * points f_i (Kabsch / Umeyama: SVD of the 3 x 3 cross-covariance). MDS embeddings are only
 * defined up to rotation and reflection, so reflections are allowed by default; scale is off by
 * default because geodesic distances fix it.
 */
#ifndef MeshSkeleton_ProcrustesAlignment_h
#define MeshSkeleton_ProcrustesAlignment_h

#include <Eigen/Core>

namespace meshskeleton
{

struct ProcrustesParameters
{
  bool AllowReflection = true;
  bool AllowScaling = false;
};

struct ProcrustesResult
{
  Eigen::Matrix3d Rotation = Eigen::Matrix3d::Identity(); ///< Orthogonal; det -1 if reflected.
  Eigen::Vector3d Translation = Eigen::Vector3d::Zero();
  double Scale = 1.0;
  /// sqrt(mean_i ||s R m_i + t - f_i||^2) after alignment.
  double RootMeanSquareDistance = 0.0;
  /// s R m_i + t, one row per point.
  Eigen::MatrixX3d AlignedPoints;
};

/// Aligns `moving` onto `fixed` (same number of rows, row i corresponds to row i).
/// Empty or mismatched inputs give RootMeanSquareDistance = +infinity.
ProcrustesResult AlignProcrustes(const Eigen::MatrixX3d& moving, const Eigen::MatrixX3d& fixed,
  const ProcrustesParameters& parameters = {});

} // namespace meshskeleton

#endif
