// SPDX-License-Identifier: BSD-3-Clause
// vtkMeshGeodesicDistance: accuracy of each method on the unit sphere against the great-circle
// distance, seeds given as ids or as points, unreachable components, surface paths and errors.
#include "FilterTestUtilities.h"
#include "MeshSkeletonTestUtilities.h"
#include "vtkAppendPolyData.h"
#include "vtkCellArray.h"
#include "vtkDataArray.h"
#include "vtkErrorMessageObserver.h"
#include "vtkExecutive.h"
#include "vtkMeshGeodesicDistance.h"
#include "vtkMeshPreparation.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSphereSource.h"
#include "vtkTransform.h"
#include "vtkTransformPolyDataFilter.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace
{

/// Mean relative error of GeodesicDistance against acos(p . q) from the seed point, over the
/// vertices farther than 0.1 from the seed (relative error is meaningless at the seed).
double MeanRelativeErrorOnUnitSphere(vtkPolyData* mesh, vtkIdType seed)
{
  vtkDataArray* distance = mesh->GetPointData()->GetArray("GeodesicDistance");
  double p[3];
  mesh->GetPoint(seed, p);
  double sum = 0.0;
  int count = 0;
  for (vtkIdType i = 0; i < mesh->GetNumberOfPoints(); ++i)
  {
    double q[3];
    mesh->GetPoint(i, q);
    const double exact =
      std::acos(std::max(-1.0, std::min(1.0, p[0] * q[0] + p[1] * q[1] + p[2] * q[2])));
    if (exact > 0.1)
    {
      sum += std::abs(distance->GetTuple1(i) - exact) / exact;
      ++count;
    }
  }
  return sum / count;
}

} // namespace

