// SPDX-License-Identifier: BSD-3-Clause
#include "PatchFairing.h"

#include <Eigen/Sparse>

namespace meshskeleton
{

std::vector<Eigen::Vector3d> FairPatchVertices(
  const TriangleMesh& mesh, const std::vector<char>& free)
{
  std::vector<Eigen::Vector3d> points = mesh.GetPoints();
  const int n = mesh.GetNumberOfVertices();
  // Unknowns: the free vertices. Rows: the Laplacian of every vertex whose stencil holds one.
  std::vector<int> unknown(static_cast<std::size_t>(n), -1);
  int numberOfUnknowns = 0;
  for (int v = 0; v < n; ++v)
  {
    unknown[v] = free[v] ? numberOfUnknowns++ : -1;
  }
  if (numberOfUnknowns == 0)
  {
    return points;
  }
  std::vector<Eigen::Triplet<double>> entries;
  std::vector<Eigen::Vector3d> fixedTerms;
  for (int v = 0; v < n; ++v)
  {
    const int* begin = mesh.NeighborsBegin(v);
    const int* end = mesh.NeighborsEnd(v);
    bool touchesPatch = free[v] != 0;
    for (const int* w = begin; w != end && !touchesPatch; ++w)
    {
      touchesPatch = free[*w] != 0;
    }
    if (!touchesPatch || begin == end)
    {
      continue;
    }
    // L x_v = mean of the neighbors - x_v; the fixed vertices' part goes to the right side.
    const int row = static_cast<int>(fixedTerms.size());
    const double weight = 1.0 / static_cast<double>(end - begin);
    Eigen::Vector3d fixed = Eigen::Vector3d::Zero();
    auto add = [&](int vertex, double coefficient)
    {
      if (unknown[vertex] >= 0)
      {
        entries.emplace_back(row, unknown[vertex], coefficient);
      }
      else
      {
        fixed += coefficient * points[vertex];
      }
    };
    add(v, -1.0);
    for (const int* w = begin; w != end; ++w)
    {
      add(*w, weight);
    }
    fixedTerms.push_back(fixed);
  }
  Eigen::SparseMatrix<double> laplacian(static_cast<int>(fixedTerms.size()), numberOfUnknowns);
  laplacian.setFromTriplets(entries.begin(), entries.end());
  Eigen::MatrixX3d right(static_cast<int>(fixedTerms.size()), 3);
  for (std::size_t row = 0; row < fixedTerms.size(); ++row)
  {
    right.row(static_cast<int>(row)) = -fixedTerms[row].transpose();
  }
  // Least squares: (L^T L) x = L^T (-fixed).
  const Eigen::SparseMatrix<double> normal = laplacian.transpose() * laplacian;
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(normal);
  if (solver.info() != Eigen::Success)
  {
    return points;
  }
  const Eigen::MatrixX3d solution = solver.solve(Eigen::MatrixX3d(laplacian.transpose() * right));
  if (solver.info() != Eigen::Success || !solution.allFinite())
  {
    return points;
  }
  for (int v = 0; v < n; ++v)
  {
    if (unknown[v] >= 0)
    {
      points[v] = solution.row(unknown[v]).transpose();
    }
  }
  return points;
}

} // namespace meshskeleton
