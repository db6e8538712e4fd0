// SPDX-License-Identifier: BSD-3-Clause
#include "vtkMDSEmbedding.h"

#include "ComponentDriver.h"
#include "DataArrays.h"
#include "FilterDefaults.h"
#include "GeodesicSolver.h"
#include "LandmarkMDS.h"
#include "MeshConversion.h"
#include "MeshEmbedding.h"
#include "MultiSourceGeodesics.h"
#include "ParameterMapping.h"
#include "ProcrustesAlignment.h"
#include "SMPParallelFor.h"
#include "SegmentationStage.h"
#include "Timer.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <numeric>
#include <sstream>
#include <utility>

vtkStandardNewMacro(vtkMDSEmbedding);

namespace
{

/// Volume enclosed by the triangles (sum of the signed volumes of the tetrahedra from the centroid
/// of `points`; positive for a closed surface oriented outwards), and the sum of their absolute
/// values.
std::pair<double, double> SignedVolume(
  const Eigen::MatrixX3d& points, const meshskeleton::TriangleMesh& mesh)
{
  const Eigen::RowVector3d center = points.colwise().mean();
  double volume = 0.0, absoluteVolume = 0.0;
  for (const std::array<int, 3>& triangle : mesh.GetTriangles())
  {
    const Eigen::Vector3d a = (points.row(triangle[0]) - center).transpose();
    const Eigen::Vector3d b = (points.row(triangle[1]) - center).transpose();
    const Eigen::Vector3d c = (points.row(triangle[2]) - center).transpose();
    const double tetrahedron = a.dot(b.cross(c));
    volume += tetrahedron;
    absoluteVolume += std::abs(tetrahedron);
  }
  return { volume / 6.0, absoluteVolume / 6.0 };
}

double BoundingBoxDiagonal(const Eigen::MatrixX3d& points)
{
  return (points.colwise().maxCoeff() - points.colwise().minCoeff()).norm();
}

} // namespace

vtkMDSEmbedding::vtkMDSEmbedding()
  : vtkMeshSkeletonAlgorithm(
      meshskeleton::ToGeodesicMethodSetting(meshskeleton::SegmentationStageParameters().Geodesic))
  , HeatAccuracyTolerance(meshskeleton::SegmentationStageParameters().HeatAccuracyTolerance)
  , AlignToInput(meshskeleton::FilterDefaults().AlignEmbeddingToInput)
{
  const meshskeleton::FilterDefaults defaults;
  meshskeleton::SetEmbeddingSettings(this, defaults.Embedding);
  meshskeleton::SetLargeMeshSettings(this, defaults.LargeMesh);
}

vtkMDSEmbedding::~vtkMDSEmbedding() = default;

