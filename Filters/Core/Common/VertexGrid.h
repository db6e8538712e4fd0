// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file VertexGrid.h
 * @brief The vertices of a mesh in the cells of a uniform grid over a box, for the vertices near
 *        a point without a pass over the whole mesh.
 */
#ifndef MeshSkeleton_VertexGrid_h
#define MeshSkeleton_VertexGrid_h

#include "TriangleMesh.h"

#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <vector>

namespace meshskeleton
{

/// The vertices of a mesh bucketed in the cells of a uniform grid over a box: the vertices within
/// a ball are then read from the cells the ball overlaps rather than from the whole mesh.
class VertexGrid
{
public:
  /// Buckets the vertices of `mesh` inside [lower, upper] (the others are never looked up) in
  /// cubic cells of side `cellSize` (> 0), each cell's vertices in increasing index order.
  VertexGrid(const TriangleMesh& mesh, const Eigen::Vector3d& lower, const Eigen::Vector3d& upper,
    double cellSize)
    : Lower(lower)
  {
    // At most a few cells per vertex: a tiny radius on a large box would otherwise allocate a
    // huge, empty grid.
    const double maximumCells = 4.0 * std::max(1, mesh.GetNumberOfVertices());
    const Eigen::Vector3d extent = upper - lower;
    double size = cellSize;
    for (;;)
    {
      double cells = 1.0;
      for (int axis = 0; axis < 3; ++axis)
      {
        cells *= std::max(1.0, std::ceil(extent[axis] / size));
      }
      if (cells <= maximumCells)
      {
        break;
      }
      size *= 2.0;
    }
    this->CellSize = size;
    for (int axis = 0; axis < 3; ++axis)
    {
      this->Dimensions[axis] = static_cast<int>(std::max(1.0, std::ceil(extent[axis] / size)));
    }
    const std::size_t numberOfCells =
      static_cast<std::size_t>(this->Dimensions[0]) * this->Dimensions[1] * this->Dimensions[2];
    std::vector<int> cellOfVertex(mesh.GetNumberOfVertices(), -1);
    this->CellStart.assign(numberOfCells + 1, 0);
    for (int v = 0; v < mesh.GetNumberOfVertices(); ++v)
    {
      const Eigen::Vector3d& p = mesh.GetPoint(v);
      if ((p.array() < lower.array()).any() || (p.array() > upper.array()).any())
      {
        continue;
      }
      cellOfVertex[v] = static_cast<int>(this->CellIndex(this->Cell(p)));
      ++this->CellStart[cellOfVertex[v] + 1];
    }
    for (std::size_t cell = 0; cell < numberOfCells; ++cell)
    {
      this->CellStart[cell + 1] += this->CellStart[cell];
    }
    this->CellVertices.resize(this->CellStart.back());
    std::vector<int> cursor(this->CellStart.begin(), this->CellStart.end() - 1);
    for (int v = 0; v < mesh.GetNumberOfVertices(); ++v)
    {
      if (cellOfVertex[v] >= 0)
      {
        this->CellVertices[cursor[cellOfVertex[v]]++] = v;
      }
    }
  }

  /// Calls `visit(v)` for every bucketed vertex in the cells that [lower, upper] overlaps.
  template <typename Visit>
  void ForEachInBox(const Eigen::Vector3d& lower, const Eigen::Vector3d& upper, Visit&& visit) const
  {
    const std::array<int, 3> first = this->Cell(lower), last = this->Cell(upper);
    for (int z = first[2]; z <= last[2]; ++z)
    {
      for (int y = first[1]; y <= last[1]; ++y)
      {
        for (int x = first[0]; x <= last[0]; ++x)
        {
          const std::size_t cell = this->CellIndex({ { x, y, z } });
          for (int k = this->CellStart[cell]; k < this->CellStart[cell + 1]; ++k)
          {
            visit(this->CellVertices[k]);
          }
        }
      }
    }
  }

private:
  std::array<int, 3> Cell(const Eigen::Vector3d& p) const
  {
    std::array<int, 3> cell;
    for (int axis = 0; axis < 3; ++axis)
    {
      const double index = std::floor((p[axis] - this->Lower[axis]) / this->CellSize);
      cell[axis] = static_cast<int>(std::clamp(index, 0.0, this->Dimensions[axis] - 1.0));
    }
    return cell;
  }

  std::size_t CellIndex(const std::array<int, 3>& cell) const
  {
    return (static_cast<std::size_t>(cell[2]) * this->Dimensions[1] + cell[1]) *
      this->Dimensions[0] +
      cell[0];
  }

  Eigen::Vector3d Lower;
  double CellSize = 1.0;
  std::array<int, 3> Dimensions{ { 1, 1, 1 } };
  std::vector<int> CellStart;
  std::vector<int> CellVertices;
};

} // namespace meshskeleton

#endif
