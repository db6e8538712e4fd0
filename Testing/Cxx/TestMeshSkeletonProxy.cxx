// SPDX-License-Identifier: BSD-3-Clause
// vtkMeshSkeleton's multi-resolution path (ProxyVertices below the mesh's size, so that the
// segmentation runs on a simplification and the skeleton on the mesh) against the full-resolution
// run of the same shapes: the proxy is used and reported, the skeleton has the same ends, lies as
// much inside, and its points are within a small fraction of the diagonal of the full-resolution
// skeleton's (symmetric chamfer distance); the segmented mesh carries a label on every vertex of
// the input. A mesh below the working size takes no proxy and gives
// the same skeleton point for point. A simplification with flat triangles is repaired and used.
#include "ArticulatedShapes.h"
#include "MeshSkeletonTestUtilities.h"
#include "SkeletonMetrics.h"
#include "vtkDataArray.h"
#include "vtkErrorMessageObserver.h"
#include "vtkFieldData.h"
#include "vtkMath.h"
#include "vtkMeshSkeleton.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkStaticPointLocator.h"

#include <algorithm>
#include <cmath>
#include <string>

using meshskeleton::synthetic::LimbPose;

namespace
{

/// Mean distance from the points of `from` to the nearest points of `to`.
double MeanNearestDistance(vtkPolyData* from, vtkPolyData* to)
{
  vtkNew<vtkStaticPointLocator> locator;
  locator->SetDataSet(to);
  locator->BuildLocator();
  double sum = 0.0;
  for (vtkIdType i = 0; i < from->GetNumberOfPoints(); ++i)
  {
    double p[3], q[3];
    from->GetPoint(i, p);
    to->GetPoint(locator->FindClosestPoint(p), q);
    sum += std::sqrt(vtkMath::Distance2BetweenPoints(p, q));
  }
  return from->GetNumberOfPoints() > 0 ? sum / from->GetNumberOfPoints() : 0.0;
}

double FieldValue(vtkPolyData* data, const char* name)
{
  vtkDataArray* array = data->GetFieldData()->GetArray(name);
  return array ? array->GetTuple1(0) : -1.0;
}

} // namespace

