// SPDX-License-Identifier: BSD-3-Clause
// Timing and accuracy figures of the geodesic methods (no assertions).
//
// Usage: BenchmarkGeodesics [mesh ...]   meshes: ico5 ico6 ico7 ico8 plane100k plane1m
// (default: ico5 ico6 ico7 plane100k). For each mesh and method (dijkstra, heat, and exact
// when the factory provides it): set-up seconds, mean seconds per single-source solve,
// seconds for 200 sources through the default parallel-for (skipped above ~120 s), mean/max
// relative error against the analytic distance (great circle on the unit sphere, Euclidean on the
// unit square; vertices within 3 mean edge lengths of the source excluded), and the process peak
// resident memory (VmHWM, cumulative over the run).
#include "GeodesicSolver.h"
#include "HeatGeodesics.h"
#include "MultiSourceGeodesics.h"
#include "SyntheticMeshes.h"
#include "TriangleMesh.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <string>
#include <vector>

using namespace meshskeleton;

namespace
{

double Seconds(std::chrono::steady_clock::time_point start)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

/// Peak resident set size in MiB from /proc/self/status (0 when unavailable).
double PeakMemoryMiB()
{
  std::ifstream status("/proc/self/status");
  std::string line;
  while (std::getline(status, line))
  {
    if (line.compare(0, 6, "VmHWM:") == 0)
    {
      return std::stod(line.substr(6)) / 1024.0;
    }
  }
  return 0.0;
}

struct BenchmarkMesh
{
  std::string Name;
  TriangleMesh Mesh;
  bool IsUnitSphere = false; ///< else the unit square
  std::vector<int> Sources;  ///< for the per-source timing and accuracy
};

BenchmarkMesh MakeBenchmarkMesh(const std::string& name)
{
  BenchmarkMesh result;
  result.Name = name;
  if (name.compare(0, 3, "ico") == 0)
  {
    result.Mesh = synthetic::MakeIcosphere(std::stoi(name.substr(3)));
    result.IsUnitSphere = true;
  }
  else
  {
    const int cells = name == "plane1m" ? 999 : 316; // (cells + 1)^2 = 1,000,000 or 100,489
    result.Mesh = synthetic::MakeIrregularPlane(cells, cells, 0.3, 11);
  }
  const int numberOfVertices = result.Mesh.GetNumberOfVertices();
  for (int i = 0; i < 3; ++i)
  {
    result.Sources.push_back(
      static_cast<int>((static_cast<std::int64_t>(numberOfVertices) * (2 * i + 1)) / 7));
  }
  return result;
}

/// The exact method is run on meshes up to this size only (its per-source cost grows
/// superlinearly: ~6 s at 41k vertices when this was written).
constexpr int ExactVertexLimit = 50000;

void Run(const BenchmarkMesh& benchmark)
{
  const TriangleMesh& mesh = benchmark.Mesh;
  const int numberOfVertices = mesh.GetNumberOfVertices();
  const double exclusion = 3.0 * mesh.GetMeanEdgeLength();
  std::printf("== %s: %d vertices, %d triangles\n", benchmark.Name.c_str(), numberOfVertices,
    mesh.GetNumberOfTriangles());
  for (GeodesicMethod method :
    { GeodesicMethod::Dijkstra, GeodesicMethod::Heat, GeodesicMethod::Exact })
  {
    if (method == GeodesicMethod::Exact && numberOfVertices > ExactVertexLimit)
    {
      std::printf("  %-8s skipped (more than %d vertices)\n", GetGeodesicMethodName(method),
        ExactVertexLimit);
      continue;
    }
    auto start = std::chrono::steady_clock::now();
    const std::unique_ptr<GeodesicSolver> solver = CreateGeodesicSolver(method, mesh);
    const double setupSeconds = Seconds(start);
    if (!solver)
    {
      std::printf("  %-8s not available in this build\n", GetGeodesicMethodName(method));
      continue;
    }
    if (!solver->IsValid())
    {
      std::printf(
        "  %-8s set-up failed: %s\n", GetGeodesicMethodName(method), solver->GetError().c_str());
      continue;
    }
    double solveSeconds = 0.0;
    double meanError = 0.0;
    double maximumError = 0.0;
    for (int source : benchmark.Sources)
    {
      start = std::chrono::steady_clock::now();
      const std::vector<double> distances = solver->Compute({ source });
      solveSeconds += Seconds(start);
      double sum = 0.0;
      int count = 0;
      for (int v = 0; v < numberOfVertices; ++v)
      {
        const Eigen::Vector3d& p = mesh.GetPoint(source);
        const Eigen::Vector3d& q = mesh.GetPoint(v);
        // Great circle on the unit sphere, straight line in the (convex) unit square.
        const double exact =
          benchmark.IsUnitSphere ? std::acos(std::clamp(p.dot(q), -1.0, 1.0)) : (p - q).norm();
        if (exact >= exclusion)
        {
          const double error = std::abs(distances[v] - exact) / exact;
          sum += error;
          maximumError = std::max(maximumError, error);
          ++count;
        }
      }
      meanError += sum / std::max(1, count) / benchmark.Sources.size();
    }
    const double perSource = solveSeconds / benchmark.Sources.size();

    // 200 sources through the default parallel-for; rows are reduced, not stored, so the
    // figure measures the solves (a 200 x N double table would be 1.6 GB at 1M vertices).
    double parallelSeconds = -1.0;
    const int numberOfParallelSources = 200;
    if (perSource * numberOfParallelSources < 120.0)
    {
      std::vector<int> sources(numberOfParallelSources);
      for (int i = 0; i < numberOfParallelSources; ++i)
      {
        sources[i] = static_cast<int>(
          (static_cast<std::int64_t>(numberOfVertices) * i) / numberOfParallelSources);
      }
      std::vector<double> rowMaxima(sources.size(), 0.0);
      start = std::chrono::steady_clock::now();
      ForEachSourceDistances(*solver, sources,
        [&](std::int64_t row, const std::vector<double>& distances)
        { rowMaxima[row] = *std::max_element(distances.begin(), distances.end()); });
      parallelSeconds = Seconds(start);
    }
    std::printf("  %-8s setup %8.3f s | per source %8.4f s | 200 sources parallel %8.3f s | "
                "rel. error mean %6.3f%% max %7.3f%% | peak RSS %7.0f MiB",
      GetGeodesicMethodName(method), std::max(setupSeconds, solver->GetSetupSeconds()), perSource,
      parallelSeconds, 100.0 * meanError, 100.0 * maximumError, PeakMemoryMiB());
    if (const auto* heat = dynamic_cast<const HeatGeodesicSolver*>(solver.get()))
    {
      std::printf(" | flips %lld, factor nnz %lld",
        static_cast<long long>(heat->GetNumberOfFlips()),
        static_cast<long long>(heat->GetNumberOfFactorNonZeros()));
    }
    std::printf("\n");
    std::fflush(stdout);
  }
}

} // namespace

int main(int argc, char** argv)
{
  std::vector<std::string> names;
  for (int i = 1; i < argc; ++i)
  {
    names.emplace_back(argv[i]);
  }
  if (names.empty())
  {
    names = { "ico5", "ico6", "ico7", "plane100k" };
  }
  for (const std::string& name : names)
  {
    const auto start = std::chrono::steady_clock::now();
    const BenchmarkMesh benchmark = MakeBenchmarkMesh(name);
    std::printf("(mesh generation %.2f s)\n", Seconds(start));
    Run(benchmark);
  }
  return 0;
}
