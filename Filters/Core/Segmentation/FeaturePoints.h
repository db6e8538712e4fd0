// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file FeaturePoints.h
 * @brief Prominent feature points PF_1..PF_k (Sun, Pan, Wei, section 4, after Katz, Leifman and
 *        Tal 2005): vertices on the convex hull of S_MDS that are local maxima of the sum of
 *        geodesic distances.
 *
 * Step 1, the geodesic sum (paper: "the sum of the geodesic distance to any other vertex"),
 * without all pairs. With L landmark rows delta(l, v) (LandmarkMDSResult::LandmarkDistances),
 * every landmark l stands for its geodesic Voronoi cell V_l (the vertices nearer to l than to
 * any other landmark, read off the same rows) of area A_l (lumped vertex areas):
 *     GeodesicSum(v) = sum_l A_l delta(l, v) / sum_l A_l      (area-weighted mean distance)
 * which is the Riemann sum of the integral of delta(v, .) over the surface, normalized by the
 * area so that it does not depend on the mesh resolution; GeodesicSums are then divided by
 * their maximum (values in (0, 1]). Cost O(N L), no extra geodesic row.
 *
 * Step 2, feature points. D = the largest landmark distance (a diameter estimate: farthest-
 * point landmarks include the extremities), rho = NeighborhoodFraction * D. A vertex v is a
 * feature point when
 *  (a) it is a maximum of GeodesicSum over its geodesic ball of radius rho (edge-graph Dijkstra
 *      on the original coordinates, ties broken by vertex id),
 *  (b) a vertex of the convex hull of S_MDS lies within HullToleranceFraction * rho of it
 *      (the exact maximum of a sampled function need not be a hull vertex itself; the paper's
 *      "resides on the convex hull" with a tolerance of a few edges), and
 *  (c) its topographic prominence relative to the range of the sums is at least
 *      MinimumProminence. Prominence (0-dimensional persistence) is how far the sum must drop
 *      on the way from v to any higher vertex: sweeping the vertices by decreasing sum with a
 *      union-find, v's component dies when it meets one with a higher peak. Flat bumps of the
 *      body and kinks left by the landmark cones have a tiny prominence, tips a large one,
 *      whatever the resolution; the global maximum gets max - min.
 * Candidates are the one-ring maxima, visited by decreasing sum; (a) rejects a candidate as soon
 * as its ball reaches a larger sum. Two maxima of (a) cannot lie within rho of each other, so the
 * near-duplicate merge (keep the larger sum) is only needed for ties; it is done explicitly.
 *
 * Fine features (FineFeatures = true): the paper notes (section 6) that small features such as
 * ears and beaks are "shielded by the more prominent neighbouring extreme points" because the
 * neighborhood is large. This option uses FineNeighborhoodFraction instead; the hull and
 * prominence tests are unchanged (a lower prominence threshold would admit bumps of the body).
 */
#ifndef MeshSkeleton_FeaturePoints_h
#define MeshSkeleton_FeaturePoints_h

#include <Eigen/Core>
#include <string>
#include <vector>

namespace meshskeleton
{

class TriangleMesh;

struct FeaturePointParameters
{
  /// rho = NeighborhoodFraction * D: small enough that two limb tips are never within rho of
  /// each other; the bumps of the body it lets through are rejected by the prominence test.
  double NeighborhoodFraction = 0.1;
  /// A hull vertex of S_MDS must lie within this fraction of rho from the maximum.
  double HullToleranceFraction = 0.25;
  /// Topographic prominence / (max - min over the mesh) must reach this: above the flat maxima
  /// of the body, well below small ears, elbows of folded limbs and limb tips.
  double MinimumProminence = 0.05;
  /// Small features: use FineNeighborhoodFraction for rho.
  bool FineFeatures = false;
  double FineNeighborhoodFraction = 0.04;
};

struct FeaturePointResult
{
  bool Success = false;
  std::string Error;
  /// Feature point vertex ids, by decreasing geodesic sum.
  std::vector<int> FeaturePointIds;
  /// Their normalized geodesic sums and prominences (relative to the range of the sums).
  std::vector<double> FeaturePointSums;
  std::vector<double> FeaturePointProminences;
  /// Per vertex: normalized geodesic sum in (0, 1] (step 1).
  std::vector<double> GeodesicSums;
  /// Vertices of the convex hull of S_MDS.
  std::vector<int> HullVertexIds;
  double MaximumGeodesicDistance = 0.0; ///< D
  double NeighborhoodRadius = 0.0;      ///< rho
  int NumberOfCandidates = 0;           ///< one-ring maxima examined
};

/**
 * Step 1 only: normalized geodesic sums from landmark rows (L x N, row l = distances from
 * landmark l). Returns an empty vector when the sizes do not match or a row is not finite.
 */
std::vector<double> EstimateGeodesicSums(const TriangleMesh& mesh,
  const Eigen::MatrixXf& landmarkDistances, std::vector<double>* voronoiAreas = nullptr);

/// Steps 1 and 2. `embedding` is S_MDS (N x 3), `landmarkDistances` L x N.
FeaturePointResult ComputeFeaturePoints(const TriangleMesh& mesh, const Eigen::MatrixX3d& embedding,
  const Eigen::MatrixXf& landmarkDistances, const FeaturePointParameters& parameters = {});

} // namespace meshskeleton

#endif
