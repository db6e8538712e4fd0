// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file SurfaceWrap.h
 * @brief A watertight proxy of the union of all parts of a mesh: the voxels the surface passes
 *        through (vtkVoxelModeller) and those they enclose (FillEnclosedVoxels), blurred
 *        (vtkImageGaussianSmooth) and contoured half-way (vtkFlyingEdges3D), decimated to a
 *        working size (vtkDecimatePro, keeping the topology) and smoothed
 *        (vtkWindowedSincPolyDataFilter). The voxels of parts thinner than the grid keeps can be
 *        grown across them first.
 *        Touching and overlapping parts fuse, parts further apart than a voxel stay apart, open
 *        parts become thin shells (internal to MeshSkeleton::Filters).
 */
#ifndef MeshSkeleton_SurfaceWrap_h
#define MeshSkeleton_SurfaceWrap_h

#include "vtkSmartPointer.h"

#include <vector>

class vtkPolyData;

namespace meshskeleton
{

/// Triangles of a wrapped surface whose voxels are grown by `Dilation` voxels along the grid
/// axes of `Axes` (bits 1 x, 2 y, 4 z): parts thinner than the grid keeps.
struct ThinSurface
{
  vtkSmartPointer<vtkPolyData> Triangles;
  int Axes = 0;
  int Dilation = 0;
};

/// The wrap of the triangles of `surface` on a grid of `voxelSize`, with about `targetVertices`
/// vertices (fewer when the contour has fewer); empty when nothing is left at that grid. The
/// voxels of each of `thin` (triangles of `surface`) are grown as it says.
vtkSmartPointer<vtkPolyData> WrapSurface(
  vtkPolyData* surface, const std::vector<ThinSurface>& thin, double voxelSize, int targetVertices);

} // namespace meshskeleton

#endif
