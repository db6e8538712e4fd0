// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file SurfaceRefinement.h
 * @brief Splits the long edges of a triangle surface (vtkAdaptiveSubdivisionFilter): low-poly
 *        parts get enough vertices for their geodesics, hole patches triangles as long as the
 *        mesh's (internal to MeshSkeleton::Filters).
 */
#ifndef MeshSkeleton_SurfaceRefinement_h
#define MeshSkeleton_SurfaceRefinement_h

#include "vtkSmartPointer.h"

class vtkPolyData;

namespace meshskeleton
{

/// The triangles of `surface` with every edge longer than `maximumEdgeLength` split (the shape
/// is unchanged: new points lie on the old edges, shared edges are split alike).
vtkSmartPointer<vtkPolyData> SplitLongEdges(vtkPolyData* surface, double maximumEdgeLength);

} // namespace meshskeleton

#endif
