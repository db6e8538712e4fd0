// SPDX-License-Identifier: BSD-3-Clause
#include "vtkMeshPreparation.h"

#include "DataArrays.h"
#include "DroppedTriangles.h"
#include "MeshConversion.h"
#include "MeshTopology.h"
#include "PolyDataInputGate.h"
#include "PreparationParameters.h"
#include "RepairParameters.h"
#include "SMPParallelFor.h"
#include "SurfaceRepair.h"
#include "Timer.h"
#include "TriangleOrientation.h"
#include "UnitScale.h"
#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDataArrayRange.h"
#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkPolyDataNormals.h"
#include "vtkSMPTools.h"
#include "vtkStaticCleanPolyData.h"
#include "vtkStringArray.h"
#include "vtkTriangleFilter.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <string>
#include <utility>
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

/// The points and polygons of `polyData` as the cores' mesh; false, with the error reported by
/// `filter`, when they do not fit it.
bool ConvertPolygons(
  vtkMeshPreparation* filter, vtkPolyData* polyData, meshskeleton::TriangleMesh& mesh)
{
  vtkNew<vtkPolyData> polygons;
  polygons->SetPoints(polyData->GetPoints());
  polygons->SetPolys(polyData->GetPolys());
  std::string error;
  if (!meshskeleton::ConvertToTriangleMesh(polygons, mesh, error))
  {
    vtkErrorWithObjectMacro(filter, << error);
    return false;
  }
  return true;
}

/// The polygons and strips of `input` as triangles, with its point data; vertices and lines are
/// not part of a surface. A mesh of triangles only (the usual case) skips the triangulation.
vtkSmartPointer<vtkPolyData> TriangulateSurface(vtkPolyData* input)
{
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
  return triangulated;
}

/// `cleaned` without the triangles `dropped` marks (`mesh` holds its triangles), with the point
/// and cell data of what is kept, and without the points that only dropped triangles used;
/// `cleaned` itself when none is dropped.
vtkSmartPointer<vtkPolyData> KeepTriangles(
  vtkPolyData* cleaned, const meshskeleton::TriangleMesh& mesh, const std::vector<char>& dropped)
{
  if (std::find(dropped.begin(), dropped.end(), 1) == dropped.end())
  {
    return cleaned;
  }
  vtkNew<vtkCellArray> triangles;
  triangles->AllocateEstimate(cleaned->GetNumberOfPolys(), 3);
  vtkNew<vtkPolyData> kept;
  kept->SetPoints(cleaned->GetPoints());
  kept->GetPointData()->PassData(cleaned->GetPointData());
  kept->GetCellData()->CopyAllocate(cleaned->GetCellData(), cleaned->GetNumberOfPolys());
  for (int t = 0; t < mesh.GetNumberOfTriangles(); ++t)
  {
    if (!dropped[t])
    {
      const std::array<int, 3>& corners = mesh.GetTriangle(t);
      const vtkIdType ids[3] = { corners[0], corners[1], corners[2] };
      kept->GetCellData()->CopyData(cleaned->GetCellData(), t, triangles->InsertNextCell(3, ids));
    }
  }
  kept->SetPolys(triangles);
  vtkNew<vtkStaticCleanPolyData> removeUnused;
  removeUnused->SetInputData(kept);
  removeUnused->SetTolerance(0.0);
  removeUnused->RemoveUnusedPointsOn();
  removeUnused->Update();
  return removeUnused->GetOutput();
}

