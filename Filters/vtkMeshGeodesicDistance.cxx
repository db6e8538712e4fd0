// SPDX-License-Identifier: BSD-3-Clause
#include "vtkMeshGeodesicDistance.h"

#include "DataArrays.h"
#include "FilterDefaults.h"
#include "GeodesicSolver.h"
#include "MeshConversion.h"
#include "ParameterMapping.h"
#include "SurfacePaths.h"
#include "Timer.h"
#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDataSet.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIdList.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkStaticPointLocator.h"

#include <cmath>
#include <limits>

vtkStandardNewMacro(vtkMeshGeodesicDistance);

vtkMeshGeodesicDistance::vtkMeshGeodesicDistance()
  : vtkMeshSkeletonAlgorithm(
      meshskeleton::ToGeodesicMethodSetting(meshskeleton::FilterDefaults().DistanceMethod))
  , HeatTimeFactor(meshskeleton::GeodesicSolverParameters().HeatTimeFactor)
  , SeedIds(vtkSmartPointer<vtkIdList>::New())
  , TargetIds(vtkSmartPointer<vtkIdList>::New())
{
  this->SetNumberOfInputPorts(2);
  this->SetNumberOfOutputPorts(2);
}

vtkMeshGeodesicDistance::~vtkMeshGeodesicDistance() = default;

void vtkMeshGeodesicDistance::SetSeedIds(vtkIdList* ids)
{
  this->SeedIds->Reset();
  if (ids)
  {
    this->SeedIds->DeepCopy(ids);
  }
  this->Modified();
}

void vtkMeshGeodesicDistance::AddSeedId(vtkIdType id)
{
  this->SeedIds->InsertNextId(id);
  this->Modified();
}

void vtkMeshGeodesicDistance::RemoveAllSeedIds()
{
  this->SeedIds->Reset();
  this->Modified();
}

void vtkMeshGeodesicDistance::SetTargetIds(vtkIdList* ids)
{
  this->TargetIds->Reset();
  if (ids)
  {
    this->TargetIds->DeepCopy(ids);
  }
  this->Modified();
}

void vtkMeshGeodesicDistance::AddTargetId(vtkIdType id)
{
  this->TargetIds->InsertNextId(id);
  this->Modified();
}

void vtkMeshGeodesicDistance::RemoveAllTargetIds()
{
  this->TargetIds->Reset();
  this->Modified();
}

int vtkMeshGeodesicDistance::FillInputPortInformation(int port, vtkInformation* info)
{
  if (port == 0)
  {
    info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  }
  else
  {
    info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkDataSet");
    info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  }
  return 1;
}

