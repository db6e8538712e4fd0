// SPDX-License-Identifier: BSD-3-Clause
#include "TriangleGeometry.h"

namespace meshskeleton
{

Eigen::Vector3d ComputeClosestPointOnTriangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
  const Eigen::Vector3d& b, const Eigen::Vector3d& c)
{
  const Eigen::Vector3d ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0.0 && d2 <= 0.0)
  {
    return a;
  }
  const Eigen::Vector3d bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0.0 && d4 <= d3)
  {
    return b;
  }
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0)
  {
    return a + (d1 / (d1 - d3)) * ab;
  }
  const Eigen::Vector3d cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0.0 && d5 <= d6)
  {
    return c;
  }
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0)
  {
    return a + (d2 / (d2 - d6)) * ac;
  }
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0)
  {
    return b + ((d4 - d3) / ((d4 - d3) + (d5 - d6))) * (c - b);
  }
  const double denominator = va + vb + vc;
  if (!(denominator > 0.0))
  {
    return a; // degenerate triangle: fall back to a vertex
  }
  return a + ab * (vb / denominator) + ac * (vc / denominator);
}

Eigen::Vector3d ComputeBarycentricCoordinates(const Eigen::Vector3d& q, const Eigen::Vector3d& a,
  const Eigen::Vector3d& b, const Eigen::Vector3d& c)
{
  const Eigen::Vector3d ab = b - a, ac = c - a, aq = q - a;
  const double d00 = ab.dot(ab), d01 = ab.dot(ac), d11 = ac.dot(ac);
  const double d20 = aq.dot(ab), d21 = aq.dot(ac);
  const double denominator = d00 * d11 - d01 * d01;
  if (!(denominator > 0.0))
  {
    return Eigen::Vector3d(1.0, 0.0, 0.0);
  }
  const double wb = (d11 * d20 - d01 * d21) / denominator;
  const double wc = (d00 * d21 - d01 * d20) / denominator;
  return Eigen::Vector3d(1.0 - wb - wc, wb, wc);
}

} // namespace meshskeleton
