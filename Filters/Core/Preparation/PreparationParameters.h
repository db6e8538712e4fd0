// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file PreparationParameters.h
 * @brief The settings of the mesh preparation (vtkMeshPreparation, and vtkMeshSkeleton's own
 *        preparation), written once: sizes relative to the mesh's bounding-box diagonal.
 */
#ifndef MeshSkeleton_PreparationParameters_h
#define MeshSkeleton_PreparationParameters_h

#include "RepairParameters.h"

namespace meshskeleton
{

struct PreparationParameters
{
  /// Points closer than this times the diagonal are merged; 0 merges coincident points only, so
  /// that a mesh whose parts nearly touch keeps them apart.
  double MergeTolerance = 0.0;
  /// A triangle whose area is at most this times the squared diagonal is degenerate and dropped
  /// (FindDroppedTriangles): its cotangent weights and normal are meaningless. Small enough to
  /// keep every triangle of a finely sampled scan.
  double DegenerateAreaTolerance = 1e-14;
  /// The repair of vtkMeshPreparation used alone: off, so that the filter changes a mesh no more
  /// than cleaning needs (a clean mesh keeps its points). vtkMeshSkeleton and mesh-skeleton
  /// repair by default (RepairParameters::Mode, Auto).
  RepairMode Repair = RepairMode::Off;
};

} // namespace meshskeleton

#endif
