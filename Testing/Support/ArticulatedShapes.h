// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file ArticulatedShapes.h
 * @brief Deterministic synthetic articulated shapes (a body with limbs) whose skeleton axes are
 *        known, for the segmentation and skeleton tests and benchmarks.
 *
 * A shape is the implicit union of "bones": a capsule body and, per limb, a polyline of
 * round cones (capsules whose radius varies linearly along the limb). Bones of one limb are
 * united with a plain minimum; each limb is united with the rest by the polynomial smooth
 * minimum, which rounds the armpit so that the surface stays smooth where a limb meets the body.
 * The signed distance is sampled on a regular grid and contoured at 0 (vtkFlyingEdges3D), then
 * cleaned, decimated (vtkQuadricDecimation) to the target vertex count and, above
 * MaximumContourVertices, refined by one Loop subdivision (4 V - 6 vertices) instead of sampling
 * a finer grid (a 100k-vertex contour of a 3-D star would need ~50M voxels).
 *
 * The result is closed and genus 0 as long as limbs do not touch each other or the body away
 * from their own root (checked: the returned topology report counts components, boundary and
 * non-manifold edges and the Euler characteristic with its own edge count).
 *
 * Known axes: the body axis (capsule segment) and, per limb, the polyline from its attachment
 * point (where the limb axis leaves the body surface) through the joints to the tip (center of
 * the end cap; the surface tip lies TipRadius further). Every vertex is labeled with the limb
 * it belongs to (nearest bone by surface distance |x - axis| - radius) and its arc-length
 * parameter along that limb (0 at the attachment, 1 at the tip), which gives tests the "true
 * segment" of every vertex.
 *
 * Everything is deterministic: no random state except the noise, drawn from std::mt19937(Seed).
 */
#ifndef MeshSkeleton_ArticulatedShapes_h
#define MeshSkeleton_ArticulatedShapes_h

#include "TriangleMesh.h"

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>
#include <vtkSmartPointer.h>

class vtkPolyData;

