// SPDX-License-Identifier: BSD-3-Clause
// Checks of the geodesic core (Dijkstra, heat method, fast marching, multi-source rows, surface
// paths) on
// synthetic meshes with known distances. Returns 0 when every check passes, 1 otherwise.
//
// Relative errors exclude vertices closer to the source than 3 mean edge lengths: there the
// exact distance is of the order of the discretization and relative errors are meaningless.
// Tolerances are ~1.5x the values measured when the test was written (see the printed values).
#include "DijkstraGeodesics.h"
#include "FastMarchingGeodesics.h"
#include "GeodesicSolver.h"
#include "HeatGeodesics.h"
#include "LongEdgeSplitting.h"
#include "MeshSkeletonTestUtilities.h"
#include "MultiSourceGeodesics.h"
#include "SurfacePaths.h"
#include "SyntheticMeshes.h"
#include "TriangleMesh.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <random>
#include <string>
#include <vector>

using namespace meshskeleton;

namespace
{

constexpr double Pi = 3.14159265358979323846;

struct ErrorStatistics
{
  double Mean = 0.0;
  double Maximum = 0.0;
  int Count = 0;
};

/// Relative error of `computed` against `exact(v)`, over vertices with exact >= minimumDistance.
ErrorStatistics RelativeError(const std::vector<double>& computed,
  const std::function<double(int)>& exact, double minimumDistance)
{
  ErrorStatistics statistics;
  double sum = 0.0;
  for (int v = 0; v < static_cast<int>(computed.size()); ++v)
  {
    const double reference = exact(v);
    if (reference < minimumDistance)
    {
      continue;
    }
    const double error = std::abs(computed[v] - reference) / reference;
    sum += error;
    statistics.Maximum = std::max(statistics.Maximum, error);
    ++statistics.Count;
  }
  statistics.Mean = statistics.Count > 0 ? sum / statistics.Count : 0.0;
  return statistics;
}

double GreatCircle(const TriangleMesh& mesh, int a, int b)
{
  return std::acos(std::clamp(mesh.GetPoint(a).dot(mesh.GetPoint(b)), -1.0, 1.0));
}

/// `count` vertices drawn with a fixed seed (the same samples in every run).
std::vector<int> PickSampleVertices(int numberOfVertices, int count, unsigned seed)
{
  std::mt19937 generator(seed);
  std::uniform_int_distribution<int> pick(0, numberOfVertices - 1);
  std::vector<int> samples;
  for (int i = 0; i < count; ++i)
  {
    samples.push_back(pick(generator));
  }
  return samples;
}

/// Symmetry and triangle inequality of distance rows between sample vertices (row r from
/// samples[r]), over the pairs farther apart than 3 mean edge lengths `h`.
struct MetricFigures
{
  double MeanAsymmetry = 0.0;  ///< mean |d(a,b) - d(b,a)| / max
  double WorstAsymmetry = 0.0; ///< largest of the same
  /// Worst (d(a,c) - d(a,b) - d(b,c)) / d(a,c): <= 0 for a metric.
  double WorstViolation = -std::numeric_limits<double>::infinity();
};
MetricFigures MeasureMetric(const DistanceMatrix& rows, const std::vector<int>& samples, double h)
{
  MetricFigures figures;
  int pairs = 0;
  for (std::size_t a = 0; a < samples.size(); ++a)
  {
    for (std::size_t b = 0; b < samples.size(); ++b)
    {
      const double ab = rows(a, samples[b]);
      const double ba = rows(b, samples[a]);
      if (a < b && ab > 3 * h)
      {
        const double difference = std::abs(ab - ba) / std::max(ab, ba);
        figures.MeanAsymmetry += difference;
        figures.WorstAsymmetry = std::max(figures.WorstAsymmetry, difference);
        ++pairs;
      }
      for (std::size_t c = 0; c < samples.size(); ++c)
      {
        const double ac = rows(a, samples[c]);
        if (ac > 3 * h)
        {
          figures.WorstViolation =
            std::max(figures.WorstViolation, (ac - ab - rows(b, samples[c])) / ac);
        }
      }
    }
  }
  figures.MeanAsymmetry /= std::max(1, pairs);
  return figures;
}

void TestSphere(testing::Checker& check)
{
  std::printf("-- unit icosphere, 10242 vertices: analytic great-circle distance\n");
  const TriangleMesh mesh = synthetic::MakeIcosphere(5);
  const double exclusion = 3.0 * mesh.GetMeanEdgeLength();
  const HeatGeodesicSolver heat(mesh);
  const DijkstraGeodesicSolver dijkstra(mesh);
  check.Measured("heat solver valid", heat.IsValid(), heat.IsValid(), 1);
  double heatMean = 0.0;
  double heatMaximum = 0.0;
  double dijkstraMean = 0.0;
  const std::vector<int> sources = { 0, 1000, 5000, 10241 };
  for (int source : sources)
  {
    auto exact = [&](int v) { return GreatCircle(mesh, source, v); };
    const ErrorStatistics heatError = RelativeError(heat.Compute({ source }), exact, exclusion);
    const ErrorStatistics dijkstraError =
      RelativeError(dijkstra.Compute({ source }), exact, exclusion);
    heatMean += heatError.Mean / sources.size();
    heatMaximum = std::max(heatMaximum, heatError.Maximum);
    dijkstraMean += dijkstraError.Mean / sources.size();
  }
  check.Measured("heat mean relative error (4 sources)", heatMean < 0.005, heatMean, 0.005);
  check.Measured("heat max relative error", heatMaximum < 0.047, heatMaximum, 0.047);
  check.Measured(
    "dijkstra mean relative error (metrication)", dijkstraMean < 0.11, dijkstraMean, 0.11);

  // Irregular sphere: intrinsic Delaunay flips must not hurt, clamping is the fallback.
  const TriangleMesh jittered = synthetic::MakeJitteredIcosphere(5, 0.45, 7);
  GeodesicSolverParameters clampedOptions;
  clampedOptions.HeatIntrinsicDelaunay = false;
  const HeatGeodesicSolver delaunayHeat(jittered);
  const HeatGeodesicSolver clampedHeat(jittered, clampedOptions);
  auto exact = [&](int v) { return GreatCircle(jittered, 0, v); };
  const double jitteredExclusion = 3.0 * jittered.GetMeanEdgeLength();
  const ErrorStatistics delaunayError =
    RelativeError(delaunayHeat.Compute({ 0 }), exact, jitteredExclusion);
  const ErrorStatistics clampedError =
    RelativeError(clampedHeat.Compute({ 0 }), exact, jitteredExclusion);
  check.Measured("jittered sphere: intrinsic flips performed", delaunayHeat.GetNumberOfFlips() > 0,
    static_cast<double>(delaunayHeat.GetNumberOfFlips()), 1);
  check.Measured("jittered sphere: heat (intrinsic Delaunay) mean rel. error",
    delaunayError.Mean < 0.010, delaunayError.Mean, 0.010);
  check.Measured("jittered sphere: heat (clamped cotangents) mean rel. error",
    clampedError.Mean < 0.10, clampedError.Mean, 0.10);
  check.Measured("jittered sphere: intrinsic Delaunay beats clamping",
    delaunayError.Mean < clampedError.Mean, delaunayError.Mean / clampedError.Mean, 1.0);
}

void TestPlane(testing::Checker& check)
{
  std::printf("-- irregular unit square 80x80 cells, random diagonals: Euclidean distance\n");
  const TriangleMesh mesh = synthetic::MakeIrregularPlane(80, 80, 0.3, 42);
  // Every triangle keeps a positive orientation (the generator's jitter is safe).
  double minimumArea = std::numeric_limits<double>::max();
  for (const auto& triangle : mesh.GetTriangles())
  {
    const Eigen::Vector3d a = mesh.GetPoint(triangle[1]) - mesh.GetPoint(triangle[0]);
    const Eigen::Vector3d b = mesh.GetPoint(triangle[2]) - mesh.GetPoint(triangle[0]);
    minimumArea = std::min(minimumArea, 0.5 * (a.x() * b.y() - a.y() * b.x()));
  }
  check.Measured("plane: smallest signed triangle area", minimumArea > 0.0, minimumArea, 0.0);

  const int center = 40 * 81 + 40;
  const HeatGeodesicSolver heat(mesh);
  check.Measured("plane: boundary detected", heat.HasBoundary(), heat.HasBoundary(), 1);
  const std::vector<double> distances = heat.Compute({ center });
  auto exact = [&](int v) { return (mesh.GetPoint(v) - mesh.GetPoint(center)).norm(); };
  const ErrorStatistics error = RelativeError(distances, exact, 3.0 * mesh.GetMeanEdgeLength());
  check.Measured(
    "plane: heat mean relative error (center source)", error.Mean < 0.0077, error.Mean, 0.0077);
  // Corner source: the geodesics run along the boundary, where the heat method is weakest.
  const std::vector<double> cornerDistances = heat.Compute({ 0 });
  auto cornerExact = [&](int v) { return mesh.GetPoint(v).norm(); };
  const ErrorStatistics cornerError =
    RelativeError(cornerDistances, cornerExact, 3.0 * mesh.GetMeanEdgeLength());
  check.Measured("plane: heat mean relative error (corner source)", cornerError.Mean < 0.0085,
    cornerError.Mean, 0.0085);

  // Paths across faces: length close to the straight-line distance.
  double worstPathError = 0.0;
  double worstFieldError = 0.0;
  int reached = 0;
  const std::vector<int> targets = { 0, 80, 81 * 80, 81 * 81 - 1, 10 * 81 + 70, 70 * 81 + 5 };
  for (int target : targets)
  {
    const SurfacePath path = TraceSurfacePath(mesh, distances, { center }, target);
    reached += path.ReachedSeed ? 1 : 0;
    const double length = path.ComputeLength();
    worstPathError = std::max(worstPathError, std::abs(length - exact(target)) / exact(target));
    worstFieldError =
      std::max(worstFieldError, std::abs(length - distances[target]) / distances[target]);
  }
  check.Measured("plane: paths reach the seed", reached == static_cast<int>(targets.size()),
    reached, static_cast<double>(targets.size()));
  check.Measured("plane: max |path length - Euclidean| / Euclidean", worstPathError < 0.0055,
    worstPathError, 0.0055);
  check.Measured("plane: max |path length - heat distance| / distance", worstFieldError < 0.021,
    worstFieldError, 0.021);
}

void TestObtuseStrip(testing::Checker& check)
{
  std::printf("-- strip of flat obtuse triangles (apex ~157 deg), 1 x 0.5: Euclidean distance\n");
  const TriangleMesh mesh = synthetic::MakeObtuseStrip(60, 300, 1.0, 0.5);
  const int source = mesh.GetNumberOfVertices() / 2;
  auto exact = [&](int v) { return (mesh.GetPoint(v) - mesh.GetPoint(source)).norm(); };
  const double exclusion = 3.0 * mesh.GetMeanEdgeLength();
  GeodesicSolverParameters clampedOptions;
  clampedOptions.HeatIntrinsicDelaunay = false;
  const HeatGeodesicSolver delaunayHeat(mesh);
  const HeatGeodesicSolver clampedHeat(mesh, clampedOptions);
  const ErrorStatistics delaunayError =
    RelativeError(delaunayHeat.Compute({ source }), exact, exclusion);
  const ErrorStatistics clampedError =
    RelativeError(clampedHeat.Compute({ source }), exact, exclusion);
  std::printf("   %lld intrinsic flips; clamped-cotangent heat mean rel. error %.4f\n",
    static_cast<long long>(delaunayHeat.GetNumberOfFlips()), clampedError.Mean);
  check.Measured("strip: intrinsic flips performed", delaunayHeat.GetNumberOfFlips() > 0,
    static_cast<double>(delaunayHeat.GetNumberOfFlips()), 1);
  check.Measured("strip: heat (intrinsic Delaunay) mean rel. error", delaunayError.Mean < 0.0105,
    delaunayError.Mean, 0.0105);
  check.Measured("strip: heat (clamped cotangents) finite, mean rel. error",
    std::isfinite(clampedError.Mean) && clampedError.Mean < 0.67, clampedError.Mean, 0.67);
}

void TestMetricProperties(testing::Checker& check)
{
  std::printf("-- metric properties on a torus (R=1, r=0.4, 120x48)\n");
  const TriangleMesh mesh = synthetic::MakeTorus(1.0, 0.4, 120, 48);
  const HeatGeodesicSolver heat(mesh);
  const DijkstraGeodesicSolver dijkstra(mesh);
  const int numberOfVertices = mesh.GetNumberOfVertices();
  const std::vector<int> samples = PickSampleVertices(numberOfVertices, 12, 3);
  const DistanceMatrix heatRows = ComputeSourceDistanceMatrix(heat, samples);
  const DistanceMatrix dijkstraRows = ComputeSourceDistanceMatrix(dijkstra, samples);

  // Rows from the parallel driver equal direct calls.
  const std::vector<double> direct = heat.Compute({ samples[5] });
  double rowDifference = 0.0;
  for (int v = 0; v < numberOfVertices; ++v)
  {
    rowDifference = std::max(rowDifference, std::abs(direct[v] - heatRows(5, v)));
  }
  check.Measured("parallel rows == sequential Compute (max abs diff)", rowDifference < 1e-12,
    rowDifference, 1e-12);

  const double h = mesh.GetMeanEdgeLength();
  const MetricFigures heatMetric = MeasureMetric(heatRows, samples, h);
  const MetricFigures dijkstraMetric = MeasureMetric(dijkstraRows, samples, h);
  check.Measured("heat symmetry: mean |d(a,b)-d(b,a)| / d", heatMetric.MeanAsymmetry < 0.02,
    heatMetric.MeanAsymmetry, 0.02);
  check.Measured("heat triangle inequality: worst relative violation",
    heatMetric.WorstViolation < 0.03, heatMetric.WorstViolation, 0.03);
  check.Measured("dijkstra triangle inequality: worst violation",
    dijkstraMetric.WorstViolation < 1e-12, dijkstraMetric.WorstViolation, 1e-12);

  // Multi-source = min over single sources.
  const std::vector<int> seeds = { samples[0], samples[1], samples[2] };
  const std::vector<double> heatMulti = heat.Compute(seeds);
  const std::vector<double> dijkstraMulti = dijkstra.Compute(seeds);
  double heatDifference = 0.0;
  double dijkstraDifference = 0.0;
  int counted = 0;
  for (int v = 0; v < numberOfVertices; ++v)
  {
    const double heatMinimum = std::min({ heatRows(0, v), heatRows(1, v), heatRows(2, v) });
    const double dijkstraMinimum =
      std::min({ dijkstraRows(0, v), dijkstraRows(1, v), dijkstraRows(2, v) });
    dijkstraDifference = std::max(dijkstraDifference, std::abs(dijkstraMulti[v] - dijkstraMinimum));
    if (heatMinimum > 3 * h)
    {
      heatDifference += std::abs(heatMulti[v] - heatMinimum) / heatMinimum;
      ++counted;
    }
  }
  heatDifference /= std::max(1, counted);
  check.Measured("dijkstra multi-source == min of single sources", dijkstraDifference < 1e-12,
    dijkstraDifference, 1e-12);
  check.Measured("heat multi-source vs min of singles (mean rel. diff)", heatDifference < 0.045,
    heatDifference, 0.045);
}

void TestSpherePaths(testing::Checker& check)
{
  std::printf("-- surface paths on the 10242 icosphere (heat field)\n");
  const TriangleMesh mesh = synthetic::MakeIcosphere(5);
  const HeatGeodesicSolver heat(mesh);
  const int source = 0;
  const std::vector<double> distances = heat.Compute({ source });
  double worstExact = 0.0;
  double worstField = 0.0;
  int reached = 0;
  int count = 0;
  for (int target = 7; target < mesh.GetNumberOfVertices(); target += 997)
  {
    const SurfacePath path = TraceSurfacePath(mesh, distances, { source }, target);
    ++count;
    reached += path.ReachedSeed && path.Points.front().VertexA == source ? 1 : 0;
    const double length = path.ComputeLength();
    const double exact = GreatCircle(mesh, source, target);
    worstExact = std::max(worstExact, std::abs(length - exact) / exact);
    worstField = std::max(worstField, std::abs(length - distances[target]) / distances[target]);
  }
  check.Measured("sphere: paths start at the seed", reached == count, reached, count);
  check.Measured("sphere: max |path length - great circle| / great circle", worstExact < 0.0055,
    worstExact, 0.0055);
  check.Measured("sphere: max |path length - heat distance| / distance", worstField < 0.0045,
    worstField, 0.0045);

  // Paths on a Dijkstra field must still terminate and reach the seed.
  const std::vector<double> graphDistances = DijkstraGeodesicSolver(mesh).Compute({ source });
  const SurfacePath graphPath = TraceSurfacePath(mesh, graphDistances, { source }, 5000);
  check.Measured("sphere: path on Dijkstra field reaches the seed", graphPath.ReachedSeed,
    graphPath.ReachedSeed, 1);
}

void TestCylinder(testing::Checker& check)
{
  std::printf("-- open cylinder r=1, h=3 (boundary): unrolled analytic distance\n");
  const int around = 96;
  const int along = 48;
  const double height = 3.0;
  const TriangleMesh mesh = synthetic::MakeOpenCylinder(1.0, height, around, along);
  auto angleOf = [&](int v) { return 2.0 * Pi * (v % around) / around; };
  auto heightOf = [&](int v) { return height * (v / around) / along; };
  const int source = (along / 2) * around; // middle ring
  const int bottomSource = 0;              // on the boundary
  auto unrolled = [&](int from, int v)
  {
    double angle = std::abs(angleOf(v) - angleOf(from));
    angle = std::min(angle, 2.0 * Pi - angle);
    return std::hypot(angle, heightOf(v) - heightOf(from));
  };
  const double exclusion = 3.0 * mesh.GetMeanEdgeLength();
  for (HeatBoundaryCondition condition :
    { HeatBoundaryCondition::Average, HeatBoundaryCondition::Neumann })
  {
    GeodesicSolverParameters options;
    options.HeatBoundary = condition;
    const HeatGeodesicSolver heat(mesh, options);
    const ErrorStatistics middle = RelativeError(
      heat.Compute({ source }), [&](int v) { return unrolled(source, v); }, exclusion);
    const ErrorStatistics bottom = RelativeError(
      heat.Compute({ bottomSource }), [&](int v) { return unrolled(bottomSource, v); }, exclusion);
    const bool average = condition == HeatBoundaryCondition::Average;
    check.Measured(average ? "cylinder (average BC): interior seed mean rel. error"
                           : "cylinder (Neumann BC): interior seed mean rel. error",
      middle.Mean < 0.016, middle.Mean, 0.016);
    check.Measured(average ? "cylinder (average BC): boundary seed mean rel. error"
                           : "cylinder (Neumann BC): boundary seed mean rel. error",
      bottom.Mean < 0.014, bottom.Mean, 0.014);
  }
}

/// Open cylinder of radius 1 about z with `numberAround` vertices on each ring at the heights
/// `ringHeights` (ascending), every other ring shifted by half a step.
TriangleMesh MakeRingCylinder(const std::vector<double>& ringHeights, int numberAround)
{
  std::vector<Eigen::Vector3d> points;
  for (std::size_t r = 0; r < ringHeights.size(); ++r)
  {
    for (int i = 0; i < numberAround; ++i)
    {
      const double angle = 2.0 * Pi * (i + 0.5 * (r % 2)) / numberAround;
      points.emplace_back(std::cos(angle), std::sin(angle), ringHeights[r]);
    }
  }
  std::vector<std::array<int, 3>> triangles;
  auto id = [&](std::size_t r, int i)
  { return static_cast<int>(r) * numberAround + i % numberAround; };
  for (std::size_t r = 0; r + 1 < ringHeights.size(); ++r)
  {
    for (int i = 0; i < numberAround; ++i)
    {
      if (r % 2 == 0)
      {
        triangles.push_back({ id(r, i), id(r, i + 1), id(r + 1, i) });
        triangles.push_back({ id(r, i + 1), id(r + 1, i + 1), id(r + 1, i) });
      }
      else
      {
        triangles.push_back({ id(r, i), id(r + 1, i + 1), id(r + 1, i) });
        triangles.push_back({ id(r, i), id(r, i + 1), id(r + 1, i + 1) });
      }
    }
  }
  return TriangleMesh(std::move(points), std::move(triangles));
}

void TestHeatAccuracyCheck(testing::Checker& check)
{
  std::printf("-- heat accuracy check against fast marching\n");
  // Uniform: 41 rings 0.05 apart. Decimated-like: the same first 21 rings, then one band of
  // triangles 5 units long (a decimated trunk beside a finely meshed limb).
  std::vector<double> uniform;
  for (int k = 0; k <= 40; ++k)
  {
    uniform.push_back(0.05 * k);
  }
  std::vector<double> decimated(uniform.begin(), uniform.begin() + 21);
  decimated.push_back(6.0);
  const TriangleMesh fine = MakeRingCylinder(uniform, 64);
  const TriangleMesh coarse = MakeRingCylinder(decimated, 64);
  GeodesicSolverParameters unsplit; // the raw heat method, without splitting the long edges
  unsplit.HeatLongEdgeFactor = 0.0;
  const HeatGeodesicSolver fineHeat(fine, unsplit);
  const HeatGeodesicSolver coarseHeat(coarse, unsplit);
  const HeatAccuracyCheck fineCheck = CheckHeatAccuracy(fineHeat, fine, 0, 0.05);
  const HeatAccuracyCheck coarseCheck = CheckHeatAccuracy(coarseHeat, coarse, 0, 0.05);
  std::printf("   deviation from fast marching: uniform %.4f, with a long band %.4f\n",
    fineCheck.Deviation, coarseCheck.Deviation);
  check.Measured("uniform cylinder: heat within 5% of fast marching, no warning",
    fineCheck.Deviation >= 0.0 && fineCheck.Deviation < 0.05 && fineCheck.Warning.empty(),
    fineCheck.Deviation, 0.05);
  check.Measured("cylinder with a long band: heat over 5% off, warning",
    coarseCheck.Deviation > 0.05 && !coarseCheck.Warning.empty(), coarseCheck.Deviation, 0.05);
  // Which one is off: both against the unrolled distance on the cylinder.
  auto unrolled = [&coarse](int v)
  {
    const Eigen::Vector3d& p = coarse.GetPoint(v);
    const Eigen::Vector3d& q = coarse.GetPoint(0);
    double angle = std::abs(std::atan2(p.y(), p.x()) - std::atan2(q.y(), q.x()));
    angle = std::min(angle, 2.0 * Pi - angle);
    return std::hypot(angle, p.z() - q.z());
  };
  const double exclusion = 3.0 * 0.05;
  const ErrorStatistics heatError = RelativeError(coarseHeat.Compute({ 0 }), unrolled, exclusion);
  const ErrorStatistics marchingError =
    RelativeError(FastMarchingGeodesicSolver(coarse).Compute({ 0 }), unrolled, exclusion);
  std::printf("   long band, mean relative error: heat %.4f, fast marching %.4f\n", heatError.Mean,
    marchingError.Mean);
  check.Measured("long band: fast marching is the accurate one",
    marchingError.Mean < 0.02 && heatError.Mean > 2.0 * marchingError.Mean, marchingError.Mean,
    0.02);
  // The default splits the band's long edges first: heat is then accurate there too.
  const HeatGeodesicSolver splitHeat(coarse);
  const HeatAccuracyCheck splitCheck = CheckHeatAccuracy(splitHeat, coarse, 0, 0.05);
  const std::vector<double> splitDistances = splitHeat.Compute({ 0 });
  const ErrorStatistics splitError = RelativeError(splitDistances, unrolled, exclusion);
  std::printf("   long edges split: %d midpoints, deviation %.4f, error %.4f\n",
    splitHeat.GetNumberOfAddedVertices(), splitCheck.Deviation, splitError.Mean);
  check.Measured("long band split: heat error at least halved, no warning",
    splitHeat.GetNumberOfAddedVertices() > 0 && splitError.Mean < 0.5 * heatError.Mean &&
      splitCheck.Warning.empty() &&
      static_cast<int>(splitDistances.size()) == coarse.GetNumberOfVertices(),
    splitError.Mean, 0.5 * heatError.Mean);
  const std::vector<double> pastEnd = splitHeat.Compute({ coarse.GetNumberOfVertices() });
  check.True("a seed past the input's vertices (a midpoint's index) is ignored",
    std::all_of(pastEnd.begin(), pastEnd.end(), [](double d) { return std::isinf(d); }));
  check.Measured("uniform cylinder: no edge split",
    HeatGeodesicSolver(fine).GetNumberOfAddedVertices() == 0,
    HeatGeodesicSolver(fine).GetNumberOfAddedVertices(), 0);

  // The splitting itself: original vertices kept, no edge left too long, same area, outward.
  const double limit = 8.0 * coarse.GetMeanEdgeLength();
  const LongEdgeSplittingResult split = SplitLongEdges(coarse, limit);
  bool kept = true;
  for (int v = 0; v < coarse.GetNumberOfVertices(); ++v)
  {
    kept = kept && split.Mesh.GetPoint(v) == coarse.GetPoint(v);
  }
  double longest = 0.0;
  auto area = [](const TriangleMesh& m, Eigen::Vector3d& normalSum)
  {
    double total = 0.0;
    normalSum.setZero();
    for (const auto& t : m.GetTriangles())
    {
      const Eigen::Vector3d n =
        (m.GetPoint(t[1]) - m.GetPoint(t[0])).cross(m.GetPoint(t[2]) - m.GetPoint(t[0]));
      total += 0.5 * n.norm();
      // Outward on the cylinder: the normal points away from the axis.
      const Eigen::Vector3d center = (m.GetPoint(t[0]) + m.GetPoint(t[1]) + m.GetPoint(t[2])) / 3.0;
      normalSum.x() += n.dot(Eigen::Vector3d(center.x(), center.y(), 0.0)) > 0.0 ? 1.0 : -1.0;
    }
    return total;
  };
  for (const auto& t : split.Mesh.GetTriangles())
  {
    for (int side = 0; side < 3; ++side)
    {
      longest = std::max(
        longest, (split.Mesh.GetPoint(t[side]) - split.Mesh.GetPoint(t[(side + 1) % 3])).norm());
    }
  }
  Eigen::Vector3d before, after;
  const double areaBefore = area(coarse, before);
  const double areaAfter = area(split.Mesh, after);
  std::printf(
    "   split: %d vertices added in %d passes, longest edge %.3f (limit %.3f), area %.6f -> %.6f\n",
    split.NumberOfAddedVertices, split.NumberOfPasses, longest, limit, areaBefore, areaAfter);
  check.Measured("split: vertices kept, edges within the limit, same area and winding",
    kept && longest <= limit && std::abs(areaAfter - areaBefore) < 1e-9 * areaBefore &&
      before.x() * after.x() > 0.0 && std::abs(after.x()) == split.Mesh.GetNumberOfTriangles(),
    longest, limit);
  // A limit far below every edge would quadruple the mesh at each pass: the vertices added
  // stay within the mesh's own count.
  const LongEdgeSplittingResult capped = SplitLongEdges(coarse, 1e-6);
  std::printf("   limit 1e-6: %d vertices added (mesh %d), truncated %d\n",
    capped.NumberOfAddedVertices, coarse.GetNumberOfVertices(), capped.Truncated ? 1 : 0);
  check.Measured("split: added vertices capped at the mesh's count",
    capped.Truncated && capped.NumberOfAddedVertices <= coarse.GetNumberOfVertices(),
    capped.NumberOfAddedVertices, coarse.GetNumberOfVertices());
  const DijkstraGeodesicSolver dijkstra(coarse);
  const HeatAccuracyCheck notHeat = CheckHeatAccuracy(dijkstra, coarse, 0, 0.05);
  const HeatAccuracyCheck off = CheckHeatAccuracy(coarseHeat, coarse, 0, 0.0);
  check.Measured("no check for other methods or tolerance 0",
    notHeat.Deviation == -1.0 && off.Deviation == -1.0 && off.Warning.empty(), notHeat.Deviation,
    -1.0);
}

void TestDisconnected(testing::Checker& check)
{
  std::printf("-- two disjoint spheres: unreachable vertices are +inf\n");
  const TriangleMesh mesh = synthetic::MakeTwoSpheres(3);
  const int half = mesh.GetNumberOfVertices() / 2;
  int ok = 0;
  for (GeodesicMethod method : { GeodesicMethod::Dijkstra, GeodesicMethod::Heat })
  {
    const auto solver = CreateGeodesicSolver(method, mesh);
    const std::vector<double> distances = solver->Compute({ 5 });
    bool firstFinite = true;
    bool secondInfinite = true;
    for (int v = 0; v < 2 * half; ++v)
    {
      firstFinite = firstFinite && (v >= half || std::isfinite(distances[v]));
      secondInfinite = secondInfinite && (v < half || std::isinf(distances[v]));
    }
    // Both seeds: every vertex finite, second sphere measured from its own seed.
    const std::vector<double> both = solver->Compute({ 5, half + 5 });
    double mirrorDifference = 0.0;
    for (int v = 0; v < half; ++v)
    {
      mirrorDifference = std::max(mirrorDifference, std::abs(both[v] - both[v + half]));
    }
    const bool passed =
      solver->IsValid() && firstFinite && secondInfinite && mirrorDifference < 1e-9;
    std::printf("   %s: seed component finite %d, other component +inf %d, per-component shift "
                "diff %.3g\n",
      GetGeodesicMethodName(method), firstFinite, secondInfinite, mirrorDifference);
    ok += passed ? 1 : 0;
  }
  check.Measured("dijkstra and heat handle disconnected meshes", ok == 2, ok, 2);
  const SurfacePath path = TraceSurfacePath(
    mesh, CreateGeodesicSolver(GeodesicMethod::Heat, mesh)->Compute({ 5 }), { 5 }, half + 1);
  check.Measured("path to an unreachable target is empty",
    !path.ReachedSeed && path.Points.size() == 1, static_cast<double>(path.Points.size()), 1);
}

void TestFactoryAndEdgeCases(testing::Checker& check)
{
  std::printf("-- factory and edge cases\n");
  const TriangleMesh mesh = synthetic::MakeIcosphere(2);
  const auto heat = CreateGeodesicSolver(GeodesicMethod::Heat, mesh);
  const auto dijkstra = CreateGeodesicSolver(GeodesicMethod::Dijkstra, mesh);
  const auto exact = CreateGeodesicSolver(GeodesicMethod::Exact, mesh);
  check.Measured(
    "factory: heat", heat && heat->GetMethod() == GeodesicMethod::Heat && heat->IsValid(), 1, 1);
  check.Measured(
    "factory: dijkstra", dijkstra && dijkstra->GetMethod() == GeodesicMethod::Dijkstra, 1, 1);
  std::printf("   factory: exact %s\n", exact ? "available" : "not compiled in");
  const std::vector<double> none = heat->Compute({});
  const std::vector<double> invalid = dijkstra->Compute({ -3, 100000 });
  const bool allInfinite =
    std::all_of(none.begin(), none.end(), [](double d) { return std::isinf(d); }) &&
    std::all_of(invalid.begin(), invalid.end(), [](double d) { return std::isinf(d); });
  check.Measured("no valid seed -> all +inf", allInfinite, allInfinite, 1);
  const TriangleMesh empty;
  const HeatGeodesicSolver emptyHeat(empty);
  check.Measured("empty mesh -> invalid heat solver",
    !emptyHeat.IsValid() && emptyHeat.Compute({ 0 }).empty(), 0, 0);
}

/// Fast marching: analytic accuracy, metric properties, boundaries, components, degeneracies.
void TestFastMarching(testing::Checker& check)
{
  std::printf("-- fast marching (point-source updates, obtuse unfolding)\n");
  // Unit spheres: error well below the heat method's and ParaView's first-order fast marching
  // (0.75% / 0.47% at these sizes), and decreasing with refinement.
  double previousMean = 1.0;
  for (int level : { 5, 6 })
  {
    const TriangleMesh mesh = synthetic::MakeIcosphere(level);
    const FastMarchingGeodesicSolver solver(mesh);
    const double exclusion = 3.0 * mesh.GetMeanEdgeLength();
    double mean = 0.0;
    double maximum = 0.0;
    const std::vector<int> sources = { 0, 1000, 5000, 10241 };
    for (int source : sources)
    {
      const ErrorStatistics error = RelativeError(
        solver.Compute({ source }), [&](int v) { return GreatCircle(mesh, source, v); }, exclusion);
      mean += error.Mean / sources.size();
      maximum = std::max(maximum, error.Maximum);
    }
    const double meanLimit = level == 5 ? 0.0018 : 0.0009;
    const double maximumLimit = level == 5 ? 0.010 : 0.006;
    check.Measured(
      level == 5 ? "fmm sphere 10242: mean rel. error" : "fmm sphere 40962: mean rel. error",
      mean < meanLimit, mean, meanLimit);
    check.Measured(
      level == 5 ? "fmm sphere 10242: max rel. error" : "fmm sphere 40962: max rel. error",
      maximum < maximumLimit, maximum, maximumLimit);
    if (level > 5)
    {
      check.Measured("fmm sphere: error decreases with refinement (ratio)",
        mean < 0.7 * previousMean, mean / previousMean, 0.7);
    }
    previousMean = mean;
  }
  // Jittered sphere: obtuse triangles, virtual vertices found by unfolding.
  {
    const TriangleMesh mesh = synthetic::MakeJitteredIcosphere(5, 0.45, 7);
    const FastMarchingGeodesicSolver solver(mesh);
    const ErrorStatistics error = RelativeError(
      solver.Compute({ 0 }), [&](int v) { return GreatCircle(mesh, 0, v); },
      3.0 * mesh.GetMeanEdgeLength());
    std::printf("   jittered sphere: %lld obtuse corners, %lld virtual vertices\n",
      static_cast<long long>(solver.GetNumberOfObtuseCorners()),
      static_cast<long long>(solver.GetNumberOfVirtualVertices()));
    check.Measured("fmm jittered sphere: virtual vertices found",
      solver.GetNumberOfVirtualVertices() > 0,
      static_cast<double>(solver.GetNumberOfVirtualVertices()), 1);
    check.Measured("fmm jittered sphere: mean rel. error", error.Mean < 0.0025, error.Mean, 0.0025);
    check.Measured(
      "fmm jittered sphere: max rel. error", error.Maximum < 0.015, error.Maximum, 0.015);
  }
  // Irregular plane (boundary): the point-source update is exact in the plane.
  {
    const TriangleMesh mesh = synthetic::MakeIrregularPlane(80, 80, 0.3, 42);
    const FastMarchingGeodesicSolver solver(mesh);
    const double exclusion = 3.0 * mesh.GetMeanEdgeLength();
    const int center = 40 * 81 + 40;
    const std::vector<double> distances = solver.Compute({ center });
    const ErrorStatistics error = RelativeError(
      distances, [&](int v) { return (mesh.GetPoint(v) - mesh.GetPoint(center)).norm(); },
      exclusion);
    const ErrorStatistics corner = RelativeError(
      solver.Compute({ 0 }), [&](int v) { return mesh.GetPoint(v).norm(); }, exclusion);
    // Exact up to round-off on this mesh (1e-15 measured); on larger planes a few vertices whose
    // rays miss every unfolded triangle get an edge update (max ~0.1-0.4% at 100k vertices).
    check.Measured(
      "fmm plane: mean rel. error (center source)", error.Mean < 1e-6, error.Mean, 1e-6);
    check.Measured(
      "fmm plane: max rel. error (center source)", error.Maximum < 1e-3, error.Maximum, 1e-3);
    check.Measured("fmm plane: mean rel. error (corner source, on the boundary)",
      corner.Mean < 1e-6, corner.Mean, 1e-6);
    // Surface path along the fast-marching field.
    const int target = 10 * 81 + 70;
    const SurfacePath path = TraceSurfacePath(mesh, distances, { center }, target);
    const double straight = (mesh.GetPoint(target) - mesh.GetPoint(center)).norm();
    const double pathError = std::abs(path.ComputeLength() - straight) / straight;
    check.Measured("fmm plane: |path length - Euclidean| / Euclidean",
      path.ReachedSeed && pathError < 0.002, pathError, 0.002);
  }
  // Strongly obtuse flat strip (apex ~157 degrees): the classic failure case of plane-wave FMM.
  {
    const TriangleMesh mesh = synthetic::MakeObtuseStrip(60, 300, 1.0, 0.5);
    const int source = mesh.GetNumberOfVertices() / 2;
    const FastMarchingGeodesicSolver solver(mesh);
    FastMarchingParameters noUnfolding;
    noUnfolding.MaximumUnfoldings = 0;
    noUnfolding.ReopenLimit = 0;
    const FastMarchingGeodesicSolver plain(mesh, noUnfolding);
    auto exact = [&](int v) { return (mesh.GetPoint(v) - mesh.GetPoint(source)).norm(); };
    const double exclusion = 3.0 * mesh.GetMeanEdgeLength();
    const ErrorStatistics error = RelativeError(solver.Compute({ source }), exact, exclusion);
    const ErrorStatistics plainError = RelativeError(plain.Compute({ source }), exact, exclusion);
    std::printf("   strip: %lld virtual vertices; without unfolding and re-opening mean %.5f, "
                "max %.5f\n",
      static_cast<long long>(solver.GetNumberOfVirtualVertices()), plainError.Mean,
      plainError.Maximum);
    // Exact up to round-off (the unfolded virtual vertices carry the point source across).
    check.Measured("fmm strip: mean rel. error", error.Mean < 1e-6, error.Mean, 1e-6);
    check.Measured("fmm strip: max rel. error", error.Maximum < 1e-3, error.Maximum, 1e-3);
    check.Measured("fmm strip: unfolding and re-opening matter (mean error without)",
      plainError.Mean > 100 * error.Mean + 1e-3, plainError.Mean, 1e-3);
  }
  // Metric properties on a torus (negative curvature inside: saddle-like regions).
  {
    const TriangleMesh mesh = synthetic::MakeTorus(1.0, 0.4, 120, 48);
    const FastMarchingGeodesicSolver solver(mesh);
    const int numberOfVertices = mesh.GetNumberOfVertices();
    const std::vector<int> samples = PickSampleVertices(numberOfVertices, 12, 3);
    const DistanceMatrix rows = ComputeSourceDistanceMatrix(solver, samples);
    const std::vector<double> direct = solver.Compute({ samples[5] });
    double rowDifference = 0.0;
    for (int v = 0; v < numberOfVertices; ++v)
    {
      rowDifference = std::max(rowDifference, std::abs(direct[v] - rows(5, v)));
    }
    check.Measured("fmm parallel rows == sequential Compute (thread-safe)", rowDifference == 0.0,
      rowDifference, 0.0);
    const double h = mesh.GetMeanEdgeLength();
    const MetricFigures metric = MeasureMetric(rows, samples, h);
    check.Measured("fmm symmetry: mean |d(a,b)-d(b,a)| / d", metric.MeanAsymmetry < 0.0025,
      metric.MeanAsymmetry, 0.0025);
    check.Measured("fmm symmetry: max |d(a,b)-d(b,a)| / d", metric.WorstAsymmetry < 0.009,
      metric.WorstAsymmetry, 0.009);
    check.Measured("fmm triangle inequality: worst relative violation",
      metric.WorstViolation < 0.006, metric.WorstViolation, 0.006);
    // Multi-source = minimum of single sources (up to the error of the method where two fronts
    // meet).
    const std::vector<double> multi = solver.Compute({ samples[0], samples[1], samples[2] });
    double meanDifference = 0.0;
    double worstDifference = 0.0;
    int counted = 0;
    for (int v = 0; v < numberOfVertices; ++v)
    {
      const double minimum = std::min({ rows(0, v), rows(1, v), rows(2, v) });
      if (minimum > 3 * h)
      {
        const double difference = std::abs(multi[v] - minimum) / minimum;
        meanDifference += difference;
        worstDifference = std::max(worstDifference, difference);
        ++counted;
      }
    }
    meanDifference /= std::max(1, counted);
    check.Measured("fmm multi-source vs min of singles (mean rel. diff)", meanDifference < 4e-5,
      meanDifference, 4e-5);
    check.Measured("fmm multi-source vs min of singles (max rel. diff)", worstDifference < 0.015,
      worstDifference, 0.015);
  }
  // Open cylinder: geodesics along and across the two boundary loops.
  {
    const int around = 96;
    const int along = 48;
    const double height = 3.0;
    const TriangleMesh mesh = synthetic::MakeOpenCylinder(1.0, height, around, along);
    auto unrolled = [&](int from, int v)
    {
      double angle = std::abs(2.0 * Pi * (v % around - from % around) / around);
      angle = std::min(angle, 2.0 * Pi - angle);
      return std::hypot(angle, height * (v / around - from / around) / along);
    };
    const FastMarchingGeodesicSolver solver(mesh);
    const double exclusion = 3.0 * mesh.GetMeanEdgeLength();
    const int source = (along / 2) * around;
    const ErrorStatistics middle = RelativeError(
      solver.Compute({ source }), [&](int v) { return unrolled(source, v); }, exclusion);
    const ErrorStatistics bottom = RelativeError(
      solver.Compute({ 0 }), [&](int v) { return unrolled(0, v); }, exclusion);
    check.Measured(
      "fmm cylinder: interior seed mean rel. error", middle.Mean < 2e-4, middle.Mean, 2e-4);
    check.Measured(
      "fmm cylinder: boundary seed mean rel. error", bottom.Mean < 1.5e-4, bottom.Mean, 1.5e-4);
  }
  // Disconnected: the other component stays +inf; each seed measures its own sphere.
  {
    const TriangleMesh mesh = synthetic::MakeTwoSpheres(3);
    const int half = mesh.GetNumberOfVertices() / 2;
    const auto solver = CreateGeodesicSolver(GeodesicMethod::FastMarching, mesh);
    const std::vector<double> one = solver->Compute({ 5 });
    const std::vector<double> both = solver->Compute({ 5, half + 5 });
    bool firstFinite = true;
    bool secondInfinite = true;
    double mirrorDifference = 0.0;
    for (int v = 0; v < half; ++v)
    {
      firstFinite = firstFinite && std::isfinite(one[v]);
      secondInfinite = secondInfinite && std::isinf(one[v + half]);
      mirrorDifference = std::max(mirrorDifference, std::abs(both[v] - both[v + half]));
    }
    check.Measured("fmm disconnected: own component finite, other +inf, same per component",
      firstFinite && secondInfinite && mirrorDifference < 1e-12, mirrorDifference, 1e-12);
  }
  // Degenerate input: a zero-area triangle (collinear), a repeated-vertex triangle, a
  // non-manifold edge shared by three triangles and an isolated vertex; out-of-range seeds.
  {
    std::vector<Eigen::Vector3d> points = { { 0, 0, 0 }, { 1, 0, 0 }, { 2, 0, 0 }, { 1, 1, 0 },
      { 1, -1, 0 }, { 1, 0, 1 }, { 5, 5, 5 } };
    std::vector<std::array<int, 3>> triangles = { { 0, 1, 3 }, { 1, 2, 3 }, { 0, 4, 1 },
      { 1, 4, 2 }, { 0, 1, 2 } /* zero area */, { 1, 1, 3 } /* repeated vertex */,
      { 0, 1, 5 } /* third triangle on edge 0-1 */ };
    const TriangleMesh mesh(points, triangles);
    const FastMarchingGeodesicSolver solver(mesh);
    const std::vector<double> distances = solver.Compute({ 0, -4, 99 });
    const std::vector<double> graph = DijkstraGeodesicSolver(mesh).Compute({ 0 });
    bool bounded = true;
    for (int v = 0; v < 6; ++v)
    {
      const double euclidean = (mesh.GetPoint(v) - mesh.GetPoint(0)).norm();
      bounded = bounded && std::isfinite(distances[v]) && distances[v] <= graph[v] + 1e-12 &&
        distances[v] >= euclidean - 1e-12;
    }
    check.Measured(
      "fmm degenerate mesh: Euclidean <= distance <= Dijkstra, finite", bounded, bounded, 1);
    check.Measured("fmm degenerate mesh: isolated vertex +inf", std::isinf(distances[6]),
      distances[6], std::numeric_limits<double>::infinity());
    check.Measured("fmm degenerate mesh: d(0, 2) along the line",
      std::abs(distances[2] - 2.0) < 1e-12, distances[2], 2.0);
    const std::vector<double> none = solver.Compute({ -1, 7 });
    check.Measured("fmm: no valid seed -> all +inf",
      std::all_of(none.begin(), none.end(), [](double d) { return std::isinf(d); }), 1, 1);
    const TriangleMesh empty;
    const FastMarchingGeodesicSolver emptySolver(empty);
    check.Measured("fmm: empty mesh -> empty result", emptySolver.Compute({ 0 }).empty(), 0, 0);
  }
  const TriangleMesh small = synthetic::MakeIcosphere(2);
  const auto generic = CreateGeodesicSolver(GeodesicMethod::FastMarching, small);
  check.Measured("factory: fastmarching",
    generic && generic->GetMethod() == GeodesicMethod::FastMarching && generic->IsValid() &&
      std::string(GetGeodesicMethodName(GeodesicMethod::FastMarching)) == "fastmarching",
    1, 1);
}

} // namespace

int main()
{
  testing::Checker check("TestGeodesicCore");
  TestSphere(check);
  TestPlane(check);
  TestObtuseStrip(check);
  TestMetricProperties(check);
  TestSpherePaths(check);
  TestCylinder(check);
  TestHeatAccuracyCheck(check);
  TestDisconnected(check);
  TestFactoryAndEdgeCases(check);
  TestFastMarching(check);
  return check.Result();
}
