// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkMDSEmbedding
 * @brief   Pose-invariant 3-D embedding S_MDS of a triangle mesh: its vertices moved so that
 *          Euclidean distances approximate the geodesic distances on the surface.
 *
 * The paper's first stage (Sun, Pan, Wei, section 3.1): bent limbs are straightened and every
 * pose of the same shape maps to nearly the same embedding (up to a rigid motion). Geodesic
 * distance rows come from the method of GeodesicMethod (HEAT switches to LargeMeshGeodesicMethod
 * above HeatMaximumVertices, where its set-up would dominate, and warns when it fails its accuracy
 * check, HeatAccuracyTolerance); the embedding from the MDS core
 * (Filters/Core/LandmarkMDS.h): farthest-point landmarks, landmark MDS with Nystrom
 * triangulation, then NumberOfStressIterations iterations of stress majorization (SMACOF). Meshes
 * of at most FullMatrixMaximumVertices vertices take the reference path instead: classical MDS and
 * SMACOF on the full geodesic matrix, as in the paper.
 *
 * Input: a triangle mesh (vtkPolyData of triangles only; run vtkMeshPreparation first). Anything
 * else (other polygons, lines, vertices, no points, a NaN or infinite coordinate) is an error.
 *
 * Several connected components (connected through shared triangle vertices) are embedded one at a
 * time, each with its own landmarks: geodesic distances between components are undefined, so a
 * single embedding would be meaningless. Points used by no triangle keep their input coordinates.
 * With AlignToInput (default) every component is placed where it lies in the input; without it the
 * components are laid out side by side along +x in the order of their smallest point id, with a
 * gap of a tenth of the largest component's bounding-box diagonal, centered on the x axis.
 *
 * Output: the input's connectivity, point data and cell data, with the points at the embedding
 * (double precision; embedding units are the input's length units, since geodesic distances are
 * lengths on the input), and
 * - point array `OriginalCoordinates` (double, 3 components): the input points;
 * - field array `NormalizedStress` (double, 2 values): sum (d - delta)^2 / sum delta^2 over the
 *   vertex-landmark pairs (all pairs on the full-matrix path) after the classical/Nystrom
 *   initialization and after the stress iterations; with several components, the sums are taken
 *   over all of them;
 * - field array `LandmarkIds` (vtkIdTypeArray): the point ids whose geodesic rows were used, in
 *   farthest-point order per component (on the full-matrix path, every point of the component);
 * - field array `MDSSeconds` (double, 1 value): wall-clock time of the filter.
 *
 * An MDS embedding is defined up to rotation, translation and reflection. A reflected embedding
 * is mirrored back when the signed volumes of the input and of the embedding disagree, so
 * consistently oriented triangles keep their outward normals. With AlignToInput, each component is
 * then rigidly moved (least-squares rotation and translation, no scaling) onto its input points,
 * which keeps the straightened shape in place in a view; otherwise each component is centered.
 *
 * The result is deterministic for a given input, parameters and RandomSeed, whatever the number of
 * threads. Geodesic rows are computed in parallel (vtkSMPTools): LandmarksPerRound at a time when
 * sampling on the rows (the default), all at once after edge-graph sampling (LandmarkSampling).
 * Progress is reported after every geodesic row and stress iteration, and AbortExecute is polled
 * there: an aborted update leaves an empty output without an error (VTK 9.2 does not reset the
 * flag; set it back to 0 before the next update).
 *
 * Defaults: the constructor takes every setting from the cores' default-constructed parameters:
 * FilterDefaults (Filters/Core/Pipeline/FilterDefaults.h: the MDS parameters of this filter, the
 * large-mesh switch, AlignToInput) and SegmentationStageParameters for GeodesicMethod and
 * HeatAccuracyTolerance, which are the segmentation's too.
 *
 * @sa vtkMeshGeodesicDistance vtkProminentSegmentation vtkMeshSkeleton
 */
#ifndef vtkMDSEmbedding_h
#define vtkMDSEmbedding_h

#include "MeshSkeletonFiltersModule.h" // For export macro
#include "vtkMeshSkeletonAlgorithm.h"