/// The triangles of `mesh` (`prepared` as the cores' mesh) with their windings made consistent.
/// Two triangles crossing an edge the same way are wound against each other (files whose faces
/// were shuffled): vtkPolyDataNormals makes each connected patch consistent, without splitting, so
/// the points and the order of the triangles stay. A mesh without such an edge keeps its own.
std::vector<std::array<int, 3>> MakeWindingsConsistent(vtkPolyData* prepared,
  const meshskeleton::TriangleMesh& mesh, const meshskeleton::MeshTopology& topology)
{
  if (topology.NumberOfInconsistentEdges == 0)
  {
    return mesh.GetTriangles();
  }
  vtkNew<vtkPolyData> surface;
  surface->SetPoints(prepared->GetPoints());
  surface->SetPolys(prepared->GetPolys());
  vtkNew<vtkPolyDataNormals> consistency;
  consistency->SetInputData(surface);
  consistency->ConsistencyOn();
  consistency->SplittingOff();
  consistency->AutoOrientNormalsOff();
  consistency->ComputePointNormalsOff();
  consistency->ComputeCellNormalsOn(); // with no normals at all it passes the input through
  consistency->Update();
  vtkCellArray* consistent = consistency->GetOutput()->GetPolys();
  std::vector<std::array<int, 3>> triangles;
  triangles.reserve(static_cast<std::size_t>(consistent->GetNumberOfCells()));
  for (vtkIdType t = 0; t < consistent->GetNumberOfCells(); ++t)
  {
    vtkIdType size;
    const vtkIdType* ids;
    consistent->GetCellAtId(t, size, ids);
    triangles.push_back(
      { static_cast<int>(ids[0]), static_cast<int>(ids[1]), static_cast<int>(ids[2]) });
  }
  return triangles;
}

/// The point and cell arrays ComponentId of `topology` (a triangle's is its first corner's).
void AddComponentArrays(vtkPolyData* output, const meshskeleton::TriangleMesh& mesh,
  const meshskeleton::MeshTopology& topology)
{
  vtkNew<vtkIdTypeArray> pointComponent;
  pointComponent->SetName("ComponentId");
  pointComponent->SetNumberOfValues(mesh.GetNumberOfVertices());
  for (int vertex = 0; vertex < mesh.GetNumberOfVertices(); ++vertex)
  {
    pointComponent->SetValue(vertex, topology.ComponentOfVertex[vertex]);
  }
  vtkNew<vtkIdTypeArray> cellComponent;
  cellComponent->SetName("ComponentId");
  cellComponent->SetNumberOfValues(mesh.GetNumberOfTriangles());
  for (int t = 0; t < mesh.GetNumberOfTriangles(); ++t)
  {
    cellComponent->SetValue(t, topology.ComponentOfVertex[mesh.GetTriangle(t)[0]]);
  }
  output->GetPointData()->AddArray(pointComponent);
  output->GetCellData()->AddArray(cellComponent);
}

/// The repair's field data (see the class description).
void AddRepairReport(vtkFieldData* fieldData, const std::string& description, vtkIdType filled,
  vtkIdType open, double seconds)
{
  vtkNew<vtkStringArray> repair;
  repair->SetName("Repair");
  repair->InsertNextValue(description);
  fieldData->AddArray(repair);
  AddCount(fieldData, "NumberOfFilledHoles", filled);
  AddCount(fieldData, "NumberOfOpenBoundaryLoops", open);
  meshskeleton::AddFieldValue(fieldData, "RepairSeconds", seconds);
}

/// Whether `topology` (of a prepared mesh of `vertices` vertices) may need a repair under
/// `parameters`: several parts, boundary loops, non-manifold edges or few vertices. A mesh of
/// one closed, manifold, fine part needs none: Auto costs nothing on it.
bool MayNeedRepair(const meshskeleton::MeshTopology& topology, vtkIdType vertices,
  const meshskeleton::RepairParameters& parameters)
{
  return parameters.Mode != meshskeleton::RepairMode::Off &&
    (parameters.Mode != meshskeleton::RepairMode::Auto || topology.NumberOfComponents > 1 ||
      topology.NumberOfBoundaryLoops > 0 || topology.NumberOfNonManifoldEdges > 0 ||
      vertices < parameters.MinimumPartVertices);
}

