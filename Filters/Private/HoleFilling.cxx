// SPDX-License-Identifier: BSD-3-Clause
#include "HoleFilling.h"

#include "MeshConversion.h"
#include "PatchFairing.h"
#include "SurfaceRefinement.h"
#include "vtkCellArray.h"
#include "vtkIdList.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkStaticPointLocator.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace meshskeleton
{

namespace
{

/// Relative margin of the refinement's length limit over the rims' longest edge.
constexpr double RimLengthMargin = 1e-6;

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

vtkSmartPointer<vtkPolyData> FillHoles(vtkPolyData* prepared, const TriangleMesh& mesh,
  const std::vector<BoundaryLoop>& holes, double patchEdgeLength, const std::vector<char>& flatLids)
{
  const HolePatches fans = MakeHolePatches(mesh, holes);
  vtkNew<vtkPoints> fanPoints;
  fanPoints->SetDataTypeToDouble();
  fanPoints->DeepCopy(prepared->GetPoints());
  for (const Eigen::Vector3d& center : fans.Centers)
  {
    fanPoints->InsertNextPoint(center.data());
  }
  vtkNew<vtkCellArray> fanTriangles;
  for (const std::array<int, 3>& triangle : fans.Triangles)
  {
    const vtkIdType ids[3] = { triangle[0], triangle[1], triangle[2] };
    fanTriangles->InsertNextCell(3, ids);
  }
  vtkNew<vtkPolyData> patches;
  patches->SetPoints(fanPoints);
  patches->SetPolys(fanTriangles);
  // The rims' longest edge is patchEdgeLength itself: a margin above the rounding of the
  // refinement's scaling keeps it whole, since a split rim edge is a T-junction that leaves the
  // hole open beside it.
  vtkSmartPointer<vtkPolyData> refined =
    SplitLongEdges(patches, patchEdgeLength * (1.0 + RimLengthMargin));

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
  vtkSmartPointer<vtkCellArray> triangles =
    CellRange(prepared->GetPolys(), 0, prepared->GetNumberOfPolys());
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

  // Fair the new vertices: the split fan becomes a smooth cap continuing the surface. A planar
  // cut's lid stays flat: its new vertices lie in its rim's plane, within its bounds, and are
  // held like the mesh (a box's missing face is a face, not a dome).
  struct FlatLid
  {
    RimPlane Plane;
    Eigen::AlignedBox3d Bounds; // the rim's, grown by Margin
    double Margin = 0.0;
  };
  std::vector<FlatLid> lids;
  for (std::size_t h = 0; h < holes.size() && h < flatLids.size(); ++h)
  {
    if (flatLids[h])
    {
      FlatLid lid{ FitRimPlane(mesh, holes[h]), holes[h].Bounds, 0.0 };
      lid.Margin = 1e-6 * holes[h].Bounds.diagonal().norm() + lid.Plane.Deviation;
      lid.Bounds.extend(lid.Bounds.min() - Eigen::Vector3d::Constant(lid.Margin));
      lid.Bounds.extend(lid.Bounds.max() + Eigen::Vector3d::Constant(lid.Margin));
      lids.push_back(lid);
    }
  }
  auto onFlatLid = [&lids](const Eigen::Vector3d& p)
  {
    return std::any_of(lids.begin(), lids.end(),
      [&p](const FlatLid& lid)
      {
        return lid.Bounds.contains(p) &&
          std::abs(lid.Plane.Normal.dot(p - lid.Plane.Center)) <= lid.Margin;
      });
  };
  TriangleMesh filled;
  std::string error;
  if (allPoints->GetNumberOfPoints() > points->GetNumberOfPoints() &&
    ConvertToTriangleMesh(result, filled, error))
  {
    std::vector<char> free(static_cast<std::size_t>(filled.GetNumberOfVertices()), 0);
    for (int v = static_cast<int>(points->GetNumberOfPoints()); v < filled.GetNumberOfVertices();
         ++v)
    {
      free[v] = onFlatLid(filled.GetPoint(v)) ? 0 : 1;
    }
    const std::vector<Eigen::Vector3d> relaxed = FairPatchVertices(filled, free);
    for (int v = static_cast<int>(points->GetNumberOfPoints()); v < filled.GetNumberOfVertices();
         ++v)
    {
      allPoints->SetPoint(v, relaxed[v].data());
    }
  }
  return result;
}

} // namespace meshskeleton
