// SPDX-License-Identifier: BSD-3-Clause
// Checks of the branch part of the skeleton stage (NodeRings, BranchSkeleton, SkeletonTree) on a
// synthetic segmented capsule, on hand-made Y-shaped configurations and, for FindMainTip, on
// hills of a field over a plane. Returns 0 when every
// check passes, 1 otherwise, and prints the measured values.
//
// The capsule: radius 1, cylinder z in [0, 6], hemispherical caps (z in [-1, 7], length 8),
// vertices slightly jittered so that the rings are not aligned with the mesh. The top 60% of the
// length (z > 2.2) is branch S_1, its feature point PF_1 the top pole; the rest is the core S_0.
// Tolerances are ~1.5-2x the values measured when the test was written.
#include "BranchSkeleton.h"
#include "GeodesicSolver.h"
#include "InsideMesh.h"
#include "MeshSkeletonTestUtilities.h"
#include "NodeRings.h"
#include "SkeletonTree.h"
#include "SyntheticMeshes.h"
#include "TriangleMesh.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <vector>

using namespace meshskeleton;

namespace
{

constexpr double Pi = 3.14159265358979323846;
constexpr double CapsuleRadius = 1.0;
constexpr double CylinderHeight = 6.0;
constexpr double CapsuleLength = CylinderHeight + 2.0 * CapsuleRadius;
constexpr double BranchThreshold = -CapsuleRadius + 0.4 * CapsuleLength; // z = 2.2

/// Deterministic value in [-1, 1] (integer hash, portable across standard libraries).
double Jitter(std::uint32_t a, std::uint32_t b)
{
  std::uint32_t h = a * 0x9E3779B1u ^ (b + 0x7F4A7C15u) * 0x85EBCA77u;
  h ^= h >> 15;
  h *= 0x2C1B3C6Du;
  h ^= h >> 12;
  return (h & 0xFFFFFF) / static_cast<double>(0x7FFFFF) - 1.0;
}

/// A latitude ring of a surface of revolution about the z axis.
struct LatitudeRing
{
  double Z, Radius;
};

/// Closed surface of revolution about the z axis: the latitude `rings` from the bottom pole at
/// z = `bottomZ` to the top pole at z = `topZ`, `numberAround` vertices each (staggered by half a
/// step, jittered by up to 15% of the spacing; rings of radius CapsuleRadius, the cylinder, also
/// by 15% of `heightStep` along z). Vertex 0 is the bottom pole, the last one the top pole.
TriangleMesh MakeRevolution(const std::vector<LatitudeRing>& rings, int numberAround,
  double heightStep, double bottomZ, double topZ)
{
  const double angleStep = 2.0 * Pi / numberAround;
  std::vector<Eigen::Vector3d> points;
  points.emplace_back(0.0, 0.0, bottomZ);
  for (int r = 0; r < static_cast<int>(rings.size()); ++r)
  {
    const bool onCylinder = rings[r].Radius >= CapsuleRadius;
    for (int i = 0; i < numberAround; ++i)
    {
      const double angle =
        angleStep * (i + 0.5 * (r % 2) + 0.15 * Jitter(static_cast<std::uint32_t>(r), i));
      const double z = rings[r].Z + (onCylinder ? 0.15 * heightStep * Jitter(i, r + 1000) : 0.0);
      points.emplace_back(rings[r].Radius * std::cos(angle), rings[r].Radius * std::sin(angle), z);
    }
  }
  points.emplace_back(0.0, 0.0, topZ);
  const int top = static_cast<int>(points.size()) - 1;
  auto id = [&](int ring, int i) { return 1 + ring * numberAround + (i % numberAround); };
  std::vector<std::array<int, 3>> triangles;
  const int numberOfRings = static_cast<int>(rings.size());
  for (int i = 0; i < numberAround; ++i)
  {
    triangles.push_back({ 0, id(0, i + 1), id(0, i) });
    triangles.push_back({ top, id(numberOfRings - 1, i), id(numberOfRings - 1, i + 1) });
  }
  for (int r = 0; r + 1 < numberOfRings; ++r)
  {
    for (int i = 0; i < numberAround; ++i)
    {
      // Ring r + 1 is shifted by +-half a step: pick the diagonal that follows the stagger.
      const int a = id(r, i), b = id(r, i + 1);
      if (r % 2 == 0)
      {
        const int c = id(r + 1, i), d = id(r + 1, i + 1);
        triangles.push_back({ a, b, c });
        triangles.push_back({ b, d, c });
      }
      else
      {
        const int c = id(r + 1, i + 1), d = id(r + 1, i);
        triangles.push_back({ a, c, d });
        triangles.push_back({ a, b, c });
      }
    }
  }
  return TriangleMesh(std::move(points), std::move(triangles));
}

/// The bottom cap's latitude rings, from its pole upwards, and the cylinder's.
std::vector<LatitudeRing> BottomCapAndCylinder(int numberAlongCylinder, int numberPerCap)
{
  std::vector<LatitudeRing> rings;
  for (int j = 1; j < numberPerCap; ++j)
  {
    const double polar = 0.5 * Pi * j / numberPerCap;
    rings.push_back({ -CapsuleRadius * std::cos(polar), CapsuleRadius * std::sin(polar) });
  }
  for (int k = 0; k <= numberAlongCylinder; ++k)
  {
    rings.push_back({ CylinderHeight * k / numberAlongCylinder, CapsuleRadius });
  }
  return rings;
}

/// Closed capsule of axis z: vertex 0 bottom pole, last top pole.
TriangleMesh MakeCapsule(int numberAround, int numberAlongCylinder, int numberPerCap)
{
  std::vector<LatitudeRing> rings = BottomCapAndCylinder(numberAlongCylinder, numberPerCap);
  for (int j = numberPerCap - 1; j >= 1; --j) // top cap, towards the pole
  {
    const double polar = 0.5 * Pi * j / numberPerCap;
    rings.push_back(
      { CylinderHeight + CapsuleRadius * std::cos(polar), CapsuleRadius * std::sin(polar) });
  }
  return MakeRevolution(rings, numberAround, CylinderHeight / numberAlongCylinder, -CapsuleRadius,
    CylinderHeight + CapsuleRadius);
}

constexpr double PocketRadius = 0.5;
constexpr double PocketBottom = CylinderHeight - 2.0; // z = 4

/// The capsule with its top cap replaced by a flat rim and a pocket (an open mouth) of radius
/// PocketRadius down to z = PocketBottom, whose bottom pole is the last vertex.
TriangleMesh MakePocketCapsule(int numberAround, int numberAlongCylinder, int numberPerCap)
{
  std::vector<LatitudeRing> rings = BottomCapAndCylinder(numberAlongCylinder, numberPerCap);
  const double step = CylinderHeight / numberAlongCylinder;
  for (double radius = CapsuleRadius - step; radius > PocketRadius + 0.5 * step; radius -= step)
  {
    rings.push_back({ CylinderHeight, radius }); // the rim, inwards
  }
  for (double z = CylinderHeight; z > PocketBottom + 0.5 * step; z -= step)
  {
    rings.push_back({ z, PocketRadius }); // the pocket's wall, downwards
  }
  for (double radius = PocketRadius; radius > 0.5 * step; radius -= step)
  {
    rings.push_back({ PocketBottom, radius }); // its bottom, towards the pole
  }
  return MakeRevolution(rings, numberAround, step, -CapsuleRadius, PocketBottom);
}

/// Inside the pocket capsule's solid: inside the capsule below the rim, not in the pocket.
bool InsidePocketCapsule(const Eigen::Vector3d& p)
{
  const double r = std::hypot(p.x(), p.y());
  const bool inPocket = r < PocketRadius && p.z() > PocketBottom;
  return p.z() < CylinderHeight && !inPocket &&
    (p - Eigen::Vector3d(0.0, 0.0, std::max(p.z(), 0.0))).norm() < CapsuleRadius;
}

double SignedVolume(const TriangleMesh& mesh)
{
  double volume = 0.0;
  for (const auto& t : mesh.GetTriangles())
  {
    volume += mesh.GetPoint(t[0]).dot(mesh.GetPoint(t[1]).cross(mesh.GetPoint(t[2]))) / 6.0;
  }
  return volume;
}

double AxisDistance(const Eigen::Vector3d& p)
{
  return std::hypot(p.x(), p.y());
}

/// Inside the capsule: distance to the segment z in [0, H] of the axis below the radius.
bool InsideCapsule(const Eigen::Vector3d& p)
{
  const double z = std::clamp(p.z(), 0.0, CylinderHeight);
  return (p - Eigen::Vector3d(0.0, 0.0, z)).norm() < CapsuleRadius;
}

/// Length-weighted mean distance from the axis point (0, 0, c) to the section of the cylinder by
/// the plane z = c + slope x (an ellipse): the exact loop radius of a tilted loop.
double TiltedLoopRadius(double slope)
{
  double weighted = 0.0;
  double length = 0.0;
  for (int k = 0; k < 3600; ++k)
  {
    const double phi = 2.0 * Pi * (k + 0.5) / 3600;
    const double speed = std::sqrt(1.0 + slope * slope * std::sin(phi) * std::sin(phi));
    weighted += speed * std::sqrt(1.0 + slope * slope * std::cos(phi) * std::cos(phi));
    length += speed;
  }
  return CapsuleRadius * weighted / length;
}

/// `loopTop`: highest z of the loop vertices (sp_min is reached there); `loopRadius`: exact
/// mean radius of the loop curve.
void TestCapsuleBranch(testing::Checker& check, const char* name, const TriangleMesh& mesh,
  const std::vector<int>& segmentIds, int tip, double loopTop, double loopRadius,
  GeodesicMethod method, NodeRingMethod ringMethod)
{
  const bool contours = ringMethod != NodeRingMethod::VertexBands;
  std::printf("-- %s branch, %s geodesics, %s\n", name, GetGeodesicMethodName(method),
    ringMethod == NodeRingMethod::IsoContours     ? "iso-contours"
      : ringMethod == NodeRingMethod::VertexBands ? "paper vertex bands"
                                                  : "loop-blended contours");
  NodeRingParameters options;
  options.Geodesic = method;
  options.Method = ringMethod;
  const std::vector<int> loop = ComputeBranchLoopVertices(mesh, segmentIds, 1);
  const BranchRings rings = ComputeNodeRings(mesh, segmentIds, 1, tip, loop, options);
  check.Measured("node rings valid", rings.Success, rings.Success ? 1 : 0, 1);
  if (!rings.Success)
  {
    std::printf("   error: %s\n", rings.Error.c_str());
    return;
  }
  if (!rings.Warning.empty())
  {
    std::printf("   warning: %s\n", rings.Warning.c_str());
  }
  // Dijkstra over-estimates by its metrication error (6% measured on this mesh).
  const double expectedLoopDistance = 0.5 * Pi * CapsuleRadius + CylinderHeight - loopTop;
  const double distanceTolerance = method == GeodesicMethod::Dijkstra ? 0.10 : 0.02;
  check.Measured("sp_min / exact pole-to-loop distance - 1",
    std::abs(rings.MinimumLoopDistance / expectedLoopDistance - 1.0) <= distanceTolerance,
    rings.MinimumLoopDistance / expectedLoopDistance - 1.0, distanceTolerance);
  std::printf("   sp_min %.4f sp_max %.4f (exact ~%.4f), loop vertices %d\n",
    rings.MinimumLoopDistance, rings.MaximumLoopDistance, expectedLoopDistance,
    rings.NumberOfLoopVertices);
  // The loop curve zigzags between the vertex rows: its centroid is off by a fraction of an
  // edge length when the loop is tilted (0.014 measured).
  check.Measured("loop center distance to the axis", AxisDistance(rings.LoopCenter) <= 0.025,
    AxisDistance(rings.LoopCenter), 0.025);
  check.Measured("loop radius - exact loop radius", std::abs(rings.LoopRadius - loopRadius) <= 0.02,
    rings.LoopRadius - loopRadius, 0.02);

  int validRings = 0;
  int splitRings = 0;
  int openRings = 0;
  double maximumRadiusError = 0.0;
  int cylinderRings = 0;
  for (const NodeRing& ring : rings.Rings)
  {
    if (!ring.Valid)
    {
      continue;
    }
    ++validRings;
    splitRings += ring.NumberOfPieces > 1 ? 1 : 0;
    openRings += (contours && !ring.Closed) ? 1 : 0;
    // Rings entirely on the cylinder: sp beyond the cap (pi r / 2) by a margin.
    if (ring.LowerLevel > 0.5 * Pi * CapsuleRadius + 0.3)
    {
      ++cylinderRings;
      // Blended rings turn from the cylinder's cross-section into the loop's (tilted) shape:
      // their radii lie between the two.
      const double lowest = ringMethod == NodeRingMethod::LoopBlendedContours
        ? std::min(CapsuleRadius, loopRadius)
        : CapsuleRadius;
      const double highest = ringMethod == NodeRingMethod::LoopBlendedContours
        ? std::max(CapsuleRadius, loopRadius)
        : CapsuleRadius;
      maximumRadiusError = std::max(
        maximumRadiusError, std::max({ ring.Radius - highest, lowest - ring.Radius, 0.0 }));
    }
  }
  std::printf("   valid rings %d of %d, split %d, open %d, rings on the cylinder %d\n", validRings,
    static_cast<int>(rings.Rings.size()), splitRings, openRings, cylinderRings);

  BranchSkeletonParameters skeletonOptions;
  const BranchPolyline branch = BuildBranchSkeleton(mesh, rings, skeletonOptions);
  check.Measured("branch polyline has points", branch.Success && branch.Points.size() >= 2,
    static_cast<double>(branch.Points.size()), 2);
  if (!branch.Success || branch.Points.size() < 2)
  {
    return;
  }
  double meanAxisDistance = 0.0;
  double maximumAxisDistance = 0.0;
  for (const auto& p : branch.Points)
  {
    meanAxisDistance += AxisDistance(p);
    maximumAxisDistance = std::max(maximumAxisDistance, AxisDistance(p));
  }
  meanAxisDistance /= branch.Points.size();
  std::printf("   polyline points %d, dropped (backtracking) %d, invalid %d, length %.4f, "
              "max axis distance %.4g, direction agreement %.6f\n",
    static_cast<int>(branch.Points.size()), branch.NumberOfBacktrackingRings,
    branch.NumberOfInvalidRings, branch.ComputeLength(), maximumAxisDistance,
    branch.DirectionAgreement);
  // The paper's bands are ill-conditioned (see NodeRings.h): measured, not required.
  if (contours)
  {
    check.Measured("mean distance of the polyline to the axis",
      meanAxisDistance <= 0.02 * CapsuleLength, meanAxisDistance, 0.02 * CapsuleLength);
  }
  else
  {
    std::printf("   vertex bands: mean distance of the polyline to the axis %.4g (%.3g%% of the "
                "length)\n",
      meanAxisDistance, 100.0 * meanAxisDistance / CapsuleLength);
  }
  check.Measured("agreement with the PF -> loop direction hint", branch.DirectionAgreement >= 0.99,
    branch.DirectionAgreement, 0.99);

  // Ordered tip -> loop: z decreases, last point is the loop center.
  int increases = 0;
  for (std::size_t i = 1; i < branch.Points.size(); ++i)
  {
    increases += branch.Points[i].z() > branch.Points[i - 1].z() + 1e-9 ? 1 : 0;
  }
  check.Measured("steps going back towards the tip (z increasing)", increases == 0, increases, 0);
  check.Measured("last point is the loop center",
    (branch.Points.back() - rings.LoopCenter).norm() < 1e-12,
    (branch.Points.back() - rings.LoopCenter).norm(), 1e-12);
  // Starts at the first ring, not at the surface.
  const double tipGap = (branch.Points.front() - mesh.GetPoint(tip)).norm();
  const int firstRing = branch.RingIndices.front();
  check.Measured("first point is the first kept ring center",
    firstRing >= 0 && (branch.Points.front() - rings.Rings[firstRing].Center).norm() < 1e-12,
    firstRing, 0);
  check.Measured("gap between the first point and PF_1", tipGap > 1e-3 * CapsuleLength, tipGap,
    1e-3 * CapsuleLength);

  // The last stretch, from the last ring center to the loop center: iso-contours of sp stop at
  // sp_min, short of a tilted loop by up to (sp_max - sp_min) / 2 along the axis; the blended
  // field's levels reach the loop, one level spacing before it.
  const double lastStretch =
    (branch.Points.back() - branch.Points[branch.Points.size() - 2]).norm();
  std::printf("   last ring center to loop center %.4f (ring spacing %.4f)\n", lastStretch,
    rings.RingSpacing);
  if (ringMethod == NodeRingMethod::LoopBlendedContours)
  {
    check.Measured("blended rings reach the loop: last stretch in ring spacings",
      lastStretch <= 2.0 * rings.RingSpacing, lastStretch / rings.RingSpacing, 2.0);
  }

  if (contours)
  {
    check.Measured("valid iso-contour rings", validRings == options.NumberOfNodeRings, validRings,
      options.NumberOfNodeRings);
    check.Measured(
      "contours split or open", splitRings == 0 && openRings == 0, splitRings + openRings, 0);
    check.Measured("max |ring radius - capsule radius| on the cylinder",
      cylinderRings > 0 && maximumRadiusError <= 0.03, maximumRadiusError, 0.03);
  }
  else
  {
    check.Measured("non-empty paper vertex bands", validRings >= 1, validRings, 1);
    // Exactly the paper's sets: |H_t| = #{v : sp_min t / m <= sp(v) <= sp_max t / m}.
    int mismatches = 0;
    const int m = options.NumberOfNodeRings;
    for (int t = 1; t <= m; ++t)
    {
      int count = 0;
      for (double d : rings.BranchDistances)
      {
        count += (d >= rings.MinimumLoopDistance * t / m && d <= rings.MaximumLoopDistance * t / m);
      }
      mismatches += count != rings.Rings[t - 1].NumberOfPoints ? 1 : 0;
    }
    check.Measured(
      "vertex bands equal the paper's H_t (brute force)", mismatches == 0, mismatches, 0);
    std::printf(
      "   vertex bands: max |radius - capsule radius| on the cylinder %.4g\n", maximumRadiusError);
  }
}

SkeletonCurve StraightCurve(const Eigen::Vector3d& from, const Eigen::Vector3d& to,
  int numberOfPoints, double radius, int segmentId)
{
  SkeletonCurve curve;
  curve.SegmentId = segmentId;
  for (int i = 0; i < numberOfPoints; ++i)
  {
    const double s = static_cast<double>(i) / (numberOfPoints - 1);
    curve.Points.push_back((1.0 - s) * from + s * to);
    curve.Radii.push_back(radius);
  }
  return curve;
}

void PrintStatistics(const char* name, const SkeletonTreeStatistics& s)
{
  std::printf("   %s: nodes %d edges %d ends %d junctions %d components %d cycles %d "
              "near-coincident %d length %.4f\n",
    name, s.NumberOfNodes, s.NumberOfEdges, s.NumberOfEnds, s.NumberOfJunctions,
    s.NumberOfComponents, s.NumberOfCycles, s.NumberOfNearCoincidentPairs, s.TotalLength);
}

/// Largest turning angle (degrees) at the degree-2 nodes of a tree.
double MaximumTurningAngle(const SkeletonTree& tree)
{
  std::vector<std::vector<int>> neighbors(tree.Points.size());
  for (const auto& edge : tree.Edges)
  {
    neighbors[edge[0]].push_back(edge[1]);
    neighbors[edge[1]].push_back(edge[0]);
  }
  double maximum = 0.0;
  for (int v = 0; v < tree.GetNumberOfNodes(); ++v)
  {
    if (neighbors[v].size() == 2)
    {
      const Eigen::Vector3d in = (tree.Points[v] - tree.Points[neighbors[v][0]]).normalized();
      const Eigen::Vector3d out = (tree.Points[neighbors[v][1]] - tree.Points[v]).normalized();
      maximum = std::max(maximum, std::acos(std::clamp(in.dot(out), -1.0, 1.0)) * 180.0 / Pi);
    }
  }
  return maximum;
}

void TestTrees(testing::Checker& check)
{
  std::printf("-- skeleton trees\n");
  // Y: three branches at 120 degrees ending one unit from the core center.
  {
    std::vector<SkeletonCurve> branches;
    for (int b = 0; b < 3; ++b)
    {
      const double angle = Pi / 2.0 + 2.0 * Pi * b / 3.0;
      const Eigen::Vector3d direction(std::cos(angle), std::sin(angle), 0.0);
      branches.push_back(StraightCurve(4.0 * direction, direction, 7, 0.5, b + 1));
    }
    SkeletonCurve core;
    core.Points.push_back(Eigen::Vector3d::Zero());
    core.Radii.push_back(0.6);
    const SkeletonTree tree = JoinSkeleton(branches, core);
    const SkeletonTreeStatistics s = ComputeSkeletonTreeStatistics(tree);
    PrintStatistics("Y with core center", s);
    check.Measured("Y: components", s.NumberOfComponents == 1, s.NumberOfComponents, 1);
    check.Measured("Y: ends", s.NumberOfEnds == 3, s.NumberOfEnds, 3);
    check.Measured("Y: junctions", s.NumberOfJunctions == 1, s.NumberOfJunctions, 1);
    check.Measured("Y: cycles", s.NumberOfCycles == 0, s.NumberOfCycles, 0);
    int junctionType = 0;
    for (int v = 0; v < tree.GetNumberOfNodes(); ++v)
    {
      junctionType += tree.NodeTypes[v] == SkeletonNodeJunction ? 1 : 0;
    }
    check.Measured("Y: NodeType 2 on the core center only",
      junctionType == 1 && tree.NodeTypes[0] == SkeletonNodeJunction, junctionType, 1);

    SkeletonSamples samples = ResampleSkeletonTree(tree, 0.1);
    double maximumGap = 0.0; // farthest sample from its successor along the same edge
    for (std::size_t i = 1; i < samples.Points.size(); ++i)
    {
      if (samples.EdgeIndices[i] >= 0 && samples.EdgeIndices[i] == samples.EdgeIndices[i - 1])
      {
        maximumGap = std::max(maximumGap, (samples.Points[i] - samples.Points[i - 1]).norm());
      }
    }
    std::printf("   resampled at 0.1: %d samples\n", static_cast<int>(samples.Points.size()));
    check.Measured("resampling: samples >= length / spacing, max gap",
      samples.Points.size() >= s.TotalLength / 0.1 && maximumGap <= 0.1 + 1e-12, maximumGap, 0.1);
  }
  // Core curve with three branches: one in the middle, one near the end of the core (spur to
  // prune), one with a duplicated point and an offset loop center. The far core end runs 2.9
  // (3.6 radii, more than SpurRadiusFraction = 3) past its junction: a part of the shape, kept.
  {
    const SkeletonCurve core = StraightCurve({ -4, 0, 0 }, { 3, 0, 0 }, 8, 0.8, 0);
    std::vector<SkeletonCurve> branches;
    branches.push_back(StraightCurve({ 0.3, 0, 5 }, { 0.3, 0, 1.2 }, 6, 0.5, 1));
    branches.push_back(StraightCurve({ 2.7, 0, 4 }, { 2.7, 0, 1.0 }, 6, 0.5, 2));
    SkeletonCurve third = StraightCurve({ -1.1, 0, -4 }, { -1.1, 0.2, -1.0 }, 6, 0.5, 3);
    third.Points.insert(third.Points.begin() + 3, third.Points[3] + Eigen::Vector3d(1e-4, 0, 0));
    third.Radii.insert(third.Radii.begin() + 3, 0.5);
    branches.push_back(third);
    const SkeletonTree tree = JoinSkeleton(branches, core);
    const SkeletonTreeStatistics s = ComputeSkeletonTreeStatistics(tree);
    PrintStatistics("core curve + 3 branches", s);
    check.Measured("core curve: one component, no cycle", s.IsTree(),
      s.NumberOfComponents + s.NumberOfCycles, 1);
    check.Measured("core curve: ends (3 tips + far core end, spur pruned)", s.NumberOfEnds == 4,
      s.NumberOfEnds, 4);
    check.Measured("core curve: junctions", s.NumberOfJunctions == 2, s.NumberOfJunctions, 2);
    check.Measured("core curve: near-coincident nodes left", s.NumberOfNearCoincidentPairs == 0,
      s.NumberOfNearCoincidentPairs, 0);
    double maximumX = -1e9;
    for (int v = 0; v < tree.GetNumberOfNodes(); ++v)
    {
      if (tree.SegmentIds[v] == 0)
      {
        maximumX = std::max(maximumX, tree.Points[v].x());
      }
    }
    check.Measured(
      "core spur beyond the last branch pruned (max core x)", maximumX < 2.75, maximumX, 2.75);
  }
  // The core running 2.5 radii past its only branch (TOSCA wolf's neck with the flipping core)
  // is a spur; 5 radii on the other side is a part of the shape.
  {
    const SkeletonCurve core = StraightCurve({ -3, 0, 0 }, { 3, 0, 0 }, 13, 0.8, 0);
    const std::vector<SkeletonCurve> branches{ StraightCurve(
      { 1.0, 0, 5 }, { 1.0, 0, 1.2 }, 6, 0.5, 1) };
    const SkeletonTree tree = JoinSkeleton(branches, core);
    const SkeletonTreeStatistics s = ComputeSkeletonTreeStatistics(tree);
    double minimumX = 1e9, maximumX = -1e9;
    for (int v = 0; v < tree.GetNumberOfNodes(); ++v)
    {
      if (tree.SegmentIds[v] == 0)
      {
        minimumX = std::min(minimumX, tree.Points[v].x());
        maximumX = std::max(maximumX, tree.Points[v].x());
      }
    }
    std::printf("   core past its branch: core x in [%.2f, %.2f], %d ends\n", minimumX, maximumX,
      s.NumberOfEnds);
    check.Measured("2.5 radii of core past the branch pruned, 5 radii kept (ends)",
      s.IsTree() && s.NumberOfEnds == 2 && maximumX < 1.0 + 1e-9 && minimumX < -2.9, s.NumberOfEnds,
      2);
  }
  // A branch meeting the core obliquely: junction smoothing spreads the kink.
  {
    const SkeletonCurve core = StraightCurve({ -3, 0, 0 }, { 3, 0, 0 }, 7, 0.8, 0);
    const std::vector<SkeletonCurve> branches{ StraightCurve(
      { -2.0, 0, -4.0 }, { -0.5, 0, -1.0 }, 7, 0.5, 1) };
    SkeletonTreeParameters unsmoothed;
    unsmoothed.JunctionSmoothingIterations = 0;
    const double before = MaximumTurningAngle(JoinSkeleton(branches, core, unsmoothed));
    const SkeletonTree tree = JoinSkeleton(branches, core);
    const double after = MaximumTurningAngle(tree);
    std::printf("   oblique branch: max turning angle %.2f deg unsmoothed, %.2f deg smoothed\n",
      before, after);
    check.Measured("junction smoothing lowers the max turning angle (deg)",
      after < 0.75 * before && ComputeSkeletonTreeStatistics(tree).IsTree(), after, 0.75 * before);
  }
  // A branch whose loop lies beyond the end of the core's curve (a tail): the curve goes on to
  // the loop center's projection, at most MaximumCoreExtensionRadiusFraction radii.
  {
    const SkeletonCurve core = StraightCurve({ -3, 0, 0 }, { 1, 0, 0 }, 9, 0.8, 0);
    auto coreReach = [&core](const std::vector<SkeletonCurve>& branches, double fraction)
    {
      SkeletonTreeParameters options;
      options.MaximumCoreExtensionRadiusFraction = fraction;
      const SkeletonTree tree = JoinSkeleton(branches, core, options);
      double reach = -1e9;
      for (int v = 0; v < tree.GetNumberOfNodes(); ++v)
      {
        if (tree.SegmentIds[v] == 0)
        {
          reach = std::max(reach, tree.Points[v].x());
        }
      }
      return std::make_pair(reach, ComputeSkeletonTreeStatistics(tree).IsTree());
    };
    const std::vector<SkeletonCurve> near{ StraightCurve(
      { 5, 0, 0.2 }, { 2, 0, 0.2 }, 13, 0.3, 1) };
    const std::vector<SkeletonCurve> far{ StraightCurve({ 7, 0, 0.2 }, { 4, 0, 0.2 }, 13, 0.3, 1) };
    const auto [nearReach, nearTree] = coreReach(near, 2.0);
    const auto [farReach, farTree] = coreReach(far, 2.0);
    const auto [unextended, unextendedTree] = coreReach(near, 0.0);
    std::printf("   core end at x = 1, loop center at x = 2 (4): the core reaches x = %.3f (%.3f); "
                "%.3f without extension\n",
      nearReach, farReach, unextended);
    check.Measured("core curve carried on to a loop beyond it",
      nearTree && std::abs(nearReach - 2.0) < 1e-9, nearReach, 2.0);
    check.Measured("core extension capped at 2 end radii",
      farTree && std::abs(farReach - (1.0 + 2.0 * 0.8)) < 1e-9, farReach, 1.0 + 2.0 * 0.8);
    check.Measured("MaximumCoreExtensionRadiusFraction 0 attaches at the end",
      unextendedTree && std::abs(unextended - 1.0) < 1e-9, unextended, 1.0);
  }
  // A loop center 12 ring spacings above the core, the branch arriving at 45 degrees: smoothing
  // rounds the corner at the loop center and leaves the branch where it is: 0.46 spacings at most
  // (smoothing the link as one edge dragged the loop center 1.6 spacings towards the junction,
  // more the longer the link).
  {
    const SkeletonCurve core = StraightCurve({ -3, 0, 0 }, { 3, 0, 0 }, 7, 0.8, 0);
    const std::vector<SkeletonCurve> branches{ StraightCurve(
      { -4.0, 0, 10.0 }, { 0.0, 0, 6.0 }, 12, 0.5, 1) };
    const double spacing = (branches[0].Points[1] - branches[0].Points[0]).norm();
    const SkeletonTree tree = JoinSkeleton(branches, core);
    double shift = 0.0; // farthest branch point from the nearest node of the tree
    for (const Eigen::Vector3d& point : branches[0].Points)
    {
      double nearest = 1e300;
      for (const Eigen::Vector3d& node : tree.Points)
      {
        nearest = std::min(nearest, (node - point).norm());
      }
      shift = std::max(shift, nearest);
    }
    const SkeletonTreeStatistics s = ComputeSkeletonTreeStatistics(tree);
    std::printf("   long link: branch points at most %.3f from the tree (ring spacing %.3f), "
                "max turning angle %.2f deg, %d nodes\n",
      shift, spacing, MaximumTurningAngle(tree), s.NumberOfNodes);
    check.Measured("a long link's smoothing keeps the branch in place (max shift)",
      s.IsTree() && shift < 0.75 * spacing, shift, 0.75 * spacing);
    check.Measured("a long link's corner is rounded (max turning, deg)",
      MaximumTurningAngle(tree) < 30.0, MaximumTurningAngle(tree), 30.0);
  }
}

/// A cone of the field over the plane: height `peak` at `center`, falling to 0 at `radius`.
struct Hill
{
  Eigen::Vector3d Center;
  double Radius, Peak;
  double At(const Eigen::Vector3d& p) const
  {
    return Peak * std::max(0.0, 1.0 - (p - Center).norm() / Radius);
  }
};

/// FindMainTip on a field made of a low base cone (so that the low superlevel sets are one
/// piece) and hills standing on it: which hill's top it returns, by vertex id.
void TestMainTip(testing::Checker& check)
{
  std::printf("-- main tip of a field with hills\n");
  const TriangleMesh plane = synthetic::MakeIrregularPlane(80, 80, 0.2, 7u);
  const std::vector<double> areas = plane.ComputeVertexAreas();
  const Hill base{ { 0.5, 0.5, 0.0 }, 0.75, 0.3 };
  // A broad hill, a narrow spike higher than it (a snout beside a skull: the spike's part past
  // the fork has a few percent of the hill's area), and a second broad hill nearly as large.
  const Hill broad{ { 0.3, 0.35, 0.0 }, 0.2, 1.0 };
  const Hill spike{ { 0.75, 0.3, 0.0 }, 0.05, 1.2 };
  const Hill twin{ { 0.5, 0.75, 0.0 }, 0.18, 0.95 };
  auto makeField = [&](const std::vector<Hill>& hills)
  {
    std::vector<double> field(plane.GetNumberOfVertices());
    for (int v = 0; v < plane.GetNumberOfVertices(); ++v)
    {
      field[v] = base.At(plane.GetPoint(v));
      for (const Hill& hill : hills)
      {
        field[v] = std::max(field[v], base.At(plane.GetPoint(v)) + hill.At(plane.GetPoint(v)));
      }
    }
    return field;
  };
  // The top of `hill`: the vertex of largest field within its radius.
  auto topOf = [&](const std::vector<double>& field, const Hill& hill)
  {
    int top = -1;
    for (int v = 0; v < plane.GetNumberOfVertices(); ++v)
    {
      if ((plane.GetPoint(v) - hill.Center).norm() < hill.Radius &&
        (top < 0 || field[v] > field[top]))
      {
        top = v;
      }
    }
    return top;
  };
  const int levels = NodeRingParameters().NumberOfMainTipLevels;
  // Measured and expected are vertex ids.
  auto ExpectVertex = [&check](int found, int expected, const char* what)
  { check.Measured(what, found == expected, found, expected); };
  const std::vector<double> two = makeField({ broad, spike });
  const int broadTop = topOf(two, broad);
  const int spikeTop = topOf(two, spike);
  check.Measured("the spike is the field's maximum", two[spikeTop] > two[broadTop], two[spikeTop],
    two[broadTop]);
  ExpectVertex(FindMainTip(plane, two, areas, levels), broadTop,
    "no preferred vertex: the top of the larger part, not the maximum");
  ExpectVertex(FindMainTip(plane, two, areas, levels, spikeTop), broadTop,
    "preferred vertex on a small spike: the broad hill's top instead");
  ExpectVertex(FindMainTip(plane, two, areas, levels, broadTop), broadTop,
    "preferred vertex on the broad hill: kept");
  // The preferred vertex need not be its part's maximum: a vertex on the hill's flank stays.
  int flank = -1;
  for (int v = 0; v < plane.GetNumberOfVertices(); ++v)
  {
    const double d = (plane.GetPoint(v) - broad.Center).norm();
    if (d > 0.4 * broad.Radius && d < 0.6 * broad.Radius)
    {
      flank = v;
      break;
    }
  }
  ExpectVertex(flank >= 0 ? FindMainTip(plane, two, areas, levels, flank) : -2, flank,
    "preferred vertex on the hill's flank: kept");
  // Two hills of a size: the preferred one is kept even though the other is larger and higher.
  const std::vector<double> twins = makeField({ broad, twin });
  const int twinTop = topOf(twins, twin);
  ExpectVertex(FindMainTip(plane, twins, areas, levels, twinTop), twinTop,
    "preferred vertex on the smaller of two hills of a size: kept");
  ExpectVertex(FindMainTip(plane, twins, areas, levels, twinTop, 0.95), topOf(twins, broad),
    "the same with a fraction of 0.95 (radii 0.18 and 0.2): the larger hill");
  std::vector<double> unreachable(plane.GetNumberOfVertices(), std::nan(""));
  ExpectVertex(FindMainTip(plane, unreachable, areas, levels, 0), -1, "no reachable vertex: -1");
}
} // namespace