/// A copy of `points` with its coordinates multiplied by 2^`exponent` (UnitScale.h), in their
/// own precision; with exponent 0, `points` itself.
vtkSmartPointer<vtkPoints> ScaledPoints(vtkPoints* points, int exponent)
{
  if (exponent == 0 || !points)
  {
    return points;
  }
  // A copy of the array itself: vtkPoints::DeepCopy would convert it to the points' own type.
  auto coordinates = vtkSmartPointer<vtkDataArray>::Take(points->GetData()->NewInstance());
  coordinates->DeepCopy(points->GetData());
  for (auto value : vtk::DataArrayValueRange(coordinates))
  {
    value = std::ldexp(static_cast<double>(value), exponent);
  }
  vtkNew<vtkPoints> scaled;
  scaled->SetData(coordinates);
  return scaled.GetPointer();
}

/// The UnitScale.h exponent of the points that the polygons and strips of `input` use: a point
/// that no surface cell uses is removed, and must not set the scale.
int UnitScaleExponentOf(vtkPolyData* input)
{
  double largestMagnitude = 0.0;
  // Typed access (one dispatch per array, not a virtual call per corner): a large mesh's corners
  // are read once here.
  meshskeleton::VisitDataArray(input->GetPoints()->GetData(),
    [&largestMagnitude, input](auto* coordinates)
    {
      const auto tuples = vtk::DataArrayTupleRange<3>(coordinates);
      for (vtkCellArray* cells : { input->GetPolys(), input->GetStrips() })
      {
        meshskeleton::VisitDataArray(cells->GetConnectivityArray(),
          [&largestMagnitude, &tuples](auto* connectivity)
          {
            for (const auto id : vtk::DataArrayValueRange<1>(connectivity))
            {
              const auto point = tuples[static_cast<vtkIdType>(id)];
              largestMagnitude = std::max({ largestMagnitude,
                std::abs(static_cast<double>(point[0])), std::abs(static_cast<double>(point[1])),
                std::abs(static_cast<double>(point[2])) });
            }
          });
      }
    });
  return meshskeleton::UnitScaleExponent(largestMagnitude);
}

/// `surface` (triangles only) without the points that no triangle uses, with its point data; the
/// triangles keep their order, the points theirs. A stray point far away (or made infinite by the
/// scaling) would otherwise overflow the bounds the cleaning works in.
vtkSmartPointer<vtkPolyData> WithoutUnusedPoints(vtkPolyData* surface)
{
  const vtkIdType numberOfPoints = surface->GetNumberOfPoints();
  vtkDataArray* connectivity = surface->GetPolys()->GetConnectivityArray();
  std::vector<vtkIdType> newIds(static_cast<std::size_t>(numberOfPoints), -1);
  meshskeleton::VisitDataArray(connectivity,
    [&newIds](auto* ids)
    {
      for (const auto id : vtk::DataArrayValueRange<1>(ids))
      {
        newIds[static_cast<std::size_t>(id)] = 0;
      }
    });
  // The usual case, every point used: no copy to make.
  if (std::find(newIds.begin(), newIds.end(), -1) == newIds.end())
  {
    return surface;
  }
  vtkNew<vtkPoints> points;
  points->SetDataType(surface->GetPoints()->GetDataType());
  vtkNew<vtkPolyData> compact;
  compact->GetPointData()->CopyAllocate(surface->GetPointData(), numberOfPoints);
  for (vtkIdType id = 0; id < numberOfPoints; ++id)
  {
    if (newIds[static_cast<std::size_t>(id)] == 0)
    {
      newIds[static_cast<std::size_t>(id)] = points->InsertNextPoint(surface->GetPoint(id));
      compact->GetPointData()->CopyData(
        surface->GetPointData(), id, newIds[static_cast<std::size_t>(id)]);
    }
  }
  if (points->GetNumberOfPoints() == numberOfPoints)
  {
    return surface;
  }
  vtkNew<vtkCellArray> triangles;
  triangles->DeepCopy(surface->GetPolys());
  for (auto id : vtk::DataArrayValueRange<1>(triangles->GetConnectivityArray()))
  {
    id = newIds[static_cast<std::size_t>(id)];
  }
  compact->SetPoints(points);
  compact->SetPolys(triangles);
  compact->GetCellData()->PassData(surface->GetCellData());
  return compact.GetPointer();
}

