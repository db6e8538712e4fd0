// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file LandmarkMDS.h
 * @brief Pose-invariant 3-D embedding S_MDS of a mesh from its geodesic distances:
 *        landmark MDS followed by SMACOF stress majorisation. The driver that composes
 *        FarthestPointSampling (step 1), ClassicalMDS (step 2) and Smacof (step 3).
 *
 * The paper (Sun, Pan, Wei, section 3.1) maps the mesh into 3-D so that Euclidean distances
 * d_ij approximate geodesic distances delta_ij, by 30-50 iterations of stress minimization on
 * the full N x N geodesic matrix, which costs O(N^2) time and memory. This core keeps that idea
 * at O(N * NumberOfLandmarks):
 *
 * 1. Landmarks by farthest-point sampling on the geodesic metric. The first landmark is the
 *    vertex chosen by RandomSeed; every further landmark is the vertex farthest from all
 *    landmarks so far. Each new landmark's distance row serves both the next sampling step and
 *    the embedding, so no row is computed twice. (ComputeMeshEmbedding, which knows the mesh,
 *    can sample on the edge graph instead and then compute all rows at once: see Sampling.)
 * 2. Classical MDS of the landmark-to-landmark matrix (double centring, top three eigenpairs),
 *    then Nystrom triangulation of every vertex from its squared landmark distances
 *    (de Silva & Tenenbaum, "Sparse multidimensional scaling using landmark points", 2004).
 * 3. Refinement by stress majorisation restricted to the bipartite vertex-landmark pairs:
 *      sigma(X, Y) = sum_i sum_l (||x_i - y_l|| - delta_il)^2,
 *    where x_i are the N vertex positions and y_l are separate copies of the landmark positions
 *    (initially y_l = x_{LandmarkIds[l]}; the pair (LandmarkIds[l], l) has delta = 0, which keeps
 *    the copy and its vertex together). Each iteration is two exact majorisation half-steps,
 *    both of Guttman-transform form:
 *      vertices:  x_i <- (1/L) sum_l [ y_l + delta_il (x_i - y_l) / ||x_i - y_l|| ]
 *      landmarks: y_l <- (1/N) sum_i [ x_i + delta_il (y_l - x_i) / ||y_l - x_i|| ]
 *    Why it never increases sigma: with Y fixed, sigma splits into one term per vertex; the
 *    Cauchy-Schwarz bound ||x - y|| >= (x - y).(z - y)/||z - y|| (equality at x = z) majorises
 *    the only non-convex part, and the update is the exact minimizer of that quadratic
 *    majoriser, so sigma(x_new) <= majoriser(x_new) <= majoriser(z) = sigma(z). The landmark
 *    half-step is the same argument with the roles swapped. Memory stays O(N * L).
 *
 * A reference path runs classical MDS and standard SMACOF (unit weights, X <- B(Z) Z / N) on
 * the full matrix, as in the paper. Automatic uses it only for N <= FullMatrixMaximumVertices:
 * it needs N rows instead of L and O(N^2) memory and work per iteration, while landmarks with
 * refinement come close to its all-pairs stress (TestMDSCore, part 3).
 *
 * Input distances come from an oracle, so this file does not depend on a geodesic solver.
 * Rows must be finite and non-negative: a row containing +infinity means the mesh is
 * disconnected; the run then stops with an error and the caller should embed each connected
 * component separately. Non-symmetric input (approximate geodesics) is symmetrised where the
 * methods need symmetry (the landmark-landmark block, the full matrix).
 *
 * Results are deterministic for a given input, parameters and seed, and do not depend on the
 * parallel-for that runs them nor on its threads (all reductions are done in fixed vertex blocks
 * in a fixed order).
 */
#ifndef MeshSkeleton_LandmarkMDS_h
#define MeshSkeleton_LandmarkMDS_h

#include "FarthestPointSampling.h"
#include "Parallel.h"
#include "Progress.h"
#include "Smacof.h"

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

