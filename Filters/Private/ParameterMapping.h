// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file ParameterMapping.h
 * @brief The filters' settings as the cores' parameters, and back (internal to
 *        MeshSkeleton::Filters).
 *
 * One mapping per group of settings, shared by every filter that declares the group. Each group
 * maps both ways: Copy...Settings fills the cores' parameters from a filter's settings (in
 * RequestData), Set...Settings sets a filter's settings from the cores' parameters (in its
 * constructor, from default-constructed parameters: every default is written once, in the
 * cores' structs and FilterDefaults.h).
 */
#ifndef MeshSkeleton_ParameterMapping_h
#define MeshSkeleton_ParameterMapping_h

#include "GeodesicSolver.h"

class vtkMDSEmbedding;
class vtkMeshSkeleton;
class vtkNodeRingSkeleton;
class vtkSegmentationSettingsAlgorithm;

namespace meshskeleton
{

struct LandmarkMDSParameters;
struct LargeMeshGeodesics;
struct SegmentationStageParameters;
struct SkeletonStageParameters;

///@{
/// The filters' numbering of the geodesic methods (vtkMeshSkeletonAlgorithm::GeodesicMethods)
/// and the cores' enumeration.
GeodesicMethod ToGeodesicMethod(int method);
int ToGeodesicMethodSetting(GeodesicMethod method);
///@}

///@{
/// The segmentation settings of vtkProminentSegmentation and vtkMeshSkeleton (geodesic method,
/// heat's accuracy check, MDS landmarks, iterations and seed, feature points, the mirroring with
/// the parameters measured for it, boundary refinement).
void CopySegmentationSettings(
  vtkSegmentationSettingsAlgorithm* settings, SegmentationStageParameters& parameters);
void SetSegmentationSettings(
  vtkSegmentationSettingsAlgorithm* settings, const SegmentationStageParameters& parameters);
///@}

///@{
/// The skeleton-stage settings that vtkNodeRingSkeleton and vtkMeshSkeleton both declare
/// (number, method and source of the node rings, the round-core ratio, KeepInside). Copying also
/// gives the node rings the filter's GeodesicMethod; setting leaves it (vtkMeshSkeleton's is the
/// segmentation's).
void CopySkeletonSettings(vtkNodeRingSkeleton* filter, SkeletonStageParameters& parameters);
void CopySkeletonSettings(vtkMeshSkeleton* filter, SkeletonStageParameters& parameters);
void SetSkeletonSettings(vtkNodeRingSkeleton* filter, const SkeletonStageParameters& parameters);
void SetSkeletonSettings(vtkMeshSkeleton* filter, const SkeletonStageParameters& parameters);
///@}

///@{
/// The large-mesh switch that vtkMDSEmbedding and vtkMeshSkeleton both declare
/// (HeatMaximumVertices, LargeMeshGeodesicMethod).
LargeMeshGeodesics GetLargeMeshSettings(vtkMDSEmbedding* filter);
LargeMeshGeodesics GetLargeMeshSettings(vtkMeshSkeleton* filter);
void SetLargeMeshSettings(vtkMDSEmbedding* filter, const LargeMeshGeodesics& largeMesh);
void SetLargeMeshSettings(vtkMeshSkeleton* filter, const LargeMeshGeodesics& largeMesh);
///@}

///@{
/// vtkMDSEmbedding's MDS settings (landmarks, stress iterations, seed, full-matrix limit,
/// landmarks per round, landmark sampling); copying also selects the automatic MDS method.
void CopyEmbeddingSettings(vtkMDSEmbedding* filter, LandmarkMDSParameters& parameters);
void SetEmbeddingSettings(vtkMDSEmbedding* filter, const LandmarkMDSParameters& parameters);
///@}

} // namespace meshskeleton

#endif
