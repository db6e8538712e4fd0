// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file PatchFairing.h
 * @brief Fairs the new vertices of a hole patch, the rest of the mesh held fixed: they minimize
 *        the squared uniform Laplacian (a discrete thin plate) over the patch and the ring
 *        around it, so the patch continues the surface's slope across the loop (a cut-off limb
 *        tip is closed by a dome, not a flat lid) with even triangles.
 */
#ifndef MeshSkeleton_PatchFairing_h
#define MeshSkeleton_PatchFairing_h

#include "TriangleMesh.h"

#include <vector>

namespace meshskeleton
{

/// The points of `mesh` with the vertices marked in `free` faired (see the file comment); the
/// others stay. Unchanged when the system is singular (a free vertex with no fixed vertex
/// within two edges of its patch).
std::vector<Eigen::Vector3d> FairPatchVertices(
  const TriangleMesh& mesh, const std::vector<char>& free);

} // namespace meshskeleton

#endif
