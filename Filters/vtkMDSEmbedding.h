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
 * triangulation, then NumberOfStressIterations iterations of stress majorisation (SMACOF). Meshes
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
 * gap of a tenth of the largest component's bounding-box diagonal, centred on the x axis.
 *
 * Output: the input's connectivity, point data and cell data, with the points at the embedding
 * (double precision; embedding units are the input's length units, since geodesic distances are
 * lengths on the input), and
 * - point array `OriginalCoordinates` (double, 3 components): the input points;
 * - field array `NormalizedStress` (double, 2 values): sum (d - delta)^2 / sum delta^2 over the
 *   vertex-landmark pairs (all pairs on the full-matrix path) after the classical/Nystrom
 *   initialisation and after the stress iterations; with several components, the sums are taken
 *   over all of them;
 * - field array `LandmarkIds` (vtkIdTypeArray): the point ids whose geodesic rows were used, in
 *   farthest-point order per component (on the full-matrix path, every point of the component);
 * - field array `MDSSeconds` (double, 1 value): wall-clock time of the filter.
 *
 * An MDS embedding is defined up to rotation, translation and reflection. A reflected embedding
 * is mirrored back when the signed volumes of the input and of the embedding disagree, so
 * consistently oriented triangles keep their outward normals. With AlignToInput, each component is
 * then rigidly moved (least-squares rotation and translation, no scaling) onto its input points,
 * which keeps the straightened shape in place in a view; otherwise each component is centred.
 *
 * The result is deterministic for a given input, parameters and RandomSeed, whatever the number of
 * threads. Geodesic rows are computed in parallel (vtkSMPTools): LandmarksPerRound at a time when
 * sampling on the rows (the default), all at once after edge-graph sampling (LandmarkSampling).
 * Progress is reported after every geodesic row and stress iteration, and AbortExecute is polled
 * there: an aborted update leaves an empty output without an error (VTK 9.2 does not reset the
 * flag; set it back to 0 before the next update).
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
  /// vertices of each component). Default 64, the core's: the Nystrom error then stays well below
  /// the residual stress of articulated shapes; 128 for very large meshes.
  vtkSetClampMacro(NumberOfLandmarks, int, 4, 4096);
  vtkGetMacro(NumberOfLandmarks, int);
  ///@}

  ///@{
  /// Stress-majorisation iterations after the initial embedding; 0 keeps the classical/Nystrom
  /// embedding. Default 40, the middle of the paper's 30-50.
  vtkSetClampMacro(NumberOfStressIterations, int, 0, 1000);
  vtkGetMacro(NumberOfStressIterations, int);
  ///@}

  ///@{
  /// When GeodesicMethod is HEAT, components with more vertices than this are measured by
  /// LargeMeshGeodesicMethod instead. The heat method's set-up (sparse Cholesky factorisations)
  /// grows faster than the mesh: on two cores 1.5 s and 0.2 GB at 100k vertices, about 7 s at
  /// 300k, 23-67 s and 2.2-2.7 GB at 1M (a 1M-vertex star: 55 s and 2.2 GB for the embedding
  /// with heat, 33 s and 1 GB with Dijkstra), and its far-field distances degrade on such fine
  /// meshes (heat decays over a few hundred edge lengths; the star's stress is 0.0047 with heat
  /// rows, 0.0028 with Dijkstra rows). Heat embeds the TOSCA pairs the most pose-invariantly
  /// (centaur 3.7% against 4.4-4.5% for Dijkstra and fast marching), so it is kept wherever it
  /// is affordable. Default 200,000; 0 never switches.
  vtkSetClampMacro(HeatMaximumVertices, vtkIdType, 0, VTK_ID_MAX);
  vtkGetMacro(HeatMaximumVertices, vtkIdType);
  ///@}

  ///@{
  /// The method that replaces HEAT above HeatMaximumVertices (one of GeodesicMethods). Default
  /// DIJKSTRA: on a 1M-vertex star (64 landmarks, two loaded cores) the whole embedding takes
  /// 27 s wall and 29 s of CPU with Dijkstra rows (0.2 s of one core each) against 144 s wall and
  /// 86 s of CPU with FASTMARCHING rows (1.1 s each), which cannot meet the minute even on idle
  /// cores; on TOSCA both are as pose invariant (wolf 2.1% and 1.8%, centaur 4.4% and 4.5%).
  /// FASTMARCHING has the more accurate distances (Dijkstra's follow the edges, a few percent
  /// long), at five times the cost.
  vtkSetClampMacro(LargeMeshGeodesicMethod, int, DIJKSTRA, FASTMARCHING);
  vtkGetMacro(LargeMeshGeodesicMethod, int);
  ///@}

  ///@{
  /// With HEAT: a warning when the heat distances from vertex RandomSeed mod N deviate from
  /// fast marching's by more than this mean relative deviation (meshes with long thin triangles:
  /// up to 4-7%, choose FASTMARCHING there; regular meshes: under 3%). Default 0.05, as
  /// vtkMeshSkeleton's; 0 never checks.
  vtkSetClampMacro(HeatAccuracyTolerance, double, 0.0, 1.0);
  vtkGetMacro(HeatAccuracyTolerance, double);
  ///@}

  /// How the farthest-point landmarks are sampled (see LandmarkSampling in LandmarkMDS.h).
  enum LandmarkSamplings
  {
    AUTOMATIC_SAMPLING = 0, ///< EDGE_GRAPH from 50,000 vertices on, ROWS below
    ROW_SAMPLING = 1,       ///< on the geodesic rows, LandmarksPerRound rows at a time
    EDGE_GRAPH_SAMPLING = 2 ///< on the edge graph (Dijkstra), then every row at once
  };

  ///@{
  /// Landmark sampling. ROW_SAMPLING takes the farthest point of the geodesic metric itself, but
  /// its rows come in sequence (the first 8 one by one, then LandmarksPerRound at a time).
  /// EDGE_GRAPH_SAMPLING takes the farthest point of the edge-graph metric (incremental Dijkstra,
  /// 0.2-0.4 s at 100k vertices, 3-5 s at 1M on loaded cores) and then computes all rows in
  /// parallel. Both embed the TOSCA pairs equally well (heat: wolf 1.6% and 1.7%, centaur 3.8%
  /// and 3.7%), but on two shared cores the edge graph measured no faster (100k-vertex star,
  /// heat: 4.6-5.0 s against 4.3 s for the whole filter), since the sampling costs what the
  /// parallel rows save; it pays with more cores or dear rows (EXACT, FASTMARCHING at 1M).
  /// Default ROW_SAMPLING, the landmarks vtkMeshSkeleton chooses.
  vtkSetClampMacro(LandmarkSampling, int, AUTOMATIC_SAMPLING, EDGE_GRAPH_SAMPLING);
  vtkGetMacro(LandmarkSampling, int);
  void SetLandmarkSamplingToAutomatic() { this->SetLandmarkSampling(AUTOMATIC_SAMPLING); }
  void SetLandmarkSamplingToRows() { this->SetLandmarkSampling(ROW_SAMPLING); }
  void SetLandmarkSamplingToEdgeGraph() { this->SetLandmarkSampling(EDGE_GRAPH_SAMPLING); }
  ///@}

  ///@{
  /// Chooses the first landmark of each component (vertex mt19937(seed)() mod N; every further
  /// landmark is the farthest one). Same seed, same output. Default 0.
  vtkSetClampMacro(RandomSeed, int, 0, VTK_INT_MAX);
  vtkGetMacro(RandomSeed, int);
  ///@}

  ///@{
  /// Components of at most this many vertices are embedded from the full geodesic matrix (the
  /// paper's method, O(N^2) memory and time: 10,000 vertices need 800 MB); larger ones by
  /// landmarks. Default 500, the core's: up to there the full matrix costs about 0.1 s, and
  /// landmarks with refinement come within a few percent of its stress.
  vtkSetClampMacro(FullMatrixMaximumVertices, int, 0, 10000);
  vtkGetMacro(FullMatrixMaximumVertices, int);
  ///@}

  ///@{
  /// Landmarks chosen per farthest-point round, whose geodesic rows are computed in parallel. 1 is
  /// exact farthest-point sampling, one row at a time; more choose a round greedily against a
  /// triangle-inequality bound (see LandmarkMDS.h). Independent of the thread count, so the
  /// result is too. Default 8: as pose-invariant as 1 on the TOSCA pairs (centaur 3.6% and 3.8%),
  /// and 1.6 times faster with EXACT rows on two cores (heat rows are too cheap to gain).
  vtkSetClampMacro(LandmarksPerRound, int, 1, 64);
  vtkGetMacro(LandmarksPerRound, int);
  ///@}

  ///@{
  /// Move each component's embedding rigidly onto its input points (see the class description).
  /// Default on.
  vtkSetMacro(AlignToInput, bool);
  vtkGetMacro(AlignToInput, bool);
  vtkBooleanMacro(AlignToInput, bool);
  ///@}

  ///@{
  /// Results of the last update (also in the output's field data): the normalised stress before
  /// and after the stress iterations, and the number of embedded components.
  double GetNormalizedStressBefore() const { return this->NormalizedStressBefore; }
  double GetNormalizedStressAfter() const { return this->NormalizedStressAfter; }
  vtkGetMacro(NumberOfEmbeddedComponents, vtkIdType);
  ///@}

protected:
  vtkMDSEmbedding();
  ~vtkMDSEmbedding() override;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int NumberOfLandmarks = 64;
  int NumberOfStressIterations = 40;
  int RandomSeed = 0;
  int FullMatrixMaximumVertices = 500;
  int LandmarksPerRound = 8;
  vtkIdType HeatMaximumVertices = 200000;
  int LargeMeshGeodesicMethod = DIJKSTRA;
  double HeatAccuracyTolerance = 0.05;
  int LandmarkSampling = ROW_SAMPLING;
  bool AlignToInput = true;

  double NormalizedStressBefore = 0.0;
  double NormalizedStressAfter = 0.0;
  vtkIdType NumberOfEmbeddedComponents = 0;

private:
  vtkMDSEmbedding(const vtkMDSEmbedding&) = delete;
  void operator=(const vtkMDSEmbedding&) = delete;
};

#endif
