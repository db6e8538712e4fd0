// SPDX-License-Identifier: BSD-3-Clause
#include "SkeletonStage.h"

#include "InsideMesh.h"
#include "Timer.h"
#include "TriangleMesh.h"
#include "TrunkPieces.h"

#include <algorithm>
#include <cmath>

namespace meshskeleton
{

namespace
{

/// Moves `point` inside when it is outside the mesh or nearer to the surface than the depth that
/// MovePointInside accepts; returns true when it moved.
bool KeepPointInside(const InsideMeshTester& tester, Eigen::Vector3d& point,
  const std::vector<int>& ringVertices, const Eigen::Vector3d* hint = nullptr)
{
  if (ringVertices.size() < 3)
  {
    return false;
  }
  const MovePointInsideResult moved = MovePointInside(tester, point, ringVertices, {}, hint);
  if (moved.Success && moved.Moved)
  {
    point = moved.Point;
    return true;
  }
  return false;
}

/// An edge split by RepairTreeOutside may get at most this much longer.
constexpr double MaximumSplitDetour = 1.5;

/// The progress share of the branches; the core and the joining take the rest.
constexpr double BranchShare = 2.0 / 3.0;

/// Nodes the joining left outside (a loop center off the axis of a limb that leaves the body
/// obliquely, a junction smoothed over a concave gap) are pushed back inside by their radius;
/// then every edge whose samples leave the mesh is split at its middle, pushed inside too, up to
/// `maximumDepth` times (6: at 3, the chords across the dino's tight knees left 2.5% of its
/// skeleton outside, with the rings that reach the loop; at 6, 1.0%). A middle is pushed only 0.3
/// radii deep (the depth MovePointInside asks of a center): an edge that grazes the crease between
/// a limb and the body needs no more, and a middle pushed a whole radius went to the far side of
/// the body's junction (a synthetic pose pair's link zigzagged over 1.05 units instead of 0.46).
/// A split whose pushed middle would make its edge over MaximumSplitDetour times longer is not
/// made: across a thin, curved part it starts a zigzag (the root of TOSCA centaur0's tail, 27
/// units of zigzag over a 100-unit tail), and the edge grazing the surface is the lesser harm.
/// Returns the number of nodes moved or added.
int RepairTreeOutside(
  SkeletonTree& tree, const InsideMeshTester& tester, double sampleSpacing, int maximumDepth = 6)
{
  int repaired = 0;
  auto radiusOf = [&tree](int node)
  { return node < static_cast<int>(tree.Radii.size()) ? tree.Radii[node] : 0.0; };
  for (int node = 0; node < tree.GetNumberOfNodes(); ++node)
  {
    if (!tester.IsInside(tree.Points[node]) &&
      PushPointInside(tester, tree.Points[node], radiusOf(node)))
    {
      ++repaired;
    }
  }
  auto edgeLeaves = [&](const Eigen::Vector3d& a, const Eigen::Vector3d& b)
  {
    const int samples = std::min(1000, static_cast<int>((b - a).norm() / sampleSpacing));
    for (int k = 1; k < samples; ++k)
    {
      if (!tester.IsInside(a + (static_cast<double>(k) / samples) * (b - a)))
      {
        return true;
      }
    }
    return false;
  };
  // Edges to check, with their remaining split depth.
  std::vector<std::pair<std::size_t, int>> pending;
  for (std::size_t e = 0; e < tree.Edges.size(); ++e)
  {
    pending.emplace_back(e, maximumDepth);
  }
  while (!pending.empty())
  {
    const auto [edge, depth] = pending.back();
    pending.pop_back();
    const int a = tree.Edges[edge][0];
    const int b = tree.Edges[edge][1];
    if (depth <= 0 || !edgeLeaves(tree.Points[a], tree.Points[b]))
    {
      continue;
    }
    const Eigen::Vector3d halfway = 0.5 * (tree.Points[a] + tree.Points[b]);
    Eigen::Vector3d middle = halfway;
    const double radius = 0.5 * (radiusOf(a) + radiusOf(b));
    if (!tester.IsInside(middle))
    {
      if (!PushPointInside(tester, middle, 0.3 * radius))
      {
        continue;
      }
      // Pushed next to an end (the nearest surface point is a crease by that end), the split
      // would only repeat the edge: push a whole radius deep instead.
      const double quarter = 0.25 * (tree.Points[b] - tree.Points[a]).norm();
      Eigen::Vector3d deeper = halfway;
      if (((middle - tree.Points[a]).norm() < quarter ||
            (middle - tree.Points[b]).norm() < quarter) &&
        PushPointInside(tester, deeper, radius))
      {
        middle = deeper;
      }
    }
    // A middle pushed to the far side of a thin, curved part starts a zigzag (see above).
    const Eigen::Vector3d& pointA = tree.Points[a];
    const Eigen::Vector3d& pointB = tree.Points[b];
    if ((middle - pointA).norm() + (pointB - middle).norm() >
      MaximumSplitDetour * (pointB - pointA).norm())
    {
      continue;
    }
    const int added = tree.GetNumberOfNodes();
    tree.Points.push_back(middle);
    if (!tree.Radii.empty())
    {
      tree.Radii.push_back(radius);
    }
    tree.SegmentIds.push_back(tree.EdgeSegmentIds[edge]);
    tree.NodeTypes.push_back(SkeletonNodeInterior);
    tree.Edges[edge] = { a, added };
    tree.Edges.push_back({ added, b });
    tree.EdgeSegmentIds.push_back(tree.EdgeSegmentIds[edge]);
    pending.emplace_back(edge, depth - 1);
    pending.emplace_back(tree.Edges.size() - 1, depth - 1);
    ++repaired;
  }
  return repaired;
}

} // namespace

SkeletonStageResult ComputeSkeletonStage(const TriangleMesh& mesh,
  const ProminentSegmentationResult& segmentation, const SkeletonStageParameters& parameters,
  const ProgressFunction& progress, const Eigen::MatrixX3d* embedding,
  const ParallelFor& parallelFor)
{
  SkeletonStageResult result;
  auto fail = [&result](const std::string& error)
  {
    result.Success = false;
    result.Error = error;
    return result;
  };
  const int numberOfVertices = mesh.GetNumberOfVertices();
  if (static_cast<int>(segmentation.SegmentIds.size()) != numberOfVertices ||
    static_cast<int>(segmentation.ConnectingRing.size()) != numberOfVertices)
  {
    return fail("The segmentation must have one segment id and one connecting ring per vertex.");
  }

  // Branch skeletons from the node rings (section 5.2).
  const Timer timer;
  const InsideMeshTester tester(mesh, parallelFor);
  std::vector<SkeletonCurve> branchCurves;
  const int numberOfBranches = segmentation.NumberOfBranches;
  // LOOP_i of every branch in one pass over the vertices.
  std::vector<std::vector<int>> loops(numberOfBranches + 1);
  for (int vertex = 0; vertex < numberOfVertices; ++vertex)
  {
    const int ring = segmentation.ConnectingRing[vertex];
    if (ring > 0 && ring <= numberOfBranches)
    {
      loops[ring].push_back(vertex);
    }
  }
  // What one branch gives; the branches run concurrently and are gathered in their order.
  struct BranchOutcome
  {
    std::vector<std::string> Warnings;
    bool Success = false;
    BranchPolyline Polyline;
    bool MovedRingSource = false;
    int NumberOfPointsMovedInside = 0;
  };
  auto computeBranch = [&](int branch, BranchOutcome& outcome)
  {
    const std::string name = "branch " + std::to_string(branch);
    const int featurePoint = branch <= static_cast<int>(segmentation.FeaturePointIds.size())
      ? segmentation.FeaturePointIds[branch - 1]
      : -1;
    if (featurePoint < 0 || featurePoint >= numberOfVertices)
    {
      outcome.Warnings.push_back(name + " has no feature point: no skeleton.");
      return;
    }
    const std::vector<int>& loopVertices = loops[branch];
    const BranchRings rings = ComputeNodeRings(
      mesh, segmentation.SegmentIds, branch, featurePoint, loopVertices, parameters.NodeRings);
    if (!rings.Warning.empty())
    {
      outcome.Warnings.push_back(name + ": " + rings.Warning);
    }
    if (!rings.Success)
    {
      outcome.Warnings.push_back(name + " has no node rings: " + rings.Error);
      return;
    }
    outcome.MovedRingSource = rings.RingSource != featurePoint;
    // A branch whose tip lies in a cavity starts where its rings first enclose the solid.
    const int firstRing = parameters.KeepInside
      ? FindFirstSolidRing(
          rings, [&tester](const Eigen::Vector3d& p) { return tester.IsInside(p); })
      : 0;
    BranchPolyline& polyline = outcome.Polyline;
    polyline = BuildBranchSkeleton(mesh, rings, parameters.Branches, firstRing);
    if (!polyline.Warning.empty())
    {
      outcome.Warnings.push_back(name + ": " + polyline.Warning);
    }
    if (!polyline.Success)
    {
      outcome.Warnings.push_back(name + " has no skeleton: " + polyline.Error);
      return;
    }
    if (parameters.KeepInside)
    {
      // The vertices of the branch in the band of each ring's level stand for the ring.
      const double spacing = rings.RingSpacing;
      for (std::size_t point = 0; point < polyline.Points.size(); ++point)
      {
        const int ring = polyline.RingIndices[point];
        std::vector<int> ringVertices;
        if (ring < 0)
        {
          ringVertices = loopVertices;
        }
        else
        {
          const double level = rings.Rings[ring].Level;
          for (std::size_t k = 0; k < rings.BranchVertices.size(); ++k)
          {
            if (std::abs(rings.RingField[k] - level) <= 0.5 * spacing)
            {
              ringVertices.push_back(rings.BranchVertices[k]);
            }
          }
        }
        // The previous center hints where to go, so that successive moves stay on one side.
        const Eigen::Vector3d* hint = point > 0 ? &polyline.Points[point - 1] : nullptr;
        outcome.NumberOfPointsMovedInside +=
          KeepPointInside(tester, polyline.Points[point], ringVertices, hint) ? 1 : 0;
      }
    }
    outcome.Success = true;
  };
  std::vector<BranchOutcome> outcomes(numberOfBranches);
  RunParallelFor(parallelFor, numberOfBranches,
    [&](std::int64_t begin, std::int64_t end)
    {
      for (std::int64_t index = begin; index < end; ++index)
      {
        computeBranch(static_cast<int>(index) + 1, outcomes[index]);
      }
    });
  if (progress && !progress(BranchShare))
  {
    return fail("aborted");
  }
  for (int branch = 1; branch <= numberOfBranches; ++branch)
  {
    BranchOutcome& outcome = outcomes[branch - 1];
    result.Warnings.insert(result.Warnings.end(), outcome.Warnings.begin(), outcome.Warnings.end());
    result.NumberOfMovedRingSources += outcome.MovedRingSource ? 1 : 0;
    result.NumberOfCavityRings += outcome.Polyline.NumberOfCavityRings;
    if (!outcome.Success)
    {
      continue;
    }
    result.NumberOfPointsMovedInside += outcome.NumberOfPointsMovedInside;
    SkeletonCurve curve;
    curve.Points = outcome.Polyline.Points;
    curve.Radii = outcome.Polyline.Radii;
    curve.SegmentId = branch;
    branchCurves.push_back(std::move(curve));
    result.Branches.push_back(std::move(outcome.Polyline));
  }

  // The core's curve (section 5.3): principal curve through its central-ring centers.
  std::vector<int> coreVertices;
  std::vector<Eigen::Vector3d> corePositions;
  const std::vector<double> areas = mesh.ComputeVertexAreas();
  Eigen::Vector3d coreCenter = Eigen::Vector3d::Zero();
  double coreArea = 0.0;
  for (int vertex = 0; vertex < numberOfVertices; ++vertex)
  {
    if (segmentation.SegmentIds[vertex] == 0)
    {
      coreVertices.push_back(vertex);
      corePositions.push_back(mesh.GetPoint(vertex));
      coreCenter += areas[vertex] * mesh.GetPoint(vertex);
      coreArea += areas[vertex];
    }
  }
  if (coreVertices.empty())
  {
    return fail("The segmentation left no core.");
  }
  coreCenter /= coreArea > 0.0 ? coreArea : 1.0;
  result.CoreCenterInside = tester.IsInside(coreCenter);
  SkeletonCurve& core = result.Core;
  core.SegmentId = 0;
  // Cut on S_MDS, the rings cross the core's intrinsic long axis in every pose (a centaur's
  // L-shaped core otherwise gets slabs across its chord, centers on a straight line).
  std::vector<Eigen::Vector3d> embeddedCore;
  if (embedding && embedding->rows() == numberOfVertices)
  {
    for (int vertex : coreVertices)
    {
      embeddedCore.push_back(embedding->row(vertex).transpose());
    }
  }
  const CentralRingsResult centralRings = embeddedCore.empty()
    ? ComputeCentralRings(corePositions, parameters.CentralRings)
    : ComputeCentralRings(embeddedCore, parameters.CentralRings, &corePositions);
  // A round core has no axis of its own: its longest principal axis is picked by the few
  // vertices the branches' loops happen to leave, and changes from one pose to the next. Its
  // roundness is judged on area-weighted moments, so that the sampling does not decide (a UV
  // sphere's crowded poles); the rings keep the paper's vertex moments.
  std::vector<double> coreAreas;
  for (int vertex : coreVertices)
  {
    coreAreas.push_back(areas[vertex]);
  }
  const PrincipalAxes shape =
    ComputePrincipalAxes(embeddedCore.empty() ? corePositions : embeddedCore, &coreAreas);
  const Eigen::Vector3d deviations = shape.Success ? shape.Deviations : centralRings.AxisDeviations;
  const bool roundCore =
    centralRings.Success && deviations(0) < parameters.RoundCoreAxisRatio * deviations(1);
  // The rings the trunk runs through, each reduced to the trunk's piece (TrunkPieces.h); all of
  // them, whole, when the trunk cannot be followed.
  std::vector<Eigen::Vector3d> trunkCenters;
  std::vector<double> trunkRadii, trunkWeights;
  std::vector<std::vector<int>> trunkVertices; // mesh vertex ids per trunk ring
  if (centralRings.Success && !roundCore)
  {
    const int numberOfRings = static_cast<int>(centralRings.Centers.size());
    const TrunkPiecesResult trunk = FollowTrunkPieces(mesh, coreVertices, centralRings.RingOfVertex,
      numberOfRings, areas, segmentation.SegmentIds, parameters.Trunk);
    for (int ring = 0; ring < numberOfRings; ++ring)
    {
      std::vector<int> vertices;
      if (trunk.Success)
      {
        for (int k : trunk.PieceVertices[ring])
        {
          vertices.push_back(coreVertices[k]);
        }
      }
      else
      {
        for (std::size_t k = 0; k < coreVertices.size(); ++k)
        {
          if (centralRings.RingOfVertex[k] == ring)
          {
            vertices.push_back(coreVertices[k]);
          }
        }
      }
      if (vertices.empty())
      {
        continue;
      }
      Eigen::Vector3d center = Eigen::Vector3d::Zero();
      for (int vertex : vertices)
      {
        center += mesh.GetPoint(vertex);
      }
      center /= static_cast<double>(vertices.size());
      double radius = 0.0;
      for (int vertex : vertices)
      {
        radius += (mesh.GetPoint(vertex) - center).norm();
      }
      trunkCenters.push_back(center);
      trunkRadii.push_back(radius / static_cast<double>(vertices.size()));
      trunkWeights.push_back(static_cast<double>(vertices.size()));
      trunkVertices.push_back(std::move(vertices));
    }
  }
  if (trunkCenters.size() >= 2)
  {
    const PrincipalCurveResult curve =
      FitPrincipalCurve(trunkCenters, trunkWeights, parameters.CoreCurve);
    core.Points = curve.Success && curve.Polyline.size() >= 2 ? curve.Polyline : trunkCenters;
    // Each core point takes the radius and the vertices of its nearest trunk ring.
    std::vector<std::size_t> nearestRings;
    for (const Eigen::Vector3d& point : core.Points)
    {
      std::size_t nearest = 0;
      for (std::size_t ring = 1; ring < trunkCenters.size(); ++ring)
      {
        if ((trunkCenters[ring] - point).squaredNorm() <
          (trunkCenters[nearest] - point).squaredNorm())
        {
          nearest = ring;
        }
      }
      nearestRings.push_back(nearest);
      core.Radii.push_back(trunkRadii[nearest]);
    }
    if (parameters.KeepInside && core.Points.size() >= 2)
    {
      // An end outside slides back along the curve rather than across it (SlidePointInside),
      // to the depth MovePointInside asks of a center.
      const MovePointInsideParameters moveParameters;
      for (const std::size_t end : { std::size_t(0), core.Points.size() - 1 })
      {
        const std::size_t neighbor = end == 0 ? 1 : end - 1;
        if (!tester.IsInside(core.Points[end]) &&
          SlidePointInside(tester, core.Points[end], core.Points[neighbor],
            moveParameters.MinimumRelativeDepth * core.Radii[end]))
        {
          ++result.NumberOfPointsMovedInside;
        }
      }
      for (std::size_t index = 0; index < core.Points.size(); ++index)
      {
        result.NumberOfPointsMovedInside +=
          KeepPointInside(tester, core.Points[index], trunkVertices[nearestRings[index]]) ? 1 : 0;
      }
    }
  }
  else
  {
    double radius = 0.0;
    for (const Eigen::Vector3d& position : corePositions)
    {
      radius += (position - coreCenter).norm();
    }
    core.Points = { coreCenter };
    core.Radii = { radius / static_cast<double>(corePositions.size()) };
    if (parameters.KeepInside)
    {
      result.NumberOfPointsMovedInside +=
        KeepPointInside(tester, core.Points[0], coreVertices) ? 1 : 0;
    }
  }

  // One tree (section 5.3's joining, with the trimming and smoothing section 7 asks for).
  result.Tree = JoinSkeleton(branchCurves, core, parameters.Tree);
  const double sampleSpacing =
    std::max(1e-12, parameters.InsideSampleSpacing * mesh.GetBoundingBoxDiagonal());
  if (parameters.KeepInside)
  {
    result.NumberOfPointsMovedInside += RepairTreeOutside(result.Tree, tester, sampleSpacing);
  }
  // Last, so that the splits of the repair are faired too; it keeps every node inside itself.
  FairSkeletonTree(
    result.Tree, tester, mesh.GetBoundingBoxDiagonal(), parameters.Fairing, parallelFor);
  result.TreeStatistics = ComputeSkeletonTreeStatistics(result.Tree, parameters.Tree);
  const SkeletonSamples samples = ResampleSkeletonTree(result.Tree, sampleSpacing);
  if (!samples.Points.empty())
  {
    const std::vector<double> winding = tester.ComputeWindingNumbers(samples.Points);
    const auto inside =
      std::count_if(winding.begin(), winding.end(), [](double w) { return w > 0.5; });
    result.InsideFraction = static_cast<double>(inside) / static_cast<double>(winding.size());
  }
  result.SkeletonSeconds = timer.GetSeconds();
  if (progress)
  {
    progress(1.0);
  }
  result.Success = true;
  return result;
}

} // namespace meshskeleton
