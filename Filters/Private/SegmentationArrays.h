// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file SegmentationArrays.h
 * @brief The segmentation's output arrays, gathered over the connected components of a mesh:
 *        per-vertex SegmentId, FeaturePoint, ConnectingRing, GeodesicSum and S_MDS, per-triangle
 *        SegmentId, and the feature points (internal to MeshSkeleton::Filters). Written by
 *        vtkProminentSegmentation and vtkMeshSkeleton; EmbeddedCoordinates is read back by
 *        vtkNodeRingSkeleton.
 */
#ifndef MeshSkeleton_SegmentationArrays_h
#define MeshSkeleton_SegmentationArrays_h

#include "ProminentSegmentation.h"

#include <Eigen/Core>
#include <vector>

class vtkPolyData;

namespace meshskeleton
{

class TriangleMesh;

/**
 * Per-vertex and per-triangle segmentation arrays of the whole mesh, with one value per mesh
 * vertex / triangle from construction, filled component by component (StoreSegmentation).
 */
struct SegmentationArrays
{
  SegmentationArrays(int numberOfVertices, int numberOfTriangles);

  std::vector<int> SegmentId;      ///< point SegmentId (-1 where no component was segmented)
  std::vector<int> FeaturePoint;   ///< point FeaturePoint (0/1)
  std::vector<int> ConnectingRing; ///< point ConnectingRing (branch id, 0 elsewhere)
  std::vector<double> GeodesicSum; ///< point GeodesicSum (normalized, per component)
  std::vector<int> CellSegmentId;  ///< cell SegmentId
  /// point EmbeddedCoordinates: S_MDS, 3 per vertex (NaN where no component was segmented); left
  /// empty until a component stores an embedding.
  std::vector<double> EmbeddedCoordinates;
  /// The feature points of every component: mesh vertex, branch id, geodesic sum.
  std::vector<int> FeaturePointIds;
  std::vector<int> FeaturePointSegments;
  std::vector<double> FeaturePointSums;
};

/// Stores one component's `segmentation` (and its `embedding`, when given with one row per
/// vertex) into `arrays`: `vertices` and `triangles` are the component's in the whole mesh (local
/// index k is vertices[k]). Branch ids are offset by `branchOffset` so that they are unique over
/// the components (the core stays 0).
void StoreSegmentation(const ProminentSegmentationResult& segmentation,
  const std::vector<int>& vertices, const std::vector<int>& triangles, int branchOffset,
  SegmentationArrays& arrays, const Eigen::MatrixX3d* embedding = nullptr);

/// Adds the arrays of `arrays` to `mesh` (point SegmentId, FeaturePoint, ConnectingRing,
/// GeodesicSum and, when stored, EmbeddedCoordinates; cell SegmentId), and makes SegmentId the
/// active scalars.
void AddSegmentationArrays(vtkPolyData* mesh, const SegmentationArrays& arrays);

/// The feature points of `arrays` as vertices at their positions in `mesh`, with point arrays
/// PointId, SegmentId and GeodesicSum.
void WriteFeaturePoints(
  const TriangleMesh& mesh, const SegmentationArrays& arrays, vtkPolyData* featurePoints);

/// The rows of point array EmbeddedCoordinates (3 components) for `vertices`, or an empty matrix
/// when `mesh` has no such array or a row is not finite.
Eigen::MatrixX3d ReadEmbeddedCoordinates(vtkPolyData* mesh, const std::vector<int>& vertices);

} // namespace meshskeleton

#endif
