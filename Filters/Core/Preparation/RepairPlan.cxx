// SPDX-License-Identifier: BSD-3-Clause
#include "RepairPlan.h"

#include "DisjointSets.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <unordered_map>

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
  // Boundary edges: crossed by one triangle only, kept as that triangle crosses them.
  std::unordered_map<std::uint64_t, int> edgeUses;
  for (const std::array<int, 3>& triangle : mesh.GetTriangles())
  {
    for (int corner = 0; corner < 3; ++corner)
    {
      ++edgeUses[UndirectedEdgeKey(triangle[corner], triangle[(corner + 1) % 3])];
    }
  }
  std::unordered_map<int, std::vector<int>> next; // a -> b for each boundary edge (a, b)
  for (const std::array<int, 3>& triangle : mesh.GetTriangles())
  {
    for (int corner = 0; corner < 3; ++corner)
    {
      const int a = triangle[corner], b = triangle[(corner + 1) % 3];
      if (edgeUses[UndirectedEdgeKey(a, b)] == 1)
      {
        next[a].push_back(b);
      }
    }
  }
  // Walk the edges; a walk that comes back to a vertex on its path closes a simple cycle there.
  std::vector<BoundaryLoop> loops;
  std::vector<int> starts;
  for (const auto& entry : next)
  {
    starts.push_back(entry.first);
  }
  std::sort(starts.begin(), starts.end()); // deterministic order
  for (const int start : starts)
  {
    std::vector<int> path;
    std::unordered_map<int, std::size_t> onPath;
    int vertex = start;
    while (true)
    {
      auto found = next.find(vertex);
      if (found == next.end() || found->second.empty())
      {
        break; // open chain: edges of inconsistent windings, not a rim
      }
      onPath[vertex] = path.size();
      path.push_back(vertex);
      const int following = found->second.back();
      found->second.pop_back();
      auto repeated = onPath.find(following);
      if (repeated != onPath.end())
      {
        // By value: the erasing below removes `repeated` itself.
        const std::size_t first = repeated->second;
        BoundaryLoop loop;
        loop.Part = topology.ComponentOfVertex[following];
        loop.Vertices.assign(path.begin() + static_cast<std::ptrdiff_t>(first), path.end());
        for (std::size_t k = 0; k < loop.Vertices.size(); ++k)
        {
          const Eigen::Vector3d& p = mesh.GetPoint(loop.Vertices[k]);
          loop.Bounds.extend(p);
          loop.LongestEdge = std::max(loop.LongestEdge,
            (p - mesh.GetPoint(loop.Vertices[(k + 1) % loop.Vertices.size()])).norm());
        }
        loops.push_back(std::move(loop));
        for (std::size_t k = first; k < path.size(); ++k)
        {
          onPath.erase(path[k]);
        }
        path.resize(first);
      }
      vertex = following;
      if (path.empty() && (next[vertex].empty()))
      {
        break;
      }
    }
  }
  return loops;
}

