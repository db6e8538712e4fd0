// SPDX-License-Identifier: BSD-3-Clause
#include "RepairPlan.h"

#include "DisjointSets.h"

#include <algorithm>
#include <cmath>
#include <map>

namespace meshskeleton
{

std::vector<PartMeasures> MeasureParts(const TriangleMesh& mesh, const MeshTopology& topology)
{
  std::vector<PartMeasures> parts(static_cast<std::size_t>(topology.NumberOfComponents));
  for (int vertex = 0; vertex < mesh.GetNumberOfVertices(); ++vertex)
  {
    PartMeasures& part = parts[topology.ComponentOfVertex[vertex]];
    ++part.NumberOfVertices;
    part.Bounds.extend(mesh.GetPoint(vertex));
  }
  for (const std::array<int, 3>& triangle : mesh.GetTriangles())
  {
    const Eigen::Vector3d& a = mesh.GetPoint(triangle[0]);
    const Eigen::Vector3d& b = mesh.GetPoint(triangle[1]);
    const Eigen::Vector3d& c = mesh.GetPoint(triangle[2]);
    PartMeasures& part = parts[topology.ComponentOfVertex[triangle[0]]];
    part.Area += 0.5 * (b - a).cross(c - a).norm();
    part.Volume += a.dot(b.cross(c)) / 6.0;
  }
  for (std::size_t i = 0; i < parts.size(); ++i)
  {
    parts[i].Closed = i < topology.ComponentIsOpen.size() && !topology.ComponentIsOpen[i];
  }
  return parts;
}

std::vector<BoundaryLoop> FindBoundaryLoops(const TriangleMesh& mesh, const MeshTopology& topology)
{
  // Boundary edges: crossed by one triangle only.
  std::map<std::uint64_t, int> edgeUses;
  for (const std::array<int, 3>& triangle : mesh.GetTriangles())
  {
    for (int corner = 0; corner < 3; ++corner)
    {
      ++edgeUses[UndirectedEdgeKey(triangle[corner], triangle[(corner + 1) % 3])];
    }
  }
  DisjointSets<int> pieces(mesh.GetNumberOfVertices());
  std::vector<std::pair<int, int>> boundaryEdges;
  for (const auto& [key, uses] : edgeUses)
  {
    if (uses == 1)
    {
      const int a = static_cast<int>(key >> 32);
      const int b = static_cast<int>(key & 0xffffffffu);
      pieces.Union(a, b);
      boundaryEdges.emplace_back(a, b);
    }
  }
  std::map<int, BoundaryLoop> loops;
  for (const auto& [a, b] : boundaryEdges)
  {
    BoundaryLoop& loop = loops[pieces.Find(a)];
    loop.Part = topology.ComponentOfVertex[a];
    loop.Bounds.extend(mesh.GetPoint(a));
    loop.Bounds.extend(mesh.GetPoint(b));
    loop.LongestEdge = std::max(loop.LongestEdge, (mesh.GetPoint(a) - mesh.GetPoint(b)).norm());
  }
  std::vector<BoundaryLoop> result;
  result.reserve(loops.size());
  for (auto& entry : loops)
  {
    result.push_back(entry.second);
  }
  return result;
}

std::vector<std::pair<int, int>> FindNearbyParts(
  const std::vector<PartMeasures>& parts, double padding)
{
  // Sweep along x: parts sorted by their lowest x, each compared with those that start before
  // it ends.
  std::vector<int> order(parts.size());
  for (std::size_t i = 0; i < order.size(); ++i)
  {
    order[i] = static_cast<int>(i);
  }
  std::sort(order.begin(), order.end(),
    [&](int a, int b) { return parts[a].Bounds.min().x() < parts[b].Bounds.min().x(); });
  std::vector<std::pair<int, int>> pairs;
  for (std::size_t i = 0; i < order.size(); ++i)
  {
    const Eigen::AlignedBox3d& first = parts[order[i]].Bounds;
    for (std::size_t j = i + 1; j < order.size(); ++j)
    {
      const Eigen::AlignedBox3d& second = parts[order[j]].Bounds;
      if (second.min().x() > first.max().x() + 2.0 * padding)
      {
        break;
      }
      const bool overlap =
        (first.min().array() - padding <= second.max().array() + padding).all() &&
        (second.min().array() - padding <= first.max().array() + padding).all();
      if (overlap)
      {
        pairs.emplace_back(std::min(order[i], order[j]), std::max(order[i], order[j]));
      }
    }
  }
  return pairs;
}

std::string RepairPlan::Describe() const
{
  std::string description;
  for (const auto& [done, name] : { std::make_pair(this->FillHoles, "fill-holes"),
         std::make_pair(this->Wrap, "wrap"), std::make_pair(this->Refine, "refine") })
  {
    if (done)
    {
      description += (description.empty() ? "" : "+") + std::string(name);
    }
  }
  return description.empty() ? "none" : description;
}

namespace
{

/// The longest edge to keep when refining a part of `area` to about `vertices` vertices: twice
/// the edge of an even mesh of that size (2 V equilateral triangles), since splitting halves
/// the edges above it, which end between half of it and all of it.
double RefinementEdgeLength(double area, int vertices)
{
  return 2.0 * std::sqrt(2.0 * area / (std::sqrt(3.0) * std::max(vertices, 1)));
}

/// The voxel size of the wrap: the feature size over VoxelsPerFeature, bounded by the grid's
/// side limits. The feature size is the area-weighted FeatureQuantile of the closed parts'
/// thickness (the whole box's when no part is closed).
double ChooseVoxelSize(const std::vector<PartMeasures>& parts, const RepairParameters& p)
{
  Eigen::AlignedBox3d bounds;
  std::vector<std::pair<double, double>> thicknessAndArea;
  double closedArea = 0.0;
  for (const PartMeasures& part : parts)
  {
    bounds.extend(part.Bounds);
    if (part.Closed && part.GetThickness() > 0.0)
    {
      thicknessAndArea.emplace_back(part.GetThickness(), part.Area);
      closedArea += part.Area;
    }
  }
  const double longestSide = bounds.sizes().maxCoeff();
  double feature = longestSide;
  std::sort(thicknessAndArea.begin(), thicknessAndArea.end());
  double area = 0.0;
  for (const auto& [thickness, partArea] : thicknessAndArea)
  {
    area += partArea;
    if (area >= p.FeatureQuantile * closedArea)
    {
      feature = thickness;
      break;
    }
  }
  return std::clamp(feature / p.VoxelsPerFeature, longestSide / p.MaximumVoxelsPerSide,
    longestSide / p.MinimumVoxelsPerSide);
}

} // namespace

RepairPlan PlanRepair(const TriangleMesh& mesh, const MeshTopology& topology,
  const std::vector<PartMeasures>& parts, const std::vector<BoundaryLoop>& loops, bool partsTouch,
  const RepairParameters& parameters)
{
  RepairPlan plan;
  const RepairMode mode = parameters.Mode;
  if (mode == RepairMode::Off || mesh.GetNumberOfTriangles() == 0)
  {
    return plan;
  }
  if (mode == RepairMode::Wrap ||
    (mode == RepairMode::Auto && (topology.NumberOfNonManifoldEdges > 0 || partsTouch)))
  {
    plan.Wrap = true;
    plan.VoxelSize = ChooseVoxelSize(parts, parameters);
    return plan;
  }

  // Holes: loops small against their part; a part all of whose loops are holes gets closed.
  std::vector<int> openLoops(parts.size(), 0);
  for (const BoundaryLoop& loop : loops)
  {
    const double partDiagonal = parts[loop.Part].Bounds.diagonal().norm();
    const double loopDiagonal = loop.Bounds.diagonal().norm();
    if (loopDiagonal <= parameters.MaximumHoleFraction * partDiagonal)
    {
      ++plan.NumberOfHolesToFill;
      plan.HoleRadius = std::max(plan.HoleRadius, 0.5 * loopDiagonal);
      plan.PatchEdgeLength = std::max(plan.PatchEdgeLength, loop.LongestEdge);
    }
    else
    {
      ++openLoops[loop.Part];
    }
  }
  plan.FillHoles = plan.NumberOfHolesToFill > 0;
  if (plan.FillHoles)
  {
    // Patch triangles as long as the mesh's edges, and never shorter than the loop's own edges
    // (the loop is not split, so the patch joins the mesh without T-junctions).
    // vtkFillHolesFilter measures a loop by an approximate bounding sphere (Ritter's), which can
    // exceed half the box diagonal by some percent.
    plan.HoleRadius *= 1.25;
    plan.PatchEdgeLength = std::max(plan.PatchEdgeLength, mesh.GetMeanEdgeLength());
  }
  if (mode != RepairMode::Auto)
  {
    return plan;
  }
  plan.PartsToRefine.assign(parts.size(), 0);
  for (std::size_t i = 0; i < parts.size(); ++i)
  {
    const PartMeasures& part = parts[i];
    const bool closedAfterFilling = part.Closed || (plan.FillHoles && openLoops[i] == 0);
    if (closedAfterFilling && part.NumberOfVertices >= 4 &&
      part.NumberOfVertices < parameters.MinimumPartVertices)
    {
      const double edge = RefinementEdgeLength(part.Area, parameters.RefinedPartVertices);
      plan.RefinedEdgeLength = plan.Refine ? std::min(plan.RefinedEdgeLength, edge) : edge;
      plan.Refine = true;
      plan.PartsToRefine[i] = 1;
    }
  }
  return plan;
}

} // namespace meshskeleton
