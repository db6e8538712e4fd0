// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file PatchSmoothing.h
 * @brief Relaxes the new vertices of a hole patch towards the mean of their neighbors, the rest
 *        of the mesh held fixed: a refined patch of a filled hole becomes a smooth membrane over
 *        the hole instead of a split fan, with even triangles.
 */
#ifndef MeshSkeleton_PatchSmoothing_h
#define MeshSkeleton_PatchSmoothing_h

#include "TriangleMesh.h"

#include <vector>

namespace meshskeleton
{

/// The points of `mesh` after `iterations` umbrella (uniform Laplacian) steps of the vertices
/// marked in `free`; the others stay.
std::vector<Eigen::Vector3d> SmoothPatchVertices(
  const TriangleMesh& mesh, const std::vector<char>& free, int iterations);

} // namespace meshskeleton

#endif
