// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file TriangleOrientation.h
 * @brief Closed components turned outward, and the triangles whose winding that and the
 *        consistency step changed: every inside test (winding number) and the concave-crease
 *        weights of later stages read the triangles' winding.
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
 * Turns outward the closed components of `mesh`, whose topology is `topology`, from
 * `consistentTriangles`: the triangles of `mesh` in their order, with the windings that the
 * consistency step gave them (vtkMeshPreparation runs vtkPolyDataNormals' consistency traversal
 * when `topology` has inconsistent edges; otherwise they are the triangles of `mesh`). A closed
 * component wound clockwise (normals inwards: signed volume < 0) is turned round, (a, b, c)
 * becoming (a, c, b), since on such a mesh a skeleton reads as outside and moving points inside
 * pushes them out. An open component keeps its overall winding. The reoriented triangles are
 * those wound, in the end, against `mesh`.
 */
TriangleOrientation OrientTriangles(const TriangleMesh& mesh, const MeshTopology& topology,
  std::vector<std::array<int, 3>> consistentTriangles);

} // namespace meshskeleton

#endif
