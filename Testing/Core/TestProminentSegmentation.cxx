// SPDX-License-Identifier: BSD-3-Clause
// The segmentation core (ConvexHull, FeaturePoints, ProminentSegmentation) on synthetic
// articulated shapes whose limbs are known (Testing/Support/ArticulatedShapes):
//  - the hull wrapper on degenerate input (flat, collinear, repeated, non-finite points);
//  - per shape (3, 5, 8 limbs; straight, bent, arc, folded; with and without noise; 3k-10k
//    vertices): as many feature points as limbs, every limb's tip region covered by one branch
//    holding exactly one feature point, which lies on that limb, different limbs in different
//    branches, the core connected, every branch connected and meeting the core along one ring.
// Geodesics come from the heat method, the embedding from ComputeLandmarkMDS (64 landmarks).
//
// Usage: TestProminentSegmentation [--quick]   (--quick: the first three shapes only)
#include "ArticulatedShapes.h"
#include "ConvexHull.h"
#include "GeodesicSolver.h"
#include "LandmarkMDS.h"
#include "MeshComponents.h"
#include "MeshSkeletonTestUtilities.h"
#include "MultiSourceGeodesics.h"
#include "ProminentSegmentation.h"
#include "TriangleMesh.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <string>
#include <vector>
#include <vtkPolyData.h>

using namespace meshskeleton;

