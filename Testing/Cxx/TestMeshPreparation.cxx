// SPDX-License-Identifier: BSD-3-Clause
// vtkMeshPreparation's report on meshes of known topology, and its cleaning.
#include "FilterTestUtilities.h"
#include "MeshSkeletonTestUtilities.h"
#include "vtkAppendPolyData.h"
#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkCylinderSource.h"
#include "vtkErrorMessageObserver.h"
#include "vtkExecutive.h"
#include "vtkIdList.h"
#include "vtkMeshPreparation.h"
#include "vtkNew.h"
#include "vtkParametricFunctionSource.h"
#include "vtkParametricTorus.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSphereSource.h"
#include "vtkTransform.h"
#include "vtkTransformPolyDataFilter.h"

#include <array>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

namespace
{

struct Expected
{
  vtkIdType Components;
  vtkIdType BoundaryLoops;
  vtkIdType NonManifoldEdges;
  vtkIdType Genus;
};

void CheckReport(meshskeleton::testing::Checker& check, const std::string& name,
  vtkAlgorithmOutput* input, const Expected& expected, double mergeTolerance = 0.0)
{
  vtkNew<vtkMeshPreparation> preparation;
  preparation->SetInputConnection(input);
  preparation->SetMergeTolerance(mergeTolerance);
  preparation->Update();
  vtkPolyData* output = preparation->GetOutput();
  check.Equal(name + ": components", preparation->GetNumberOfComponents(), expected.Components);
  check.Equal(
    name + ": boundary loops", preparation->GetNumberOfBoundaryLoops(), expected.BoundaryLoops);
  check.Equal(name + ": non-manifold edges", preparation->GetNumberOfNonManifoldEdges(),
    expected.NonManifoldEdges);
  check.Equal(name + ": genus", preparation->GetGenus(), expected.Genus);
  check.True(name + ": only triangles",
    output->GetNumberOfPolys() > 0 && output->GetPolys()->IsHomogeneous() == 3);
  check.True(name + ": ComponentId arrays and field data",
    output->GetPointData()->GetArray("ComponentId") &&
      output->GetCellData()->GetArray("ComponentId") && output->GetFieldData()->GetArray("Genus"));
}

vtkSmartPointer<vtkPolyData> MakePolyData(const std::vector<std::array<double, 3>>& points,
  const std::vector<std::vector<vtkIdType>>& cells)
{
  vtkNew<vtkPoints> vtkpoints;
  for (const auto& point : points)
  {
    vtkpoints->InsertNextPoint(point.data());
  }
  vtkNew<vtkCellArray> polys;
  for (const auto& cell : cells)
  {
    polys->InsertNextCell(static_cast<vtkIdType>(cell.size()), cell.data());
  }
  auto mesh = vtkSmartPointer<vtkPolyData>::New();
  mesh->SetPoints(vtkpoints);
  mesh->SetPolys(polys);
  return mesh;
}

/// The corners of the polygons of `mesh`, in their order.
std::vector<std::vector<vtkIdType>> GetPolygons(vtkPolyData* mesh)
{
  std::vector<std::vector<vtkIdType>> polygons;
  vtkNew<vtkIdList> ids;
  for (vtkIdType cellId = 0; cellId < mesh->GetNumberOfPolys(); ++cellId)
  {
    mesh->GetPolys()->GetCellAtId(cellId, ids);
    polygons.emplace_back(ids->begin(), ids->end());
  }
  return polygons;
}

} // namespace

