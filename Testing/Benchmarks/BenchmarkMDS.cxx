// SPDX-License-Identifier: BSD-3-Clause
// Time and peak memory of the MDS stage.
//
// Core mode (default): the MDS core (LandmarkMDS) alone on UV spheres of 3k, 100k and 1M
// vertices with 32, 64 and 128 landmarks. Distance rows come from the exact great-circle
// distance (cheap, O(N) per row) so that the figures are those of the MDS part; the time spent
// inside the oracle is measured and reported separately, together with the time of one
// edge-graph Dijkstra row for scale.
//
// Pipeline mode (--pipeline): the path vtkMDSEmbedding takes for one connected mesh, geodesics
// included: solver set-up (CreateGeodesicSolver), landmark selection, the landmarks' distance
// rows, landmark MDS + Nystrom, SMACOF (ComputeMeshEmbedding), with the time of each phase as
// the core reports it. Meshes are `sphere:N` (UV sphere of about N vertices) or OFF files (e.g.
// /tmp/cgal/data/meshes/armadillo.off, or synthetic stars written by WriteArticulatedShape).
//
// Each configuration runs in a child process so that VmHWM (peak resident memory) is its own.
//
// Usage: BenchmarkMDS [N ...]   (default 3000 100000 1000000)
//        BenchmarkMDS --pipeline [--method heat|dijkstra|exact|fastmarching] [--landmarks
//        16,32,64,128]
//                     [--iterations K] [--serial] [--sampling rows|graph|auto]
//                     [--rounds LANDMARKS_PER_ROUND] [--history] MESH ...
//        BenchmarkMDS --pose [same options] POSE_A POSE_B [POSE_A POSE_B ...]
#include "DijkstraGeodesics.h"
#include "GeodesicSolver.h"
#include "LandmarkMDS.h"
#include "MeshEmbedding.h"
#include "ProcrustesAlignment.h"
#include "TriangleMesh.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <limits>
#include <queue>
#include <sstream>
#include <string>
#include <sys/resource.h>
#include <sys/wait.h>
#include <thread>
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

/// Reads a triangle OFF file (polygons with more corners are fanned); empty mesh on error.
TriangleMesh ReadOff(const std::string& path)
{
  std::ifstream in(path);
  std::string header;
  long vertices = 0, faces = 0, edges = 0;
  if (!(in >> header >> vertices >> faces >> edges) || header != "OFF")
  {
    return {};
  }
  std::vector<Eigen::Vector3d> points(vertices);
  for (auto& point : points)
  {
    in >> point.x() >> point.y() >> point.z();
  }
  std::vector<std::array<int, 3>> triangles;
  triangles.reserve(faces);
  for (long face = 0; face < faces && in; ++face)
  {
    int corners = 0;
    in >> corners;
    std::vector<int> ids(std::max(0, corners));
    for (int& id : ids)
    {
      in >> id;
    }
    for (int k = 1; k + 1 < corners; ++k)
    {
      triangles.push_back({ ids[0], ids[k], ids[k + 1] });
    }
  }
  return in ? TriangleMesh(std::move(points), std::move(triangles)) : TriangleMesh();
}

TriangleMesh LoadMesh(const std::string& name)
{
  if (name.compare(0, 7, "sphere:") == 0)
  {
    return MakeSphere(std::atoi(name.c_str() + 7));
  }
  return ReadOff(name);
}

struct PipelineOptions
{
  GeodesicMethod Method = GeodesicMethod::Heat;
  std::vector<int> Landmarks{ 64 };
  int Iterations = LandmarkMDSParameters().NumberOfIterations;
  bool Serial = false; // rows and embedding on one thread instead of the default runner
  bool History = false;
  LandmarkSampling Sampling = LandmarkSampling::Rows; // the filter's default
  int LandmarksPerRound = 8; // vtkMDSEmbedding's default; vtkMeshSkeleton's is 1
};

LandmarkMDSParameters MakeParameters(const PipelineOptions& options, int numberOfLandmarks)
{
  LandmarkMDSParameters parameters; // the filter's defaults but the ones given
  parameters.NumberOfLandmarks = numberOfLandmarks;
  parameters.NumberOfIterations = options.Iterations;
  parameters.LandmarksPerRound = options.LandmarksPerRound;
  parameters.Sampling = options.Sampling;
  return parameters;
}

ParallelFor MakeParallelFor(const PipelineOptions& options)
{
  return options.Serial ? GetSerialParallelFor() : ParallelFor();
}

