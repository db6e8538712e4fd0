// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file IntrinsicDelaunay.h
 * @brief Intrinsic Delaunay triangulation of a triangle mesh (Bobenko and Springborn 2007,
 * Fisher et al. 2007): the extrinsic edge lengths are kept and edges whose two opposite angles
 * sum to more than pi are flipped intrinsically, on edge lengths only.
 *
 * Its cotangent Laplacian has non-negative edge weights (an M-matrix), which is what the heat
 * method wants (HeatGeodesics.h). Edges that cannot be flipped (boundary, non-manifold,
 * inconsistent orientation, or a flip that would be degenerate) are left as they are. Also the
 * triangle geometry from side lengths that the heat method's Laplacian is assembled from.
 */
#ifndef MeshSkeleton_IntrinsicDelaunay_h
#define MeshSkeleton_IntrinsicDelaunay_h

#include <array>
#include <cstdint>
#include <vector>

namespace meshskeleton
{

class TriangleMesh;

/// Bound of |cot| of a corner, so that degenerate (zero-area) triangles cannot produce infinite
/// weights.
constexpr double CotangentLimit = 1e6;

/// Triangle area from its side lengths (Kahan's stable Heron formula); 0 when degenerate.
double AreaFromLengths(double a, double b, double c);

/// Cotangent of the angle opposite side `a` in a triangle of sides a, b, c and area `area`,
/// clamped to [-CotangentLimit, CotangentLimit].
double CotangentFromLengths(double a, double b, double c, double area);

/**
 * Intrinsic triangulation: the original vertices with triangles described by edge lengths only.
 * Side s of triangle T goes from Vertices[T][s] to Vertices[T][(s+1)%3] and has length
 * Lengths[T][s]; Twin[3T+s] is the opposite half-edge, or a negative value (no neighbor).
 */
class IntrinsicTriangulation
{
public:
  std::vector<std::array<int, 3>> Vertices;
  std::vector<std::array<double, 3>> Lengths;
  std::vector<std::int64_t> Twin;
  std::vector<char> Flippable; ///< per half-edge: manifold, consistently oriented interior edge
  std::vector<char> BoundaryVertex;
  bool HasBoundary = false;

  /// The triangulation of `mesh` itself (extrinsic lengths, no flip).
  void Build(const TriangleMesh& mesh);

  /// Flips until every flippable edge is locally Delaunay (bounded number of flips); returns
  /// the number of flips.
  std::int64_t MakeDelaunay();

private:
  double CotangentOpposite(std::int64_t halfEdge) const;
  /// Flips edge `h` if it is not locally Delaunay and the flip is well defined; returns true
  /// when flipped.
  bool FlipIfNotDelaunay(std::int64_t h);
};

} // namespace meshskeleton

#endif
