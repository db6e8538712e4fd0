// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file TriangleGeometry.h
 * @brief Points on one triangle: the closest point to a given point, and barycentric coordinates.
 */
#ifndef MeshSkeleton_TriangleGeometry_h
#define MeshSkeleton_TriangleGeometry_h

#include <Eigen/Core>

namespace meshskeleton
{

/// Closest point of triangle (a, b, c) to p (Voronoi regions of the vertices, edges, face); a
/// for a degenerate triangle.
Eigen::Vector3d ComputeClosestPointOnTriangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
  const Eigen::Vector3d& b, const Eigen::Vector3d& c);

/// Weights (wa, wb, wc), summing to 1, of the point q of triangle (a, b, c)'s plane:
/// q = wa a + wb b + wc c. (1, 0, 0) for a degenerate triangle.
Eigen::Vector3d ComputeBarycentricCoordinates(const Eigen::Vector3d& q, const Eigen::Vector3d& a,
  const Eigen::Vector3d& b, const Eigen::Vector3d& c);

} // namespace meshskeleton

#endif
