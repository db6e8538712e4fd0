// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file SegmentationTransfer.h
 * @brief Carries a segmentation computed on a repaired mesh back onto the mesh the user gave:
 *        every point and cell takes the arrays of the nearest point of the repaired surface
 *        (internal to MeshSkeleton::Filters).
 */
#ifndef MeshSkeleton_SegmentationTransfer_h
#define MeshSkeleton_SegmentationTransfer_h

class vtkPolyData;

namespace meshskeleton
{

/**
 * Adds to `target` the point and cell arrays of `source` (the segmented repaired surface): a
 * point takes those of the vertex of `source` nearest to its closest point on `source`'s
 * triangles (vtkStaticCellLocator), a cell those of the triangle closest to its centroid.
 * `featurePoints` (vertices with point array PointId, ids in `source`) are re-pointed to the
 * nearest points of `target`, where FeaturePoint is 1 (0 elsewhere).
 */
void TransferSegmentation(vtkPolyData* source, vtkPolyData* target, vtkPolyData* featurePoints);

} // namespace meshskeleton

#endif
