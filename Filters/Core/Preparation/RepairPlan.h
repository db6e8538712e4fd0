// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file RepairPlan.h
 * @brief What the preparation's repair stage does to a prepared mesh: the measures it decides
 *        from (the parts' size, thickness and openness, the boundary loops) and the decision
 *        (fill holes, wrap, refine low-poly parts), with the sizes the VTK side needs.
 */
#ifndef MeshSkeleton_RepairPlan_h
#define MeshSkeleton_RepairPlan_h

#include "MeshTopology.h"
#include "RepairParameters.h"
#include "TriangleMesh.h"

#include <Eigen/Geometry>
#include <string>
#include <utility>
#include <vector>

namespace meshskeleton
{

/// One connected component (part) of a prepared mesh, as MeshTopology numbers them.
struct PartMeasures
{
  int NumberOfVertices = 0;
  double Area = 0.0;
  /// Enclosed volume (divergence theorem); meaningful for a closed part wound outwards.
  double Volume = 0.0;
  bool Closed = false;
  Eigen::AlignedBox3d Bounds;
  /// 2 V / A: the radius of a long round limb, half the side of a square one.
  double GetThickness() const { return this->Area > 0.0 ? 2.0 * this->Volume / this->Area : 0.0; }
};

std::vector<PartMeasures> MeasureParts(const TriangleMesh& mesh, const MeshTopology& topology);

/// A simple cycle of boundary edges: a hole's rim. A rim that touches itself at a vertex (a
/// pinch) is split there into simple cycles.
struct BoundaryLoop
{
  int Part = 0;
  /// Each edge (Edges[k], Edges[k + 1 mod n]) as its triangle crosses it.
  std::vector<int> Vertices;
  Eigen::AlignedBox3d Bounds;
  double LongestEdge = 0.0;
};

std::vector<BoundaryLoop> FindBoundaryLoops(const TriangleMesh& mesh, const MeshTopology& topology);

/// The least-squares plane of a loop's vertices and their largest distance from it.
struct RimPlane
{
  Eigen::Vector3d Center = Eigen::Vector3d::Zero();
  Eigen::Vector3d Normal = Eigen::Vector3d::UnitZ();
  double Deviation = 0.0;
};

RimPlane FitRimPlane(const TriangleMesh& mesh, const BoundaryLoop& loop);

/// Whether `loop` is a planar cut of its part, whose vertices are `partVertices` (see
/// RepairParameters::PlanarRimTolerance).
bool IsPlanarCut(const TriangleMesh& mesh, const BoundaryLoop& loop,
  const std::vector<int>& partVertices, const RepairParameters& parameters);

/// A patch for each of `loops`: a vertex at the loop's centroid and a fan of triangles, wound
/// as the mesh's, joining it to the loop's edges.
struct HolePatches
{
  std::vector<Eigen::Vector3d> Centers; ///< new vertex k is mesh vertex count + k
  std::vector<std::array<int, 3>> Triangles;
};

HolePatches MakeHolePatches(const TriangleMesh& mesh, const std::vector<BoundaryLoop>& loops);

/// Pairs of parts (i < j) whose bounding boxes, grown by `padding`, overlap: the only ones that
/// can touch.
std::vector<std::pair<int, int>> FindNearbyParts(
  const std::vector<PartMeasures>& parts, double padding);

struct RepairPlan
{
  bool FillHoles = false;
  bool Wrap = false;
  bool Refine = false;
  /// FillHoles: the loops to close and the edge length their patches are refined to.
  std::vector<BoundaryLoop> HolesToFill;
  /// Parallel to HolesToFill: 1 for a planar cut larger than MaximumHoleFraction, which gets a
  /// flat lid.
  std::vector<char> FlatLids;
  double PatchEdgeLength = 0.0;
  /// Refine: the low-poly parts (1 per part to refine) and the edge length they are split down
  /// to.
  std::vector<char> PartsToRefine;
  double RefinedEdgeLength = 0.0;
  /// Wrap: the voxel size of the distance volume, and per part the grid axes along which its
  /// voxels are grown by ThinPartDilation (bits 1 x, 2 y, 4 z; 0 for a part the grid keeps, or
  /// not closed).
  double VoxelSize = 0.0;
  std::vector<char> ThinPartAxes;
  /// "none", or the steps done joined by '+': "fill-holes", "wrap", "refine".
  std::string Describe() const;
  bool IsEmpty() const { return !this->FillHoles && !this->Wrap && !this->Refine; }
};

/**
 * The repair of `mesh` under `parameters.Mode`. Wrap (Auto: when the mesh has non-manifold edges
 * or `partsTouch`, parts that touch or overlap) replaces the whole mesh, so nothing else is
 * done; otherwise holes no larger than MaximumHoleFraction of their part, and planar cuts, are
 * filled (FillHoles,
 * Auto) and, in Auto, closed parts with fewer than MinimumPartVertices vertices (counting those
 * closed by the filling) are refined.
 */
RepairPlan PlanRepair(const TriangleMesh& mesh, const MeshTopology& topology,
  const std::vector<PartMeasures>& parts, const std::vector<BoundaryLoop>& loops, bool partsTouch,
  const RepairParameters& parameters);

} // namespace meshskeleton

#endif
