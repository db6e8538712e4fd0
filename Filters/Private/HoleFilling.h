// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file HoleFilling.h
 * @brief Closes the small boundary loops of a prepared mesh with patches refined to the mesh's
 *        edge length (vtkAdaptiveSubdivisionFilter) and faired into smooth caps
 *        (FairPatchVertices). A fan from the loop's centroid never fails on a rim that is not
 *        planar, where vtkFillHolesFilter's polygon triangulation does (a TOSCA gorilla's
 *        six-edge hole) (internal to MeshSkeleton::Filters).
 */
#ifndef MeshSkeleton_HoleFilling_h
#define MeshSkeleton_HoleFilling_h

#include "RepairPlan.h"
#include "vtkSmartPointer.h"

#include <vector>

class vtkPolyData;

namespace meshskeleton
{

/// `prepared` (triangles; `mesh` is the same as the cores' mesh) with `holes` closed
/// (MakeHolePatches); the patch triangles are split down to `patchEdgeLength` (the loops' own
/// edges are not, as they are at most that long) and their new vertices faired, the mesh around
/// held fixed; the holes marked in `flatLids` (parallel to `holes`; may be empty) keep flat lids.
/// The points of `prepared` keep their ids; new ones follow.
vtkSmartPointer<vtkPolyData> FillHoles(vtkPolyData* prepared, const TriangleMesh& mesh,
  const std::vector<BoundaryLoop>& holes, double patchEdgeLength,
  const std::vector<char>& flatLids = {});

} // namespace meshskeleton

#endif
