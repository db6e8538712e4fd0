// SPDX-License-Identifier: BSD-3-Clause
// Timing and accuracy figures of the geodesic methods (no assertions).
//
// Usage: BenchmarkGeodesics [options] [mesh ...]
//   meshes: icoN (icosphere level N: ico5 = 10,242 vertices, ico6 = 40,962, ico7 = 163,842,
//           ico8 = 655,362), jitterN (icosphere level N, vertices jittered tangentially by 0.3
//           edge lengths), plane100k, plane1m (irregular unit squares); default ico5 ico6 ico7
//           plane100k; torusN (torus R = 1, r = 0.4, 2.5 N x N vertices; reference from the
//           exact solver).
//   --methods LIST      comma-separated subset of dijkstra,heat,fastmarching,exact (default: all)
//   --fmm-unfoldings K  fast marching: obtuse-corner unfolding bound (default
//   FastMarchingParameters)
//   --fmm-reopen K      fast marching: re-openings per vertex (default FastMarchingParameters)
//   --time-factor M     heat time step t = M h^2 (default: GeodesicSolverParameters)
//   --sources K         number of sources for the per-source timing and the errors (default 3;
//                       source i is vertex N (2i+1) / 7 for i < 3, then spread evenly)
//   --no-parallel       skip the 200-source run
//   --csv               also print one machine-readable line per row:
//                       RESULT,mesh,method,vertices,setup_s,per_source_s,200_sources_s,
//                       mean_rel_error,max_rel_error,peak_MiB,first_source,setup_cpu_s,
//                       per_source_cpu_s,200_sources_cpu_s
//   --write-vtp DIR     write each mesh as DIR/<mesh>.vtp (ASCII VTK XML poly data with a point
//                       array "Seed" = 1 at the first source, for
//                       Testing/Benchmarks/CompareParaViewGeodesics.py) and continue
// For each mesh and method (dijkstra, heat, fastmarching, and exact
// when the factory provides it): set-up seconds, mean seconds per single-source solve,
// seconds for 200 sources through the default parallel-for (skipped above ~120 s), mean/max
// relative error against the analytic distance (great circle on the unit sphere, Euclidean on the
// unit square; vertices within 3 mean edge lengths of the source excluded), and the process peak
// resident memory (VmHWM, cumulative over the run).
#include "FastMarchingGeodesics.h"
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
#include <ctime>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

using namespace meshskeleton;

