// SPDX-License-Identifier: BSD-3-Clause
#include "TriangleOrientation.h"

#include <utility>

namespace meshskeleton
{

namespace
{

/// Whether `consistent`, the corners of `original` in some order, winds the other way round.
bool IsWoundAgainst(const std::array<int, 3>& original, const std::array<int, 3>& consistent)
{
  // Where consistent[0] is in `original`: the same winding has consistent[1] after it.
  const int start = original[0] == consistent[0] ? 0 : original[1] == consistent[0] ? 1 : 2;
  return original[(start + 1) % 3] != consistent[1];
}

/// 1 for each closed component of negative signed volume, from the windings `triangles`.
std::vector<char> FindInwardComponents(const TriangleMesh& mesh,
  const std::vector<std::array<int, 3>>& triangles, const MeshTopology& topology)
{
  // Volumes relative to a point of the component (its smallest vertex), so that far-off
  // coordinates cost no precision.
  std::vector<int> referencePoint(topology.NumberOfComponents, -1);
  for (int vertex = mesh.GetNumberOfVertices() - 1; vertex >= 0; --vertex)
  {
    referencePoint[topology.ComponentOfVertex[vertex]] = vertex;
  }
  std::vector<double> signedVolume(topology.NumberOfComponents, 0.0);
  for (const std::array<int, 3>& triangle : triangles)
  {
    const int component = topology.ComponentOfVertex[triangle[0]];
    const Eigen::Vector3d& origin = mesh.GetPoint(referencePoint[component]);
    const Eigen::Vector3d a = mesh.GetPoint(triangle[0]) - origin;
    const Eigen::Vector3d b = mesh.GetPoint(triangle[1]) - origin;
    const Eigen::Vector3d c = mesh.GetPoint(triangle[2]) - origin;
    // det[a b c], term by term as vtkMath::Determinant3x3, so that volumes near 0 keep their sign.
    const double determinant = a[0] * b[1] * c[2] + b[0] * c[1] * a[2] + c[0] * a[1] * b[2] -
      a[0] * c[1] * b[2] - b[0] * a[1] * c[2] - c[0] * b[1] * a[2];
    signedVolume[component] += determinant / 6.0;
  }
  std::vector<char> inward(topology.NumberOfComponents, 0);
  for (int component = 0; component < topology.NumberOfComponents; ++component)
  {
    inward[component] = !topology.ComponentIsOpen[component] && signedVolume[component] < 0.0;
  }
  return inward;
}

} // namespace

TriangleOrientation OrientTriangles(const TriangleMesh& mesh, const MeshTopology& topology,
  std::vector<std::array<int, 3>> consistentTriangles)
{
  TriangleOrientation orientation;
  orientation.Triangles = std::move(consistentTriangles);
  const std::vector<char> inward = FindInwardComponents(mesh, orientation.Triangles, topology);
  for (std::size_t t = 0; t < orientation.Triangles.size(); ++t)
  {
    std::array<int, 3>& triangle = orientation.Triangles[t];
    const std::array<int, 3>& original = mesh.GetTriangle(static_cast<int>(t));
    const bool reversed = IsWoundAgainst(original, triangle);
    const bool turnRound = inward[topology.ComponentOfVertex[triangle[0]]] != 0;
    orientation.CornersChanged = orientation.CornersChanged || turnRound || triangle != original;
    if (turnRound)
    {
      std::swap(triangle[1], triangle[2]);
    }
    orientation.NumberOfReorientedTriangles += turnRound != reversed ? 1 : 0;
  }
  return orientation;
}

} // namespace meshskeleton
