// SPDX-License-Identifier: BSD-3-Clause
#include "ProcrustesAlignment.h"

#include "Infinity.h"

#include <Eigen/LU>
#include <Eigen/SVD>
#include <cmath>
#include <limits>

namespace meshskeleton
{

ProcrustesResult AlignProcrustes(const Eigen::MatrixX3d& moving, const Eigen::MatrixX3d& fixed,
  const ProcrustesParameters& parameters)
{
  ProcrustesResult result;
  if (moving.rows() == 0 || moving.rows() != fixed.rows())
  {
    result.RootMeanSquareDistance = Infinity;
    return result;
  }
  const Eigen::RowVector3d movingCenter = moving.colwise().mean();
  const Eigen::RowVector3d fixedCenter = fixed.colwise().mean();
  const Eigen::MatrixX3d movingCentered = moving.rowwise() - movingCenter;
  const Eigen::MatrixX3d fixedCentered = fixed.rowwise() - fixedCenter;

  // Cross-covariance C = sum f_i m_i^T = U S V^T; the best orthogonal R is U V^T, or with the
  // last singular direction flipped when reflections are not allowed.
  const Eigen::Matrix3d covariance = fixedCentered.transpose() * movingCentered;
  Eigen::JacobiSVD<Eigen::Matrix3d> svd(covariance, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Vector3d signs = Eigen::Vector3d::Ones();
  if (!parameters.AllowReflection &&
    (svd.matrixU() * svd.matrixV().transpose()).determinant() < 0.0)
  {
    signs(2) = -1.0;
  }
  result.Rotation = svd.matrixU() * signs.asDiagonal() * svd.matrixV().transpose();
  if (parameters.AllowScaling)
  {
    const double movingSpread = movingCentered.squaredNorm();
    if (movingSpread > 0.0)
    {
      result.Scale = svd.singularValues().dot(signs) / movingSpread;
    }
  }
  result.Translation =
    fixedCenter.transpose() - result.Scale * result.Rotation * movingCenter.transpose();
  result.AlignedPoints = (result.Scale * moving * result.Rotation.transpose()).rowwise() +
    result.Translation.transpose();
  result.RootMeanSquareDistance =
    std::sqrt((result.AlignedPoints - fixed).squaredNorm() / static_cast<double>(moving.rows()));
  return result;
}

} // namespace meshskeleton
