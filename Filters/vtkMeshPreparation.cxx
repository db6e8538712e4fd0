// SPDX-License-Identifier: BSD-3-Clause
#include "vtkMeshPreparation.h"

#include "DisjointSets.h"
#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkCellData.h"
#include "vtkDataArrayRange.h"
#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkPolyDataNormals.h"
#include "vtkStaticCleanPolyData.h"
#include "vtkTriangleFilter.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <vector>

vtkStandardNewMacro(vtkMeshPreparation);

namespace
{

void AddCount(vtkFieldData* fieldData, const char* name, vtkIdType value)
{
  vtkNew<vtkIdTypeArray> array;
  array->SetName(name);
  array->SetNumberOfValues(1);
  array->SetValue(0, value);
  fieldData->AddArray(array);
}

} // namespace

vtkMeshPreparation::vtkMeshPreparation() = default;

int vtkMeshPreparation::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0], 0);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  this->NumberOfComponents = this->NumberOfBoundaryLoops = this->NumberOfNonManifoldEdges = 0;
  this->EulerCharacteristic = this->Genus = 0;
  this->NumberOfRemovedPoints = this->NumberOfDroppedCells = 0;
  this->NumberOfReorientedTriangles = 0;

  if (!input || input->GetNumberOfPolys() + input->GetNumberOfStrips() == 0)
  {
    vtkErrorMacro(<< "The input has no polygons: a surface mesh is needed.");
    return 0;
  }
  if (vtkDataArray* coordinates = input->GetPoints()->GetData())
  {
    for (const auto value : vtk::DataArrayValueRange(coordinates))
    {
      if (!std::isfinite(static_cast<double>(value)))
      {
        vtkErrorMacro(<< "The input has a point with a NaN or infinite coordinate.");
        return 0;
      }
    }
  }

  // Polygons and strips to triangles; vertices and lines are not part of a surface. A mesh of
  // triangles only (the usual case) skips the triangulation.
  vtkNew<vtkPolyData> surface;
  surface->SetPoints(input->GetPoints());
  surface->SetPolys(input->GetPolys());
  surface->SetStrips(input->GetStrips());
  surface->GetPointData()->PassData(input->GetPointData());
  if (input->GetNumberOfVerts() + input->GetNumberOfLines() == 0)
  {
    surface->GetCellData()->PassData(input->GetCellData()); // Same cell order: polygons, strips.
  }
  vtkSmartPointer<vtkPolyData> triangulated = surface.GetPointer();
  if (input->GetNumberOfStrips() > 0 || input->GetPolys()->IsHomogeneous() != 3)
  {
    vtkNew<vtkTriangleFilter> triangulate;
    triangulate->SetInputData(surface);
    triangulate->PassVertsOff();
    triangulate->PassLinesOff();
    triangulate->Update();
    triangulated = triangulate->GetOutput();
  }
  this->UpdateProgress(0.3);

  // Merge coincident points and remove unused ones. vtkStaticCleanPolyData keeps the order of
  // the points (vtkCleanPolyData renumbers them in cell order), so a clean mesh keeps its ids.
  vtkNew<vtkStaticCleanPolyData> clean;
  clean->SetInputData(triangulated);
  clean->ToleranceIsAbsoluteOff();
  clean->SetTolerance(this->MergeTolerance);
  clean->RemoveUnusedPointsOn();
  clean->Update();
  vtkPolyData* cleaned = clean->GetOutput();
  const vtkIdType triangulatedCount = triangulated->GetNumberOfPolys();
  this->UpdateProgress(0.6);

  // Zero-area and repeated triangles make the Laplacian and the edge topology meaningless.
  double bounds[6];
  cleaned->GetBounds(bounds);
  const double diagonalSquared = (bounds[1] - bounds[0]) * (bounds[1] - bounds[0]) +
    (bounds[3] - bounds[2]) * (bounds[3] - bounds[2]) +
    (bounds[5] - bounds[4]) * (bounds[5] - bounds[4]);
  const double minimumArea = this->DegenerateAreaTolerance * diagonalSquared;
  vtkNew<vtkCellArray> triangles;
  triangles->AllocateEstimate(cleaned->GetNumberOfPolys(), 3);
  vtkNew<vtkPolyData> kept;
  kept->SetPoints(cleaned->GetPoints());
  kept->GetPointData()->PassData(cleaned->GetPointData());
  kept->GetCellData()->CopyAllocate(cleaned->GetCellData(), cleaned->GetNumberOfPolys());
  // Repeated triangles (same corners in any order): sort the sorted corner triples and keep the
  // first of each run, which is exact and, unlike a hash set, cheap on millions of triangles.
  const vtkIdType numberOfCleanedTriangles = cleaned->GetNumberOfPolys();
  std::vector<std::pair<std::array<vtkIdType, 3>, vtkIdType>> sortedTriangles;
  sortedTriangles.reserve(static_cast<std::size_t>(numberOfCleanedTriangles));
  {
    auto iterator = vtk::TakeSmartPointer(cleaned->GetPolys()->NewIterator());
    vtkIdType cellId = 0;
    for (iterator->GoToFirstCell(); !iterator->IsDoneWithTraversal();
         iterator->GoToNextCell(), ++cellId)
    {
      vtkIdType size;
      const vtkIdType* ids;
      iterator->GetCurrentCell(size, ids);
      if (size == 3)
      {
        std::array<vtkIdType, 3> corners{ ids[0], ids[1], ids[2] };
        std::sort(corners.begin(), corners.end());
        sortedTriangles.emplace_back(corners, cellId);
      }
    }
  }
  std::sort(sortedTriangles.begin(), sortedTriangles.end());
  std::vector<char> isRepeat(static_cast<std::size_t>(numberOfCleanedTriangles), 0);
  for (std::size_t i = 1; i < sortedTriangles.size(); ++i)
  {
    if (sortedTriangles[i].first == sortedTriangles[i - 1].first)
    {
      isRepeat[static_cast<std::size_t>(sortedTriangles[i].second)] = 1;
    }
  }
  sortedTriangles = {};
  {
    auto iterator = vtk::TakeSmartPointer(cleaned->GetPolys()->NewIterator());
    vtkIdType cellId = 0;
    for (iterator->GoToFirstCell(); !iterator->IsDoneWithTraversal();
         iterator->GoToNextCell(), ++cellId)
    {
      vtkIdType size;
      const vtkIdType* ids;
      iterator->GetCurrentCell(size, ids);
      if (size != 3 || ids[0] == ids[1] || ids[1] == ids[2] || ids[0] == ids[2])
      {
        continue;
      }
      double a[3], b[3], c[3];
      cleaned->GetPoint(ids[0], a);
      cleaned->GetPoint(ids[1], b);
      cleaned->GetPoint(ids[2], c);
      const double u[3] = { b[0] - a[0], b[1] - a[1], b[2] - a[2] };
      const double v[3] = { c[0] - a[0], c[1] - a[1], c[2] - a[2] };
      const double cross[3] = { u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2],
        u[0] * v[1] - u[1] * v[0] };
      const double area =
        0.5 * std::sqrt(cross[0] * cross[0] + cross[1] * cross[1] + cross[2] * cross[2]);
      if (area <= minimumArea || isRepeat[static_cast<std::size_t>(cellId)])
      {
        continue;
      }
      const vtkIdType newId = triangles->InsertNextCell(3, ids);
      kept->GetCellData()->CopyData(cleaned->GetCellData(), cellId, newId);
    }
  }
  kept->SetPolys(triangles);
  vtkSmartPointer<vtkPolyData> mesh = kept;
  if (triangles->GetNumberOfCells() < cleaned->GetNumberOfPolys())
  {
    vtkNew<vtkStaticCleanPolyData> removeUnused;
    removeUnused->SetInputData(kept);
    removeUnused->SetTolerance(0.0);
    removeUnused->RemoveUnusedPointsOn();
    removeUnused->Update();
    mesh = removeUnused->GetOutput();
  }
  if (mesh->GetNumberOfPolys() == 0)
  {
    vtkErrorMacro(<< "No triangle is left after removing degenerate ones.");
    return 0;
  }
  this->NumberOfRemovedPoints = input->GetNumberOfPoints() - mesh->GetNumberOfPoints();
  this->NumberOfDroppedCells = triangulatedCount - mesh->GetNumberOfPolys() +
    input->GetNumberOfVerts() + input->GetNumberOfLines();
  this->UpdateProgress(0.8);

  // Topology from one sorted list of the triangles' edges: each undirected edge appears once per
  // incident triangle, so runs of length 1 are boundary edges and runs longer than 2 non-manifold.
  const vtkIdType numberOfPoints = mesh->GetNumberOfPoints();
  const vtkIdType numberOfTriangles = mesh->GetNumberOfPolys();
  std::vector<std::pair<vtkIdType, vtkIdType>> edges;
  edges.reserve(static_cast<std::size_t>(3 * numberOfTriangles));
  meshskeleton::DisjointSets<vtkIdType> components(numberOfPoints);
  {
    auto iterator = vtk::TakeSmartPointer(mesh->GetPolys()->NewIterator());
    for (iterator->GoToFirstCell(); !iterator->IsDoneWithTraversal(); iterator->GoToNextCell())
    {
      vtkIdType size;
      const vtkIdType* ids;
      iterator->GetCurrentCell(size, ids);
      for (int corner = 0; corner < 3; ++corner)
      {
        const vtkIdType from = ids[corner];
        const vtkIdType to = ids[(corner + 1) % 3];
        // (smaller id, 2 * larger id + 1 when the triangle runs from the smaller to the larger):
        // sorted, the crossings of one edge stay together and tell their directions.
        edges.emplace_back(std::min(from, to), 2 * std::max(from, to) + (from < to ? 1 : 0));
        components.Union(from, to);
      }
    }
  }
  std::sort(edges.begin(), edges.end());
  meshskeleton::DisjointSets<vtkIdType> boundary(numberOfPoints);
  std::vector<char> onBoundary(static_cast<std::size_t>(numberOfPoints), 0);
  vtkIdType numberOfEdges = 0;
  // Manifold edges that both their triangles cross the same way: windings against each other.
  vtkIdType numberOfInconsistentEdges = 0;
  for (std::size_t first = 0; first < edges.size();)
  {
    const vtkIdType smaller = edges[first].first;
    const vtkIdType larger = edges[first].second / 2;
    std::size_t last = first;
    while (last < edges.size() && edges[last].first == smaller && edges[last].second / 2 == larger)
    {
      ++last;
    }
    ++numberOfEdges;
    const std::size_t incidence = last - first;
    if (incidence == 1)
    {
      boundary.Union(smaller, larger);
      onBoundary[smaller] = onBoundary[larger] = 1;
    }
    else if (incidence == 2)
    {
      numberOfInconsistentEdges += edges[first].second == edges[first + 1].second ? 1 : 0;
    }
    else
    {
      ++this->NumberOfNonManifoldEdges;
    }
    first = last;
  }

  vtkNew<vtkIdTypeArray> pointComponent;
  pointComponent->SetName("ComponentId");
  pointComponent->SetNumberOfValues(numberOfPoints);
  std::vector<vtkIdType> componentOfRoot(static_cast<std::size_t>(numberOfPoints), -1);
  for (vtkIdType point = 0; point < numberOfPoints; ++point)
  {
    vtkIdType& component = componentOfRoot[components.Find(point)];
    if (component < 0)
    {
      component = this->NumberOfComponents++;
    }
    pointComponent->SetValue(point, component);
    if (onBoundary[point] && boundary.Find(point) == point)
    {
      ++this->NumberOfBoundaryLoops;
    }
  }
  vtkNew<vtkIdTypeArray> cellComponent;
  cellComponent->SetName("ComponentId");
  cellComponent->SetNumberOfValues(numberOfTriangles);
  {
    auto iterator = vtk::TakeSmartPointer(mesh->GetPolys()->NewIterator());
    vtkIdType cellId = 0;
    for (iterator->GoToFirstCell(); !iterator->IsDoneWithTraversal();
         iterator->GoToNextCell(), ++cellId)
    {
      vtkIdType size;
      const vtkIdType* ids;
      iterator->GetCurrentCell(size, ids);
      cellComponent->SetValue(cellId, pointComponent->GetValue(ids[0]));
    }
  }

  // Every inside test (winding number) and the concave-crease weights of later stages read the
  // triangles' winding, so it is made consistent and outward. turned[t]: triangle t is wound
  // against the input (empty while no triangle is).
  std::vector<char> turned;
  if (numberOfInconsistentEdges > 0)
  {
    // Two triangles crossing an edge the same way are wound against each other (files whose
    // faces were shuffled): vtkPolyDataNormals makes each connected patch consistent, without
    // splitting, so the points and the order of the triangles stay.
    vtkNew<vtkPolyDataNormals> consistency;
    consistency->SetInputData(mesh);
    consistency->ConsistencyOn();
    consistency->SplittingOff();
    consistency->AutoOrientNormalsOff();
    consistency->ComputePointNormalsOff();
    consistency->ComputeCellNormalsOn(); // with no normals at all it passes the input through
    consistency->Update();
    vtkPolyData* consistent = consistency->GetOutput();
    if (consistent->GetNumberOfPoints() == numberOfPoints &&
      consistent->GetNumberOfPolys() == numberOfTriangles)
    {
      turned.assign(static_cast<std::size_t>(numberOfTriangles), 0);
      auto before = vtk::TakeSmartPointer(mesh->GetPolys()->NewIterator());
      auto after = vtk::TakeSmartPointer(consistent->GetPolys()->NewIterator());
      std::size_t index = 0;
      for (before->GoToFirstCell(), after->GoToFirstCell(); !before->IsDoneWithTraversal();
           before->GoToNextCell(), after->GoToNextCell(), ++index)
      {
        vtkIdType size;
        const vtkIdType* old;
        const vtkIdType* now;
        before->GetCurrentCell(size, old);
        after->GetCurrentCell(size, now);
        // Same corners: turned when the corner after now[0] is not the one after it in `old`.
        const int start = old[0] == now[0] ? 0 : old[1] == now[0] ? 1 : 2;
        turned[index] = old[(start + 1) % 3] != now[1] ? 1 : 0;
      }
      vtkNew<vtkPolyData> copy;
      copy->ShallowCopy(mesh);
      copy->SetPolys(consistent->GetPolys());
      mesh = copy;
    }
  }
  // A closed component wound clockwise (normals inwards: signed volume < 0) is turned round: on
  // such a mesh the skeleton was "0% inside" and moving points inside pushed them out.
  {
    std::vector<char> componentIsOpen(static_cast<std::size_t>(this->NumberOfComponents), 0);
    std::vector<vtkIdType> referencePoint(static_cast<std::size_t>(this->NumberOfComponents), -1);
    for (vtkIdType point = 0; point < numberOfPoints; ++point)
    {
      const vtkIdType component = pointComponent->GetValue(point);
      componentIsOpen[component] = componentIsOpen[component] || onBoundary[point];
      referencePoint[component] = referencePoint[component] < 0 ? point : referencePoint[component];
    }
    std::vector<double> signedVolume(static_cast<std::size_t>(this->NumberOfComponents), 0.0);
    auto iterator = vtk::TakeSmartPointer(mesh->GetPolys()->NewIterator());
    for (iterator->GoToFirstCell(); !iterator->IsDoneWithTraversal(); iterator->GoToNextCell())
    {
      vtkIdType size;
      const vtkIdType* ids;
      iterator->GetCurrentCell(size, ids);
      const vtkIdType component = pointComponent->GetValue(ids[0]);
      // Relative to a point of the component, so that far-off coordinates cost no precision.
      double origin[3], corner[3][3];
      mesh->GetPoint(referencePoint[component], origin);
      for (int k = 0; k < 3; ++k)
      {
        mesh->GetPoint(ids[k], corner[k]);
        for (int c = 0; c < 3; ++c)
        {
          corner[k][c] -= origin[c];
        }
      }
      signedVolume[component] += vtkMath::Determinant3x3(corner[0], corner[1], corner[2]) / 6.0;
    }
    std::vector<char> flip(static_cast<std::size_t>(this->NumberOfComponents), 0);
    bool anyFlip = false;
    for (vtkIdType component = 0; component < this->NumberOfComponents; ++component)
    {
      flip[component] = !componentIsOpen[component] && signedVolume[component] < 0.0;
      anyFlip = anyFlip || flip[component];
    }
    if (anyFlip)
    {
      vtkNew<vtkCellArray> oriented;
      oriented->AllocateEstimate(numberOfTriangles, 3);
      std::size_t index = 0;
      for (iterator->GoToFirstCell(); !iterator->IsDoneWithTraversal();
           iterator->GoToNextCell(), ++index)
      {
        vtkIdType size;
        const vtkIdType* ids;
        iterator->GetCurrentCell(size, ids);
        const bool reverse = flip[pointComponent->GetValue(ids[0])] != 0;
        const vtkIdType corners[3] = { ids[0], reverse ? ids[2] : ids[1],
          reverse ? ids[1] : ids[2] };
        oriented->InsertNextCell(3, corners);
        const bool turnedBefore = !turned.empty() && turned[index];
        this->NumberOfReorientedTriangles += reverse != turnedBefore ? 1 : 0;
      }
      vtkNew<vtkPolyData> reoriented;
      reoriented->ShallowCopy(mesh);
      reoriented->SetPolys(oriented);
      mesh = reoriented;
    }
    else
    {
      this->NumberOfReorientedTriangles = std::count(turned.begin(), turned.end(), 1);
    }
  }

  this->EulerCharacteristic = numberOfPoints - numberOfEdges + numberOfTriangles;
  const vtkIdType twiceGenus =
    2 * this->NumberOfComponents - this->EulerCharacteristic - this->NumberOfBoundaryLoops;
  this->Genus = (this->NumberOfNonManifoldEdges > 0 || twiceGenus < 0 || twiceGenus % 2 != 0)
    ? -1
    : twiceGenus / 2;

  output->ShallowCopy(mesh);
  output->GetPointData()->AddArray(pointComponent);
  output->GetCellData()->AddArray(cellComponent);
  vtkFieldData* fieldData = output->GetFieldData();
  AddCount(fieldData, "NumberOfComponents", this->NumberOfComponents);
  AddCount(fieldData, "NumberOfBoundaryLoops", this->NumberOfBoundaryLoops);
  AddCount(fieldData, "NumberOfNonManifoldEdges", this->NumberOfNonManifoldEdges);
  AddCount(fieldData, "EulerCharacteristic", this->EulerCharacteristic);
  AddCount(fieldData, "Genus", this->Genus);
  AddCount(fieldData, "NumberOfRemovedPoints", this->NumberOfRemovedPoints);
  AddCount(fieldData, "NumberOfDroppedCells", this->NumberOfDroppedCells);
  AddCount(fieldData, "NumberOfReorientedTriangles", this->NumberOfReorientedTriangles);
  this->UpdateProgress(1.0);
  return 1;
}

void vtkMeshPreparation::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "MergeTolerance: " << this->MergeTolerance << "\n";
  os << indent << "DegenerateAreaTolerance: " << this->DegenerateAreaTolerance << "\n";
  os << indent << "NumberOfComponents: " << this->NumberOfComponents << "\n";
  os << indent << "NumberOfBoundaryLoops: " << this->NumberOfBoundaryLoops << "\n";
  os << indent << "NumberOfNonManifoldEdges: " << this->NumberOfNonManifoldEdges << "\n";
  os << indent << "EulerCharacteristic: " << this->EulerCharacteristic << "\n";
  os << indent << "Genus: " << this->Genus << "\n";
  os << indent << "NumberOfRemovedPoints: " << this->NumberOfRemovedPoints << "\n";
  os << indent << "NumberOfDroppedCells: " << this->NumberOfDroppedCells << "\n";
  os << indent << "NumberOfReorientedTriangles: " << this->NumberOfReorientedTriangles << "\n";
}