/// Whether cleaning `surface` (triangles only, every point used) with a merge tolerance of 0 would
/// change it: two points at the same place, or a triangle that repeats a corner (which
/// vtkStaticCleanPolyData drops). Most meshes have neither, and the cleaning's copy of every cell
/// and point is then avoidable. The test uses the cleaning's own criterion, the static locator's
/// exact merge (two points whose coordinates, as doubles, compare equal), without building the
/// locator: the points are sorted by a hash under which equal points hash alike, and only the
/// points of a run of equal hashes are compared.
bool NeedsExactCleaning(vtkPolyData* surface)
{
  vtkCellArray* polys = surface->GetPolys();
  if (polys->IsHomogeneous() != 3)
  {
    return true;
  }
  bool repeatedCorner = false;
  meshskeleton::VisitDataArray(polys->GetConnectivityArray(),
    [&repeatedCorner](auto* connectivity)
    {
      const auto ids = vtk::DataArrayValueRange<1>(connectivity);
      for (vtkIdType t = 0; 3 * t + 2 < static_cast<vtkIdType>(ids.size()); ++t)
      {
        const auto a = ids[3 * t], b = ids[3 * t + 1], c = ids[3 * t + 2];
        if (a == b || b == c || c == a)
        {
          repeatedCorner = true;
          return;
        }
      }
    });
  if (repeatedCorner)
  {
    return true;
  }
  const vtkIdType numberOfPoints = surface->GetNumberOfPoints();
  std::vector<std::array<double, 3>> coordinates(static_cast<std::size_t>(numberOfPoints));
  std::vector<std::pair<std::uint64_t, vtkIdType>> keyed(static_cast<std::size_t>(numberOfPoints));
  meshskeleton::VisitDataArray(surface->GetPoints()->GetData(),
    [&coordinates, &keyed](auto* points)
    {
      const auto tuples = vtk::DataArrayTupleRange<3>(points);
      for (vtkIdType id = 0; id < tuples.size(); ++id)
      {
        std::uint64_t hash = 0;
        for (int axis = 0; axis < 3; ++axis)
        {
          const double value = static_cast<double>(tuples[id][axis]);
          coordinates[static_cast<std::size_t>(id)][axis] = value;
          // -0 compares equal to +0: both hash as +0.
          const double normalized = value == 0.0 ? 0.0 : value;
          std::uint64_t bits;
          std::memcpy(&bits, &normalized, sizeof(bits));
          hash = (hash ^ bits) * 0x9E3779B97F4A7C15ull;
          hash ^= hash >> 29;
        }
        keyed[static_cast<std::size_t>(id)] = { hash, id };
      }
    });
  vtkSMPTools::Sort(keyed.begin(), keyed.end());
  for (std::size_t first = 0; first < keyed.size();)
  {
    std::size_t end = first + 1;
    while (end < keyed.size() && keyed[end].first == keyed[first].first)
    {
      ++end;
    }
    for (std::size_t i = first; i < end; ++i)
    {
      for (std::size_t j = i + 1; j < end; ++j)
      {
        const std::array<double, 3>& p = coordinates[static_cast<std::size_t>(keyed[i].second)];
        const std::array<double, 3>& q = coordinates[static_cast<std::size_t>(keyed[j].second)];
        if (p[0] == q[0] && p[1] == q[1] && p[2] == q[2])
        {
          return true;
        }
      }
    }
    first = end;
  }
  return false;
}

