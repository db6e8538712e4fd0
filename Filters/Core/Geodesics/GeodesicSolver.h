// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file GeodesicSolver.h
 * @brief Common interface of the geodesic-distance methods (Dijkstra, heat, exact, fast
 * marching) and a factory.
 *
 * A solver is built once for a mesh (set-up: graph, factorizations, ...) and then answers any
 * number of distance queries. Compute() is const and must be safe to call concurrently from
 * several threads (MultiSourceGeodesics calls it from a parallel-for), so implementations keep
 * per-query scratch memory local to the call.
 *
 * Conventions shared by every implementation:
 * - Compute(seeds) returns one distance per vertex: the distance to the nearest seed.
 * - Vertices that no seed can reach (other connected component, isolated vertex) get
 *   +infinity (std::numeric_limits<double>::infinity()).
 * - Seeds outside [0, number of vertices) are ignored; with no valid seed every entry is +inf.
 * - The solver keeps a reference to the TriangleMesh: the mesh must outlive the solver.
 */
#ifndef MeshSkeleton_GeodesicSolver_h
#define MeshSkeleton_GeodesicSolver_h

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace meshskeleton
{

class TriangleMesh;

enum class GeodesicMethod
{
  Dijkstra,    ///< shortest paths along mesh edges (fast, over-estimates, metrication error)
  Heat,        ///< heat method of Crane, Weischedel and Wardetzky (2013), approximate, smooth
  Exact,       ///< exact polyhedral geodesics (Filters/Core/ExactGeodesics.*)
  FastMarching ///< fast marching with point-source updates (Filters/Core/FastMarchingGeodesics.*)
};

/// Boundary condition of the heat flow on meshes with boundary (heat method only).
enum class HeatBoundaryCondition
{
  Neumann,   ///< zero normal derivative (natural condition of the cotangent Laplacian)
  Dirichlet, ///< heat pinned to zero on the boundary
  Average    ///< mean of the Neumann and Dirichlet heat (recommended by the paper), default
};

/// Parameters of every method; each method reads only the fields that concern it.
struct GeodesicSolverParameters
{
  /// Heat method: time step t = HeatTimeFactor * (mean edge length)^2 (paper: factor 1).
  double HeatTimeFactor = 1.0;
  /// Heat method: build the intrinsic Delaunay triangulation (edge flips on edge lengths) and use
  /// its cotangent Laplacian. When false, the extrinsic cotangent weights are clamped instead.
  bool HeatIntrinsicDelaunay = true;
  /// Heat method: boundary condition of the heat flow (ignored for closed meshes).
  HeatBoundaryCondition HeatBoundary = HeatBoundaryCondition::Average;
  /// Heat method: edges longer than this many mean edge lengths are split at their midpoints
  /// before the set-up (LongEdgeSplitting.h), so that the heat crosses long thin triangles; the
  /// distances are those of the original vertices. 0 never splits.
  double HeatLongEdgeFactor = 8.0;
};

/// Abstract geodesic-distance solver.
class GeodesicSolver
{
public:
  virtual ~GeodesicSolver() = default;

  /// Distance from every vertex to the nearest of `seeds` (+inf when unreachable).
  /// Const and thread-safe.
  virtual std::vector<double> Compute(const std::vector<int>& seeds) const = 0;

  /// Method implemented by this solver.
  virtual GeodesicMethod GetMethod() const = 0;

  /// False when set-up failed (e.g. factorization error); Compute then returns all +inf.
  virtual bool IsValid() const { return true; }
  /// Human-readable reason of the failure; empty when valid.
  virtual std::string GetError() const { return std::string(); }
  /// Wall-clock seconds spent in set-up (constructor).
  virtual double GetSetupSeconds() const { return 0.0; }

protected:
  GeodesicSolver() = default;
  GeodesicSolver(const GeodesicSolver&) = delete;
  GeodesicSolver& operator=(const GeodesicSolver&) = delete;
};

/// Short lowercase name of a method ("dijkstra", "heat", "exact", "fastmarching").
const char* GetGeodesicMethodName(GeodesicMethod method);

/**
 * Builds the solver of `method` for `mesh` (which must outlive the solver).
 * Check IsValid() on the result for set-up failures.
 */
std::unique_ptr<GeodesicSolver> CreateGeodesicSolver(
  GeodesicMethod method, const TriangleMesh& mesh, const GeodesicSolverParameters& parameters = {});

/// What CheckHeatAccuracy measured.
struct HeatAccuracyCheck
{
  /// Mean relative deviation of the heat distances from fast marching's; -1 when not measured.
  double Deviation = -1.0;
  /// Set when Deviation exceeds the tolerance: says so, for the user, and what to do.
  std::string Warning;
};

/**
 * For a heat solver (`solver.GetMethod()` Heat; others are not checked): its distances from
 * vertex `seed` mod N (the MDS RandomSeed at every caller) against fast marching's on `mesh`, sum_v
 * |heat(v) - fm(v)| / sum_v fm(v) over the vertices both reach. Above `tolerance` (<= 0: no check)
 * Warning recommends fast marching.
 *
 * Why: the heat method's time step follows the mean edge length, so on meshes with long thin
 * triangles (decimated or CAD-like) the heat hardly crosses the long triangles, and its distances
 * there are far from fast marching's, enough to change the segmentation; splitting the long
 * edges (GeodesicSolverParameters::HeatLongEdgeFactor) reduces that, but not to fast marching's
 * accuracy. On regular meshes heat stays close to fast marching. The check costs one fast-marching
 * solve. It only warns: switching methods at a threshold could make two poses of one shape, whose
 * deviations lie on both sides of it, take different methods.
 */
HeatAccuracyCheck CheckHeatAccuracy(
  const GeodesicSolver& solver, const TriangleMesh& mesh, std::uint32_t seed, double tolerance);

} // namespace meshskeleton

#endif
