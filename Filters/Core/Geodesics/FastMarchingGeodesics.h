// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file FastMarchingGeodesics.h
 * @brief Fast marching on triangle meshes (Kimmel and Sethian, "Computing geodesic paths on
 * manifolds", PNAS 1998) with the obtuse-angle treatment and a point-source update.
 *
 * Algorithm. Vertices are accepted in increasing order of their tentative distance T (binary
 * heap with decrease-key, O(N log N)). When a vertex is accepted, every corner c of its incident
 * triangles is updated from the triangle's two other vertices p, q (accepted values only):
 *  - edge updates T_p + |cp| and T_q + |cq| (Dijkstra's, always valid upper bounds);
 *  - the triangle update. Kimmel-Sethian solve for a *plane* wave through (p, T_p), (q, T_q);
 *    here the wave is taken as a *point* source s instead, unfolded in the plane of the
 *    triangle: |s - p| = T_p, |s - q| = T_q, s on the far side of pq from c (intersection of two
 *    circles, as in Novotni and Klein 2002). T_c = |s - c| when the segment s c crosses pq (the
 *    ray enters the triangle through pq), else only the edge updates count. A point source is
 *    exact in the plane wherever the shortest path crosses the triangle, so the error no longer
 *    comes from the wavefront's curvature (which dominates a first-order plane-wave FMM near the
 *    seeds) but only from the unfolding of a curved surface.
 *  - obtuse corners (angle at c > 90 degrees, Kimmel-Sethian section 3.3): in set-up, the
 *    triangles beyond pq are unfolded one after the other, following the "acute section" of c
 *    (the directions making at most 90 degrees with both cp and cq), until a vertex w falls
 *    inside it (at most MaximumUnfoldings triangles; the search stops at boundaries and
 *    non-manifold edges). The corner then also updates from the two virtual acute triangles
 *    (p, w) and (w, q), with w at its unfolded position. w is not a neighbor of c, so accepting
 *    w also revisits the corners that use it.
 * Set-up is one pass over the triangles (edge lengths and corner angles, 72 bytes per triangle,
 * plus 4 bytes per corner for the virtual-vertex index) and the unfolding of the obtuse corners.
 *
 * Causality. A point-source update through an obtuse corner can be smaller than T_p or T_q
 * (the ray passes close to c), so a vertex may get a lower value after it was accepted. It is
 * then re-opened (queued again and its neighbors updated again), at most ReopenLimit times per
 * vertex, which keeps the cost O(N log N). Values only decrease and stay >= the exact polyhedral
 * distance wherever the updates are planar-exact.
 *
 * Accuracy (Testing/Benchmarks/BenchmarkGeodesics, and CompareParaViewGeodesics.py for
 * ParaView's fast marching; figures in DESIGN.md "Geodesics"): the error is first order in the
 * edge length (it halves with each subdivision) and well below that of ParaView's plane-wave fast
 * marching and of the heat method on spheres. Both the obtuse unfolding and the re-opening lower
 * the error of the plain single-pass point-source update; the unfolding matters most on strongly
 * obtuse triangles. Exact initialization of a neighborhood of the seed is not needed: near the
 * seed the point-source update is already exact to round-off (the wavefront's curvature, the
 * dominant near-source error of a plane-wave FMM, is represented).
 *
 * Cost: set-up is one pass over the triangles plus the unfolding of obtuse corners; memory 96
 * bytes per triangle + 28 per virtual vertex. A query is O(N log N) with ~12 corner updates per
 * vertex: 16 bytes of state per vertex, a heap index (4 bytes) and the output (8 bytes). See
 * DESIGN.md "Geodesics" for the measured times.
 *
 * Limits.
 *  - On curved surfaces the error is the unfolding's: distances of one edge's two vertices come
 *    from rays unfolded through different triangle strips, so their circles' intersection is not
 *    exactly the source. It is first order in h, not second.
 *  - Where the shortest path bends at a vertex (saddles, boundary corners, non-convex holes) the
 *    two distances of an edge do not come from one point source; the update is then approximate
 *    (the torus, with its negatively curved inner half, is the worst case measured) and
 *    the edge updates keep it an upper bound of the graph distance locally.
 *  - Degenerate (zero-area) triangles and corners with a zero-length edge only relax their
 *    edges; the unfolding stops at boundaries, non-manifold edges and degenerate triangles.
 *    Unreachable vertices (other components, isolated vertices) get +infinity; seeds out of
 *    range are ignored.
 * Compute() is const and thread-safe: all per-query state (distances, flags, heap) is local.
 */
#ifndef MeshSkeleton_FastMarchingGeodesics_h
#define MeshSkeleton_FastMarchingGeodesics_h

#include "GeodesicSolver.h"

#include <array>
#include <cstdint>
#include <memory>
#include <vector>

namespace meshskeleton
{

class TriangleMesh;

/// Parameters of the fast-marching solver.
struct FastMarchingParameters
{
  /// Obtuse corners: at most this many triangles are unfolded to find the virtual vertex
  /// (Kimmel-Sethian's bounded search); 0 disables the obtuse-angle treatment.
  int MaximumUnfoldings = 10;
  /// A vertex lowered after its acceptance is re-opened at most this many times (0: never,
  /// the classical single-pass fast marching).
  int ReopenLimit = 2;
};

/// Counters of one query (diagnostics and benchmarks).
struct FastMarchingStatistics
{
  std::int64_t Accepted = 0;        ///< heap pops that propagated (including re-openings)
  std::int64_t Reopened = 0;        ///< accepted vertices lowered and queued again
  std::int64_t TriangleUpdates = 0; ///< point-source updates whose ray crossed the edge
};

/// Fast-marching geodesic distances, see the file documentation.
class FastMarchingGeodesicSolver : public GeodesicSolver
{
public:
  /// Precomputes edge lengths and corner angles and the obtuse corners' virtual vertices.
  /// `mesh` must outlive the solver.
  explicit FastMarchingGeodesicSolver(
    const TriangleMesh& mesh, const FastMarchingParameters& parameters = {});
  ~FastMarchingGeodesicSolver() override;

  /// Distance to the nearest seed; +inf when unreachable. Const and thread-safe.
  std::vector<double> Compute(const std::vector<int>& seeds) const override;
  /// Same, filling `statistics` (may be nullptr).
  std::vector<double> Compute(
    const std::vector<int>& seeds, FastMarchingStatistics* statistics) const;

  GeodesicMethod GetMethod() const override { return GeodesicMethod::FastMarching; }
  double GetSetupSeconds() const override { return this->SetupSeconds; }

  /// Number of obtuse corners, and of those for which a virtual vertex was found.
  std::int64_t GetNumberOfObtuseCorners() const { return this->NumberOfObtuseCorners; }
  std::int64_t GetNumberOfVirtualVertices() const
  {
    return static_cast<std::int64_t>(this->Virtuals.size());
  }

private:
  /// Per-triangle data, packed so that one update touches one or two cache lines. Corner i
  /// (vertex c = Vertices[i], p = Vertices[i + 1], q = Vertices[i + 2]) lies in its own plane
  /// with c at the origin, p on the positive x axis at (|cp|, 0), q at |cq| (Cos[i], Sin[i]),
  /// Sin[i] > 0; Sin[i] == 0 marks a degenerate corner. Length[i] = |Vertices[i] Vertices[i+1]|.
  struct TriangleGeometry
  {
    std::array<int, 3> Vertices;
    std::array<int, 3> Virtual; ///< index into Virtuals, or -1
    std::array<double, 3> Length;
    std::array<double, 3> Cos;
    std::array<double, 3> Sin;
  };
  /// Per-query state of a vertex (one cache line holds four).
  struct VertexState
  {
    double Distance;
    unsigned char Accepted;
    unsigned char Reopenings;
  };
  /// Virtual vertex of an obtuse corner, unfolded in the corner's frame.
  struct VirtualVertex
  {
    int Corner;
    int Vertex;
    double X;
    double Y;
  };

  void FindVirtualVertex(int corner);
  /// Best update of the corner's vertex from its opposite vertices p, q (and the virtual one).
  double UpdateCorner(const TriangleGeometry& triangle, int i,
    const std::vector<VertexState>& states, FastMarchingStatistics& statistics) const;

  const TriangleMesh& Mesh;
  FastMarchingParameters Parameters;
  std::vector<TriangleGeometry> Geometry;
  std::vector<VirtualVertex> Virtuals;   ///< sorted by corner
  std::vector<std::int64_t> UserOffsets; ///< CSR per vertex: corners using it as virtual vertex
  std::vector<int> Users;
  std::int64_t NumberOfObtuseCorners = 0;
  double SetupSeconds = 0.0;
};

} // namespace meshskeleton

#endif
