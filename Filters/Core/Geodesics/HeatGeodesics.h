// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file HeatGeodesics.h
 * @brief Heat method for geodesic distances (Crane, Weischedel, Wardetzky, "Geodesics in Heat",
 * ACM TOG 2013), with one factorization reused for every source.
 *
 * Algorithm (paper notation): with L the (positive semi-definite) cotangent Laplacian, M the
 * lumped mass matrix and t = HeatTimeFactor * h^2 (h = mean edge length),
 *   1. solve (M + t L) u = delta_seeds             (one backward-Euler heat step)
 *   2. X = -grad u / |grad u|                       (per triangle)
 *   3. solve L phi = b,  b_i = sum_T A_T grad(hat_i) . X_T   (Poisson, "L phi = div X")
 *   4. shift phi by a constant per connected component, anchored on the seeds' one-rings:
 *      each seed proposes mean_j (phi_j - l_sj) over its non-seed neighbors j (l_sj = intrinsic
 *      edge length, the exact distance there); the smallest proposal is used.
 * Everything in steps 1-3 only needs, per triangle, its area and the three cotangents, so the
 * per-source work is two (three with boundary) triangular solve pairs plus O(#triangles) loops.
 *
 * Time step t = m h^2 (m = HeatTimeFactor). Where the continuous heat kernel is radially
 *   symmetric (sphere, plane) a long time step costs nothing and the error falls like 1/m; without
 *   that symmetry (a torus) the smoothing error of a long step takes over above m ~ 1. The
 *   default m = 1 (the paper's value) is the robust choice; raise HeatTimeFactor to ~2 on nearly
 *   spherical or flat shapes. h is the mean edge length, not the maximum: one long edge would
 *   otherwise inflate t.
 * Seed anchoring (step 4): phi is least accurate at the seed itself (the cone of the distance
 *   is smoothed over ~sqrt(t)); anchoring on the one-ring instead of phi(seed) lowers both the
 *   mean and the maximum error.
 *
 * Robustness choices (documented in GeodesicSolverParameters):
 * - Long edges (default): edges longer than HeatLongEdgeFactor (8) mean edge lengths are split
 *   at their midpoints first (LongEdgeSplitting.h) and the solver runs on that triangulation of
 *   the same surface; Compute returns the original vertices' distances, and t keeps the input's
 *   mean edge length. Without it the heat hardly crosses long thin triangles (decimated meshes);
 *   a smaller factor would also split the longest edges of regular meshes and change their
 *   results.
 * - Intrinsic Delaunay triangulation (default, IntrinsicDelaunay.h): the heat solution is then
 *   positive and its tiny far-field values keep their relative accuracy. When disabled, each
 *   corner cotangent is clamped to [0, CotangentLimit] instead (drops the negative part of
 *   obtuse angles).
 * - Factorizations (SparseCholesky.h): one ordering and symbolic analysis shared by every matrix,
 *   the numeric factorizations running concurrently; const, thread-safe solves.
 * - Corner cotangents are always clamped to |cot| <= 1e6 so degenerate (zero-area) triangles
 *   cannot produce infinite weights; zero-area triangles contribute no mass.
 * - Null space of L: one vertex per connected component is pinned to 0 (row/column replaced by
 *   identity; b is compatible because every triangle's contribution sums to zero), then the
 *   result is shifted per component.
 * - Disconnected meshes: components without a seed get +infinity.
 * - Boundary: HeatBoundaryCondition::Average (default) averages the Neumann and Dirichlet heat
 *   as recommended in the paper (two factorizations of M + tL); seeds lying on the boundary are
 *   dropped from the Dirichlet right-hand side (and if all are, only Neumann is used).
 * - Negative values left after the shift (the heat method is not exactly monotone) are clamped
 *   to 0.
 * - Far from the seeds the heat decays like exp(-d / sqrt(t)); where it underflows to 0
 *   (d / sqrt(t) > ~700, i.e. > ~700 edge lengths with the default time step) the gradient is
 *   undefined and distances there are unreliable. Raise HeatTimeFactor on such meshes.
 */
#ifndef MeshSkeleton_HeatGeodesics_h
#define MeshSkeleton_HeatGeodesics_h

#include "GeodesicSolver.h"

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace meshskeleton
{

class TriangleMesh;

class HeatGeodesicSolver : public GeodesicSolver
{
public:
  /// Set-up: intrinsic Delaunay flips, Laplacian and mass assembly, one fill-reducing ordering
  /// shared by every factorization (CHOLMOD: AMD; fallback: geometric nested dissection), and
  /// the factorizations of M + tL (twice with boundary) and of the pinned L, concurrently.
  /// Check IsValid() afterwards. The mesh is only read during construction.
  explicit HeatGeodesicSolver(
    const TriangleMesh& mesh, const GeodesicSolverParameters& parameters = {});
  ~HeatGeodesicSolver() override;

  /// Distance to the nearest seed; +inf in components without a seed. Const, thread-safe.
  std::vector<double> Compute(const std::vector<int>& seeds) const override;

  GeodesicMethod GetMethod() const override { return GeodesicMethod::Heat; }
  bool IsValid() const override;
  std::string GetError() const override;
  double GetSetupSeconds() const override;

  /// Midpoints added by splitting long edges (GeodesicSolverParameters::HeatLongEdgeFactor).
  int GetNumberOfAddedVertices() const;
  /// Number of intrinsic edge flips performed during set-up.
  std::int64_t GetNumberOfFlips() const;
  /// Connected components (through triangles; isolated vertices count as components).
  int GetNumberOfComponents() const;
  /// True when the mesh has boundary edges (then the boundary option applies).
  bool HasBoundary() const;
  /// Non-zeros of one Cholesky factor (a proxy of the memory and of the per-source cost).
  std::int64_t GetNumberOfFactorNonZeros() const;
  /// Sparse Cholesky used by this build ("CHOLMOD supernodal ..." or "Eigen SimplicialLDLT ...").
  static const char* GetFactorizationName();

private:
  struct Internals;
  std::unique_ptr<Internals> Impl;
};

} // namespace meshskeleton

#endif
