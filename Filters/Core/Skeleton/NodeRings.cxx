// SPDX-License-Identifier: BSD-3-Clause
#include "NodeRings.h"

#include "DisjointSets.h"
#include "Infinity.h"
#include "TriangleMesh.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <unordered_map>
#include <utility>

namespace meshskeleton
{

namespace
{

/// Triangles of the full mesh whose three corners lie in the branch, re-indexed.
struct BranchSubMesh
{
  TriangleMesh Mesh;
  std::vector<int> ToOriginal;   ///< sub-mesh vertex -> full-mesh vertex
  std::vector<int> FromOriginal; ///< full-mesh vertex -> sub-mesh vertex or -1
};

BranchSubMesh BuildBranchSubMesh(
  const TriangleMesh& mesh, const std::vector<int>& segmentIds, int segmentId)
{
  BranchSubMesh sub;
  sub.FromOriginal.assign(mesh.GetNumberOfVertices(), -1);
  std::vector<Eigen::Vector3d> points;
  std::vector<std::array<int, 3>> triangles;
  for (const auto& triangle : mesh.GetTriangles())
  {
    if (segmentIds[triangle[0]] != segmentId || segmentIds[triangle[1]] != segmentId ||
      segmentIds[triangle[2]] != segmentId)
    {
      continue;
    }
    std::array<int, 3> local;
    for (int k = 0; k < 3; ++k)
    {
      int& mapped = sub.FromOriginal[triangle[k]];
      if (mapped < 0)
      {
        mapped = static_cast<int>(points.size());
        points.push_back(mesh.GetPoint(triangle[k]));
        sub.ToOriginal.push_back(triangle[k]);
      }
      local[k] = mapped;
    }
    triangles.push_back(local);
  }
  sub.Mesh = TriangleMesh(std::move(points), std::move(triangles));
  return sub;
}

/// Accumulates segments, then gives the length-weighted centroid and mean radius.
class SegmentAccumulator
{
public:
  void Add(const Eigen::Vector3d& a, const Eigen::Vector3d& b)
  {
    this->Segments.emplace_back(a, b);
  }