Eigen::MatrixX3d MeshPoints(const TriangleMesh& mesh)
{
  Eigen::MatrixX3d points(mesh.GetNumberOfVertices(), 3);
  for (int i = 0; i < mesh.GetNumberOfVertices(); ++i)
  {
    points.row(i) = mesh.GetPoint(i).transpose();
  }
  return points;
}

/// Pose invariance: both poses embedded with the same parameters, aligned by Procrustes
/// (rotation, reflection, translation), RMS point distance over the first pose's diagonal.
void RunPose(const std::string& first, const std::string& second, const PipelineOptions& options,
  int numberOfLandmarks)
{
  const TriangleMesh meshA = LoadMesh(first), meshB = LoadMesh(second);
  if (meshA.GetNumberOfVertices() == 0 ||
    meshA.GetNumberOfVertices() != meshB.GetNumberOfVertices())
  {
    std::printf("%s / %s: unreadable or different vertex counts\n", first.c_str(), second.c_str());
    return;
  }
  const LandmarkMDSParameters parameters = MakeParameters(options, numberOfLandmarks);
  const auto start = Clock::now();
  const auto solverA = CreateGeodesicSolver(options.Method, meshA);
  const LandmarkMDSResult a =
    ComputeMeshEmbedding(*solverA, meshA, parameters, MakeParallelFor(options));
  const auto solverB = CreateGeodesicSolver(options.Method, meshB);
  const LandmarkMDSResult b =
    ComputeMeshEmbedding(*solverB, meshB, parameters, MakeParallelFor(options));
  const double seconds = Seconds(start);
  const double diagonal = meshA.GetBoundingBoxDiagonal();
  const double inputRms =
    AlignProcrustes(MeshPoints(meshB), MeshPoints(meshA)).RootMeanSquareDistance / diagonal;
  const double embeddingRms = a.Success && b.Success
    ? AlignProcrustes(b.Points, a.Points).RootMeanSquareDistance / diagonal
    : std::numeric_limits<double>::quiet_NaN();
  const std::string label = first.substr(first.find_last_of('/') + 1);
  std::printf("%-22s %8d %4d  poses %.4f  embeddings %.4f  stress %.5f %.5f  (%.2f s, %d it)\n",
    label.c_str(), meshA.GetNumberOfVertices(), numberOfLandmarks, inputRms, embeddingRms,
    a.NormalizedStressAfter, b.NormalizedStressAfter, seconds, a.IterationsDone);
  std::fflush(stdout);
}

void RunPipeline(const std::string& name, const PipelineOptions& options, int numberOfLandmarks)
{
  const auto loadStart = Clock::now();
  const TriangleMesh mesh = LoadMesh(name);
  const double loadSeconds = Seconds(loadStart);
  const int count = mesh.GetNumberOfVertices();
  if (count == 0)
  {
    std::printf("%s: could not be read\n", name.c_str());
    return;
  }
  const double residentBefore = StatusMegabytes("VmRSS");

  const auto start = Clock::now();
  const double cpuStart = ProcessCpuSeconds();
  const std::unique_ptr<GeodesicSolver> solver = CreateGeodesicSolver(options.Method, mesh);
  const double setupSeconds = Seconds(start);
  if (!solver || !solver->IsValid())
  {
    std::printf("%s: solver set-up failed: %s\n", name.c_str(),
      solver ? solver->GetError().c_str() : "method not available");
    return;
  }
  const LandmarkMDSParameters parameters = MakeParameters(options, numberOfLandmarks);
  const LandmarkMDSResult result =
    ComputeMeshEmbedding(*solver, mesh, parameters, MakeParallelFor(options));
  const double totalSeconds = Seconds(start);
  const double cpuSeconds = ProcessCpuSeconds() - cpuStart;
  const double peak = StatusMegabytes("VmHWM");
  std::string label = name.substr(name.find_last_of('/') + 1);
  std::printf("%-22s %8d %4d %7.2f %7.2f %7.2f %7.2f %7.2f %7.2f %7.2f %7.0f %7.0f %8.5f %8.5f "
              "%3d (load %.1f s) %s\n",
    label.c_str(), count, numberOfLandmarks, setupSeconds, result.SelectionSeconds,
    result.RowsSeconds, result.EmbeddingSeconds, result.RefinementSeconds, totalSeconds, cpuSeconds,
    peak, peak - residentBefore, result.NormalizedStressBefore, result.NormalizedStressAfter,
    result.IterationsDone, loadSeconds, result.Success ? "" : result.Error.c_str());
  if (options.History)
  {
    std::printf("  stress history:");
    for (double stress : result.StressHistory)
    {
      std::printf(" %.5f", stress);
    }
    std::printf("\n");
  }
  std::fflush(stdout);
}

