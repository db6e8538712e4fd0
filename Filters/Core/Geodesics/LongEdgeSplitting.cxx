// SPDX-License-Identifier: BSD-3-Clause
#include "LongEdgeSplitting.h"

#include <array>
#include <cstdint>
#include <unordered_map>
#include <utility>
#include <vector>

namespace meshskeleton
{

LongEdgeSplittingResult SplitLongEdges(
  const TriangleMesh& mesh, double maximumLength, int maximumPasses, long long maximumAddedVertices)
{
  LongEdgeSplittingResult result;
  const long long allowed =
    maximumAddedVertices < 0 ? mesh.GetNumberOfVertices() : maximumAddedVertices;
  std::vector<Eigen::Vector3d> points = mesh.GetPoints();
  std::vector<std::array<int, 3>> triangles = mesh.GetTriangles();
  const double limit = maximumLength * maximumLength;
  auto tooLong = [&](int a, int b) { return (points[a] - points[b]).squaredNorm() > limit; };

  for (int pass = 0; maximumLength > 0.0 && pass < maximumPasses; ++pass)
  {
    // Midpoints of this pass's long edges, shared by the two triangles of each edge.
    std::unordered_map<std::uint64_t, int> midpoints;
    std::vector<std::uint64_t> order; // first-seen order: the numbering does not follow the hash
    for (const auto& triangle : triangles)
    {
      for (int side = 0; side < 3; ++side)
      {
        const int a = triangle[side];
        const int b = triangle[(side + 1) % 3];
        if (tooLong(a, b) && midpoints.emplace(UndirectedEdgeKey(a, b), -1).second)
        {
          order.push_back(UndirectedEdgeKey(a, b));
        }
      }
    }
    if (midpoints.empty())
    {
      break;
    }
    const long long added = static_cast<long long>(points.size()) - mesh.GetNumberOfVertices();
    if (added + static_cast<long long>(midpoints.size()) > allowed)
    {
      result.Truncated = true;
      break;
    }
    for (const std::uint64_t key : order)
    {
      const int a = static_cast<int>(key >> 32);
      const int b = static_cast<int>(key & 0xffffffffu);
      midpoints[key] = static_cast<int>(points.size());
      points.push_back(0.5 * (points[a] + points[b]));
    }
    ++result.NumberOfPasses;
    std::vector<std::array<int, 3>> next;
    next.reserve(triangles.size() + 3 * midpoints.size());
    for (const auto& triangle : triangles)
    {
      std::array<int, 3> middle{ -1, -1, -1 }; // middle[s]: midpoint of side s = (s, s+1)
      int splits = 0;
      for (int side = 0; side < 3; ++side)
      {
        const auto found =
          midpoints.find(UndirectedEdgeKey(triangle[side], triangle[(side + 1) % 3]));
        if (found != midpoints.end())
        {
          middle[side] = found->second;
          ++splits;
        }
      }
      if (splits == 0)
      {
        next.push_back(triangle);
        continue;
      }
      if (splits == 3)
      {
        const int a = triangle[0], b = triangle[1], c = triangle[2];
        next.push_back({ a, middle[0], middle[2] });
        next.push_back({ middle[0], b, middle[1] });
        next.push_back({ middle[2], middle[1], c });
        next.push_back({ middle[0], middle[1], middle[2] });
        continue;
      }
      // Rotate the corners so that side 0 is split and, with two splits, side 1 too.
      int first = 0;
      for (int side = 0; side < 3; ++side)
      {
        const bool split = middle[side] >= 0;
        const bool nextSplit = middle[(side + 1) % 3] >= 0;
        const bool previousSplit = middle[(side + 2) % 3] >= 0;
        if (split && (splits == 1 || (nextSplit && !previousSplit)))
        {
          first = side;
          break;
        }
      }
      const int v0 = triangle[first], v1 = triangle[(first + 1) % 3],
                v2 = triangle[(first + 2) % 3];
      const int m0 = middle[first];
      if (splits == 1)
      {
        next.push_back({ v0, m0, v2 });
        next.push_back({ m0, v1, v2 });
        continue;
      }
      const int m1 = middle[(first + 1) % 3];
      next.push_back({ m0, v1, m1 });
      // The quadrilateral v0 m0 m1 v2, cut along its shorter diagonal.
      if ((points[m0] - points[v2]).squaredNorm() <= (points[v0] - points[m1]).squaredNorm())
      {
        next.push_back({ v0, m0, v2 });
        next.push_back({ m0, m1, v2 });
      }
      else
      {
        next.push_back({ v0, m0, m1 });
        next.push_back({ v0, m1, v2 });
      }
    }
    triangles = std::move(next);
  }
  result.NumberOfAddedVertices = static_cast<int>(points.size()) - mesh.GetNumberOfVertices();
  result.Mesh =
    result.NumberOfAddedVertices > 0 ? TriangleMesh(std::move(points), std::move(triangles)) : mesh;
  return result;
}

} // namespace meshskeleton
