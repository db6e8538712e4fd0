// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file HoleFilling.h
 * @brief Closes the small boundary loops of a prepared mesh (vtkFillHolesFilter) with patches
 *        refined to the mesh's edge length and faired into smooth caps (FairPatchVertices) (internal to
 *        MeshSkeleton::Filters).
 */
#ifndef MeshSkeleton_HoleFilling_h
#define MeshSkeleton_HoleFilling_h

#include "vtkSmartPointer.h"

class vtkPolyData;

namespace meshskeleton
{

/// `prepared` (triangles) with every boundary loop whose bounding sphere has a radius up to
/// `holeRadius` triangulated; the patch triangles are split down to `patchEdgeLength` (the
/// loop's own edges are not, as they are at most that long) and their new vertices faired,
/// the mesh around held fixed. The points of `prepared` keep their ids; new ones follow.
vtkSmartPointer<vtkPolyData> FillSmallHoles(
  vtkPolyData* prepared, double holeRadius, double patchEdgeLength);

} // namespace meshskeleton

#endif
