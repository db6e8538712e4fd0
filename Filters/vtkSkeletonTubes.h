// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkSkeletonTubes
 * @brief   The skeleton drawn as tubes whose thickness follows its Radius, for pictures: what
 *          `mesh-skeleton --png`, the README's gallery and the plugin's Skeleton Tubes show.
 *
 * The input is a skeleton as the skeleton filters write it (polylines with the point array
 * Radius, the local thickness of the mesh, and the cell array BranchId). Each polyline becomes a
 * capped tube (vtkTubeFilter, radius by absolute scalar) of radius RadiusScale times Radius, and
 * at least MinimumRadiusFraction of the skeleton's bounding-box diagonal, so that a point of radius
 * 0 (or a skeleton without Radius) still shows. A tube of the whole Radius would be the mesh
 * itself; a fraction of it reads as a skeleton inside a translucent surface while thick parts stay
 * thicker. The output keeps the point and cell arrays, with BranchId as the active cell scalars,
 * so that ParaView colors the tubes by branch.
 *
 * @sa vtkMeshSkeleton vtkNodeRingSkeleton vtkTubeFilter
 */
#ifndef vtkSkeletonTubes_h
#define vtkSkeletonTubes_h

#include "MeshSkeletonFiltersModule.h" // For export macro
#include "vtkPolyDataAlgorithm.h"

class MESHSKELETONFILTERS_EXPORT vtkSkeletonTubes : public vtkPolyDataAlgorithm
{
public:
  static vtkSkeletonTubes* New();
  vtkTypeMacro(vtkSkeletonTubes, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// Tube radius as a fraction of the point array Radius (default 0.25).
  vtkSetClampMacro(RadiusScale, double, 0.0, 1.0);
  vtkGetMacro(RadiusScale, double);
  ///@}

  ///@{
  /// The smallest tube radius, as a fraction of the skeleton's bounding-box diagonal
  /// (default 0.003).
  vtkSetClampMacro(MinimumRadiusFraction, double, 0.0, 0.1);
  vtkGetMacro(MinimumRadiusFraction, double);
  ///@}

  ///@{
  /// Sides of each tube (default 16).
  vtkSetClampMacro(NumberOfSides, int, 3, 64);
  vtkGetMacro(NumberOfSides, int);
  ///@}

  /**
   * The color of segment or branch `segment` (SegmentId, BranchId) in the project's pictures:
   * gray for the core (0), then Brewer's qualitative Set1 without its gray, repeating after eight
   * branches; a branch and its segment of the mesh get the same color.
   */
  static void GetSegmentColor(int segment, double rgb[3]);

protected:
  vtkSkeletonTubes() = default;
  ~vtkSkeletonTubes() override = default;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  double RadiusScale = 0.25;
  double MinimumRadiusFraction = 0.003;
  int NumberOfSides = 16;

private:
  vtkSkeletonTubes(const vtkSkeletonTubes&) = delete;
  void operator=(const vtkSkeletonTubes&) = delete;
};

#endif
