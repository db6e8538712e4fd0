// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file TriangleOrientation.h
 * @brief Windings made consistent and outward: every inside test (winding number) and the
 *        concave-crease weights of later stages read the triangles' winding.
 */
#ifndef MeshSkeleton_TriangleOrientation_h
#define MeshSkeleton_TriangleOrientation_h

#include "MeshTopology.h"
#include "TriangleMesh.h"

#include <array>
#include <vector>

namespace meshskeleton
{

struct TriangleOrientation
{
  /// The triangles of the mesh in their order, with their new windings.
  std::vector<std::array<int, 3>> Triangles;
  /// Whether any triangle's corners moved (a triangle turned twice keeps its winding, not its
  /// first corner).
  bool CornersChanged = false;
  /// Triangles wound against the input.
  long long NumberOfReorientedTriangles = 0;
};

/**
 * Orients the triangles of `mesh`, whose topology is `topology`, in two steps:
 * - when some edge is crossed the same way by its two triangles (files whose faces were
 *   shuffled), each connected patch is made consistent as vtkPolyDataNormals' consistency
 *   traversal does (without splitting): from each triangle not yet reached, in order, a wave
 *   crosses the edges (non-manifold ones too) and reverses the corners of each triangle reached
 *   against the one it is reached from, so (a, b, c) becomes (c, b, a);
 * - a closed component wound clockwise (normals inwards: signed volume < 0) is turned round,
 *   (a, b, c) becoming (a, c, b), since on such a mesh a skeleton reads as outside and moving
 *   points inside pushes them out. An open component keeps its overall winding.
 */
TriangleOrientation OrientTriangles(const TriangleMesh& mesh, const MeshTopology& topology);

} // namespace meshskeleton

#endif
