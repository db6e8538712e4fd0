// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file SkeletonGraphConversion.h
 * @brief A skeleton vtkPolyData (lines, as the skeleton filters write them) as the plain graph the
 *        Export cores format (internal to MeshSkeleton::Filters).
 */
#ifndef MeshSkeleton_SkeletonGraphConversion_h
#define MeshSkeleton_SkeletonGraphConversion_h

#include "SkeletonGraph.h"

#include <string>

class vtkPolyData;

namespace meshskeleton
{

/**
 * Fills `graph` from `skeleton`: its points, an edge per pair of consecutive points of its lines
 * and polylines (repeated pairs once), and the arrays Radius, NodeType, SegmentId, ComponentId
 * (point) and BranchId (cell). A missing array is filled in: radius 0, the node type from the
 * degree, segment, component and branch 0. Returns false with `error` set when `skeleton` has no
 * lines, has polygons or strips (a mesh, not a skeleton) or a non-finite coordinate or radius.
 */
bool ConvertToSkeletonGraph(vtkPolyData* skeleton, SkeletonGraph& graph, std::string& error);

} // namespace meshskeleton

#endif
