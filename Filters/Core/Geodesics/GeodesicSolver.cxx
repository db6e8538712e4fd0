// SPDX-License-Identifier: BSD-3-Clause
#include "GeodesicSolver.h"

#include "DijkstraGeodesics.h"
#include "ExactGeodesics.h"
#include "FastMarchingGeodesics.h"
#include "HeatGeodesics.h"
#include "TriangleMesh.h"

#include <cmath>
#include <cstdio>

namespace meshskeleton
{

const char* GetGeodesicMethodName(GeodesicMethod method)
{
  switch (method)
  {
    case GeodesicMethod::Dijkstra:
      return "dijkstra";
    case GeodesicMethod::Heat:
      return "heat";
    case GeodesicMethod::Exact:
      return "exact";
    case GeodesicMethod::FastMarching:
      return "fastmarching";
  }
  return "unknown";
}

std::unique_ptr<GeodesicSolver> CreateGeodesicSolver(
  GeodesicMethod method, const TriangleMesh& mesh, const GeodesicSolverParameters& parameters)
{
  switch (method)
  {
    case GeodesicMethod::Dijkstra:
      return std::make_unique<DijkstraGeodesicSolver>(mesh);
    case GeodesicMethod::Heat:
      return std::make_unique<HeatGeodesicSolver>(mesh, parameters);
    case GeodesicMethod::Exact:
      return CreateExactGeodesicSolver(mesh);
    case GeodesicMethod::FastMarching:
      return std::make_unique<FastMarchingGeodesicSolver>(mesh);
  }
  return nullptr;
}

HeatAccuracyCheck CheckHeatAccuracy(
  const GeodesicSolver& solver, const TriangleMesh& mesh, std::uint32_t seed, double tolerance)
{
  HeatAccuracyCheck check;
  if (solver.GetMethod() != GeodesicMethod::Heat || !(tolerance > 0.0) || !solver.IsValid() ||
    mesh.GetNumberOfVertices() == 0)
  {
    return check;
  }
  const int vertex =
    static_cast<int>(seed % static_cast<std::uint32_t>(mesh.GetNumberOfVertices()));
  const FastMarchingGeodesicSolver marching(mesh);
  if (!marching.IsValid())
  {
    return check;
  }
  const std::vector<double> heat = solver.Compute({ vertex });
  const std::vector<double> reference = marching.Compute({ vertex });
  double deviation = 0.0;
  double total = 0.0;
  for (std::size_t v = 0; v < heat.size() && v < reference.size(); ++v)
  {
    if (std::isfinite(heat[v]) && std::isfinite(reference[v]))
    {
      deviation += std::abs(heat[v] - reference[v]);
      total += reference[v];
    }
  }
  if (!(total > 0.0))
  {
    return check;
  }
  check.Deviation = deviation / total;
  if (check.Deviation > tolerance)
  {
    char percent[32];
    std::snprintf(percent, sizeof(percent), "%.1f%%", 100.0 * check.Deviation);
    check.Warning = std::string("Heat geodesics deviate by ") + percent +
      " from fast marching on this mesh (long thin triangles?): fast marching (GeodesicMethod "
      "FASTMARCHING, mesh-skeleton --geodesic fastmarching) gives accurate distances here.";
  }
  return check;
}

} // namespace meshskeleton
