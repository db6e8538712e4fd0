// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file MeshComponents.h
 * @brief Connected components of a triangle mesh, and extraction of one as a mesh of its own:
 *        the stages that need a connected surface (MDS, segmentation, skeleton) run per component.
 */
#ifndef MeshSkeleton_MeshComponents_h
#define MeshSkeleton_MeshComponents_h

#include "TriangleMesh.h"

#include <vector>

namespace meshskeleton
{

/// Connected components through shared triangle vertices. Components are numbered in the order
/// of their smallest vertex id, and list their vertices in increasing order; vertices used by
/// no triangle belong to none (component -1).
struct MeshComponents
{
  std::vector<int> ComponentOfVertex;
  std::vector<std::vector<int>> Vertices;
  /// Triangles of each component, in increasing order.
  std::vector<std::vector<int>> Triangles;
};

MeshComponents FindMeshComponents(const TriangleMesh& mesh);

/// Number of connected pieces (through mesh edges) of the vertices whose `labels` entry is
/// `label`: a segment should be one piece.
int CountLabelPieces(const TriangleMesh& mesh, const std::vector<int>& labels, int label);

/// The same for every label l in [firstLabel, lastLabel] at once (entry l - firstLabel; empty
/// when lastLabel < firstLabel); vertices of other labels are in no piece.
std::vector<int> CountLabelPieces(
  const TriangleMesh& mesh, const std::vector<int>& labels, int firstLabel, int lastLabel);

/// The triangles of component `component`, renumbered to its vertex list; `localIndex` (resized
/// to the mesh's vertex count) maps a mesh vertex of the component to its index there.
TriangleMesh ExtractMeshComponent(const TriangleMesh& mesh, const MeshComponents& components,
  int component, std::vector<int>& localIndex);

} // namespace meshskeleton

#endif
