// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file BranchSkeleton.h
 * @brief Skeleton polyline of one prominent branch from its node rings (paper sections 5.2, 7).
 *
 * The polyline joins the ring centers Center(H_t), t = 1..m, in order of increasing geodesic
 * level (tip first), then the center of LOOP_i: the paper's m+1 points. It starts at the first
 * ring, not at the feature point on the surface (section 6/7: "the skeleton of the prominent
 * branch starts not from the feature point PF_i").
 *
 * Validation of the ring centers: successive centers of a genuine branch move steadily along its
 * axis, about one level spacing per ring. A center is dropped when it jumps (farther from the last
 * kept center than MaximumStepFactor times the level step plus the ring radius: a contour piece
 * on the wrong side of a fork) or turns back (its step runs against the previous kept step by
 * more than BacktrackTolerance ring radii: noise). A dropped center is kept after all when the
 * next one continues from it: a hairpin turns by more than the tolerance at one ring and then
 * goes on steadily (without this, on a sharply folded limb every center past the elbow was
 * lost), while noise is one center off the path. Last, a kept center is dropped as a spike when
 * the way through it is more than 3 times its neighbors' distance and longer by a quarter of
 * its radius (a hairpin's apex stays below that). The tests are local on purpose: the paper's
 * hint (section 7) that the Euclidean distance from PF_i grows from the tip to the loop holds
 * only for branches that curl by less than a half turn, and judging by it dropped every center
 * past the elbow of a limb folded by 150 degrees (the skeleton then cut across the fold, outside
 * the mesh). The hint is still reported: the agreement of the polyline with the direction from
 * the loop center to PF_i.
 *
 * The kept centers are then moved to the centroids of planar cross-sections across the polyline
 * (RecenterOnCrossSections), which straightens the corner a tight elbow's level sets cut, and
 * the polyline is smoothed.
 */
#ifndef MeshSkeleton_BranchSkeleton_h
#define MeshSkeleton_BranchSkeleton_h

#include <Eigen/Core>
#include <functional>
#include <string>
#include <vector>

namespace meshskeleton
{

class TriangleMesh;
struct BranchRings;

struct BranchSkeletonParameters
{
  /// Drop ring centers that jump or turn back (see the file comment).
  bool RejectBacktrackingCenters = true;
  /// A center whose step from the last kept center has a component against the previous kept
  /// step longer than BacktrackTolerance times its ring radius turns back.
  double BacktrackTolerance = 0.25;
  /// A center farther from the last kept center than MaximumStepFactor * (level step + ring
  /// radius) jumps: above what the centers move per ring around a tight elbow.
  double MaximumStepFactor = 2.0;
  /// Move each ring center to the centroid of the mesh's planar cross-section through it, across
  /// the polyline's local direction (RecenterOnCrossSections), before the smoothing.
  bool RecenterOnCrossSections = true;
  /// End at the paper's vertex mean of LOOP_i instead of the boundary-curve centroid.
  bool UseLoopVertexCenter = false;
  /// Laplacian smoothing of the polyline (Jacobi, factor SmoothingFactor per iteration); the
  /// loop-center end is always fixed so the branch still meets the core where it should.
  int NumberOfSmoothingIterations = 5;
  double SmoothingFactor = 0.5;
  /// Keep the first ring center fixed; otherwise it moves with its neighbor (no shrinking).
  bool FixFirstPoint = true;
  /// Smooth the radii with the same filter.
  bool SmoothRadii = true;
};

/// Skeleton of one branch, ordered from the tip (first ring) to the loop center (last point).
struct BranchPolyline
{
  int SegmentId = -1;
  std::vector<Eigen::Vector3d> Points;
  std::vector<double> Radii;
  /// Geodesic level sp of each point; the loop center gets (sp_min + sp_max) / 2.
  std::vector<double> Levels;
  /// Index of each point in BranchRings::Rings; -1 for the loop center.
  std::vector<int> RingIndices;
  Eigen::Vector3d FeaturePointPosition = Eigen::Vector3d::Zero();
  /// Unit vector from the loop center towards PF_i (the section 7 hint).
  Eigen::Vector3d Direction = Eigen::Vector3d::Zero();
  /// Cosine between (first point - last point) and Direction: near 1 for a straight branch,
  /// negative when the polyline runs against the hint (then Warning is set).
  double DirectionAgreement = 0.0;
  int NumberOfInvalidRings = 0; ///< empty rings skipped
  /// Rings before the first solid ring (FindFirstSolidRing), left out: they encircle a cavity.
  int NumberOfCavityRings = 0;
  /// Rings dropped by RejectBacktrackingCenters (jump, turn, spike).
  int NumberOfBacktrackingRings = 0;
  bool Success = false;
  std::string Error;
  std::string Warning;

  /// Sum of the segment lengths.
  double ComputeLength() const;
};

/// Builds the branch polyline from `rings` (ComputeNodeRings); `mesh` gives PF_i's position.
/// The rings before index `firstRing` (FindFirstSolidRing) are left out.
BranchPolyline BuildBranchSkeleton(const TriangleMesh& mesh, const BranchRings& rings,
  const BranchSkeletonParameters& parameters = {}, int firstRing = 0);

/**
 * Where a branch's skeleton starts: the index of the first of `runLength` successive valid rings
 * (by level, from the tip) whose centers `isInside` accepts; 0 when there is no such run.
 *
 * Why: a feature point can lie at the bottom of a cavity, as in an animal's open mouth (PF_i on
 * the palate: the first rings run round the inside of the mouth and their centers lie in the
 * air). Moved inside one by one, those centers zigzagged through the head.
 * The branch then starts where its rings first enclose the solid, which is the section 7 rule
 * that a branch skeleton begins at its first ring, not at the surface. Requiring a run skips a
 * single ring inside a tongue or a tooth on the way.
 */
int FindFirstSolidRing(const BranchRings& rings,
  const std::function<bool(const Eigen::Vector3d&)>& isInside, int runLength = 3);

/**
 * Moves each interior point of `points` (not the first, not the last) to the length-weighted
 * centroid of the planar cross-section of `mesh` through it, across the polyline's local
 * direction (the chord of its two neighbors): of the closed section pieces within 3 radii,
 * the one whose centroid is nearest, when that is within one radius and the piece's mean radius
 * is at most twice `radii[i]`; otherwise the point stays. Returns the number of points moved.
 *
 * Why: a geodesic level set is a cross-section of a straight limb, but at a tight elbow all the
 * levels crowd around the inner crease and their centroids cut the corner. Planes across the
 * polyline's own direction cut the elbow along its bisector and bring the centers back towards
 * the axis.
 * Costs one pass over the mesh per polyline, and per point the part of the mesh near it.
 */
int RecenterOnCrossSections(
  const TriangleMesh& mesh, std::vector<Eigen::Vector3d>& points, const std::vector<double>& radii);

/**
 * Laplacian smoothing of an open polyline in place (Jacobi iterations): each interior point moves
 * by factor * (mean of its neighbors - itself). The last point is fixed; the first is fixed when
 * fixFirst, otherwise it is translated with its neighbor. `values` (may be empty, else same
 * size) is smoothed alongside.
 */
void SmoothPolyline(std::vector<Eigen::Vector3d>& points, std::vector<double>& values,
  int numberOfIterations, double factor, bool fixFirst);

} // namespace meshskeleton

#endif
