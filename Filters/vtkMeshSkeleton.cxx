// SPDX-License-Identifier: BSD-3-Clause
#include "vtkMeshSkeleton.h"

#include "ComponentDriver.h"
#include "DataArrays.h"
#include "DistributedMesh.h"
#include "FilterDefaults.h"
#include "MeshConversion.h"
#include "MeshSimplification.h"
#include "ParameterMapping.h"
#include "PreparationParameters.h"
#include "RepairParameters.h"
#include "SMPParallelFor.h"
#include "SegmentationArrays.h"
#include "SegmentationFigures.h"
#include "SegmentationTransfer.h"
#include "SkeletonFigures.h"
#include "SkeletonPipeline.h"
#include "SkeletonPolylines.h"
#include "Timer.h"
#include "vtkDataArray.h"
#include "vtkErrorMessageObserver.h"
#include "vtkExecutive.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMeshPreparation.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkStringArray.h"

#include <memory>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkMeshSkeleton);

vtkMeshSkeleton::vtkMeshSkeleton()
  : MergeTolerance(meshskeleton::PreparationParameters().MergeTolerance)
  , ProxyVertices(meshskeleton::SkeletonPipelineParameters().ProxyVertices)
  , Repair(static_cast<int>(meshskeleton::RepairParameters().Mode))
{
  this->SetNumberOfInputPorts(2);
  this->SetNumberOfOutputPorts(3);
  meshskeleton::SetSkeletonSettings(this, meshskeleton::SkeletonPipelineParameters().Skeleton);
  meshskeleton::SetLargeMeshSettings(this, meshskeleton::FilterDefaults().LargeMesh);
}

vtkMeshSkeleton::~vtkMeshSkeleton() = default;

