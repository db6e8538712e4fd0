// SPDX-License-Identifier: BSD-3-Clause
#include "Parallel.h"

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

void RunParallelFor(const ParallelFor& parallelFor, std::int64_t count,
  const std::function<void(std::int64_t begin, std::int64_t end)>& body)
{
  if (parallelFor)
  {
    parallelFor(0, count, body);
  }
  else
  {
    GetDefaultParallelFor()(0, count, body);
  }
}

void RunConcurrently(const std::vector<std::function<void()>>& jobs, const ParallelFor& parallelFor)
{
  RunParallelFor(parallelFor, static_cast<std::int64_t>(jobs.size()),
    [&jobs](std::int64_t begin, std::int64_t end)
    {
      for (std::int64_t job = begin; job < end; ++job)
      {
        jobs[static_cast<std::size_t>(job)]();
      }
    });
}

} // namespace meshskeleton