int vtkMeshGeodesicDistance::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0], 0);
  vtkDataSet* seedPoints = vtkDataSet::GetData(inputVector[1], 0);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  vtkPolyData* paths = vtkPolyData::GetData(outputVector, 1);

  meshskeleton::TriangleMesh mesh;
  std::string error;
  if (!meshskeleton::ConvertToTriangleMesh(input, mesh, error))
  {
    vtkErrorMacro(<< error);
    return 0;
  }
  const vtkIdType numberOfPoints = input->GetNumberOfPoints();

  std::vector<int> seeds;
  for (vtkIdType i = 0; i < this->SeedIds->GetNumberOfIds(); ++i)
  {
    const vtkIdType id = this->SeedIds->GetId(i);
    if (id < 0 || id >= numberOfPoints)
    {
      vtkErrorMacro(<< "Seed id " << id << " is not a point of the mesh (it has " << numberOfPoints
                    << " points).");
      return 0;
    }
    seeds.push_back(static_cast<int>(id));
  }
  if (seedPoints && seedPoints->GetNumberOfPoints() > 0)
  {
    vtkNew<vtkStaticPointLocator> locator;
    locator->SetDataSet(input);
    locator->BuildLocator();
    for (vtkIdType i = 0; i < seedPoints->GetNumberOfPoints(); ++i)
    {
      double point[3];
      seedPoints->GetPoint(i, point);
      seeds.push_back(static_cast<int>(locator->FindClosestPoint(point)));
    }
  }
  if (seeds.empty())
  {
    vtkErrorMacro(<< "No seed: set SeedIds or connect seed points to input port 1.");
    return 0;
  }
  for (vtkIdType i = 0; i < this->TargetIds->GetNumberOfIds(); ++i)
  {
    const vtkIdType id = this->TargetIds->GetId(i);
    if (id < 0 || id >= numberOfPoints)
    {
      vtkErrorMacro(<< "Target id " << id << " is not a point of the mesh.");
      return 0;
    }
  }
  this->UpdateProgress(0.1);

  meshskeleton::GeodesicSolverParameters parameters;
  parameters.HeatTimeFactor = this->HeatTimeFactor;
  meshskeleton::Timer timer;
  std::unique_ptr<meshskeleton::GeodesicSolver> solver = meshskeleton::CreateGeodesicSolver(
    meshskeleton::ToGeodesicMethod(this->GeodesicMethod), mesh, parameters);
  if (!solver || !solver->IsValid())
  {
    vtkErrorMacro(<< "The geodesic solver could not be set up: "
                  << (solver ? solver->GetError() : std::string("method not available")));
    return 0;
  }
  const double setupSeconds = timer.GetSeconds();
  timer.Restart();
  this->UpdateProgress(0.5);
  if (this->GetAbortExecute())
  {
    return 1;
  }
  const std::vector<double> distances = solver->Compute(seeds);
  const double solveSeconds = timer.GetSeconds();

  vtkNew<vtkDoubleArray> distanceArray;
  distanceArray->SetName("GeodesicDistance");
  distanceArray->SetNumberOfValues(numberOfPoints);
  for (vtkIdType i = 0; i < numberOfPoints; ++i)
  {
    const double value = distances[static_cast<std::size_t>(i)];
    distanceArray->SetValue(
      i, std::isfinite(value) ? value : std::numeric_limits<double>::quiet_NaN());
  }
  output->ShallowCopy(input);
  output->GetPointData()->AddArray(distanceArray);
  output->GetPointData()->SetActiveScalars("GeodesicDistance");
  meshskeleton::AddFieldValue(output->GetFieldData(), "GeodesicSetupSeconds", setupSeconds);
  meshskeleton::AddFieldValue(output->GetFieldData(), "GeodesicSolveSeconds", solveSeconds);
  this->UpdateProgress(0.8);

  // Shortest paths to the targets, as polylines across the triangles.
  vtkNew<vtkPoints> pathPoints;
  pathPoints->SetDataTypeToDouble();
  vtkNew<vtkCellArray> pathLines;
  vtkNew<vtkDoubleArray> pathDistance;
  pathDistance->SetName("GeodesicDistance");
  vtkNew<vtkIdTypeArray> pathTarget;
  pathTarget->SetName("TargetId");
  for (vtkIdType i = 0; i < this->TargetIds->GetNumberOfIds(); ++i)
  {
    const int target = static_cast<int>(this->TargetIds->GetId(i));
    const meshskeleton::SurfacePath path =
      meshskeleton::TraceSurfacePath(mesh, distances, seeds, target);
    if (!path.ReachedSeed)
    {
      vtkWarningMacro(<< "No path from a seed reaches target " << target << ".");
      continue;
    }
    pathLines->InsertNextCell(static_cast<vtkIdType>(path.Points.size()));
    for (const meshskeleton::SurfacePathPoint& point : path.Points)
    {
      pathLines->InsertCellPoint(pathPoints->InsertNextPoint(point.Position.data()));
      const double a = distances[static_cast<std::size_t>(point.VertexA)];
      const double value = point.IsVertex() ? a
                                            : (1.0 - point.Parameter) * a +
          point.Parameter * distances[static_cast<std::size_t>(point.VertexB)];
      pathDistance->InsertNextValue(value);
    }
    pathTarget->InsertNextValue(target);
  }
  paths->SetPoints(pathPoints);
  paths->SetLines(pathLines);
  paths->GetPointData()->AddArray(pathDistance);
  paths->GetCellData()->AddArray(pathTarget);
  this->UpdateProgress(1.0);
  return 1;
}

void vtkMeshGeodesicDistance::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "HeatTimeFactor: " << this->HeatTimeFactor << "\n";
  os << indent << "SeedIds: " << this->SeedIds->GetNumberOfIds() << " ids\n";
  os << indent << "TargetIds: " << this->TargetIds->GetNumberOfIds() << " ids\n";
}