int TestMeshGeodesicDistance(int, char*[])
{
  meshskeleton::testing::Checker check("TestMeshGeodesicDistance");

  vtkNew<vtkSphereSource> sphere;
  sphere->SetRadius(1.0);
  sphere->SetThetaResolution(120);
  sphere->SetPhiResolution(120);
  vtkNew<vtkMeshPreparation> preparation;
  preparation->SetInputConnection(sphere->GetOutputPort());
  preparation->Update();
  // Seed on the equator (from the pole, the meridians are edges and Dijkstra would be exact);
  // path target 2 radians away along a great circle that follows no edge (not antipodal, where
  // every direction is a shortest path).
  auto nearestVertex = [&preparation](double x, double y, double z)
  {
    vtkIdType nearest = 0;
    double best = 1e9;
    for (vtkIdType i = 0; i < preparation->GetOutput()->GetNumberOfPoints(); ++i)
    {
      double q[3];
      preparation->GetOutput()->GetPoint(i, q);
      const double gap = std::hypot(q[0] - x, q[1] - y, q[2] - z);
      if (gap < best)
      {
        best = gap;
        nearest = i;
      }
    }
    return nearest;
  };
  const vtkIdType seed = nearestVertex(1.0, 0.0, 0.0);
  const vtkIdType target = nearestVertex(std::cos(2.0), 0.6 * std::sin(2.0), 0.8 * std::sin(2.0));
  double previousError = 1.0;

  // Measured on this UV sphere (14,162 vertices, long thin triangles near the poles) from a seed
  // on the equator: Dijkstra 8.0%, heat 1.6%, fast marching 0.12%, exact 0.016% (the faceting, not
  // the solver); the tolerances are 1.5 times those, so each method must stay as good as it is.
  const struct
  {
    int Method;
    const char* Name;
    double Tolerance;
  } methods[] = { { vtkMeshGeodesicDistance::DIJKSTRA, "Dijkstra", 0.12 },
    { vtkMeshGeodesicDistance::HEAT, "heat", 0.025 },
    { vtkMeshGeodesicDistance::FASTMARCHING, "fast marching", 0.0018 },
    { vtkMeshGeodesicDistance::EXACT, "exact", 0.00024 } };
  for (const auto& method : methods)
  {
    vtkNew<vtkMeshGeodesicDistance> geodesic;
    geodesic->SetInputConnection(preparation->GetOutputPort());
    geodesic->SetGeodesicMethod(method.Method);
    geodesic->AddSeedId(seed);
    geodesic->AddTargetId(target);
    geodesic->Update();
    vtkPolyData* output = geodesic->GetOutput();
    const double error = MeanRelativeErrorOnUnitSphere(output, seed);
    std::cout << method.Name << ": mean relative error " << error << " on "
              << output->GetNumberOfPoints() << " vertices\n";
    check.True(
      std::string(method.Name) + ": mean relative error below " + std::to_string(method.Tolerance),
      error < method.Tolerance, std::to_string(error));
    check.True(std::string(method.Name) + ": more accurate than the method before it",
      error < previousError);
    previousError = error;

    // The surface path to the target: its length is the target's distance, and it stays on the
    // sphere (within the chord error of this mesh).
    vtkPolyData* paths = geodesic->GetOutput(1);
    check.Equal(std::string(method.Name) + ": one path", paths->GetNumberOfCells(), 1);
    if (paths->GetNumberOfCells() == 1)
    {
      double length = 0.0;
      double worstRadius = 0.0;
      for (vtkIdType i = 0; i + 1 < paths->GetNumberOfPoints(); ++i)
      {
        double a[3], b[3];
        paths->GetPoint(i, a);
        paths->GetPoint(i + 1, b);
        length += std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) +
          (a[2] - b[2]) * (a[2] - b[2]));
        worstRadius =
          std::max(worstRadius, std::abs(std::sqrt(b[0] * b[0] + b[1] * b[1] + b[2] * b[2]) - 1.0));
      }
      // Against the great-circle distance of the target: the path is traced across triangles,
      // so it is a true surface path even for Dijkstra, whose edge distance is longer.
      double p[3], q[3];
      output->GetPoint(seed, p);
      output->GetPoint(target, q);
      const double greatCircle = std::acos(p[0] * q[0] + p[1] * q[1] + p[2] * q[2]);
      const double pathTolerance = method.Method == vtkMeshGeodesicDistance::DIJKSTRA ? 0.08 : 0.01;
      check.Near(std::string(method.Name) + ": path length = great-circle distance (" +
          std::to_string(pathTolerance) + ")",
        length, greatCircle, pathTolerance * greatCircle);
      check.True(std::string(method.Name) + ": path on the surface", worstRadius < 1e-3,
        std::to_string(worstRadius));
    }
  }

  // A seed given as a point is snapped to the nearest vertex: same field as the seed id.
  {
    vtkNew<vtkPoints> seedPoint;
    seedPoint->InsertNextPoint(1.05, 0.0, 0.0);
    vtkNew<vtkPolyData> seeds;
    seeds->SetPoints(seedPoint);
    vtkNew<vtkMeshGeodesicDistance> byPoint;
    byPoint->SetInputConnection(preparation->GetOutputPort());
    byPoint->SetInputData(1, seeds);
    byPoint->Update();
    vtkNew<vtkMeshGeodesicDistance> byId;
    byId->SetInputConnection(preparation->GetOutputPort());
    byId->AddSeedId(seed);
    byId->Update();
    double largest = 0.0;
    vtkDataArray* a = byPoint->GetOutput()->GetPointData()->GetArray("GeodesicDistance");
    vtkDataArray* b = byId->GetOutput()->GetPointData()->GetArray("GeodesicDistance");
    for (vtkIdType i = 0; i < a->GetNumberOfTuples(); ++i)
    {
      largest = std::max(largest, std::abs(a->GetTuple1(i) - b->GetTuple1(i)));
    }
    check.True("seed point snapped to the nearest vertex", largest == 0.0, std::to_string(largest));
  }

  // Two spheres: the one without a seed is unreachable, NaN for every method.
  {
    vtkNew<vtkTransform> shift;
    shift->Translate(3, 0, 0);
    vtkNew<vtkTransformPolyDataFilter> shifted;
    shifted->SetInputConnection(preparation->GetOutputPort());
    shifted->SetTransform(shift);
    vtkNew<vtkAppendPolyData> both;
    both->AddInputConnection(preparation->GetOutputPort());
    both->AddInputConnection(shifted->GetOutputPort());
    for (const auto& method : methods)
    {
      vtkNew<vtkMeshGeodesicDistance> geodesic;
      geodesic->SetInputConnection(both->GetOutputPort());
      geodesic->SetGeodesicMethod(method.Method);
      geodesic->AddSeedId(seed);
      geodesic->Update();
      vtkDataArray* distance = geodesic->GetOutput()->GetPointData()->GetArray("GeodesicDistance");
      const vtkIdType half = distance->GetNumberOfTuples() / 2;
      vtkIdType finiteFirst = 0, nanSecond = 0;
      for (vtkIdType i = 0; i < half; ++i)
      {
        finiteFirst += std::isfinite(distance->GetTuple1(i)) ? 1 : 0;
        nanSecond += std::isnan(distance->GetTuple1(half + i)) ? 1 : 0;
      }
      check.True(std::string(method.Name) + ": seeded sphere finite, other sphere NaN",
        finiteFirst == half && nanSecond == half,
        std::to_string(finiteFirst) + " finite, " + std::to_string(nanSecond) + " NaN of " +
          std::to_string(half));
    }
  }

  // Errors, not crashes.
  {
    auto expectError = [&check](vtkMeshGeodesicDistance* geodesic, const std::string& what,
                         const std::string& expected)
    {
      const std::string error = meshskeleton::testing::UpdateAndCollectError(geodesic);
      check.True(what, error.find(expected) != std::string::npos, error);
    };
    vtkNew<vtkMeshGeodesicDistance> noSeed;
    noSeed->SetInputConnection(preparation->GetOutputPort());
    expectError(noSeed, "no seed refused", "No seed");
    vtkNew<vtkMeshGeodesicDistance> outside;
    outside->SetInputConnection(preparation->GetOutputPort());
    outside->AddSeedId(1000000);
    expectError(outside, "seed id outside the mesh refused", "is not a point of the mesh");
    vtkNew<vtkMeshGeodesicDistance> quads;
    quads->SetInputData(meshskeleton::testing::MakeUnitSquareQuad());
    quads->AddSeedId(0);
    expectError(quads, "non-triangle input refused", "vtkMeshPreparation");
  }
  return check.Result();
}