namespace
{

void CheckConvexHull(testing::Checker& check)
{
  Eigen::MatrixX3d cube(27, 3);
  int row = 0;
  for (int a = 0; a < 3; ++a)
  {
    for (int b = 0; b < 3; ++b)
    {
      for (int c = 0; c < 3; ++c)
      {
        cube.row(row++) << a, b, c;
      }
    }
  }
  const ConvexHullResult box = ComputeConvexHullVertices(cube);
  check.True("hull of a 3x3x3 grid: its 8 corners",
    box.Success && box.VertexIds.size() == 8 && box.Dimension == 3);

  Eigen::MatrixX3d flat(9, 3);
  for (int i = 0; i < 9; ++i)
  {
    flat.row(i) << i % 3, i / 3, 0.0;
  }
  const ConvexHullResult square = ComputeConvexHullVertices(flat);
  check.True("flat 3x3 grid: 2-D hull with 4 corners",
    square.Success && square.Dimension == 2 && square.VertexIds.size() == 4,
    square.Error + " dimension " + std::to_string(square.Dimension));

  Eigen::MatrixX3d line(5, 3);
  for (int i = 0; i < 5; ++i)
  {
    line.row(i) << 1.0 * ((i * 3) % 5), 2.0 * ((i * 3) % 5), 0.5;
  }
  const ConvexHullResult segment = ComputeConvexHullVertices(line);
  check.True("collinear points: the two extremes",
    segment.Success && segment.Dimension == 1 && segment.VertexIds.size() == 2);

  const ConvexHullResult single = ComputeConvexHullVertices(Eigen::MatrixX3d::Ones(6, 3));
  check.True("repeated point: one vertex", single.Success && single.VertexIds.size() == 1);

  Eigen::MatrixX3d bad = cube;
  bad(4, 1) = std::nan("");
  const ConvexHullResult invalid = ComputeConvexHullVertices(bad);
  check.True(
    "non-finite coordinate: an error, no crash", !invalid.Success && !invalid.Error.empty());
  check.True("empty set: an error", !ComputeConvexHullVertices(Eigen::MatrixX3d(0, 3)).Success);
}

struct ShapeCase
{
  std::string Name;
  int NumberOfLimbs;
  synthetic::LimbPose Pose;
  double JointAngleDegrees;
  int TargetNumberOfVertices;
  double NoiseAmplitude;
};

/// S_MDS of `mesh` from heat-method rows: 64 landmarks, two per farthest-point round.
LandmarkMDSResult EmbedMesh(const TriangleMesh& mesh, const GeodesicSolver& solver)
{
  LandmarkMDSParameters parameters;
  parameters.LandmarksPerRound = 2;
  return ComputeLandmarkMDS(
    mesh.GetNumberOfVertices(),
    [&](int source, double* row)
    {
      const std::vector<double> distances = solver.Compute({ source });
      std::copy(distances.begin(), distances.end(), row);
    },
    [&](const std::vector<int>& sources, Eigen::MatrixXd& rows)
    { rows = ComputeSourceDistanceMatrix(solver, sources); },
    parameters);
}

/// Segments `shape` and checks it against its known limbs; returns the segmentation.
ProminentSegmentationResult CheckSegmentation(testing::Checker& check,
  const synthetic::ArticulatedShape& shape, bool expectNoDiscarded,
  const ProminentSegmentationParameters& segmentationParameters = {})
{
  using Clock = std::chrono::steady_clock;
  if (!check.True("shape built, closed, genus 0",
        shape.Success && shape.Topology.IsClosedGenusZero(),
        shape.Error + " chi " + std::to_string(shape.Topology.EulerCharacteristic)))
  {
    return {};
  }
  const int limbs = static_cast<int>(shape.Axes.size()) - 1;
  const TriangleMesh mesh = synthetic::ToTriangleMesh(shape.PolyData);
  const int count = mesh.GetNumberOfVertices();

  auto start = Clock::now();
  const auto solver = CreateGeodesicSolver(GeodesicMethod::Heat, mesh);
  const LandmarkMDSResult mds = EmbedMesh(mesh, *solver);
  const double mdsSeconds = std::chrono::duration<double>(Clock::now() - start).count();
  if (!check.True("MDS embedding", mds.Success, mds.Error))
  {
    return {};
  }

  start = Clock::now();
  const ProminentSegmentationResult segmentation = ComputeProminentSegmentation(
    mesh, mds.Points, mds.LandmarkDistances, solver.get(), segmentationParameters);
  const double segmentationSeconds = std::chrono::duration<double>(Clock::now() - start).count();
  if (!check.True("segmentation ran", segmentation.Success, segmentation.Error))
  {
    return segmentation;
  }
  std::printf("  %d vertices, geodesics+MDS %.2f s (stress %.3f), segmentation %.3f s "
              "(features %.3f, core %.3f, branches %.3f), %d core candidates\n",
    count, mdsSeconds, mds.NormalizedStressAfter, segmentationSeconds, segmentation.FeatureSeconds,
    segmentation.CoreSeconds, segmentation.BranchSeconds, segmentation.NumberOfCoreCandidates);

  std::cout << "  feature points (id: sum, prominence):";
  for (std::size_t f = 0; f < segmentation.FeaturePointIds.size(); ++f)
  {
    std::printf(" %d: %.3f, %.3f;", segmentation.FeaturePointIds[f],
      segmentation.FeaturePointSums[f], segmentation.FeaturePointProminences[f]);
  }
  std::cout << "\n";
  std::printf("  %zu discarded feature point(s)\n", segmentation.DiscardedFeaturePointIds.size());
  check.Equal("feature points of the branches = limbs",
    static_cast<int>(segmentation.FeaturePointIds.size()), limbs);
  if (expectNoDiscarded)
  {
    check.Equal("no discarded feature point",
      static_cast<int>(segmentation.DiscardedFeaturePointIds.size()), 0);
  }
  check.Equal("branches = limbs", segmentation.NumberOfBranches, limbs);

  // Each limb's tip region (last 20% of its axis) must be covered mostly by one branch, whose
  // feature point lies on that limb; limbs map to distinct branches.
  const std::vector<int>& label = segmentation.SegmentIds;
  std::map<int, int> branchOfLimb;
  bool tipsOk = true;
  bool distinct = true;
  std::string detail;
  for (int limb = 0; limb < limbs; ++limb)
  {
    std::map<int, int> votes;
    int limbVertices = 0;
    int tipVertices = 0;
    for (int v = 0; v < count; ++v)
    {
      if (shape.VertexLimb[v] == limb && shape.VertexLimbParameter[v] > 0.8)
      {
        ++votes[label[v]];
        ++tipVertices;
      }
    }
    int best = 0;
    int bestVotes = -1;
    for (const auto& [segment, number] : votes)
    {
      if (number > bestVotes)
      {
        best = segment;
        bestVotes = number;
      }
    }
    // Coverage of the limb beyond a third of its length by that branch.
    int covered = 0;
    for (int v = 0; v < count; ++v)
    {
      if (shape.VertexLimb[v] == limb && shape.VertexLimbParameter[v] > 0.33)
      {
        ++limbVertices;
        covered += label[v] == best && best > 0 ? 1 : 0;
      }
    }
    int featuresInBranch = 0;
    bool featureOnLimb = false;
    for (std::size_t f = 0; f < segmentation.FeaturePointIds.size(); ++f)
    {
      if (label[segmentation.FeaturePointIds[f]] == best && best > 0)
      {
        ++featuresInBranch;
        featureOnLimb = shape.VertexLimb[segmentation.FeaturePointIds[f]] == limb;
      }
    }
    const bool ok =
      best > 0 && featuresInBranch == 1 && featureOnLimb && 2 * bestVotes > tipVertices;
    tipsOk = tipsOk && ok;
    for (const auto& [otherLimb, otherBranch] : branchOfLimb)
    {
      distinct = distinct && (otherBranch != best || best == 0);
    }
    branchOfLimb[limb] = best;
    char line[200];
    std::snprintf(line, sizeof(line),
      "  limb %d: branch %d, tip %d/%d, limb beyond 1/3 covered %.0f%%, rings %d%s\n", limb, best,
      bestVotes, tipVertices, 100.0 * covered / std::max(1, limbVertices),
      best > 0 ? segmentation.NumberOfRings[best - 1] : 0, ok ? "" : "  <-- wrong");
    std::cout << line;
    if (!ok)
    {
      detail += " limb " + std::to_string(limb);
    }
  }
  check.True("each limb tip in one branch with exactly its own feature point", tipsOk, detail);
  check.True("limbs in distinct branches", distinct);

  int bodyVertices = 0;
  int bodyInCore = 0;
  for (int v = 0; v < count; ++v)
  {
    if (shape.VertexLimb[v] < 0)
    {
      ++bodyVertices;
      bodyInCore += label[v] == 0 ? 1 : 0;
    }
  }
  std::printf(
    "  body vertices in the core: %.0f%%\n", 100.0 * bodyInCore / std::max(1, bodyVertices));
  check.Equal("core connected", CountLabelPieces(mesh, label, 0), 1);
  bool branchesConnected = true;
  bool oneRing = true;
  for (int branch = 1; branch <= segmentation.NumberOfBranches; ++branch)
  {
    branchesConnected = branchesConnected && CountLabelPieces(mesh, label, branch) == 1;
    oneRing = oneRing && segmentation.NumberOfRings[branch - 1] == 1;
  }
  check.True("every branch connected", branchesConnected);
  check.True("every branch meets the core along one connecting ring", oneRing);
  return segmentation;
}

void CheckShape(testing::Checker& check, const ShapeCase& shapeCase)
{
  std::cout << shapeCase.Name << "\n";
  const synthetic::ArticulatedShape shape = synthetic::MakeArticulatedShape(
    synthetic::MakeStarParameters(shapeCase.NumberOfLimbs, shapeCase.Pose,
      shapeCase.JointAngleDegrees, shapeCase.TargetNumberOfVertices, shapeCase.NoiseAmplitude));
  // A limb folded at 150 degrees has a second maximum of the geodesic sum at the outside of its
  // elbow, a genuine hull vertex of S_MDS; its branch is joined to the tip's, which discards it.
  const bool folded =
    shapeCase.Pose == synthetic::LimbPose::Joint && shapeCase.JointAngleDegrees >= 120.0;
  CheckSegmentation(check, shape, !folded);
}

/// Same connectivity in two poses: both segment correctly, with the same feature points up to
/// a few edges (the embedding is pose-invariant).
void CheckPosePair(testing::Checker& check)
{
  std::cout << "pose pair: 5 limbs bent 20 and 80 degrees, 5k, same connectivity\n";
  const synthetic::PosePair pair = synthetic::MakePosePair(
    synthetic::MakeStarParameters(5, synthetic::LimbPose::Joint, 20.0, 5000),
    synthetic::MakeStarParameters(5, synthetic::LimbPose::Joint, 80.0, 5000));
  if (!check.True("pose pair built", pair.Success, pair.Error))
  {
    return;
  }
  const ProminentSegmentationResult first = CheckSegmentation(check, pair.PoseA, true);
  const ProminentSegmentationResult second = CheckSegmentation(check, pair.PoseB, true);
  if (!first.Success || !second.Success)
  {
    return;
  }
  const TriangleMesh mesh = synthetic::ToTriangleMesh(pair.PoseA.PolyData);
  const double edge = mesh.GetMeanEdgeLength();
  double worst = 0.0;
  for (int a : first.FeaturePointIds)
  {
    double nearest = 1e300;
    for (int b : second.FeaturePointIds)
    {
      nearest = std::min(nearest, (mesh.GetPoint(a) - mesh.GetPoint(b)).norm());
    }
    worst = std::max(worst, nearest);
  }
  check.True("feature points of both poses within 3 edges (pose A coordinates)",
    worst <= 3.0 * edge, "worst " + std::to_string(worst / edge) + " edges");
}

/// A small "ear" next to the root of a long limb. A large neighborhood (rho = 0.3 D) reaches
/// that limb, whose sums are larger, so the ear is shielded (the paper's section 6); the default
/// (0.1 D) and FineFeatures (0.04 D) find it, without a spurious feature on the body.
void CheckFineFeatures(testing::Checker& check)
{
  std::cout << "fine features: 4 limbs and a small ear (length 0.5, radius 0.15) 40 degrees from "
               "limb 0, 6k\n";
  synthetic::ArticulatedShapeParameters parameters =
    synthetic::MakeStarParameters(4, synthetic::LimbPose::Straight, 0.0, 6000);
  const Eigen::Vector3d limbDirection = parameters.Limbs[0].Direction.normalized();
  const Eigen::Vector3d side = limbDirection.cross(Eigen::Vector3d::UnitX()).normalized();
  const double angle = 40.0 * 3.14159265358979323846 / 180.0;
  synthetic::LimbSpecification ear;
  ear.Direction = std::cos(angle) * limbDirection + std::sin(angle) * side;
  ear.Length = 0.5;
  ear.RootRadius = ear.TipRadius = 0.15;
  parameters.Limbs.push_back(ear);
  const synthetic::ArticulatedShape shape = synthetic::MakeArticulatedShape(parameters);
  const TriangleMesh mesh = synthetic::ToTriangleMesh(shape.PolyData);
  const auto solver = CreateGeodesicSolver(GeodesicMethod::Heat, mesh);
  const LandmarkMDSResult mds = EmbedMesh(mesh, *solver);
  FeaturePointParameters coarse;
  coarse.NeighborhoodFraction = 0.3;
  FeaturePointParameters standard;
  FeaturePointParameters fine;
  fine.FineFeatures = true;
  const FeaturePointResult coarseResult =
    ComputeFeaturePoints(mesh, mds.Points, mds.LandmarkDistances, coarse);
  const FeaturePointResult standardResult =
    ComputeFeaturePoints(mesh, mds.Points, mds.LandmarkDistances, standard);
  const FeaturePointResult fineResult =
    ComputeFeaturePoints(mesh, mds.Points, mds.LandmarkDistances, fine);
  auto onEar = [&](const FeaturePointResult& result)
  {
    return std::count_if(result.FeaturePointIds.begin(), result.FeaturePointIds.end(),
      [&](int v) { return shape.VertexLimb[v] == 4; });
  };
  for (const FeaturePointResult* result : { &coarseResult, &standardResult, &fineResult })
  {
    std::cout << "  "
              << (result == &coarseResult    ? "rho 0.3 D"
                     : result == &fineResult ? "fine"
                                             : "default")
              << " (limb, parameter, sum, prominence):";
    for (std::size_t f = 0; f < result->FeaturePointIds.size(); ++f)
    {
      const int v = result->FeaturePointIds[f];
      std::printf(" (%d, %.2f, %.3f, %.3f)", shape.VertexLimb[v], shape.VertexLimbParameter[v],
        result->FeaturePointSums[f], result->FeaturePointProminences[f]);
    }
    std::cout << "\n";
  }
  std::printf("  rho 0.3 D: %zu feature points (%ld on the ear)\n",
    coarseResult.FeaturePointIds.size(), onEar(coarseResult));
  check.True("default: one feature point per limb and ear",
    standardResult.FeaturePointIds.size() == 5 && onEar(standardResult) == 1);
  check.True("fine features: one feature point per limb and ear",
    fineResult.FeaturePointIds.size() == 5 && onEar(fineResult) == 1);
  ProminentSegmentationParameters fineSegmentation;
  fineSegmentation.FeaturePoints.FineFeatures = true;
  CheckSegmentation(check, shape, true, fineSegmentation);
}

} // namespace

