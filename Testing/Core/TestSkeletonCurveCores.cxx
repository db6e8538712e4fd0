// SPDX-License-Identifier: BSD-3-Clause
// Tests of the skeleton-curve cores without VTK: the soft k-segments principal curve, the central
// rings of a core whose centroid is outside it, the trunk pieces of its slabs, the generalized
// winding number, MovePointInside and the fairing of a skeleton tree. Prints the measured values;
// returns 0 when every check passes.
#include "CentralRings.h"
#include "InsideMesh.h"
#include "MeshSkeletonTestUtilities.h"
#include "PrincipalCurve.h"
#include "SkeletonFairing.h"
#include "SyntheticMeshes.h"
#include "Timer.h"
#include "TriangleMesh.h"
#include "TrunkPieces.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <functional>
#include <random>
#include <string>
#include <vector>

using namespace meshskeleton;

namespace
{

constexpr double Pi = 3.14159265358979323846;

/// Portable Gaussian noise: Box-Muller on std::mt19937, whose output the standard fixes (the
/// standard distributions are implementation-defined).
class Noise
{
public:
  explicit Noise(std::uint32_t seed)
    : Engine(seed)
  {
  }
  double Uniform() { return (static_cast<double>(this->Engine()) + 0.5) / 4294967296.0; }
  double Gaussian()
  {
    const double u = this->Uniform(), v = this->Uniform();
    return std::sqrt(-2.0 * std::log(u)) * std::cos(2.0 * Pi * v);
  }
  // Braced lists are evaluated left to right (function arguments are not): portable draws.
  Eigen::Vector3d Gaussian3() { return { this->Gaussian(), this->Gaussian(), this->Gaussian() }; }
  Eigen::Vector3d Uniform3(double low, double high)
  {
    const std::array<double, 3> u{ this->Uniform(), this->Uniform(), this->Uniform() };
    return Eigen::Vector3d(
      low + (high - low) * u[0], low + (high - low) * u[1], low + (high - low) * u[2]);
  }

private:
  std::mt19937 Engine;
};

using Curve = std::function<Eigen::Vector3d(double)>; // t in [0, 1], constant speed

std::vector<Eigen::Vector3d> SampleCurve(const Curve& curve, int count)
{
  std::vector<Eigen::Vector3d> samples(count);
  for (int i = 0; i < count; ++i)
  {
    samples[i] = curve(static_cast<double>(i) / (count - 1));
  }
  return samples;
}

double PolylineLength(const std::vector<Eigen::Vector3d>& line)
{
  double length = 0.0;
  for (std::size_t i = 0; i + 1 < line.size(); ++i)
  {
    length += (line[i + 1] - line[i]).norm();
  }
  return length;
}

/// `count` points evenly spaced by arc length along `line`.
std::vector<Eigen::Vector3d> Resample(const std::vector<Eigen::Vector3d>& line, int count)
{
  const double length = PolylineLength(line);
  std::vector<Eigen::Vector3d> samples;
  if (line.size() == 1 || !(length > 0.0))
  {
    return std::vector<Eigen::Vector3d>(count, line[0]);
  }
  std::size_t edge = 0;
  double walked = 0.0;
  for (int i = 0; i < count; ++i)
  {
    const double target = length * i / (count - 1);
    while (edge + 2 < line.size() && walked + (line[edge + 1] - line[edge]).norm() < target)
    {
      walked += (line[edge + 1] - line[edge]).norm();
      ++edge;
    }
    const double piece = (line[edge + 1] - line[edge]).norm();
    const double t = piece > 0.0 ? std::min(1.0, (target - walked) / piece) : 0.0;
    samples.push_back(line[edge] + t * (line[edge + 1] - line[edge]));
  }
  return samples;
}

/// Mean distance from the samples of `from` to the polyline `to`.
double MeanDistance(
  const std::vector<Eigen::Vector3d>& from, const std::vector<Eigen::Vector3d>& to)
{
  double sum = 0.0;
  for (const Eigen::Vector3d& p : from)
  {
    sum += DistanceToPolyline(p, to);
  }
  return sum / static_cast<double>(from.size());
}

struct CurveCase
{
  const char* Name;
  Curve Shape;
  double Length;
  int NumberOfPoints;
  double NoiseDeviation;
  /// Asserted bounds (about 1.5x the measured values), relative to Length.
  double MaximumFitToTrue;
  double MaximumTrueToFit;
};

/// Fits the principal curve to noisy samples of a known curve and measures both directed mean
/// distances between the fitted line and the true curve.
PrincipalCurveResult RunCurveCase(testing::Checker& check, const CurveCase& c,
  const PrincipalCurveParameters& parameters, const char* label)
{
  Noise noise(12345);
  std::vector<Eigen::Vector3d> points(c.NumberOfPoints);
  for (int i = 0; i < c.NumberOfPoints; ++i)
  {
    const double t = noise.Uniform();
    points[i] = c.Shape(t) + c.NoiseDeviation * noise.Gaussian3();
  }
  const Timer timer;
  const PrincipalCurveResult fit = FitPrincipalCurve(points, {}, parameters);
  const double seconds = timer.GetSeconds();
  const std::vector<Eigen::Vector3d> truth = SampleCurve(c.Shape, 2001);
  const double fitToTrue = fit.Success ? MeanDistance(Resample(fit.Polyline, 1000), truth) : 1e9;
  const double trueToFit = fit.Success ? MeanDistance(truth, fit.Polyline) : 1e9;
  std::printf("  %s%s: k = %d, %zu vertices, residual %.4f (noise %.3f), mean distance fit->true "
              "%.4f (%.2f%% of length), true->fit %.4f (%.2f%%), %.1f ms\n",
    c.Name, label, fit.NumberOfSegments, fit.Polyline.size(), fit.RootMeanSquareDistance,
    c.NoiseDeviation, fitToTrue, 100.0 * fitToTrue / c.Length, trueToFit,
    100.0 * trueToFit / c.Length, 1e3 * seconds);
  check.True(std::string(c.Name) + label + ": fit succeeds", fit.Success);
  check.True(std::string(c.Name) + label + ": fitted line close to the true curve",
    fitToTrue <= c.MaximumFitToTrue * c.Length);
  check.True(std::string(c.Name) + label + ": fitted line covers the true curve",
    trueToFit <= c.MaximumTrueToFit * c.Length);
  return fit;
}

void TestPrincipalCurve(testing::Checker& check)
{
  std::printf("Principal curve (soft k-segments)\n");
  const double helixPitch = 0.3, helixTurn = 1.5 * Pi;
  const Curve helix = [=](double t)
  {
    const double a = helixTurn * t;
    return Eigen::Vector3d(std::cos(a), std::sin(a), helixPitch * a);
  };
  const double helixLength = helixTurn * std::sqrt(1.0 + helixPitch * helixPitch);
  const Curve lShape = [](double t) {
    return t < 0.5 ? Eigen::Vector3d(4.0 * t, 0.0, 0.0) : Eigen::Vector3d(2.0, 4.0 * t - 2.0, 0.0);
  };
  const Curve line = [](double t) { return Eigen::Vector3d(3.0 * t, 1.0 * t, 0.5 * t); };
  const double lineLength = std::sqrt(9.0 + 1.0 + 0.25);

  // Bounds: about 1.5x the mean distances measured with this seed (helix 0.27 / 0.27, L 0.19 /
  // 0.19, line 0.17 / 0.17 % of the length, noise 0.03). Over 31 seeds: helix 0.20-0.41%, L
  // 0.07-0.23%, line 0.05-0.17%.
  const CurveCase helixCase{ "helix arc", helix, helixLength, 600, 0.03, 0.0040, 0.0040 };
  const CurveCase lCase{ "L-shape", lShape, 4.0, 400, 0.03, 0.0029, 0.0029 };
  const CurveCase lineCase{ "straight line", line, lineLength, 300, 0.03, 0.0026, 0.0026 };
  // The fixed ends lie 0.2 beyond the curve, so the end stubs add to fit->true (measured 0.42%).
  CurveCase fixedEndsCase = helixCase;
  fixedEndsCase.MaximumFitToTrue = 0.0063;

  PrincipalCurveParameters defaults;
  const PrincipalCurveResult helixFit = RunCurveCase(check, helixCase, defaults, "");
  RunCurveCase(check, lCase, defaults, "");
  const PrincipalCurveResult lineFit = RunCurveCase(check, lineCase, defaults, "");
  check.True("straight line: one segment (noise not fitted)", lineFit.NumberOfSegments == 1);

  // The same helix ordered by greedy + 2-opt instead of Held-Karp.
  PrincipalCurveParameters greedy;
  greedy.MaximumExactSegments = 0;
  const PrincipalCurveResult greedyFit = RunCurveCase(check, helixCase, greedy, " (greedy order)");
  check.True("helix: greedy + 2-opt finds the exact ordering's cost",
    std::abs(greedyFit.ConnectionCost - helixFit.ConnectionCost) <= 1e-9 * helixFit.ConnectionCost);

  // Fixed end points: the connecting-ring centers of a core.
  PrincipalCurveParameters fixedEnds;
  fixedEnds.StartPoint = helix(0.0) + Eigen::Vector3d(0.0, 0.0, -0.2);
  fixedEnds.EndPoint = helix(1.0) + Eigen::Vector3d(0.0, 0.0, 0.2);
  const PrincipalCurveResult endsFit =
    RunCurveCase(check, fixedEndsCase, fixedEnds, " (fixed ends)");
  check.True("fixed ends: the line starts and ends at the given points",
    endsFit.Success && (endsFit.Polyline.front() - *fixedEnds.StartPoint).norm() == 0.0 &&
      (endsFit.Polyline.back() - *fixedEnds.EndPoint).norm() == 0.0);
  // Backtracking at a fixed end would show as a line much longer than the curve (+0.4 of stubs).
  const double endsLength = PolylineLength(endsFit.Polyline);
  std::printf(
    "  fixed ends: polyline length %.3f, curve + end stubs %.3f\n", endsLength, helixLength + 0.4);
  check.True("fixed ends: no doubling back at the ends", endsLength < 1.03 * (helixLength + 0.4));

  // Zero weights: outliers that carry no weight do not move the curve.
  {
    Noise noise(12345);
    std::vector<Eigen::Vector3d> points;
    std::vector<double> weights;
    for (int i = 0; i < 600; ++i)
    {
      const double t = noise.Uniform();
      points.push_back(helix(t) + 0.03 * noise.Gaussian3());
      weights.push_back(1.0);
    }
    Noise outliers(99);
    for (int i = 0; i < 60; ++i)
    {
      points.push_back(outliers.Uniform3(-2.0, 2.0) + Eigen::Vector3d(0.0, 0.0, 2.0));
      weights.push_back(0.0);
    }
    const PrincipalCurveResult weighted = FitPrincipalCurve(points, weights);
    const double fitToTrue =
      MeanDistance(Resample(weighted.Polyline, 1000), SampleCurve(helix, 2001));
    std::printf("  helix + 60 zero-weight outliers: k = %d, fit->true %.4f\n",
      weighted.NumberOfSegments, fitToTrue);
    check.True("zero-weight outliers are ignored",
      weighted.Success && fitToTrue <= helixCase.MaximumFitToTrue * helixLength);
  }

  // Determinism: the same input gives bit-identical output.
  {
    const PrincipalCurveResult again = RunCurveCase(check, helixCase, defaults, " (again)");
    bool identical = again.Polyline.size() == helixFit.Polyline.size();
    for (std::size_t i = 0; identical && i < again.Polyline.size(); ++i)
    {
      identical = again.Polyline[i] == helixFit.Polyline[i];
    }
    check.True("deterministic: identical polylines on a second run", identical);
  }

  // Few points, as in the paper's use on ring centers: 7 noiseless points on the L, fixed ends.
  {
    std::vector<Eigen::Vector3d> points;
    for (int i = 1; i <= 7; ++i)
    {
      points.push_back(lShape(i / 8.0));
    }
    PrincipalCurveParameters p;
    p.StartPoint = lShape(0.0);
    p.EndPoint = lShape(1.0);
    const PrincipalCurveResult fit = FitPrincipalCurve(points, {}, p);
    double worst = 0.0;
    for (const Eigen::Vector3d& q : points)
    {
      worst = std::max(worst, DistanceToPolyline(q, fit.Polyline));
    }
    std::printf("  7 ring centers on the L: k = %d, %zu vertices, worst center distance %.2e\n",
      fit.NumberOfSegments, fit.Polyline.size(), worst);
    check.True("few points: the line passes through the centers", fit.Success && worst < 1e-6);
  }

  // Invalid input.
  check.True("empty input fails", !FitPrincipalCurve({}).Success);
  check.True("mismatched weights fail",
    !FitPrincipalCurve({ Eigen::Vector3d::Zero() }, { 1.0, 2.0 }).Success);
  const PrincipalCurveResult single = FitPrincipalCurve({ Eigen::Vector3d(1, 2, 3) });
  check.True(
    "a single point gives a one-vertex line", single.Success && single.Polyline.size() == 1);
}

/// Distance from `p` to the arc { R (cos a, sin a, 0) : a in [a0, a1] }.
double DistanceToArc(const Eigen::Vector3d& p, double radius, double a0, double a1)
{
  const double angle = std::clamp(std::atan2(p.y(), p.x()), a0, a1);
  return (p - radius * Eigen::Vector3d(std::cos(angle), std::sin(angle), 0.0)).norm();
}

void TestCentralRings(testing::Checker& check)
{
  std::printf("Central rings (banana-shaped core, centroid outside)\n");
  // Capsule bent along an arc of radius 3 over 150 degrees, tube radius 0.5; surface points.
  const double bend = 3.0, tube = 0.5, a0 = Pi / 2 - 75.0 * Pi / 180.0,
               a1 = Pi / 2 + 75.0 * Pi / 180.0;
  std::vector<Eigen::Vector3d> vertices;
  const int along = 80, around = 24;
  for (int i = 0; i <= along; ++i)
  {
    const double a = a0 + (a1 - a0) * i / along;
    const Eigen::Vector3d center = bend * Eigen::Vector3d(std::cos(a), std::sin(a), 0.0);
    const Eigen::Vector3d radial(std::cos(a), std::sin(a), 0.0);
    for (int j = 0; j < around; ++j)
    {
      const double b = 2.0 * Pi * j / around;
      vertices.push_back(
        center + tube * (std::cos(b) * radial + std::sin(b) * Eigen::Vector3d::UnitZ()));
    }
  }
  for (int end = 0; end < 2; ++end) // hemispherical caps
  {
    const double a = end == 0 ? a0 : a1;
    const Eigen::Vector3d center = bend * Eigen::Vector3d(std::cos(a), std::sin(a), 0.0);
    const Eigen::Vector3d radial(std::cos(a), std::sin(a), 0.0);
    const Eigen::Vector3d outward =
      (end == 0 ? 1.0 : -1.0) * Eigen::Vector3d(std::sin(a), -std::cos(a), 0.0);
    for (int k = 1; k <= 4; ++k)
    {
      const double polar = 0.5 * Pi * k / 4;
      for (int j = 0; j < around; ++j)
      {
        const double b = 2.0 * Pi * j / around;
        const Eigen::Vector3d side = std::cos(b) * radial + std::sin(b) * Eigen::Vector3d::UnitZ();
        vertices.push_back(center + tube * (std::cos(polar) * side + std::sin(polar) * outward));
      }
    }
  }
  const Timer timer;
  const CentralRingsResult rings = ComputeCentralRings(vertices);
  const double seconds = timer.GetSeconds();
  const double centroidOffset = DistanceToArc(rings.GravityCenter, bend, a0, a1);
  std::printf("  %zu vertices: %zu rings, h0 = %.3f, centroid %.3f from the axis (tube radius "
              "%.2f), %.2f ms\n",
    vertices.size(), rings.Centers.size(), rings.SlabThickness, centroidOffset, tube,
    1e3 * seconds);
  check.True("central rings succeed", rings.Success);
  check.True("the test core's centroid is outside it", centroidOffset > tube);
  double worstOffset = 0.0, worstRadiusError = 0.0;
  bool ordered = true;
  double previousAngle = -1e9;
  for (std::size_t t = 0; t < rings.Centers.size(); ++t)
  {
    worstOffset = std::max(worstOffset, DistanceToArc(rings.Centers[t], bend, a0, a1));
    const double angle = std::atan2(rings.Centers[t].y(), rings.Centers[t].x());
    // Ordered along A means monotone along the arc (either direction, fixed by the axis sign).
    if (t > 0 &&
      (angle - previousAngle) *
          (std::atan2(rings.Centers[1].y(), rings.Centers[1].x()) -
            std::atan2(rings.Centers[0].y(), rings.Centers[0].x())) <=
        0.0)
    {
      ordered = false;
    }
    previousAngle = angle;
    const std::size_t m = rings.Centers.size();
    if (4 * t >= m && 4 * t < 3 * m) // the middle half: slabs cut the tube squarely there
    {
      worstRadiusError = std::max(worstRadiusError, std::abs(rings.Radii[t] - tube) / tube);
    }
  }
  std::printf("  ring centers: worst distance to the axis %.3f (%.0f%% of the tube radius), "
              "middle-half radii within %.1f%% of the tube radius\n",
    worstOffset, 100.0 * worstOffset / tube, 100.0 * worstRadiusError);
  // The end slabs cut the bent tube obliquely and hold only its outer side: their centers are
  // off the axis (the paper's method), but still inside.
  check.True("every ring center lies inside the core", worstOffset < tube);
  check.True("ring centers are ordered along the core", ordered);
  check.True("middle-half ring radii match the tube radius", worstRadiusError < 0.15);

  // The paper then fits the KS principal curve through the ring centers.
  const PrincipalCurveResult curve = FitPrincipalCurve(rings.Centers);
  double worstCurve = 0.0;
  for (const Eigen::Vector3d& p : Resample(curve.Polyline, 400))
  {
    worstCurve = std::max(worstCurve, DistanceToArc(p, bend, a0, a1));
  }
  std::printf("  principal curve through the centers: k = %d, worst distance to the axis %.3f\n",
    curve.NumberOfSegments, worstCurve);
  check.True("the core's curve stays inside the core", curve.Success && worstCurve < tube);

  check.True("too few vertices fail",
    !ComputeCentralRings(std::vector<Eigen::Vector3d>(3, Eigen::Vector3d::Zero())).Success);
}

/// A core built of rings of vertices, one central ring per level, joined by strips of triangles
/// (only the adjacency matters to the trunk's pieces), with unit vertex areas.
struct RingCore
{
  TriangleMesh Mesh;
  std::vector<int> CoreVertices, RingOfVertex, SegmentIds;
  std::vector<double> Areas;
};

class RingCoreBuilder
{
public:
  /// A ring of `count` vertices around (x, 0, level); returns its first vertex.
  int Ring(int count, double x, double radius, int level)
  {
    const int first = static_cast<int>(this->Points.size());
    for (int j = 0; j < count; ++j)
    {
      const double a = 2.0 * Pi * j / count;
      this->Points.emplace_back(x + radius * std::cos(a), radius * std::sin(a), level);
      this->Levels.push_back(level);
    }
    return first;
  }

