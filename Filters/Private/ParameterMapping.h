// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file ParameterMapping.h
 * @brief The filters' settings as the cores' parameters (internal to MeshSkeleton::Filters): one
 *        mapping per stage, shared by every filter that runs the stage.
 */
#ifndef MeshSkeleton_ParameterMapping_h
#define MeshSkeleton_ParameterMapping_h

#include "GeodesicSolver.h"

class vtkMeshSkeleton;
class vtkNodeRingSkeleton;
class vtkSegmentationSettingsAlgorithm;

namespace meshskeleton
{

struct SegmentationStageParameters;
struct SkeletonStageParameters;

/// The filters' method numbering (DIJKSTRA 0, HEAT 1, EXACT 2, FASTMARCHING 3) as the cores'
/// enumeration.
GeodesicMethod ToGeodesicMethod(int method);

/// The method that measures a component of `numberOfVertices`: `method`, except that HEAT gives
/// way to `largeMeshMethod` above `heatMaximumVertices` (0: never), since heat's set-up grows
/// faster than the mesh. The rule of vtkMDSEmbedding and vtkMeshSkeleton.
GeodesicMethod ChooseGeodesicMethod(GeodesicMethod method, long long numberOfVertices,
  long long heatMaximumVertices, int largeMeshMethod);

/// Copies the segmentation settings of `settings` (a vtkProminentSegmentation or vtkMeshSkeleton:
/// geodesic method, MDS landmarks, iterations and seed, feature points, the mirroring with the
/// parameters measured for it, boundary refinement) onto `parameters`.
void CopySegmentationSettings(
  vtkSegmentationSettingsAlgorithm* settings, SegmentationStageParameters& parameters);

///@{
/// Copies the skeleton-stage settings that vtkNodeRingSkeleton and vtkMeshSkeleton both declare
/// (number, method, source and geodesics of the node rings, the round-core ratio, KeepInside)
/// onto `parameters`.
void CopySkeletonSettings(vtkNodeRingSkeleton* filter, SkeletonStageParameters& parameters);
void CopySkeletonSettings(vtkMeshSkeleton* filter, SkeletonStageParameters& parameters);
///@}

} // namespace meshskeleton

#endif
