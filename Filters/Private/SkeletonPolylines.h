// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file SkeletonPolylines.h
 * @brief The skeleton output of vtkNodeRingSkeleton and vtkMeshSkeleton: a SkeletonTree as VTK
 *        polylines (internal to MeshSkeleton::Filters).
 */
#ifndef MeshSkeleton_SkeletonPolylines_h
#define MeshSkeleton_SkeletonPolylines_h

#include "SkeletonTree.h"

class vtkPolyData;

namespace meshskeleton
{

/**
 * Appends `tree` to `skeleton` as polylines, one per chain of edges between ends and junctions
 * that come from the same curve, with point arrays Radius, SegmentId, NodeType, ComponentId and
 * cell array BranchId (segment id of the chain; branch ids offset by `branchOffset`).
 */
void AppendSkeletonTree(
  const SkeletonTree& tree, int branchOffset, int component, vtkPolyData* skeleton);

} // namespace meshskeleton

#endif
