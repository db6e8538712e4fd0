// SPDX-License-Identifier: BSD-3-Clause
#include "vtkProminentSegmentation.h"

#include "ComponentDriver.h"
#include "DataArrays.h"
#include "MeshConversion.h"
#include "ParameterMapping.h"
#include "SMPParallelFor.h"
#include "SegmentationArrays.h"
#include "SegmentationFigures.h"
#include "SegmentationStage.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"

vtkStandardNewMacro(vtkProminentSegmentation);

vtkProminentSegmentation::vtkProminentSegmentation()
{
  this->SetNumberOfOutputPorts(2);
}

int vtkProminentSegmentation::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0], 0);
  vtkPolyData* segmented = vtkPolyData::GetData(outputVector, 0);
  vtkPolyData* featurePoints = vtkPolyData::GetData(outputVector, 1);
  this->NumberOfFeaturePoints = this->NumberOfBranches = 0;
  this->NumberOfRefinedBranches = this->NumberOfRejectedRefinements = 0;
  this->UsedInputEmbedding = false;
  if (!input)
  {
    vtkErrorMacro(<< "No input mesh.");
    return 0;
  }

  // An MDS output carries its original coordinates: the mesh is rebuilt on them.
  vtkDataArray* originalCoordinates = input->GetPointData()->GetArray("OriginalCoordinates");
  const bool fromEmbedding = originalCoordinates &&
    originalCoordinates->GetNumberOfComponents() == 3 &&
    originalCoordinates->GetNumberOfTuples() == input->GetNumberOfPoints();
  vtkNew<vtkPolyData> original;
  original->ShallowCopy(input);
  if (fromEmbedding)
  {
    vtkNew<vtkPoints> points;
    points->SetDataTypeToDouble();
    points->SetNumberOfPoints(input->GetNumberOfPoints());
    for (vtkIdType i = 0; i < input->GetNumberOfPoints(); ++i)
    {
      points->SetPoint(i, originalCoordinates->GetTuple3(i));
    }
    original->SetPoints(points);
    original->GetPointData()->RemoveArray("OriginalCoordinates");
  }
  meshskeleton::TriangleMesh mesh;
  std::string error;
  if (!meshskeleton::ConvertToTriangleMesh(original, mesh, error))
  {
    vtkErrorMacro(<< error);
    return 0;
  }
  const int numberOfVertices = mesh.GetNumberOfVertices();
  const int numberOfTriangles = mesh.GetNumberOfTriangles();
  Eigen::MatrixX3d embedding;
  std::vector<char> isLandmark;
  if (fromEmbedding)
  {
    embedding.resize(numberOfVertices, 3);
    for (int vertex = 0; vertex < numberOfVertices; ++vertex)
    {
      double point[3];
      input->GetPoint(vertex, point);
      embedding.row(vertex) << point[0], point[1], point[2];
    }
    isLandmark.assign(numberOfVertices, 0);
    if (vtkDataArray* landmarks = input->GetFieldData()->GetArray("LandmarkIds"))
    {
      for (vtkIdType i = 0; i < landmarks->GetNumberOfTuples(); ++i)
      {
        const double id = landmarks->GetComponent(i, 0);
        if (id >= 0 && id < numberOfVertices)
        {
          isLandmark[static_cast<int>(id)] = 1;
        }
      }
    }
  }

  meshskeleton::SegmentationStageParameters parameters;
  meshskeleton::CopySegmentationSettings(this, parameters);
  const meshskeleton::ParallelFor parallelFor = meshskeleton::MakeSMPParallelFor();

  meshskeleton::SegmentationArrays arrays(numberOfVertices, numberOfTriangles);
  meshskeleton::SegmentationFiguresAccumulator figures;
  meshskeleton::ComponentDriver driver(this, mesh);
  driver.SkipComponentsSmallerThan(this->MinimumComponentVertices, "not segmented");
  auto segment = [&](
                   const meshskeleton::ComponentDriver::Component& component, std::string& failure)
  {
    meshskeleton::SegmentationStageResult result;
    if (fromEmbedding)
    {
      const int count = static_cast<int>(component.Vertices.size());
      Eigen::MatrixX3d partEmbedding(count, 3);
      std::vector<int> landmarkIds;
      for (int k = 0; k < count; ++k)
      {
        partEmbedding.row(k) = embedding.row(component.Vertices[k]);
        if (isLandmark[component.Vertices[k]])
        {
          landmarkIds.push_back(k);
        }
      }
      result = meshskeleton::ComputeSegmentationFromEmbedding(
        component.Mesh, partEmbedding, landmarkIds, parameters, parallelFor, component.Progress);
    }
    else
    {
      result = meshskeleton::ComputeSegmentationStage(
        component.Mesh, parameters, parallelFor, component.Progress);
    }
    if (!result.Success)
    {
      failure = result.Error;
      return false;
    }
    if (!result.HeatCheck.Warning.empty())
    {
      driver.Warn(result.HeatCheck.Warning);
    }
    meshskeleton::StoreSegmentation(result.Segmentation, component.Vertices, component.Triangles,
      figures.GetNumberOfBranches(), arrays, &result.Embedding);
    figures.Add(result);
    return true;
  };
  if (!driver.Run(segment, { segmented, featurePoints }))
  {
    return driver.GetRequestDataResult();
  }
  this->UsedInputEmbedding = fromEmbedding;
  this->NumberOfFeaturePoints = figures.GetNumberOfFeaturePoints();
  this->NumberOfBranches = figures.GetNumberOfBranches();
  this->NumberOfRefinedBranches = figures.GetNumberOfRefinedBranches();
  this->NumberOfRejectedRefinements = figures.GetNumberOfRejectedRefinements();

  segmented->ShallowCopy(original);
  meshskeleton::AddSegmentationArrays(segmented, arrays);

  meshskeleton::WriteFeaturePoints(mesh, arrays, featurePoints);
  featurePoints->GetPointData()->SetActiveScalars("SegmentId");

  for (vtkPolyData* output : { segmented, featurePoints })
  {
    vtkFieldData* fieldData = output->GetFieldData();
    figures.WriteCounts(fieldData);
    figures.WriteTimings(fieldData);
  }
  this->UpdateProgress(1.0);
  return 1;
}

void vtkProminentSegmentation::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "NumberOfFeaturePoints: " << this->NumberOfFeaturePoints << "\n";
  os << indent << "NumberOfBranches: " << this->NumberOfBranches << "\n";
  os << indent << "UsedInputEmbedding: " << this->UsedInputEmbedding << "\n";
  os << indent << "NumberOfRefinedBranches: " << this->NumberOfRefinedBranches << "\n";
  os << indent << "NumberOfRejectedRefinements: " << this->NumberOfRejectedRefinements << "\n";
}