/// `surface` as the cleaning gives it when it merges and drops nothing: the same points and
/// triangles, with the point and cell arrays its copy keeps, i.e. without the attributes that a
/// copy leaves out (the global ids).
vtkSmartPointer<vtkPolyData> AsCleaned(vtkPolyData* surface)
{
  vtkNew<vtkPolyData> cleaned;
  cleaned->SetPoints(surface->GetPoints());
  cleaned->SetPolys(surface->GetPolys());
  const std::pair<vtkDataSetAttributes*, vtkDataSetAttributes*> attributes[] = {
    { surface->GetPointData(), cleaned->GetPointData() },
    { surface->GetCellData(), cleaned->GetCellData() }
  };
  for (const auto& pair : attributes)
  {
    vtkDataSetAttributes* kept = pair.second;
    kept->PassData(pair.first);
    for (int attribute = 0; attribute < vtkDataSetAttributes::NUM_ATTRIBUTES; ++attribute)
    {
      vtkAbstractArray* array = kept->GetAbstractAttribute(attribute);
      for (int index = 0; array && index < kept->GetNumberOfArrays(); ++index)
      {
        if (kept->GetAbstractArray(index) == array &&
          !kept->GetCopyAttribute(attribute, vtkDataSetAttributes::COPYTUPLE))
        {
          kept->RemoveArray(index);
          break;
        }
      }
    }
  }
  return cleaned.GetPointer();
}

} // namespace

bool vtkMeshPreparation::RepairOutput(
  vtkPolyData* output, const meshskeleton::MeshTopology& topology)
{
  meshskeleton::RepairParameters parameters;
  parameters.Mode = static_cast<meshskeleton::RepairMode>(this->Repair);
  if (!MayNeedRepair(topology, output->GetNumberOfPoints(), parameters))
  {
    return true;
  }
  const meshskeleton::Timer timer;
  meshskeleton::TriangleMesh mesh;
  if (!ConvertPolygons(this, output, mesh))
  {
    return false;
  }
  const meshskeleton::SurfaceRepairResult repair =
    meshskeleton::RepairPreparedSurface(output, mesh, topology, parameters);
  if (repair.Repaired && repair.Repaired->GetNumberOfPolys() == 0)
  {
    vtkWarningMacro(<< "The repair (" << repair.Plan.Describe()
                    << ") left no triangle: the mesh is used as it is.");
    return true;
  }
  if (repair.Repaired)
  {
    vtkNew<vtkMeshPreparation> again;
    again->SetRepair(REPAIR_OFF);
    again->SetMergeTolerance(this->MergeTolerance);
    again->SetDegenerateAreaTolerance(this->DegenerateAreaTolerance);
    again->SetInputData(repair.Repaired);
    again->Update();
    if (again->GetOutput()->GetNumberOfPolys() == 0)
    {
      vtkErrorMacro(<< "The repair (" << repair.Plan.Describe() << ") left no triangle.");
      return false;
    }
    output->ShallowCopy(again->GetOutput());
    output->GetFieldData()->Initialize();
    this->NumberOfOpenBoundaryLoops = again->GetNumberOfBoundaryLoops();
    this->NumberOfFilledHoles =
      repair.Plan.Wrap ? 0 : this->NumberOfBoundaryLoops - this->NumberOfOpenBoundaryLoops;
  }
  this->RepairDescription = repair.Plan.Describe();
  this->RepairSeconds = timer.GetSeconds();
  return true;
}

vtkMeshPreparation::vtkMeshPreparation()
{
  const meshskeleton::PreparationParameters defaults;
  this->MergeTolerance = defaults.MergeTolerance;
  this->DegenerateAreaTolerance = defaults.DegenerateAreaTolerance;
  this->Repair = static_cast<int>(defaults.Repair);
}

