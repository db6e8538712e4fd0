// SPDX-License-Identifier: BSD-3-Clause
#include "BranchSkeleton.h"

#include "Infinity.h"
#include "NodeRings.h"
#include "TriangleMesh.h"
#include "VertexGrid.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <memory>

namespace meshskeleton
{

double BranchPolyline::ComputeLength() const
{
  double length = 0.0;
  for (std::size_t i = 1; i < this->Points.size(); ++i)
  {
    length += (this->Points[i] - this->Points[i - 1]).norm();
  }
  return length;
}

void SmoothPolyline(std::vector<Eigen::Vector3d>& points, std::vector<double>& values,
  int numberOfIterations, double factor, bool fixFirst)
{
  const std::size_t n = points.size();
  const bool withValues = values.size() == n;
  if (n < 3)
  {
    return;
  }
  std::vector<Eigen::Vector3d> nextPoints(n);
  std::vector<double> nextValues(withValues ? n : 0);
  for (int iteration = 0; iteration < numberOfIterations; ++iteration)
  {
    nextPoints.front() = points.front();
    nextPoints.back() = points.back();
    for (std::size_t i = 1; i + 1 < n; ++i)
    {
      nextPoints[i] = points[i] + factor * (0.5 * (points[i - 1] + points[i + 1]) - points[i]);
    }
    if (withValues)
    {
      nextValues.front() = values.front();
      nextValues.back() = values.back();
      for (std::size_t i = 1; i + 1 < n; ++i)
      {
        nextValues[i] = values[i] + factor * (0.5 * (values[i - 1] + values[i + 1]) - values[i]);
      }
    }
    if (!fixFirst)
    {
      // Translate the free end with its neighbor: an umbrella step at an end would pull it
      // inwards and shorten the branch at every iteration.
      nextPoints.front() = points.front() + (nextPoints[1] - points[1]);
      if (withValues)
      {
        nextValues.front() = values.front() + (nextValues[1] - values[1]);
      }
    }
    points.swap(nextPoints);
    if (withValues)
    {
      values.swap(nextValues);
    }
  }
}

int RecenterOnCrossSections(
  const TriangleMesh& mesh, std::vector<Eigen::Vector3d>& points, const std::vector<double>& radii)
{
  const std::size_t n = points.size();
  if (n < 3 || radii.size() != n)
  {
    return 0;
  }
  const std::vector<Eigen::Vector3d> original = points;
  // Only the mesh near each center is cut (a plane through a limb also cuts the body and other
  // limbs): the vertices within `reach` of it, found in a grid over the balls' box instead of
  // one pass over the mesh per point. The box and the cells looked up are a little larger than
  // the balls, so that rounding cannot leave out a vertex that the distance test keeps.
  constexpr double Padding = 1.001;
  double largestReach = 0.0;
  Eigen::Vector3d lower = Eigen::Vector3d::Constant(Infinity);
  Eigen::Vector3d upper = Eigen::Vector3d::Constant(-Infinity);
  for (std::size_t i = 1; i + 1 < n; ++i)
  {
    const double reach = 3.0 * radii[i];
    if ((original[i + 1] - original[i - 1]).norm() <= 0.0 || !(radii[i] > 0.0))
    {
      continue;
    }
    largestReach = std::max(largestReach, reach);
    lower = lower.cwiseMin(original[i] - Eigen::Vector3d::Constant(Padding * reach));
    upper = upper.cwiseMax(original[i] + Eigen::Vector3d::Constant(Padding * reach));
  }
  // A non-finite center or radius (no such mesh is known) falls back to every vertex.
  std::unique_ptr<VertexGrid> grid;
  if (largestReach > 0.0 && std::isfinite(largestReach) && lower.allFinite() && upper.allFinite())
  {
    grid = std::make_unique<VertexGrid>(mesh, lower, upper, Padding * largestReach);
  }
  // field holds meaningful values only at the current ball's vertices (ballOf[v] == i), the only
  // ones the contouring reads: it is given just the triangles with all three corners in the ball
  // (those whose field is finite everywhere) that the plane crosses, in increasing order.
  std::vector<double> field(mesh.GetNumberOfVertices());
  std::vector<int> ballOf(mesh.GetNumberOfVertices(), -1);
  std::vector<int> ball, triangles;
  int moved = 0;
  for (std::size_t i = 1; i + 1 < n; ++i)
  {
    const Eigen::Vector3d tangent = original[i + 1] - original[i - 1];
    const double radius = radii[i];
    if (tangent.norm() <= 0.0 || !(radius > 0.0))
    {
      continue;
    }
    const Eigen::Vector3d normal = tangent.normalized();
    const double reach = 3.0 * radius;
    const int stamp = static_cast<int>(i);
    ball.clear();
    auto visit = [&](int v)
    {
      const Eigen::Vector3d offset = mesh.GetPoint(v) - original[i];
      if (offset.squaredNorm() <= reach * reach)
      {
        field[v] = offset.dot(normal);
        ballOf[v] = stamp;
        ball.push_back(v);
      }
    };
    if (grid && std::isfinite(reach))
    {
      grid->ForEachInBox(original[i] - Eigen::Vector3d::Constant(Padding * reach),
        original[i] + Eigen::Vector3d::Constant(Padding * reach), visit);
    }
    else
    {
      for (int v = 0; v < mesh.GetNumberOfVertices(); ++v)
      {
        visit(v);
      }
    }
    triangles.clear();
    for (const int v : ball)
    {
      for (const int* t = mesh.TrianglesBegin(v); t != mesh.TrianglesEnd(v); ++t)
      {
        const std::array<int, 3>& corners = mesh.GetTriangle(*t);
        // Once per triangle (from its smallest corner), and only those the plane crosses: the
        // contouring does nothing with the others.
        if (v == std::min({ corners[0], corners[1], corners[2] }) && ballOf[corners[0]] == stamp &&
          ballOf[corners[1]] == stamp && ballOf[corners[2]] == stamp)
        {
          const bool above[3] = { field[corners[0]] >= 0.0, field[corners[1]] >= 0.0,
            field[corners[2]] >= 0.0 };
          if (above[0] != above[1] || above[1] != above[2])
          {
            triangles.push_back(*t);
          }
        }
      }
    }
    std::sort(triangles.begin(), triangles.end());
    double bestDistance = Infinity;
    Eigen::Vector3d bestCenter = original[i];
    for (const ContourPolyline& piece : ExtractIsoContours(mesh, field, 0.0, &triangles))
    {
      Eigen::Vector3d center;
      double pieceRadius = 0.0;
      double length = 0.0;
      if (!piece.Closed || !ComputePolylineCentroid(piece, center, pieceRadius, length) ||
        pieceRadius > 2.0 * radius)
      {
        continue;
      }
      const double distance = (center - original[i]).norm();
      if (distance < bestDistance && distance < radius)
      {
        bestDistance = distance;
        bestCenter = center;
      }
    }
    if (bestDistance < Infinity)
    {
      points[i] = bestCenter;
      ++moved;
    }
  }
  return moved;
}

int FindFirstSolidRing(const BranchRings& rings,
  const std::function<bool(const Eigen::Vector3d&)>& isInside, int runLength)
{
  const int numberOfRings = static_cast<int>(rings.Rings.size());
  int runStart = 0;
  int run = 0;
  for (int t = 0; t < numberOfRings; ++t)
  {
    const NodeRing& ring = rings.Rings[t];
    if (!ring.Valid)
    {
      continue; // an empty ring neither starts nor breaks a run
    }
    if (!isInside(ring.Center))
    {
      run = 0;
      continue;
    }
    if (run == 0)
    {
      runStart = t;
    }
    if (++run >= std::max(runLength, 1))
    {
      return runStart;
    }
  }
  return 0;
}

BranchPolyline BuildBranchSkeleton(const TriangleMesh& mesh, const BranchRings& rings,
  const BranchSkeletonParameters& parameters, int firstRing)
{
  BranchPolyline result;
  result.SegmentId = rings.SegmentId;
  if (!rings.Success)
  {
    result.Error = "node rings are not valid: " + rings.Error;
    return result;
  }
  if (rings.FeaturePoint < 0 || rings.FeaturePoint >= mesh.GetNumberOfVertices())
  {
    result.Error = "feature point is not a vertex of the mesh";
    return result;
  }
  result.FeaturePointPosition = mesh.GetPoint(rings.FeaturePoint);
  const Eigen::Vector3d loopCenter =
    parameters.UseLoopVertexCenter ? rings.LoopVertexCenter : rings.LoopCenter;
  // The hint points at the rings' source: PF_i or the main tip.
  const bool hasSource = rings.RingSource >= 0 && rings.RingSource < mesh.GetNumberOfVertices();
  const Eigen::Vector3d towardsTip =
    (hasSource ? mesh.GetPoint(rings.RingSource) : result.FeaturePointPosition) - loopCenter;
  if (towardsTip.norm() > 0.0)
  {
    result.Direction = towardsTip.normalized();
  }

  // Rings are stored by increasing level, i.e. already ordered from the tip to the loop.
  std::vector<int> order(rings.Rings.size());
  for (std::size_t t = 0; t < order.size(); ++t)
  {
    order[t] = static_cast<int>(t);
  }
  std::stable_sort(order.begin(), order.end(),
    [&](int a, int b) { return rings.Rings[a].Level < rings.Rings[b].Level; });

  Eigen::Vector3d lastStep = Eigen::Vector3d::Zero(); // step between the last two kept centers
  // Whether `ring` continues from `from` (a center at level `fromLevel`) after a step `previous`.
  auto continues = [&parameters](const NodeRing& ring, const Eigen::Vector3d& from,
                     double fromLevel, const Eigen::Vector3d& previous)
  {
    const Eigen::Vector3d step = ring.Center - from;
    const double levelStep = std::abs(ring.Level - fromLevel);
    const bool jumps = step.norm() > parameters.MaximumStepFactor * (levelStep + ring.Radius);
    const double against = previous.norm() > 0.0 ? -step.dot(previous.normalized()) : -Infinity;
    return !jumps && !(against > parameters.BacktrackTolerance * ring.Radius);
  };
  auto keep = [&result, &rings](int t)
  {
    const NodeRing& ring = rings.Rings[t];
    result.Points.push_back(ring.Center);
    result.Radii.push_back(ring.Radius);
    result.Levels.push_back(ring.Level);
    result.RingIndices.push_back(t);
  };
  // The last dropped center: when the next one continues from it, both are kept. A hairpin turns
  // by more than the tolerance at one ring and then goes on steadily (a limb folded by 150
  // degrees lost every center past its elbow); noise is a single center off the path.
  int dropped = -1;
  for (int t : order)
  {
    const NodeRing& ring = rings.Rings[t];
    if (!ring.Valid)
    {
      ++result.NumberOfInvalidRings;
      continue;
    }
    if (t < firstRing)
    {
      ++result.NumberOfCavityRings;
      continue;
    }
    if (parameters.RejectBacktrackingCenters && !result.Points.empty() &&
      !continues(ring, result.Points.back(), result.Levels.back(), lastStep))
    {
      const NodeRing* previous = dropped >= 0 ? &rings.Rings[dropped] : nullptr;
      if (previous &&
        continues(ring, previous->Center, previous->Level, previous->Center - result.Points.back()))
      {
        --result.NumberOfBacktrackingRings; // counted when it was dropped
        keep(dropped);
        lastStep = ring.Center - previous->Center;
        keep(t);
        dropped = -1;
        continue;
      }
      ++result.NumberOfBacktrackingRings;
      dropped = t;
      continue;
    }
    if (!result.Points.empty())
    {
      lastStep = ring.Center - result.Points.back();
    }
    keep(t);
    dropped = -1;
  }
  // Spikes: a kept center whose neighbors are much nearer to each other than the way through
  // it (TOSCA wolf0's neck: a ring 2.8 above its neighbors, a 6.8-unit detour for a 1.35-unit
  // chord) passed the step test against its predecessor only. A hairpin's apex is no spike: its
  // detour is less than twice the chord (1.67 on a limb folded by 150 degrees).
  if (parameters.RejectBacktrackingCenters)
  {
    for (std::size_t i = 1; i + 1 < result.Points.size();)
    {
      const Eigen::Vector3d& before = result.Points[i - 1];
      const Eigen::Vector3d& after = result.Points[i + 1];
      const double chord = (after - before).norm();
      const double detour = (result.Points[i] - before).norm() + (after - result.Points[i]).norm();
      if (detour > 3.0 * chord && detour - chord > 0.25 * result.Radii[i])
      {
        result.Points.erase(result.Points.begin() + static_cast<std::ptrdiff_t>(i));
        result.Radii.erase(result.Radii.begin() + static_cast<std::ptrdiff_t>(i));
        result.Levels.erase(result.Levels.begin() + static_cast<std::ptrdiff_t>(i));
        result.RingIndices.erase(result.RingIndices.begin() + static_cast<std::ptrdiff_t>(i));
        ++result.NumberOfBacktrackingRings;
        continue; // the next center now follows `before`
      }
      ++i;
    }
  }
  // The (m+1)-th point: the center of LOOP_i.
  result.Points.push_back(loopCenter);
  result.Radii.push_back(rings.LoopRadius);
  result.Levels.push_back(rings.LoopLevel);
  result.RingIndices.push_back(-1);

  if (parameters.RecenterOnCrossSections)
  {
    RecenterOnCrossSections(mesh, result.Points, result.Radii);
  }
  if (result.Points.size() >= 3 && parameters.NumberOfSmoothingIterations > 0)
  {
    std::vector<double> unused;
    SmoothPolyline(result.Points, parameters.SmoothRadii ? result.Radii : unused,
      parameters.NumberOfSmoothingIterations, parameters.SmoothingFactor, parameters.FixFirstPoint);
  }

  const Eigen::Vector3d span = result.Points.front() - result.Points.back();
  if (span.norm() > 0.0 && result.Direction.norm() > 0.0)
  {
    result.DirectionAgreement = span.normalized().dot(result.Direction);
  }
  if (result.Points.size() < 2 && !rings.Rings.empty()) // ComputeNodeRings said why it has none
  {
    result.Warning += "no valid node ring: the branch is its loop center only";
  }
  else if (result.DirectionAgreement < 0.0)
  {
    result.Warning += "polyline runs against the feature-point direction";
  }
  result.Success = true;
  return result;
}

} // namespace meshskeleton
