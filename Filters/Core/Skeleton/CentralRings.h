// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file CentralRings.h
 * @brief The "central rings" of a core component S_0 (paper, section 5.3): centroids of slabs
 *        cut across the longest principal axis, the skeleton of a core whose center of gravity
 *        lies outside it.
 *
 * From the moments m_pqr = (1/n) sum_i x_i^p y_i^q z_i^r of the core's vertices, the first
 * moments give the gravity center O and the second (central) moments the covariance, whose
 * eigenvectors sorted by decreasing eigenvalue are the axes A, B, C. The vertices are cut by
 * planes parallel to the base plane OBC into m slabs of thickness h0 along A; slab t is the
 * central ring H^0_t and its centroid Center(H^0_t) a skeleton point. The centers are returned
 * in order along A, each with a radius: the mean distance from the center to the slab's
 * vertices.
 *
 * Choice of h0 (scale-free): h0 = (extent of the vertices along A) / m, m = NumberOfRings
 * (default 20, the middle of the paper's 20-30 node rings), lowered so that the average slab holds
 * at least MinimumVerticesPerRing vertices. A slab with fewer vertices than that (a sparse end, a
 * gap) is merged into the next one, so no center rests on one or two vertices. Both rules depend
 * only on the shape's proportions and vertex count, never on its units.
 *
 * Limitation (the paper's own): the centers stay inside the core only if each slab cuts it once;
 * a bent core (a centaur's upright torso on its horse body) puts two arms in one slab and its
 * centers on the chord. Cutting on the pose-invariant S_MDS, where geodesic distances straighten
 * the bend, and measuring the centers in the posed mesh (centerPositions) avoids that. Check the
 * centers with InsideMesh.h when that matters.
 */
#ifndef MeshSkeleton_CentralRings_h
#define MeshSkeleton_CentralRings_h

#include <Eigen/Core>
#include <string>
#include <vector>

namespace meshskeleton
{

struct CentralRingsParameters
{
  /// m, the number of slabs across the longest axis before sparse slabs are merged.
  int NumberOfRings = 20;
  /// Fewest vertices a central ring may hold (see the file comment).
  int MinimumVerticesPerRing = 8;
};

/// Gravity center, principal axes (columns by decreasing second moment, deterministic signs,
/// right-handed) and standard deviations along them.
struct PrincipalAxes
{
  bool Success = false;
  Eigen::Vector3d Center = Eigen::Vector3d::Zero();
  Eigen::Matrix3d Axes = Eigen::Matrix3d::Identity();
  Eigen::Vector3d Deviations = Eigen::Vector3d::Zero();
};

/**
 * Principal axes of `positions`, weighted by `weights` (one per position, e.g. lumped vertex
 * areas) when given. Weighted by area, the deviations follow the surface rather than its
 * sampling: a UV sphere's vertices crowd at its poles, and unweighted its deviations differ.
 * Fails (Success false) on empty or non-finite input, negative weights, weights
 * that sum to zero or a size mismatch.
 */
PrincipalAxes ComputePrincipalAxes(
  const std::vector<Eigen::Vector3d>& positions, const std::vector<double>* weights = nullptr);

struct CentralRingsResult
{
  bool Success = false;
  std::string Error;
  /// Center(H^0_t), ordered by increasing coordinate along Axes.col(0).
  std::vector<Eigen::Vector3d> Centers;
  /// Mean distance from each center to the vertices of its ring.
  std::vector<double> Radii;
  /// Number of vertices in each ring.
  std::vector<int> VertexCounts;
  /// Ring of every input vertex (index into Centers).
  std::vector<int> RingOfVertex;
  /// Gravity center O (first moments).
  Eigen::Vector3d GravityCenter = Eigen::Vector3d::Zero();
  /// Columns A, B, C: principal axes by decreasing second moment (right-handed).
  Eigen::Matrix3d Axes = Eigen::Matrix3d::Identity();
  /// Standard deviations along A, B, C (square roots of the central second moments).
  Eigen::Vector3d AxisDeviations = Eigen::Vector3d::Zero();
  /// h0 actually used, in the input's units.
  double SlabThickness = 0.0;
};

/**
 * Central rings of the vertex set `positions` (the core's vertex positions). With
 * `centerPositions` (one per vertex, e.g. the core's original coordinates when `positions` are
 * its S_MDS coordinates), the slabs, gravity center, axes, deviations and thickness are those of
 * `positions` but each ring's center and radius are measured on `centerPositions`: the rings are
 * cut across the core's intrinsic long axis and their centers sit in the posed mesh. Fails for
 * fewer than MinimumVerticesPerRing vertices, non-finite input or a size mismatch.
 */
CentralRingsResult ComputeCentralRings(const std::vector<Eigen::Vector3d>& positions,
  const CentralRingsParameters& parameters = {},
  const std::vector<Eigen::Vector3d>* centerPositions = nullptr);

} // namespace meshskeleton

#endif
