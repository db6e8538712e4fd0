// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file MeshSimplification.h
 * @brief The proxy of a large connected mesh (MeshProxy.h) for vtkMeshSkeleton: simplified by
 *        meshoptimizer's quadric edge collapses, checked to be one closed manifold component of
 *        its source's genus, with the mesh vertex of each proxy vertex (internal to
 *        MeshSkeleton::Filters; it uses no VTK, but the cores depend on no simplification
 *        library).
 *
 * meshoptimizer rather than vtkQuadricDecimation or vtkDecimatePro, which keep the topology but
 * take tens of seconds on a mesh of half a million vertices, and vtkQuadricClustering, which is
 * linear but leaves non-manifold edges at every resolution (figures in DESIGN.md, Multi-resolution
 * pipeline).
 */
#ifndef MeshSkeleton_MeshSimplification_h
#define MeshSkeleton_MeshSimplification_h

#include "MeshProxy.h"

#include <string>

namespace meshskeleton
{

/**
 * Fills `proxy` with a simplification of `mesh` (one connected closed manifold triangle mesh)
 * to about `numberOfVertices` vertices. The simplification keeps a subset of `mesh`'s vertices,
 * so that NearestMeshVertex names the same points. What the collapses fold onto the
 * surface (coincident triangle pairs, closed pockets hanging on an edge) is removed, and the flat
 * triangles they leave (three kept vertices in a row) are flipped or collapsed away, or, where
 * neither keeps the surface manifold and unfolded, their middle vertex, else an end, moves to the
 * mean of its neighbors (the one case where a proxy vertex is not exactly at its mesh vertex).
 * Returns false, with `reason` set (starting "its simplification"), when the result is not one
 * closed manifold component with `mesh`'s Euler characteristic and no flat triangle.
 */
bool MakeMeshProxy(
  const TriangleMesh& mesh, int numberOfVertices, MeshProxy& proxy, std::string& reason);

} // namespace meshskeleton

#endif
