// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file MeshProxy.h
 * @brief The simplified stand-in of a large mesh on which the pipeline's intrinsic analysis runs
 *        (SkeletonPipelineParameters::ProxyVertices), and the transfer of its segmentation back
 *        onto the mesh.
 *
 * The geodesic metric, S_MDS, the feature points and the core/branch split are properties of the
 * shape's parts, which a simplification with a few tens of thousands of vertices keeps; the
 * node rings, their centers and the inside test need the full surface. The proxy itself is made
 * outside the cores (the filters simplify with a library, see
 * Filters/Private/MeshSimplification.h); the correspondence it comes with is a nearest vertex each
 * way.
 */
#ifndef MeshSkeleton_MeshProxy_h
#define MeshSkeleton_MeshProxy_h

#include "Parallel.h"
#include "ProminentSegmentation.h"
#include "TriangleMesh.h"

#include <Eigen/Core>
#include <vector>

namespace meshskeleton
{

struct MeshProxy
{
  /// The simplified surface: one closed manifold component, of its source's genus.
  TriangleMesh Mesh;
  /// Per proxy vertex: the source vertex nearest to it (the one it was, for a simplification
  /// that keeps a subset of the source's vertices).
  std::vector<int> NearestMeshVertex;
};

/// Per vertex of `mesh`, the proxy's source: the proxy vertex nearest to it along the mesh's
/// edges (one multi-source Dijkstra search from the NearestMeshVertex of every proxy vertex).
/// The pipeline runs it beside the proxy's segmentation, which it does not need.
std::vector<int> FindNearestProxyVertices(const TriangleMesh& mesh, const MeshProxy& proxy);

/**
 * `proxySegmentation` (of `proxy.Mesh`) carried onto `mesh`, the proxy's source. Each vertex of
 * `mesh` takes its closest point on the triangles around its nearest proxy vertex
 * (`nearestProxyVertex`, FindNearestProxyVertices): its label is
 * that of the triangle's corner nearest to the point, its geodesic sum and its row of
 * `embedding` (out: one row per vertex of `mesh`, from `proxyEmbedding`, one row per proxy
 * vertex) are interpolated there. The triangle labels, LOOP_i and their counts are recomputed on
 * `mesh`; feature points move to their nearest vertices of `mesh`; the figures (sums, radii,
 * counts, seconds) are the proxy's.
 */
ProminentSegmentationResult TransferProxySegmentation(const TriangleMesh& mesh,
  const MeshProxy& proxy, const std::vector<int>& nearestProxyVertex,
  const ProminentSegmentationResult& proxySegmentation, const Eigen::MatrixX3d& proxyEmbedding,
  Eigen::MatrixX3d& embedding, const ParallelFor& parallelFor = ParallelFor());

} // namespace meshskeleton

#endif
