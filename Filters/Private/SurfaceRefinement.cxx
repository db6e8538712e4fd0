// SPDX-License-Identifier: BSD-3-Clause
#include "SurfaceRefinement.h"

#include "vtkAdaptiveSubdivisionFilter.h"
#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"

namespace meshskeleton
{

namespace
{

/// `points` times `factor`, in double precision.
vtkSmartPointer<vtkPoints> ScalePoints(vtkPoints* points, double factor)
{
  auto scaled = vtkSmartPointer<vtkPoints>::New();
  scaled->SetDataTypeToDouble();
  scaled->SetNumberOfPoints(points->GetNumberOfPoints());
  for (vtkIdType i = 0; i < points->GetNumberOfPoints(); ++i)
  {
    double p[3];
    points->GetPoint(i, p);
    scaled->SetPoint(i, factor * p[0], factor * p[1], factor * p[2]);
  }
  return scaled;
}

} // namespace

vtkSmartPointer<vtkPolyData> SplitLongEdges(vtkPolyData* surface, double maximumEdgeLength)
{
  // vtkAdaptiveSubdivisionFilter clamps its lengths to 1e-6 and above: the surface is scaled so
  // that the length is 1, whatever the units.
  vtkNew<vtkPolyData> triangles;
  triangles->SetPoints(ScalePoints(surface->GetPoints(), 1.0 / maximumEdgeLength));
  triangles->SetPolys(surface->GetPolys());
  vtkNew<vtkAdaptiveSubdivisionFilter> subdivision;
  subdivision->SetInputData(triangles);
  subdivision->SetMaximumEdgeLength(1.0);
  subdivision->SetMaximumTriangleArea(VTK_DOUBLE_MAX); // only edge lengths matter here
  subdivision->SetOutputPointsPrecision(vtkAlgorithm::DOUBLE_PRECISION);
  subdivision->Update();
  vtkSmartPointer<vtkPolyData> refined = subdivision->GetOutput();
  refined->SetPoints(ScalePoints(refined->GetPoints(), maximumEdgeLength));
  return refined;
}

} // namespace meshskeleton
