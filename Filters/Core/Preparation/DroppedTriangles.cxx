// SPDX-License-Identifier: BSD-3-Clause
#include "DroppedTriangles.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace meshskeleton
{

namespace
{

double TriangleArea(const TriangleMesh& mesh, const std::array<int, 3>& triangle)
{
  // Written out rather than with Eigen's cross().norm(), whose reduction order may differ: the
  // area is compared with a threshold, so it must round the same way on every build.
  const Eigen::Vector3d& a = mesh.GetPoint(triangle[0]);
  const Eigen::Vector3d u = mesh.GetPoint(triangle[1]) - a;
  const Eigen::Vector3d v = mesh.GetPoint(triangle[2]) - a;
  const double cross[3] = { u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2],
    u[0] * v[1] - u[1] * v[0] };
  return 0.5 * std::sqrt(cross[0] * cross[0] + cross[1] * cross[1] + cross[2] * cross[2]);
}

/// 1 for each triangle whose corners, in any order, are those of an earlier triangle. Such a
/// triangle is among those around each of its corners, so the few around its first corner are
/// all it is compared with: linear in the triangles, where sorting all of them is not.
std::vector<char> FindRepeatedTriangles(const TriangleMesh& mesh)
{
  const std::vector<std::array<int, 3>>& triangles = mesh.GetTriangles();
  std::vector<char> isRepeat(triangles.size(), 0);
  for (std::size_t t = 0; t < triangles.size(); ++t)
  {
    std::array<int, 3> corners = triangles[t];
    std::sort(corners.begin(), corners.end());
    for (const int* other = mesh.TrianglesBegin(triangles[t][0]);
         other != mesh.TrianglesEnd(triangles[t][0]) && !isRepeat[t]; ++other)
    {
      if (static_cast<std::size_t>(*other) < t)
      {
        std::array<int, 3> otherCorners = triangles[*other];
        std::sort(otherCorners.begin(), otherCorners.end());
        isRepeat[t] = otherCorners == corners ? 1 : 0;
      }
    }
  }
  return isRepeat;
}

} // namespace

std::vector<char> FindDroppedTriangles(const TriangleMesh& mesh, double minimumArea)
{
  const std::vector<std::array<int, 3>>& triangles = mesh.GetTriangles();
  std::vector<char> dropped = FindRepeatedTriangles(mesh);
  for (std::size_t t = 0; t < triangles.size(); ++t)
  {
    const std::array<int, 3>& triangle = triangles[t];
    const bool repeatedCorner =
      triangle[0] == triangle[1] || triangle[1] == triangle[2] || triangle[0] == triangle[2];
    dropped[t] = dropped[t] || repeatedCorner || TriangleArea(mesh, triangle) <= minimumArea;
  }
  return dropped;
}

} // namespace meshskeleton