int main()
{
  testing::Checker check("TestBranchSkeleton");
  TestMainTip(check);
  const TriangleMesh mesh = MakeCapsule(40, 40, 10);
  std::printf("capsule: %d vertices, %d triangles, signed volume %.4f (exact %.4f)\n",
    mesh.GetNumberOfVertices(), mesh.GetNumberOfTriangles(), SignedVolume(mesh),
    Pi * CapsuleRadius * CapsuleRadius * (CylinderHeight + 4.0 / 3.0 * CapsuleRadius));
  check.Measured("capsule is oriented outwards", SignedVolume(mesh) > 0.0, SignedVolume(mesh), 0.0);

  std::vector<int> segmentIds(mesh.GetNumberOfVertices(), 0);
  for (int v = 0; v < mesh.GetNumberOfVertices(); ++v)
  {
    segmentIds[v] = mesh.GetPoint(v).z() > BranchThreshold ? 1 : 0;
  }
  const int tip = mesh.GetNumberOfVertices() - 1; // top pole, PF_1

  // A second segmentation whose loop is tilted (plane z = 2.2 + 0.5 x): sp_max - sp_min ~ 1.
  std::vector<int> tiltedIds(mesh.GetNumberOfVertices(), 0);
  double loopTop = -1e9;
  double tiltedLoopTop = -1e9;
  for (int v = 0; v < mesh.GetNumberOfVertices(); ++v)
  {
    const Eigen::Vector3d& p = mesh.GetPoint(v);
    tiltedIds[v] = p.z() > BranchThreshold + 0.5 * p.x() ? 1 : 0;
  }
  for (int v : ComputeBranchLoopVertices(mesh, segmentIds, 1))
  {
    loopTop = std::max(loopTop, mesh.GetPoint(v).z());
  }
  for (int v : ComputeBranchLoopVertices(mesh, tiltedIds, 1))
  {
    tiltedLoopTop = std::max(tiltedLoopTop, mesh.GetPoint(v).z());
  }

  for (GeodesicMethod method :
    { GeodesicMethod::Dijkstra, GeodesicMethod::Heat, GeodesicMethod::Exact })
  {
    TestCapsuleBranch(check, "capsule", mesh, segmentIds, tip, loopTop, CapsuleRadius, method,
      NodeRingMethod::IsoContours);
  }
  TestCapsuleBranch(check, "capsule", mesh, segmentIds, tip, loopTop, CapsuleRadius,
    GeodesicMethod::Heat, NodeRingMethod::VertexBands);
  TestCapsuleBranch(check, "tilted-loop", mesh, tiltedIds, tip, tiltedLoopTop,
    TiltedLoopRadius(0.5), GeodesicMethod::Heat, NodeRingMethod::IsoContours);
  TestCapsuleBranch(check, "tilted-loop", mesh, tiltedIds, tip, tiltedLoopTop,
    TiltedLoopRadius(0.5), GeodesicMethod::Heat, NodeRingMethod::VertexBands);
  for (GeodesicMethod method : { GeodesicMethod::Dijkstra, GeodesicMethod::Heat })
  {
    TestCapsuleBranch(check, "capsule", mesh, segmentIds, tip, loopTop, CapsuleRadius, method,
      NodeRingMethod::LoopBlendedContours);
    TestCapsuleBranch(check, "tilted-loop", mesh, tiltedIds, tip, tiltedLoopTop,
      TiltedLoopRadius(0.5), method, NodeRingMethod::LoopBlendedContours);
  }

  // Cross-section re-centring: points off the axis of the cylinder part, on a polyline tilted
  // by about 20 degrees, move to the centers of its (elliptic) sections, i.e. onto the axis.
  {
    std::vector<Eigen::Vector3d> points;
    std::vector<double> radii;
    for (int k = 0; k <= 6; ++k)
    {
      const double z = 0.8 + 0.2 * k;
      points.emplace_back((0.3 - 0.35 * (z - 0.8)) * CapsuleRadius, 0.0, z);
      radii.push_back(CapsuleRadius);
    }
    const std::vector<Eigen::Vector3d> before = points;
    const int moved = RecenterOnCrossSections(mesh, points, radii);
    check.Measured("re-centring moves the 5 interior points", moved == 5, moved, 5);
    double worst = 0.0;
    for (std::size_t k = 1; k + 1 < points.size(); ++k)
    {
      worst = std::max(worst, AxisDistance(points[k]) / CapsuleRadius);
    }
    std::printf("re-centring: worst distance to the axis %.4f radii (before %.4f)\n", worst,
      AxisDistance(before[1]) / CapsuleRadius);
    check.Measured("re-centered points lie on the axis (radii)", worst < 0.03, worst, 0.03);
    check.True("re-centring keeps both ends",
      points.front() == before.front() && points.back() == before.back());
    // A point whose neighborhood holds no closed section (beyond the mesh) stays.
    std::vector<Eigen::Vector3d> away{ { 10, 0, 1 }, { 10, 0, 1.2 }, { 10, 0, 1.4 } };
    std::vector<double> awayRadii(3, CapsuleRadius);
    check.True("a point away from the mesh stays",
      RecenterOnCrossSections(mesh, away, awayRadii) == 0 && away[1].x() == 10.0);
  }

  // Validation with the direction hint: a ring center moved back towards the tip is dropped.
  {
    std::printf("-- backtracking ring center\n");
    BranchRings rings = ComputeNodeRings(mesh, segmentIds, 1, tip, {}, NodeRingParameters());
    rings.Rings[12].Center = rings.Rings[3].Center;
    const BranchPolyline branch = BuildBranchSkeleton(mesh, rings);
    check.Measured("centers dropped as backtracking", branch.NumberOfBacktrackingRings == 1,
      branch.NumberOfBacktrackingRings, 1);
  }

  // A branch of the tip vertex alone has no triangle of its own: it is kept as its connecting
  // ring's center, next to the tip, with a warning, instead of failing (a cube's corners).
  {
    std::printf("-- branch too thin for rings\n");
    std::vector<int> tipOnly(mesh.GetNumberOfVertices(), 0);
    tipOnly[tip] = 1;
    const BranchRings rings = ComputeNodeRings(mesh, tipOnly, 1, tip, {}, NodeRingParameters());
    const BranchPolyline branch = BuildBranchSkeleton(mesh, rings);
    const double fromTip = branch.Points.empty()
      ? std::numeric_limits<double>::infinity()
      : (branch.Points.front() - mesh.GetPoint(tip)).norm();
    std::printf("   rings %s (%s), %zu points, %.4f from the tip\n",
      rings.Success ? "kept" : "failed", rings.Warning.c_str(), branch.Points.size(), fromTip);
    check.True("a thin branch's rings succeed with a warning",
      rings.Success && rings.Rings.empty() && !rings.Warning.empty());
    check.Measured("a thin branch is one point within 0.2 radii of its tip",
      branch.Success && branch.Points.size() == 1 && fromTip < 0.2 * CapsuleRadius, fromTip,
      0.2 * CapsuleRadius);
  }

  // A hairpin: ten centers out along x, then the way back 0.3 above. The first step back turns
  // against the last one by half a radius and the next continues from it: both are kept, where a
  // drop-only rule lost every center after the turn (a limb folded by 150 degrees).
  {
    std::printf("-- hairpin of ring centers\n");
    BranchRings rings = ComputeNodeRings(mesh, segmentIds, 1, tip, {}, NodeRingParameters());
    rings.Rings.resize(20);
    for (int t = 0; t < 20; ++t)
    {
      NodeRing& ring = rings.Rings[t];
      ring.Center =
        t < 10 ? Eigen::Vector3d(0.1 * t, 0, 0) : Eigen::Vector3d(0.8 - 0.1 * (t - 10), 0.3, 0.0);
      ring.Radius = 0.2;
      ring.Level = 0.1 * (t + 1);
      ring.Valid = true;
    }
    rings.LoopCenter = Eigen::Vector3d(-0.3, 0.3, 0.0);
    BranchSkeletonParameters options;
    options.RecenterOnCrossSections = false;
    options.NumberOfSmoothingIterations = 0;
    const BranchPolyline branch = BuildBranchSkeleton(mesh, rings, options);
    std::printf("   kept %zu of 20 centers and the loop center, dropped %d\n",
      branch.Points.size() - 1, branch.NumberOfBacktrackingRings);
    check.Measured("every center of the hairpin kept",
      branch.NumberOfBacktrackingRings == 0 && branch.Points.size() == 21,
      branch.NumberOfBacktrackingRings, 0);
    BranchRings spiked = rings;
    rings.Rings[15].Center = Eigen::Vector3d(0.9, 0.3, 0.0); // one center off the way back
    const BranchPolyline noisy = BuildBranchSkeleton(mesh, rings, options);
    check.Measured("a single center off the way back is still dropped",
      noisy.NumberOfBacktrackingRings == 1 && noisy.Points.size() == 20,
      noisy.NumberOfBacktrackingRings, 1);
    // A spike on the way out, 2.5 radii aside: its step in is no turn back, so it is kept, and
    // the next center, dropped, comes back with the one after it; the spike test removes it.
    spiked.Rings[5].Center = Eigen::Vector3d(0.5, -0.5, 0.0);
    const BranchPolyline spike = BuildBranchSkeleton(mesh, spiked, options);
    double farthest = 0.0;
    for (std::size_t i = 0; i + 1 < spike.Points.size(); ++i)
    {
      farthest = std::max(farthest, -spike.Points[i].y());
    }
    check.Measured("a spike kept by the step test is removed",
      spike.NumberOfBacktrackingRings == 1 && spike.Points.size() == 20 && farthest < 1e-12,
      farthest, 0.0);
  }

  // Whole capsule: branch + core center -> a path inside the capsule.
  {
    std::printf("-- capsule tree\n");
    const BranchRings rings = ComputeNodeRings(mesh, segmentIds, 1, tip, {}, NodeRingParameters());
    const BranchPolyline branch = BuildBranchSkeleton(mesh, rings);
    SkeletonCurve branchCurve;
    branchCurve.Points = branch.Points;
    branchCurve.Radii = branch.Radii;
    branchCurve.SegmentId = 1;
    SkeletonCurve core;
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    int count = 0;
    for (int v = 0; v < mesh.GetNumberOfVertices(); ++v)
    {
      if (segmentIds[v] == 0)
      {
        sum += mesh.GetPoint(v);
        ++count;
      }
    }
    core.Points.push_back(sum / count);
    const SkeletonTree tree = JoinSkeleton({ branchCurve }, core);
    const SkeletonTreeStatistics s = ComputeSkeletonTreeStatistics(tree);
    PrintStatistics("capsule", s);
    check.Measured("capsule tree: a path (1 component, 2 ends, 0 junctions)",
      s.IsTree() && s.NumberOfEnds == 2 && s.NumberOfJunctions == 0, s.NumberOfEnds, 2);
    // Nothing merged away: ring centers are ~0.2 radius apart, well beyond the merge distance.
    // The link to the core center gains at most JunctionSmoothingNeighborhood nodes.
    const int expected = static_cast<int>(branch.Points.size()) + 1;
    check.Measured("capsule tree: nodes (branch points + core center + link nodes)",
      s.NumberOfNodes >= expected &&
        s.NumberOfNodes <= expected + SkeletonTreeParameters().JunctionSmoothingNeighborhood,
      s.NumberOfNodes, static_cast<double>(expected));
    const SkeletonSamples samples = ResampleSkeletonTree(tree, 0.02 * CapsuleLength);
    int inside = 0;
    for (const auto& p : samples.Points)
    {
      inside += InsideCapsule(p) ? 1 : 0;
    }
    const double insideFraction = static_cast<double>(inside) / samples.Points.size();
    check.Measured("capsule tree: inside fraction of resampled points", insideFraction == 1.0,
      insideFraction, 1.0);
  }

  // A feature point at the bottom of a pocket (an open mouth): the first rings run round the
  // pocket's wall and rim, their centers in the air. The branch starts below the pocket.
  {
    std::printf("-- pocket at the tip\n");
    const TriangleMesh pocket = MakePocketCapsule(40, 40, 10);
    check.Measured(
      "pocket capsule is oriented outwards", SignedVolume(pocket) > 0.0, SignedVolume(pocket), 0.0);
    std::vector<int> pocketIds(pocket.GetNumberOfVertices(), 0);
    for (int v = 0; v < pocket.GetNumberOfVertices(); ++v)
    {
      pocketIds[v] = pocket.GetPoint(v).z() > BranchThreshold ? 1 : 0;
    }
    const int bottom = pocket.GetNumberOfVertices() - 1;
    const BranchRings rings =
      ComputeNodeRings(pocket, pocketIds, 1, bottom, {}, NodeRingParameters());
    const InsideMeshTester tester(pocket);
    auto isInside = [&tester](const Eigen::Vector3d& p) { return tester.IsInside(p); };
    const int first = FindFirstSolidRing(rings, isInside);
    int airCenters = 0;
    for (int t = 0; t < first; ++t)
    {
      airCenters += rings.Rings[t].Valid && !InsidePocketCapsule(rings.Rings[t].Center) ? 1 : 0;
    }
    std::printf("   first solid ring %d of %zu, %d of the centers before it in the air\n", first,
      rings.Rings.size(), airCenters);
    check.Measured(
      "the pocket's rings come first, in the air", first >= 3 && airCenters >= first - 1, first, 3);
    const BranchPolyline fromPocket = BuildBranchSkeleton(pocket, rings);
    const BranchPolyline skipped = BuildBranchSkeleton(pocket, rings, {}, first);
    int outside = 0;
    for (const Eigen::Vector3d& p : skipped.Points)
    {
      outside += InsidePocketCapsule(p) ? 0 : 1;
    }
    int fromPocketOutside = 0;
    for (const Eigen::Vector3d& p : fromPocket.Points)
    {
      fromPocketOutside += InsidePocketCapsule(p) ? 0 : 1;
    }
    std::printf("   points outside the solid: %d of %zu without the skip, %d of %zu with it\n",
      fromPocketOutside, fromPocket.Points.size(), outside, skipped.Points.size());
    check.Measured("without the skip the branch runs through the pocket",
      fromPocketOutside >= first / 2, fromPocketOutside, first / 2);
    check.Measured("with it every point is in the solid, below the pocket (z)",
      skipped.NumberOfCavityRings == first && outside == 0 &&
        skipped.Points.front().z() < PocketBottom,
      skipped.Points.front().z(), PocketBottom);
    check.True("all inside or none inside: nothing skipped",
      FindFirstSolidRing(rings, [](const Eigen::Vector3d&) { return true; }) == 0 &&
        FindFirstSolidRing(rings, [](const Eigen::Vector3d&) { return false; }) == 0);
  }

  TestTrees(check);
  return check.Result();
}
