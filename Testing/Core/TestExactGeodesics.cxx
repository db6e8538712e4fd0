// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file TestExactGeodesics.cxx
 * @brief Accuracy, exactness, robustness and timing tests of ExactGeodesicSolver (ICH).
 *
 * Exactness is decided on flat and developable meshes where the polyhedral geodesic distance is
 * known in closed form (irregular plane -> Euclidean, L-shaped plane -> around the reflex
 * corner, open prism -> unrolled strip); accuracy on icospheres is measured against the great
 * circle distance acos(p . q). Returns 0 on success, 1 on failure; prints every measured value.
 *
 * Build (from the repository root):
 *   g++ -std=c++17 -O2 -Wall -Wextra -I/usr/include/eigen3 -IFilters/Core/Common \
 *     -IFilters/Core/Geodesics -ITesting/Support Filters/Core/Common/TriangleMesh.cxx \
 *     Filters/Core/Geodesics/ExactGeodesics.cxx \
 *     Testing/Support/SyntheticMeshes.cxx Testing/Core/TestExactGeodesics.cxx -o /tmp/exact_test
 * The 163,842-vertex timing (~25 s of CPU) is skipped with the argument "--quick".
 */
#include "ExactGeodesics.h"
#include "MeshSkeletonTestUtilities.h"
#include "SyntheticMeshes.h"
#include "Timer.h"
#include "TriangleMesh.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <limits>
#include <memory>
#include <random>
#include <thread>
#include <vector>

using namespace meshskeleton;

