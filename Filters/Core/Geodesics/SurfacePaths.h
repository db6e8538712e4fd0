// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file SurfacePaths.h
 * @brief Shortest paths across triangles: discrete gradient descent of a distance field from a
 * target vertex down to the nearest seed.
 *
 * The distance field is linear in each triangle. From the target the tracer walks straight
 * along -grad d through a triangle to the next edge (or vertex), crosses, and repeats until it
 * reaches a triangle containing a seed, then goes straight to that seed. Where the descent
 * direction leaves no triangle (valleys of the field, saddles, zero gradient), it slides along
 * the edge or takes the steepest-descent edge to a neighboring vertex. Every step lowers the
 * interpolated distance and the number of steps is bounded, so tracing always terminates; if
 * the bound is hit, the rest is done by steepest descent along edges (which strictly decreases
 * the vertex distance, hence also terminates).
 *
 * With an accurate field (exact or heat geodesics) the length of the path approximates the
 * distance of the target; with Dijkstra distances the path follows the edge metric instead.
 */
#ifndef MeshSkeleton_SurfacePaths_h
#define MeshSkeleton_SurfacePaths_h

#include <Eigen/Core>
#include <vector>

namespace meshskeleton
{

class TriangleMesh;

/// A point of a surface path: on vertex VertexA (VertexB = -1, Parameter = 0), or on edge
/// (VertexA, VertexB) at Position = (1 - Parameter) * A + Parameter * B.
struct SurfacePathPoint
{
  Eigen::Vector3d Position = Eigen::Vector3d::Zero();
  int VertexA = -1;
  int VertexB = -1;
  double Parameter = 0.0;
  /// Triangle the path crosses when leaving this point towards the next one (-1 at the end or
  /// when moving along an edge).
  int Triangle = -1;

  bool IsVertex() const { return this->VertexB < 0; }
};

struct SurfacePath
{
  /// Ordered from the seed (first point) to the target vertex (last point).
  std::vector<SurfacePathPoint> Points;
  /// True when the path ends on a seed (false: descent stuck at a local minimum of the field,
  /// e.g. target in a component without seed, or an inaccurate field).
  bool ReachedSeed = false;
  /// True when edge steepest descent had to be used for part of the path.
  bool UsedEdgeFallback = false;

  /// Sum of the segment lengths.
  double ComputeLength() const;
};

/**
 * Traces the descent path of `distances` (one value per vertex, e.g. from a GeodesicSolver
 * with these `seeds`) from `target` to the nearest seed. A target that is a seed gives a
 * one-point path; a target with non-finite distance gives a one-point path with
 * ReachedSeed = false. Thread-safe (reads only).
 */
SurfacePath TraceSurfacePath(const TriangleMesh& mesh, const std::vector<double>& distances,
  const std::vector<int>& seeds, int target);

} // namespace meshskeleton

#endif
