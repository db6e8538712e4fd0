// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file MeshTopology.h
 * @brief The topology of a triangle mesh that vtkMeshPreparation reports: connected components,
 *        boundary loops, non-manifold edges, Euler characteristic and genus.
 */
#ifndef MeshSkeleton_MeshTopology_h
#define MeshSkeleton_MeshTopology_h

#include "TriangleMesh.h"

#include <vector>

namespace meshskeleton
{

struct MeshTopology
{
  /// Component of every vertex: connected through the triangles' edges, numbered in the order of
  /// their smallest vertex. A vertex that no triangle uses is a component of its own.
  std::vector<int> ComponentOfVertex;
  int NumberOfComponents = 0;
  /// 1 for each component with a boundary edge.
  std::vector<char> ComponentIsOpen;
  /// Undirected edges of the triangles.
  long long NumberOfEdges = 0;
  /// Connected pieces of the boundary edges (edges of one triangle).
  int NumberOfBoundaryLoops = 0;
  /// Edges of three triangles or more.
  long long NumberOfNonManifoldEdges = 0;
  /// Vertices where the boundary touches itself (more than two boundary edges): the rims of
  /// several holes meet there, and the loop count above, which joins them, says nothing of the
  /// genus.
  long long NumberOfPinchVertices = 0;
  /// Edges of two triangles that cross them the same way: windings against each other.
  long long NumberOfInconsistentEdges = 0;
  /// chi = V - E + F.
  long long EulerCharacteristic = 0;
  /// g = (2 C - chi - B) / 2, summed over the components; -1 (undefined) when the mesh has
  /// non-manifold edges or pinch vertices, or 2 C - chi - B is negative or odd.
  long long Genus = 0;
};

/// The topology of `mesh`, whose triangles have three distinct corners.
MeshTopology AnalyzeMeshTopology(const TriangleMesh& mesh);

} // namespace meshskeleton

#endif