RimPlane FitRimPlane(const TriangleMesh& mesh, const BoundaryLoop& loop)
{
  RimPlane plane;
  if (loop.Vertices.empty())
  {
    return plane;
  }
  for (int v : loop.Vertices)
  {
    plane.Center += mesh.GetPoint(v);
  }
  plane.Center /= static_cast<double>(loop.Vertices.size());
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  for (int v : loop.Vertices)
  {
    const Eigen::Vector3d d = mesh.GetPoint(v) - plane.Center;
    covariance += d * d.transpose();
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(covariance);
  plane.Normal = solver.eigenvectors().col(0); // eigenvalues ascending: the least spread
  for (int v : loop.Vertices)
  {
    plane.Deviation =
      std::max(plane.Deviation, std::abs(plane.Normal.dot(mesh.GetPoint(v) - plane.Center)));
  }
  return plane;
}

bool IsPlanarCut(const TriangleMesh& mesh, const BoundaryLoop& loop,
  const std::vector<int>& partVertices, const RepairParameters& parameters)
{
  const double size = loop.Bounds.diagonal().norm();
  if (loop.Vertices.size() < 3 || !(size > 0.0))
  {
    return false;
  }
  const RimPlane plane = FitRimPlane(mesh, loop);
  const double tolerance = parameters.PlanarRimTolerance * size;
  if (plane.Deviation > tolerance)
  {
    return false;
  }
  double above = 0.0;
  double below = 0.0;
  for (int v : partVertices)
  {
    const double height = plane.Normal.dot(mesh.GetPoint(v) - plane.Center);
    above = std::max(above, height);
    below = std::max(below, -height);
  }
  return std::min(above, below) <= tolerance &&
    std::max(above, below) >= parameters.PlanarCutDepth * size;
}

HolePatches MakeHolePatches(const TriangleMesh& mesh, const std::vector<BoundaryLoop>& loops)
{
  HolePatches patches;
  for (const BoundaryLoop& loop : loops)
  {
    Eigen::Vector3d center = Eigen::Vector3d::Zero();
    for (const int vertex : loop.Vertices)
    {
      center += mesh.GetPoint(vertex);
    }
    const int centerId = mesh.GetNumberOfVertices() + static_cast<int>(patches.Centers.size());
    patches.Centers.push_back(center / static_cast<double>(loop.Vertices.size()));
    // The mesh's triangle crosses (a, b); the patch's crosses it back.
    for (std::size_t k = 0; k < loop.Vertices.size(); ++k)
    {
      const int a = loop.Vertices[k];
      const int b = loop.Vertices[(k + 1) % loop.Vertices.size()];
      patches.Triangles.push_back({ b, a, centerId });
    }
  }
  return patches;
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

/// The voxel size of the wrap: the feature size over VoxelsPerFeature, and no more than the
/// thinnest closed part's thickness over ThinPartVoxels, bounded by the grid's side limits. The
/// feature size is the area-weighted FeatureQuantile of the closed parts' thickness (the whole
/// box's when no part is closed).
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
  const double thinnest = thicknessAndArea.empty() ? longestSide : thicknessAndArea.front().first;
  return std::clamp(std::min(feature / p.VoxelsPerFeature, thinnest / p.ThinPartVoxels),
    longestSide / p.MaximumVoxelsPerSide, longestSide / p.MinimumVoxelsPerSide);
}

/// RepairPlan::ThinPartAxes: for each closed part thinner than ThinPartVoxels voxels, the grid
/// axes more than ThinPartAxisDegrees from its long axis (the principal direction of its
/// vertices).
std::vector<char> ChooseThinPartAxes(const TriangleMesh& mesh, const MeshTopology& topology,
  const std::vector<PartMeasures>& parts, double voxelSize, const RepairParameters& p)
{
  std::vector<char> axes(parts.size(), 0);
  std::vector<int> thin;
  for (std::size_t i = 0; i < parts.size(); ++i)
  {
    const double thickness = parts[i].GetThickness();
    if (parts[i].Closed && thickness > 0.0 && thickness < p.ThinPartVoxels * voxelSize)
    {
      thin.push_back(static_cast<int>(i));
    }
  }
  if (thin.empty())
  {
    return axes;
  }
  // Sums of the thin parts' vertices and of their outer products, for their covariances.
  std::vector<int> slot(parts.size(), -1);
  for (std::size_t k = 0; k < thin.size(); ++k)
  {
    slot[thin[k]] = static_cast<int>(k);
  }
  std::vector<Eigen::Vector3d> sums(thin.size(), Eigen::Vector3d::Zero());
  std::vector<Eigen::Matrix3d> products(thin.size(), Eigen::Matrix3d::Zero());
  for (int v = 0; v < mesh.GetNumberOfVertices(); ++v)
  {
    const int k = slot[topology.ComponentOfVertex[v]];
    if (k >= 0)
    {
      // Relative to the part's box center, so that the sums do not cancel far from the origin.
      const Eigen::Vector3d d = mesh.GetPoint(v) - parts[thin[k]].Bounds.center();
      sums[k] += d;
      products[k] += d * d.transpose();
    }
  }
  const double alongCosine = std::cos(p.ThinPartAxisDegrees * 3.14159265358979323846 / 180.0);
  for (std::size_t k = 0; k < thin.size(); ++k)
  {
    const double n = parts[thin[k]].NumberOfVertices;
    const Eigen::Vector3d mean = sums[k] / n;
    const Eigen::Matrix3d covariance = products[k] / n - mean * mean.transpose();
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(covariance);
    const Eigen::Vector3d longAxis = solver.eigenvectors().col(2); // ascending: the most spread
    char grow = 0;
    for (int axis = 0; axis < 3; ++axis)
    {
      grow |= std::abs(longAxis[axis]) <= alongCosine ? static_cast<char>(1 << axis) : 0;
    }
    axes[thin[k]] = grow;
  }
  return axes;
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
    plan.ThinPartAxes = ChooseThinPartAxes(mesh, topology, parts, plan.VoxelSize, parameters);
    return plan;
  }

  // Holes: loops small against their part, or planar cuts; a part all of whose loops are holes
  // gets closed.
  std::vector<int> openLoops(parts.size(), 0);
  // Each part's vertices, listed once for the planar-cut test: a soup of many flat open parts,
  // each with one large planar rim, must not scan the whole mesh per rim.
  std::vector<std::vector<int>> partVertices;
  auto verticesOfPart = [&](int part) -> const std::vector<int>&
  {
    if (partVertices.empty())
    {
      partVertices.resize(parts.size());
      for (int v = 0; v < mesh.GetNumberOfVertices(); ++v)
      {
        partVertices[topology.ComponentOfVertex[v]].push_back(v);
      }
    }
    return partVertices[part];
  };
  for (const BoundaryLoop& loop : loops)
  {
    const double partDiagonal = parts[loop.Part].Bounds.diagonal().norm();
    const double loopDiagonal = loop.Bounds.diagonal().norm();
    const bool small =
      loop.Vertices.size() >= 3 && loopDiagonal <= parameters.MaximumHoleFraction * partDiagonal;
    if (small || IsPlanarCut(mesh, loop, verticesOfPart(loop.Part), parameters))
    {
      plan.HolesToFill.push_back(loop);
      plan.FlatLids.push_back(small ? 0 : 1);
      plan.PatchEdgeLength = std::max(plan.PatchEdgeLength, loop.LongestEdge);
    }
    else
    {
      ++openLoops[loop.Part];
    }
  }
  plan.FillHoles = !plan.HolesToFill.empty();
  if (plan.FillHoles)
  {
    // Patch triangles as long as the mesh's edges, and never shorter than the loop's own edges
    // (the loop is not split, so the patch joins the mesh without T-junctions).
    plan.PatchEdgeLength = std::max(plan.PatchEdgeLength, mesh.GetMeanEdgeLength());
  }
  if (mode != RepairMode::Auto)
  {
    return plan;
  }
  plan.PartsToRefine.assign(parts.size(), 0);
  double lowPolyArea = 0.0;
  for (std::size_t i = 0; i < parts.size(); ++i)
  {
    const PartMeasures& part = parts[i];
    const bool closedAfterFilling = part.Closed || (plan.FillHoles && openLoops[i] == 0);
    if (closedAfterFilling && part.NumberOfVertices >= 4 &&
      part.NumberOfVertices < parameters.MinimumPartVertices)
    {
      plan.Refine = true;
      plan.PartsToRefine[i] = 1;
      lowPolyArea += part.Area;
    }
  }
  if (plan.Refine)
  {
    // The low-poly parts share RefinedPartVertices by area: one low-poly object gets them all, a
    // mesh of many small parts (a machine of 47 pieces) no more in all.
    plan.RefinedEdgeLength = RefinementEdgeLength(lowPolyArea, parameters.RefinedPartVertices);
  }
  return plan;
}

} // namespace meshskeleton
