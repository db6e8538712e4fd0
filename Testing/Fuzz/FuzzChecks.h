// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file FuzzChecks.h
 * @brief What every fuzz harness asserts about a parse: an error has a one-line message, and a
 *        mesh that was accepted holds finite coordinates and point ids in range.
 */
#ifndef MeshSkeleton_FuzzChecks_h
#define MeshSkeleton_FuzzChecks_h

#include "PolygonMesh.h"

#include <cmath>
#include <cstdlib>
#include <string>

namespace meshskeleton
{

/// Aborts (a finding for the fuzzer) when the outcome of a parse breaks the parsers' contract.
inline void CheckParse(bool parsed, const PolygonMesh& mesh, const std::string& error)
{
  if (!parsed)
  {
    if (error.empty() || error.find('\n') != std::string::npos || mesh.GetNumberOfPoints() != 0)
    {
      std::abort();
    }
    return;
  }
  for (const double value : mesh.Coordinates)
  {
    if (!std::isfinite(value))
    {
      std::abort();
    }
  }
  if (mesh.Offsets.empty() || mesh.Offsets.front() != 0 ||
    mesh.Offsets.back() != static_cast<long long>(mesh.Connectivity.size()))
  {
    std::abort();
  }
  for (const long long id : mesh.Connectivity)
  {
    if (id < 0 || id >= static_cast<long long>(mesh.GetNumberOfPoints()))
    {
      std::abort();
    }
  }
}

} // namespace meshskeleton

#endif