namespace
{

double Seconds(std::chrono::steady_clock::time_point start)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

/// CPU seconds of the whole process (all threads: the heat set-up factorizes on worker threads;
/// nothing else runs in the process meanwhile).
double ProcessCpuSeconds()
{
  timespec time{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &time);
  return static_cast<double>(time.tv_sec) + 1e-9 * static_cast<double>(time.tv_nsec);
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
  bool IsUnitSphere = false;   ///< else the unit square, or the exact method for a torus
  bool ExactReference = false; ///< reference distances from the exact (ICH) solver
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
  else if (name.compare(0, 6, "jitter") == 0)
  {
    // Still on the unit sphere (reprojected), so the great-circle reference holds.
    result.Mesh = synthetic::MakeJitteredIcosphere(std::stoi(name.substr(6)), 0.3, 5);
    result.IsUnitSphere = true;
  }
  else if (name.compare(0, 5, "torus") == 0)
  {
    // No closed form: reference from the exact polyhedral solver. Unlike the sphere and the
    // plane, the heat kernel on a torus is not radially symmetric, so a long time step is not
    // free there (smoothing error).
    const int aroundMinor = std::stoi(name.substr(5));
    result.Mesh = synthetic::MakeTorus(1.0, 0.4, (5 * aroundMinor) / 2, aroundMinor);
    result.ExactReference = true;
  }
  else
  {
    const int cells = name == "plane1m" ? 999 : 316; // (cells + 1)^2 = 1,000,000 or 100,489
    result.Mesh = synthetic::MakeIrregularPlane(cells, cells, 0.3, 11);
  }
  return result;
}

/// Sources of the per-source timing: N (2i+1) / 7 for the first three, then evenly spread.
std::vector<int> MakeSources(int numberOfVertices, int count)
{
  std::vector<int> sources;
  for (int i = 0; i < count; ++i)
  {
    const std::int64_t n = numberOfVertices;
    sources.push_back(static_cast<int>(i < 3 ? (n * (2 * i + 1)) / 7 : (n * i) / count));
  }
  return sources;
}

/// Tiny VTK-free writer of ASCII VTK XML poly data (points in full double precision), with a
/// point array "Seed" that is 1 at `seed` and 0 elsewhere (input of ParaView's fast marching).
bool WriteVTP(const TriangleMesh& mesh, int seed, const std::string& fileName)
{
  std::ofstream file(fileName);
  if (!file)
  {
    return false;
  }
  file.precision(17);
  file << "<?xml version=\"1.0\"?>\n"
       << "<VTKFile type=\"PolyData\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
       << "<PolyData>\n<Piece NumberOfPoints=\"" << mesh.GetNumberOfVertices()
       << "\" NumberOfVerts=\"0\" NumberOfLines=\"0\" NumberOfStrips=\"0\" NumberOfPolys=\""
       << mesh.GetNumberOfTriangles() << "\">\n"
       << "<PointData Scalars=\"Seed\">\n"
       << "<DataArray type=\"UInt8\" Name=\"Seed\" format=\"ascii\">\n";
  for (int v = 0; v < mesh.GetNumberOfVertices(); ++v)
  {
    file << (v == seed ? 1 : 0) << (v % 32 == 31 ? '\n' : ' ');
  }
  file << "\n</DataArray>\n</PointData>\n"
       << "<Points>\n<DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n";
  for (const Eigen::Vector3d& p : mesh.GetPoints())
  {
    file << p.x() << ' ' << p.y() << ' ' << p.z() << '\n';
  }
  file << "</DataArray>\n</Points>\n<Polys>\n"
       << "<DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n";
  for (const auto& triangle : mesh.GetTriangles())
  {
    file << triangle[0] << ' ' << triangle[1] << ' ' << triangle[2] << '\n';
  }
  file << "</DataArray>\n<DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n";
  for (int t = 1; t <= mesh.GetNumberOfTriangles(); ++t)
  {
    file << 3 * static_cast<std::int64_t>(t) << (t % 16 == 0 ? '\n' : ' ');
  }
  file << "\n</DataArray>\n</Polys>\n</Piece>\n</PolyData>\n</VTKFile>\n";
  return static_cast<bool>(file);
}

struct BenchmarkSettings
{
  std::vector<GeodesicMethod> Methods = { GeodesicMethod::Dijkstra, GeodesicMethod::Heat,
    GeodesicMethod::FastMarching, GeodesicMethod::Exact };
  GeodesicSolverParameters Options;
  FastMarchingParameters FastMarching;
  int NumberOfSources = 3;
  bool Parallel = true;
  bool Csv = false;
  std::string VtpDirectory;
};

/// The exact method is run on meshes up to this size only (its per-source cost grows
/// superlinearly: ~6 s at 41k vertices when this was written).
constexpr int ExactVertexLimit = 50000;

void Run(const BenchmarkMesh& benchmark, const BenchmarkSettings& settings)
{
  const TriangleMesh& mesh = benchmark.Mesh;
  const int numberOfVertices = mesh.GetNumberOfVertices();
  const double exclusion = 3.0 * mesh.GetMeanEdgeLength();
  std::printf("== %s: %d vertices, %d triangles\n", benchmark.Name.c_str(), numberOfVertices,
    mesh.GetNumberOfTriangles());
  const std::vector<int> accuracySources = MakeSources(numberOfVertices, settings.NumberOfSources);
  std::unique_ptr<GeodesicSolver> exactSolver;
  if (benchmark.ExactReference)
  {
    exactSolver = CreateGeodesicSolver(GeodesicMethod::Exact, mesh);
    if (!exactSolver)
    {
      std::printf("  no exact solver in this build: no reference for %s\n", benchmark.Name.c_str());
      return;
    }
  }
  for (GeodesicMethod method : settings.Methods)
  {
    if (method == GeodesicMethod::Exact && numberOfVertices > ExactVertexLimit)
    {
      std::printf("  %-8s skipped (more than %d vertices)\n", GetGeodesicMethodName(method),
        ExactVertexLimit);
      continue;
    }
    auto start = std::chrono::steady_clock::now();
    const double setupCpuStart = ProcessCpuSeconds();
    // Fast marching is built directly so that the benchmark can vary its options.
    const std::unique_ptr<GeodesicSolver> solver = method == GeodesicMethod::FastMarching
      ? std::make_unique<FastMarchingGeodesicSolver>(mesh, settings.FastMarching)
      : CreateGeodesicSolver(method, mesh, settings.Options);
    const double setupSeconds = Seconds(start);
    const double setupCpuSeconds = ProcessCpuSeconds() - setupCpuStart;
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
    double solveCpuSeconds = 0.0;
    double meanError = 0.0;
    double maximumError = 0.0;
    for (int source : accuracySources)
    {
      start = std::chrono::steady_clock::now();
      const double cpuStart = ProcessCpuSeconds();
      const std::vector<double> distances = solver->Compute({ source });
      solveSeconds += Seconds(start);
      solveCpuSeconds += ProcessCpuSeconds() - cpuStart;
      const std::vector<double> reference =
        benchmark.ExactReference ? exactSolver->Compute({ source }) : std::vector<double>();
      double sum = 0.0;
      int count = 0;
      for (int v = 0; v < numberOfVertices; ++v)
      {
        const Eigen::Vector3d& p = mesh.GetPoint(source);
        const Eigen::Vector3d& q = mesh.GetPoint(v);
        // Great circle on the unit sphere, straight line in the (convex) unit square.
        const double exact = benchmark.ExactReference ? reference[v]
          : benchmark.IsUnitSphere                    ? std::acos(std::clamp(p.dot(q), -1.0, 1.0))
                                                      : (p - q).norm();
        if (exact >= exclusion)
        {
          const double error = std::abs(distances[v] - exact) / exact;
          sum += error;
          maximumError = std::max(maximumError, error);
          ++count;
        }
      }
      meanError += sum / std::max(1, count) / accuracySources.size();
    }
    const double perSource = solveSeconds / accuracySources.size();

    // 200 sources through the default parallel-for; rows are reduced, not stored, so the
    // figure measures the solves (a 200 x N double table would be 1.6 GB at 1M vertices).
    double parallelSeconds = -1.0;
    double parallelCpuSeconds = -1.0;
    const int numberOfParallelSources = 200;
    if (settings.Parallel && perSource * numberOfParallelSources < 120.0)
    {
      std::vector<int> sources(numberOfParallelSources);
      for (int i = 0; i < numberOfParallelSources; ++i)
      {
        sources[i] = static_cast<int>(
          (static_cast<std::int64_t>(numberOfVertices) * i) / numberOfParallelSources);
      }
      std::vector<double> rowMaxima(sources.size(), 0.0);
      start = std::chrono::steady_clock::now();
      const double cpuStart = ProcessCpuSeconds();
      ForEachSourceDistances(*solver, sources,
        [&](std::int64_t row, const std::vector<double>& distances)
        { rowMaxima[row] = *std::max_element(distances.begin(), distances.end()); });
      parallelSeconds = Seconds(start);
      parallelCpuSeconds = ProcessCpuSeconds() - cpuStart;
    }
    std::printf("  %-8s setup %8.3f s | per source %8.4f s | set-up + 1 source %8.3f s | "
                "200 sources parallel %8.3f s | "
                "rel. error mean %6.3f%% max %7.3f%% | peak RSS %7.0f MiB",
      GetGeodesicMethodName(method), std::max(setupSeconds, solver->GetSetupSeconds()), perSource,
      std::max(setupSeconds, solver->GetSetupSeconds()) + perSource, parallelSeconds,
      100.0 * meanError, 100.0 * maximumError, PeakMemoryMiB());
    if (const auto* heat = dynamic_cast<const HeatGeodesicSolver*>(solver.get()))
    {
      std::printf(" | flips %lld, factor nnz %lld",
        static_cast<long long>(heat->GetNumberOfFlips()),
        static_cast<long long>(heat->GetNumberOfFactorNonZeros()));
    }
    if (const auto* marching = dynamic_cast<const FastMarchingGeodesicSolver*>(solver.get()))
    {
      FastMarchingStatistics statistics;
      marching->Compute({ accuracySources.front() }, &statistics);
      std::printf(" | obtuse corners %lld, virtual vertices %lld, re-opened %lld",
        static_cast<long long>(marching->GetNumberOfObtuseCorners()),
        static_cast<long long>(marching->GetNumberOfVirtualVertices()),
        static_cast<long long>(statistics.Reopened));
    }
    // CPU seconds beside the wall-clock ones: on a loaded machine (other jobs on the two cores)
    // the wall clock is inflated, the CPU time much less; CPU / 2 is the 200 sources' time on
    // two free cores.
    std::printf("\n           cpu: setup %.3f s, per source %.4f s, 200 sources %.3f s (/2 cores "
                "%.3f s)\n",
      setupCpuSeconds, solveCpuSeconds / accuracySources.size(), parallelCpuSeconds,
      parallelCpuSeconds / 2.0);
    if (settings.Csv)
    {
      std::printf("RESULT,%s,%s,%d,%.4f,%.5f,%.3f,%.6g,%.6g,%.0f,%d,%.4f,%.5f,%.3f\n",
        benchmark.Name.c_str(), GetGeodesicMethodName(method), numberOfVertices,
        std::max(setupSeconds, solver->GetSetupSeconds()), perSource, parallelSeconds, meanError,
        maximumError, PeakMemoryMiB(), accuracySources.front(), setupCpuSeconds,
        solveCpuSeconds / accuracySources.size(), parallelCpuSeconds);
    }
    std::fflush(stdout);
  }
}

} // namespace

