// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file PartContact.h
 * @brief Whether the parts (connected components) of a prepared mesh touch, overlap or nest:
 *        the sign of a part soup, which the repair stage wraps into one surface (internal to
 *        MeshSkeleton::Filters).
 */
#ifndef MeshSkeleton_PartContact_h
#define MeshSkeleton_PartContact_h

#include "MeshTopology.h"
#include "RepairPlan.h"

#include <vector>

class vtkPolyData;

namespace meshskeleton
{

/// True when two parts of `prepared` (triangles; `mesh` and `topology` describe it, `parts`
/// measures its parts) touch: a vertex of one within `tolerance` of the other's surface, an
/// edge of one crossing the other's triangles, or a part inside a closed one. Only parts whose
/// bounding boxes overlap are compared (vtkStaticCellLocator per part, built when needed).
bool DoPartsTouch(vtkPolyData* prepared, const TriangleMesh& mesh, const MeshTopology& topology,
  const std::vector<PartMeasures>& parts, double tolerance);

} // namespace meshskeleton

#endif
