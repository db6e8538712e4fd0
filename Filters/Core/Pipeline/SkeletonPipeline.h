// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file SkeletonPipeline.h
 * @brief The whole skeleton pipeline on one connected triangle mesh: the segmentation stage
 *        (SegmentationStage.h) then the skeleton stage (SkeletonStage.h), sharing their work.
 *
 * Stages (the paper's sections): geodesic solver (3); landmark MDS embedding S_MDS (4);
 * prominent segmentation into core S_0 and branches S_i with connecting rings LOOP_i (4, 5.1);
 * node rings and branch polylines (5.2); the core's curve (5.3); joining into one tree. The
 * stages share one geodesic solver, and the landmark rows of the MDS give the geodesic sums of
 * the segmentation; the skeleton stage cuts the core's central rings in S_MDS.
 *
 * The core's curve: the paper fits a KS principal curve to the connecting-ring centers and the
 * core center, and, when the core's center of gravity lies outside it, to the centers of central
 * rings cut along its longest PCA axis. Here the second construction is used for every core,
 * because it follows the core's own shape whether or not its center is inside (the center is
 * still tested and reported): the principal curve is fitted to the central-ring centers weighted
 * by their vertex counts. A core too small for central rings, or round
 * (SkeletonStageParameters::RoundCoreAxisRatio: a ball has no axis of its own), is represented by
 * its centroid.
 *
 * Staying inside (paper section 7): see SkeletonStage.h (KeepInside).
 *
 * Large meshes (ProxyVertices): the segmentation stage runs on a simplified proxy of the mesh
 * (MeshProxy.h), its segmentation and S_MDS are carried onto the mesh, and the skeleton stage
 * runs on the mesh itself. The proxy's solver and landmark rows are freed before it starts.
 *
 * The parameters and results hold each stage's own struct: a setting or a figure exists once,
 * in the stage that uses or makes it, with its default there.
 */
#ifndef MeshSkeleton_SkeletonPipeline_h
#define MeshSkeleton_SkeletonPipeline_h

#include "MeshProxy.h"
#include "SegmentationStage.h"
#include "SkeletonStage.h"

#include <string>
#include <vector>

namespace meshskeleton
{

class TriangleMesh;

struct SkeletonPipelineParameters
{
  /// Geodesics, S_MDS, the segmentation and its boundary refinement.
  SegmentationStageParameters Segmentation;
  /// Node rings, branch polylines, the core's curve, the tree and KeepInside.
  SkeletonStageParameters Skeleton;
  /// The working size: a mesh with more vertices than this is segmented on a simplified proxy of
  /// about this many vertices (MeshProxy.h); 0 never simplifies. The pipeline uses a proxy it is
  /// given; the filters make one above this size. The default keeps the limbs' metric and
  /// feature points of the shapes measured in DESIGN.md (Multi-resolution pipeline) at a fraction
  /// of the cost.
  int ProxyVertices = 60000;
};

struct SkeletonPipelineResult
{
  bool Success = false;
  /// The failing stage's error ("aborted" when `progress` asked to stop); empty on success.
  std::string Error;
  /// The segmentation stage's result. Its Solver is released once the skeleton stage has run.
  SegmentationStageResult Segmentation;
  /// The skeleton stage's result (default when the segmentation failed).
  SkeletonStageResult Skeleton;
  /// Vertices of the proxy the segmentation ran on (0: it ran on the mesh), and the seconds of
  /// the transfer onto the mesh (the nearest proxy vertices included).
  int ProxyVertices = 0;
  double ProxyTransferSeconds = 0.0;

  /// Non-fatal remarks of both stages: heat's accuracy warning first, then the skeleton's.
  std::vector<std::string> GetWarnings() const;
};

/**
 * Runs every stage on `mesh`, which must be one connected closed triangle mesh (see
 * MeshComponents.h to split a mesh first). `parallelFor` runs the geodesic rows and the branches
 * (empty: the std::thread default); `progress` receives the fraction done (the segmentation stage
 * up to 0.7) and returns false to abort (the result then fails with Error "aborted"). With `proxy`
 * (a simplification of `mesh`, see MeshProxy.h), the segmentation stage runs on the proxy and the
 * skeleton stage on `mesh`; Segmentation.Embedding and Segmentation.Segmentation are then
 * `mesh`'s, while Segmentation.LandmarkIds are the proxy's vertices.
 */
SkeletonPipelineResult ComputeSkeletonPipeline(const TriangleMesh& mesh,
  const SkeletonPipelineParameters& parameters = {}, const ParallelFor& parallelFor = ParallelFor(),
  const ProgressFunction& progress = ProgressFunction(), const MeshProxy* proxy = nullptr);

} // namespace meshskeleton

#endif
