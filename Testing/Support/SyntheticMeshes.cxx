// SPDX-License-Identifier: BSD-3-Clause
#include "SyntheticMeshes.h"

#include <Eigen/Geometry>
#include <cmath>
#include <random>
#include <unordered_map>
#include <utility>

namespace meshskeleton
{
namespace synthetic
{

namespace
{

constexpr double Pi = 3.14159265358979323846;

struct RawMesh
{
  std::vector<Eigen::Vector3d> Points;
  std::vector<std::array<int, 3>> Triangles;
};

RawMesh MakeIcosphereRaw(int level, double radius)
{
  const double phi = (1.0 + std::sqrt(5.0)) / 2.0;
  RawMesh mesh;
  mesh.Points = { { -1, phi, 0 }, { 1, phi, 0 }, { -1, -phi, 0 }, { 1, -phi, 0 }, { 0, -1, phi },
    { 0, 1, phi }, { 0, -1, -phi }, { 0, 1, -phi }, { phi, 0, -1 }, { phi, 0, 1 }, { -phi, 0, -1 },
    { -phi, 0, 1 } };
  for (auto& point : mesh.Points)
  {
    point.normalize();
  }
  mesh.Triangles = { { 0, 11, 5 }, { 0, 5, 1 }, { 0, 1, 7 }, { 0, 7, 10 }, { 0, 10, 11 },
    { 1, 5, 9 }, { 5, 11, 4 }, { 11, 10, 2 }, { 10, 7, 6 }, { 7, 1, 8 }, { 3, 9, 4 }, { 3, 4, 2 },
    { 3, 2, 6 }, { 3, 6, 8 }, { 3, 8, 9 }, { 4, 9, 5 }, { 2, 4, 11 }, { 6, 2, 10 }, { 8, 6, 7 },
    { 9, 8, 1 } };
  for (int subdivision = 0; subdivision < level; ++subdivision)
  {
    std::unordered_map<std::uint64_t, int> midpoints;
    midpoints.reserve(mesh.Triangles.size() * 2);
    auto midpoint = [&](int a, int b)
    {
      const std::uint64_t key = (static_cast<std::uint64_t>(std::min(a, b)) << 32) |
        static_cast<std::uint64_t>(std::max(a, b));
      auto found = midpoints.find(key);
      if (found != midpoints.end())
      {
        return found->second;
      }
      const int index = static_cast<int>(mesh.Points.size());
      mesh.Points.push_back((mesh.Points[a] + mesh.Points[b]).normalized());
      midpoints.emplace(key, index);
      return index;
    };
    std::vector<std::array<int, 3>> refined;
    refined.reserve(mesh.Triangles.size() * 4);
    for (const auto& triangle : mesh.Triangles)
    {
      const int ab = midpoint(triangle[0], triangle[1]);
      const int bc = midpoint(triangle[1], triangle[2]);
      const int ca = midpoint(triangle[2], triangle[0]);
      refined.push_back({ triangle[0], ab, ca });
      refined.push_back({ triangle[1], bc, ab });
      refined.push_back({ triangle[2], ca, bc });
      refined.push_back({ ab, bc, ca });
    }
    mesh.Triangles = std::move(refined);
  }
  for (auto& point : mesh.Points)
  {
    point *= radius;
  }
  return mesh;
}

} // namespace

TriangleMesh MakeIcosphere(int level, double radius)
{
  RawMesh mesh = MakeIcosphereRaw(level, radius);
  return TriangleMesh(std::move(mesh.Points), std::move(mesh.Triangles));
}

TriangleMesh MakeJitteredIcosphere(int level, double jitter, std::uint32_t seed, double radius)
{
  RawMesh mesh = MakeIcosphereRaw(level, 1.0);
  // Edge length of a level-L icosphere ~ 1.1 / 2^L on the unit sphere.
  const double edgeLength = 1.1 / std::pow(2.0, level);
  std::mt19937 generator(seed);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  for (auto& point : mesh.Points)
  {
    const Eigen::Vector3d helper =
      std::abs(point.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
    const Eigen::Vector3d tangentU = point.cross(helper).normalized();
    const Eigen::Vector3d tangentV = point.cross(tangentU);
    const double du = uniform(generator);
    const double dv = uniform(generator);
    point = (point + jitter * edgeLength * (du * tangentU + dv * tangentV)).normalized() * radius;
  }
  return TriangleMesh(std::move(mesh.Points), std::move(mesh.Triangles));
}

TriangleMesh MakeIrregularPlane(
  int numberOfColumns, int numberOfRows, double jitter, std::uint32_t seed)
{
  std::mt19937 generator(seed);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  std::bernoulli_distribution coin(0.5);
  const double cellWidth = 1.0 / numberOfColumns;
  const double cellHeight = 1.0 / numberOfRows;
  std::vector<Eigen::Vector3d> points;
  points.reserve(static_cast<std::size_t>(numberOfColumns + 1) * (numberOfRows + 1));
  for (int row = 0; row <= numberOfRows; ++row)
  {
    for (int column = 0; column <= numberOfColumns; ++column)
    {
      double x = column * cellWidth;
      double y = row * cellHeight;
      const double dx = uniform(generator);
      const double dy = uniform(generator);
      // Boundary vertices only slide along their side so the domain stays the unit square.
      if (column > 0 && column < numberOfColumns)
      {
        x += jitter * cellWidth * dx;
      }
      if (row > 0 && row < numberOfRows)
      {
        y += jitter * cellHeight * dy;
      }
      points.emplace_back(x, y, 0.0);
    }
  }
  std::vector<std::array<int, 3>> triangles;
  triangles.reserve(static_cast<std::size_t>(numberOfColumns) * numberOfRows * 2);
  const int stride = numberOfColumns + 1;
  for (int row = 0; row < numberOfRows; ++row)
  {
    for (int column = 0; column < numberOfColumns; ++column)
    {
      const int v00 = row * stride + column;
      const int v10 = v00 + 1;
      const int v01 = v00 + stride;
      const int v11 = v01 + 1;
      if (coin(generator))
      {
        triangles.push_back({ v00, v10, v11 });
        triangles.push_back({ v00, v11, v01 });
      }
      else
      {
        triangles.push_back({ v00, v10, v01 });
        triangles.push_back({ v10, v11, v01 });
      }
    }
  }
  return TriangleMesh(std::move(points), std::move(triangles));
}

TriangleMesh MakeOpenCylinder(double radius, double height, int numberAround, int numberAlong)
{
  std::vector<Eigen::Vector3d> points;
  for (int ring = 0; ring <= numberAlong; ++ring)
  {
    const double z = height * ring / numberAlong;
    for (int i = 0; i < numberAround; ++i)
    {
      const double angle = 2.0 * Pi * i / numberAround;
      points.emplace_back(radius * std::cos(angle), radius * std::sin(angle), z);
    }
  }
  std::vector<std::array<int, 3>> triangles;
  for (int ring = 0; ring < numberAlong; ++ring)
  {
    for (int i = 0; i < numberAround; ++i)
    {
      const int a = ring * numberAround + i;
      const int b = ring * numberAround + (i + 1) % numberAround;
      const int c = a + numberAround;
      const int d = b + numberAround;
      // Alternate the diagonal so the triangulation has no preferred direction.
      if ((i + ring) % 2 == 0)
      {
        triangles.push_back({ a, b, d });
        triangles.push_back({ a, d, c });
      }
      else
      {
        triangles.push_back({ a, b, c });
        triangles.push_back({ b, d, c });
      }
    }
  }
  return TriangleMesh(std::move(points), std::move(triangles));
}

TriangleMesh MakeTorus(
  double majorRadius, double minorRadius, int numberAroundMajor, int numberAroundMinor)
{
  std::vector<Eigen::Vector3d> points;
  for (int i = 0; i < numberAroundMajor; ++i)
  {
    const double u = 2.0 * Pi * i / numberAroundMajor;
    for (int j = 0; j < numberAroundMinor; ++j)
    {
      const double v = 2.0 * Pi * j / numberAroundMinor;
      const double ring = majorRadius + minorRadius * std::cos(v);
      points.emplace_back(ring * std::cos(u), ring * std::sin(u), minorRadius * std::sin(v));
    }
  }
  std::vector<std::array<int, 3>> triangles;
  for (int i = 0; i < numberAroundMajor; ++i)
  {
    for (int j = 0; j < numberAroundMinor; ++j)
    {
      const int a = i * numberAroundMinor + j;
      const int b = ((i + 1) % numberAroundMajor) * numberAroundMinor + j;
      const int c = i * numberAroundMinor + (j + 1) % numberAroundMinor;
      const int d = ((i + 1) % numberAroundMajor) * numberAroundMinor + (j + 1) % numberAroundMinor;
      triangles.push_back({ a, b, d });
      triangles.push_back({ a, d, c });
    }
  }
  return TriangleMesh(std::move(points), std::move(triangles));
}

TriangleMesh MakeObtuseStrip(int numberOfColumns, int numberOfRows, double width, double height)
{
  const double cellWidth = width / numberOfColumns;
  const double rowHeight = height / numberOfRows;
  // Row r has numberOfColumns + 1 vertices; odd rows are shifted by half a cell and get one
  // extra vertex so both ends of the strip stay straight.
  std::vector<Eigen::Vector3d> points;
  std::vector<int> rowStart;
  for (int row = 0; row <= numberOfRows; ++row)
  {
    rowStart.push_back(static_cast<int>(points.size()));
    const double y = row * rowHeight;
    if (row % 2 == 0)
    {
      for (int column = 0; column <= numberOfColumns; ++column)
      {
        points.emplace_back(column * cellWidth, y, 0.0);
      }
    }
    else
    {
      points.emplace_back(0.0, y, 0.0);
      for (int column = 0; column < numberOfColumns; ++column)
      {
        points.emplace_back((column + 0.5) * cellWidth, y, 0.0);
      }
      points.emplace_back(width, y, 0.0);
    }
  }
  rowStart.push_back(static_cast<int>(points.size()));
  std::vector<std::array<int, 3>> triangles;
  for (int row = 0; row < numberOfRows; ++row)
  {
    // Merge the two rows left to right: each triangle advances along one of them.
    int lower = rowStart[row];
    int upper = rowStart[row + 1];
    const int lowerEnd = rowStart[row + 1] - 1;
    const int upperEnd = rowStart[row + 2] - 1;
    while (lower < lowerEnd || upper < upperEnd)
    {
      const bool advanceLower =
        upper >= upperEnd || (lower < lowerEnd && points[lower + 1].x() <= points[upper + 1].x());
      if (advanceLower)
      {
        triangles.push_back({ lower, lower + 1, upper });
        ++lower;
      }
      else
      {
        triangles.push_back({ lower, upper + 1, upper });
        ++upper;
      }
    }
  }
  return TriangleMesh(std::move(points), std::move(triangles));
}

TriangleMesh MakeTwoSpheres(int level, double offset)
{
  RawMesh first = MakeIcosphereRaw(level, 1.0);
  const int numberOfVertices = static_cast<int>(first.Points.size());
  const std::size_t numberOfTriangles = first.Triangles.size();
  for (int v = 0; v < numberOfVertices; ++v)
  {
    first.Points.push_back(first.Points[v] + Eigen::Vector3d(offset, 0.0, 0.0));
  }
  for (std::size_t t = 0; t < numberOfTriangles; ++t)
  {
    const auto triangle = first.Triangles[t];
    first.Triangles.push_back({ triangle[0] + numberOfVertices, triangle[1] + numberOfVertices,
      triangle[2] + numberOfVertices });
  }
  return TriangleMesh(std::move(first.Points), std::move(first.Triangles));
}

} // namespace synthetic
} // namespace meshskeleton
