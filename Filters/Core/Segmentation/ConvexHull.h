// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file ConvexHull.h
 * @brief Vertices of the convex hull of a 3-D point set, through the reentrant qhull library
 *        (libqhull_r), robust to degenerate input.
 *
 * Used twice by the segmentation: the feature points lie on the hull of S_MDS, and the core is
 * the set of vertices whose spherical mirror lies on the hull of the mirrored points.
 *
 * Degenerate input is handled before qhull sees it, because qhull's 3-D hull needs a full-
 * dimensional initial simplex: the points' extent is measured along their principal axes
 * (SVD of the centered points); a set that is flat (third extent below RelativeFlatness times
 * the first) is hulled in 2-D in its plane, a set that is a segment contributes its two extreme
 * points, a single repeated point contributes one. Precision errors of the 3-D hull are retried
 * once with joggled input (qhull option QJ). qhull's error messages are captured, never printed,
 * and returned in Error; nothing throws or exits.
 */
#ifndef MeshSkeleton_ConvexHull_h
#define MeshSkeleton_ConvexHull_h

#include <Eigen/Core>
#include <string>
#include <vector>

namespace meshskeleton
{

struct ConvexHullResult
{
  bool Success = false;
  /// qhull's message (or the reason of the failure); empty on success.
  std::string Error;
  /// Row indices of the input points that are hull vertices, increasing. Points that lie on a
  /// facet or an edge without being a corner are not vertices.
  std::vector<int> VertexIds;
  /// Dimension the hull was computed in: 3, or 2 / 1 / 0 for flat, collinear, single-point input.
  int Dimension = 0;
  /// True when the 3-D hull needed joggled input (QJ) after a precision error.
  bool Joggled = false;
  /// 3-D hulls with ComputeFacetPlanes: one row per facet (n_x, n_y, n_z, offset), unit outward
  /// normal, n.x + offset <= 0 inside. Empty otherwise.
  std::vector<Eigen::Vector4d> FacetPlanes;
  /// With ComputeFacetPlanes: the facets sharing a ridge with each facet (indices into
  /// FacetPlanes).
  std::vector<std::vector<int>> FacetNeighbors;
};

struct ConvexHullParameters
{
  /// A point set whose extent along its third (second) principal axis is below this fraction of
  /// the first is treated as flat (collinear).
  double RelativeFlatness = 1e-9;
  /// Also return the facet planes and their adjacency (3-D hulls only).
  bool ComputeFacetPlanes = false;
};

/// Hull vertices of the rows of `points` (N x 3). Fails only for non-finite coordinates,
/// an empty set or an internal qhull error (Error says which).
ConvexHullResult ComputeConvexHullVertices(
  const Eigen::MatrixX3d& points, const ConvexHullParameters& parameters = {});

/**
 * Gauge (Minkowski functional) of the hull about an interior point c: for each row p of
 * `points`, |p - c| / |b - c| where b is the point where the ray from c through p leaves the
 * hull (1 on the boundary, below 1 inside, 0 at c). Needs a 3-D `hull` with facet planes.
 *
 * How: with d_f = -(n_f.c + offset_f) > 0 the distance from c to facet f, the gauge is
 * max_f (n_f / d_f).(p - c), a linear function maximized over the polar polytope, whose vertices
 * are the n_f / d_f and whose edges join ridge-sharing facets. A linear function on a polytope
 * has no local maxima on the vertex graph other than the global one, so a greedy climb along
 * facet neighbors is exact; queries are visited in the order of `order` (e.g. a breadth-first
 * order on the mesh), each starting from the facet that answered `startFrom[i]` (-1: facet 0),
 * so a climb takes a few steps. Returns an empty vector when c is not strictly inside.
 */
std::vector<double> ComputeHullGauge(const ConvexHullResult& hull, const Eigen::Vector3d& center,
  const Eigen::MatrixX3d& points, const std::vector<int>& order, const std::vector<int>& startFrom);

} // namespace meshskeleton

#endif