int vtkMeshPreparation::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0], 0);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  this->NumberOfComponents = this->NumberOfBoundaryLoops = this->NumberOfNonManifoldEdges = 0;
  this->EulerCharacteristic = this->Genus = 0;
  this->NumberOfRemovedPoints = this->NumberOfDroppedCells = 0;
  this->NumberOfReorientedTriangles = 0;
  this->NumberOfCleanedPoints = this->NumberOfCleanedTriangles = 0;
  this->RepairDescription = "none";
  this->NumberOfFilledHoles = this->NumberOfOpenBoundaryLoops = 0;
  this->RepairSeconds = 0.0;

  if (!input || input->GetNumberOfPolys() + input->GetNumberOfStrips() == 0)
  {
    vtkErrorMacro(<< "The input has no polygons: a surface mesh is needed.");
    return 0;
  }
  // The cleaning's point locator and the repair's VTK filters run threaded.
  meshskeleton::SelectThreadedSMPBackend();
  std::string error;
  if (!meshskeleton::CheckPolyDataInput(input, error))
  {
    vtkErrorMacro(<< error);
    return 0;
  }
  // Scale-free (UnitScale.h): the work is done on the points scaled into [-1, 1], so that tiny
  // areas do not underflow and huge bounds do not overflow; the output's points are mapped back.
  const int exponent = UnitScaleExponentOf(input);
  vtkNew<vtkPolyData> scaledInput;
  scaledInput->ShallowCopy(input);
  scaledInput->SetPoints(ScaledPoints(input->GetPoints(), exponent));
  vtkSmartPointer<vtkPolyData> triangulated = WithoutUnusedPoints(TriangulateSurface(scaledInput));
  this->UpdateProgress(0.3);
  if (this->GetAbortExecute())
  {
    return 1;
  }

  // Merge coincident points and remove unused ones. vtkStaticCleanPolyData keeps the order of
  // the points (vtkCleanPolyData renumbers them in cell order), so a clean mesh keeps its ids.
  vtkSmartPointer<vtkPolyData> cleaned;
  vtkNew<vtkStaticCleanPolyData> clean;
  if (this->MergeTolerance == 0.0 && !NeedsExactCleaning(triangulated))
  {
    cleaned = AsCleaned(triangulated);
  }
  else
  {
    clean->SetInputData(triangulated);
    clean->ToleranceIsAbsoluteOff();
    clean->SetTolerance(this->MergeTolerance);
    clean->RemoveUnusedPointsOn();
    clean->Update();
    cleaned = clean->GetOutput();
  }
  const vtkIdType triangulatedCount = triangulated->GetNumberOfPolys();
  this->UpdateProgress(0.6);
  if (this->GetAbortExecute())
  {
    return 1;
  }
  if (cleaned->GetNumberOfPolys() == 0)
  {
    vtkErrorMacro(<< "No triangle is left after removing degenerate ones.");
    return 0;
  }

  // Zero-area and repeated triangles make the Laplacian and the edge topology meaningless.
  meshskeleton::TriangleMesh mesh;
  if (!ConvertPolygons(this, cleaned, mesh))
  {
    return 0;
  }
  double bounds[6];
  cleaned->GetBounds(bounds);
  const double diagonalSquared = (bounds[1] - bounds[0]) * (bounds[1] - bounds[0]) +
    (bounds[3] - bounds[2]) * (bounds[3] - bounds[2]) +
    (bounds[5] - bounds[4]) * (bounds[5] - bounds[4]);
  const std::vector<char> dropped =
    meshskeleton::FindDroppedTriangles(mesh, this->DegenerateAreaTolerance * diagonalSquared);
  vtkSmartPointer<vtkPolyData> prepared = KeepTriangles(cleaned, mesh, dropped);
  if (prepared->GetNumberOfPolys() == 0)
  {
    vtkErrorMacro(<< "No triangle is left after removing degenerate ones.");
    return 0;
  }
  if (prepared->GetNumberOfPolys() < cleaned->GetNumberOfPolys() &&
    !ConvertPolygons(this, prepared, mesh))
  {
    return 0;
  }
  this->NumberOfCleanedPoints = prepared->GetNumberOfPoints();
  this->NumberOfCleanedTriangles = prepared->GetNumberOfPolys();
  this->NumberOfRemovedPoints = input->GetNumberOfPoints() - prepared->GetNumberOfPoints();
  this->NumberOfDroppedCells = triangulatedCount - prepared->GetNumberOfPolys() +
    input->GetNumberOfVerts() + input->GetNumberOfLines();
  this->UpdateProgress(0.8);
  if (this->GetAbortExecute())
  {
    return 1;
  }

  const meshskeleton::MeshTopology topology = meshskeleton::AnalyzeMeshTopology(mesh);
  const meshskeleton::TriangleOrientation orientation =
    meshskeleton::OrientTriangles(mesh, topology, MakeWindingsConsistent(prepared, mesh, topology));
  this->NumberOfComponents = topology.NumberOfComponents;
  this->NumberOfBoundaryLoops = topology.NumberOfBoundaryLoops;
  this->NumberOfNonManifoldEdges = topology.NumberOfNonManifoldEdges;
  this->EulerCharacteristic = topology.EulerCharacteristic;
  this->Genus = topology.Genus;
  this->NumberOfReorientedTriangles = orientation.NumberOfReorientedTriangles;

  output->ShallowCopy(prepared);
  output->SetPoints(ScaledPoints(prepared->GetPoints(), -exponent));
  if (orientation.CornersChanged)
  {
    vtkNew<vtkCellArray> oriented;
    oriented->AllocateEstimate(mesh.GetNumberOfTriangles(), 3);
    for (const std::array<int, 3>& corners : orientation.Triangles)
    {
      const vtkIdType ids[3] = { corners[0], corners[1], corners[2] };
      oriented->InsertNextCell(3, ids);
    }
    output->SetPolys(oriented);
  }
  AddComponentArrays(output, mesh, topology);
  this->NumberOfOpenBoundaryLoops = this->NumberOfBoundaryLoops;
  if (!this->RepairOutput(output, topology))
  {
    return 0;
  }
  vtkFieldData* fieldData = output->GetFieldData();
  AddCount(fieldData, "NumberOfComponents", this->NumberOfComponents);
  AddCount(fieldData, "NumberOfBoundaryLoops", this->NumberOfBoundaryLoops);
  AddCount(fieldData, "NumberOfNonManifoldEdges", this->NumberOfNonManifoldEdges);
  AddCount(fieldData, "EulerCharacteristic", this->EulerCharacteristic);
  AddCount(fieldData, "Genus", this->Genus);
  AddCount(fieldData, "NumberOfRemovedPoints", this->NumberOfRemovedPoints);
  AddCount(fieldData, "NumberOfDroppedCells", this->NumberOfDroppedCells);
  AddCount(fieldData, "NumberOfReorientedTriangles", this->NumberOfReorientedTriangles);
  AddRepairReport(fieldData, this->RepairDescription, this->NumberOfFilledHoles,
    this->NumberOfOpenBoundaryLoops, this->RepairSeconds);
  // The size of the surface a skeleton is computed on, which a pipeline that repairs inside
  // (vtkMeshSkeleton) does not output.
  AddCount(fieldData, "NumberOfOutputPoints", output->GetNumberOfPoints());
  this->UpdateProgress(1.0);
  return 1;
}

