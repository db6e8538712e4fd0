// SPDX-License-Identifier: BSD-3-Clause
#include "vtkNodeRingSkeleton.h"

#include "ComponentDriver.h"
#include "DataArrays.h"
#include "MeshConversion.h"
#include "ParameterMapping.h"
#include "SMPParallelFor.h"
#include "SegmentationArrays.h"
#include "SkeletonFigures.h"
#include "SkeletonPolylines.h"
#include "SkeletonStage.h"
#include "Timer.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"

#include <algorithm>
#include <limits>

vtkStandardNewMacro(vtkNodeRingSkeleton);

vtkNodeRingSkeleton::vtkNodeRingSkeleton()
  : vtkMeshSkeletonAlgorithm(meshskeleton::ToGeodesicMethodSetting(
      meshskeleton::SkeletonStageParameters().NodeRings.Geodesic))
{
  meshskeleton::SetSkeletonSettings(this, meshskeleton::SkeletonStageParameters());
}

vtkNodeRingSkeleton::~vtkNodeRingSkeleton() = default;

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

/// The segmentation arrays of the input (vtkProminentSegmentation's port 0), read per component.
struct InputSegmentation
{
  explicit InputSegmentation(vtkPolyData* input)
    : SegmentIds(ReadIntArray(input, "SegmentId"))
    , FeatureFlags(ReadIntArray(input, "FeaturePoint"))
    , ConnectingRing(ReadIntArray(input, "ConnectingRing"))
    , GeodesicSum(input->GetPointData()->GetArray("GeodesicSum"))
  {
    if (this->GeodesicSum && this->GeodesicSum->GetNumberOfTuples() != input->GetNumberOfPoints())
    {
      this->GeodesicSum = nullptr;
    }
  }

  /// The segmentation of the component of `vertices` (`mesh`, local indices) as the skeleton
  /// stage reads it: SegmentIds, ConnectingRing (recomputed when the input has none),
  /// FeaturePointIds (PF_i: the feature point of largest geodesic sum of each branch) and
  /// NumberOfBranches. The component's branch ids offset+1..offset+k become 1..k (`offset`, for
  /// the way back). False when the component has no core vertex.
  bool Read(const std::vector<int>& vertices, const meshskeleton::TriangleMesh& mesh,
    meshskeleton::ProminentSegmentationResult& segmentation, int& offset) const;

  const std::vector<int> SegmentIds;
  const std::vector<int> FeatureFlags;
  const std::vector<int> ConnectingRing;
  vtkDataArray* GeodesicSum;
};

bool InputSegmentation::Read(const std::vector<int>& vertices,
  const meshskeleton::TriangleMesh& mesh, meshskeleton::ProminentSegmentationResult& segmentation,
  int& offset) const
{
  const int count = static_cast<int>(vertices.size());
  int lowest = std::numeric_limits<int>::max(), highest = 0;
  bool hasCore = false;
  for (int vertex : vertices)
  {
    hasCore = hasCore || this->SegmentIds[vertex] == 0;
    if (this->SegmentIds[vertex] > 0)
    {
      lowest = std::min(lowest, this->SegmentIds[vertex]);
      highest = std::max(highest, this->SegmentIds[vertex]);
    }
  }
  if (!hasCore)
  {
    return false;
  }
  offset = highest > 0 ? lowest - 1 : 0;
  segmentation.NumberOfBranches = highest > 0 ? highest - offset : 0;
  segmentation.SegmentIds.resize(count);
  segmentation.ConnectingRing.assign(count, 0);
  segmentation.FeaturePointIds.assign(segmentation.NumberOfBranches, -1);
  std::vector<double> bestSum(segmentation.NumberOfBranches, 0.0);
  auto local = [offset](int id) { return id > 0 ? id - offset : id; };
  for (int k = 0; k < count; ++k)
  {
    const int vertex = vertices[k];
    const int segment = local(this->SegmentIds[vertex]);
    segmentation.SegmentIds[k] = segment;
    if (!this->ConnectingRing.empty() && this->ConnectingRing[vertex] > 0)
    {
      segmentation.ConnectingRing[k] = local(this->ConnectingRing[vertex]);
    }
    if (this->FeatureFlags[vertex] != 0 && segment > 0)
    {
      const double sum = this->GeodesicSum ? this->GeodesicSum->GetComponent(vertex, 0) : 0.0;
      int& chosen = segmentation.FeaturePointIds[segment - 1];
      if (chosen < 0 || sum > bestSum[segment - 1])
      {
        chosen = k;
        bestSum[segment - 1] = sum;
      }
    }
  }
  if (this->ConnectingRing.empty())
  {
    for (int branch = 1; branch <= segmentation.NumberOfBranches; ++branch)
    {
      for (int k : meshskeleton::ComputeBranchLoopVertices(mesh, segmentation.SegmentIds, branch))
      {
        segmentation.ConnectingRing[k] = branch;
      }
    }
  }
  return true;
}

} // namespace

