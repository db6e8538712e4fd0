// SPDX-License-Identifier: BSD-3-Clause
// Time and peak memory of the MDS core (LandmarkMDS) on UV spheres of 3k, 100k and 1M vertices
// with 32, 64 and 128 landmarks.
//
// Distance rows come from the exact great-circle distance (cheap, O(N) per row) so that the
// figures are those of the MDS part; the time spent inside the oracle is measured and reported
// separately, together with the time of one edge-graph Dijkstra row for scale. Each
// configuration runs in a child process so that VmHWM (peak resident memory) is its own.
//
// Usage: BenchmarkMDS [N ...]   (default 3000 100000 1000000)
#include "DijkstraGeodesics.h"
#include "LandmarkMDS.h"
#include "TriangleMesh.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <limits>
#include <queue>
#include <string>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>
#include <vector>

using namespace meshskeleton;

namespace
{

using Clock = std::chrono::steady_clock;

double Seconds(Clock::time_point start)
{
  return std::chrono::duration<double>(Clock::now() - start).count();
}

/// CPU seconds (user + system) of all threads of this process so far.
double ProcessCpuSeconds()
{
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<double>(usage.ru_utime.tv_sec + usage.ru_stime.tv_sec) +
    1e-6 * static_cast<double>(usage.ru_utime.tv_usec + usage.ru_stime.tv_usec);
}

/// A /proc/self/status field in MB (VmHWM = peak resident set, VmRSS = current).
double StatusMegabytes(const char* field)
{
  std::ifstream status("/proc/self/status");
  std::string line;
  const std::string prefix = std::string(field) + ":";
  while (std::getline(status, line))
  {
    if (line.compare(0, prefix.size(), prefix) == 0)
    {
      return std::atof(line.c_str() + prefix.size()) / 1024.0;
    }
  }
  return -1.0;
}

/// Unit UV sphere with about `targetVertices` vertices.
TriangleMesh MakeSphere(int targetVertices)
{
  const int rings = std::max(3, static_cast<int>(std::lround(std::sqrt(targetVertices / 2.0))));
  const int around = std::max(3, (targetVertices - 2) / rings);
  std::vector<Eigen::Vector3d> points;
  points.reserve(static_cast<std::size_t>(rings) * around + 2);
  points.emplace_back(0, 0, 1);
  for (int ring = 1; ring <= rings; ++ring)
  {
    const double polar = M_PI * ring / (rings + 1);
    for (int j = 0; j < around; ++j)
    {
      const double azimuth = 2.0 * M_PI * j / around;
      points.emplace_back(
        std::sin(polar) * std::cos(azimuth), std::sin(polar) * std::sin(azimuth), std::cos(polar));
    }
  }
  points.emplace_back(0, 0, -1);
  const int south = static_cast<int>(points.size()) - 1;
  auto vertex = [&](int ring, int j) { return 1 + ring * around + (j % around); };
  std::vector<std::array<int, 3>> triangles;
  triangles.reserve(2 * static_cast<std::size_t>(rings) * around);
  for (int j = 0; j < around; ++j)
  {
    triangles.push_back({ 0, vertex(0, j), vertex(0, j + 1) });
    triangles.push_back({ south, vertex(rings - 1, j + 1), vertex(rings - 1, j) });
  }
  for (int ring = 0; ring + 1 < rings; ++ring)
  {
    for (int j = 0; j < around; ++j)
    {
      triangles.push_back({ vertex(ring, j), vertex(ring + 1, j), vertex(ring + 1, j + 1) });
      triangles.push_back({ vertex(ring, j), vertex(ring + 1, j + 1), vertex(ring, j + 1) });
    }
  }
  return TriangleMesh(std::move(points), std::move(triangles));
}

double DijkstraRowSeconds(const TriangleMesh& mesh)
{
  const auto start = Clock::now();
  ComputeDijkstraDistances(mesh, { 0 });
  return Seconds(start);
}

void RunConfiguration(int targetVertices, int numberOfLandmarks)
{
  const TriangleMesh mesh = MakeSphere(targetVertices);
  const int count = mesh.GetNumberOfVertices();
  const double dijkstraSeconds = DijkstraRowSeconds(mesh);
  const double residentBefore = StatusMegabytes("VmRSS");

  double oracleSeconds = 0.0;
  DistanceRowFunction greatCircle = [&](int source, double* row)
  {
    const auto start = Clock::now();
    const Eigen::Vector3d& origin = mesh.GetPoint(source);
    for (int i = 0; i < count; ++i)
    {
      row[i] = std::acos(std::min(1.0, std::max(-1.0, origin.dot(mesh.GetPoint(i)))));
    }
    oracleSeconds += Seconds(start);
  };
  LandmarkMDSParameters parameters;
  parameters.Method = MDSMethod::Landmark;
  parameters.NumberOfLandmarks = numberOfLandmarks;
  const auto start = Clock::now();
  const double cpuStart = ProcessCpuSeconds();
  const LandmarkMDSResult result = ComputeLandmarkMDS(count, greatCircle, {}, parameters);
  const double totalSeconds = Seconds(start);
  const double cpuSeconds = ProcessCpuSeconds() - cpuStart;
  const double peak = StatusMegabytes("VmHWM");
  std::printf("%8d %4d %9.3f %9.3f %9.3f %8.0f %8.0f %8.0f %10.5f %10.5f %10.4f %9.1f %s\n", count,
    numberOfLandmarks, totalSeconds - oracleSeconds, cpuSeconds - oracleSeconds, oracleSeconds,
    peak, peak - residentBefore,
    static_cast<double>(count) * numberOfLandmarks * sizeof(float) / (1024.0 * 1024.0),
    result.NormalizedStressBefore, result.NormalizedStressAfter, dijkstraSeconds,
    dijkstraSeconds * numberOfLandmarks, result.Success ? "" : result.Error.c_str());
  std::fflush(stdout);
}

} // namespace

int main(int argc, char** argv)
{
  std::vector<int> sizes;
  for (int k = 1; k < argc; ++k)
  {
    sizes.push_back(std::atoi(argv[k]));
  }
  if (sizes.empty())
  {
    sizes = { 3000, 100000, 1000000 };
  }
  std::printf(
    "MDS part = ComputeLandmarkMDS wall (and CPU) time minus time inside the distance oracle; "
    "%d iterations, all hardware threads.\n",
    LandmarkMDSParameters().NumberOfIterations);
  std::printf("peak = VmHWM of the process; MDS MB = VmHWM - VmRSS before the call; rows MB = "
              "the L x N float distance matrix; last columns: one Dijkstra row and L of them.\n");
  std::printf("%8s %4s %9s %9s %9s %8s %8s %8s %10s %10s %10s %9s\n", "N", "L", "MDS [s]",
    "MDS cpu s", "rows [s]", "peak MB", "MDS MB", "rows MB", "stress0", "stress", "Dijk.row s",
    "L x Dijk.");
  for (int size : sizes)
  {
    for (int landmarks : { 32, 64, 128 })
    {
      std::fflush(stdout); // the child would print the parent's buffered lines again
      const pid_t child = fork();
      if (child == 0)
      {
        RunConfiguration(size, landmarks);
        std::_Exit(0);
      }
      int status = 0;
      waitpid(child, &status, 0);
    }
  }
  return 0;
}
