// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file ExactGeodesics.h
 * @brief Exact polyhedral geodesic distances by window propagation (improved Chen-Han, "ICH").
 *
 * Algorithm: Chen and Han (1990) as improved by Xin and Wang ("Improving Chen and Han's
 * algorithm on the discrete geodesic problem", ACM TOG 2009). A *window* is a bundle of
 * straight rays, unfolded in the plane of the triangle strip they crossed, coming from a
 * *pseudo-source* I (a seed or a saddle / boundary vertex, at distance sigma from the seeds)
 * and crossing an interval [b0, b1] of a mesh edge. Windows and pseudo-source vertices are
 * processed in one priority queue by increasing lower bound of distance (as in ICH), each
 * window being unfolded into the next triangle, where it covers the opposite vertex or not and
 * yields one or two children. Each vertex keeps the shortest distance found so far, d(v).
 *
 * A window is discarded only when it provably carries no shortest path (so the result stays
 * exact):
 *  - vertex filter (ICH): for a vertex V of one of the two triangles sharing the window's edge,
 *    d(V) + |V x| < sigma + |I x| for every x of the window (tested exactly: the minimum of
 *    |I x| - |V x| over the interval is found in closed form, it is one of the endpoints or the
 *    point where the line I V* crosses the edge, V* being V mirrored to the side of I);
 *  - "one angle one split" (Chen-Han): of the windows covering a vertex C through the same
 *    triangle corner, only one keeps both children; another one whose distance to C is larger
 *    loses the child lying on the side of the better ray (that child cannot hold a shortest
 *    path: its rays would cross the better ray or a shortest ray of the window itself).
 * Ties are always kept (a tiny margin favors keeping), so the algorithm is exact up to
 * floating-point round-off: on flat meshes it reproduces Euclidean distances to ~1e-12
 * relative (see Testing/Core/TestExactGeodesics.cxx).
 *
 * Pseudo-sources: seeds, boundary vertices, vertices on non-manifold edges, non-manifold
 * vertices (several triangle fans), vertices of zero-area triangles and saddle vertices (total
 * angle > 2 pi). Shortest paths can only bend at such vertices.
 *
 * Robustness and bounds:
 *  - Zero-area triangles are never entered by windows (their vertices become pseudo-sources
 *    and their edges still relax the neighbor distances), so no division by zero occurs.
 *  - The work is bounded: at most WindowBudgetFactor * F^1.5 windows are created per query
 *    (F triangles). Memory is O(n): per-vertex and per-corner arrays plus the queue (16 bytes
 *    per entry + 48 bytes per queued window; the queue peaks near the number of vertices on
 *    icospheres since windows are freed once unfolded). If the bound is hit the propagation stops,
 *    the statistics report BudgetExceeded and the distances are completed by the edge
 *    relaxation below (then they are upper bounds, no longer exact).
 *  - After propagation an edge relaxation (Dijkstra on the edge graph starting from all the
 *    computed distances) fills anything the windows could not reach (it changes nothing on a
 *    clean mesh; Statistics::VerticesRepaired counts the vertices it lowered).
 *  - Unreachable vertices (other connected components) get +infinity.
 *
 * Complexity: empirically ~O(n^1.5) time like MMP/ICH; per-query memory is O(n) arrays plus
 * the window queue. Compute() is const and thread-safe (all query state is local).
 */
#ifndef MeshSkeleton_ExactGeodesics_h
#define MeshSkeleton_ExactGeodesics_h

#include "GeodesicSolver.h"

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace meshskeleton
{

class TriangleMesh;

/// Parameters of the exact solver.
struct ExactGeodesicParameters
{
  /// Work bound against pathological input: at most WindowBudgetFactor * F^1.5 windows are
  /// created per query (F = number of triangles, never fewer than 1e7). The default leaves a
  /// wide margin over what exact propagation needs on icospheres (the hardest common case: every
  /// ray converges to the antipode).
  double WindowBudgetFactor = 10.0;
  /// Vertices whose total angle exceeds 2 pi + SaddleAngleTolerance (radians) are saddles and
  /// act as pseudo-sources; flat vertices (within the tolerance) do not need to.
  double SaddleAngleTolerance = 1e-9;
};

/// Counters of one query (for diagnostics and benchmarks).
struct ExactGeodesicStatistics
{
  std::int64_t WindowsCreated = 0;          ///< windows that passed the filters and were queued
  std::int64_t WindowsPropagated = 0;       ///< windows unfolded into their next triangle
  std::int64_t PseudoSourcesPropagated = 0; ///< vertex events that emitted windows
  std::int64_t MaximumQueueSize = 0;        ///< peak number of queued windows / events
  std::int64_t VerticesRepaired = 0;        ///< vertices lowered by the final edge relaxation
  bool BudgetExceeded = false;              ///< the window bound stopped the propagation
};

/// Exact geodesic distances (ICH window propagation), see the file documentation.
class ExactGeodesicSolver : public GeodesicSolver
{
public:
  /// Precomputes the per-edge unfolding frames, edge-face adjacency and pseudo-source flags.
  /// `mesh` must outlive the solver.
  explicit ExactGeodesicSolver(
    const TriangleMesh& mesh, const ExactGeodesicParameters& parameters = {});
  ~ExactGeodesicSolver() override;

  /// Exact distance to the nearest seed; +inf when unreachable. Const and thread-safe.
  std::vector<double> Compute(const std::vector<int>& seeds) const override;
  /// Same, filling `statistics` (may be nullptr).
  std::vector<double> Compute(
    const std::vector<int>& seeds, ExactGeodesicStatistics* statistics) const;

  GeodesicMethod GetMethod() const override { return GeodesicMethod::Exact; }
  double GetSetupSeconds() const override { return this->SetupSeconds; }

  /// Number of vertices treated as pseudo-sources (saddle, boundary, non-manifold, degenerate).
  int GetNumberOfPseudoSourceVertices() const;

private:
  friend class ExactGeodesicPropagation;

  /// Unfolding frame of the half-edge 3 * triangle + e, going from corner e to corner e + 1 of
  /// the triangle: the start vertex is the origin, the end vertex is (Length, 0) and the
  /// opposite corner is (ApexX, ApexY) with ApexY >= 0.
  struct EdgeFrame
  {
    double Length;
    double ApexX;
    double ApexY;
  };

  const TriangleMesh& Mesh;
  ExactGeodesicParameters Parameters;
  std::vector<EdgeFrame> Frames;         ///< per half-edge
  std::vector<std::int64_t> TwinOffsets; ///< CSR: half-edges sharing the same mesh edge
  std::vector<int> Twins;                ///< (other triangles' half-edges, 3 * t + e)
  std::vector<unsigned char> DegenerateTriangle;
  std::vector<unsigned char> PseudoSource; ///< per vertex
  double Margin = 0.0;                     ///< absolute slack that favors keeping windows
  double SetupSeconds = 0.0;
};

/// Factory used by CreateGeodesicSolver(GeodesicMethod::Exact, ...).
std::unique_ptr<GeodesicSolver> CreateExactGeodesicSolver(
  const TriangleMesh& mesh, const ExactGeodesicParameters& parameters = {});

} // namespace meshskeleton

#endif