int main(int argc, char** argv)
{
  BenchmarkSettings settings;
  std::vector<std::string> names;
  for (int i = 1; i < argc; ++i)
  {
    const std::string argument = argv[i];
    const bool hasValue = i + 1 < argc;
    if (argument == "--methods" && hasValue)
    {
      settings.Methods.clear();
      std::stringstream list(argv[++i]);
      std::string name;
      while (std::getline(list, name, ','))
      {
        for (GeodesicMethod method : { GeodesicMethod::Dijkstra, GeodesicMethod::Heat,
               GeodesicMethod::Exact, GeodesicMethod::FastMarching })
        {
          if (name == GetGeodesicMethodName(method))
          {
            settings.Methods.push_back(method);
          }
        }
      }
    }
    else if (argument == "--time-factor" && hasValue)
    {
      settings.Options.HeatTimeFactor = std::stod(argv[++i]);
    }
    else if (argument == "--fmm-unfoldings" && hasValue)
    {
      settings.FastMarching.MaximumUnfoldings = std::stoi(argv[++i]);
    }
    else if (argument == "--fmm-reopen" && hasValue)
    {
      settings.FastMarching.ReopenLimit = std::stoi(argv[++i]);
    }
    else if (argument == "--sources" && hasValue)
    {
      settings.NumberOfSources = std::max(1, std::stoi(argv[++i]));
    }
    else if (argument == "--no-parallel")
    {
      settings.Parallel = false;
    }
    else if (argument == "--csv")
    {
      settings.Csv = true;
    }
    else if (argument == "--write-vtp" && hasValue)
    {
      settings.VtpDirectory = argv[++i];
    }
    else if (argument.compare(0, 2, "--") == 0)
    {
      std::fprintf(stderr, "unknown or incomplete option %s\n", argument.c_str());
      return 1;
    }
    else
    {
      names.push_back(argument);
    }
  }
  if (names.empty())
  {
    names = { "ico5", "ico6", "ico7", "plane100k" };
  }
  std::printf("heat factorization: %s, time factor %g\n",
    HeatGeodesicSolver::GetFactorizationName(), settings.Options.HeatTimeFactor);
  for (const std::string& name : names)
  {
    const auto start = std::chrono::steady_clock::now();
    const BenchmarkMesh benchmark = MakeBenchmarkMesh(name);
    std::printf("(mesh generation %.2f s)\n", Seconds(start));
    if (!settings.VtpDirectory.empty())
    {
      const std::string fileName = settings.VtpDirectory + "/" + name + ".vtp";
      const int seed = MakeSources(benchmark.Mesh.GetNumberOfVertices(), 1).front();
      if (!WriteVTP(benchmark.Mesh, seed, fileName))
      {
        std::fprintf(stderr, "cannot write %s\n", fileName.c_str());
        return 1;
      }
      std::printf("wrote %s\n", fileName.c_str());
    }
    Run(benchmark, settings);
  }
  return 0;
}
