// SPDX-License-Identifier: BSD-3-Clause
#include "MultiSourceGeodesics.h"

#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <thread>

namespace meshskeleton
{

ParallelFor GetDefaultParallelFor()
{
  return [](std::int64_t begin, std::int64_t end,
           const std::function<void(std::int64_t, std::int64_t)>& body)
  {
    const std::int64_t count = end - begin;
    if (count <= 0)
    {
      return;
    }
    const std::int64_t hardware = std::max(1u, std::thread::hardware_concurrency());
    const std::int64_t numberOfThreads = std::min(hardware, count);
    if (numberOfThreads == 1)
    {
      body(begin, end);
      return;
    }
    std::atomic<std::int64_t> next(begin);
    std::exception_ptr firstError;
    std::mutex errorMutex;
    auto worker = [&]()
    {
      for (std::int64_t index = next++; index < end; index = next++)
      {
        try
        {
          body(index, index + 1);
        }
        catch (...)
        {
          std::lock_guard<std::mutex> lock(errorMutex);
          if (!firstError)
          {
            firstError = std::current_exception();
          }
          next = end; // stop handing out work
        }
      }
    };
    std::vector<std::thread> threads;
    for (std::int64_t i = 1; i < numberOfThreads; ++i)
    {
      threads.emplace_back(worker);
    }
    worker(); // the calling thread works too
    for (auto& thread : threads)
    {
      thread.join();
    }
    if (firstError)
    {
      std::rethrow_exception(firstError);
    }
  };
}

ParallelFor GetSerialParallelFor()
{
  return [](std::int64_t begin, std::int64_t end,
           const std::function<void(std::int64_t, std::int64_t)>& body)
  {
    if (end > begin)
    {
      body(begin, end);
    }
  };
}

void ForEachSourceDistances(const GeodesicSolver& solver, const std::vector<int>& sources,
  const std::function<void(std::int64_t row, const std::vector<double>& distances)>& storeRow,
  const ParallelFor& parallelFor)
{
  const ParallelFor& run = parallelFor ? parallelFor : GetDefaultParallelFor();
  run(0, static_cast<std::int64_t>(sources.size()),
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

std::vector<float> ComputeSourceDistanceMatrixFloat(const GeodesicSolver& solver,
  const std::vector<int>& sources, int numberOfVertices, const ParallelFor& parallelFor)
{
  std::vector<float> matrix(sources.size() * static_cast<std::size_t>(numberOfVertices));
  ForEachSourceDistances(
    solver, sources,
    [&](std::int64_t row, const std::vector<double>& distances)
    {
      float* destination = matrix.data() + static_cast<std::size_t>(row) * numberOfVertices;
      const std::size_t count =
        std::min(distances.size(), static_cast<std::size_t>(numberOfVertices));
      std::transform(distances.begin(), distances.begin() + count, destination,
        [](double value) { return static_cast<float>(value); });
    },
    parallelFor);
  return matrix;
}

} // namespace meshskeleton