int vtkNodeRingSkeleton::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  const meshskeleton::Timer timer;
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
  const InputSegmentation segmentationArrays(input);
  if (segmentationArrays.SegmentIds.empty() || segmentationArrays.FeatureFlags.empty())
  {
    vtkErrorMacro(<< "The input needs the point arrays SegmentId and FeaturePoint (one value per "
                     "point), as vtkProminentSegmentation writes them.");
    return 0;
  }

  meshskeleton::SkeletonStageParameters parameters;
  meshskeleton::CopySkeletonSettings(this, parameters);

  meshskeleton::SkeletonFiguresAccumulator figures;
  meshskeleton::ComponentDriver driver(this, mesh);
  auto skeletonize =
    [&](const meshskeleton::ComponentDriver::Component& component, std::string& failure)
  {
    const std::vector<int>& vertices = component.Vertices;
    const int count = static_cast<int>(vertices.size());

    int offset = 0;
    meshskeleton::ProminentSegmentationResult segmentation;
    if (count < 4 || !segmentationArrays.Read(vertices, component.Mesh, segmentation, offset))
    {
      driver.Warn("no core vertex (SegmentId 0): no skeleton.");
      return true;
    }

    // S_MDS, when the segmentation left it (vtkProminentSegmentation, vtkMeshSkeleton port 1).
    const Eigen::MatrixX3d embedding = meshskeleton::ReadEmbeddedCoordinates(input, vertices);
    const meshskeleton::SkeletonStageResult result = meshskeleton::ComputeSkeletonStage(
      component.Mesh, segmentation, parameters, component.Progress,
      embedding.rows() == count ? &embedding : nullptr, meshskeleton::MakeSMPParallelFor());
    if (!result.Success)
    {
      failure = result.Error;
      return false;
    }
    for (const std::string& warning : result.Warnings)
    {
      driver.Warn(warning);
    }
    meshskeleton::AppendSkeletonTree(result.Tree, offset, component.Index, skeleton);
    this->NumberOfBranches += static_cast<int>(result.Branches.size());
    ++this->NumberOfSkeletonComponents;
    figures.Add(result);
    return true;
  };
  if (!driver.Run(skeletonize, { skeleton }))
  {
    return driver.GetRequestDataResult();
  }
  this->InsideFraction = figures.GetInsideFraction();

  vtkFieldData* fieldData = skeleton->GetFieldData();
  meshskeleton::AddFieldValue(fieldData, "SkeletonSeconds", timer.GetSeconds());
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
  os << indent << "NumberOfBranches: " << this->NumberOfBranches << "\n";
  os << indent << "NumberOfSkeletonComponents: " << this->NumberOfSkeletonComponents << "\n";
  os << indent << "InsideFraction: " << this->InsideFraction << "\n";
}
