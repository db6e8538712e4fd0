// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file Parallel.h
 * @brief The one parallel-for of the cores. The cores do not depend on VTK: they take a
 *        ParallelFor, which the filters make from vtkSMPTools (Filters/Private) and which
 *        defaults to a std::thread runner here.
 */
#ifndef MeshSkeleton_Parallel_h
#define MeshSkeleton_Parallel_h

#include <cstdint>
#include <functional>
#include <vector>

namespace meshskeleton
{

/// Calls body(chunkBegin, chunkEnd) over disjoint chunks covering [begin, end), possibly
/// concurrently, and returns when all chunks are done.
using ParallelFor = std::function<void(std::int64_t begin, std::int64_t end,
  const std::function<void(std::int64_t, std::int64_t)>& body)>;

/// std::thread based parallel-for: min(hardware_concurrency, count) threads pulling chunks of
/// one index from a shared counter (rows have uneven cost). The first exception thrown by a
/// body is rethrown on the calling thread after all threads joined.
ParallelFor GetDefaultParallelFor();

/// Sequential parallel-for (debugging, deterministic timing, work too small for threads).
ParallelFor GetSerialParallelFor();

/// Runs `body` over [0, count) with `parallelFor`, or with the default when it is empty.
void RunParallelFor(const ParallelFor& parallelFor, std::int64_t count,
  const std::function<void(std::int64_t begin, std::int64_t end)>& body);

/// Runs independent `jobs` concurrently through `parallelFor` (empty: the default) and returns
/// when all are done.
void RunConcurrently(
  const std::vector<std::function<void()>>& jobs, const ParallelFor& parallelFor = ParallelFor());

} // namespace meshskeleton

#endif
