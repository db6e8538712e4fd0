// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file FilterTestUtilities.h
 * @brief Helpers shared by the filter tests (they need VTK, unlike MeshSkeletonTestUtilities.h):
 *        running a filter that should refuse its input, and the small inputs that do.
 */
#ifndef FilterTestUtilities_h
#define FilterTestUtilities_h

#include "vtkAlgorithm.h"
#include "vtkCellArray.h"
#include "vtkCommand.h"
#include "vtkErrorMessageObserver.h"
#include "vtkExecutive.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"

#include <string>

namespace meshskeleton
{
namespace testing
{

/// Updates `algorithm` with an error observer on it and on its executive (which reports the
/// errors of RequestData) and returns the last error message, empty when there was none.
inline std::string UpdateAndCollectError(vtkAlgorithm* algorithm)
{
  vtkNew<vtkErrorMessageObserver> errors;
  algorithm->AddObserver(vtkCommand::ErrorEvent, errors);
  algorithm->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, errors);
  algorithm->Update();
  return errors->GetErrorMessage();
}

/// Signed volume enclosed by the triangles of `mesh` (positive when they face outwards).
inline double SignedVolume(vtkPolyData* mesh)
{
  double volume = 0.0;
  vtkCellArray* polys = mesh->GetPolys();
  vtkIdType size;
  const vtkIdType* ids;
  for (polys->InitTraversal(); polys->GetNextCell(size, ids);)
  {
    double a[3], b[3], c[3];
    mesh->GetPoint(ids[0], a);
    mesh->GetPoint(ids[1], b);
    mesh->GetPoint(ids[2], c);
    volume += vtkMath::Determinant3x3(a, b, c) / 6.0;
  }
  return volume;
}

/// The unit square as one quad: a mesh that is not made of triangles.
inline vtkSmartPointer<vtkPolyData> MakeUnitSquareQuad()
{
  vtkNew<vtkPoints> points;
  points->InsertNextPoint(0, 0, 0);
  points->InsertNextPoint(1, 0, 0);
  points->InsertNextPoint(1, 1, 0);
  points->InsertNextPoint(0, 1, 0);
  vtkNew<vtkCellArray> quad;
  const vtkIdType corners[4] = { 0, 1, 2, 3 };
  quad->InsertNextCell(4, corners);
  auto mesh = vtkSmartPointer<vtkPolyData>::New();
  mesh->SetPoints(points);
  mesh->SetPolys(quad);
  return mesh;
}

} // namespace testing
} // namespace meshskeleton

#endif