int TestMeshPreparation(int, char*[])
{
  meshskeleton::testing::Checker check("TestMeshPreparation");

  vtkNew<vtkSphereSource> sphere;
  sphere->SetThetaResolution(24);
  sphere->SetPhiResolution(16);
  CheckReport(check, "sphere", sphere->GetOutputPort(), { 1, 0, 0, 0 });

  // The parametric torus repeats its seam points, which the merge joins into a closed genus-1
  // surface (the seam's coordinates agree only to rounding, hence the small tolerance).
  vtkNew<vtkParametricTorus> torusFunction;
  vtkNew<vtkParametricFunctionSource> torus;
  torus->SetParametricFunction(torusFunction);
  torus->SetUResolution(40);
  torus->SetVResolution(20);
  CheckReport(check, "torus", torus->GetOutputPort(), { 1, 0, 0, 1 }, 1e-6);

  vtkNew<vtkTransform> shift;
  shift->Translate(3, 0, 0);
  vtkNew<vtkTransformPolyDataFilter> shifted;
  shifted->SetInputConnection(sphere->GetOutputPort());
  shifted->SetTransform(shift);
  vtkNew<vtkAppendPolyData> twoSpheres;
  twoSpheres->AddInputConnection(sphere->GetOutputPort());
  twoSpheres->AddInputConnection(shifted->GetOutputPort());
  CheckReport(check, "two spheres", twoSpheres->GetOutputPort(), { 2, 0, 0, 0 });

  // vtkCylinderSource gives each facet its own points: the merge stitches them into a tube.
  vtkNew<vtkCylinderSource> cylinder;
  cylinder->SetResolution(32);
  cylinder->CappingOff();
  CheckReport(check, "open cylinder", cylinder->GetOutputPort(), { 1, 2, 0, 0 }, 1e-6);

  // A quad, a repeated triangle, a zero-area triangle and an unused point: cleaned.
  {
    vtkSmartPointer<vtkPolyData> messy =
      MakePolyData({ { 0, 0, 0 }, { 1, 0, 0 }, { 1, 1, 0 }, { 0, 1, 0 }, { 2, 0, 0 }, { 5, 5, 5 } },
        { { 0, 1, 2, 3 }, { 1, 4, 2 }, { 2, 1, 4 }, { 0, 1, 4 } });
    vtkNew<vtkMeshPreparation> preparation;
    preparation->SetInputData(messy);
    preparation->Update();
    // The quad becomes two triangles; {2,1,4} repeats {1,4,2}; {0,1,4} is flat (collinear).
    check.Equal("messy: triangles kept", preparation->GetOutput()->GetNumberOfPolys(), 3);
    check.Equal("messy: dropped cells", preparation->GetNumberOfDroppedCells(), 2);
    check.Equal("messy: removed points (unused 5)", preparation->GetNumberOfRemovedPoints(), 1);
    check.Equal("messy: one boundary loop", preparation->GetNumberOfBoundaryLoops(), 1);
    check.Equal("messy: a disc has genus 0", preparation->GetGenus(), 0);
  }

  // Three triangles on one edge: non-manifold, genus undefined.
  {
    vtkSmartPointer<vtkPolyData> fin =
      MakePolyData({ { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 }, { 0, -1, 0 }, { 0, 0, 1 } },
        { { 0, 1, 2 }, { 1, 0, 3 }, { 0, 1, 4 } });
    vtkNew<vtkMeshPreparation> preparation;
    preparation->SetInputData(fin);
    preparation->Update();
    check.Equal("fin: non-manifold edges", preparation->GetNumberOfNonManifoldEdges(), 1);
    check.Equal("fin: genus undefined", preparation->GetGenus(), -1);
  }

  // Bad input: an error, not a crash.
  {
    vtkSmartPointer<vtkPolyData> withNaN =
      MakePolyData({ { 0, 0, 0 }, { 1, 0, 0 }, { 0, std::numeric_limits<double>::quiet_NaN(), 0 } },
        { { 0, 1, 2 } });
    vtkNew<vtkMeshPreparation> preparation;
    vtkNew<vtkErrorMessageObserver> errors;
    preparation->AddObserver(vtkCommand::ErrorEvent, errors);
    preparation->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, errors);
    preparation->SetInputData(withNaN);
    preparation->Update();
    check.True("NaN coordinate refused",
      std::string(errors->GetErrorMessage()).find("NaN") != std::string::npos,
      errors->GetErrorMessage());

    vtkNew<vtkPolyData> pointsOnly;
    pointsOnly->SetPoints(withNaN->GetPoints());
    errors->Clear();
    preparation->SetInputData(pointsOnly);
    preparation->Update();
    check.True("no polygons refused",
      std::string(errors->GetErrorMessage()).find("no polygons") != std::string::npos,
      errors->GetErrorMessage());
  }
  // Triangles wound clockwise (normals inwards): a closed component is turned round, an open one
  // is left alone.
  {
    // The triangles but `skip`, every `stride`-th one reversed.
    auto reversed = [](vtkPolyData* mesh, vtkIdType skip, vtkIdType stride = 1)
    {
      vtkNew<vtkCellArray> triangles;
      vtkIdType cellId = 0;
      mesh->GetPolys()->InitTraversal();
      vtkIdType size;
      const vtkIdType* ids;
      while (mesh->GetPolys()->GetNextCell(size, ids))
      {
        const vtkIdType id = cellId++;
        if (id != skip)
        {
          const bool reverse = id % stride == 0;
          const vtkIdType corners[3] = { ids[0], reverse ? ids[2] : ids[1],
            reverse ? ids[1] : ids[2] };
          triangles->InsertNextCell(3, corners);
        }
      }
      vtkNew<vtkPolyData> result;
      result->SetPoints(mesh->GetPoints());
      result->SetPolys(triangles);
      return vtkSmartPointer<vtkPolyData>(result);
    };
    using meshskeleton::testing::SignedVolume;
    vtkNew<vtkSphereSource> sphere;
    sphere->SetThetaResolution(24);
    sphere->SetPhiResolution(12);
    sphere->Update();
    vtkPolyData* outward = sphere->GetOutput();
    const vtkIdType numberOfTriangles = outward->GetNumberOfPolys();
    vtkNew<vtkMeshPreparation> preparation;
    preparation->SetInputData(reversed(outward, -1));
    preparation->Update();
    const double volume = SignedVolume(preparation->GetOutput());
    std::cout << "inward sphere: " << preparation->GetNumberOfReorientedTriangles() << " of "
              << numberOfTriangles << " triangles turned round, signed volume " << volume << "\n";
    check.Equal("inward sphere: every triangle turned round",
      preparation->GetNumberOfReorientedTriangles(), numberOfTriangles);
    check.True("inward sphere: positive signed volume after", volume > 0.0, std::to_string(volume));
    preparation->SetInputData(outward);
    preparation->Update();
    check.Equal("outward sphere: nothing turned round",
      preparation->GetNumberOfReorientedTriangles(), static_cast<vtkIdType>(0));
    preparation->SetInputData(reversed(outward, 0));
    preparation->Update();
    check.Equal("inward sphere with a hole: open, left alone",
      preparation->GetNumberOfReorientedTriangles(), static_cast<vtkIdType>(0));
    // Every other triangle reversed (a file whose faces were shuffled): made consistent, outward.
    preparation->SetInputData(reversed(outward, -1, 2));
    preparation->Update();
    const double mixedVolume = SignedVolume(preparation->GetOutput());
    std::cout << "mixed sphere: " << preparation->GetNumberOfReorientedTriangles()
              << " triangles turned round, signed volume " << mixedVolume << " (outward "
              << SignedVolume(outward) << ")\n";
    check.Equal("mixed sphere: the reversed half turned round",
      preparation->GetNumberOfReorientedTriangles(), (numberOfTriangles + 1) / 2);
    check.True("mixed sphere: the outward volume after",
      std::abs(mixedVolume - SignedVolume(outward)) < 1e-9 * std::abs(SignedVolume(outward)),
      std::to_string(mixedVolume));
    check.Equal("mixed sphere: points kept", preparation->GetOutput()->GetNumberOfPoints(),
      outward->GetNumberOfPoints());
  }
  // The unit tetrahedron with triangle 2 wound against its three neighbors: vtkPolyDataNormals'
  // consistency traversal from triangle 0 reverses it, (a, b, c) to (c, b, a), and only it.
  // Shuffled and inside out at once: triangle 2 is reversed, then all are turned round, (a, b, c)
  // to (a, c, b), so it ends as (c, a, b): the same winding at other corners, not reoriented.
  {
    const std::vector<std::array<double, 3>> points = { { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 },
      { 0, 0, 1 } };
    using Polygons = std::vector<std::vector<vtkIdType>>;
    vtkNew<vtkMeshPreparation> preparation;
    preparation->SetInputData(
      MakePolyData(points, { { 0, 2, 1 }, { 0, 1, 3 }, { 0, 2, 3 }, { 1, 2, 3 } }));
    preparation->Update();
    check.Equal("one triangle flipped: reoriented", preparation->GetNumberOfReorientedTriangles(),
      static_cast<vtkIdType>(1));
    check.True("one triangle flipped: reversed to (c, b, a), the others kept",
      GetPolygons(preparation->GetOutput()) ==
        Polygons{ { 0, 2, 1 }, { 0, 1, 3 }, { 3, 2, 0 }, { 1, 2, 3 } });
    preparation->SetInputData(
      MakePolyData(points, { { 0, 1, 2 }, { 0, 3, 1 }, { 0, 3, 2 }, { 1, 3, 2 } }));
    preparation->Update();
    check.Equal("shuffled and inside out: reoriented",
      preparation->GetNumberOfReorientedTriangles(), static_cast<vtkIdType>(3));
    check.True("shuffled and inside out: outward, the twice-turned triangle rotated",
      GetPolygons(preparation->GetOutput()) ==
        Polygons{ { 0, 2, 1 }, { 0, 1, 3 }, { 2, 0, 3 }, { 1, 2, 3 } });
  }
  return check.Result();
}