int TestMeshSkeletonProxy(int, char*[])
{
  meshskeleton::testing::Checker check("TestMeshSkeletonProxy");
  // The symmetric chamfer distance between the two skeletons, as a fraction of the diagonal: the
  // rings are the same surface's, only the segmentation's boundaries move by about a proxy edge
  // (measured 0.0012-0.0014 on these shapes; the skeleton's own distance to the true axes is
  // about 0.005).
  constexpr double ChamferFraction = 0.004;
  const struct
  {
    const char* Name;
    bool Quadruped;
    int Vertices;
    int ProxyVertices;
  } cases[] = {
    { "5 limbs bent 60 degrees", false, 12000, 4000 },
    { "quadruped bent 60 degrees", true, 15000, 5000 },
    // Its simplification has flat triangles (the trunk's vertices lie on straight lines, and
    // collapses keep three in a row): they are flipped or collapsed away, not a reason to
    // segment at full resolution.
    { "quadruped whose simplification has flat triangles", true, 30000, 10000 },
  };
  for (const auto& shapeCase : cases)
  {
    const auto shape = meshskeleton::synthetic::MakeArticulatedShape(shapeCase.Quadruped
        ? meshskeleton::synthetic::MakeQuadrupedParameters(
            LimbPose::Joint, 60.0, shapeCase.Vertices)
        : meshskeleton::synthetic::MakeStarParameters(
            5, LimbPose::Joint, 60.0, shapeCase.Vertices));
    const std::string name = shapeCase.Name;
    if (!check.True(name + ": shape generated", shape.Success, shape.Error))
    {
      continue;
    }
    const vtkIdType numberOfPoints = shape.PolyData->GetNumberOfPoints();
    vtkNew<vtkMeshSkeleton> full;
    full->SetInputData(shape.PolyData);
    full->SetProxyVertices(0);
    full->Update();
    vtkNew<vtkMeshSkeleton> proxy;
    proxy->SetInputData(shape.PolyData);
    proxy->SetProxyVertices(shapeCase.ProxyVertices);
    vtkNew<vtkErrorMessageObserver> messages;
    proxy->AddObserver(vtkCommand::WarningEvent, messages);
    proxy->AddObserver(vtkCommand::ErrorEvent, messages);
    proxy->Update();
    check.True(name + ": no warning or error",
      messages->GetNumberOfWarnings() == 0 && !messages->HasError(), messages->GetErrorMessage());

    vtkPolyData* fullSkeleton = full->GetOutput(0);
    vtkPolyData* proxySkeleton = proxy->GetOutput(0);
    check.Equal(
      name + ": full resolution takes no proxy", FieldValue(fullSkeleton, "ProxyVertices"), 0.0);
    const double proxyVertices = FieldValue(proxySkeleton, "ProxyVertices");
    check.True(name + ": segmented on a proxy of about ProxyVertices vertices",
      std::abs(proxyVertices - shapeCase.ProxyVertices) <= 0.05 * shapeCase.ProxyVertices,
      std::to_string(proxyVertices));
    check.True(name + ": proxy seconds reported", FieldValue(proxySkeleton, "ProxySeconds") >= 0.0);

    const auto fullFigures = meshskeleton::testing::MeasureSkeleton(full, shape);
    const auto proxyFigures = meshskeleton::testing::MeasureSkeleton(proxy, shape);
    check.Equal(name + ": same ends", proxyFigures.Ends, fullFigures.Ends);
    check.Equal(name + ": same junctions", proxyFigures.Junctions, fullFigures.Junctions);
    check.Equal(name + ": one connected skeleton", proxyFigures.Components, 1);
    check.Measured(name + ": as much inside (within 1%)",
      proxyFigures.Inside >= fullFigures.Inside - 0.01, proxyFigures.Inside,
      fullFigures.Inside - 0.01);
    double bounds[6];
    shape.PolyData->GetBounds(bounds);
    const double diagonal = std::sqrt((bounds[1] - bounds[0]) * (bounds[1] - bounds[0]) +
      (bounds[3] - bounds[2]) * (bounds[3] - bounds[2]) +
      (bounds[5] - bounds[4]) * (bounds[5] - bounds[4]));
    const double chamfer = 0.5 *
      (MeanNearestDistance(proxySkeleton, fullSkeleton) +
        MeanNearestDistance(fullSkeleton, proxySkeleton)) /
      diagonal;
    check.Measured(name + ": chamfer distance to the full-resolution skeleton",
      chamfer <= ChamferFraction, chamfer, ChamferFraction);

    // The segmentation is the input's, one label per vertex, each branch in one piece.
    vtkPolyData* segmented = proxy->GetOutput(1);
    vtkDataArray* labels = segmented->GetPointData()->GetArray("SegmentId");
    if (check.True(name + ": segmented mesh has SegmentId on every input point",
          labels && labels->GetNumberOfTuples() == numberOfPoints))
    {
      double range[2];
      labels->GetRange(range);
      check.Equal(name + ": labels from the core to the last branch", range[1],
        static_cast<double>(proxy->GetNumberOfBranches()));
      check.True(name + ": every point labeled", range[0] >= 0.0);
    }

    // Below the working size nothing changes: the skeleton is the full-resolution one.
    vtkNew<vtkMeshSkeleton> small;
    small->SetInputData(shape.PolyData);
    small->SetProxyVertices(static_cast<int>(numberOfPoints));
    small->Update();
    vtkPolyData* smallSkeleton = small->GetOutput(0);
    bool same = smallSkeleton->GetNumberOfPoints() == fullSkeleton->GetNumberOfPoints();
    for (vtkIdType i = 0; same && i < smallSkeleton->GetNumberOfPoints(); ++i)
    {
      double a[3], b[3];
      smallSkeleton->GetPoint(i, a);
      fullSkeleton->GetPoint(i, b);
      same = a[0] == b[0] && a[1] == b[1] && a[2] == b[2];
    }
    check.True(name + ": at the working size, the full-resolution skeleton point for point", same);
  }
  return check.Result();
}
