// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file LongEdgeSplitting.h
 * @brief Splits the edges of a triangle mesh that are much longer than its mean edge, for the
 * heat method's sake; the original vertices keep their indices.
 *
 * The heat method's time step follows the mean edge length h (t = m h^2). On a mesh with long
 * thin triangles (decimated or CAD-like: long edges beside much shorter ones) the heat hardly
 * crosses the long triangles in that time, and the distances there are far off. Splitting those
 * edges at their midpoints until none is longer than a few h gives the heat a mesh it can cross,
 * on the same surface.
 *
 * Each pass splits every edge longer than the limit (a new vertex at its midpoint, shared by
 * both triangles of the edge) and cuts each triangle by the number of its split edges: 1 -> 2
 * triangles, 2 -> 3 (the quadrilateral left by the shorter diagonal), 3 -> 4. Windings are
 * kept. Passes repeat until no edge is too long or MaximumPasses is reached; each one halves the
 * longest edges.
 */
#ifndef MeshSkeleton_LongEdgeSplitting_h
#define MeshSkeleton_LongEdgeSplitting_h

#include "TriangleMesh.h"

namespace meshskeleton
{

struct LongEdgeSplittingResult
{
  /// The split mesh: the input's vertices first (same indices), then the midpoints.
  TriangleMesh Mesh;
  int NumberOfAddedVertices = 0;
  int NumberOfPasses = 0;
  /// A pass was left out because it would have added more than the allowed vertices.
  bool Truncated = false;
};

/**
 * Splits the edges of `mesh` longer than `maximumLength` (> 0), at most `maximumPasses` times
 * and without adding more than `maximumAddedVertices` vertices (< 0: as many as the mesh has):
 * a pass that would exceed it is not made, so that one huge triangle among small ones cannot
 * make the memory explode (each pass can quadruple it). Returns the mesh unchanged (no added
 * vertex) when no edge is that long.
 */
LongEdgeSplittingResult SplitLongEdges(const TriangleMesh& mesh, double maximumLength,
  int maximumPasses = 16, long long maximumAddedVertices = -1);

} // namespace meshskeleton

#endif
