// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file SurfaceRepair.h
 * @brief The repair stage of the preparation: measures a prepared mesh, decides (PlanRepair)
 *        and runs the VTK side: hole filling, wrap, refinement of low-poly parts (internal to
 *        MeshSkeleton::Filters; vtkMeshPreparation prepares the result again).
 */
#ifndef MeshSkeleton_SurfaceRepair_h
#define MeshSkeleton_SurfaceRepair_h

#include "RepairPlan.h"
#include "vtkSmartPointer.h"

class vtkPolyData;

namespace meshskeleton
{

struct SurfaceRepairResult
{
  RepairPlan Plan;
  /// The repaired triangles (not yet prepared); null when the plan is empty.
  vtkSmartPointer<vtkPolyData> Repaired;
};

/// The repair of `prepared` (vtkMeshPreparation's output before repair; `mesh` and `topology`
/// describe it) under `parameters`.
SurfaceRepairResult RepairPreparedSurface(vtkPolyData* prepared, const TriangleMesh& mesh,
  const MeshTopology& topology, const RepairParameters& parameters);

} // namespace meshskeleton

#endif
