// SPDX-License-Identifier: BSD-3-Clause
// The boundary refinement core (BoundaryRefinement.h) on synthetic shapes:
//  - a straight limb joined to a sphere by a sharp union (a concave crease where the cylinder
//    meets the sphere), labeled with a jagged saw-tooth boundary above the crease: the
//    refinement moves the ring onto the crease (ring vertices within a few edges of the true
//    junction, the ring length close to the crease circle's), the invariants hold;
//  - a sphere with a jagged cap (no concavity anywhere): the refinement is harmless (invariants
//    hold, the cap keeps its feature point and most of its area, the ring does not get longer);
//  - bad input: an error, no crash;
//  - the segmentation stage with RefineBoundaries on star shapes (straight, bent, noisy; the
//    inversion and the flipping core): as
//    many feature points and branches as limbs, each limb tip in its own branch, the core and
//    every branch connected, one ring per branch, and the rings not longer than before.
#include "ArticulatedShapes.h"
#include "BoundaryRefinement.h"
#include "MeshComponents.h"
#include "MeshSkeletonTestUtilities.h"
#include "ProminentSegmentation.h"
#include "SegmentationStage.h"
#include "SyntheticMeshes.h"
#include "TriangleMesh.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <string>
#include <vector>
#include <vtkPolyData.h>

using namespace meshskeleton;