namespace meshskeleton
{
namespace synthetic
{

/// How a limb's axis runs from its attachment point to its tip.
enum class LimbPose
{
  Straight, ///< one segment along Direction
  Joint,    ///< two segments meeting at JointFraction of the length with angle JointAngleDegrees
  Arc,      ///< ArcSegments segments turning JointAngleDegrees in total (a circular arc)
};

/// One limb. Lengths are measured along the axis from the attachment point to the tip center.
struct LimbSpecification
{
  /// Direction from the root point (on the body axis) to the attachment point, then of the
  /// first limb segment. Normalized by the generator.
  Eigen::Vector3d Direction = Eigen::Vector3d::UnitX();
  /// Where the limb's root lies on the body axis: -1 first end of the capsule segment, 0 center,
  /// +1 other end.
  double BodyAxisParameter = 0.0;
  double Length = 2.5;
  double RootRadius = 0.3; ///< radius at the attachment point
  double TipRadius = 0.3;  ///< radius at the tip (cone when different from RootRadius)
  LimbPose Pose = LimbPose::Straight;
  /// Turning angle between the first and the last segment direction (0 = straight, 150 = folded
  /// back). Joint: at one joint; Arc: spread evenly over ArcSegments - 1 joints.
  double JointAngleDegrees = 0.0;
  /// Joint: fraction of Length from the attachment point to the joint.
  double JointFraction = 0.5;
  /// Arc: number of segments.
  int ArcSegments = 8;
  /// Smooth-minimum width between the limb's consecutive segments, as a fraction of the radius.
  /// 0 (default): plain union, a sharp inner crease. A folded limb needs about 1: the crease of
  /// two segments at 30 degrees is a wedge narrower than a voxel near its apex, where marching
  /// cubes would make handles; the blend rounds the apex (and adds a knob of a quarter of the
  /// width outside the elbow).
  double JointBlendFraction = 0.0;
  /// Axis of the bend rotation; zero (default) = Direction x BodyAxis (or x UnitZ when the two
  /// are parallel), which curls all limbs the same way round the body like a pinwheel.
  Eigen::Vector3d BendAxis = Eigen::Vector3d::Zero();
};

struct ArticulatedShapeParameters
{
  /// Body capsule: segment BodyCenter -+ BodyHalfLength * BodyAxis, radius BodyRadius
  /// (BodyHalfLength 0 = sphere).
  Eigen::Vector3d BodyCenter = Eigen::Vector3d::Zero();
  Eigen::Vector3d BodyAxis = Eigen::Vector3d::UnitZ();
  double BodyHalfLength = 0.0;
  double BodyRadius = 1.0;
  std::vector<LimbSpecification> Limbs;
  /// Smooth-minimum blend width between a limb and the rest, as a fraction of the limb's
  /// RootRadius (0 = sharp union with a crease).
  double BlendFraction = 0.5;
  /// Vertex count of the final mesh (approximately, within a few percent).
  int TargetNumberOfVertices = 5000;
  /// The grid is chosen so that the contour has about OversamplingFactor x the target (or x a
  /// quarter of it when subdividing), so that decimation removes marching-cubes slivers.
  double OversamplingFactor = 2.0;
  /// Above this target the contour is made for a quarter of the target and Loop-subdivided.
  int MaximumContourVertices = 40000;
  /// Noise: each vertex moves along its normal by a uniform amount in [-a, a] where
  /// a = NoiseAmplitude x (mean edge length); keep <= 0.4 so that no triangle flips.
  double NoiseAmplitude = 0.0;
  std::uint32_t Seed = 1;
};

/// Topology of a triangle mesh from its own edge count.
struct MeshTopologyReport
{
  int NumberOfVertices = 0;
  int NumberOfTriangles = 0;
  int NumberOfComponents = 0;
  int NumberOfBoundaryEdges = 0;    ///< edges with one triangle
  int NumberOfNonManifoldEdges = 0; ///< edges with three or more triangles
  int EulerCharacteristic = 0;      ///< V - E + F
  /// Closed, manifold, one component, chi = 2.
  bool IsClosedGenusZero() const
  {
    return this->NumberOfComponents == 1 && this->NumberOfBoundaryEdges == 0 &&
      this->NumberOfNonManifoldEdges == 0 && this->EulerCharacteristic == 2;
  }
};

struct ArticulatedShape
{
  bool Success = false;
  std::string Error;
  vtkSmartPointer<vtkPolyData> PolyData; ///< triangles, counter-clockwise seen from outside
  /// True axes: Axes[0] = body axis, Axes[1 + i] = limb i from attachment point to tip.
  std::vector<std::vector<Eigen::Vector3d>> Axes;
  /// Limb index of each axis: -1 for the body, i for limb i.
  std::vector<int> AxisLimbIndex;
  /// Per vertex: the limb it belongs to (-1 = body), and its arc-length parameter along that
  /// limb's axis (0 at the attachment point, 1 at the tip; 0 for body vertices; negative when
  /// the vertex lies beside the root, inside the blend).
  std::vector<int> VertexLimb;
  std::vector<double> VertexLimbParameter;
  MeshTopologyReport Topology;
  double GridSpacing = 0.0; ///< spacing of the sampling grid that was contoured
};

/// Builds the shape (see the file comment).
ArticulatedShape MakeArticulatedShape(const ArticulatedShapeParameters& parameters);

/**
 * A convenient family: sphere body of radius 1 with `numberOfLimbs` limbs of length 2.5 and
 * radius 0.3, directions spread on the sphere by a Fibonacci spiral (deterministic, even for
 * 3..8 limbs), each limb with `pose` and `jointAngleDegrees` (Joint and Arc), plus the noise
 * amplitude and the target vertex count. Limb lengths vary by +-15% (limb i: 1 + 0.15 cos(2.4 i))
 * so that limbs are distinguishable. Folded limbs (Joint, |angle| >= 120 degrees) are
 * 1.4 times longer, with JointFraction 0.55, radius 0.2 and JointBlendFraction 1 so that the tip
 * stays off the body (no handle) and the two halves leave a slit.
 */
ArticulatedShapeParameters MakeStarParameters(int numberOfLimbs, LimbPose pose,
  double jointAngleDegrees, int targetNumberOfVertices, double noiseAmplitude = 0.0);

/// A four-legged animal: a capsule body along x (half length 1.6, radius 0.7) with four legs
/// hanging down near its ends, a thin tail rising from the back end and a short head from the
/// front end; the legs take `pose` and `jointAngleDegrees` (knees bend along the body), the tail
/// and the head stay straight. Its core is elongated (axis ratio about 2), where the star's
/// spherical body is round.
ArticulatedShapeParameters MakeQuadrupedParameters(
  LimbPose pose, double jointAngleDegrees, int targetNumberOfVertices, double noiseAmplitude = 0.0);

/// A standing human: a capsule torso along z (half length 0.9, radius 0.55), two legs leaving
/// its lower end side by side (so that a crotch lies between them, below the torso's end),
/// two arms from its shoulders and a head on top; the legs and arms take `pose` and
/// `jointAngleDegrees` (knees and elbows), the head stays straight.
ArticulatedShapeParameters MakeHumanoidParameters(
  LimbPose pose, double jointAngleDegrees, int targetNumberOfVertices, double noiseAmplitude = 0.0);

/// Same connectivity in two poses.
struct PosePair
{
  bool Success = false;
  std::string Error;
  ArticulatedShape PoseA; ///< contoured mesh of pose A
  ArticulatedShape PoseB; ///< pose A's mesh deformed into pose B (same points order and cells)
};

/**
 * Contours pose A and deforms its mesh into pose B by linear blend skinning: each bone (body,
 * limb segments) carries the rigid motion taking its axis segment in pose A onto that in pose
 * B (the minimal rotation of the segment's direction about its start point, then the
 * translation of that point; planar bends need no twist); a vertex follows the bones nearest to it
 * (surface distance d_b), weighted by exp(-((d_b - d_min) / (BlendWidth r))^2) with r the limb
 * radius and BlendWidth = 0.5, which blends smoothly across joints. Both poses must have the same
 * body, the same number of limbs and, per limb, the same Pose, Length, JointFraction and
 * ArcSegments (only directions and angles differ). Noise of pose A is carried along. PoseB's axes
 * and labels are pose B's.
 */
PosePair MakePosePair(
  const ArticulatedShapeParameters& poseA, const ArticulatedShapeParameters& poseB);

/// Counts components, boundary and non-manifold edges and the Euler characteristic of the
/// triangles of `polyData` (its polygons must be triangles).
MeshTopologyReport ComputeTopology(vtkPolyData* polyData);

/// Copies the points and triangles of `polyData` into the cores' TriangleMesh.
TriangleMesh ToTriangleMesh(vtkPolyData* polyData);

} // namespace synthetic
} // namespace meshskeleton

#endif
