// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file PrincipalCurve.h
 * @brief Soft k-segments principal curve (Verbeek, Vlassis, Kröse 2001): a polygonal line through
 *        the middle of a weighted 3-D point cloud, used for the skeleton of the core S_0.
 *
 * Written from the published description of the method:
 * 1. Segments. Each of the k segments s is a local principal component: center m_s (weighted
 *    mean), direction u_s (first eigenvector of the weighted covariance), length 3 sigma_s
 *    (sigma_s^2 the first eigenvalue), i.e. end points m_s -+ 1.5 sigma_s u_s, as in the paper.
 *    Points are assigned softly: responsibility r_is proportional to exp(-d(x_i, s)^2 /
 *    (2 sigma^2)), d the Euclidean distance to the segment, sigma^2 re-estimated every iteration
 *    from the residual (EM of an isotropic "tube" noise model, 2 orthogonal dimensions). As
 *    sigma -> 0 this is the hard k-segments (Voronoi regions of the segments).
 * 2. Insertion. Starting from one segment (global PCA), a segment is inserted where it reduces
 *    the total squared distance most: for candidate data points x_c, the set V_c of points closer
 *    to x_c than to their nearest segment gets its own PCA segment, and the candidate with the
 *    largest reduction of sum_i w_i min_s d(x_i, s)^2 wins. EM then re-fits all segments.
 * 3. Connection. The k segments are joined into one polygonal line by a Hamiltonian path over
 *    their 2k end points in which every segment is an edge: the cost of a connecting edge e is
 *    |e| + lambda * L * (a1 + a2), a1, a2 the turning angles (radians) where e meets the two
 *    segments and L the mean segment length, which makes lambda scale-free. The path is solved
 *    exactly (Held-Karp dynamic programming over segments and orientations) for k <=
 *    MaximumExactSegments, otherwise greedily and improved by 2-opt and or-opt moves.
 *    Optional fixed end points are extra terminals the path must start / end at (e.g. the centers
 *    of the connecting rings LOOP_i); a segment overshooting a fixed end is cut back to the end's
 *    projection, so the line does not double back.
 * 4. Number of segments. After each insertion the polygonal line's weighted mean squared
 *    distance E_k is measured; a line replaces the best one only if E drops by
 *    MinimumRelativeImprovement per added segment (default: the BIC price of a segment), and
 *    insertion ends after two insertions without such a drop or at MaximumNumberOfSegments.
 *
 * Additions to the paper, each found necessary on noisy test curves (TestSkeletonCurveCores):
 * - A segment whose hard-assigned points leave a gap wider than 4 sigma along it (a chord
 *   spanning two separate parts of the cloud) is split into the PCA segments of the two sides.
 * - Of two overlapping nearly parallel segments (or a blob shorter than the tube beside a
 *   segment) the shorter is removed: soft EM can settle with two segments on one stretch.
 * - Consecutive nearly parallel segments that overlap slightly are joined at the midpoint of the
 *   overlap, and the backward hop between them costs only the turn between the segments;
 *   otherwise its near-pi angles would forbid the natural order.
 * - Free ends (no fixed end point) are extended to the farthest projection of their data: a
 *   3-sigma segment covers only 87% of a uniform run, and a noisy straight line would otherwise
 *   take three segments instead of one.
 *
 * Deterministic: candidates are taken by a fixed stride and no random numbers are used. Cost is
 * O(n k) per EM iteration and O(C n) per insertion (C <= MaximumInsertionCandidates).
 */
#ifndef MeshSkeleton_PrincipalCurve_h
#define MeshSkeleton_PrincipalCurve_h

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

namespace meshskeleton
{

struct PrincipalCurveParameters
{
  /// Upper bound on k, the number of line segments. 10 bends a core far more than its shapes
  /// need and keeps the exact ordering cheap.
  int MaximumNumberOfSegments = 10;
  /// Smoothing lambda: weight of the turning angles against the length of connecting edges, in
  /// units of the mean segment length per radian. 0 orders by proximity alone; larger values
  /// prefer straighter lines.
  double Smoothing = 1.0;
  /// Price of a segment: a line with more segments replaces the best one only if its mean
  /// squared distance is lower by this fraction per added segment, and insertion ends after two
  /// insertions without such a gain. Negative (default): the Bayesian information criterion of
  /// the tube-noise model, 1 - exp(-3 ln(n) / n) for n effective points ((sum w)^2 / sum w^2):
  /// 5.5% for 300 points, 3.2% for 600, 36% for 20. That stops on noise but not on bends,
  /// without a unit-bearing noise level. 0 inserts up to MaximumNumberOfSegments.
  double MinimumRelativeImprovement = -1.0;
  /// Optional terminals: the line starts at StartPoint and ends at EndPoint.
  std::optional<Eigen::Vector3d> StartPoint;
  std::optional<Eigen::Vector3d> EndPoint;
  /// Data points tried as seeds of a new segment (evenly strided); caps insertion at O(C n).
  int MaximumInsertionCandidates = 256;
  /// EM iterations per number of segments, and the relative objective change that ends them.
  int MaximumIterations = 50;
  double Tolerance = 1e-7;
  /// Half-length of a segment in standard deviations of its points along it.
  double SegmentHalfLength = 1.5;
  /// Above this many segments the ordering is greedy + 2-opt instead of exact.
  int MaximumExactSegments = 12;
};

struct PrincipalCurveResult
{
  bool Success = false;
  std::string Error;
  /// The ordered polygonal line: [StartPoint,] segment end points in path order [, EndPoint].
  std::vector<Eigen::Vector3d> Polyline;
  /// Number of fitted segments k behind Polyline.
  int NumberOfSegments = 0;
  /// sqrt(sum_i w_i d(x_i, Polyline)^2 / sum_i w_i): the fit residual, in point units.
  double RootMeanSquareDistance = 0.0;
  /// Cost of the chosen path (connecting lengths + angle terms), for diagnostics.
  double ConnectionCost = 0.0;
};

/// Fits the soft k-segments principal curve to `points` with non-negative `weights` (empty:
/// all 1). Fails for an empty set, mismatched weights, a zero total weight or non-finite input.
PrincipalCurveResult FitPrincipalCurve(const std::vector<Eigen::Vector3d>& points,
  const std::vector<double>& weights = {}, const PrincipalCurveParameters& parameters = {});

/// Distance from `point` to the polygonal line `polyline` (a single vertex is a point).
double DistanceToPolyline(
  const Eigen::Vector3d& point, const std::vector<Eigen::Vector3d>& polyline);

} // namespace meshskeleton

#endif
