// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file TriangleMesh.h
 * @brief Compact, pipeline-free view of a triangle mesh shared by every numerical core.
 *
 * The filters convert a vtkPolyData once into this structure; the cores (geodesics, MDS,
 * segmentation, skeleton) only see it. Adjacency is stored in compressed rows (CSR) so that
 * meshes of a million vertices cost a few arrays, not a vector of vectors.
 */
#ifndef MeshSkeleton_TriangleMesh_h
#define MeshSkeleton_TriangleMesh_h

#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cstdint>
#include <memory>
#include <vector>

namespace meshskeleton
{

/// 64-bit key of the undirected edge {a, b} (non-negative indices): the smaller index in the high
/// half, so that sorted keys run by the smaller vertex, then the larger.
inline std::uint64_t UndirectedEdgeKey(int a, int b)
{
  return (static_cast<std::uint64_t>(std::min(a, b)) << 32) |
    static_cast<std::uint32_t>(std::max(a, b));
}

class TriangleMesh
{
public:
  TriangleMesh() = default;
  /// Takes the vertices and triangles (vertex indices, counter-clockwise seen from outside).
  /// Indices must lie in [0, points.size()); the constructor does not repair the mesh.
  TriangleMesh(std::vector<Eigen::Vector3d> points, std::vector<std::array<int, 3>> triangles);

  int GetNumberOfVertices() const { return static_cast<int>(this->Points.size()); }
  int GetNumberOfTriangles() const { return static_cast<int>(this->GetTriangles().size()); }
  const Eigen::Vector3d& GetPoint(int vertex) const { return this->Points[vertex]; }
  const std::array<int, 3>& GetTriangle(int triangle) const { return this->TriangleData[triangle]; }
  const std::vector<Eigen::Vector3d>& GetPoints() const { return this->Points; }
  /// The triangles; none for a default-constructed (or moved-from) mesh.
  const std::vector<std::array<int, 3>>& GetTriangles() const;

  /// Vertices sharing an edge with `vertex`: [NeighborsBegin(v), NeighborsEnd(v)).
  const int* NeighborsBegin(int vertex) const
  {
    return this->NeighborIndex + this->NeighborOffsets[vertex];
  }
  const int* NeighborsEnd(int vertex) const
  {
    return this->NeighborIndex + this->NeighborOffsets[vertex + 1];
  }
  /// Triangles incident to `vertex`: [TrianglesBegin(v), TrianglesEnd(v)).
  const int* TrianglesBegin(int vertex) const
  {
    return this->VertexTriangleIndex + this->VertexTriangleOffsets[vertex];
  }
  const int* TrianglesEnd(int vertex) const
  {
    return this->VertexTriangleIndex + this->VertexTriangleOffsets[vertex + 1];
  }

  /// Mean length of the edges (each undirected edge counted once); 0 for an empty mesh.
  double GetMeanEdgeLength() const { return this->MeanEdgeLength; }
  /// Length of the diagonal of the axis-aligned bounding box.
  double GetBoundingBoxDiagonal() const;
  /// One third of the area of the triangles around each vertex (lumped mass), per vertex.
  std::vector<double> ComputeVertexAreas() const;

  /// This mesh with its coordinates multiplied by 2^`exponent` (UnitScale.h). The triangles
  /// and the adjacency are shared, not copied or rebuilt, and the mean edge length scaled: a
  /// power of two scales every length and sum exactly, so both are what the scaled points give.
  TriangleMesh Scaled(int exponent) const;

private:
  /// The triangles and the adjacency built from them: never changed once built, so copies of
  /// a mesh (and its scaled copies) share them.
  struct TriangleConnectivity
  {
    std::vector<std::array<int, 3>> Triangles;
    std::vector<std::int64_t> NeighborOffsets;
    std::vector<int> NeighborIndex;
    std::vector<std::int64_t> VertexTriangleOffsets;
    std::vector<int> VertexTriangleIndex;
  };
  /// Builds `connectivity`'s adjacency for the points of this mesh; returns the mean edge length.
  double BuildAdjacency(TriangleConnectivity& connectivity) const;
  /// Points the raw views below at Connectivity's arrays (one load per lookup, as with members).
  void ViewConnectivity();

  std::vector<Eigen::Vector3d> Points;
  std::shared_ptr<const TriangleConnectivity> Connectivity;
  const std::array<int, 3>* TriangleData = nullptr;
  const std::int64_t* NeighborOffsets = nullptr;
  const int* NeighborIndex = nullptr;
  const std::int64_t* VertexTriangleOffsets = nullptr;
  const int* VertexTriangleIndex = nullptr;
  double MeanEdgeLength = 0.0;
};

} // namespace meshskeleton

#endif