std::vector<int> ParseList(const std::string& text)
{
  std::vector<int> values;
  std::stringstream stream(text);
  std::string item;
  while (std::getline(stream, item, ','))
  {
    values.push_back(std::atoi(item.c_str()));
  }
  return values;
}

template <typename Function>
void RunInChild(const Function& function)
{
  std::fflush(stdout); // the child would print the parent's buffered lines again
  const pid_t child = fork();
  if (child == 0)
  {
    function();
    std::_Exit(0);
  }
  int status = 0;
  waitpid(child, &status, 0);
}

int PipelineMain(int argc, char** argv, bool pose)
{
  PipelineOptions options;
  std::vector<std::string> meshes;
  for (int k = 2; k < argc; ++k)
  {
    const std::string argument = argv[k];
    const bool hasValue = k + 1 < argc;
    if (argument == "--method" && hasValue)
    {
      const std::string method = argv[++k];
      options.Method = method == "dijkstra" ? GeodesicMethod::Dijkstra
        : method == "exact"                 ? GeodesicMethod::Exact
        : method == "fastmarching"          ? GeodesicMethod::FastMarching
                                            : GeodesicMethod::Heat;
    }
    else if (argument == "--landmarks" && hasValue)
    {
      options.Landmarks = ParseList(argv[++k]);
    }
    else if (argument == "--iterations" && hasValue)
    {
      options.Iterations = std::atoi(argv[++k]);
    }
    else if (argument == "--sampling" && hasValue)
    {
      const std::string sampling = argv[++k];
      options.Sampling = sampling == "rows" ? LandmarkSampling::Rows
        : sampling == "graph"               ? LandmarkSampling::EdgeGraph
                                            : LandmarkSampling::Automatic;
    }
    else if (argument == "--rounds" && hasValue)
    {
      options.LandmarksPerRound = std::atoi(argv[++k]);
    }
    else if (argument == "--history")
    {
      options.History = true;
    }
    else if (argument == "--serial")
    {
      options.Serial = true;
    }
    else
    {
      meshes.push_back(argument);
    }
  }
  if (pose)
  {
    std::printf("Pose invariance, geodesic method %s, %d stress iterations: Procrustes RMS / "
                "diagonal of the inputs and of the embeddings.\n",
      GetGeodesicMethodName(options.Method), options.Iterations);
    for (std::size_t k = 0; k + 1 < meshes.size(); k += 2)
    {
      for (int landmarks : options.Landmarks)
      {
        RunInChild([&]() { RunPose(meshes[k], meshes[k + 1], options, landmarks); });
      }
    }
    return 0;
  }
  if (meshes.empty())
  {
    meshes = { "sphere:3000", "sphere:100000", "sphere:1000000" };
  }
  std::printf("Pipeline of vtkMDSEmbedding on one connected mesh, geodesic method %s, %d stress "
              "iterations, %u hardware threads. Seconds per phase: set-up of the solver, landmark "
              "selection (outside the oracle), rows (inside the oracle), MDS (classical + "
              "Nystrom), SMACOF; total = set-up to result (wall), cpu = CPU seconds of all threads "
              "over that span. peak = VmHWM, +MB = VmHWM - VmRSS "
              "after loading the mesh.\n",
    GetGeodesicMethodName(options.Method), options.Iterations, std::thread::hardware_concurrency());
  std::printf("%-22s %8s %4s %7s %7s %7s %7s %7s %7s %7s %7s %7s %8s %8s %3s\n", "mesh", "N", "L",
    "set-up", "select", "rows", "MDS", "SMACOF", "total", "cpu", "peakMB", "+MB", "stress0",
    "stress", "it");
  for (const std::string& mesh : meshes)
  {
    for (int landmarks : options.Landmarks)
    {
      RunInChild([&]() { RunPipeline(mesh, options, landmarks); });
    }
  }
  return 0;
}

} // namespace

int main(int argc, char** argv)
{
  if (argc > 1 && (std::string(argv[1]) == "--pipeline" || std::string(argv[1]) == "--pose"))
  {
    return PipelineMain(argc, argv, std::string(argv[1]) == "--pose");
  }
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
