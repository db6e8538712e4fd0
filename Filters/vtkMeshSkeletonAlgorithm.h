// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkMeshSkeletonAlgorithm
 * @brief   Abstract base of the MeshSkeleton filters that measure geodesic distances on their
 *          input: the choice of the geodesic method, declared once.
 *
 * vtkMeshGeodesicDistance (the distances themselves), vtkMDSEmbedding (the landmark rows),
 * vtkNodeRingSkeleton (the distances from PF_i along each branch) and, through
 * vtkSegmentationSettingsAlgorithm, vtkProminentSegmentation and vtkMeshSkeleton (the whole
 * segmentation) choose among the same four methods, numbered alike. Each subclass says what it
 * measures with the method; vtkMeshGeodesicDistance describes the methods. The default is each
 * subclass's, taken in its constructor from the parameters of the core it runs.
 *
 * The class has no New(): it computes nothing itself. Its enumeration is the subclasses' too, so
 * that `vtkMeshSkeleton::HEAT` (C++) and `vtkMeshSkeleton.HEAT` (Python) work.
 *
 * @sa vtkMeshGeodesicDistance vtkMDSEmbedding vtkSegmentationSettingsAlgorithm
 * vtkNodeRingSkeleton
 */
#ifndef vtkMeshSkeletonAlgorithm_h
#define vtkMeshSkeletonAlgorithm_h

#include "MeshSkeletonFiltersModule.h" // For export macro
#include "vtkPolyDataAlgorithm.h"

class MESHSKELETONFILTERS_EXPORT vtkMeshSkeletonAlgorithm : public vtkPolyDataAlgorithm
{
public:
  vtkTypeMacro(vtkMeshSkeletonAlgorithm, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// The geodesic methods (see vtkMeshGeodesicDistance).
  enum GeodesicMethods
  {
    DIJKSTRA = 0,    ///< shortest paths along the edges
    HEAT = 1,        ///< the heat method
    EXACT = 2,       ///< exact polyhedral geodesics
    FASTMARCHING = 3 ///< fast marching on the triangles
  };

  ///@{
  /// The geodesic method.
  vtkSetClampMacro(GeodesicMethod, int, DIJKSTRA, FASTMARCHING);
  vtkGetMacro(GeodesicMethod, int);
  void SetGeodesicMethodToDijkstra() { this->SetGeodesicMethod(DIJKSTRA); }
  void SetGeodesicMethodToHeat() { this->SetGeodesicMethod(HEAT); }
  void SetGeodesicMethodToExact() { this->SetGeodesicMethod(EXACT); }
  void SetGeodesicMethodToFastMarching() { this->SetGeodesicMethod(FASTMARCHING); }
  ///@}

protected:
  /// `geodesicMethod`: the subclass's default.
  explicit vtkMeshSkeletonAlgorithm(int geodesicMethod);
  ~vtkMeshSkeletonAlgorithm() override;

  int GeodesicMethod;

private:
  vtkMeshSkeletonAlgorithm(const vtkMeshSkeletonAlgorithm&) = delete;
  void operator=(const vtkMeshSkeletonAlgorithm&) = delete;
};

#endif
