// SPDX-License-Identifier: BSD-3-Clause
#include "HoleFilling.h"

#include "MeshConversion.h"
#include "PatchFairing.h"
#include "SurfaceRefinement.h"
#include "vtkCellArray.h"
#include "vtkFillHolesFilter.h"
#include "vtkIdList.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkStaticPointLocator.h"

#include <string>
#include <vector>

namespace meshskeleton
{

namespace
{

/// The cells [first, end) of `cells` as a cell array.
vtkSmartPointer<vtkCellArray> CellRange(vtkCellArray* cells, vtkIdType first, vtkIdType end)
{
  auto range = vtkSmartPointer<vtkCellArray>::New();
  range->AllocateEstimate(end - first, 3);
  vtkNew<vtkIdList> ids;
  for (vtkIdType cell = first; cell < end; ++cell)
  {
    cells->GetCellAtId(cell, ids);
    range->InsertNextCell(ids);
  }
  return range;
}

} // namespace

vtkSmartPointer<vtkPolyData> FillSmallHoles(
  vtkPolyData* prepared, double holeRadius, double patchEdgeLength)
{
  vtkNew<vtkPolyData> surface;
  surface->SetPoints(prepared->GetPoints());
  surface->SetPolys(prepared->GetPolys());
  vtkNew<vtkFillHolesFilter> fill;
  fill->SetInputData(surface);
  fill->SetHoleSize(holeRadius);
  fill->Update();
  // vtkFillHolesFilter appends the patch triangles after the input's.
  vtkCellArray* filled = fill->GetOutput()->GetPolys();
  const vtkIdType kept = prepared->GetNumberOfPolys();
  vtkNew<vtkPolyData> patches;
  patches->SetPoints(prepared->GetPoints());
  patches->SetPolys(CellRange(filled, kept, filled->GetNumberOfCells()));
  vtkSmartPointer<vtkPolyData> refined = SplitLongEdges(patches, patchEdgeLength);

  // The refined patches' points: the loop's are the prepared mesh's (found within rounding of
  // the refinement's scaling), the others new, numbered after them.
  const double same2 = 1e-12 * patchEdgeLength * patchEdgeLength;
  vtkPoints* points = prepared->GetPoints();
  vtkNew<vtkStaticPointLocator> locator;
  locator->SetDataSet(prepared);
  locator->BuildLocator();
  vtkNew<vtkPoints> allPoints;
  allPoints->SetDataTypeToDouble();
  allPoints->DeepCopy(points);
  std::vector<vtkIdType> idOf(static_cast<std::size_t>(refined->GetNumberOfPoints()));
  for (vtkIdType i = 0; i < refined->GetNumberOfPoints(); ++i)
  {
    double p[3], q[3];
    refined->GetPoint(i, p);
    const vtkIdType nearest = locator->FindClosestPoint(p);
    points->GetPoint(nearest, q);
    idOf[i] =
      vtkMath::Distance2BetweenPoints(p, q) <= same2 ? nearest : allPoints->InsertNextPoint(p);
  }
  vtkSmartPointer<vtkCellArray> triangles = CellRange(filled, 0, kept);
  vtkNew<vtkIdList> ids;
  for (vtkIdType cell = 0; cell < refined->GetNumberOfPolys(); ++cell)
  {
    refined->GetPolys()->GetCellAtId(cell, ids);
    for (vtkIdType k = 0; k < ids->GetNumberOfIds(); ++k)
    {
      ids->SetId(k, idOf[ids->GetId(k)]);
    }
    triangles->InsertNextCell(ids);
  }
  auto result = vtkSmartPointer<vtkPolyData>::New();
  result->SetPoints(allPoints);
  result->SetPolys(triangles);

  // Fair the new vertices: the split fan becomes a smooth cap continuing the surface.
  TriangleMesh mesh;
  std::string error;
  if (allPoints->GetNumberOfPoints() > points->GetNumberOfPoints() &&
    ConvertToTriangleMesh(result, mesh, error))
  {
    std::vector<char> free(static_cast<std::size_t>(mesh.GetNumberOfVertices()), 0);
    for (int v = static_cast<int>(points->GetNumberOfPoints()); v < mesh.GetNumberOfVertices(); ++v)
    {
      free[v] = 1;
    }
    const std::vector<Eigen::Vector3d> relaxed = FairPatchVertices(mesh, free);
    for (int v = static_cast<int>(points->GetNumberOfPoints()); v < mesh.GetNumberOfVertices(); ++v)
    {
      allPoints->SetPoint(v, relaxed[v].data());
    }
  }
  return result;
}

} // namespace meshskeleton
