// SPDX-License-Identifier: BSD-3-Clause
#include "PatchSmoothing.h"

namespace meshskeleton
{

std::vector<Eigen::Vector3d> SmoothPatchVertices(
  const TriangleMesh& mesh, const std::vector<char>& free, int iterations)
{
  std::vector<Eigen::Vector3d> points = mesh.GetPoints();
  std::vector<Eigen::Vector3d> next = points;
  for (int iteration = 0; iteration < iterations; ++iteration)
  {
    for (int vertex = 0; vertex < mesh.GetNumberOfVertices(); ++vertex)
    {
      const int* begin = mesh.NeighborsBegin(vertex);
      const int* end = mesh.NeighborsEnd(vertex);
      if (!free[vertex] || begin == end)
      {
        continue;
      }
      Eigen::Vector3d mean = Eigen::Vector3d::Zero();
      for (const int* neighbor = begin; neighbor != end; ++neighbor)
      {
        mean += points[*neighbor];
      }
      next[vertex] = mean / static_cast<double>(end - begin);
    }
    points.swap(next);
    next = points;
  }
  return points;
}

} // namespace meshskeleton
