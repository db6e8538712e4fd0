// SPDX-License-Identifier: BSD-3-Clause
#include "SurfaceWrap.h"

#include "EnclosedVoxels.h"
#include "VoxelDilation.h"
#include "vtkDecimatePro.h"
#include "vtkFloatArray.h"
#include "vtkFlyingEdges3D.h"
#include "vtkImageData.h"
#include "vtkImageGaussianSmooth.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkVoxelModeller.h"
#include "vtkWindowedSincPolyDataFilter.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

namespace meshskeleton
{

namespace
{

/// Empty voxels around the surface, so that the outside is connected round it.
constexpr int BorderVoxels = 3;
/// The blur's standard deviation, in voxels: rounds the voxel steps, keeps one-voxel gaps, and
/// keeps a one-voxel sheet (an open part's shell) above the contour value (0.59 at 0.6 voxel).
constexpr double BlurVoxels = 0.6;
/// Windowed-sinc smoothing of the decimated contour (VTK's recommended pass band).
constexpr int SmoothingIterations = 15;
constexpr double SmoothingPassBand = 0.1;

/// 1 for the voxels of the grid (`bounds`, `dimensions`) that the triangles of `surface` pass
/// through, 0 elsewhere. A voxel is on the surface when a triangle's closest point to its center
/// lies in its cube: then no 6-connected path of empty voxels crosses the surface.
/// `relativeVoxel` is the voxel over the grid's longest side.
std::vector<unsigned char> MarkSurfaceVoxels(vtkPolyData* surface, const double bounds[6],
  const std::array<int, 3>& dimensions, double relativeVoxel)
{
  vtkNew<vtkPolyData> triangles;
  triangles->SetPoints(surface->GetPoints());
  triangles->SetPolys(surface->GetPolys());
  vtkNew<vtkVoxelModeller> voxels;
  voxels->SetInputData(triangles);
  voxels->SetModelBounds(bounds);
  voxels->SetSampleDimensions(dimensions[0], dimensions[1], dimensions[2]);
  // Each triangle is tested against the voxels whose centers lie within half a voxel of its
  // box (the criterion's reach), which keeps the test to a few voxels per small triangle.
  voxels->SetMaximumDistance(std::min(1.0, 0.5 * relativeVoxel));
  voxels->SetScalarTypeToUnsignedChar();
  voxels->Update();
  vtkDataArray* marks = voxels->GetOutput()->GetPointData()->GetScalars();
  std::vector<unsigned char> onSurface(static_cast<std::size_t>(marks->GetNumberOfTuples()));
  for (vtkIdType i = 0; i < marks->GetNumberOfTuples(); ++i)
  {
    onSurface[i] = marks->GetTuple1(i) != 0.0 ? 1 : 0;
  }
  return onSurface;
}

} // namespace

vtkSmartPointer<vtkPolyData> WrapSurface(
  vtkPolyData* surface, const std::vector<ThinSurface>& thin, double voxelSize, int targetVertices)
{
  double bounds[6];
  surface->GetBounds(bounds);
  std::array<int, 3> dimensions;
  double modelBounds[6];
  for (int axis = 0; axis < 3; ++axis)
  {
    const double length = bounds[2 * axis + 1] - bounds[2 * axis];
    dimensions[axis] = static_cast<int>(std::ceil(length / voxelSize)) + 1 + 2 * BorderVoxels;
    modelBounds[2 * axis] = bounds[2 * axis] - BorderVoxels * voxelSize;
    modelBounds[2 * axis + 1] = modelBounds[2 * axis] + (dimensions[axis] - 1) * voxelSize;
  }
  const double longest = (std::max)({ modelBounds[1] - modelBounds[0],
    modelBounds[3] - modelBounds[2], modelBounds[5] - modelBounds[4] });

  std::vector<unsigned char> onSurface =
    MarkSurfaceVoxels(surface, modelBounds, dimensions, voxelSize / longest);
  for (const ThinSurface& part : thin)
  {
    const std::vector<unsigned char> grown = DilateVoxels(dimensions,
      MarkSurfaceVoxels(part.Triangles, modelBounds, dimensions, voxelSize / longest),
      part.Dilation, part.Axes);
    for (std::size_t i = 0; i < onSurface.size(); ++i)
    {
      onSurface[i] = onSurface[i] | grown[i];
    }
  }
  const std::vector<unsigned char> solid = FillEnclosedVoxels(dimensions, onSurface);

  vtkNew<vtkImageData> volume;
  volume->SetDimensions(dimensions.data());
  volume->SetOrigin(modelBounds[0], modelBounds[2], modelBounds[4]);
  volume->SetSpacing(voxelSize, voxelSize, voxelSize);
  vtkNew<vtkFloatArray> occupancy;
  occupancy->SetName("Solid");
  occupancy->SetNumberOfValues(static_cast<vtkIdType>(solid.size()));
  for (std::size_t i = 0; i < solid.size(); ++i)
  {
    occupancy->SetValue(static_cast<vtkIdType>(i), solid[i]);
  }
  volume->GetPointData()->SetScalars(occupancy);
  vtkNew<vtkImageGaussianSmooth> blur;
  blur->SetInputData(volume);
  blur->SetDimensionality(3);
  blur->SetStandardDeviations(BlurVoxels, BlurVoxels, BlurVoxels);
  blur->SetRadiusFactors(2.5, 2.5, 2.5);
  vtkNew<vtkFlyingEdges3D> contour;
  contour->SetInputConnection(blur->GetOutputPort());
  contour->SetValue(0, 0.5);
  contour->ComputeNormalsOff();
  contour->ComputeGradientsOff();
  contour->ComputeScalarsOff();
  contour->Update();
  vtkSmartPointer<vtkPolyData> wrapped = contour->GetOutput();
  if (wrapped->GetNumberOfPolys() == 0)
  {
    return wrapped;
  }
  if (wrapped->GetNumberOfPoints() > targetVertices)
  {
    vtkNew<vtkDecimatePro> decimation;
    decimation->SetInputData(wrapped);
    decimation->SetTargetReduction(1.0 -
      static_cast<double>(targetVertices) / static_cast<double>(wrapped->GetNumberOfPoints()));
    decimation->PreserveTopologyOn();
    decimation->SplittingOff();
    decimation->BoundaryVertexDeletionOff();
    decimation->Update();
    wrapped = decimation->GetOutput();
  }
  vtkNew<vtkWindowedSincPolyDataFilter> smoothing;
  smoothing->SetInputData(wrapped);
  smoothing->SetNumberOfIterations(SmoothingIterations);
  smoothing->SetPassBand(SmoothingPassBand);
  smoothing->NormalizeCoordinatesOn();
  smoothing->BoundarySmoothingOff();
  smoothing->FeatureEdgeSmoothingOff();
  smoothing->NonManifoldSmoothingOn();
  smoothing->Update();
  auto result = vtkSmartPointer<vtkPolyData>::New();
  result->SetPoints(smoothing->GetOutput()->GetPoints());
  result->SetPolys(smoothing->GetOutput()->GetPolys());
  return result;
}

} // namespace meshskeleton
