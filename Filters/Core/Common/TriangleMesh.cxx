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
{
  auto connectivity = std::make_shared<TriangleConnectivity>();
  connectivity->Triangles = std::move(triangles);
  this->MeanEdgeLength = this->BuildAdjacency(*connectivity);
  this->Connectivity = std::move(connectivity);
  this->ViewConnectivity();
}

const std::vector<std::array<int, 3>>& TriangleMesh::GetTriangles() const
{
  static const std::vector<std::array<int, 3>> none;
  return this->Connectivity ? this->Connectivity->Triangles : none;
}

void TriangleMesh::ViewConnectivity()
{
  this->TriangleData = this->Connectivity->Triangles.data();
  this->NeighborOffsets = this->Connectivity->NeighborOffsets.data();
  this->NeighborIndex = this->Connectivity->NeighborIndex.data();
  this->VertexTriangleOffsets = this->Connectivity->VertexTriangleOffsets.data();
  this->VertexTriangleIndex = this->Connectivity->VertexTriangleIndex.data();
}

double TriangleMesh::BuildAdjacency(TriangleConnectivity& connectivity) const
{
  const std::size_t numberOfVertices = this->Points.size();
  const std::vector<std::array<int, 3>>& triangles = connectivity.Triangles;
  std::vector<std::int64_t>& vertexTriangleOffsets = connectivity.VertexTriangleOffsets;
  std::vector<int>& vertexTriangleIndex = connectivity.VertexTriangleIndex;
  std::vector<std::int64_t>& neighborOffsets = connectivity.NeighborOffsets;
  std::vector<int>& neighborIndex = connectivity.NeighborIndex;

  // Vertex -> triangles, by counting sort.
  vertexTriangleOffsets.assign(numberOfVertices + 1, 0);
  for (const auto& triangle : triangles)
  {
    for (int corner : triangle)
    {
      ++vertexTriangleOffsets[corner + 1];
    }
  }
  for (std::size_t v = 0; v < numberOfVertices; ++v)
  {
    vertexTriangleOffsets[v + 1] += vertexTriangleOffsets[v];
  }
  vertexTriangleIndex.resize(vertexTriangleOffsets.back());
  {
    std::vector<std::int64_t> cursor(
      vertexTriangleOffsets.begin(), vertexTriangleOffsets.end() - 1);
    for (std::size_t t = 0; t < triangles.size(); ++t)
    {
      for (int corner : triangles[t])
      {
        vertexTriangleIndex[cursor[corner]++] = static_cast<int>(t);
      }
    }
  }

  // Vertex -> neighbors: the other corners of the incident triangles, deduplicated.
  neighborOffsets.assign(numberOfVertices + 1, 0);
  neighborIndex.clear();
  neighborIndex.reserve(vertexTriangleIndex.size() * 2);
  double edgeLengthSum = 0.0;
  std::int64_t edgeCount = 0;
  std::vector<int> scratch;
  for (std::size_t v = 0; v < numberOfVertices; ++v)
  {
    scratch.clear();
    for (auto i = vertexTriangleOffsets[v]; i < vertexTriangleOffsets[v + 1]; ++i)
    {
      for (int corner : triangles[vertexTriangleIndex[i]])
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
      neighborIndex.push_back(neighbor);
      if (neighbor > static_cast<int>(v))
      {
        edgeLengthSum += (this->Points[neighbor] - this->Points[v]).norm();
        ++edgeCount;
      }
    }
    neighborOffsets[v + 1] = static_cast<std::int64_t>(neighborIndex.size());
  }
  return edgeCount > 0 ? edgeLengthSum / static_cast<double>(edgeCount) : 0.0;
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
  for (const auto& triangle : this->GetTriangles())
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
