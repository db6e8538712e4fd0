// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file RepairParameters.h
 * @brief The settings of the preparation's repair stage (vtkMeshPreparation's Repair, and
 *        vtkMeshSkeleton's), written once. Sizes are relative to the mesh or to the part they
 *        apply to, never absolute, so that one setting fits every scale.
 */
#ifndef MeshSkeleton_RepairParameters_h
#define MeshSkeleton_RepairParameters_h

namespace meshskeleton
{

/// What the repair may do. The values are those of the filters' Repair setting.
enum class RepairMode
{
  Off = 0,       ///< the mesh is used as it is
  FillHoles = 1, ///< boundary loops up to MaximumHoleFraction are closed; low-poly parts refined
  Wrap = 2,      ///< a watertight proxy of the union of all parts replaces the mesh
  Auto = 3       ///< the least intrusive of the above that makes every part closed and fine enough
};

struct RepairParameters
{
  RepairMode Mode = RepairMode::Auto;
  /// A boundary loop is a hole to fill when the diagonal of its bounding box is at most this
  /// fraction of its component's: the mouth of a scan or a cut-off limb tip, not the rim of a
  /// sheet (whose loop spans the sheet).
  double MaximumHoleFraction = 0.35;
  /// A larger loop is still a hole when it is a planar cut: its vertices lie within
  /// PlanarRimTolerance of its diagonal from their plane, and its part lies on one side of that
  /// plane, rising at least PlanarCutDepth of the loop's diagonal out of it (a box's missing
  /// face, a scan cut flat at its base, an open cup). A flat sheet's rim lies in the sheet's own
  /// plane, and a face patch's rim is not planar. Such a hole gets a flat lid, not a faired cap.
  double PlanarRimTolerance = 0.01;
  double PlanarCutDepth = 0.1;
  /// A closed part with fewer vertices is low-poly: too few samples for geodesics that separate
  /// its limbs (a 93-vertex bird loses its wings). Below the smallest fine meshes of the
  /// benchmarks (a 620-vertex cactus), so that they are left alone.
  int MinimumPartVertices = 500;
  /// The low-poly parts are refined (vtkAdaptiveSubdivisionFilter) until they have about this
  /// many vertices in all: their edges are split down to the length of an even mesh of this
  /// size over their area.
  int RefinedPartVertices = 3000;
  /// Wrap: the voxel size is the feature size (the area-weighted lower quantile of the parts'
  /// thickness 2 V / A, about half a limb's width, see FeatureQuantile) divided by this: the
  /// thinnest limbs are four voxels across, enough to stay whole, and the contour small enough
  /// to need little decimation.
  double VoxelsPerFeature = 2.0;
  /// The area fraction of the parts that may be thinner than the feature size: thin details
  /// (antennae, whiskers) do not force the grid of a whole animal.
  double FeatureQuantile = 0.1;
  /// Wrap: bounds on the number of voxels along the longest side of the bounding box. The
  /// upper bound caps time and memory; the lower one keeps a blocky part from a coarse grid.
  int MinimumVoxelsPerSide = 64;
  int MaximumVoxelsPerSide = 128;
  /// Wrap: the grid is fine enough for the thinnest closed part to be ThinPartVoxels voxels thick
  /// (thickness 2 V / A: a limb two voxels across), within MaximumVoxelsPerSide. A part still
  /// thinner (an insect's leg or antenna beside its body, at the grid's cap) would leave a line
  /// of single voxels that the blur before the contour removes, and its limb its end: its voxels
  /// are grown by ThinPartDilation voxels across it (along the grid axes more than
  /// ThinPartAxisDegrees from its long axis, so that its tips do not grow), and it stays in the
  /// wrap, a little thicker.
  double ThinPartVoxels = 1.0;
  int ThinPartDilation = 1;
  double ThinPartAxisDegrees = 30.0;
  /// Wrap: an iso-surface with more vertices is decimated (vtkDecimatePro) to this many.
  int WrappedVertices = 12000;
  /// Parts touch when a vertex of one lies within this fraction of the diagonal of the other's
  /// surface, or an edge of one crosses the other's surface.
  double ContactFraction = 1e-4;
};

} // namespace meshskeleton

#endif