  /// Triangles joining `span` steps of ring `lower` to ring `upper` from its vertex `offset` on.
  void Strip(int lower, int lowerCount, int upper, int upperCount, int offset, int span)
  {
    for (int j = 0; j < span; ++j)
    {
      const int a = lower + j % lowerCount, b = lower + (j + 1) % lowerCount;
      const int c = upper + (offset + j) % upperCount, d = upper + (offset + j + 1) % upperCount;
      this->Triangles.push_back({ a, c, d });
      this->Triangles.push_back({ a, d, b });
    }
  }

  /// The core: every vertex whose `segmentIds` entry is 0 (all when empty).
  RingCore Finish(std::vector<int> segmentIds = {})
  {
    RingCore core;
    core.SegmentIds =
      segmentIds.empty() ? std::vector<int>(this->Points.size(), 0) : std::move(segmentIds);
    for (int v = 0; v < static_cast<int>(this->Points.size()); ++v)
    {
      if (core.SegmentIds[v] == 0)
      {
        core.CoreVertices.push_back(v);
        core.RingOfVertex.push_back(this->Levels[v]);
      }
    }
    core.Areas.assign(this->Points.size(), 1.0);
    core.Mesh = TriangleMesh(std::move(this->Points), std::move(this->Triangles));
    return core;
  }