namespace meshskeleton
{

/// How the farthest-point landmarks are sampled (ComputeMeshEmbedding; see MeshEmbedding.h).
enum class LandmarkSampling
{
  /// EdgeGraph for meshes of at least EdgeGraphSamplingMinimumVertices vertices when the mesh
  /// is known (ComputeMeshEmbedding with a TriangleMesh), Rows otherwise.
  Automatic,
  /// Farthest point on the oracle's own rows, LandmarksPerRound rows at a time (exact
  /// farthest-point order of the geodesic metric, but rows in sequence).
  Rows,
  /// Farthest point on the mesh's edge graph (incremental Dijkstra, a few sweeps in all), then
  /// the rows of all landmarks in one parallel batch. Only ComputeMeshEmbedding with a
  /// TriangleMesh can do it; ComputeLandmarkMDS alone always samples on the rows.
  EdgeGraph,
};

/// How the embedding is computed.
enum class MDSMethod
{
  Automatic,  ///< FullMatrix when N <= FullMatrixMaximumVertices, Landmark otherwise.
  Landmark,   ///< Landmark MDS + bipartite SMACOF, O(N * NumberOfLandmarks).
  FullMatrix, ///< Classical MDS + SMACOF on the full N x N matrix, O(N^2).
};

struct LandmarkMDSParameters
{
  MDSMethod Method = MDSMethod::Automatic;
  /// Automatic uses the full matrix up to this vertex count: below it 64 landmarks would be a
  /// large share of the vertices anyway and the full path is cheap.
  int FullMatrixMaximumVertices = 500;
  /// Number of landmarks L (clamped to [4, N]). 64 keeps the Nystrom error well below the
  /// refinement's residual stress on articulated shapes; 128 for very large meshes.
  int NumberOfLandmarks = 64;
  /// Stress iterations; the paper uses 30-50, we take the middle.
  int NumberOfIterations = 40;
  /// Stop early when the normalized stress decreases by less than this fraction of itself in
  /// one iteration; 0 (default) always runs NumberOfIterations, as the paper does.
  double RelativeTolerance = 0.0;
  /// Chooses the first landmark: vertex (mt19937(seed)() mod N). Same seed -> same output.
  std::uint32_t RandomSeed = 0;
  /// Landmarks chosen per farthest-point round. 1 is exact farthest-point sampling with one
  /// row at a time. Larger values choose that many landmarks greedily against a triangle-
  /// inequality lower bound of their unknown mutual distances and request their rows in one
  /// call of the batched oracle, so a serial geodesic solver can run several rows at once.
  /// The first 8 landmarks are always chosen one at a time (the bound is weak before that).
  int LandmarksPerRound = 1;
  /// Landmark sampling metric (ComputeMeshEmbedding only). Default Rows: the edge-graph
  /// sampling measured no faster, since the sampling itself costs what the parallel batch of
  /// rows saves, so the landmarks stay those of the geodesic metric.
  LandmarkSampling Sampling = LandmarkSampling::Rows;
  /// Automatic samples on the edge graph from this many vertices on: below it a row is cheap,
  /// so the sequential rows cost little, and smaller meshes keep their landmarks sampled on the
  /// geodesic metric itself; above it, and with dearer rows (fast marching), computing every
  /// row in one parallel batch pays.
  int EdgeGraphSamplingMinimumVertices = 50000;
  /// Maximum number of rows passed to one call of the batched oracle (bounds its memory:
  /// rows are double, 16 x 1M x 8 B = 128 MB).
  int MaximumRowsPerBatch = 16;
  /// Fixed landmarks (vertex ids) instead of farthest-point sampling; rows then come from the
  /// batched oracle when given. Empty (default) = farthest-point sampling.
  std::vector<int> LandmarkIds;
};

struct LandmarkMDSResult
{
  bool Success = false;
  /// Why the run failed (disconnected mesh, bad parameters, abort); empty on success.
  std::string Error;
  /// Embedded points S_MDS, one row per vertex.
  Eigen::MatrixX3d Points;
  /// Sources of the rows of LandmarkDistances: the landmarks in selection order
  /// (farthest-point order, so any prefix is itself a farthest-point sample); for the full
  /// matrix path every vertex 0..N-1.
  std::vector<int> LandmarkIds;
  /// LandmarkIds.size() x N: row l = distances from LandmarkIds[l] to every vertex, as the
  /// oracle returned them (float: 128 x 1M costs 512 MB instead of 1 GB). Column-major, so
  /// column i (vertex i to all landmarks) is contiguous, which the refinement streams through.
  /// Kept so that later stages (geodesic sums) need not recompute them.
  Eigen::MatrixXf LandmarkDistances;
  /// Normalized stress sum (d - delta)^2 / sum delta^2 of Points against the rows of
  /// LandmarkIds (landmark path: the N x L vertex-landmark pairs; full path: all pairs),
  /// after the classical/Nystrom initialization and after refinement.
  double NormalizedStressBefore = 0.0;
  double NormalizedStressAfter = 0.0;
  /// The refinement's own objective (normalized), before each iteration and at the end.
  /// Non-increasing up to floating-point rounding (see the file comment); for the landmark
  /// path it is measured with the landmark copies y_l, so its last value can differ slightly
  /// from NormalizedStressAfter.
  std::vector<double> StressHistory;
  int IterationsDone = 0;
  bool UsedFullMatrix = false;
  /// Wall-clock seconds per phase: waiting for the distance oracles (rows); choosing the
  /// landmarks, outside the oracles (selection); classical MDS + Nystrom with the initial stress
  /// (embedding); the stress iterations with the final stress (refinement).
  double RowsSeconds = 0.0;
  double SelectionSeconds = 0.0;
  double EmbeddingSeconds = 0.0;
  double RefinementSeconds = 0.0;
};

/**
 * Embeds the N vertices in 3-D. At least one oracle must be given; `rowFunction` drives
 * farthest-point sampling (if absent, single rows are requested through `rowsFunction`), and
 * `rowsFunction` is preferred whenever several rows are wanted at once (the full matrix,
 * fixed landmarks, LandmarksPerRound > 1). The embedding's own loops run through
 * `parallelFor` (empty: the default std::thread one); the oracles run as their callers made them.
 * The stress is measured by ComputeNormalizedStress (Smacof.h).
 */
LandmarkMDSResult ComputeLandmarkMDS(int numberOfVertices, const DistanceRowFunction& rowFunction,
  const DistanceRowsFunction& rowsFunction, const LandmarkMDSParameters& parameters = {},
  const ParallelFor& parallelFor = ParallelFor(), const ProgressFunction& progress = {});

} // namespace meshskeleton

#endif
