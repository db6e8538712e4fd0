// SPDX-License-Identifier: BSD-3-Clause
#include "TriangleOrientation.h"

#include <algorithm>

namespace meshskeleton
{

namespace
{

/// Reverses the triangles of `triangles` (the windings of `mesh`'s) that the consistency wave
/// reaches against their neighbor; `reversed` marks them.
void MakeWindingsConsistent(
  const TriangleMesh& mesh, std::vector<std::array<int, 3>>& triangles, std::vector<char>& reversed)
{
  std::vector<char> visited(triangles.size(), 0);
  std::vector<int> wave;
  std::vector<int> nextWave;
  for (std::size_t seed = 0; seed < triangles.size(); ++seed)
  {
    if (visited[seed])
    {
      continue;
    }
    visited[seed] = 1;
    wave.assign(1, static_cast<int>(seed));
    while (!wave.empty())
    {
      for (const int triangle : wave)
      {
        const std::array<int, 3> corners = triangles[triangle];
        for (int corner = 0; corner < 3; ++corner)
        {
          const int from = corners[corner];
          const int to = corners[(corner + 1) % 3];
          // The triangles of the edge, in the order of `from`'s triangles (vtkPolyData's links).
          for (const int* t = mesh.TrianglesBegin(from); t != mesh.TrianglesEnd(from); ++t)
          {
            std::array<int, 3>& neighbor = triangles[*t];
            const int* toCorner = std::find(neighbor.begin(), neighbor.end(), to);
            if (visited[*t] || toCorner == neighbor.end())
            {
              continue;
            }
            // Consistent when the neighbor crosses the edge back, from `to` to `from`.
            if (neighbor[(toCorner - neighbor.begin() + 1) % 3] != from)
            {
              std::reverse(neighbor.begin(), neighbor.end());
              reversed[*t] = 1;
            }
            visited[*t] = 1;
            nextWave.push_back(*t);
          }
        }
      }
      wave.swap(nextWave);
      nextWave.clear();
    }
  }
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

TriangleOrientation OrientTriangles(const TriangleMesh& mesh, const MeshTopology& topology)
{
  TriangleOrientation orientation;
  orientation.Triangles = mesh.GetTriangles();
  std::vector<char> reversed(orientation.Triangles.size(), 0);
  if (topology.NumberOfInconsistentEdges > 0)
  {
    MakeWindingsConsistent(mesh, orientation.Triangles, reversed);
  }
  const std::vector<char> inward = FindInwardComponents(mesh, orientation.Triangles, topology);
  for (std::size_t t = 0; t < orientation.Triangles.size(); ++t)
  {
    std::array<int, 3>& triangle = orientation.Triangles[t];
    const bool turnRound = inward[topology.ComponentOfVertex[triangle[0]]] != 0;
    if (turnRound)
    {
      std::swap(triangle[1], triangle[2]);
    }
    orientation.CornersChanged = orientation.CornersChanged || turnRound || reversed[t];
    orientation.NumberOfReorientedTriangles += turnRound != (reversed[t] != 0) ? 1 : 0;
  }
  return orientation;
}

} // namespace meshskeleton
