// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file DroppedTriangles.h
 * @brief The triangles a prepared mesh does without: degenerate ones, which make the Laplacian
 *        and the edge topology meaningless, and repeated ones.
 */
#ifndef MeshSkeleton_DroppedTriangles_h
#define MeshSkeleton_DroppedTriangles_h

#include "TriangleMesh.h"

#include <vector>

namespace meshskeleton
{

/// 1 for each triangle of `mesh` to drop: a corner repeated, an area at most `minimumArea`, or
/// the same corners (in any order) as an earlier triangle; 0 for the triangles to keep.
std::vector<char> FindDroppedTriangles(const TriangleMesh& mesh, double minimumArea);

} // namespace meshskeleton

#endif
