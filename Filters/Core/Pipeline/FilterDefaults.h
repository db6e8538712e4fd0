// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file FilterDefaults.h
 * @brief The defaults of the filters' settings that no stage's parameters hold, written once
 *        here as every other default is in its stage's struct (SegmentationStageParameters,
 *        SkeletonStageParameters, LandmarkMDSParameters, GeodesicSolverParameters).
 *
 * They are decisions about a whole input rather than about one stage on one connected mesh
 * (which components to process, when a mesh is too large for the heat method), and the choices
 * of the filters that run a core on its own (vtkMDSEmbedding, vtkMeshGeodesicDistance). The
 * filters take their initial settings from a default-constructed FilterDefaults and stage
 * structs; the command-line tool and the ParaView XML follow the filters.
 */
#ifndef MeshSkeleton_FilterDefaults_h
#define MeshSkeleton_FilterDefaults_h

#include "GeodesicSolver.h"
#include "LandmarkMDS.h"

namespace meshskeleton
{

/**
 * The large-mesh switch of the geodesics (vtkMDSEmbedding, vtkMeshSkeleton): the heat method's
 * set-up (sparse Cholesky factorizations) grows faster than the mesh and its far-field distances
 * degrade on very fine meshes, while the landmark rows only need to be cheap. Heat embeds poses
 * the most pose-invariantly, so it is kept wherever it is affordable (figures in DESIGN.md,
 * Geodesics).
 */
struct LargeMeshGeodesics
{
  /// A component with more vertices than this is measured with Method instead of heat; 0 never
  /// switches.
  long long HeatMaximumVertices = 200000;
  /// The method that replaces heat: Dijkstra's rows are the cheapest, and embed as
  /// pose-invariantly as fast marching's, whose distances are more accurate at several times the
  /// cost.
  GeodesicMethod Method = GeodesicMethod::Dijkstra;

  /// The method that measures a component of `numberOfVertices` when `method` is asked for.
  GeodesicMethod Choose(GeodesicMethod method, long long numberOfVertices) const;
};

struct FilterDefaults
{
  /// The smallest connected component that vtkProminentSegmentation segments and vtkMeshSkeleton
  /// skeletonizes: smaller ones are fragments rather than shapes, too small for feature points.
  int MinimumComponentVertices = 50;
  LargeMeshGeodesics LargeMesh;
  /// vtkMDSEmbedding's MDS: the core's parameters, except several landmarks per farthest-point
  /// round, whose rows are then computed in parallel; as pose-invariant as one at a time
  /// (DESIGN.md, Embedding). The whole pipeline keeps the exact farthest-point order.
  LandmarkMDSParameters Embedding = []
  {
    LandmarkMDSParameters parameters;
    parameters.LandmarksPerRound = 8;
    return parameters;
  }();
  /// vtkMDSEmbedding: move each component's embedding rigidly onto its input points, which keeps
  /// the straightened shape in place in a view.
  bool AlignEmbeddingToInput = true;
  /// vtkMeshGeodesicDistance's method: fast marching, the most accurate for its cost, with no
  /// set-up to speak of.
  GeodesicMethod DistanceMethod = GeodesicMethod::FastMarching;
};

} // namespace meshskeleton

#endif
