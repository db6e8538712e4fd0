// SPDX-License-Identifier: BSD-3-Clause
#include "GeodesicSolver.h"

#include "DijkstraGeodesics.h"
#include "FastMarchingGeodesics.h"
#include "HeatGeodesics.h"

#ifdef MESHSKELETON_HAVE_EXACT
#include "ExactGeodesics.h"
#endif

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
  GeodesicMethod method, const TriangleMesh& mesh, const GeodesicOptions& options)
{
  switch (method)
  {
    case GeodesicMethod::Dijkstra:
      return std::make_unique<DijkstraGeodesicSolver>(mesh);
    case GeodesicMethod::Heat:
      return std::make_unique<HeatGeodesicSolver>(mesh, options);
    case GeodesicMethod::Exact:
#ifdef MESHSKELETON_HAVE_EXACT
      // Provided by Filters/Core/ExactGeodesics.h.
      return CreateExactGeodesicSolver(mesh);
#else
      return nullptr;
#endif
    case GeodesicMethod::FastMarching:
      return std::make_unique<FastMarchingGeodesicSolver>(mesh);
  }
  return nullptr;
}

} // namespace meshskeleton
