// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file SurfaceWrap.h
 * @brief A watertight proxy of the union of all parts of a mesh: the voxels the surface passes
 *        through (vtkVoxelModeller) and those they enclose (FillEnclosedVoxels), blurred
 *        (vtkImageGaussianSmooth) and contoured half-way (vtkFlyingEdges3D), decimated to a
 *        working size (vtkQuadricDecimation) and smoothed (vtkWindowedSincPolyDataFilter).
 *        Touching and overlapping parts fuse, parts further apart than a voxel stay apart, open
 *        parts become thin shells (internal to MeshSkeleton::Filters).
 */
#ifndef MeshSkeleton_SurfaceWrap_h
#define MeshSkeleton_SurfaceWrap_h

#include "vtkSmartPointer.h"

class vtkPolyData;

namespace meshskeleton
{

/// The wrap of the triangles of `surface` on a grid of `voxelSize`, with about `targetVertices`
/// vertices (fewer when the contour has fewer); empty when nothing is left at that grid.
vtkSmartPointer<vtkPolyData> WrapSurface(
  vtkPolyData* surface, double voxelSize, int targetVertices);

} // namespace meshskeleton

#endif