int vtkMeshSkeleton::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  const meshskeleton::Timer total;
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0], 0);
  vtkPolyData* skeleton = vtkPolyData::GetData(outputVector, 0);
  vtkPolyData* segmented = vtkPolyData::GetData(outputVector, 1);
  vtkPolyData* featurePoints = vtkPolyData::GetData(outputVector, 2);
  this->NumberOfFeaturePoints = this->NumberOfBranches = this->NumberOfSkeletonComponents = 0;
  this->NumberOfRefinedBranches = this->NumberOfRejectedRefinements = 0;
  this->InsideFraction = 0.0;
  // A parallel pipeline's pieces are computed on rank 0 as one mesh; the other ranks' outputs
  // stay empty.
  vtkSmartPointer<vtkPolyData> whole;
  if (!meshskeleton::GatherDistributedMesh(input, outputVector->GetInformationObject(0), whole))
  {
    return 1;
  }
  // The pieces of a prepared mesh are not one prepared mesh: a gathered input is prepared here.
  vtkPolyData* givenPreparation =
    whole == input ? vtkPolyData::GetData(inputVector[1], 0) : nullptr;
  input = whole;

  // Made first: it selects a threaded SMP backend, which the preparation's VTK filters use too.
  const meshskeleton::ParallelFor parallelFor = meshskeleton::MakeSMPParallelFor();
  const meshskeleton::Timer preparationTimer;
  vtkSmartPointer<vtkPolyData> prepared = givenPreparation;
  if (!prepared)
  {
    // Preparation; its error is reported as this filter's.
    vtkNew<vtkMeshPreparation> preparation;
    vtkNew<vtkErrorMessageObserver> errors;
    preparation->AddObserver(vtkCommand::ErrorEvent, errors);
    preparation->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, errors);
    preparation->SetInputData(input);
    preparation->SetMergeTolerance(this->MergeTolerance);
    preparation->SetRepair(this->Repair);
    preparation->Update();
    if (errors->HasError())
    {
      vtkErrorMacro(<< errors->GetErrorMessage());
      return 0;
    }
    prepared = preparation->GetOutput();
  }
  // The preparation's report, in its field data (see vtkMeshPreparation).
  vtkFieldData* preparationReport = prepared->GetFieldData();
  auto* repairDone = vtkStringArray::SafeDownCast(preparationReport->GetAbstractArray("Repair"));
  const bool repaired =
    repairDone && repairDone->GetNumberOfValues() > 0 && repairDone->GetValue(0) != "none";
  meshskeleton::TriangleMesh mesh;
  std::string error;
  if (!meshskeleton::ConvertToTriangleMesh(prepared, mesh, error))
  {
    vtkErrorMacro(<< error);
    return 0;
  }
  const double preparationSeconds = preparationTimer.GetSeconds();

  meshskeleton::SkeletonPipelineParameters parameters;
  meshskeleton::CopySegmentationSettings(this, parameters.Segmentation);
  meshskeleton::CopySkeletonSettings(this, parameters.Skeleton);
  const meshskeleton::LargeMeshGeodesics largeMesh = meshskeleton::GetLargeMeshSettings(this);

  const int numberOfVertices = mesh.GetNumberOfVertices();
  const int numberOfTriangles = mesh.GetNumberOfTriangles();
  meshskeleton::SegmentationArrays arrays(numberOfVertices, numberOfTriangles);

  meshskeleton::SegmentationFiguresAccumulator segmentationFigures;
  meshskeleton::SkeletonFiguresAccumulator skeletonFigures;
  double skeletonSeconds = 0.0, proxySeconds = 0.0;
  int proxyVertices = 0;
  meshskeleton::ComponentDriver driver(this, mesh);
  driver.SkipComponentsSmallerThan(this->MinimumComponentVertices, "no skeleton");
  driver.SetOpenPatchReason(this->Repair == vtkMeshPreparation::REPAIR_OFF
      ? "left open: Repair is Off"
      : "its rim is neither a hole nor a planar cut, the openings the repair closes");
  vtkDataArray* openLoops = preparationReport->GetArray("NumberOfOpenBoundaryLoops");
  // When no component is skeletonized, the skipped ones' own warnings say what they are (a tiny
  // open patch says so), and this one would only stand before them.
  if (openLoops && openLoops->GetNumberOfTuples() > 0 && openLoops->GetTuple1(0) > 0 &&
    !driver.SkipsAll())
  {
    vtkWarningMacro(<< "The mesh has " << static_cast<vtkIdType>(openLoops->GetTuple1(0))
                    << " boundary loop(s) left open (too large to fill and not a planar cut, or "
                       "not repaired): the skeleton is meant for closed surfaces.");
  }
  // Each component's pipeline result, kept from its computation to its storing.
  struct ComponentSkeleton
  {
    meshskeleton::SkeletonPipelineResult Result;
    double ProxySeconds = 0.0;
  };
  std::vector<ComponentSkeleton> skeletons(driver.GetNumberOfComponents());
  // Runs on the components concurrently: no VTK object is touched here.
  auto skeletonize = [&](const meshskeleton::ComponentDriver::Component& component,
                       std::vector<std::string>& warnings, std::string& failure)
  {
    const int count = component.Mesh.GetNumberOfVertices();
    const meshskeleton::Timer proxyTimer;
    std::unique_ptr<meshskeleton::MeshProxy> proxy;
    if (this->ProxyVertices > 0 && count > this->ProxyVertices)
    {
      proxy.reset(new meshskeleton::MeshProxy);
      std::string reason;
      if (!meshskeleton::MakeMeshProxy(component.Mesh, this->ProxyVertices, *proxy, reason))
      {
        warnings.push_back(
          "Segmented at full resolution, " + std::to_string(count) + " vertices: " + reason + ".");
        proxy.reset();
      }
    }
    const double simplificationSeconds = proxyTimer.GetSeconds();
    // The geodesics of the segmentation follow the size it runs on; the node rings the mesh's.
    auto run = [&](const meshskeleton::MeshProxy* used)
    {
      meshskeleton::SkeletonPipelineParameters componentParameters = parameters;
      componentParameters.Segmentation.Geodesic = largeMesh.Choose(
        parameters.Segmentation.Geodesic, used ? used->Mesh.GetNumberOfVertices() : count);
      if (largeMesh.Choose(parameters.Segmentation.Geodesic, count) !=
        parameters.Segmentation.Geodesic)
      {
        // Rings need smooth, accurate level sets; the landmark rows only need to be cheap.
        componentParameters.Skeleton.NodeRings.Geodesic =
          meshskeleton::GeodesicMethod::FastMarching;
      }
      return meshskeleton::ComputeSkeletonPipeline(
        component.Mesh, componentParameters, parallelFor, component.Progress, used);
    };
    meshskeleton::SkeletonPipelineResult result = run(proxy.get());
    if (proxy && !result.Success && !this->GetAbortExecute())
    {
      warnings.push_back("Segmented at full resolution, " + std::to_string(count) +
        " vertices: the segmentation of its simplification failed (" + result.Error + ").");
      proxy.reset();
      result = run(nullptr);
    }
    proxy.reset();
    if (!result.Success)
    {
      failure = result.Error;
      return false;
    }
    const std::vector<std::string> resultWarnings = result.GetWarnings();
    warnings.insert(warnings.end(), resultWarnings.begin(), resultWarnings.end());
    ComponentSkeleton& done = skeletons[component.Index];
    done.ProxySeconds =
      result.ProxyVertices > 0 ? simplificationSeconds + result.ProxyTransferSeconds : 0.0;
    done.Result = std::move(result);
    return true;
  };
  // In component order, as the branch ids and the outputs' order are.
  auto store = [&](int index)
  {
    meshskeleton::SkeletonPipelineResult& result = skeletons[index].Result;
    proxyVertices += result.ProxyVertices;
    proxySeconds += skeletons[index].ProxySeconds;
    const int branchOffset = segmentationFigures.GetNumberOfBranches();
    meshskeleton::StoreSegmentation(result.Segmentation.Segmentation,
      driver.GetComponents().Vertices[index], driver.GetComponents().Triangles[index], branchOffset,
      arrays, &result.Segmentation.Embedding);
    meshskeleton::AppendSkeletonTree(result.Skeleton.Tree, branchOffset, index, skeleton);
    ++this->NumberOfSkeletonComponents;
    segmentationFigures.Add(result.Segmentation);
    skeletonFigures.Add(result.Skeleton);
    skeletonSeconds += result.Skeleton.SkeletonSeconds;
    result = meshskeleton::SkeletonPipelineResult(); // Stored: its memory is not needed.
  };
  if (!driver.RunConcurrently(
        skeletonize, store, parallelFor, { skeleton, segmented, featurePoints }))
  {
    return driver.GetRequestDataResult();
  }
  this->NumberOfFeaturePoints = segmentationFigures.GetNumberOfFeaturePoints();
  this->NumberOfBranches = segmentationFigures.GetNumberOfBranches();
  this->NumberOfRefinedBranches = segmentationFigures.GetNumberOfRefinedBranches();
  this->NumberOfRejectedRefinements = segmentationFigures.GetNumberOfRejectedRefinements();
  this->InsideFraction = skeletonFigures.GetInsideFraction();

  segmented->ShallowCopy(prepared);
  meshskeleton::AddSegmentationArrays(segmented, arrays);

  meshskeleton::WriteFeaturePoints(mesh, arrays, featurePoints);
  if (repaired)
  {
    // The skeleton is the repaired surface's; the segmentation goes on the mesh the user gave.
    vtkNew<vtkPolyData> repairedSegmentation;
    repairedSegmentation->ShallowCopy(segmented);
    segmented->ShallowCopy(input);
    meshskeleton::TransferSegmentation(repairedSegmentation, segmented, featurePoints);
    segmented->GetFieldData()->DeepCopy(repairedSegmentation->GetFieldData());
  }

  vtkFieldData* fieldData = skeleton->GetFieldData();
  meshskeleton::AddFieldValue(fieldData, "PreparationSeconds", preparationSeconds);
  meshskeleton::AddFieldValue(fieldData, "ProxyVertices", proxyVertices);
  meshskeleton::AddFieldValue(fieldData, "ProxySeconds", proxySeconds);
  for (const char* name :
    { "Repair", "NumberOfFilledHoles", "NumberOfOpenBoundaryLoops", "RepairSeconds" })
  {
    if (vtkAbstractArray* array = preparationReport->GetAbstractArray(name))
    {
      fieldData->AddArray(array);
    }
  }
  segmentationFigures.WriteTimings(fieldData);
  meshskeleton::AddFieldValue(fieldData, "SkeletonSeconds", skeletonSeconds);
  meshskeleton::AddFieldValue(fieldData, "TotalSeconds", total.GetSeconds());
  segmentationFigures.WriteCounts(fieldData);
  skeletonFigures.WriteFieldData(fieldData);
  skeleton->GetPointData()->SetActiveScalars("SegmentId");
  this->UpdateProgress(1.0);
  return 1;
}

int vtkMeshSkeleton::FillInputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  if (port == 1)
  {
    info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  }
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
  os << indent << "ProxyVertices: " << this->ProxyVertices << "\n";
  os << indent << "Repair: " << this->Repair << "\n";
  os << indent << "NumberOfFeaturePoints: " << this->NumberOfFeaturePoints << "\n";
  os << indent << "NumberOfBranches: " << this->NumberOfBranches << "\n";
  os << indent << "NumberOfSkeletonComponents: " << this->NumberOfSkeletonComponents << "\n";
  os << indent << "InsideFraction: " << this->InsideFraction << "\n";
  os << indent << "NumberOfRefinedBranches: " << this->NumberOfRefinedBranches << "\n";
  os << indent << "NumberOfRejectedRefinements: " << this->NumberOfRejectedRefinements << "\n";
}