int main(int argc, char* argv[])
{
  const bool quick = argc > 1 && std::string(argv[1]) == "--quick";
  testing::Checker check("TestProminentSegmentation");
  CheckConvexHull(check);

  using synthetic::LimbPose;
  const std::vector<ShapeCase> cases = {
    { "3 straight limbs, 3k", 3, LimbPose::Straight, 0.0, 3000, 0.0 },
    { "5 limbs bent 70 degrees at a joint, 5k", 5, LimbPose::Joint, 70.0, 5000, 0.0 },
    { "8 straight limbs, noise 0.3 edge, 6k", 8, LimbPose::Straight, 0.0, 6000, 0.3 },
    { "5 limbs arc 90 degrees, noise 0.3 edge, 10k", 5, LimbPose::Arc, 90.0, 10000, 0.3 },
    { "3 limbs folded 150 degrees, 5k", 3, LimbPose::Joint, 150.0, 5000, 0.0 },
    { "8 limbs bent 60 degrees, 8k", 8, LimbPose::Joint, 60.0, 8000, 0.0 },
  };
  for (std::size_t i = 0; i < cases.size() && (!quick || i < 3); ++i)
  {
    CheckShape(check, cases[i]);
  }
  if (!quick)
  {
    CheckPosePair(check);
    CheckFineFeatures(check);
  }
  return check.Result();
}
