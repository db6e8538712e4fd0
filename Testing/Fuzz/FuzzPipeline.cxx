// SPDX-License-Identifier: BSD-3-Clause
// libFuzzer harness: the whole skeleton pipeline on small meshes made from the fuzzer's bytes.
//
// A subdivided octahedron (66 vertices, more than MinimumComponentVertices) is deformed: the first
// byte scales it by 2^(8 * (byte - 128)) (scale-free numerics: 1e-300 to 1e300), the next bytes
// move its vertices, the following ones drop triangles (open, split or non-manifold surfaces).
// As the filters do, degenerate triangles are dropped and each connected component large enough
// is run. The pipeline must succeed or fail with an error, never crash, and its skeleton points
// must be finite.
#include "DroppedTriangles.h"
#include "FilterDefaults.h"
#include "MeshComponents.h"
#include "PreparationParameters.h"
#include "SkeletonPipeline.h"
#include "TriangleMesh.h"

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <map>
#include <vector>

namespace
{

/// The octahedron, each triangle split in four `levels` times, its vertices on the unit sphere.
void Octasphere(
  int levels, std::vector<Eigen::Vector3d>& points, std::vector<std::array<int, 3>>& triangles)
{
  points = { { 1, 0, 0 }, { -1, 0, 0 }, { 0, 1, 0 }, { 0, -1, 0 }, { 0, 0, 1 }, { 0, 0, -1 } };
  triangles = { { 0, 2, 4 }, { 2, 1, 4 }, { 1, 3, 4 }, { 3, 0, 4 }, { 2, 0, 5 }, { 1, 2, 5 },
    { 3, 1, 5 }, { 0, 3, 5 } };
  for (int level = 0; level < levels; ++level)
  {
    std::map<std::pair<int, int>, int> middles;
    auto middle = [&](int a, int b)
    {
      const auto key = std::make_pair(std::min(a, b), std::max(a, b));
      const auto found = middles.find(key);
      if (found != middles.end())
      {
        return found->second;
      }
      points.push_back((points[a] + points[b]).normalized());
      return middles[key] = static_cast<int>(points.size()) - 1;
    };
    std::vector<std::array<int, 3>> refined;
    for (const auto& t : triangles)
    {
      const int ab = middle(t[0], t[1]), bc = middle(t[1], t[2]), ca = middle(t[2], t[0]);
      refined.push_back({ t[0], ab, ca });
      refined.push_back({ t[1], bc, ab });
      refined.push_back({ t[2], ca, bc });
      refined.push_back({ ab, bc, ca });
    }
    triangles = refined;
  }
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  std::vector<Eigen::Vector3d> points;
  std::vector<std::array<int, 3>> triangles;
  Octasphere(2, points, triangles);
  std::size_t next = 0;
  auto byte = [&]() { return static_cast<int>(next < size ? data[next++] : 128) - 128; };
  const int exponent = 7 * byte(); // 2^-896 .. 2^889
  for (Eigen::Vector3d& point : points)
  {
    for (int axis = 0; axis < 3; ++axis)
    {
      point[axis] += byte() / 128.0;
    }
  }
  std::vector<std::array<int, 3>> kept;
  for (std::size_t t = 0; t < triangles.size(); ++t)
  {
    const bool drop = next + t / 8 < size && (data[next + t / 8] & (1 << (t % 8)));
    if (!drop)
    {
      kept.push_back(triangles[t]);
    }
  }
  // As the preparation does, at unit scale: degenerate and repeated triangles are dropped.
  const meshskeleton::TriangleMesh soup(points, kept);
  const double diagonal = 2.0 * std::sqrt(3.0) * 2.0;
  const std::vector<char> dropped = meshskeleton::FindDroppedTriangles(
    soup, meshskeleton::PreparationParameters().DegenerateAreaTolerance * diagonal * diagonal);
  std::vector<std::array<int, 3>> surface;
  for (std::size_t t = 0; t < kept.size(); ++t)
  {
    if (!dropped[t])
    {
      surface.push_back(kept[t]);
    }
  }
  for (Eigen::Vector3d& point : points)
  {
    for (int axis = 0; axis < 3; ++axis)
    {
      point[axis] = std::ldexp(point[axis], exponent);
    }
  }
  const meshskeleton::TriangleMesh mesh(points, surface);
  const meshskeleton::MeshComponents components = meshskeleton::FindMeshComponents(mesh);
  const int minimumVertices = meshskeleton::FilterDefaults().MinimumComponentVertices;
  std::vector<int> localIndex;
  for (std::size_t c = 0; c < components.Vertices.size(); ++c)
  {
    if (static_cast<int>(components.Vertices[c].size()) < minimumVertices)
    {
      continue;
    }
    const meshskeleton::TriangleMesh component =
      meshskeleton::ExtractMeshComponent(mesh, components, static_cast<int>(c), localIndex);
    const meshskeleton::SkeletonPipelineResult result =
      meshskeleton::ComputeSkeletonPipeline(component);
    if (!result.Success && result.Error.empty())
    {
      std::abort();
    }
    for (const Eigen::Vector3d& point : result.Skeleton.Tree.Points)
    {
      if (!point.allFinite())
      {
        std::abort();
      }
    }
  }
  return 0;
}
