// SPDX-License-Identifier: BSD-3-Clause
#include "vtkNodeRingSkeleton.h"

#include "DataArrays.h"
#include "MeshComponents.h"
#include "MeshConversion.h"
#include "ParameterMapping.h"
#include "SegmentationArrays.h"
#include "SkeletonFigures.h"
#include "SkeletonPolylines.h"
#include "SkeletonStage.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"

#include <algorithm>
#include <chrono>
#include <limits>

vtkStandardNewMacro(vtkNodeRingSkeleton);

namespace
{

/// The values of a one-component point array as ints; empty when the array is missing.
std::vector<int> ReadIntArray(vtkPolyData* mesh, const char* name)
{
  vtkDataArray* array = mesh->GetPointData()->GetArray(name);
  std::vector<int> values;
  if (array && array->GetNumberOfComponents() == 1 &&
    array->GetNumberOfTuples() == mesh->GetNumberOfPoints())
  {
    values.resize(static_cast<std::size_t>(array->GetNumberOfTuples()));
    for (vtkIdType i = 0; i < array->GetNumberOfTuples(); ++i)
    {
      values[static_cast<std::size_t>(i)] = static_cast<int>(array->GetComponent(i, 0));
    }
  }
  return values;
}

} // namespace

int vtkNodeRingSkeleton::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  const auto start = std::chrono::steady_clock::now();
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0], 0);
  vtkPolyData* skeleton = vtkPolyData::GetData(outputVector, 0);
  this->NumberOfBranches = this->NumberOfSkeletonComponents = 0;
  this->InsideFraction = 0.0;

  meshskeleton::TriangleMesh mesh;
  std::string error;
  if (!meshskeleton::ConvertToTriangleMesh(input, mesh, error))
  {
    vtkErrorMacro(<< error);
    return 0;
  }
  const std::vector<int> segmentIds = ReadIntArray(input, "SegmentId");
  const std::vector<int> featureFlags = ReadIntArray(input, "FeaturePoint");
  const std::vector<int> connectingRing = ReadIntArray(input, "ConnectingRing");
  if (segmentIds.empty() || featureFlags.empty())
  {
    vtkErrorMacro(<< "The input needs the point arrays SegmentId and FeaturePoint (one value per "
                     "point), as vtkProminentSegmentation writes them.");
    return 0;
  }
  vtkDataArray* geodesicSum = input->GetPointData()->GetArray("GeodesicSum");
  if (geodesicSum && geodesicSum->GetNumberOfTuples() != input->GetNumberOfPoints())
  {
    geodesicSum = nullptr;
  }

  meshskeleton::SkeletonStageParameters parameters;
  meshskeleton::CopySkeletonSettings(this, parameters);

  const int numberOfVertices = mesh.GetNumberOfVertices();
  const meshskeleton::MeshComponents components = meshskeleton::FindMeshComponents(mesh);
  const int numberOfComponents = static_cast<int>(components.Vertices.size());
  meshskeleton::SkeletonFiguresAccumulator figures;
  double verticesDone = 0.0;
  std::vector<int> localIndex;
  for (int component = 0; component < numberOfComponents; ++component)
  {
    const std::vector<int>& vertices = components.Vertices[component];
    const int count = static_cast<int>(vertices.size());
    const std::string prefix =
      numberOfComponents > 1 ? "Component " + std::to_string(component) + ": " : std::string();

    // The component's branch ids offset..offset+k become 1..k for the core, and back on output.
    int lowest = std::numeric_limits<int>::max(), highest = 0;
    bool hasCore = false;
    for (int vertex : vertices)
    {
      hasCore = hasCore || segmentIds[vertex] == 0;
      if (segmentIds[vertex] > 0)
      {
        lowest = std::min(lowest, segmentIds[vertex]);
        highest = std::max(highest, segmentIds[vertex]);
      }
    }
    if (!hasCore || count < 4)
    {
      vtkWarningMacro(<< prefix << "no core vertex (SegmentId 0): no skeleton.");
      verticesDone += count;
      continue;
    }
    const int offset = highest > 0 ? lowest - 1 : 0;
    meshskeleton::ProminentSegmentationResult segmentation;
    segmentation.NumberOfBranches = highest > 0 ? highest - offset : 0;
    segmentation.SegmentIds.resize(count);
    segmentation.ConnectingRing.assign(count, 0);
    segmentation.FeaturePointIds.assign(segmentation.NumberOfBranches, -1);
    std::vector<double> bestSum(segmentation.NumberOfBranches, 0.0);
    auto local = [offset](int id) { return id > 0 ? id - offset : id; };
    for (int k = 0; k < count; ++k)
    {
      const int vertex = vertices[k];
      const int segment = local(segmentIds[vertex]);
      segmentation.SegmentIds[k] = segment;
      if (!connectingRing.empty() && connectingRing[vertex] > 0)
      {
        segmentation.ConnectingRing[k] = local(connectingRing[vertex]);
      }
      if (featureFlags[vertex] != 0 && segment > 0)
      {
        const double sum = geodesicSum ? geodesicSum->GetComponent(vertex, 0) : 0.0;
        int& chosen = segmentation.FeaturePointIds[segment - 1];
        if (chosen < 0 || sum > bestSum[segment - 1])
        {
          chosen = k;
          bestSum[segment - 1] = sum;
        }
      }
    }
    const bool whole = numberOfComponents == 1 && count == numberOfVertices;
    const meshskeleton::TriangleMesh part =
      whole ? mesh : meshskeleton::ExtractMeshComponent(mesh, components, component, localIndex);
    if (connectingRing.empty())
    {
      for (int branch = 1; branch <= segmentation.NumberOfBranches; ++branch)
      {
        for (int k : meshskeleton::ComputeBranchLoopVertices(part, segmentation.SegmentIds, branch))
        {
          segmentation.ConnectingRing[k] = branch;
        }
      }
    }

    // S_MDS, when the segmentation left it (vtkProminentSegmentation, vtkMeshSkeleton port 1).
    const Eigen::MatrixX3d embedding = meshskeleton::ReadEmbeddedCoordinates(input, vertices);
    const meshskeleton::SkeletonStageResult result = meshskeleton::ComputeSkeletonStage(
      part, segmentation, parameters,
      [&](double fraction)
      {
        this->UpdateProgress((verticesDone + fraction * count) / numberOfVertices);
        return !this->GetAbortExecute();
      },
      embedding.rows() == count ? &embedding : nullptr);
    verticesDone += count;
    if (this->GetAbortExecute())
    {
      skeleton->Initialize();
      return 1; // Aborted: an empty output.
    }
    if (!result.Success)
    {
      vtkErrorMacro(<< prefix << result.Error);
      return 0;
    }
    for (const std::string& warning : result.Warnings)
    {
      vtkWarningMacro(<< prefix << warning);
    }
    meshskeleton::AppendSkeletonTree(result.Tree, offset, component, skeleton);
    this->NumberOfBranches += static_cast<int>(result.Branches.size());
    ++this->NumberOfSkeletonComponents;
    figures.Add(result);
  }
  this->InsideFraction = figures.GetInsideFraction();

  vtkFieldData* fieldData = skeleton->GetFieldData();
  meshskeleton::AddFieldValue(fieldData, "SkeletonSeconds",
    std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  meshskeleton::AddFieldValue(fieldData, "NumberOfBranches", this->NumberOfBranches);
  figures.WriteFieldData(fieldData);
  skeleton->GetPointData()->SetActiveScalars("SegmentId");
  this->UpdateProgress(1.0);
  return 1;
}

void vtkNodeRingSkeleton::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "NumberOfNodeRings: " << this->NumberOfNodeRings << "\n";
  os << indent << "NodeRingMethod: " << this->NodeRingMethod << "\n";
  os << indent << "RingsFromMainTip: " << this->RingsFromMainTip << "\n";
  os << indent << "RoundCoreAxisRatio: " << this->RoundCoreAxisRatio << "\n";
  os << indent << "KeepInside: " << this->KeepInside << "\n";
  os << indent << "GeodesicMethod: " << this->GeodesicMethod << "\n";
  os << indent << "NumberOfBranches: " << this->NumberOfBranches << "\n";
  os << indent << "NumberOfSkeletonComponents: " << this->NumberOfSkeletonComponents << "\n";
  os << indent << "InsideFraction: " << this->InsideFraction << "\n";
}
