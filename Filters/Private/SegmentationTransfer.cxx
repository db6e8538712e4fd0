// SPDX-License-Identifier: BSD-3-Clause
#include "SegmentationTransfer.h"

#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkIdList.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkStaticCellLocator.h"
#include "vtkStaticPointLocator.h"

#include <limits>

namespace meshskeleton
{

namespace
{

/// The vertex of `source`'s triangle closest to `x` that is nearest to that closest point, and
/// that triangle.
void FindNearest(vtkPolyData* source, vtkStaticCellLocator* locator, const double x[3],
  vtkIdType& vertex, vtkIdType& cell)
{
  double closest[3], distance2;
  int subId;
  locator->FindClosestPoint(x, closest, cell, subId, distance2);
  vtkIdType size;
  const vtkIdType* ids;
  source->GetCellPoints(cell, size, ids);
  double best = std::numeric_limits<double>::infinity();
  for (vtkIdType k = 0; k < size; ++k)
  {
    double p[3];
    source->GetPoint(ids[k], p);
    const double d = (p[0] - closest[0]) * (p[0] - closest[0]) +
      (p[1] - closest[1]) * (p[1] - closest[1]) + (p[2] - closest[2]) * (p[2] - closest[2]);
    if (d < best)
    {
      best = d;
      vertex = ids[k];
    }
  }
}

/// Replaces in `target` the arrays of `copied` that it also has, and adds the others.
void AddArrays(vtkFieldData* target, vtkFieldData* copied)
{
  for (int i = 0; i < copied->GetNumberOfArrays(); ++i)
  {
    target->AddArray(copied->GetAbstractArray(i));
  }
}

} // namespace

void TransferSegmentation(vtkPolyData* source, vtkPolyData* target, vtkPolyData* featurePoints)
{
  vtkNew<vtkStaticCellLocator> locator;
  locator->SetDataSet(source);
  locator->BuildLocator();

  const vtkIdType numberOfPoints = target->GetNumberOfPoints();
  vtkNew<vtkPointData> pointData;
  pointData->CopyAllocate(source->GetPointData(), numberOfPoints);
  for (vtkIdType point = 0; point < numberOfPoints; ++point)
  {
    double x[3];
    target->GetPoint(point, x);
    vtkIdType vertex = 0, cell = 0;
    FindNearest(source, locator, x, vertex, cell);
    pointData->CopyData(source->GetPointData(), vertex, point);
  }

  const vtkIdType numberOfCells = target->GetNumberOfCells();
  vtkNew<vtkCellData> cellData;
  cellData->CopyAllocate(source->GetCellData(), numberOfCells);
  vtkNew<vtkIdList> ids;
  for (vtkIdType targetCell = 0; targetCell < numberOfCells; ++targetCell)
  {
    target->GetCellPoints(targetCell, ids);
    double centroid[3] = { 0.0, 0.0, 0.0 };
    for (vtkIdType k = 0; k < ids->GetNumberOfIds(); ++k)
    {
      double p[3];
      target->GetPoint(ids->GetId(k), p);
      for (int axis = 0; axis < 3; ++axis)
      {
        centroid[axis] += p[axis] / static_cast<double>(ids->GetNumberOfIds());
      }
    }
    vtkIdType vertex = 0, cell = 0;
    FindNearest(source, locator, centroid, vertex, cell);
    cellData->CopyData(source->GetCellData(), cell, targetCell);
  }

  // Feature points: the nearest point of the target, flagged there only.
  vtkDataArray* flags = pointData->GetArray("FeaturePoint");
  if (flags)
  {
    flags->Fill(0.0);
  }
  vtkDataArray* pointIds = featurePoints->GetPointData()->GetArray("PointId");
  if (pointIds && numberOfPoints > 0)
  {
    vtkNew<vtkStaticPointLocator> points;
    points->SetDataSet(target);
    points->BuildLocator();
    for (vtkIdType i = 0; i < featurePoints->GetNumberOfPoints(); ++i)
    {
      const vtkIdType nearest = points->FindClosestPoint(featurePoints->GetPoint(i));
      pointIds->SetTuple1(i, static_cast<double>(nearest));
      if (flags)
      {
        flags->SetTuple1(nearest, 1.0);
      }
    }
  }
  AddArrays(target->GetPointData(), pointData);
  AddArrays(target->GetCellData(), cellData);
  target->GetPointData()->SetActiveScalars("SegmentId");
  target->GetCellData()->SetActiveScalars("SegmentId");
}

} // namespace meshskeleton