  bool Compute(Eigen::Vector3d& center, double& radius, double& length) const
  {
    length = 0.0;
    Eigen::Vector3d weighted = Eigen::Vector3d::Zero();
    for (const auto& segment : this->Segments)
    {
      const double segmentLength = (segment.second - segment.first).norm();
      weighted += 0.5 * segmentLength * (segment.first + segment.second);
      length += segmentLength;
    }
    if (!(length > 0.0))
    {
      return false;
    }
    center = weighted / length;
    // Simpson's rule for the integral of |x - c| along each segment.
    double radiusIntegral = 0.0;
    for (const auto& segment : this->Segments)
    {
      const double segmentLength = (segment.second - segment.first).norm();
      const Eigen::Vector3d middle = 0.5 * (segment.first + segment.second);
      radiusIntegral += segmentLength *
        ((segment.first - center).norm() + 4.0 * (middle - center).norm() +
          (segment.second - center).norm()) /
        6.0;
    }
    radius = radiusIntegral / length;
    return true;
  }

private:
  std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>> Segments;
};

/// Boundary curve between S_i and S_0: in each triangle with corners in both, the segment
/// joining the midpoints of its S_i-S_0 edges; a triangle whose third corner is in another
/// branch has one such edge and contributes the segment from its midpoint to the centroid.
void ComputeLoopCurve(
  const TriangleMesh& mesh, const std::vector<int>& segmentIds, int segmentId, BranchRings& result)
{
  SegmentAccumulator accumulator;
  for (const auto& triangle : mesh.GetTriangles())
  {
    Eigen::Vector3d midpoints[3];
    int numberOfMixedEdges = 0;
    for (int k = 0; k < 3; ++k)
    {
      const int a = triangle[k];
      const int b = triangle[(k + 1) % 3];
      const bool mixed = (segmentIds[a] == segmentId && segmentIds[b] == 0) ||
        (segmentIds[a] == 0 && segmentIds[b] == segmentId);
      if (mixed)
      {
        midpoints[numberOfMixedEdges++] = 0.5 * (mesh.GetPoint(a) + mesh.GetPoint(b));
      }
    }
    if (numberOfMixedEdges == 2)
    {
      accumulator.Add(midpoints[0], midpoints[1]);
    }
    else if (numberOfMixedEdges == 1)
    {
      const Eigen::Vector3d centroid =
        (mesh.GetPoint(triangle[0]) + mesh.GetPoint(triangle[1]) + mesh.GetPoint(triangle[2])) /
        3.0;
      accumulator.Add(midpoints[0], centroid);
    }
  }
  if (!accumulator.Compute(result.LoopCenter, result.LoopRadius, result.LoopLength))
  {
    // No S_i-S_0 edge: fall back to the paper's vertex mean (set by the caller).
    result.LoopCenter = result.LoopVertexCenter;
    result.LoopRadius = 0.0;
    result.LoopLength = 0.0;
  }
}

/// Paper section 5.2, exactly: H_t = { v : dsp*t <= sp(v) <= asp*t }, t = 1..m. The bands
/// [t sp_min / m, t sp_max / m] widen with t and overlap once t (sp_max - sp_min) >= sp_min; a
/// vertex may belong to several rings, and with sp_max == sp_min the bands have zero width.
void ComputeVertexBandRings(const TriangleMesh& subMesh, const std::vector<double>& distances,
  int numberOfRings, double minimumLoopDistance, double maximumLoopDistance,
  std::vector<NodeRing>& rings)
{
  const int numberOfVertices = subMesh.GetNumberOfVertices();
  const double upperStep = maximumLoopDistance / numberOfRings; // "angle sp"
  const double lowerStep = minimumLoopDistance / numberOfRings; // "delta sp"
  std::vector<char> inRing(numberOfVertices, 0);
  std::vector<char> visited(numberOfVertices, 0);
  std::vector<int> members;
  std::vector<int> stack;
  for (int t = 1; t <= numberOfRings; ++t)
  {
    NodeRing ring;
    ring.LowerLevel = lowerStep * t;
    ring.UpperLevel = upperStep * t;
    ring.Level = 0.5 * (ring.LowerLevel + ring.UpperLevel);
    members.clear();
    for (int v = 0; v < numberOfVertices; ++v)
    {
      const bool member = distances[v] >= ring.LowerLevel && distances[v] <= ring.UpperLevel;
      inRing[v] = member ? 1 : 0;
      visited[v] = 0;
      if (member)
      {
        members.push_back(v);
      }
    }
    ring.NumberOfPoints = static_cast<int>(members.size());
    if (!members.empty())
    {
      Eigen::Vector3d sum = Eigen::Vector3d::Zero();
      for (int v : members)
      {
        sum += subMesh.GetPoint(v);
      }
      ring.Center = sum / static_cast<double>(members.size());
      double radiusSum = 0.0;
      for (int v : members)
      {
        radiusSum += (subMesh.GetPoint(v) - ring.Center).norm();
      }
      ring.Radius = radiusSum / static_cast<double>(members.size());
      // Pieces: connected components of H_t in the edge graph.
      for (int seed : members)
      {
        if (visited[seed])
        {
          continue;
        }
        ++ring.NumberOfPieces;
        visited[seed] = 1;
        stack.assign(1, seed);
        while (!stack.empty())
        {
          const int v = stack.back();
          stack.pop_back();
          for (const int* n = subMesh.NeighborsBegin(v); n != subMesh.NeighborsEnd(v); ++n)
          {
            if (inRing[*n] && !visited[*n])
            {
              visited[*n] = 1;
              stack.push_back(*n);
            }
          }
        }
      }
      ring.Valid = true;
    }
    rings.push_back(ring);
  }
}

/// Marks the vertices of the components of { distances >= level } (edge graph of `mesh`) that
/// hold one of `loopVertices`: the part of the branch that still leads to the connecting ring.
std::vector<char> MarkLiveSuperLevelSet(const TriangleMesh& mesh,
  const std::vector<double>& distances, double level, const std::vector<int>& loopVertices)
{
  std::vector<char> live(distances.size(), 0);
  std::vector<int> stack;
  for (int start : loopVertices)
  {
    if (live[start] || !(distances[start] >= level))
    {
      continue;
    }
    live[start] = 1;
    stack.push_back(start);
    while (!stack.empty())
    {
      const int v = stack.back();
      stack.pop_back();
      for (const int* n = mesh.NeighborsBegin(v); n != mesh.NeighborsEnd(v); ++n)
      {
        if (!live[*n] && distances[*n] >= level)
        {
          live[*n] = 1;
          stack.push_back(*n);
        }
      }
    }
  }
  return live;
}

void ComputeContourRings(const TriangleMesh& subMesh, const std::vector<double>& distances,
  int numberOfRings, double upperLevel, const std::vector<int>& localLoopVertices,
  std::vector<NodeRing>& rings)
{
  // The triangles each level crosses, from one pass over them (one per level would scan the
  // branch's triangles NumberOfNodeRings times): triangle T crosses level L when one of its
  // corners is at or above L and another below, i.e. min(T) < L <= max(T).
  std::vector<double> levels(numberOfRings);
  for (int t = 1; t <= numberOfRings; ++t)
  {
    levels[t - 1] = upperLevel * t / (numberOfRings + 1);
  }
  std::vector<std::vector<int>> crossing(numberOfRings);
  for (int triangle = 0; triangle < subMesh.GetNumberOfTriangles(); ++triangle)
  {
    const std::array<int, 3>& corners = subMesh.GetTriangle(triangle);
    const double values[3] = { distances[corners[0]], distances[corners[1]],
      distances[corners[2]] };
    if (!std::isfinite(values[0]) || !std::isfinite(values[1]) || !std::isfinite(values[2]))
    {
      continue;
    }
    const double lowest = std::min({ values[0], values[1], values[2] });
    const double highest = std::max({ values[0], values[1], values[2] });
    for (auto level = std::upper_bound(levels.begin(), levels.end(), lowest);
         level != levels.end() && *level <= highest; ++level)
    {
      crossing[level - levels.begin()].push_back(triangle);
    }
  }
  for (int t = 1; t <= numberOfRings; ++t)
  {
    NodeRing ring;
    ring.Level = levels[t - 1];
    ring.LowerLevel = ring.Level;
    ring.UpperLevel = ring.Level;
    const std::vector<ContourPolyline> pieces =
      ExtractIsoContours(subMesh, distances, ring.Level, &crossing[t - 1]);
    ring.NumberOfPieces = static_cast<int>(pieces.size());
    // Split contours (a level crossing a fork, a folded elbow, noise): keep the longest piece
    // that bounds the part leading to the loop; the longest of all when none does.
    std::vector<char> leadsToLoop(pieces.size(), 0);
    bool anyLeadsToLoop = false;
    if (pieces.size() > 1)
    {
      const std::vector<char> live =
        MarkLiveSuperLevelSet(subMesh, distances, ring.Level, localLoopVertices);
      for (std::size_t k = 0; k < pieces.size(); ++k)
      {
        for (int above : pieces[k].AboveVertices)
        {
          if (live[above])
          {
            leadsToLoop[k] = 1;
            anyLeadsToLoop = true;
            break;
          }
        }
      }
    }
    double bestLength = 0.0;
    for (std::size_t k = 0; k < pieces.size(); ++k)
    {
      const ContourPolyline& piece = pieces[k];
      Eigen::Vector3d center;
      double radius = 0.0;
      double length = 0.0;
      if (!ComputePolylineCentroid(piece, center, radius, length))
      {
        continue;
      }
      ring.TotalLength += length;
      if (anyLeadsToLoop && !leadsToLoop[k])
      {
        continue;
      }
      if (length > bestLength)
      {
        bestLength = length;
        ring.Center = center;
        ring.Radius = radius;
        ring.Length = length;
        ring.NumberOfPoints = static_cast<int>(piece.Points.size());
        ring.Closed = piece.Closed;
        ring.Valid = true;
      }
    }
    rings.push_back(ring);
  }
}

} // namespace

int FindMainTip(const TriangleMesh& mesh, const std::vector<double>& fromLoop,
  const std::vector<double>& vertexAreas, int numberOfLevels, int preferredVertex,
  double preferredAreaFraction)
{
  const int numberOfVertices = mesh.GetNumberOfVertices();
  std::vector<int> kept; // the vertices of the component followed so far
  double maximum = -Infinity;
  int tip = -1;
  for (int v = 0; v < numberOfVertices; ++v)
  {
    if (std::isfinite(fromLoop[v]))
    {
      kept.push_back(v);
      if (fromLoop[v] > maximum)
      {
        maximum = fromLoop[v];
        tip = v;
      }
    }
  }
  if (tip < 0 || !(maximum > 0.0))
  {
    return tip;
  }
  int preferred = preferredVertex >= 0 && preferredVertex < numberOfVertices ? preferredVertex : -1;
  // How many components each superlevel set { fromLoop >= level } has, from one sweep down the
  // values (union-find over the edges): a level whose set is one component needs no flood fill,
  // since the followed part (a component of a lower level's set, which holds every higher
  // level's component it meets) then keeps its vertices at or above the level, and the fill's
  // top would be the maximum. Only when the maximum is unique: among equal tops the fill keeps
  // the first it meets.
  std::vector<int> descending = kept;
  std::sort(descending.begin(), descending.end(),
    [&fromLoop](int a, int b) { return fromLoop[a] > fromLoop[b]; });
  const bool uniqueTop = descending.size() < 2 || fromLoop[descending[1]] < maximum;
  std::vector<int> componentsAfter(descending.size());
  {
    DisjointSets<int> sets(numberOfVertices);
    std::vector<char> added(numberOfVertices, 0);
    int components = 0;
    for (std::size_t i = 0; i < descending.size(); ++i)
    {
      const int v = descending[i];
      added[v] = 1;
      ++components;
      for (const int* n = mesh.NeighborsBegin(v); n != mesh.NeighborsEnd(v); ++n)
      {
        if (added[*n] && sets.Union(v, *n))
        {
          --components;
        }
      }
      componentsAfter[i] = components;
    }
  }
  auto isOneComponent = [&](double level)
  {
    const auto end = std::partition_point(descending.begin(), descending.end(),
      [&fromLoop, level](int v) { return fromLoop[v] >= level; });
    return end != descending.begin() && componentsAfter[end - descending.begin() - 1] == 1;
  };
  // label[v]: component of v at the current level, -1 outside; inKept marks the followed part.
  std::vector<int> label(numberOfVertices, -1);
  std::vector<char> inKept(numberOfVertices, 0);
  std::vector<int> stack;
  std::vector<double> areas;
  std::vector<int> farthest;
  for (int k = 1; k <= numberOfLevels; ++k)
  {
    const double level = maximum * k / (numberOfLevels + 1);
    if (preferred >= 0 && !(fromLoop[preferred] >= level))
    {
      break; // PF_i's part was kept up to PF_i itself
    }
    if (uniqueTop && isOneComponent(level))
    {
      // The fill's outcome: that component, if it lies in the followed part, is chosen (PF_i,
      // at or above the level, is in it), and its top is the maximum.
      std::vector<int> next;
      for (int v : kept)
      {
        if (fromLoop[v] >= level)
        {
          next.push_back(v);
        }
      }
      if (next.empty())
      {
        break;
      }
      tip = descending.front();
      kept.swap(next);
      continue;
    }
    for (int v : kept)
    {
      inKept[v] = 1;
      label[v] = -1;
    }
    areas.clear();
    farthest.clear();
    for (int seed : kept)
    {
      if (label[seed] >= 0 || !(fromLoop[seed] >= level))
      {
        continue;
      }
      const int component = static_cast<int>(areas.size());
      areas.push_back(0.0);
      farthest.push_back(seed);
      label[seed] = component;
      stack.assign(1, seed);
      while (!stack.empty())
      {
        const int v = stack.back();
        stack.pop_back();
        areas[component] += vertexAreas[v];
        if (fromLoop[v] > fromLoop[farthest[component]])
        {
          farthest[component] = v;
        }
        for (const int* n = mesh.NeighborsBegin(v); n != mesh.NeighborsEnd(v); ++n)
        {
          if (inKept[*n] && label[*n] < 0 && fromLoop[*n] >= level)
          {
            label[*n] = component;
            stack.push_back(*n);
          }
        }
      }
    }
    for (int v : kept)
    {
      inKept[v] = 0;
    }
    if (areas.empty())
    {
      break;
    }
    int chosen = static_cast<int>(std::max_element(areas.begin(), areas.end()) - areas.begin());
    // The preferred vertex's part is kept unless it is a small appendage of the largest.
    const int own = preferred >= 0 ? label[preferred] : -1;
    if (own >= 0 && areas[own] >= preferredAreaFraction * areas[chosen])
    {
      chosen = own;
    }
    else
    {
      preferred = -1;
    }
    tip = farthest[chosen];
    std::vector<int> next;
    for (int v : kept)
    {
      if (label[v] == chosen)
      {
        next.push_back(v);
      }
    }
    kept.swap(next);
  }
  // PF_i itself when its part was never left: it is the branch's most prominent point there.
  return preferred >= 0 ? preferred : tip;
}

std::vector<int> ComputeBranchLoopVertices(
  const TriangleMesh& mesh, const std::vector<int>& segmentIds, int segmentId)
{
  std::vector<int> loop;
  for (int v = 0; v < mesh.GetNumberOfVertices(); ++v)
  {
    if (segmentIds[v] != segmentId)
    {
      continue;
    }
    for (const int* n = mesh.NeighborsBegin(v); n != mesh.NeighborsEnd(v); ++n)
    {
      if (segmentIds[*n] == 0)
      {
        loop.push_back(v);
        break;
      }
    }
  }
  return loop;
}

std::vector<ContourPolyline> ExtractIsoContours(const TriangleMesh& mesh,
  const std::vector<double>& field, double level, const std::vector<int>* triangles)
{
  // Crossing points are keyed by their undirected edge so that the two triangles sharing an
  // edge produce the same point, which chains the segments.
  std::unordered_map<std::uint64_t, int> pointOfEdge;
  std::vector<Eigen::Vector3d> points;
  std::vector<int> aboveVertices;
  std::vector<std::array<int, 2>> links;
  auto crossing = [&](int a, int b)
  {
    const std::uint64_t key = UndirectedEdgeKey(a, b);
    const auto found = pointOfEdge.find(key);
    if (found != pointOfEdge.end())
    {
      return found->second;
    }
    const double parameter = (level - field[a]) / (field[b] - field[a]);
    const int id = static_cast<int>(points.size());
    points.push_back((1.0 - parameter) * mesh.GetPoint(a) + parameter * mesh.GetPoint(b));
    aboveVertices.push_back(field[a] >= level ? a : b);
    links.push_back({ -1, -1 });
    pointOfEdge.emplace(key, id);
    return id;
  };
  auto link = [&](int from, int to)
  {
    // A third link only happens on non-manifold edges: drop it (the piece ends there).
    if (links[from][0] < 0)
    {
      links[from][0] = to;
    }
    else if (links[from][1] < 0)
    {
      links[from][1] = to;
    }
  };

  auto cut = [&](const std::array<int, 3>& triangle)
  {
    const double values[3] = { field[triangle[0]], field[triangle[1]], field[triangle[2]] };
    if (!std::isfinite(values[0]) || !std::isfinite(values[1]) || !std::isfinite(values[2]))
    {
      return;
    }
    int ends[2];
    int numberOfEnds = 0;
    for (int k = 0; k < 3; ++k)
    {
      const int a = triangle[k];
      const int b = triangle[(k + 1) % 3];
      if ((values[k] >= level) != (values[(k + 1) % 3] >= level))
      {
        ends[numberOfEnds++] = crossing(a, b);
      }
    }
    if (numberOfEnds == 2)
    {
      link(ends[0], ends[1]);
      link(ends[1], ends[0]);
    }
  };
  if (triangles)
  {
    for (const int t : *triangles)
    {
      cut(mesh.GetTriangle(t));
    }
  }
  else
  {
    for (const auto& triangle : mesh.GetTriangles())
    {
      cut(triangle);
    }
  }

  std::vector<ContourPolyline> pieces;
  std::vector<char> visited(points.size(), 0);
  auto walk = [&](int start)
  {
    ContourPolyline piece;
    int previous = -1;
    int current = start;
    while (current >= 0 && !visited[current])
    {
      visited[current] = 1;
      piece.Points.push_back(points[current]);
      piece.AboveVertices.push_back(aboveVertices[current]);
      const auto& next = links[current];
      const int candidate = next[0] != previous ? next[0] : next[1];
      previous = current;
      current = candidate;
    }
    piece.Closed = current == start && piece.Points.size() >= 3;
    pieces.push_back(std::move(piece));
  };
  // Open pieces first (start at an end), then the closed loops.
  for (int p = 0; p < static_cast<int>(points.size()); ++p)
  {
    if (!visited[p] && (links[p][0] < 0 || links[p][1] < 0))
    {
      walk(p);
    }
  }
  for (int p = 0; p < static_cast<int>(points.size()); ++p)
  {
    if (!visited[p])
    {
      walk(p);
    }
  }
  return pieces;
}

bool ComputePolylineCentroid(
  const ContourPolyline& polyline, Eigen::Vector3d& center, double& radius, double& length)
{
  SegmentAccumulator accumulator;
  const std::size_t n = polyline.Points.size();
  for (std::size_t i = 0; i + 1 < n; ++i)
  {
    accumulator.Add(polyline.Points[i], polyline.Points[i + 1]);
  }
  if (polyline.Closed && n >= 3)
  {
    accumulator.Add(polyline.Points[n - 1], polyline.Points[0]);
  }
  return accumulator.Compute(center, radius, length);
}

BranchRings ComputeNodeRings(const TriangleMesh& mesh, const std::vector<int>& segmentIds,
  int segmentId, int featurePoint, const std::vector<int>& loopVertices,
  const NodeRingParameters& parameters)
{
  BranchRings result;
  result.SegmentId = segmentId;
  result.FeaturePoint = featurePoint;
  if (static_cast<int>(segmentIds.size()) != mesh.GetNumberOfVertices())
  {
    result.Error = "segment ids do not match the number of vertices";
    return result;
  }
  if (segmentId < 1 || parameters.NumberOfNodeRings < 1)
  {
    result.Error = "segment id must be >= 1 and NumberOfNodeRings >= 1";
    return result;
  }
  if (featurePoint < 0 || featurePoint >= mesh.GetNumberOfVertices() ||
    segmentIds[featurePoint] != segmentId)
  {
    result.Error = "feature point is not a vertex of the branch";
    return result;
  }

  const std::vector<int> loop =
    loopVertices.empty() ? ComputeBranchLoopVertices(mesh, segmentIds, segmentId) : loopVertices;
  result.NumberOfLoopVertices = static_cast<int>(loop.size());
  if (loop.empty())
  {
    result.Error = "branch has no connecting ring (no vertex next to the core)";
    return result;
  }
  Eigen::Vector3d loopSum = Eigen::Vector3d::Zero();
  for (int v : loop)
  {
    loopSum += mesh.GetPoint(v);
  }
  result.LoopVertexCenter = loopSum / static_cast<double>(loop.size());
  ComputeLoopCurve(mesh, segmentIds, segmentId, result);

  // sp(v): geodesics restricted to S_i, on the sub-mesh of its triangles.
  const BranchSubMesh sub = BuildBranchSubMesh(mesh, segmentIds, segmentId);
  const int localFeature = sub.FromOriginal[featurePoint];
  // A branch too thin for rings (PF_i on no triangle of the branch: a strip of vertices along
  // the core, as on a cube's corners) is kept as its connecting ring's center, a stub the tree
  // joins to the core, rather than dropped: a mesh made only of such branches (a box) still has
  // a skeleton.
  if (localFeature < 0)
  {
    result.RingSource = featurePoint;
    result.Warning =
      "its feature point has no triangle inside the branch: the branch is its loop center only";
    result.Success = true;
    return result;
  }
  std::unique_ptr<GeodesicSolver> solver =
    CreateGeodesicSolver(parameters.Geodesic, sub.Mesh, parameters.GeodesicParameters);
  result.UsedGeodesic = parameters.Geodesic;
  if (!solver || !solver->IsValid())
  {
    result.Warning += std::string(GetGeodesicMethodName(parameters.Geodesic)) +
      " solver unavailable on the branch sub-mesh (" + (solver ? solver->GetError() : "") +
      "), used dijkstra";
    solver = CreateGeodesicSolver(GeodesicMethod::Dijkstra, sub.Mesh);
    result.UsedGeodesic = GeodesicMethod::Dijkstra;
  }
  // LOOP_i on the sub-mesh: a loop vertex with no triangle inside the branch has no index there.
  std::vector<int> allLocalLoop;
  for (int v : loop)
  {
    const int local = (v >= 0 && v < mesh.GetNumberOfVertices()) ? sub.FromOriginal[v] : -1;
    if (local >= 0)
    {
      allLocalLoop.push_back(local);
    }
  }
  // The ring source: PF_i, or the top of the branch's main part (FindMainTip).
  int localSource = localFeature;
  std::vector<double> fromAllLoop;
  if (parameters.RingsFromMainTip && !allLocalLoop.empty())
  {
    fromAllLoop = solver->Compute(allLocalLoop);
    const int tip = FindMainTip(sub.Mesh, fromAllLoop, sub.Mesh.ComputeVertexAreas(),
      parameters.NumberOfMainTipLevels, localFeature, parameters.MainTipAreaFraction);
    localSource = tip >= 0 ? tip : localFeature;
  }
  result.RingSource = sub.ToOriginal[localSource];
  const std::vector<double> distances = solver->Compute({ localSource });

  double minimum = Infinity;
  double maximum = -Infinity;
  int unreachable = static_cast<int>(loop.size() - allLocalLoop.size());
  std::vector<int> localLoop;
  for (int local : allLocalLoop)
  {
    const double d = distances[local];
    if (!std::isfinite(d))
    {
      ++unreachable;
      continue;
    }
    localLoop.push_back(local);
    minimum = std::min(minimum, d);
    maximum = std::max(maximum, d);
  }
  // Loop vertices that the branch's own triangles do not reach (corners of a jagged boundary
  // whose branch side is another piece) are left out of sp_min and sp_max, which the others
  // give; only a connecting ring mostly cut off from the feature point tells of a bad branch.
  if (2 * unreachable > static_cast<int>(loop.size()))
  {
    result.Warning += (result.Warning.empty() ? "" : "; ") + std::to_string(unreachable) +
      " of the " + std::to_string(loop.size()) +
      " vertices of its connecting ring cannot be reached from the feature point inside the branch";
  }
  if (!std::isfinite(minimum) || !(maximum > 0.0))
  {
    result.Error = "no connecting-ring vertex is reachable from the feature point";
    return result;
  }
  result.MinimumLoopDistance = minimum;
  result.MaximumLoopDistance = maximum;
  const int m = parameters.NumberOfNodeRings;

  // The ring field: sp itself, or its blend with the distance from the loop.
  std::vector<double> field = distances;
  result.LoopLevel = 0.5 * (minimum + maximum);
  if (parameters.Method == NodeRingMethod::LoopBlendedContours)
  {
    // The distance from all of LOOP_i is already known when every loop vertex is reachable.
    const std::vector<double> fromLoop =
      !fromAllLoop.empty() && localLoop.size() == allLocalLoop.size() ? fromAllLoop
                                                                      : solver->Compute(localLoop);
    for (std::size_t local = 0; local < field.size(); ++local)
    {
      const double sum = distances[local] + fromLoop[local];
      field[local] = std::isfinite(sum) && sum > 0.0 ? result.LoopLevel * distances[local] / sum
                                                     : std::numeric_limits<double>::quiet_NaN();
    }
  }
  for (int local = 0; local < sub.Mesh.GetNumberOfVertices(); ++local)
  {
    if (std::isfinite(distances[local]))
    {
      result.BranchVertices.push_back(sub.ToOriginal[local]);
      result.BranchDistances.push_back(distances[local]);
      result.RingField.push_back(field[local]);
    }
  }

  if (parameters.Method == NodeRingMethod::VertexBands)
  {
    ComputeVertexBandRings(sub.Mesh, distances, m, minimum, maximum, result.Rings);
    result.RingSpacing = minimum / (m + 1);
  }
  else
  {
    const double upperLevel = parameters.Method == NodeRingMethod::LoopBlendedContours
      ? result.LoopLevel
      : minimum + std::clamp(parameters.ContourLevelBlend, 0.0, 1.0) * (maximum - minimum);
    ComputeContourRings(sub.Mesh, field, m, upperLevel, localLoop, result.Rings);
    result.RingSpacing = upperLevel / (m + 1);
  }
  result.Success = true;
  return result;
}

} // namespace meshskeleton
