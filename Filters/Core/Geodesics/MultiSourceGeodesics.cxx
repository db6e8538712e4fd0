// SPDX-License-Identifier: BSD-3-Clause
#include "MultiSourceGeodesics.h"

#include <algorithm>
#include <mutex>

namespace meshskeleton
{

void ForEachSourceDistances(const GeodesicSolver& solver, const std::vector<int>& sources,
  const std::function<void(std::int64_t row, const std::vector<double>& distances)>& storeRow,
  const ParallelFor& parallelFor)
{
  RunParallelFor(parallelFor, static_cast<std::int64_t>(sources.size()),
    [&](std::int64_t begin, std::int64_t end)
    {
      for (std::int64_t row = begin; row < end; ++row)
      {
        storeRow(row, solver.Compute({ sources[row] }));
      }
    });
}

DistanceMatrix ComputeSourceDistanceMatrix(
  const GeodesicSolver& solver, const std::vector<int>& sources, const ParallelFor& parallelFor)
{
  DistanceMatrix matrix;
  // The row length is only known from the first result (call_once also makes the other
  // threads wait for the allocation); rows are then written to disjoint memory.
  std::once_flag sized;
  ForEachSourceDistances(
    solver, sources,
    [&](std::int64_t row, const std::vector<double>& distances)
    {
      std::call_once(sized,
        [&]()
        {
          matrix.resize(
            static_cast<Eigen::Index>(sources.size()), static_cast<Eigen::Index>(distances.size()));
        });
      std::copy(distances.begin(), distances.end(), matrix.row(row).data());
    },
    parallelFor);
  return matrix;
}

} // namespace meshskeleton