int vtkMDSEmbedding::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  const meshskeleton::Timer timer;
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0], 0);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  this->NormalizedStressBefore = 0.0;
  this->NormalizedStressAfter = 0.0;
  this->NumberOfEmbeddedComponents = 0;

  meshskeleton::TriangleMesh mesh;
  std::string error;
  if (!meshskeleton::ConvertToTriangleMesh(input, mesh, error))
  {
    vtkErrorMacro(<< error);
    return 0;
  }
  const int numberOfVertices = mesh.GetNumberOfVertices();
  Eigen::MatrixX3d original(numberOfVertices, 3);
  for (int vertex = 0; vertex < numberOfVertices; ++vertex)
  {
    const Eigen::Vector3d& point = mesh.GetPoint(vertex);
    if (!point.allFinite())
    {
      vtkErrorMacro(<< "Point " << vertex << " has a NaN or infinite coordinate.");
      return 0;
    }
    original.row(vertex) = point.transpose();
  }
  meshskeleton::ComponentDriver driver(this, mesh);
  const int numberOfComponents = driver.GetNumberOfComponents();

  meshskeleton::LandmarkMDSParameters parameters;
  meshskeleton::CopyEmbeddingSettings(this, parameters);
  const meshskeleton::LargeMeshGeodesics largeMesh = meshskeleton::GetLargeMeshSettings(this);
  const meshskeleton::ParallelFor parallelFor = meshskeleton::MakeSMPParallelFor();

  // Points used by no triangle keep their coordinates.
  Eigen::MatrixX3d embedding = original;
  std::vector<Eigen::MatrixX3d> componentPoints(numberOfComponents);
  std::vector<vtkIdType> landmarkIds;
  double stressBefore = 0.0, stressAfter = 0.0, squaredSum = 0.0;
  auto embed = [&](const meshskeleton::ComponentDriver::Component& component, std::string& failure)
  {
    const meshskeleton::TriangleMesh& part = component.Mesh;
    const std::vector<int>& vertices = component.Vertices;
    const int count = static_cast<int>(vertices.size());

    // Heat's set-up grows faster than the mesh: large components take another method.
    const meshskeleton::GeodesicMethod method =
      largeMesh.Choose(meshskeleton::ToGeodesicMethod(this->GeodesicMethod), count);
    std::unique_ptr<meshskeleton::GeodesicSolver> solver =
      meshskeleton::CreateGeodesicSolver(method, part);
    if (!solver || !solver->IsValid())
    {
      failure = "The geodesic solver could not be set up: " +
        (solver ? solver->GetError() : std::string("method not available"));
      return false;
    }
    const meshskeleton::HeatAccuracyCheck check = meshskeleton::CheckHeatAccuracy(
      *solver, part, parameters.RandomSeed, this->HeatAccuracyTolerance);
    if (!check.Warning.empty())
    {
      driver.Warn(check.Warning);
    }
    // The solver's set-up counts as the first tenth of the component's share.
    constexpr double SetupShare = 0.1;
    if (!component.Progress(SetupShare))
    {
      return false; // aborted
    }

    const meshskeleton::LandmarkMDSResult result = meshskeleton::ComputeMeshEmbedding(*solver, part,
      parameters, parallelFor, meshskeleton::MakeSubProgress(component.Progress, SetupShare, 1.0),
      [this]() { return this->GetAbortExecute() != 0; });
    if (!result.Success)
    {
      failure =
        "The MDS embedding (" + std::to_string(count) + " vertices) failed: " + result.Error;
      return false;
    }

    // Orientation, then placement.
    Eigen::MatrixX3d points = result.Points;
    Eigen::MatrixX3d inputPoints(count, 3);
    for (int k = 0; k < count; ++k)
    {
      inputPoints.row(k) = original.row(vertices[k]);
    }
    const std::pair<double, double> inputVolume = SignedVolume(inputPoints, part);
    const std::pair<double, double> embeddedVolume = SignedVolume(points, part);
    // The sign of the volume means something when the tetrahedra mostly agree: not for an open
    // surface, an inconsistently oriented one, or a flat embedding.
    constexpr double Agreement = 0.1;
    const bool oriented = std::abs(inputVolume.first) > Agreement * inputVolume.second &&
      std::abs(embeddedVolume.first) > Agreement * embeddedVolume.second;
    if (oriented && (inputVolume.first > 0.0) != (embeddedVolume.first > 0.0))
    {
      points.col(0) = -points.col(0);
    }
    if (this->AlignToInput)
    {
      meshskeleton::ProcrustesParameters alignment;
      alignment.AllowReflection = !oriented;
      points = meshskeleton::AlignProcrustes(points, inputPoints, alignment).AlignedPoints;
    }
    else
    {
      points.rowwise() -= points.colwise().mean();
    }
    componentPoints[component.Index] = std::move(points);

    const double weight = result.LandmarkDistances.cast<double>().squaredNorm();
    stressBefore += result.NormalizedStressBefore * weight;
    stressAfter += result.NormalizedStressAfter * weight;
    squaredSum += weight;
    for (int id : result.LandmarkIds)
    {
      landmarkIds.push_back(vertices[id]);
    }
    return true;
  };
  if (!driver.Run(embed, { output }))
  {
    return driver.GetRequestDataResult();
  }

  // Side by side along +x when not aligned to the input.
  double gap = 0.0;
  for (const Eigen::MatrixX3d& points : componentPoints)
  {
    gap = std::max(gap, 0.1 * BoundingBoxDiagonal(points));
  }
  double nextX = 0.0;
  for (int component = 0; component < numberOfComponents; ++component)
  {
    Eigen::MatrixX3d& points = componentPoints[component];
    if (!this->AlignToInput && numberOfComponents > 1)
    {
      const Eigen::RowVector3d low = points.colwise().minCoeff();
      const Eigen::RowVector3d high = points.colwise().maxCoeff();
      Eigen::RowVector3d shift = -0.5 * (low + high);
      shift(0) = nextX - low(0);
      points.rowwise() += shift;
      nextX += high(0) - low(0) + gap;
    }
    const std::vector<int>& vertices = driver.GetComponents().Vertices[component];
    for (std::size_t k = 0; k < vertices.size(); ++k)
    {
      embedding.row(vertices[k]) = points.row(static_cast<Eigen::Index>(k));
    }
  }

  if (squaredSum > 0.0)
  {
    this->NormalizedStressBefore = stressBefore / squaredSum;
    this->NormalizedStressAfter = stressAfter / squaredSum;
  }
  this->NumberOfEmbeddedComponents = numberOfComponents;

  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(numberOfVertices);
  vtkNew<vtkDoubleArray> originalCoordinates;
  originalCoordinates->SetName("OriginalCoordinates");
  originalCoordinates->SetNumberOfComponents(3);
  originalCoordinates->SetNumberOfTuples(numberOfVertices);
  for (int vertex = 0; vertex < numberOfVertices; ++vertex)
  {
    const double embedded[3] = { embedding(vertex, 0), embedding(vertex, 1), embedding(vertex, 2) };
    points->SetPoint(vertex, embedded);
    // Read from the input, not from the core's copy, so that float inputs are kept exactly.
    originalCoordinates->SetTuple(vertex, input->GetPoint(vertex));
  }
  vtkNew<vtkIdTypeArray> landmarks;
  landmarks->SetName("LandmarkIds");
  landmarks->SetNumberOfValues(static_cast<vtkIdType>(landmarkIds.size()));
  std::copy(landmarkIds.begin(), landmarkIds.end(), landmarks->GetPointer(0));

  output->ShallowCopy(input);
  output->SetPoints(points);
  output->GetPointData()->AddArray(originalCoordinates);
  output->GetFieldData()->AddArray(landmarks);
  meshskeleton::AddFieldValues(output->GetFieldData(), "NormalizedStress",
    { this->NormalizedStressBefore, this->NormalizedStressAfter });
  meshskeleton::AddFieldValues(output->GetFieldData(), "MDSSeconds", { timer.GetSeconds() });
  this->UpdateProgress(1.0);
  return 1;
}

void vtkMDSEmbedding::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "NumberOfLandmarks: " << this->NumberOfLandmarks << "\n";
  os << indent << "NumberOfStressIterations: " << this->NumberOfStressIterations << "\n";
  os << indent << "RandomSeed: " << this->RandomSeed << "\n";
  os << indent << "FullMatrixMaximumVertices: " << this->FullMatrixMaximumVertices << "\n";
  os << indent << "LandmarksPerRound: " << this->LandmarksPerRound << "\n";
  os << indent << "HeatMaximumVertices: " << this->HeatMaximumVertices << "\n";
  os << indent << "LargeMeshGeodesicMethod: " << this->LargeMeshGeodesicMethod << "\n";
  os << indent << "HeatAccuracyTolerance: " << this->HeatAccuracyTolerance << "\n";
  os << indent << "LandmarkSampling: " << this->LandmarkSampling << "\n";
  os << indent << "AlignToInput: " << (this->AlignToInput ? "on" : "off") << "\n";
  os << indent << "NormalizedStress: " << this->NormalizedStressBefore << " before, "
     << this->NormalizedStressAfter << " after\n";
  os << indent << "NumberOfEmbeddedComponents: " << this->NumberOfEmbeddedComponents << "\n";
}