class MESHSKELETONFILTERS_EXPORT vtkMDSEmbedding : public vtkMeshSkeletonAlgorithm
{
public:
  static vtkMDSEmbedding* New();
  vtkTypeMacro(vtkMDSEmbedding, vtkMeshSkeletonAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// Number of landmarks whose geodesic rows drive the embedding (clamped to the number of
  /// vertices of each component): enough to keep the Nystrom error well below the residual
  /// stress of articulated shapes; more for very large meshes.
  vtkSetClampMacro(NumberOfLandmarks, int, 4, 4096);
  vtkGetMacro(NumberOfLandmarks, int);
  ///@}

  ///@{
  /// Stress-majorization iterations after the initial embedding (the paper uses 30-50); 0 keeps
  /// the classical/Nystrom embedding.
  vtkSetClampMacro(NumberOfStressIterations, int, 0, 1000);
  vtkGetMacro(NumberOfStressIterations, int);
  ///@}

  ///@{
  /// When GeodesicMethod is HEAT, components with more vertices than HeatMaximumVertices (0 never
  /// switches) are measured by LargeMeshGeodesicMethod instead (one of GeodesicMethods): the heat
  /// method's set-up (sparse Cholesky factorizations) grows faster than the mesh, and its
  /// far-field distances degrade on such fine meshes, while DIJKSTRA's rows are the cheapest and
  /// embed as pose-invariantly as FASTMARCHING's, whose distances are more accurate at several
  /// times the cost. Heat embeds poses the most pose-invariantly, so it is kept wherever it is
  /// affordable (LargeMeshGeodesics in Filters/Core/Pipeline/FilterDefaults.h; figures in
  /// DESIGN.md, Geodesics).
  vtkSetClampMacro(HeatMaximumVertices, vtkIdType, 0, VTK_ID_MAX);
  vtkGetMacro(HeatMaximumVertices, vtkIdType);
  vtkSetClampMacro(LargeMeshGeodesicMethod, int, DIJKSTRA, FASTMARCHING);
  vtkGetMacro(LargeMeshGeodesicMethod, int);
  ///@}

  ///@{
  /// With HEAT: a warning when the heat distances from vertex RandomSeed mod N deviate from
  /// fast marching's by more than this mean relative deviation (one fast-marching solve;
  /// CheckHeatAccuracy). Heat is a few percent off on meshes with long thin triangles
  /// (decimated, CAD-like), where FASTMARCHING should be chosen; 0 never checks.
  vtkSetClampMacro(HeatAccuracyTolerance, double, 0.0, 1.0);
  vtkGetMacro(HeatAccuracyTolerance, double);
  ///@}

  /// How the farthest-point landmarks are sampled (see LandmarkSampling in LandmarkMDS.h).
  enum LandmarkSamplings
  {
    AUTOMATIC_SAMPLING = 0, ///< EDGE_GRAPH for large meshes, ROWS below
    ROW_SAMPLING = 1,       ///< on the geodesic rows, LandmarksPerRound rows at a time
    EDGE_GRAPH_SAMPLING = 2 ///< on the edge graph (Dijkstra), then every row at once
  };

  ///@{
  /// Landmark sampling. ROW_SAMPLING takes the farthest point of the geodesic metric itself, but
  /// its rows come in sequence (the first 8 one by one, then LandmarksPerRound at a time).
  /// EDGE_GRAPH_SAMPLING takes the farthest point of the edge-graph metric (incremental
  /// Dijkstra) and then computes all rows in parallel: both embed poses equally well, and the
  /// edge graph pays with more cores or dear rows (EXACT, FASTMARCHING on large meshes), since
  /// the sampling costs what the parallel rows save (DESIGN.md, Embedding). vtkMeshSkeleton
  /// samples on the rows.
  vtkSetClampMacro(LandmarkSampling, int, AUTOMATIC_SAMPLING, EDGE_GRAPH_SAMPLING);
  vtkGetMacro(LandmarkSampling, int);
  void SetLandmarkSamplingToAutomatic() { this->SetLandmarkSampling(AUTOMATIC_SAMPLING); }
  void SetLandmarkSamplingToRows() { this->SetLandmarkSampling(ROW_SAMPLING); }
  void SetLandmarkSamplingToEdgeGraph() { this->SetLandmarkSampling(EDGE_GRAPH_SAMPLING); }
  ///@}

  ///@{
  /// Chooses the first landmark of each component (vertex mt19937(seed)() mod N; every further
  /// landmark is the farthest one). Same seed, same output.
  vtkSetClampMacro(RandomSeed, int, 0, VTK_INT_MAX);
  vtkGetMacro(RandomSeed, int);
  ///@}

  ///@{
  /// Components of at most this many vertices are embedded from the full geodesic matrix (the
  /// paper's method, O(N^2) memory and time); larger ones by landmarks, which with refinement
  /// come within a few percent of its stress.
  vtkSetClampMacro(FullMatrixMaximumVertices, int, 0, 10000);
  vtkGetMacro(FullMatrixMaximumVertices, int);
  ///@}

  ///@{
  /// Landmarks chosen per farthest-point round, whose geodesic rows are computed in parallel. 1 is
  /// exact farthest-point sampling, one row at a time; more choose a round greedily against a
  /// triangle-inequality bound (see LandmarkMDS.h). Independent of the thread count, so the
  /// result is too. This filter's default differs from the whole pipeline's: several per round
  /// are as pose-invariant and faster with dear rows (FilterDefaults::Embedding).
  vtkSetClampMacro(LandmarksPerRound, int, 1, 64);
  vtkGetMacro(LandmarksPerRound, int);
  ///@}

  ///@{
  /// Move each component's embedding rigidly onto its input points (see the class description).
  vtkSetMacro(AlignToInput, bool);
  vtkGetMacro(AlignToInput, bool);
  vtkBooleanMacro(AlignToInput, bool);
  ///@}

  ///@{
  /// Results of the last update (also in the output's field data): the normalized stress before
  /// and after the stress iterations, and the number of embedded components.
  double GetNormalizedStressBefore() const { return this->NormalizedStressBefore; }
  double GetNormalizedStressAfter() const { return this->NormalizedStressAfter; }
  vtkGetMacro(NumberOfEmbeddedComponents, vtkIdType);
  ///@}

protected:
  vtkMDSEmbedding();
  ~vtkMDSEmbedding() override;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  // Value-initialized here; the constructor sets the defaults (see the class description).
  int NumberOfLandmarks{};
  int NumberOfStressIterations{};
  int RandomSeed{};
  int FullMatrixMaximumVertices{};
  int LandmarksPerRound{};
  vtkIdType HeatMaximumVertices{};
  int LargeMeshGeodesicMethod{};
  double HeatAccuracyTolerance{};
  int LandmarkSampling{};
  bool AlignToInput{};

  double NormalizedStressBefore = 0.0;
  double NormalizedStressAfter = 0.0;
  vtkIdType NumberOfEmbeddedComponents = 0;

private:
  vtkMDSEmbedding(const vtkMDSEmbedding&) = delete;
  void operator=(const vtkMDSEmbedding&) = delete;
};

#endif