  std::size_t Size() const { return this->Points.size(); }

private:
  std::vector<Eigen::Vector3d> Points;
  std::vector<std::array<int, 3>> Triangles;
  std::vector<int> Levels;
};

/// A pair of trousers: a torso of rings of 12 vertices (levels 3-9) over two legs of 5 (levels
/// 0-2) that share no vertex (a crotch); `holed` cuts two limbs' holes through levels 7-9 (three
/// vertices wide, branches 1 and 2), which leave each of those slabs two arcs.
RingCore MakeTrousers(bool holed)
{
  RingCoreBuilder builder;
  std::array<int, 3> left{}, right{};
  for (int level = 0; level < 3; ++level)
  {
    left[level] = builder.Ring(5, -0.5, 0.4, level);
    right[level] = builder.Ring(5, 0.5, 0.4, level);
    if (level > 0)
    {
      builder.Strip(left[level - 1], 5, left[level], 5, 0, 5);
      builder.Strip(right[level - 1], 5, right[level], 5, 0, 5);
    }
  }
  int previous = -1;
  const int torsoStart = static_cast<int>(builder.Size());
  for (int level = 3; level < 10; ++level)
  {
    const int torso = builder.Ring(12, 0.0, 1.0, level);
    if (previous >= 0)
    {
      builder.Strip(previous, 12, torso, 12, 0, 12);
    }
    else
    {
      builder.Strip(left[2], 5, torso, 12, 3, 5);
      builder.Strip(right[2], 5, torso, 12, 9, 5);
    }
    previous = torso;
  }
  std::vector<int> segmentIds(builder.Size(), 0);
  for (int level = 7; holed && level < 10; ++level)
  {
    for (int j : { 11, 0, 1 })
    {
      segmentIds[torsoStart + 12 * (level - 3) + j] = 1;
    }
    for (int j : { 5, 6, 7 })
    {
      segmentIds[torsoStart + 12 * (level - 3) + j] = 2;
    }
  }
  return builder.Finish(std::move(segmentIds));
}

/// A hand: a wrist of rings of 16 vertices (levels 3-6) over a palm of 10 (levels 1-2) that
/// forks into two fingers of 5 (level 0), and beside the palm a thumb's stub of 5 (level 2) half
/// the palm's girth.
RingCore MakeHand()
{
  RingCoreBuilder builder;
  const int first = builder.Ring(5, -0.8, 0.3, 0), second = builder.Ring(5, -0.2, 0.3, 0);
  const int palmLow = builder.Ring(10, -0.5, 0.6, 1), palmHigh = builder.Ring(10, -0.5, 0.6, 2);
  const int thumb = builder.Ring(5, 0.6, 0.3, 2);
  builder.Strip(first, 5, palmLow, 10, 0, 5);
  builder.Strip(second, 5, palmLow, 10, 5, 5);
  builder.Strip(palmLow, 10, palmHigh, 10, 0, 10);
  int previous = -1;
  for (int level = 3; level < 7; ++level)
  {
    const int wrist = builder.Ring(16, 0.0, 1.2, level);
    if (previous >= 0)
    {
      builder.Strip(previous, 16, wrist, 16, 0, 16);
    }
    else
    {
      builder.Strip(palmHigh, 10, wrist, 16, 4, 10);
      builder.Strip(thumb, 5, wrist, 16, 14, 5);
    }
    previous = wrist;
  }
  return builder.Finish();
}

std::vector<int> PieceSizes(const TrunkPiecesResult& trunk, std::string& text)
{
  std::vector<int> sizes;
  for (const std::vector<int>& piece : trunk.PieceVertices)
  {
    sizes.push_back(static_cast<int>(piece.size()));
    text += std::to_string(piece.size()) + " ";
  }
  return sizes;
}

void TestTrunkPieces(testing::Checker& check)
{
  std::printf("Trunk pieces (a torso over two legs, slabs cut by limbs' holes, a hand)\n");
  for (const bool holed : { false, true })
  {
    const RingCore trousers = MakeTrousers(holed);
    const TrunkPiecesResult trunk = FollowTrunkPieces(trousers.Mesh, trousers.CoreVertices,
      trousers.RingOfVertex, 10, trousers.Areas, trousers.SegmentIds);
    std::string text;
    const std::vector<int> sizes = PieceSizes(trunk, text);
    std::printf("  %s: piece sizes per level %s, forks %d\n", holed ? "holed" : "whole",
      text.c_str(), trunk.NumberOfForks);
    const std::string name = holed ? " (holes through levels 7-9)" : "";
    check.True("the trunk is followed" + name, trunk.Success && sizes.size() == 10);
    if (sizes.size() != 10)
    {
      continue;
    }
    check.True("the trunk stops above the legs' fork" + name,
      sizes[0] == 0 && sizes[1] == 0 && sizes[2] == 0 && trunk.NumberOfForks == 1);
    const int torsoSize = holed ? 6 : 12;
    check.True("the trunk holds the whole torso, both arcs beside a hole" + name,
      sizes[3] == 12 && sizes[4] == 12 && sizes[5] == 12 && sizes[6] == 12 &&
        sizes[7] == torsoSize && sizes[8] == torsoSize && sizes[9] == torsoSize);
  }
  // Without the second leg the first one is the trunk's continuation.
  RingCore oneLeg = MakeTrousers(false);
  std::vector<int> core, rings;
  for (std::size_t k = 0; k < oneLeg.CoreVertices.size(); ++k)
  {
    const int v = oneLeg.CoreVertices[k];
    const bool rightLeg = oneLeg.RingOfVertex[k] < 3 && oneLeg.Mesh.GetPoint(v).x() > 0.0;
    oneLeg.SegmentIds[v] = rightLeg ? 1 : 0;
    if (!rightLeg)
    {
      core.push_back(v);
      rings.push_back(oneLeg.RingOfVertex[k]);
    }
  }
  const TrunkPiecesResult single =
    FollowTrunkPieces(oneLeg.Mesh, core, rings, 10, oneLeg.Areas, oneLeg.SegmentIds);
  check.True("one leg left: the trunk runs down it",
    single.Success && single.NumberOfForks == 0 && single.PieceVertices.size() == 10 &&
      single.PieceVertices[0].size() == 5);
  // The palm and the thumb's stub are a fork by their girths, but only the palm forks again.
  const RingCore hand = MakeHand();
  const TrunkPiecesResult palm = FollowTrunkPieces(
    hand.Mesh, hand.CoreVertices, hand.RingOfVertex, 7, hand.Areas, hand.SegmentIds);
  std::string text;
  const std::vector<int> sizes = PieceSizes(palm, text);
  std::printf("  hand: piece sizes per level %s, forks %d\n", text.c_str(), palm.NumberOfForks);
  check.True("the trunk passes the thumb's stub down the palm to the fingers' fork",
    palm.Success && sizes == std::vector<int>{ 0, 10, 10, 16, 16, 16, 16 } &&
      palm.NumberOfForks == 1);
  check.True("mismatched sizes fail",
    !FollowTrunkPieces(oneLeg.Mesh, core, {}, 10, oneLeg.Areas, oneLeg.SegmentIds).Success);
}

void TestPrincipalAxes(testing::Checker& check)
{
  std::printf("Principal axes of a UV-sampled sphere, unweighted and area-weighted\n");
  // A unit sphere sampled on a latitude-longitude grid: its rings of latitude crowd at the
  // poles, so the vertex moments make it look elongated along z. Weighted by the area element
  // sin(polar angle) it is round again.
  std::vector<Eigen::Vector3d> points;
  std::vector<double> areas;
  const int latitudes = 40, longitudes = 80;
  for (int i = 0; i < latitudes; ++i)
  {
    const double polar = Pi * (i + 0.5) / latitudes;
    for (int j = 0; j < longitudes; ++j)
    {
      const double azimuth = 2.0 * Pi * j / longitudes;
      points.emplace_back(
        std::sin(polar) * std::cos(azimuth), std::sin(polar) * std::sin(azimuth), std::cos(polar));
      areas.push_back(std::sin(polar));
    }
  }
  const PrincipalAxes plain = ComputePrincipalAxes(points);
  const PrincipalAxes weighted = ComputePrincipalAxes(points, &areas);
  const double plainRatio = plain.Deviations(0) / plain.Deviations(1);
  const double weightedRatio = weighted.Deviations(0) / weighted.Deviations(1);
  std::printf("  longest / second deviation: %.3f unweighted, %.3f area-weighted\n", plainRatio,
    weightedRatio);
  check.True("unweighted: the crowded poles make the z axis the longest",
    plain.Success && plainRatio > 1.3 && std::abs(plain.Axes.col(0).z()) > 0.99);
  check.True("area-weighted: the sphere is round", weighted.Success && weightedRatio < 1.02);
  check.True("area-weighted center at the sphere's center", weighted.Center.norm() < 1e-9);
  const std::vector<double> zeros(points.size(), 0.0);
  check.True("weights summing to zero fail", !ComputePrincipalAxes(points, &zeros).Success);
  check.True("empty input fails", !ComputePrincipalAxes({}).Success);
}

void TestCentralRingsOnStraightenedCore(testing::Checker& check)
{
  std::printf("Central rings cut on a straightened copy (L-shaped core)\n");
  // A tube of radius 0.5 along an L: arm 1 from (0, 0, 0) to (4, 0, 0), arm 2 on to (4, 4, 0).
  // The straightened copy lays the tube along x by arc length, as S_MDS lays out a bent part.
  const double arm = 4.0, tube = 0.5;
  std::vector<Eigen::Vector3d> posed, straightened;
  const int along = 160, around = 24;
  for (int i = 0; i <= along; ++i)
  {
    const double s = 2.0 * arm * i / along;
    const bool first = s <= arm;
    const Eigen::Vector3d axis =
      first ? Eigen::Vector3d(s, 0, 0) : Eigen::Vector3d(arm, s - arm, 0);
    const Eigen::Vector3d across = first ? Eigen::Vector3d(0, 1, 0) : Eigen::Vector3d(-1, 0, 0);
    for (int j = 0; j < around; ++j)
    {
      const double b = 2.0 * Pi * j / around;
      posed.push_back(
        axis + tube * (std::cos(b) * across + std::sin(b) * Eigen::Vector3d::UnitZ()));
      straightened.push_back(Eigen::Vector3d(s, tube * std::cos(b), tube * std::sin(b)));
    }
  }
  auto distanceToL = [&](const Eigen::Vector3d& p)
  {
    // Nearest points of the two arms.
    const Eigen::Vector3d a(std::clamp(p.x(), 0.0, arm), 0.0, 0.0);
    const Eigen::Vector3d b(arm, std::clamp(p.y(), 0.0, arm), 0.0);
    return std::min((p - a).norm(), (p - b).norm());
  };
  auto worst = [&](const CentralRingsResult& rings)
  {
    double offset = 0.0;
    for (const Eigen::Vector3d& center : rings.Centers)
    {
      offset = std::max(offset, distanceToL(center));
    }
    return offset;
  };
  const CentralRingsResult inPlace = ComputeCentralRings(posed);
  const CentralRingsResult straight = ComputeCentralRings(straightened, {}, &posed);
  std::printf("  worst ring center from the L's axis: cut in place %.3f, cut on the straightened "
              "copy %.3f (tube radius %.2f); axis ratio %.2f and %.2f\n",
    worst(inPlace), worst(straight), tube, inPlace.AxisDeviations(0) / inPlace.AxisDeviations(1),
    straight.AxisDeviations(0) / straight.AxisDeviations(1));
  // Measured 0.80 and 0.00 tube radii.
  check.True("cut in place, slabs across both arms pull centers half a radius off the L's axis",
    inPlace.Success && worst(inPlace) > 0.5 * tube);
  check.True("cut on the straightened copy, every center stays on the L's axis",
    straight.Success && worst(straight) < 0.1 * tube);
  const std::vector<Eigen::Vector3d> fewer(posed.begin(), posed.end() - 1);
  check.True("center positions of another size fail",
    !ComputeCentralRings(straightened, {}, &fewer).Success);
}

/// Closed cube [-1, 1]^3, each face an n x n grid of quads split into triangles, outward CCW.
TriangleMesh MakeCube(int n)
{
  std::vector<Eigen::Vector3d> points;
  std::vector<std::array<int, 3>> triangles;
  for (int axis = 0; axis < 3; ++axis)
  {
    for (int side = -1; side <= 1; side += 2)
    {
      const Eigen::Vector3d normal = side * Eigen::Vector3d::Unit(axis);
      const Eigen::Vector3d u = Eigen::Vector3d::Unit((axis + 1) % 3);
      const Eigen::Vector3d v = normal.cross(u); // u x v = normal: counter-clockwise from outside
      const int base = static_cast<int>(points.size());
      for (int j = 0; j <= n; ++j)
      {
        for (int i = 0; i <= n; ++i)
        {
          points.push_back(normal + (2.0 * i / n - 1.0) * u + (2.0 * j / n - 1.0) * v);
        }
      }
      for (int j = 0; j < n; ++j)
      {
        for (int i = 0; i < n; ++i)
        {
          const int a = base + j * (n + 1) + i, b = a + 1, c = a + n + 2, d = a + n + 1;
          triangles.push_back({ a, b, c });
          triangles.push_back({ a, c, d });
        }
      }
    }
  }
  // Duplicate corner/edge vertices do not matter for the winding number (no adjacency needed).
  return TriangleMesh(std::move(points), std::move(triangles));
}

/// Points displaced by +-offset along each face normal from the face centroids and edge midpoints.
void NearSurfacePoints(const TriangleMesh& mesh, double offset,
  std::vector<Eigen::Vector3d>& inside, std::vector<Eigen::Vector3d>& outside, int stride)
{
  for (int t = 0; t < mesh.GetNumberOfTriangles(); t += stride)
  {
    const auto& tri = mesh.GetTriangle(t);
    const Eigen::Vector3d a = mesh.GetPoint(tri[0]), b = mesh.GetPoint(tri[1]),
                          c = mesh.GetPoint(tri[2]);
    const Eigen::Vector3d normal = (b - a).cross(c - a).normalized();
    for (const Eigen::Vector3d& p : { Eigen::Vector3d((a + b + c) / 3.0),
           Eigen::Vector3d(0.5 * (a + b) + 0.01 * ((a + b + c) / 3.0 - 0.5 * (a + b))) })
    {
      inside.push_back(p - offset * normal);
      outside.push_back(p + offset * normal);
    }
  }
}

/// Worst deviation of winding numbers from the expected 0 / 1 for the two point sets.
void CheckClassification(testing::Checker& check, const InsideMeshTester& tester,
  const std::vector<Eigen::Vector3d>& inside, const std::vector<Eigen::Vector3d>& outside,
  const char* what, double tolerance)
{
  double worstInside = 0.0, worstOutside = 0.0, worstAgainstBrute = 0.0;
  for (const Eigen::Vector3d& p : inside)
  {
    const double w = tester.ComputeWindingNumber(p);
    worstInside = std::max(worstInside, std::abs(w - 1.0));
    worstAgainstBrute =
      std::max(worstAgainstBrute, std::abs(w - tester.ComputeWindingNumberBruteForce(p)));
  }
  for (const Eigen::Vector3d& p : outside)
  {
    const double w = tester.ComputeWindingNumber(p);
    worstOutside = std::max(worstOutside, std::abs(w));
    worstAgainstBrute =
      std::max(worstAgainstBrute, std::abs(w - tester.ComputeWindingNumberBruteForce(p)));
  }
  std::printf("  %s: %zu inside max |w-1| = %.1e, %zu outside max |w| = %.1e, hierarchy vs brute "
              "force %.1e\n",
    what, inside.size(), worstInside, outside.size(), worstOutside, worstAgainstBrute);
  check.True(std::string(what) + ": inside w = 1, outside w = 0",
    worstInside <= tolerance && worstOutside <= tolerance);
  check.True(std::string(what) + ": hierarchy equals brute force", worstAgainstBrute <= 1e-9);
}

void TestWindingNumber(testing::Checker& check)
{
  std::printf("Generalized winding number\n");
  Noise noise(7);
  auto randomDirection = [&]() { return noise.Gaussian3().normalized(); };

  // Icosphere (level 3, 1280 triangles): the polyhedron is inside the unit sphere, and contains
  // the ball of radius cos(largest face angle) > 0.98.
  {
    const TriangleMesh sphere = synthetic::MakeIcosphere(3);
    const InsideMeshTester tester(sphere);
    std::vector<Eigen::Vector3d> inside, outside;
    for (int i = 0; i < 300; ++i)
    {
      const double r = 0.97 * std::cbrt(noise.Uniform());
      inside.push_back(r * randomDirection());
      const double R = 1.01 + 2.0 * noise.Uniform();
      outside.push_back(R * randomDirection());
    }
    CheckClassification(check, tester, inside, outside, "icosphere", 1e-9);
    std::vector<Eigen::Vector3d> nearInside, nearOutside;
    NearSurfacePoints(sphere, 1e-7, nearInside, nearOutside, 1);
    CheckClassification(
      check, tester, nearInside, nearOutside, "icosphere, 1e-7 from faces and edges", 1e-6);
    std::printf("  icosphere: %d triangles, %zu boundary edges stored in the hierarchy\n",
      tester.GetNumberOfTriangles(), tester.GetNumberOfStoredBoundaryEdges());

    // A batch on the threads of the default runner equals the one-by-one evaluation.
    std::vector<Eigen::Vector3d> all = inside;
    all.insert(all.end(), outside.begin(), outside.end());
    const std::vector<double> batch = tester.ComputeWindingNumbers(all, GetDefaultParallelFor());
    bool same = true;
    for (std::size_t i = 0; i < all.size(); ++i)
    {
      same = same && batch[i] == tester.ComputeWindingNumber(all[i]);
    }
    check.True("batch on the default runner equals one-by-one evaluation", same);

    // The tree's subtrees built on the default runner's threads (the tester above) give the tree
    // built on one thread: the same stored fans, winding numbers and distances, to the bit.
    const InsideMeshTester serialTester(sphere, GetSerialParallelFor());
    bool sameTree =
      serialTester.GetNumberOfStoredBoundaryEdges() == tester.GetNumberOfStoredBoundaryEdges();
    for (const Eigen::Vector3d& point : all)
    {
      sameTree = sameTree &&
        serialTester.ComputeWindingNumber(point) == tester.ComputeWindingNumber(point) &&
        serialTester.ComputeDistance(point) == tester.ComputeDistance(point);
    }
    check.True("tree built on threads equals the tree built on one thread", sameTree);
  }

  // Cube, 4 x 4 quads per face: flat faces, sharp edges and corners.
  {
    const TriangleMesh cube = MakeCube(4);
    const InsideMeshTester tester(cube);
    std::vector<Eigen::Vector3d> inside, outside;
    for (int i = 0; i < 300; ++i)
    {
      const Eigen::Vector3d p = noise.Uniform3(-1.0, 1.0);
      inside.push_back(0.999 * p);
      outside.push_back(p.cwiseAbs().maxCoeff() > 0
          ? Eigen::Vector3d(p / p.cwiseAbs().maxCoeff() * 1.001)
          : Eigen::Vector3d(2, 0, 0));
    }
    NearSurfacePoints(cube, 1e-7, inside, outside, 1);
    inside.push_back(Eigen::Vector3d(1 - 1e-7, 1 - 1e-7, 1 - 1e-7)); // corners
    outside.push_back(Eigen::Vector3d(1 + 1e-7, 1 + 1e-7, 1 + 1e-7));
    CheckClassification(
      check, tester, inside, outside, "cube (incl. 1e-7 from faces, edges, corner)", 1e-6);
  }

  // Torus (genus 1): the hole's center is outside.
  {
    const TriangleMesh torus = synthetic::MakeTorus(2.0, 0.5, 64, 24);
    const InsideMeshTester tester(torus);
    std::vector<Eigen::Vector3d> inside,
      outside{ Eigen::Vector3d::Zero(), Eigen::Vector3d(0, 0, 1) };
    for (int i = 0; i < 100; ++i)
    {
      const double a = 2.0 * Pi * noise.Uniform();
      const double z = 0.3 * noise.Uniform();
      inside.push_back(Eigen::Vector3d(2.0 * std::cos(a), 2.0 * std::sin(a), z));
      outside.push_back(Eigen::Vector3d(1.3 * std::cos(a), 1.3 * std::sin(a), 0.0));
    }
    CheckClassification(check, tester, inside, outside, "torus", 1e-9);
  }

  // Icosphere with a hole: the six triangles around vertex 0 removed (about 0.5% of the area).
  {
    const TriangleMesh sphere = synthetic::MakeIcosphere(3);
    std::vector<std::array<int, 3>> triangles;
    for (const auto& tri : sphere.GetTriangles())
    {
      if (tri[0] != 0 && tri[1] != 0 && tri[2] != 0)
      {
        triangles.push_back(tri);
      }
    }
    const int removed = sphere.GetNumberOfTriangles() - static_cast<int>(triangles.size());
    const TriangleMesh holed(sphere.GetPoints(), triangles);
    const InsideMeshTester tester(holed);
    double lowestInside = 2.0, highestOutside = -1.0, worstAgainstBrute = 0.0;
    for (int i = 0; i < 300; ++i)
    {
      const double r = 0.8 * std::cbrt(noise.Uniform());
      const Eigen::Vector3d in = r * randomDirection();
      const double R = 1.2 + 2.0 * noise.Uniform();
      const Eigen::Vector3d out = R * randomDirection();
      const double wIn = tester.ComputeWindingNumber(in), wOut = tester.ComputeWindingNumber(out);
      lowestInside = std::min(lowestInside, wIn);
      highestOutside = std::max(highestOutside, wOut);
      worstAgainstBrute = std::max(worstAgainstBrute,
        std::max(std::abs(wIn - tester.ComputeWindingNumberBruteForce(in)),
          std::abs(wOut - tester.ComputeWindingNumberBruteForce(out))));
    }
    const Eigen::Vector3d hole = sphere.GetPoint(0);
    const double atHole = tester.ComputeWindingNumber(0.97 * hole);
    const double center = tester.ComputeWindingNumber(Eigen::Vector3d::Zero());
    std::printf("  icosphere minus %d triangles: inside (r < 0.8) w >= %.4f, outside (r > 1.2) w "
                "<= %.4f, center %.4f, just inside the hole %.3f, vs brute force %.1e\n",
      removed, lowestInside, highestOutside, center, atHole, worstAgainstBrute);
    check.True("holed sphere: graceful classification", lowestInside > 0.9 && highestOutside < 0.1);
    check.True(
      "holed sphere: center loses only the hole's solid angle", std::abs(center - 0.998) < 0.002);
    check.True("holed sphere: hierarchy equals brute force", worstAgainstBrute <= 1e-9);
  }

  // Speed: 80k triangles, 1000 queries in the bounding box.
  {
    const TriangleMesh sphere = synthetic::MakeIcosphere(6);
    Timer timer;
    const InsideMeshTester tester(sphere);
    const double build = timer.GetSeconds();
    std::vector<Eigen::Vector3d> queries;
    for (int i = 0; i < 1000; ++i)
    {
      queries.push_back(noise.Uniform3(-1.2, 1.2));
    }
    timer.Restart();
    const std::vector<double> fast = tester.ComputeWindingNumbers(queries, GetSerialParallelFor());
    const double hierarchical = timer.GetSeconds();
    timer.Restart();
    double worst = 0.0;
    const int bruteCount = 50;
    for (int i = 0; i < bruteCount; ++i)
    {
      worst =
        std::max(worst, std::abs(fast[i] - tester.ComputeWindingNumberBruteForce(queries[i])));
    }
    const double brute = timer.GetSeconds() / bruteCount;
    int misclassified = 0;
    for (int i = 0; i < 1000; ++i)
    {
      const double r = queries[i].norm();
      if (r < 0.99 || r > 1.0)
      {
        misclassified += ((fast[i] > 0.5) != (r < 0.99)) ? 1 : 0;
      }
    }
    timer.Restart();
    double distanceSum = 0.0;
    for (const Eigen::Vector3d& q : queries)
    {
      distanceSum += tester.ComputeDistance(q);
    }
    const double distanceSeconds = timer.GetSeconds();
    std::printf(
      "  %d triangles: build %.1f ms; hierarchical %.3f ms / query, brute force %.2f ms / "
      "query (x%.0f); max difference %.1e; %d misclassified; distance query %.3f ms\n",
      tester.GetNumberOfTriangles(), 1e3 * build, hierarchical, 1e3 * brute,
      brute / (hierarchical / 1000.0), worst, misclassified, distanceSeconds);
    check.True("80k triangles: hierarchy exact and correct", worst <= 1e-9 && misclassified == 0);
    (void)distanceSum;
  }

  // Distance to the cube.
  {
    const InsideMeshTester tester(MakeCube(3));
    Eigen::Vector3d closest;
    const double d = tester.ComputeDistance(Eigen::Vector3d(3, 0.2, -0.4), &closest);
    const double corner = tester.ComputeDistance(Eigen::Vector3d(2, 2, 2));
    std::printf(
      "  cube distances: %.12f (2 expected), corner %.12f (sqrt 3 expected)\n", d, corner);
    check.True("distance to the surface",
      std::abs(d - 2.0) < 1e-12 && (closest - Eigen::Vector3d(1, 0.2, -0.4)).norm() < 1e-12 &&
        std::abs(corner - std::sqrt(3.0)) < 1e-12);
  }
}

/// Closed prism over a "C": the annular sector 1 <= r <= 2, angle in [45, 315] degrees (the gap
/// faces +x), z in [0, height]. Returns the ids of the vertices of the middle layer (a ring whose
/// centroid lies in the hole of the C, i.e. outside the mesh).
TriangleMesh MakeCPrism(double height, int arcs, int layers, std::vector<int>& middleRing)
{
  const double a0 = Pi / 4, a1 = 7 * Pi / 4, inner = 1.0, outer = 2.0;
  std::vector<Eigen::Vector3d> points;
  auto id = [&](int layer, int i, int side) { return (layer * (arcs + 1) + i) * 2 + side; };
  for (int layer = 0; layer <= layers; ++layer)
  {
    for (int i = 0; i <= arcs; ++i)
    {
      const double a = a0 + (a1 - a0) * i / arcs, z = height * layer / layers;
      points.push_back(Eigen::Vector3d(outer * std::cos(a), outer * std::sin(a), z)); // side 0
      points.push_back(Eigen::Vector3d(inner * std::cos(a), inner * std::sin(a), z)); // side 1
      if (layer == layers / 2)
      {
        middleRing.push_back(id(layer, i, 0));
        middleRing.push_back(id(layer, i, 1));
      }
    }
  }
  std::vector<std::array<int, 3>> triangles;
  // Each quad is oriented by its known outward direction, then split in two.
  auto quad = [&](int a, int b, int c, int d, const Eigen::Vector3d& outward)
  {
    const Eigen::Vector3d normal = (points[b] - points[a]).cross(points[c] - points[a]);
    if (normal.dot(outward) < 0.0)
    {
      std::swap(b, d);
    }
    triangles.push_back({ a, b, c });
    triangles.push_back({ a, c, d });
  };
  for (int layer = 0; layer < layers; ++layer)
  {
    for (int i = 0; i < arcs; ++i)
    {
      const double a = a0 + (a1 - a0) * (i + 0.5) / arcs;
      const Eigen::Vector3d radial(std::cos(a), std::sin(a), 0.0);
      for (int side = 0; side < 2; ++side)
      {
        quad(id(layer, i, side), id(layer, i + 1, side), id(layer + 1, i + 1, side),
          id(layer + 1, i, side), side == 0 ? radial : Eigen::Vector3d(-radial));
      }
    }
    for (int end = 0; end < 2; ++end)
    {
      const int i = end == 0 ? 0 : arcs;
      const double a = end == 0 ? a0 : a1;
      const Eigen::Vector3d tangent =
        (end == 0 ? -1.0 : 1.0) * Eigen::Vector3d(-std::sin(a), std::cos(a), 0.0);
      quad(id(layer, i, 0), id(layer, i, 1), id(layer + 1, i, 1), id(layer + 1, i, 0), tangent);
    }
  }
  for (int cap = 0; cap < 2; ++cap)
  {
    const int layer = cap == 0 ? 0 : layers;
    for (int i = 0; i < arcs; ++i)
    {
      quad(id(layer, i, 0), id(layer, i + 1, 0), id(layer, i + 1, 1), id(layer, i, 1),
        Eigen::Vector3d(0, 0, cap == 0 ? -1.0 : 1.0));
    }
  }
  return TriangleMesh(std::move(points), std::move(triangles));
}

void TestMovePointInside(testing::Checker& check)
{
  std::printf("MovePointInside (C-shaped prism)\n");
  std::vector<int> ring;
  const double height = 4.0;
  const TriangleMesh prism = MakeCPrism(height, 54, 8, ring);
  const InsideMeshTester tester(prism);
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  for (int v : ring)
  {
    centroid += prism.GetPoint(v);
  }
  centroid /= static_cast<double>(ring.size());
  const double centroidWinding = tester.ComputeWindingNumber(centroid);
  const double insideWinding = tester.ComputeWindingNumber(Eigen::Vector3d(-1.5, 0, 2));
  std::printf("  %d triangles; ring of %zu vertices, centroid (%.3f, %.3f, %.3f) w = %.3f; "
              "w(-1.5, 0, 2) = %.3f\n",
    prism.GetNumberOfTriangles(), ring.size(), centroid.x(), centroid.y(), centroid.z(),
    centroidWinding, insideWinding);
  check.True("C prism is closed and outward: its ring centroid is outside",
    std::abs(insideWinding - 1.0) < 1e-9 && std::abs(centroidWinding) < 1e-9);

  // The largest ball centered in the plane z = 2 has radius 0.5 (half the C's width) on the
  // middle circle r = 1.5.
  auto report = [&](const char* what, const Eigen::Vector3d& start)
  {
    const Timer timer;
    const MovePointInsideResult moved = MovePointInside(tester, start, ring);
    const double seconds = timer.GetSeconds();
    const double radius = std::hypot(moved.Point.x(), moved.Point.y());
    std::printf("  %s: success %d moved %d -> (%.3f, %.3f, %.3f), r = %.4f, depth %.4f, w = %.3f, "
                "%.1f ms\n",
      what, moved.Success, moved.Moved, moved.Point.x(), moved.Point.y(), moved.Point.z(), radius,
      moved.Depth, moved.WindingNumber, 1e3 * seconds);
    return moved;
  };
  const MovePointInsideResult fromCentroid = report("from the centroid", centroid);
  check.True("centroid outside: moved inside",
    fromCentroid.Success && fromCentroid.Moved && fromCentroid.WindingNumber > 0.5);
  check.True("centroid outside: center of the largest inscribed ball in the ring's plane",
    std::abs(fromCentroid.Depth - 0.5) < 0.01 &&
      std::abs(std::hypot(fromCentroid.Point.x(), fromCentroid.Point.y()) - 1.5) < 0.01 &&
      std::abs(fromCentroid.Point.z() - 2.0) < 1e-9);
  // The maximal balls form a ridge (the middle circle); the one nearest the centroid is at -x
  // (measured 20 degrees off: the faceted ridge is not quite flat, and a move along it gains
  // little).
  check.True("centroid outside: the ball nearest the centroid along the ridge",
    std::abs(std::atan2(fromCentroid.Point.y(), fromCentroid.Point.x())) > Pi - 0.4);

  const MovePointInsideResult nearWall =
    report("from near the outer wall", Eigen::Vector3d(-1.97, 0, 2));
  check.True("point too close to the surface: moved to depth 0.5",
    nearWall.Success && nearWall.Moved && std::abs(nearWall.Depth - 0.5) < 0.01);
  const MovePointInsideResult deep = report("from a deep point", Eigen::Vector3d(-1.45, 0.1, 2));
  check.True("a deep enough point is left alone",
    deep.Success && !deep.Moved && deep.Point == Eigen::Vector3d(-1.45, 0.1, 2));
  // With a hint (the previous point of a polyline) on the ridge at +y, the move stays on that
  // side (within 45 degrees of it; the ascent drifts along the faceted ridge, measured 18
  // degrees) rather than going to the ball nearest the centroid at -x.
  const Eigen::Vector3d hint(0.0, 1.5, 2.0);
  const MovePointInsideResult hinted = MovePointInside(tester, centroid, ring, {}, &hint);
  std::printf("  with a hint at (0, 1.5, 2): -> (%.3f, %.3f, %.3f), depth %.4f\n", hinted.Point.x(),
    hinted.Point.y(), hinted.Point.z(), hinted.Depth);
  check.True("a hint picks the inscribed ball on its side",
    hinted.Success && hinted.Moved && std::abs(hinted.Depth - 0.5) < 0.02 &&
      std::abs(std::atan2(hinted.Point.y(), hinted.Point.x()) - 0.5 * Pi) < 0.25 * Pi);
  check.True("a ring of fewer than 3 vertices fails",
    !MovePointInside(tester, centroid, { ring[0], ring[1] }).Success);
}

void TestSlidePointInside(testing::Checker& check)
{
  std::printf("SlidePointInside (C-shaped prism)\n");
  std::vector<int> ring;
  const TriangleMesh prism = MakeCPrism(4.0, 54, 8, ring);
  const InsideMeshTester tester(prism);
  // 1 above the top face, sliding down the middle circle's vertical: steps of 4/32; the first
  // point 0.3 deep is z = 3.625 (0.375 below the top, 0.5 from the walls).
  Eigen::Vector3d point(-1.5, 0.0, 5.0);
  const bool slid = SlidePointInside(tester, point, Eigen::Vector3d(-1.5, 0.0, 1.0), 0.3);
  std::printf(
    "  from (-1.5, 0, 5) down: %d -> (%.3f, %.3f, %.3f)\n", slid, point.x(), point.y(), point.z());
  check.True("an outside end slides along its segment to the first point deep enough",
    slid && std::abs(point.z() - 3.625) < 1e-12 && point.x() == -1.5 && point.y() == 0.0);
  Eigen::Vector3d shortSlide(-1.5, 0.0, 5.0);
  check.True("no deep point within the allowed fraction: the point stays",
    !SlidePointInside(tester, shortSlide, Eigen::Vector3d(-1.5, 0.0, 1.0), 0.3, 0.25) &&
      shortSlide == Eigen::Vector3d(-1.5, 0.0, 5.0));
  // Across the gap of the C towards its arm at +y: the chord only reaches the arm's end face
  // half way, never 0.3 deep.
  Eigen::Vector3d inGap(1.5, 0.0, 2.0);
  check.True("a chord that stays outside leaves the point where it was",
    !SlidePointInside(tester, inGap, Eigen::Vector3d(0.0, 1.5, 2.0), 0.3) &&
      inGap == Eigen::Vector3d(1.5, 0.0, 2.0));
}

/// The largest turn (degrees) between successive steps of the path `nodes` of `tree` resampled
/// by arc length every `step` (the kink measure of issue 16).
double ComputeLargestTurn(const std::vector<Eigen::Vector3d>& path, double step)
{
  std::vector<Eigen::Vector3d> samples{ path.front() };
  double carried = 0.0; // arc length since the last sample
  for (std::size_t k = 1; k < path.size(); ++k)
  {
    const Eigen::Vector3d a = path[k - 1], b = path[k];
    const double length = (b - a).norm();
    double along = step - carried;
    while (along <= length)
    {
      samples.push_back(a + (along / length) * (b - a));
      along += step;
    }
    carried = length - (along - step);
  }
  double largest = 0.0;
  for (std::size_t k = 2; k < samples.size(); ++k)
  {
    const Eigen::Vector3d u = (samples[k - 1] - samples[k - 2]).normalized();
    const Eigen::Vector3d v = (samples[k] - samples[k - 1]).normalized();
    largest = std::max(largest, std::acos(std::clamp(u.dot(v), -1.0, 1.0)) * 180.0 / Pi);
  }
  return largest;
}

/// The path of `tree` from the end `start` to the first node of degree != 2.
std::vector<Eigen::Vector3d> WalkChain(const SkeletonTree& tree, int start)
{
  std::vector<std::vector<int>> neighbors(tree.GetNumberOfNodes());
  for (const auto& edge : tree.Edges)
  {
    neighbors[edge[0]].push_back(edge[1]);
    neighbors[edge[1]].push_back(edge[0]);
  }
  std::vector<Eigen::Vector3d> path{ tree.Points[start] };
  int previous = -1, node = start;
  while (path.size() == 1 || neighbors[node].size() == 2)
  {
    const int next = neighbors[node][0] != previous ? neighbors[node][0] : neighbors[node][1];
    previous = node;
    node = next;
    path.push_back(tree.Points[node]);
  }
  return path;
}

/// One chain through `points` (a tip at each end), every node of radius `radius`, segment 1.
SkeletonTree MakeChainTree(const std::vector<Eigen::Vector3d>& points, double radius)
{
  SkeletonTree tree;
  tree.Points = points;
  for (int k = 1; k < tree.GetNumberOfNodes(); ++k)
  {
    tree.Edges.push_back({ k - 1, k });
  }
  tree.Radii.assign(tree.Points.size(), radius);
  tree.SegmentIds.assign(tree.Points.size(), 1);
  tree.EdgeSegmentIds.assign(tree.Edges.size(), 1);
  tree.UpdateNodeTypes();
  return tree;
}

/// The C-shaped prism of the fairing tests (the C is 1 wide round the circle r = 1.5, z in
/// [0, 4]) with its inside test.
struct FairingScene
{
  std::vector<int> Ring;
  TriangleMesh Prism = MakeCPrism(4.0, 54, 8, Ring);
  InsideMeshTester Tester{ Prism };
  double Diagonal = Prism.GetBoundingBoxDiagonal();
};

void TestSkeletonFairing(testing::Checker& check)
{
  std::printf("FairSkeletonTree (zigzag of centers along a C-shaped prism)\n");
  const FairingScene scene;
  const InsideMeshTester& tester = scene.Tester;
  const double diagonal = scene.Diagonal;
  // A chain from a tip at 60 degrees round the C to a junction at 300 degrees, its centers
  // alternately 0.3 inside and outside the middle circle r = 1.5 (the C is 1 wide), and two
  // short arms up and down from the junction.
  SkeletonTree tree;
  const int numberOfCenters = 49;
  for (int k = 0; k < numberOfCenters; ++k)
  {
    const double angle = (60.0 + 240.0 * k / (numberOfCenters - 1)) * Pi / 180.0;
    const double radius = 1.5 + (k == 0 || k + 1 == numberOfCenters ? 0.0 : (k % 2 ? 0.3 : -0.3));
    tree.Points.push_back({ radius * std::cos(angle), radius * std::sin(angle), 2.0 });
    if (k > 0)
    {
      tree.Edges.push_back({ k - 1, k });
    }
  }
  const int junction = numberOfCenters - 1;
  for (const double z : { 3.0, 1.0 })
  {
    tree.Points.push_back({ tree.Points[junction].x(), tree.Points[junction].y(), z });
    tree.Edges.push_back({ junction, tree.GetNumberOfNodes() - 1 });
  }
  tree.Radii.assign(tree.Points.size(), 0.5);
  tree.SegmentIds.assign(tree.Points.size(), 1);
  tree.EdgeSegmentIds.assign(tree.Edges.size(), 1);
  tree.UpdateNodeTypes();
  const std::vector<Eigen::Vector3d> originalPoints = tree.Points;
  const double step = 0.015 * diagonal;
  const double turnBefore = ComputeLargestTurn(WalkChain(tree, 0), step);

  SkeletonFairingParameters parameters;
  parameters.SmoothingRadii = 1.0;
  FairSkeletonTree(tree, tester, diagonal, parameters);
  const SkeletonTreeStatistics statistics = ComputeSkeletonTreeStatistics(tree);
  const double turnAfter = ComputeLargestTurn(WalkChain(tree, 0), step);
  int outside = 0;
  double largestOffAxis = 0.0;
  for (int node = 0; node < tree.GetNumberOfNodes(); ++node)
  {
    outside += tester.IsInside(tree.Points[node]) ? 0 : 1;
    if (tree.Points[node].z() == 2.0)
    {
      largestOffAxis = std::max(largestOffAxis, std::abs(tree.Points[node].head<2>().norm() - 1.5));
    }
  }
  std::printf("  largest turn at steps of %.3f: %.1f -> %.1f degrees; %d nodes, %d outside, "
              "largest distance from the middle circle %.3f\n",
    step, turnBefore, turnAfter, tree.GetNumberOfNodes(), outside, largestOffAxis);
  check.True("the zigzag turns by more than 45 degrees before the fairing", turnBefore > 45.0);
  check.True("no turn over 45 degrees after the fairing", turnAfter <= 45.0);
  check.True("the fairing keeps every node inside", outside == 0);
  check.True(
    "the faired chain follows the middle of the C (within 0.1 of r = 1.5)", largestOffAxis < 0.1);
  check.True("tip, junction and arm ends stay where they were",
    tree.Points[0] == originalPoints[0] && tree.Points[junction] == originalPoints[junction] &&
      tree.Points[junction + 1] == originalPoints[junction + 1] &&
      tree.Points[junction + 2] == originalPoints[junction + 2]);
  check.True("the fairing keeps the tree (3 ends, 1 junction)",
    statistics.IsTree() && statistics.NumberOfEnds == 3 && statistics.NumberOfJunctions == 1);
}

/// A chain round the middle of the C that runs on to 230 degrees, goes back to 180 (further
/// than the smoothing reaches) and then on to 300: a fold, as ring centers make where a part is
/// not a tube.
SkeletonTree MakeFoldedChain(int& last)
{
  std::vector<double> angles;
  for (double angle = 60.0; angle < 230.0 + 1e-9; angle += 2.5)
  {
    angles.push_back(angle);
  }
  for (double angle = 227.5; angle > 180.0 + 1e-9; angle -= 2.5)
  {
    angles.push_back(angle);
  }
  for (double angle = 180.0; angle < 300.0 + 1e-9; angle += 2.5)
  {
    angles.push_back(angle);
  }
  SkeletonTree tree;
  for (const double angle : angles)
  {
    tree.Points.push_back(
      { 1.5 * std::cos(angle * Pi / 180.0), 1.5 * std::sin(angle * Pi / 180.0), 2.0 });
    if (tree.Points.size() > 1)
    {
      tree.Edges.push_back({ tree.GetNumberOfNodes() - 2, tree.GetNumberOfNodes() - 1 });
    }
  }
  last = tree.GetNumberOfNodes() - 1;
  tree.Radii.assign(tree.Points.size(), 0.5);
  tree.SegmentIds.assign(tree.Points.size(), 1);
  tree.EdgeSegmentIds.assign(tree.Edges.size(), 1);
  tree.UpdateNodeTypes();
  return tree;
}

double ComputePathLength(const std::vector<Eigen::Vector3d>& path)
{
  double length = 0.0;
  for (std::size_t k = 1; k < path.size(); ++k)
  {
    length += (path[k] - path[k - 1]).norm();
  }
  return length;
}

void TestSkeletonFolds(testing::Checker& check)
{
  std::printf("FairSkeletonTree (a fold of the chain along a C-shaped prism)\n");
  const FairingScene scene;
  const InsideMeshTester& tester = scene.Tester;
  const double diagonal = scene.Diagonal;
  const double step = 0.015 * diagonal;
  const double arc = 1.5 * 240.0 * Pi / 180.0;
  int last = 0;
  SkeletonTree tree = MakeFoldedChain(last);
  const double turnBefore = ComputeLargestTurn(WalkChain(tree, 0), step);
  SkeletonTree kept = tree;
  SkeletonFairingParameters noCut;
  noCut.FoldRadii = 0.0;
  FairSkeletonTree(kept, tester, diagonal, noCut);
  const double turnKept = ComputeLargestTurn(WalkChain(kept, 0), step);
  const double lengthKept = ComputePathLength(WalkChain(kept, 0));
  FairSkeletonTree(tree, tester, diagonal, SkeletonFairingParameters());
  const std::vector<Eigen::Vector3d> path = WalkChain(tree, 0);
  const double turnAfter = ComputeLargestTurn(path, step);
  int outside = 0;
  for (const Eigen::Vector3d& point : tree.Points)
  {
    outside += tester.IsInside(point) ? 0 : 1;
  }
  std::printf("  largest turn at steps of %.3f: %.1f, faired without the cut %.1f, with it %.1f "
              "degrees; length without the cut %.3f, with it %.3f (arc %.3f), %d outside\n",
    step, turnBefore, turnKept, turnAfter, lengthKept, ComputePathLength(path), arc, outside);
  check.True("the fold turns back (more than 90 degrees)", turnBefore > 90.0);
  // The fold is 50 degrees of the C long (1.3): the smoothing alone folds it up but keeps it.
  check.True(
    "the smoothing alone keeps running over the fold (length > arc + 1)", lengthKept > arc + 0.5);
  check.True("no turn over 45 degrees once the fold is cut", turnAfter <= 45.0);
  check.True("the chain no longer runs twice over the fold (length within 2% of the arc)",
    std::abs(ComputePathLength(path) - arc) < 0.02 * arc);
  check.True("every node stays inside", outside == 0);
  check.True("the ends stay where they were",
    tree.Points[0] == kept.Points[0] &&
      (path.back() - MakeFoldedChain(last).Points[last]).norm() == 0.0);
}

/// A chain round the middle of the C from a tip to a junction at 300 degrees (with two short
/// arms) whose last centers before the tip turn by 90 degrees, out towards the C's outer wall,
/// while their radii fall to nearly zero as the rings of a rounded end of radius 0.5 do.
SkeletonTree MakeHookedTip(int& junction)
{
  SkeletonTree tree;
  const double tipAngle = 60.0 * Pi / 180.0;
  const Eigen::Vector3d outward(std::cos(tipAngle), std::sin(tipAngle), 0.0);
  for (int k = 0; k < 5; ++k) // the hook, 0.2 long, from the tip inwards
  {
    tree.Points.push_back((1.7 - 0.2 * k / 5.0) * outward + Eigen::Vector3d(0.0, 0.0, 2.0));
  }
  const int numberOfArcCenters = 97;
  for (int k = 0; k < numberOfArcCenters; ++k)
  {
    const double angle = tipAngle + (240.0 * k / (numberOfArcCenters - 1)) * Pi / 180.0;
    tree.Points.push_back({ 1.5 * std::cos(angle), 1.5 * std::sin(angle), 2.0 });
  }
  double fromTip = 0.0;
  for (int k = 0; k < tree.GetNumberOfNodes(); ++k)
  {
    if (k > 0)
    {
      tree.Edges.push_back({ k - 1, k });
      fromTip += (tree.Points[k] - tree.Points[k - 1]).norm();
    }
    const double capRadius = 0.5; // a sphere's cap: r(s)^2 = 2 R s - s^2 up to s = R
    const double inCap = std::min(fromTip, capRadius);
    tree.Radii.push_back(std::sqrt(std::max(0.0025, 2.0 * capRadius * inCap - inCap * inCap)));
  }
  junction = tree.GetNumberOfNodes() - 1;
  for (const double z : { 3.0, 1.0 })
  {
    tree.Points.push_back({ tree.Points[junction].x(), tree.Points[junction].y(), z });
    tree.Radii.push_back(0.5);
    tree.Edges.push_back({ junction, tree.GetNumberOfNodes() - 1 });
  }
  tree.SegmentIds.assign(tree.Points.size(), 1);
  tree.EdgeSegmentIds.assign(tree.Edges.size(), 1);
  tree.UpdateNodeTypes();
  return tree;
}

void TestSkeletonTipCap(testing::Checker& check)
{
  std::printf("FairSkeletonTree (a hook in the rounded cap of a tip along a C-shaped prism)\n");
  const FairingScene scene;
  const double step = 0.015 * scene.Diagonal;
  int junction = 0;
  SkeletonTree tree = MakeHookedTip(junction);
  const Eigen::Vector3d junctionBefore = tree.Points[junction];
  const double turnBefore = ComputeLargestTurn(WalkChain(tree, 0), step);
  FairSkeletonTree(tree, scene.Tester, scene.Diagonal, SkeletonFairingParameters());
  const std::vector<Eigen::Vector3d> path = WalkChain(tree, 0);
  const double turnAfter = ComputeLargestTurn(path, step);
  int outside = 0;
  for (const Eigen::Vector3d& point : tree.Points)
  {
    outside += scene.Tester.IsInside(point) ? 0 : 1;
  }
  std::printf("  largest turn at steps of %.3f: %.1f -> %.1f degrees; tip %.3f from the middle "
              "circle, %d outside\n",
    step, turnBefore, turnAfter, std::abs(path.front().head<2>().norm() - 1.5), outside);
  check.True("the hook turns by more than 45 degrees before the fairing", turnBefore > 45.0);
  // With the cap's own radii the smoothing reaches a few hundredths there and keeps the hook.
  check.True("no turn over 45 degrees once faired at the part's radius", turnAfter <= 45.0);
  check.True("every node stays inside", outside == 0);
  check.True("the junction stays where it was", tree.Points[junction] == junctionBefore);
}

/// A thin part's chain (radii 0.02, as the rings of a tail give) along the middle of the C, its
/// centers alternately 0.06 in and out of the middle circle every 2.5 degrees: the back and forth
/// of the ring centers where a tail leaves the body. Half its radius reaches a hundredth of a
/// spacing; the fairing's shortest reach smooths it anyway.
void TestSkeletonThinPart(testing::Checker& check)
{
  std::printf("FairSkeletonTree (a zigzag of a thin part's centers along a C-shaped prism)\n");
  const FairingScene scene;
  const double step = 0.015 * scene.Diagonal;
  auto makeTree = []
  {
    std::vector<Eigen::Vector3d> points;
    for (double angle = 60.0; angle < 300.0 + 1e-9; angle += 2.5)
    {
      const int k = static_cast<int>(points.size());
      const double offset = angle == 60.0 || angle > 300.0 - 1e-9 ? 0.0 : (k % 2 ? 0.06 : -0.06);
      const double radius = 1.5 + offset;
      points.push_back(
        { radius * std::cos(angle * Pi / 180.0), radius * std::sin(angle * Pi / 180.0), 2.0 });
    }
    return MakeChainTree(points, 0.02);
  };
  SkeletonTree radiiOnly = makeTree();
  const double turnBefore = ComputeLargestTurn(WalkChain(radiiOnly, 0), step);
  SkeletonFairingParameters noFloor;
  noFloor.MinimumReach = 0.0;
  FairSkeletonTree(radiiOnly, scene.Tester, scene.Diagonal, noFloor);
  const double turnRadiiOnly = ComputeLargestTurn(WalkChain(radiiOnly, 0), step);
  SkeletonTree tree = makeTree();
  FairSkeletonTree(tree, scene.Tester, scene.Diagonal, SkeletonFairingParameters());
  const std::vector<Eigen::Vector3d> path = WalkChain(tree, 0);
  const double turnAfter = ComputeLargestTurn(path, step);
  double largestOffAxis = 0.0;
  for (const Eigen::Vector3d& point : path)
  {
    largestOffAxis = std::max(largestOffAxis, std::abs(point.head<2>().norm() - 1.5));
  }
  std::printf("  largest turn at steps of %.3f: %.1f before, %.1f faired at the radii only, %.1f "
              "with the shortest reach; largest distance from the middle circle %.3f\n",
    step, turnBefore, turnRadiiOnly, turnAfter, largestOffAxis);
  check.True("the zigzag turns by more than 45 degrees before the fairing", turnBefore > 45.0);
  check.True(
    "faired at half its radius, the zigzag keeps a turn over 45 degrees", turnRadiiOnly > 45.0);
  check.True("with the shortest reach no turn over 45 degrees", turnAfter <= 45.0);
  check.True(
    "the faired chain follows the middle circle (within 0.03 of r = 1.5)", largestOffAxis < 0.03);
}

/// A link drawn straight across the hole of the C (a chord from 100 to 260 degrees on the middle
/// circle, the way a finger's link runs over the web between two fingers): its middle nodes are
/// outside. The fairing moves that run inside, to one side, and keeps the curve smooth.
void TestSkeletonOutsideRun(testing::Checker& check)
{
  std::printf("FairSkeletonTree (a chain across the hole of a C-shaped prism)\n");
  const FairingScene scene;
  const double step = 0.015 * scene.Diagonal;
  auto makeTree = []
  {
    const Eigen::Vector3d from(
      1.5 * std::cos(100.0 * Pi / 180.0), 1.5 * std::sin(100.0 * Pi / 180.0), 2.0);
    const Eigen::Vector3d to(from.x(), -from.y(), 2.0);
    std::vector<Eigen::Vector3d> points;
    for (int k = 0; k <= 20; ++k)
    {
      points.push_back(from + (to - from) * (k / 20.0));
    }
    return MakeChainTree(points, 0.5);
  };
  auto countOutside = [&scene](const SkeletonTree& tree)
  {
    int outside = 0;
    for (const Eigen::Vector3d& point : tree.Points)
    {
      outside += scene.Tester.IsInside(point) ? 0 : 1;
    }
    return outside;
  };
  SkeletonTree left = makeTree();
  const int outsideBefore = countOutside(left);
  SkeletonFairingParameters noBend;
  noBend.OutsideRunOffsetRadii = 0.0;
  FairSkeletonTree(left, scene.Tester, scene.Diagonal, noBend);
  const int outsideWithout = countOutside(left);
  SkeletonTree tree = makeTree();
  const SkeletonTree original = tree;
  FairSkeletonTree(tree, scene.Tester, scene.Diagonal, SkeletonFairingParameters());
  const int outsideAfter = countOutside(tree);
  const std::vector<Eigen::Vector3d> path = WalkChain(tree, 0);
  const double turn = ComputeLargestTurn(path, step);
  std::printf("  nodes outside: %d before, %d faired without moving the run, %d with it (of %d); "
              "largest turn at steps of %.3f: %.1f degrees\n",
    outsideBefore, outsideWithout, outsideAfter, tree.GetNumberOfNodes(), step, turn);
  check.True("the chord's middle nodes are outside before the fairing", outsideBefore >= 5);
  check.True("without the move the faired chain stays outside", outsideWithout > 0);
  check.True("with it every node is inside", outsideAfter == 0);
  check.True("no turn over 45 degrees", turn <= 45.0);
  check.True("the ends stay where they were",
    path.front() == original.Points.front() && path.back() == original.Points.back());
}

} // namespace

int main(int argc, char* argv[])
{
  (void)argc;
  (void)argv;
  const Timer timer;
  testing::Checker check("TestSkeletonCurveCores");
  TestPrincipalCurve(check);
  TestCentralRings(check);
  TestPrincipalAxes(check);
  TestCentralRingsOnStraightenedCore(check);
  TestTrunkPieces(check);
  TestWindingNumber(check);
  TestMovePointInside(check);
  TestSlidePointInside(check);
  TestSkeletonFairing(check);
  TestSkeletonFolds(check);
  TestSkeletonTipCap(check);
  TestSkeletonThinPart(check);
  TestSkeletonOutsideRun(check);
  std::printf("TestSkeletonCurveCores: %.2f s\n", timer.GetSeconds());
  return check.Result();
}