namespace
{

int NearestVertex(const TriangleMesh& mesh, const Eigen::Vector3d& target)
{
  int best = 0;
  for (int v = 1; v < mesh.GetNumberOfVertices(); ++v)
  {
    if ((mesh.GetPoint(v) - target).squaredNorm() < (mesh.GetPoint(best) - target).squaredNorm())
    {
      best = v;
    }
  }
  return best;
}

/// Largest |computed - expected| / expected over vertices with expected > 0 (and finite).
double MaximumRelativeError(
  const std::vector<double>& computed, const std::vector<double>& expected)
{
  double worst = 0.0;
  for (std::size_t v = 0; v < computed.size(); ++v)
  {
    if (expected[v] > 1e-12 && std::isfinite(expected[v]))
    {
      worst = std::max(worst, std::abs(computed[v] - expected[v]) / expected[v]);
    }
    else if (expected[v] == 0.0)
    {
      worst = std::max(worst, std::abs(computed[v]));
    }
  }
  return worst;
}

std::vector<double> Solve(const ExactGeodesicSolver& solver, const std::vector<int>& seeds,
  ExactGeodesicStatistics* statistics = nullptr)
{
  ExactGeodesicStatistics local;
  std::vector<double> distances = solver.Compute(seeds, statistics ? statistics : &local);
  return distances;
}

void PrintStatistics(const ExactGeodesicStatistics& s)
{
  std::printf("    windows created %lld, propagated %lld, pseudo-sources %lld, peak queue %lld, "
              "repaired %lld, budget exceeded %d\n",
    static_cast<long long>(s.WindowsCreated), static_cast<long long>(s.WindowsPropagated),
    static_cast<long long>(s.PseudoSourcesPropagated), static_cast<long long>(s.MaximumQueueSize),
    static_cast<long long>(s.VerticesRepaired), s.BudgetExceeded ? 1 : 0);
}

// --- Flat irregular plane: distance must be Euclidean (the unit square is convex). ----------
void TestIrregularPlane(testing::Checker& check)
{
  std::printf("Flat irregular plane (exact = Euclidean)\n");
  const TriangleMesh mesh = synthetic::MakeIrregularPlane(48, 40, 0.3, 11);
  const ExactGeodesicSolver solver(mesh);
  std::printf("  %d vertices, %d pseudo-source vertices (boundary)\n", mesh.GetNumberOfVertices(),
    solver.GetNumberOfPseudoSourceVertices());
  const std::vector<int> sources = { NearestVertex(mesh, { 0.5, 0.5, 0 }), 0,
    NearestVertex(mesh, { 0.37, 0.0, 0 }), NearestVertex(mesh, { 0.91, 0.23, 0 }) };
  double worst = 0.0;
  bool repaired = false;
  for (int source : sources)
  {
    ExactGeodesicStatistics statistics;
    const Timer timer;
    const std::vector<double> distances = Solve(solver, { source }, &statistics);
    const double elapsed = timer.GetSeconds();
    std::vector<double> expected(distances.size());
    for (int v = 0; v < mesh.GetNumberOfVertices(); ++v)
    {
      expected[v] = (mesh.GetPoint(v) - mesh.GetPoint(source)).norm();
    }
    const double error = MaximumRelativeError(distances, expected);
    std::printf("  source %5d: max relative error %.3e (%.3f s)\n", source, error, elapsed);
    PrintStatistics(statistics);
    worst = std::max(worst, error);
    repaired = repaired || statistics.VerticesRepaired > 0;
  }
  check.True("plane: max relative error vs Euclidean <= 1e-9", worst <= 1e-9);
  check.True("plane: no vertex left to the edge relaxation", !repaired);

  // Multi-source: distance to the nearest seed, = min of the single-source fields.
  std::vector<double> minimum(mesh.GetNumberOfVertices(), std::numeric_limits<double>::infinity());
  for (int source : sources)
  {
    const std::vector<double> single = Solve(solver, { source });
    for (std::size_t v = 0; v < single.size(); ++v)
    {
      minimum[v] = std::min(minimum[v], single[v]);
    }
  }
  const std::vector<double> multi = Solve(solver, sources);
  const double multiError = MaximumRelativeError(multi, minimum);
  std::printf(
    "  multi-source vs min of single sources: max relative difference %.3e\n", multiError);
  check.True("plane: multi-source = min of single sources", multiError <= 1e-12);
}

// --- L-shaped flat domain: shortest paths bend at the reflex boundary corner (0.5, 0.5). ------
void TestLShapedPlane(testing::Checker& check)
{
  std::printf("Flat L-shaped domain (exact = straight or via the reflex corner)\n");
  const int n = 40; // cells per side of the unit square; the quadrant [0.5,1]^2 is removed
  std::mt19937 generator(5);
  std::uniform_real_distribution<double> uniform(-0.3, 0.3);
  std::bernoulli_distribution coin(0.5);
  std::vector<Eigen::Vector3d> points;
  for (int j = 0; j <= n; ++j)
  {
    for (int i = 0; i <= n; ++i)
    {
      double x = static_cast<double>(i) / n;
      double y = static_cast<double>(j) / n;
      const bool onBoundary = i == 0 || j == 0 || i == n || j == n || (i == n / 2 && j >= n / 2) ||
        (j == n / 2 && i >= n / 2);
      const double dx = uniform(generator);
      const double dy = uniform(generator);
      if (!onBoundary)
      {
        x += dx / n;
        y += dy / n;
      }
      points.emplace_back(x, y, 0.0);
    }
  }
  std::vector<std::array<int, 3>> triangles;
  for (int j = 0; j < n; ++j)
  {
    for (int i = 0; i < n; ++i)
    {
      if (i >= n / 2 && j >= n / 2)
      {
        continue; // removed quadrant; its interior grid vertices stay isolated (-> +inf)
      }
      const int v00 = j * (n + 1) + i;
      const int v10 = v00 + 1;
      const int v01 = v00 + n + 1;
      const int v11 = v01 + 1;
      if (coin(generator))
      {
        triangles.push_back({ v00, v10, v11 });
        triangles.push_back({ v00, v11, v01 });
      }
      else
      {
        triangles.push_back({ v00, v10, v01 });
        triangles.push_back({ v10, v11, v01 });
      }
    }
  }
  const TriangleMesh mesh(points, triangles);
  const ExactGeodesicSolver solver(mesh);
  const Eigen::Vector2d corner(0.5, 0.5);
  // True when segment a-b passes through the open removed square (0.5,1)x(0.5,1).
  auto blocked = [](const Eigen::Vector2d& a, const Eigen::Vector2d& b)
  {
    double t0 = 0.0;
    double t1 = 1.0;
    const Eigen::Vector2d d = b - a;
    for (int axis = 0; axis < 2; ++axis)
    {
      if (std::abs(d[axis]) < 1e-15)
      {
        if (a[axis] <= 0.5 + 1e-12 || a[axis] >= 1.0)
        {
          return false;
        }
        continue;
      }
      double ta = (0.5 - a[axis]) / d[axis];
      double tb = (1.0 - a[axis]) / d[axis];
      if (ta > tb)
      {
        std::swap(ta, tb);
      }
      t0 = std::max(t0, ta);
      t1 = std::min(t1, tb);
    }
    if (t1 - t0 < 1e-12)
    {
      return false;
    }
    const Eigen::Vector2d middle = a + 0.5 * (t0 + t1) * d;
    return middle.x() > 0.5 + 1e-12 && middle.y() > 0.5 + 1e-12;
  };
  std::vector<char> used(points.size(), 0);
  for (const auto& t : triangles)
  {
    used[t[0]] = used[t[1]] = used[t[2]] = 1;
  }
  double worst = 0.0;
  bool isolatedInfinite = true;
  bool repaired = false;
  for (const Eigen::Vector3d& target :
    { Eigen::Vector3d(0.8, 0.2, 0), Eigen::Vector3d(0.97, 0.5, 0), Eigen::Vector3d(0.3, 0.9, 0) })
  {
    const int source = NearestVertex(mesh, target);
    ExactGeodesicStatistics statistics;
    const std::vector<double> distances = Solve(solver, { source }, &statistics);
    const Eigen::Vector2d s = mesh.GetPoint(source).head<2>();
    std::vector<double> expected(distances.size(), 0.0);
    for (int v = 0; v < mesh.GetNumberOfVertices(); ++v)
    {
      if (!used[v])
      {
        isolatedInfinite = isolatedInfinite && std::isinf(distances[v]);
        expected[v] = std::numeric_limits<double>::infinity();
        continue;
      }
      const Eigen::Vector2d x = mesh.GetPoint(v).head<2>();
      expected[v] = blocked(s, x) ? (s - corner).norm() + (corner - x).norm() : (s - x).norm();
    }
    const double error = MaximumRelativeError(distances, expected);
    std::printf("  source %5d: max relative error %.3e\n", source, error);
    PrintStatistics(statistics);
    worst = std::max(worst, error);
    repaired = repaired || statistics.VerticesRepaired > 0;
  }
  check.True("L-shape: max relative error vs analytic <= 1e-9", worst <= 1e-9);
  check.True("L-shape: isolated vertices are +inf", isolatedInfinite);
  check.True("L-shape: no vertex left to the edge relaxation", !repaired);
}

// --- Open prism (polygonal cylinder): developable, exact = straight line in the unrolled strip.
void TestOpenCylinder(testing::Checker& check)
{
  std::printf("Open cylinder / prism with two boundary loops (exact = unrolled strip)\n");
  const int around = 48;
  const int along = 30;
  const double radius = 1.0;
  const double height = 3.0;
  const TriangleMesh mesh = synthetic::MakeOpenCylinder(radius, height, around, along);
  const ExactGeodesicSolver solver(mesh);
  const double chord = (mesh.GetPoint(1) - mesh.GetPoint(0)).norm();
  double worst = 0.0;
  double smoothWorst = 0.0;
  bool repaired = false;
  for (int source : { 0, 15 * around + 7, along * around + 30 })
  {
    ExactGeodesicStatistics statistics;
    const std::vector<double> distances = Solve(solver, { source }, &statistics);
    std::vector<double> expected(distances.size());
    std::vector<double> smooth(distances.size());
    const int sourceIndex = source % around;
    const double sourceZ = mesh.GetPoint(source).z();
    for (int v = 0; v < mesh.GetNumberOfVertices(); ++v)
    {
      const int steps = std::abs(v % around - sourceIndex);
      const double wrapped = std::min(steps, around - steps);
      const double dz = mesh.GetPoint(v).z() - sourceZ;
      expected[v] = std::hypot(chord * wrapped, dz);
      smooth[v] = std::hypot(radius * 2.0 * M_PI * wrapped / around, dz);
    }
    const double error = MaximumRelativeError(distances, expected);
    const double smoothError = MaximumRelativeError(distances, smooth);
    std::printf("  source %5d: max relative error %.3e vs unrolled prism (%.3e vs smooth "
                "cylinder)\n",
      source, error, smoothError);
    PrintStatistics(statistics);
    worst = std::max(worst, error);
    smoothWorst = std::max(smoothWorst, smoothError);
    repaired = repaired || statistics.VerticesRepaired > 0;
  }
  check.True("cylinder: max relative error vs unrolled distance <= 1e-9", worst <= 1e-9);
  check.True("cylinder: no vertex left to the edge relaxation", !repaired);
}

// --- Icospheres: accuracy vs great circle, convergence, timings. ---------------------------
struct SphereResult
{
  double MeanError = 0.0;
  double MaxError = 0.0;
  double Seconds = 0.0;
  double CpuSeconds = 0.0;
};

SphereResult MeasureSphere(int level, int numberOfSources, bool print)
{
  const TriangleMesh mesh = synthetic::MakeIcosphere(level, 1.0);
  const Timer setupTimer;
  const ExactGeodesicSolver solver(mesh);
  const double setup = setupTimer.GetSeconds();
  SphereResult result;
  double errorSum = 0.0;
  std::size_t count = 0;
  const int n = mesh.GetNumberOfVertices();
  for (int k = 0; k < numberOfSources; ++k)
  {
    const int source = static_cast<int>((static_cast<long long>(k) * 7919 * 13 + 5) % n);
    ExactGeodesicStatistics statistics;
    const Timer timer;
    const std::clock_t cpuStart = std::clock();
    const std::vector<double> distances = Solve(solver, { source }, &statistics);
    const double elapsed = timer.GetSeconds();
    const double cpu = static_cast<double>(std::clock() - cpuStart) / CLOCKS_PER_SEC;
    result.Seconds += elapsed;
    result.CpuSeconds += cpu;
    double sourceSum = 0.0;
    for (int v = 0; v < n; ++v)
    {
      if (v == source)
      {
        continue;
      }
      const double cosine = std::clamp(mesh.GetPoint(v).dot(mesh.GetPoint(source)), -1.0, 1.0);
      const double truth = std::acos(cosine);
      const double error = std::abs(distances[v] - truth) / truth;
      sourceSum += error;
      result.MaxError = std::max(result.MaxError, error);
    }
    errorSum += sourceSum;
    count += static_cast<std::size_t>(n - 1);
    if (print)
    {
      std::printf("  level %d (%6d vertices) source %6d: mean rel. error %.4f%%, %.3f s wall, "
                  "%.3f s CPU (setup %.3f s)\n",
        level, n, source, 100.0 * sourceSum / (n - 1), elapsed, cpu, setup);
      PrintStatistics(statistics);
    }
  }
  result.MeanError = errorSum / static_cast<double>(count);
  result.Seconds /= numberOfSources;
  result.CpuSeconds /= numberOfSources;
  return result;
}

void TestIcospheres(testing::Checker& check, bool big)
{
  std::printf("Icospheres (vs great-circle distance)\n");
  const SphereResult level4 = MeasureSphere(4, 3, true);
  const SphereResult level5 = MeasureSphere(5, 2, true);
  const SphereResult level6 = MeasureSphere(6, 1, true);
  std::printf("  mean relative error: 2562: %.4f%%  10242: %.4f%%  40962: %.4f%%\n",
    100 * level4.MeanError, 100 * level5.MeanError, 100 * level6.MeanError);
  std::printf("  max relative error:  2562: %.4f%%  10242: %.4f%%  40962: %.4f%%\n",
    100 * level4.MaxError, 100 * level5.MaxError, 100 * level6.MaxError);
  std::printf("  time per source:     2562: %.3f s  10242: %.3f s  40962: %.3f s (CPU %.3f / "
              "%.3f / %.3f s)\n",
    level4.Seconds, level5.Seconds, level6.Seconds, level4.CpuSeconds, level5.CpuSeconds,
    level6.CpuSeconds);
  // Measured 0.0146% (polyhedral vs smooth sphere, O(h^2)); tolerance 1.5x.
  check.True("sphere 10242: mean relative error <= 0.022%", level5.MeanError <= 0.00022);
  check.True("sphere 40962: mean relative error <= 0.0056%", level6.MeanError <= 0.000056);
  check.True("sphere: error decreases with refinement",
    level4.MeanError > level5.MeanError && level5.MeanError > level6.MeanError);
  if (big)
  {
    const SphereResult level7 = MeasureSphere(7, 1, true);
    std::printf("  163842 vertices: mean relative error %.4f%%, %.3f s wall, %.3f s CPU\n",
      100 * level7.MeanError, level7.Seconds, level7.CpuSeconds);
    check.True("sphere 163842: error below the 40962 one", level7.MeanError < level6.MeanError);
  }
}

// --- Symmetry and multi-source on irregular curved meshes (jittered sphere, torus w/ saddles).
void TestSymmetry(testing::Checker& check)
{
  std::printf("Symmetry d(a,b) = d(b,a) and multi-source on irregular meshes\n");
  const TriangleMesh sphere = synthetic::MakeJitteredIcosphere(4, 0.35, 3);
  const TriangleMesh torus = synthetic::MakeTorus(2.0, 0.7, 64, 24);
  for (const TriangleMesh* mesh : { &sphere, &torus })
  {
    const ExactGeodesicSolver solver(*mesh);
    const int n = mesh->GetNumberOfVertices();
    std::printf("  %s: %d vertices, %d pseudo-source vertices (saddles)\n",
      mesh == &sphere ? "jittered sphere" : "torus", n, solver.GetNumberOfPseudoSourceVertices());
    std::vector<int> sources;
    for (int k = 0; k < 6; ++k)
    {
      sources.push_back(static_cast<int>((k * 104729LL + 17) % n));
    }
    std::vector<std::vector<double>> fields;
    bool repaired = false;
    for (int source : sources)
    {
      ExactGeodesicStatistics statistics;
      fields.push_back(Solve(solver, { source }, &statistics));
      repaired = repaired || statistics.VerticesRepaired > 0;
    }
    double asymmetry = 0.0;
    for (std::size_t a = 0; a < sources.size(); ++a)
    {
      for (std::size_t b = a + 1; b < sources.size(); ++b)
      {
        const double dab = fields[a][sources[b]];
        const double dba = fields[b][sources[a]];
        asymmetry = std::max(asymmetry, std::abs(dab - dba) / std::max(dab, dba));
      }
    }
    std::printf("    max relative asymmetry %.3e\n", asymmetry);
    check.True("symmetry d(a,b) = d(b,a) to 1e-10", asymmetry <= 1e-10);
    check.True("no vertex left to the edge relaxation", !repaired);

    // Exact distances lie between the chord and the edge-graph distance; check the chord bound.
    bool aboveChord = true;
    for (std::size_t k = 0; k < sources.size(); ++k)
    {
      for (int v = 0; v < n; ++v)
      {
        const double chord = (mesh->GetPoint(v) - mesh->GetPoint(sources[k])).norm();
        aboveChord = aboveChord && fields[k][v] >= chord * (1 - 1e-12);
      }
    }
    check.True("distance >= straight 3D chord", aboveChord);

    std::vector<double> minimum(n, std::numeric_limits<double>::infinity());
    for (const auto& field : fields)
    {
      for (int v = 0; v < n; ++v)
      {
        minimum[v] = std::min(minimum[v], field[v]);
      }
    }
    const double multiError = MaximumRelativeError(Solve(solver, sources), minimum);
    std::printf("    multi-source vs min of singles: max relative difference %.3e\n", multiError);
    check.True("multi-source = min of single sources", multiError <= 1e-12);
  }
}

// --- Disconnected mesh, empty / invalid seeds, degenerate triangles, concurrency. ----------
void TestRobustness(testing::Checker& check)
{
  std::printf("Robustness\n");
  const TriangleMesh twoSpheres = synthetic::MakeTwoSpheres(3);
  const int half = twoSpheres.GetNumberOfVertices() / 2;
  const ExactGeodesicSolver solver(twoSpheres);
  const std::vector<double> distances = solver.Compute({ 0, -5, 1 << 30 });
  bool firstFinite = true;
  bool secondInfinite = true;
  for (int v = 0; v < 2 * half; ++v)
  {
    (v < half ? firstFinite : secondInfinite) =
      (v < half ? firstFinite && std::isfinite(distances[v])
                : secondInfinite && std::isinf(distances[v]));
  }
  check.True("two spheres: seeded component finite, other +inf", firstFinite && secondInfinite);
  const std::unique_ptr<GeodesicSolver> generic = CreateExactGeodesicSolver(twoSpheres);
  check.True("factory: CreateExactGeodesicSolver through the GeodesicSolver interface",
    generic && generic->GetMethod() == GeodesicMethod::Exact && generic->IsValid() &&
      generic->Compute({ 0 }) == solver.Compute({ 0 }));
  const std::vector<double> none = solver.Compute({});
  check.True("no seed: every distance +inf",
    std::all_of(none.begin(), none.end(), [](double d) { return std::isinf(d); }));

  // Zero-area triangles on an intrinsically flat plane (truth = Euclidean):
  //  - a "cap": an interior edge a b is split at its midpoint m on one side only and the
  //    T-junction is closed by the zero-area triangle (a, b, m);
  //  - a duplicated vertex: an interior vertex x is split into x and x' at the same position,
  //    the two halves of its fan being stitched by the zero-area triangles (x, x', y), (x', x, z).
  {
    const TriangleMesh plane = synthetic::MakeIrregularPlane(20, 20, 0.25, 4);
    std::vector<Eigen::Vector3d> points = plane.GetPoints();
    std::vector<std::array<int, 3>> triangles = plane.GetTriangles();
    auto contains = [](const std::array<int, 3>& t, int v)
    { return t[0] == v || t[1] == v || t[2] == v; };
    // Cap on the edge between grid vertices (5,5) and (6,5).
    const int a = 5 * 21 + 5;
    int b = -1;
    std::vector<int> sharing;
    for (int t = 0; t < static_cast<int>(triangles.size()) && b < 0; ++t)
    {
      if (contains(triangles[t], a))
      {
        for (int v : triangles[t])
        {
          if (v != a && b < 0)
          {
            b = v;
          }
        }
      }
    }
    for (int t = 0; t < static_cast<int>(triangles.size()); ++t)
    {
      if (contains(triangles[t], a) && contains(triangles[t], b))
      {
        sharing.push_back(t);
      }
    }
    const int m = static_cast<int>(points.size());
    points.push_back(0.5 * (points[a] + points[b]));
    const std::array<int, 3> split = triangles[sharing[1]];
    std::array<int, 3> first = split;
    std::array<int, 3> second = split;
    for (int k = 0; k < 3; ++k)
    {
      first[k] = split[k] == b ? m : split[k];
      second[k] = split[k] == a ? m : split[k];
    }
    triangles[sharing[1]] = first;
    triangles.push_back(second);
    triangles.push_back({ a, b, m });

    // Duplicated vertex: grid vertex (12, 13); order its fan, give half of it to x'.
    const int x = 13 * 21 + 12;
    std::vector<int> fan;
    for (int t = 0; t < static_cast<int>(triangles.size()); ++t)
    {
      if (contains(triangles[t], x))
      {
        fan.push_back(t);
      }
    }
    auto nextAround = [&](int t) { // vertex after x in triangle t (counter-clockwise)
      const auto& tri = triangles[t];
      const int k = tri[0] == x ? 0 : (tri[1] == x ? 1 : 2);
      return tri[(k + 1) % 3];
    };
    auto previousAround = [&](int t)
    {
      const auto& tri = triangles[t];
      const int k = tri[0] == x ? 0 : (tri[1] == x ? 1 : 2);
      return tri[(k + 2) % 3];
    };
    std::vector<int> ordered{ fan[0] };
    while (ordered.size() < fan.size())
    {
      const int link = previousAround(ordered.back());
      for (int t : fan)
      {
        if (nextAround(t) == link)
        {
          ordered.push_back(t);
          break;
        }
      }
    }
    const int xPrime = static_cast<int>(points.size());
    points.push_back(points[x]);
    const std::size_t halfFan = ordered.size() / 2;
    const int y = nextAround(ordered[0]);
    const int z = nextAround(ordered[halfFan]);
    for (std::size_t k = halfFan; k < ordered.size(); ++k)
    {
      for (int& v : triangles[ordered[k]])
      {
        v = v == x ? xPrime : v;
      }
    }
    triangles.push_back({ x, y, xPrime });
    triangles.push_back({ xPrime, z, x });

    const TriangleMesh degenerate(points, triangles);
    const ExactGeodesicSolver degenerateSolver(degenerate);
    double worst = 0.0;
    bool exceeded = false;
    for (int source : { 3 * 21 + 15, m, x, xPrime, 17 * 21 + 2 })
    {
      ExactGeodesicStatistics statistics;
      const std::vector<double> result = Solve(degenerateSolver, { source }, &statistics);
      std::vector<double> expected(result.size());
      for (std::size_t v = 0; v < result.size(); ++v)
      {
        expected[v] = (points[v] - points[source]).norm();
      }
      const double error = MaximumRelativeError(result, expected);
      std::printf(
        "  plane with zero-area triangles, source %4d: max relative error %.3e\n", source, error);
      PrintStatistics(statistics);
      worst = std::max(worst, error);
      exceeded = exceeded || statistics.BudgetExceeded;
    }
    check.True("zero-area triangles (cap, duplicated vertex): exact", worst <= 1e-9 && !exceeded);
  }

  // Concurrent queries give the same result as serial ones.
  {
    const TriangleMesh mesh = synthetic::MakeJitteredIcosphere(5, 0.3, 9);
    const ExactGeodesicSolver sphereSolver(mesh);
    const std::vector<int> seeds = { 3, 4000, 9000, 777 };
    std::vector<std::vector<double>> serial;
    for (int seed : seeds)
    {
      serial.push_back(sphereSolver.Compute({ seed }));
    }
    std::vector<std::vector<double>> parallel(seeds.size());
    std::vector<std::thread> threads;
    for (std::size_t k = 0; k < seeds.size(); ++k)
    {
      threads.emplace_back([&, k] { parallel[k] = sphereSolver.Compute({ seeds[k] }); });
    }
    for (auto& thread : threads)
    {
      thread.join();
    }
    check.True("concurrent Compute() = serial Compute()", parallel == serial);
  }
}

} // namespace

int main(int argc, char* argv[])
{
  const bool big = !(argc > 1 && std::strcmp(argv[1], "--quick") == 0);
  const Timer timer;
  testing::Checker check("TestExactGeodesics");
  TestIrregularPlane(check);
  TestLShapedPlane(check);
  TestOpenCylinder(check);
  TestSymmetry(check);
  TestRobustness(check);
  TestIcospheres(check, big);
  std::printf("TestExactGeodesics: %.1f s\n", timer.GetSeconds());
  return check.Result();
}
