// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkSegmentationSettingsAlgorithm
 * @brief   Abstract base of the filters that segment a mesh by prominent segmentation: the
 *          settings of the geodesics, the MDS embedding, the feature points, the core extraction
 *          and the boundary refinement, held once.
 *
 * vtkProminentSegmentation (the segmentation stage as a filter) and vtkMeshSkeleton (the whole
 * pipeline) run the same segmentation (Filters/Core/Segmentation/SegmentationStage.h) with the
 * same settings, defaults and ranges. They derive from this class so that a setting is
 * declared, documented, clamped and printed in one place, and so that one function maps it onto
 * the cores for both (Filters/Private/ParameterMapping.h).
 *
 * GeodesicMethod (vtkMeshSkeletonAlgorithm) measures the landmark rows, the MDS, the Voronoi
 * split of shared pieces and, in vtkMeshSkeleton, the node rings.
 *
 * Defaults: the constructor takes every setting from a default-constructed
 * SegmentationStageParameters (Filters/Core/Segmentation/SegmentationStage.h and the structs it
 * holds), except MinimumComponentVertices (FilterDefaults, Filters/Core/Pipeline/FilterDefaults.h).
 *
 * The class has no New(): it computes nothing itself (RequestData is the subclasses'), and the
 * wrappers make it abstract in Python. Its enumerations are the subclasses' too, so that
 * `vtkMeshSkeleton::FLIPPING` (C++) and `vtkMeshSkeleton.FLIPPING` (Python) work.
 *
 * @sa vtkMeshSkeletonAlgorithm vtkProminentSegmentation vtkMeshSkeleton vtkMDSEmbedding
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
    INVERSION = 0, ///< the paper's spherical mirroring r -> R^2/r
    FLIPPING = 1   ///< r -> 2R - r
  };

  ///@{
  /// Heat's accuracy check and the MDS embedding: as vtkMDSEmbedding's settings of the same
  /// names. vtkProminentSegmentation uses the MDS settings for a plain-mesh input only, except
  /// NumberOfLandmarks, which is also the number of farthest-point landmarks for an MDS input
  /// without `LandmarkIds`.
  vtkSetClampMacro(HeatAccuracyTolerance, double, 0.0, 1.0);
  vtkGetMacro(HeatAccuracyTolerance, double);
  vtkSetClampMacro(NumberOfLandmarks, int, 4, 4096);
  vtkGetMacro(NumberOfLandmarks, int);
  vtkSetClampMacro(NumberOfStressIterations, int, 0, 1000);
  vtkGetMacro(NumberOfStressIterations, int);
  vtkSetClampMacro(RandomSeed, int, 0, VTK_INT_MAX);
  vtkGetMacro(RandomSeed, int);
  ///@}

  ///@{
  /// Feature points (Filters/Core/Segmentation/FeaturePoints.h): the radius of the neighborhood
  /// in which a feature point is the maximum of the geodesic sum, as a fraction of the largest
  /// geodesic distance; the least relative prominence; FineFeatures uses a smaller radius, to
  /// find small features such as ears that larger neighbors mask (the paper's section 6).
  vtkSetClampMacro(FeatureNeighborhoodFraction, double, 0.005, 0.5);
  vtkGetMacro(FeatureNeighborhoodFraction, double);
  vtkSetClampMacro(MinimumProminence, double, 0.0, 1.0);
  vtkGetMacro(MinimumProminence, double);
  vtkSetMacro(FineFeatures, bool);
  vtkGetMacro(FineFeatures, bool);
  vtkBooleanMacro(FineFeatures, bool);
  ///@}

  ///@{
  /// How the core is found (Filters/Core/Segmentation/ProminentSegmentation.h): FLIPPING, with a
  /// small core tolerance and the separation of feature points that share a piece, finds the
  /// limbs of real meshes; INVERSION is the paper's mirroring (DESIGN.md, Segmentation, compares
  /// them on the Princeton benchmark). The choice also selects the other segmentation parameters
  /// measured for that mirroring (MakeProminentSegmentationParameters).
  vtkSetClampMacro(MirrorMethod, int, INVERSION, FLIPPING);
  vtkGetMacro(MirrorMethod, int);
  void SetMirrorMethodToInversion() { this->SetMirrorMethod(INVERSION); }
  void SetMirrorMethodToFlipping() { this->SetMirrorMethod(FLIPPING); }
  ///@}

  ///@{
  /// Boundary refinement: each connecting ring is moved to a minimum cut on dihedral-angle
  /// capacities in a band around it, so that it follows the concave crease where the branch
  /// meets the core (Katz and Tal 2003; Filters/Core/Segmentation/BoundaryRefinement.h); a branch
  /// whose cut would break the segmentation's invariants keeps its unrefined ring.
  /// RefinementBandWidth: half-width of the band as a fraction of the ring's radius (mean
  /// distance of its vertices from their centroid).
  vtkSetMacro(RefineBoundaries, bool);
  vtkGetMacro(RefineBoundaries, bool);
  vtkBooleanMacro(RefineBoundaries, bool);
  vtkSetClampMacro(RefinementBandWidth, double, 0.05, 4.0);
  vtkGetMacro(RefinementBandWidth, double);
  ///@}

  ///@{
  /// The smallest connected component that is segmented; smaller ones are skipped with a warning
  /// (SegmentId -1, and no skeleton in vtkMeshSkeleton).
  vtkSetClampMacro(MinimumComponentVertices, int, 4, VTK_INT_MAX);
  vtkGetMacro(MinimumComponentVertices, int);
  ///@}

protected:
  vtkSegmentationSettingsAlgorithm();
  ~vtkSegmentationSettingsAlgorithm() override;

  // Value-initialized here; the constructor sets the defaults (see the class description).
  double HeatAccuracyTolerance{};
  int NumberOfLandmarks{};
  int NumberOfStressIterations{};
  int RandomSeed{};
  double FeatureNeighborhoodFraction{};
  double MinimumProminence{};
  bool FineFeatures{};
  int MirrorMethod{};
  bool RefineBoundaries{};
  double RefinementBandWidth{};
  int MinimumComponentVertices{};

private:
  vtkSegmentationSettingsAlgorithm(const vtkSegmentationSettingsAlgorithm&) = delete;
  void operator=(const vtkSegmentationSettingsAlgorithm&) = delete;
};

#endif
