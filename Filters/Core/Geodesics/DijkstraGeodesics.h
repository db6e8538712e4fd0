// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file DijkstraGeodesics.h
 * @brief Graph geodesics: Dijkstra's algorithm on the mesh edge graph weighted by edge lengths.
 *
 * Fast (O(E log V)) but restricted to paths along edges, so it over-estimates surface distances
 * (metrication error of a few percent, not decreasing under refinement). Useful as a robust
 * baseline, for seeding and for meshes on which the heat method cannot be factorized.
 *
 * Unreachable vertices (other connected components, isolated vertices) get +infinity.
 */
#ifndef MeshSkeleton_DijkstraGeodesics_h
#define MeshSkeleton_DijkstraGeodesics_h

#include "GeodesicSolver.h"

#include <vector>

namespace meshskeleton
{

class TriangleMesh;

class DijkstraGeodesicSolver : public GeodesicSolver
{
public:
  /// Caches one length per directed edge (CSR order of TriangleMesh). `mesh` must outlive this.
  explicit DijkstraGeodesicSolver(const TriangleMesh& mesh);

  /// Edge-graph distance to the nearest seed (multi-source Dijkstra); +inf when unreachable.
  /// Const and thread-safe: each call owns its heap and distance array.
  std::vector<double> Compute(const std::vector<int>& seeds) const override;

  /// Same, but stops expanding beyond `maximumDistance` (vertices further away stay +inf).
  std::vector<double> Compute(const std::vector<int>& seeds, double maximumDistance) const;

  GeodesicMethod GetMethod() const override { return GeodesicMethod::Dijkstra; }
  double GetSetupSeconds() const override { return this->SetupSeconds; }

private:
  const TriangleMesh& Mesh;
  std::vector<double> EdgeLengths; ///< parallel to the mesh's CSR neighbor array
  double SetupSeconds = 0.0;
};

/// Convenience one-shot call (builds a solver, computes, discards it).
std::vector<double> ComputeDijkstraDistances(
  const TriangleMesh& mesh, const std::vector<int>& seeds);

} // namespace meshskeleton

#endif
