// SPDX-License-Identifier: BSD-3-Clause
#include "TriangleMesh.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

namespace meshskeleton
{

TriangleMesh::TriangleMesh(
  std::vector<Eigen::Vector3d> points, std::vector<std::array<int, 3>> triangles)
  : Points(std::move(points))
  , Triangles(std::move(triangles))
{
  this->BuildAdjacency();
}

void TriangleMesh::BuildAdjacency()
{
  const std::size_t numberOfVertices = this->Points.size();

  // Vertex -> triangles, by counting sort.
  this->VertexTriangleOffsets.assign(numberOfVertices + 1, 0);
  for (const auto& triangle : this->Triangles)
  {
    for (int corner : triangle)
    {
      ++this->VertexTriangleOffsets[corner + 1];
    }
  }
  for (std::size_t v = 0; v < numberOfVertices; ++v)
  {
    this->VertexTriangleOffsets[v + 1] += this->VertexTriangleOffsets[v];
  }
  this->VertexTriangleIndex.resize(this->VertexTriangleOffsets.back());
  {
    std::vector<std::int64_t> cursor(
      this->VertexTriangleOffsets.begin(), this->VertexTriangleOffsets.end() - 1);
    for (std::size_t t = 0; t < this->Triangles.size(); ++t)
    {
      for (int corner : this->Triangles[t])
      {
        this->VertexTriangleIndex[cursor[corner]++] = static_cast<int>(t);
      }
    }
  }

  // Vertex -> neighbors: the other corners of the incident triangles, deduplicated.
  this->NeighborOffsets.assign(numberOfVertices + 1, 0);
  this->NeighborIndex.clear();
  this->NeighborIndex.reserve(this->VertexTriangleIndex.size() * 2);
  double edgeLengthSum = 0.0;
  std::int64_t edgeCount = 0;
  std::vector<int> scratch;
  for (std::size_t v = 0; v < numberOfVertices; ++v)
  {
    scratch.clear();
    for (auto i = this->VertexTriangleOffsets[v]; i < this->VertexTriangleOffsets[v + 1]; ++i)
    {
      for (int corner : this->Triangles[this->VertexTriangleIndex[i]])
      {
        if (corner != static_cast<int>(v))
        {
          scratch.push_back(corner);
        }
      }
    }
    std::sort(scratch.begin(), scratch.end());
    scratch.erase(std::unique(scratch.begin(), scratch.end()), scratch.end());
    for (int neighbor : scratch)
    {
      this->NeighborIndex.push_back(neighbor);
      if (neighbor > static_cast<int>(v))
      {
        edgeLengthSum += (this->Points[neighbor] - this->Points[v]).norm();
        ++edgeCount;
      }
    }
    this->NeighborOffsets[v + 1] = static_cast<std::int64_t>(this->NeighborIndex.size());
  }
  this->MeanEdgeLength = edgeCount > 0 ? edgeLengthSum / static_cast<double>(edgeCount) : 0.0;
}

double TriangleMesh::GetBoundingBoxDiagonal() const
{
  if (this->Points.empty())
  {
    return 0.0;
  }
  Eigen::Vector3d lower = Eigen::Vector3d::Constant(std::numeric_limits<double>::max());
  Eigen::Vector3d upper = -lower;
  for (const auto& point : this->Points)
  {
    lower = lower.cwiseMin(point);
    upper = upper.cwiseMax(point);
  }
  return (upper - lower).norm();
}

std::vector<double> TriangleMesh::ComputeVertexAreas() const
{
  std::vector<double> areas(this->Points.size(), 0.0);
  for (const auto& triangle : this->Triangles)
  {
    const Eigen::Vector3d& a = this->Points[triangle[0]];
    const double third =
      0.5 * (this->Points[triangle[1]] - a).cross(this->Points[triangle[2]] - a).norm() / 3.0;
    for (int corner : triangle)
    {
      areas[corner] += third;
    }
  }
  return areas;
}

TriangleMesh TriangleMesh::Scaled(int exponent) const
{
  TriangleMesh scaled = *this;
  for (Eigen::Vector3d& point : scaled.Points)
  {
    for (int axis = 0; axis < 3; ++axis)
    {
      point[axis] = std::ldexp(point[axis], exponent);
    }
  }
  scaled.MeanEdgeLength = std::ldexp(this->MeanEdgeLength, exponent);
  return scaled;
}

} // namespace meshskeleton
