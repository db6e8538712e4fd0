// SPDX-License-Identifier: BSD-3-Clause
#include "vtkMeshSkeleton.h"

#include "DataArrays.h"
#include "MeshComponents.h"
#include "MeshConversion.h"
#include "ParameterMapping.h"
#include "SMPParallelFor.h"
#include "SegmentationArrays.h"
#include "SkeletonFigures.h"
#include "SkeletonPipeline.h"
#include "SkeletonPolylines.h"
#include "vtkCellArray.h"
#include "vtkDoubleArray.h"
#include "vtkErrorMessageObserver.h"
#include "vtkExecutive.h"
#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkMeshPreparation.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"

#include <algorithm>
#include <chrono>

vtkStandardNewMacro(vtkMeshSkeleton);

namespace
{

double SecondsSince(std::chrono::steady_clock::time_point start)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

} // namespace

vtkMeshSkeleton::vtkMeshSkeleton()
{
  this->SetNumberOfOutputPorts(3);
}

int vtkMeshSkeleton::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  const auto totalStart = std::chrono::steady_clock::now();
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0], 0);
  vtkPolyData* skeleton = vtkPolyData::GetData(outputVector, 0);
  vtkPolyData* segmented = vtkPolyData::GetData(outputVector, 1);
  vtkPolyData* featurePoints = vtkPolyData::GetData(outputVector, 2);
  this->NumberOfFeaturePoints = this->NumberOfBranches = this->NumberOfSkeletonComponents = 0;
  this->NumberOfRefinedBranches = this->NumberOfRejectedRefinements = 0;
  this->InsideFraction = 0.0;

  // Preparation; its error is reported as this filter's.
  auto start = std::chrono::steady_clock::now();
  vtkNew<vtkMeshPreparation> preparation;
  vtkNew<vtkErrorMessageObserver> errors;
  preparation->AddObserver(vtkCommand::ErrorEvent, errors);
  preparation->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, errors);
  preparation->SetInputData(input);
  preparation->SetMergeTolerance(this->MergeTolerance);
  preparation->Update();
  if (errors->HasError())
  {
    vtkErrorMacro(<< errors->GetErrorMessage());
    return 0;
  }
  vtkPolyData* prepared = preparation->GetOutput();
  if (preparation->GetNumberOfBoundaryLoops() > 0)
  {
    vtkWarningMacro(<< "The mesh has " << preparation->GetNumberOfBoundaryLoops()
                    << " boundary loop(s): the skeleton is meant for closed surfaces.");
  }
  meshskeleton::TriangleMesh mesh;
  std::string error;
  if (!meshskeleton::ConvertToTriangleMesh(prepared, mesh, error))
  {
    vtkErrorMacro(<< error);
    return 0;
  }
  const double preparationSeconds = SecondsSince(start);

  meshskeleton::SkeletonPipelineParameters parameters;
  meshskeleton::CopySegmentationSettings(this, parameters.Segmentation);
  meshskeleton::CopySkeletonSettings(this, parameters.Skeleton);
  const meshskeleton::ParallelFor parallelFor = meshskeleton::MakeSMPParallelFor();
  parameters.Segmentation.MDS.NumberOfThreads =
    std::max(1, vtkSMPTools::GetEstimatedNumberOfThreads());

  const int numberOfVertices = mesh.GetNumberOfVertices();
  const int numberOfTriangles = mesh.GetNumberOfTriangles();
  meshskeleton::SegmentationArrays arrays(numberOfVertices, numberOfTriangles);

  const meshskeleton::MeshComponents components = meshskeleton::FindMeshComponents(mesh);
  const int numberOfComponents = static_cast<int>(components.Vertices.size());
  double geodesicSeconds = 0.0, mdsSeconds = 0.0, segmentationSeconds = 0.0, skeletonSeconds = 0.0;
  double refinementSeconds = 0.0;
  meshskeleton::SkeletonFiguresAccumulator figures;
  int branchOffset = 0;
  double verticesDone = 0.0;
  std::vector<int> localIndex;
  for (int component = 0; component < numberOfComponents; ++component)
  {
    const std::vector<int>& vertices = components.Vertices[component];
    const int count = static_cast<int>(vertices.size());
    if (count < this->MinimumComponentVertices)
    {
      vtkWarningMacro(<< "Component " << component << " has " << count
                      << " vertices, fewer than MinimumComponentVertices: no skeleton.");
      verticesDone += count;
      continue;
    }
    const meshskeleton::TriangleMesh part = numberOfComponents == 1 && count == numberOfVertices
      ? mesh
      : meshskeleton::ExtractMeshComponent(mesh, components, component, localIndex);
    meshskeleton::SkeletonPipelineParameters componentParameters = parameters;
    componentParameters.Segmentation.Geodesic =
      meshskeleton::ChooseGeodesicMethod(parameters.Segmentation.Geodesic, count,
        this->HeatMaximumVertices, this->LargeMeshGeodesicMethod);
    if (componentParameters.Segmentation.Geodesic != parameters.Segmentation.Geodesic)
    {
      // Rings need smooth, accurate level sets; the landmark rows only need to be cheap.
      componentParameters.Skeleton.NodeRings.Geodesic = meshskeleton::GeodesicMethod::FastMarching;
    }
    const meshskeleton::SkeletonPipelineResult result =
      meshskeleton::ComputeSkeletonPipeline(part, componentParameters, parallelFor,
        [&](double fraction)
        {
          this->UpdateProgress((verticesDone + fraction * count) / numberOfVertices);
          return !this->GetAbortExecute();
        });
    verticesDone += count;
    if (this->GetAbortExecute())
    {
      return 1; // Aborted: empty outputs.
    }
    if (!result.Success)
    {
      vtkErrorMacro(<< (numberOfComponents > 1 ? "Component " + std::to_string(component) + ": "
                                               : std::string())
                    << result.Error);
      return 0;
    }
    for (const std::string& warning : result.GetWarnings())
    {
      vtkWarningMacro(<< (numberOfComponents > 1 ? "Component " + std::to_string(component) + ": "
                                                 : std::string())
                      << warning);
    }
    const meshskeleton::ProminentSegmentationResult& segmentation =
      result.Segmentation.Segmentation;
    meshskeleton::StoreSegmentation(segmentation, vertices, components.Triangles[component],
      branchOffset, arrays, &result.Segmentation.Embedding);
    meshskeleton::AppendSkeletonTree(result.Skeleton.Tree, branchOffset, component, skeleton);
    this->NumberOfFeaturePoints += static_cast<int>(segmentation.FeaturePointIds.size());
    this->NumberOfBranches += segmentation.NumberOfBranches;
    ++this->NumberOfSkeletonComponents;
    branchOffset += segmentation.NumberOfBranches;
    geodesicSeconds += result.Segmentation.GeodesicSeconds;
    mdsSeconds += result.Segmentation.MDSSeconds;
    segmentationSeconds += result.Segmentation.SegmentationSeconds;
    refinementSeconds += result.Segmentation.RefinementSeconds;
    this->NumberOfRefinedBranches += result.Segmentation.Refinement.NumberOfRefinedBranches;
    this->NumberOfRejectedRefinements += result.Segmentation.Refinement.NumberOfRejectedBranches;
    skeletonSeconds += result.Skeleton.SkeletonSeconds;
    figures.Add(result.Skeleton);
  }
  this->InsideFraction = figures.GetInsideFraction();

  segmented->ShallowCopy(prepared);
  meshskeleton::AddSegmentationArrays(segmented, arrays);

  meshskeleton::WriteFeaturePoints(mesh, arrays, featurePoints);

  vtkFieldData* fieldData = skeleton->GetFieldData();
  meshskeleton::AddFieldValue(fieldData, "PreparationSeconds", preparationSeconds);
  meshskeleton::AddFieldValue(fieldData, "GeodesicSeconds", geodesicSeconds);
  meshskeleton::AddFieldValue(fieldData, "MDSSeconds", mdsSeconds);
  meshskeleton::AddFieldValue(fieldData, "SegmentationSeconds", segmentationSeconds);
  meshskeleton::AddFieldValue(fieldData, "RefinementSeconds", refinementSeconds);
  meshskeleton::AddFieldValue(fieldData, "SkeletonSeconds", skeletonSeconds);
  meshskeleton::AddFieldValue(fieldData, "TotalSeconds", SecondsSince(totalStart));
  meshskeleton::AddFieldValue(fieldData, "NumberOfFeaturePoints", this->NumberOfFeaturePoints);
  meshskeleton::AddFieldValue(fieldData, "NumberOfBranches", this->NumberOfBranches);
  figures.WriteFieldData(fieldData);
  skeleton->GetPointData()->SetActiveScalars("SegmentId");
  return 1;
}

void vtkMeshSkeleton::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "HeatMaximumVertices: " << this->HeatMaximumVertices << "\n";
  os << indent << "LargeMeshGeodesicMethod: " << this->LargeMeshGeodesicMethod << "\n";
  os << indent << "NumberOfNodeRings: " << this->NumberOfNodeRings << "\n";
  os << indent << "NodeRingMethod: " << this->NodeRingMethod << "\n";
  os << indent << "RingsFromMainTip: " << this->RingsFromMainTip << "\n";
  os << indent << "RoundCoreAxisRatio: " << this->RoundCoreAxisRatio << "\n";
  os << indent << "KeepInside: " << this->KeepInside << "\n";
  os << indent << "MergeTolerance: " << this->MergeTolerance << "\n";
  os << indent << "NumberOfFeaturePoints: " << this->NumberOfFeaturePoints << "\n";
  os << indent << "NumberOfBranches: " << this->NumberOfBranches << "\n";
  os << indent << "InsideFraction: " << this->InsideFraction << "\n";
  os << indent << "NumberOfRefinedBranches: " << this->NumberOfRefinedBranches << "\n";
  os << indent << "NumberOfRejectedRefinements: " << this->NumberOfRejectedRefinements << "\n";
}
