// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file EdgeGraphDijkstra.h
 * @brief Multi-source Dijkstra on a mesh's edge graph (edge length = Euclidean length): the one
 *        search behind the Dijkstra geodesics, geodesic balls, Voronoi splits, distances to a
 *        region and searches that stop at their targets.
 *
 * A lazy-deletion binary heap: stale entries are skipped when popped, which is cheaper than a
 * decrease-key heap on mesh graphs (degree ~6). Vertices are settled in increasing distance;
 * ties are settled by increasing vertex index.
 */
#ifndef MeshSkeleton_EdgeGraphDijkstra_h
#define MeshSkeleton_EdgeGraphDijkstra_h

#include "Infinity.h"

#include <functional>
#include <vector>

namespace meshskeleton
{

class TriangleMesh;

/// What a search may enter, how far it goes, and what it reports. Every member is optional.
struct EdgeGraphSearch
{
  /// Vertices farther than this from every source are not reached (their distance stays as it
  /// was).
  double MaximumDistance = Infinity;
  /// When set, the search enters a vertex only when this returns true for it and the distance
  /// it would get (the sources are always entered).
  std::function<bool(int vertex, double distance)> CanEnter;
  /// When set, called once per settled vertex in increasing distance; returning false stops the
  /// search (the vertices already reached keep their tentative distances).
  std::function<bool(int vertex, double distance)> Settle;
  /// When set (one entry per vertex, the sources' entries filled by the caller), each reached
  /// vertex gets the entry of the vertex it was reached from: the source it is nearest to.
  std::vector<int>* Owner = nullptr;
  /// When set, every vertex whose distance the search set is appended, so that a caller reusing
  /// its distance array can reset just those (a small ball on a large mesh).
  std::vector<int>* Touched = nullptr;
  /// When set, the length of the edge to each neighbor in TriangleMesh's neighbor order
  /// (lengths[k] for NeighborsBegin(0) + k), precomputed by a caller that searches many times;
  /// otherwise lengths are computed on the fly.
  const std::vector<double>* EdgeLengths = nullptr;
};

/**
 * Runs the search from `sources` (their distance becomes 0; indices outside the mesh and repeated
 * sources are ignored) over `distance`, which must hold one entry per vertex: +inf where not
 * reached, or an earlier search's distances, which the search only lowers.
 */
void RunEdgeGraphDijkstra(const TriangleMesh& mesh, const std::vector<int>& sources,
  std::vector<double>& distance, const EdgeGraphSearch& search = EdgeGraphSearch());

/// The edge-graph distances from the nearest of `sources` to every vertex (+inf where none
/// reaches, or beyond `maximumDistance`).
std::vector<double> ComputeEdgeGraphDistances(
  const TriangleMesh& mesh, const std::vector<int>& sources, double maximumDistance = Infinity);

/// The lengths of every vertex's edges in TriangleMesh's neighbor order (EdgeGraphSearch's
/// EdgeLengths).
std::vector<double> ComputeNeighborEdgeLengths(const TriangleMesh& mesh);

} // namespace meshskeleton

#endif