void vtkMeshPreparation::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "MergeTolerance: " << this->MergeTolerance << "\n";
  os << indent << "DegenerateAreaTolerance: " << this->DegenerateAreaTolerance << "\n";
  os << indent << "Repair: " << this->Repair << "\n";
  os << indent << "NumberOfComponents: " << this->NumberOfComponents << "\n";
  os << indent << "NumberOfBoundaryLoops: " << this->NumberOfBoundaryLoops << "\n";
  os << indent << "NumberOfNonManifoldEdges: " << this->NumberOfNonManifoldEdges << "\n";
  os << indent << "EulerCharacteristic: " << this->EulerCharacteristic << "\n";
  os << indent << "Genus: " << this->Genus << "\n";
  os << indent << "NumberOfRemovedPoints: " << this->NumberOfRemovedPoints << "\n";
  os << indent << "NumberOfDroppedCells: " << this->NumberOfDroppedCells << "\n";
  os << indent << "NumberOfReorientedTriangles: " << this->NumberOfReorientedTriangles << "\n";
  os << indent << "NumberOfCleanedPoints: " << this->NumberOfCleanedPoints << "\n";
  os << indent << "NumberOfCleanedTriangles: " << this->NumberOfCleanedTriangles << "\n";
  os << indent << "RepairDescription: " << this->RepairDescription << "\n";
  os << indent << "NumberOfFilledHoles: " << this->NumberOfFilledHoles << "\n";
  os << indent << "NumberOfOpenBoundaryLoops: " << this->NumberOfOpenBoundaryLoops << "\n";
  os << indent << "RepairSeconds: " << this->RepairSeconds << "\n";
}
