// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkSegmentationSettingsAlgorithm
 * @brief   Abstract base of the filters that segment a mesh by prominent segmentation: the
 *          settings of the geodesics, the MDS embedding, the feature points, the core extraction
 *          and the boundary refinement, held once.
 *
 * vtkProminentSegmentation (the segmentation stage as a filter) and vtkMeshSkeleton (the whole
 * pipeline) run the same segmentation (Filters/Core/SegmentationStage.h) with the same settings,
 * defaults and ranges. They derive from this class so that a setting is declared, documented,
 * clamped and printed in one place, and so that one function maps it onto the cores for both
 * (CopySegmentationSettings in Filters/Private/ParameterMapping.h): a default measured for
 * one filter cannot drift from the other's.
 *
 * The class has no New(): it computes nothing itself (RequestData is the subclasses'), and the
 * wrappers make it abstract in Python. Its enumerations are the subclasses' too, so that
 * `vtkMeshSkeleton::FLIPPING` (C++) and `vtkMeshSkeleton.FLIPPING` (Python) keep working.
 *
 * Defaults: GeodesicMethod HEAT, HeatAccuracyTolerance 0.05, NumberOfLandmarks 64,
 * NumberOfStressIterations 40, RandomSeed 0, FeatureNeighbourhoodFraction 0.1, MinimumProminence
 * 0.05, FineFeatures off, MirrorMethod FLIPPING, RefineBoundaries off, RefinementBandWidth 2,
 * MinimumComponentVertices 50.
 *
 * @sa vtkProminentSegmentation vtkMeshSkeleton vtkMDSEmbedding
 */
#ifndef vtkSegmentationSettingsAlgorithm_h
#define vtkSegmentationSettingsAlgorithm_h

#include "MeshSkeletonFiltersModule.h" // For export macro
#include "vtkMeshSkeletonAlgorithm.h"

class MESHSKELETONFILTERS_EXPORT vtkSegmentationSettingsAlgorithm : public vtkMeshSkeletonAlgorithm
{
public:
  vtkTypeMacro(vtkSegmentationSettingsAlgorithm, vtkMeshSkeletonAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// The mirrorings of the core extraction (see MirrorMethod).
  enum MirrorMethods
  {
    INVERSION = 0,
    FLIPPING = 1
  };

  ///@{
  /// With GeodesicMethod HEAT: a warning when the heat distances from vertex RandomSeed mod N
  /// deviate from fast marching's by more than this mean relative deviation (one fast-marching
  /// solve). Heat can be 4-7% off on meshes with long thin triangles (decimated, CAD-like),
  /// where FASTMARCHING should be chosen, and is within 3% on regular meshes. Default 0.05; 0
  /// never checks.
  vtkSetClampMacro(HeatAccuracyTolerance, double, 0.0, 1.0);
  vtkGetMacro(HeatAccuracyTolerance, double);
  ///@}

  ///@{
  /// MDS embedding (see vtkMDSEmbedding): number of landmarks (default 64), stress iterations
  /// (default 40, the paper's 30-50) and the seed of the first landmark (default 0).
  /// vtkProminentSegmentation uses them for a plain-mesh input only, except NumberOfLandmarks,
  /// which is also the number of farthest-point landmarks for an MDS input without `LandmarkIds`.
  vtkSetClampMacro(NumberOfLandmarks, int, 4, 4096);
  vtkGetMacro(NumberOfLandmarks, int);
  vtkSetClampMacro(NumberOfStressIterations, int, 0, 1000);
  vtkGetMacro(NumberOfStressIterations, int);
  vtkSetClampMacro(RandomSeed, int, 0, VTK_INT_MAX);
  vtkGetMacro(RandomSeed, int);
  ///@}

  ///@{
  /// Feature points: radius of the neighbourhood in which a feature point is the maximum of the
  /// geodesic sum, as a fraction of the largest geodesic distance (default 0.1); least relative
  /// prominence (default 0.05); FineFeatures (default off) uses a 0.04 radius to find small
  /// features such as ears that larger neighbours mask (the paper's section 6).
  vtkSetClampMacro(FeatureNeighbourhoodFraction, double, 0.005, 0.5);
  vtkGetMacro(FeatureNeighbourhoodFraction, double);
  vtkSetClampMacro(MinimumProminence, double, 0.0, 1.0);
  vtkGetMacro(MinimumProminence, double);
  vtkSetMacro(FineFeatures, bool);
  vtkGetMacro(FineFeatures, bool);
  vtkBooleanMacro(FineFeatures, bool);
  ///@}

  ///@{
  /// How the core is found: FLIPPING (default), r -> 2R - r with a 0.02 core tolerance and the
  /// separation of feature points that share a piece (see Filters/Core/ProminentSegmentation.h),
  /// which finds the limbs of real meshes (Princeton mean Rand index error 0.17, CGAL man 5
  /// feature points); INVERSION, the paper's spherical mirroring r -> R^2/r (0.45, man 1). The
  /// choice also selects the other segmentation parameters measured for that mirroring
  /// (MakeProminentSegmentationParameters).
  vtkSetClampMacro(MirrorMethod, int, INVERSION, FLIPPING);
  vtkGetMacro(MirrorMethod, int);
  void SetMirrorMethodToInversion() { this->SetMirrorMethod(INVERSION); }
  void SetMirrorMethodToFlipping() { this->SetMirrorMethod(FLIPPING); }
  ///@}

  ///@{
  /// Boundary refinement (default off): each connecting ring is moved to a minimum cut on
  /// dihedral-angle capacities in a band around it, so that it follows the concave crease where
  /// the branch meets the core (Katz and Tal 2003; Filters/Core/BoundaryRefinement.h); a branch
  /// whose cut would break the segmentation's invariants keeps its unrefined ring.
  /// RefinementBandWidth: half-width of the band as a fraction of the ring's radius (mean
  /// distance of its vertices from their centroid), default 2.
  vtkSetMacro(RefineBoundaries, bool);
  vtkGetMacro(RefineBoundaries, bool);
  vtkBooleanMacro(RefineBoundaries, bool);
  vtkSetClampMacro(RefinementBandWidth, double, 0.05, 4.0);
  vtkGetMacro(RefinementBandWidth, double);
  ///@}

  ///@{
  /// The smallest connected component that is segmented (default 50 vertices); smaller ones are
  /// skipped with a warning (SegmentId -1, and no skeleton in vtkMeshSkeleton).
  vtkSetClampMacro(MinimumComponentVertices, int, 4, VTK_INT_MAX);
  vtkGetMacro(MinimumComponentVertices, int);
  ///@}

protected:
  vtkSegmentationSettingsAlgorithm();
  ~vtkSegmentationSettingsAlgorithm() override = default;

  double HeatAccuracyTolerance = 0.05;
  int NumberOfLandmarks = 64;
  int NumberOfStressIterations = 40;
  int RandomSeed = 0;
  double FeatureNeighbourhoodFraction = 0.1;
  double MinimumProminence = 0.05;
  bool FineFeatures = false;
  int MirrorMethod = FLIPPING;
  bool RefineBoundaries = false;
  double RefinementBandWidth = 2.0;
  int MinimumComponentVertices = 50;

private:
  vtkSegmentationSettingsAlgorithm(const vtkSegmentationSettingsAlgorithm&) = delete;
  void operator=(const vtkSegmentationSettingsAlgorithm&) = delete;
};

#endif