namespace
{

constexpr double Pi = 3.14159265358979323846;

/// Core and every branch connected, one ring per branch, each feature point in its branch.
void CheckInvariants(testing::Checker& check, const std::string& prefix, const TriangleMesh& mesh,
  const std::vector<int>& featurePointIds, const std::vector<int>& labels)
{
  const int branches = static_cast<int>(featurePointIds.size());
  const std::vector<int> rings =
    CountConnectingRings(mesh, ComputeConnectingRings(mesh, labels), branches);
  bool ok = CountLabelPieces(mesh, labels, 0) == 1;
  std::string detail = "core pieces " + std::to_string(CountLabelPieces(mesh, labels, 0));
  for (int b = 1; b <= branches; ++b)
  {
    const int pieces = CountLabelPieces(mesh, labels, b);
    ok = ok && pieces == 1 && rings[b - 1] == 1 && labels[featurePointIds[b - 1]] == b;
    detail += "; branch " + std::to_string(b) + ": " + std::to_string(pieces) + " piece(s), " +
      std::to_string(rings[b - 1]) + " ring(s)";
  }
  check.True(
    prefix + ": core and branches connected, one ring each, feature points kept", ok, detail);
}

/// The direction, axial coordinate t = x . d and angle about the axis of a vertex.
struct LimbFrame
{
  Eigen::Vector3d Axis;
  Eigen::Vector3d U;
  Eigen::Vector3d V;
  double Axial(const Eigen::Vector3d& p) const { return p.dot(this->Axis); }
  double Angle(const Eigen::Vector3d& p) const
  {
    return std::atan2(p.dot(this->V), p.dot(this->U));
  }
};

LimbFrame MakeFrame(const Eigen::Vector3d& direction)
{
  LimbFrame frame;
  frame.Axis = direction.normalized();
  frame.U = frame.Axis.unitOrthogonal();
  frame.V = frame.Axis.cross(frame.U);
  return frame;
}

/// Saw-tooth threshold along the axis: between low and high, `teeth` teeth around the axis.
double SawTooth(double angle, double low, double high, int teeth)
{
  const double phase = std::fmod((angle + Pi) * teeth / (2.0 * Pi), 1.0);
  return low + (high - low) * (phase < 0.5 ? 2.0 * phase : 2.0 - 2.0 * phase);
}

void CheckCreasedLimb(testing::Checker& check)
{
  std::printf("limb on a sphere with a sharp crease, jagged initial ring above it\n");
  synthetic::ArticulatedShapeParameters parameters;
  synthetic::LimbSpecification limb;
  limb.Direction = Eigen::Vector3d(1.0, 0.3, 0.2).normalized();
  limb.Length = 2.0;
  limb.RootRadius = limb.TipRadius = 0.35;
  parameters.Limbs.push_back(limb);
  parameters.BlendFraction = 0.0; // sharp union: a concave crease at the junction
  parameters.TargetNumberOfVertices = 6000;
  const synthetic::ArticulatedShape shape = synthetic::MakeArticulatedShape(parameters);
  if (!check.True("shape built, closed, genus 0",
        shape.Success && shape.Topology.IsClosedGenusZero(), shape.Error))
  {
    return;
  }
  const TriangleMesh mesh = synthetic::ToTriangleMesh(shape.PolyData);
  const int count = mesh.GetNumberOfVertices();
  const LimbFrame frame = MakeFrame(limb.Direction);
  // The crease: the circle where the cylinder of radius r meets the unit sphere.
  const double crease = std::sqrt(1.0 - limb.RootRadius * limb.RootRadius);
  const double edge = mesh.GetMeanEdgeLength();

  std::vector<int> labels(count, 0);
  int feature = 0;
  for (int v = 0; v < count; ++v)
  {
    const Eigen::Vector3d& p = mesh.GetPoint(v);
    const double threshold = SawTooth(frame.Angle(p), crease + 0.15, crease + 0.55, 5);
    labels[v] = frame.Axial(p) > threshold ? 1 : 0;
    feature = frame.Axial(p) > frame.Axial(mesh.GetPoint(feature)) ? v : feature;
  }
  const std::vector<int> features = { feature };
  CheckInvariants(check, "initial jagged labels", mesh, features, labels);

  auto ringSpread = [&](const std::vector<int>& label, double& meanOffset, double& worstOffset)
  {
    const std::vector<int> ring = ComputeConnectingRings(mesh, label);
    double sum = 0.0;
    int number = 0;
    worstOffset = 0.0;
    for (int v = 0; v < count; ++v)
    {
      if (ring[v] == 1)
      {
        const double offset = std::abs(frame.Axial(mesh.GetPoint(v)) - crease);
        sum += offset;
        worstOffset = std::max(worstOffset, offset);
        ++number;
      }
    }
    meanOffset = number > 0 ? sum / number : 1e300;
  };
  double meanBefore = 0.0;
  double worstBefore = 0.0;
  ringSpread(labels, meanBefore, worstBefore);

  std::vector<int> triangles;
  const BoundaryRefinementResult result = RefineBoundaries(mesh, features, labels, triangles);
  if (!check.True("refinement ran", result.Success, result.Error))
  {
    return;
  }
  double meanAfter = 0.0;
  double worstAfter = 0.0;
  ringSpread(labels, meanAfter, worstAfter);
  const double circle = 2.0 * Pi * limb.RootRadius;
  std::printf("  %d vertices, mean edge %.4f, %.4f s; ring length %.3f -> %.3f (crease circle "
              "%.3f); ring offset from the crease: mean %.3f -> %.3f, worst %.3f -> %.3f\n",
    count, edge, result.Seconds, result.RingLengthsBefore[0], result.RingLengthsAfter[0], circle,
    meanBefore, meanAfter, worstBefore, worstAfter);
  check.Equal("the branch was refined", result.NumberOfRefinedBranches, 1);
  check.Equal("no branch rejected", result.NumberOfRejectedBranches, 0);
  CheckInvariants(check, "refined labels", mesh, features, labels);
  check.True("ring shorter than half the jagged one",
    result.RingLengthsAfter[0] < 0.5 * result.RingLengthsBefore[0]);
  check.True("ring length within 25% of the crease circle",
    std::abs(result.RingLengthsAfter[0] - circle) < 0.25 * circle,
    std::to_string(result.RingLengthsAfter[0]) + " vs " + std::to_string(circle));
  check.True("ring vertices on the crease: mean offset below 1.5 edges", meanAfter < 1.5 * edge,
    std::to_string(meanAfter / edge) + " edges");
  check.True("ring vertices on the crease: worst offset below 4 edges", worstAfter < 4.0 * edge,
    std::to_string(worstAfter / edge) + " edges");
  // Triangle labels follow the cut: every face beyond the crease by two edges is the branch's.
  int wrong = 0;
  for (int t = 0; t < mesh.GetNumberOfTriangles(); ++t)
  {
    const auto& c = mesh.GetTriangle(t);
    const double axial = (frame.Axial(mesh.GetPoint(c[0])) + frame.Axial(mesh.GetPoint(c[1])) +
                           frame.Axial(mesh.GetPoint(c[2]))) /
      3.0;
    wrong += (axial > crease + 2.0 * edge && triangles[t] != 1) ||
        (axial < crease - 2.0 * edge && triangles[t] != 0)
      ? 1
      : 0;
  }
  check.Equal("triangles more than two edges from the crease on their side", wrong, 0);

  // A second pass starts from the crease and finds it again.
  const std::vector<int> refined = labels;
  std::vector<int> refinedTriangles = triangles;
  const BoundaryRefinementResult again = RefineBoundaries(mesh, features, labels, refinedTriangles);
  int moved = 0;
  for (int v = 0; v < count; ++v)
  {
    moved += labels[v] != refined[v] ? 1 : 0;
  }
  std::printf("  second pass: ring %.3f -> %.3f, %d vertices changed\n", again.RingLengthsBefore[0],
    again.RingLengthsAfter[0], moved);
  check.True("a second pass keeps the ring on the crease (length within 5%)",
    again.Success &&
      std::abs(again.RingLengthsAfter[0] - result.RingLengthsAfter[0]) <
        0.05 * result.RingLengthsAfter[0]);
}

void CheckSphereCap(testing::Checker& check)
{
  std::printf("sphere with a jagged cap: no concavity\n");
  const TriangleMesh mesh = synthetic::MakeIcosphere(4);
  const int count = mesh.GetNumberOfVertices();
  const LimbFrame frame = MakeFrame(Eigen::Vector3d::UnitZ());
  std::vector<int> labels(count, 0);
  int feature = 0;
  for (int v = 0; v < count; ++v)
  {
    const Eigen::Vector3d& p = mesh.GetPoint(v);
    labels[v] = p.z() > SawTooth(frame.Angle(p), 0.3, 0.5, 4) ? 1 : 0;
    feature = p.z() > mesh.GetPoint(feature).z() ? v : feature;
  }
  const std::vector<int> features = { feature };
  const std::vector<int> initial = labels;
  const int capBefore = static_cast<int>(std::count(labels.begin(), labels.end(), 1));
  std::vector<int> triangles;
  const BoundaryRefinementResult result = RefineBoundaries(mesh, features, labels, triangles);
  if (!check.True("refinement ran", result.Success, result.Error))
  {
    return;
  }
  const int capAfter = static_cast<int>(std::count(labels.begin(), labels.end(), 1));
  std::printf("  %d vertices; cap %d -> %d vertices; ring %.3f -> %.3f; refined %d, rejected %d\n",
    count, capBefore, capAfter, result.RingLengthsBefore[0], result.RingLengthsAfter[0],
    result.NumberOfRefinedBranches, result.NumberOfRejectedBranches);
  CheckInvariants(check, "sphere cap", mesh, features, labels);
  check.True("ring not longer", result.RingLengthsAfter[0] <= result.RingLengthsBefore[0] * 1.001);
  check.True("cap keeps its size within 20-25%",
    capAfter >= capBefore * 4 / 5 && capAfter <= capBefore * 5 / 4);
}

void CheckBadInput(testing::Checker& check)
{
  std::printf("bad input\n");
  const TriangleMesh mesh = synthetic::MakeIcosphere(2);
  std::vector<int> labels(mesh.GetNumberOfVertices(), 0);
  std::vector<int> triangles;
  std::vector<int> shortLabels(3, 0);
  check.True("labels of the wrong size: an error",
    !RefineBoundaries(mesh, {}, shortLabels, triangles).Success);
  check.True("feature point outside its branch: an error",
    !RefineBoundaries(mesh, { 0 }, labels, triangles).Success);
  std::vector<int> badTriangles(2, 0);
  check.True("triangle labels of the wrong size: an error",
    !RefineBoundaries(mesh, {}, labels, badTriangles).Success);
  BoundaryRefinementParameters zero;
  zero.BandWidth = 0.0;
  check.True(
    "zero band width: an error", !RefineBoundaries(mesh, {}, labels, triangles, zero).Success);
  const BoundaryRefinementResult none = RefineBoundaries(mesh, {}, labels, triangles);
  check.True("no branch: success, nothing refined",
    none.Success && none.NumberOfRefinedBranches == 0 && none.NumberOfRejectedBranches == 0);
}

/// The segmentation stage with and without the refinement on a star shape.
void CheckStage(testing::Checker& check, const std::string& name, int limbs,
  synthetic::LimbPose pose, double angle, double noise, bool flipping = false)
{
  std::printf("stage with RefineBoundaries: %s\n", name.c_str());
  const synthetic::ArticulatedShape shape =
    synthetic::MakeArticulatedShape(synthetic::MakeStarParameters(limbs, pose, angle, 5000, noise));
  if (!check.True("shape built", shape.Success && shape.Topology.IsClosedGenusZero(), shape.Error))
  {
    return;
  }
  const TriangleMesh mesh = synthetic::ToTriangleMesh(shape.PolyData);
  SegmentationStageParameters parameters;
  parameters.RefineBoundaries = true;
  if (flipping)
  {
    // vtkMeshSkeleton's FLIPPING settings.
    parameters.Segmentation.Mirror = MirrorMethod::Flipping;
    parameters.Segmentation.CoreTolerance = 0.02;
    parameters.Segmentation.SeparateFeaturePoints = true;
  }
  const SegmentationStageResult stage = ComputeSegmentationStage(mesh, parameters);
  if (!check.True("stage ran", stage.Success && stage.Refinement.Success, stage.Error))
  {
    return;
  }
  const ProminentSegmentationResult& segmentation = stage.Segmentation;
  const BoundaryRefinementResult& refinement = stage.Refinement;
  std::printf("  refined %d, rejected %d of %d branches in %.4f s; ring lengths:",
    refinement.NumberOfRefinedBranches, refinement.NumberOfRejectedBranches,
    segmentation.NumberOfBranches, stage.RefinementSeconds);
  double before = 0.0;
  double after = 0.0;
  for (std::size_t b = 0; b < refinement.RingLengthsBefore.size(); ++b)
  {
    std::printf(" %.2f->%.2f", refinement.RingLengthsBefore[b], refinement.RingLengthsAfter[b]);
    before += refinement.RingLengthsBefore[b];
    after += refinement.RingLengthsAfter[b];
  }
  std::printf("\n");
  check.Equal("branches = limbs", segmentation.NumberOfBranches, limbs);
  check.Equal(
    "feature points = limbs", static_cast<int>(segmentation.FeaturePointIds.size()), limbs);
  CheckInvariants(
    check, "refined stage", mesh, segmentation.FeaturePointIds, segmentation.SegmentIds);
  check.True("the result's rings are one per branch",
    std::all_of(segmentation.NumberOfRings.begin(), segmentation.NumberOfRings.end(),
      [](int rings) { return rings == 1; }));
  check.True("total ring length not longer than before", after <= before * 1.001,
    std::to_string(before) + " -> " + std::to_string(after));
  // Each limb's tip (beyond 80% of its axis) lies mostly in one branch, distinct per limb.
  std::map<int, int> branchOfLimb;
  bool ok = true;
  for (int limb = 0; limb < limbs; ++limb)
  {
    std::map<int, int> votes;
    int tip = 0;
    for (int v = 0; v < mesh.GetNumberOfVertices(); ++v)
    {
      if (shape.VertexLimb[v] == limb && shape.VertexLimbParameter[v] > 0.8)
      {
        ++votes[segmentation.SegmentIds[v]];
        ++tip;
      }
    }
    const auto best = std::max_element(
      votes.begin(), votes.end(), [](const auto& a, const auto& b) { return a.second < b.second; });
    ok = ok && best != votes.end() && best->first > 0 && 2 * best->second > tip;
    for (const auto& [other, branch] : branchOfLimb)
    {
      ok = ok && best != votes.end() && branch != best->first;
    }
    branchOfLimb[limb] = best != votes.end() ? best->first : -1;
  }
  check.True("each limb tip in its own branch", ok);
}

} // namespace

int main()
{
  testing::Checker check("TestBoundaryRefinement");
  CheckCreasedLimb(check);
  CheckSphereCap(check);
  CheckBadInput(check);
  CheckStage(check, "3 straight limbs", 3, synthetic::LimbPose::Straight, 0.0, 0.0);
  CheckStage(check, "5 limbs bent 60 degrees", 5, synthetic::LimbPose::Joint, 60.0, 0.0);
  CheckStage(check, "6 straight limbs, noise 0.3", 6, synthetic::LimbPose::Straight, 0.0, 0.3);
  CheckStage(check, "5 limbs bent 60 degrees, flipping core", 5, synthetic::LimbPose::Joint, 60.0,
    0.0, true);
  CheckStage(
    check, "8 straight limbs, flipping core", 8, synthetic::LimbPose::Straight, 0.0, 0.0, true);
  return check.Result();
}
