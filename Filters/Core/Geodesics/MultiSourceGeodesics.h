// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file MultiSourceGeodesics.h
 * @brief Many independent single-source distance rows, computed in parallel through an
 * injectable parallel-for (the core does not depend on VTK; the filters pass vtkSMPTools).
 *
 * Row r holds the distances from sources[r] to every vertex (+inf when unreachable). The
 * solver's Compute() is const and thread-safe, so rows are simply distributed over threads.
 */
#ifndef MeshSkeleton_MultiSourceGeodesics_h
#define MeshSkeleton_MultiSourceGeodesics_h

#include "GeodesicSolver.h"
#include "Parallel.h"

#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <vector>

namespace meshskeleton
{

/// Row-major L x N matrix (L sources, N vertices).
using DistanceMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

/// Calls storeRow(row, distances) once per source, from the worker threads (storeRow must be
/// safe to call concurrently for different rows). `parallelFor` empty means the default.
void ForEachSourceDistances(const GeodesicSolver& solver, const std::vector<int>& sources,
  const std::function<void(std::int64_t row, const std::vector<double>& distances)>& storeRow,
  const ParallelFor& parallelFor = ParallelFor());

/// Distances from each source: row r = solver.Compute({sources[r]}).
DistanceMatrix ComputeSourceDistanceMatrix(const GeodesicSolver& solver,
  const std::vector<int>& sources, const ParallelFor& parallelFor = ParallelFor());

} // namespace meshskeleton

#endif
