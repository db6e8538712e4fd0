// SPDX-License-Identifier: BSD-3-Clause
// vtkMDSEmbedding: pose invariance on a straight and a bent needle with the same connectivity,
// the output's arrays and cells, stress, determinism, orientation, components and errors.
#include "FilterTestUtilities.h"
#include "MeshSkeletonTestUtilities.h"
#include "ProcrustesAlignment.h"
#include "vtkAppendPolyData.h"
#include "vtkCallbackCommand.h"
#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkErrorMessageObserver.h"
#include "vtkExecutive.h"
#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkIntArray.h"
#include "vtkMDSEmbedding.h"
#include "vtkMeshPreparation.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"
#include "vtkSphereSource.h"
#include "vtkTransform.h"
#include "vtkTransformPolyDataFilter.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace
{

constexpr double Pi = 3.14159265358979323846;

Eigen::MatrixX3d GetPoints(vtkPolyData* mesh)
{
  Eigen::MatrixX3d points(mesh->GetNumberOfPoints(), 3);
  for (vtkIdType i = 0; i < mesh->GetNumberOfPoints(); ++i)
  {
    double point[3];
    mesh->GetPoint(i, point);
    points.row(i) << point[0], point[1], point[2];
  }
  return points;
}

double Diagonal(const Eigen::MatrixX3d& points)
{
  return (points.colwise().maxCoeff() - points.colwise().minCoeff()).norm();
}

double RmsAfterAlignment(const Eigen::MatrixX3d& moving, const Eigen::MatrixX3d& fixed)
{
  return meshskeleton::AlignProcrustes(moving, fixed).RootMeanSquareDistance;
}

/**
 * A needle along z (ellipsoid of radii Radius, Radius, 2) and the same mesh bent by 90 degrees at
 * a joint in its middle: the center line c(s) keeps its length (unit speed, turning by
 * theta(s) = pi/2 smoothstep((s + 0.5) / 1)) and a point at offset x in the bending plane goes to
 * c(z) + x n(z). The map stretches the outside of the joint and compresses the inside by up to
 * Radius times the curvature, so the thinner the needle, the closer to an isometry.
 */
constexpr double Radius = 0.03;
constexpr double HalfLength = 2.0;

double JointAngle(double s)
{
  const double t = std::min(1.0, std::max(0.0, s + 0.5));
  return 0.5 * Pi * t * t * (3.0 - 2.0 * t);
}

vtkSmartPointer<vtkPolyData> BendNeedle(vtkPolyData* straight)
{
  // Center line by the trapezoidal rule on a fine grid, interpolated linearly.
  constexpr int Steps = 8000;
  std::vector<double> cx(Steps + 1, 0.0), cz(Steps + 1, 0.0);
  const double ds = 2.0 * HalfLength / Steps;
  for (int k = 1; k <= Steps; ++k)
  {
    const double s0 = -HalfLength + (k - 1) * ds, s1 = s0 + ds;
    cx[k] = cx[k - 1] + 0.5 * ds * (std::sin(JointAngle(s0)) + std::sin(JointAngle(s1)));
    cz[k] = cz[k - 1] + 0.5 * ds * (std::cos(JointAngle(s0)) + std::cos(JointAngle(s1)));
  }
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(straight->GetNumberOfPoints());
  for (vtkIdType i = 0; i < straight->GetNumberOfPoints(); ++i)
  {
    double p[3];
    straight->GetPoint(i, p);
    const double u = std::min(double(Steps), std::max(0.0, (p[2] + HalfLength) / ds));
    const int k = std::min(Steps - 1, static_cast<int>(u));
    const double f = u - k;
    const double theta = JointAngle(p[2]);
    const double x = (1 - f) * cx[k] + f * cx[k + 1] + p[0] * std::cos(theta);
    const double z = (1 - f) * cz[k] + f * cz[k + 1] - p[0] * std::sin(theta);
    points->SetPoint(i, x, p[1], z);
  }
  auto bent = vtkSmartPointer<vtkPolyData>::New();
  bent->DeepCopy(straight);
  bent->SetPoints(points);
  return bent;
}

vtkSmartPointer<vtkPolyData> Embed(vtkPolyData* mesh, int method = vtkMDSEmbedding::HEAT,
  int sampling = vtkMDSEmbedding::ROW_SAMPLING, vtkIdType heatMaximumVertices = 200000)
{
  vtkNew<vtkMDSEmbedding> embedding;
  embedding->SetInputData(mesh);
  embedding->SetGeodesicMethod(method);
  embedding->SetLandmarkSampling(sampling);
  embedding->SetHeatMaximumVertices(heatMaximumVertices);
  embedding->Update();
  auto output = vtkSmartPointer<vtkPolyData>::New();
  output->ShallowCopy(embedding->GetOutput());
  return output;
}

bool SameCells(vtkCellArray* a, vtkCellArray* b)
{
  if (a->GetNumberOfCells() != b->GetNumberOfCells() ||
    a->GetNumberOfConnectivityIds() != b->GetNumberOfConnectivityIds())
  {
    return false;
  }
  for (vtkIdType i = 0; i < a->GetNumberOfConnectivityIds(); ++i)
  {
    if (a->GetConnectivityArray()->GetTuple1(i) != b->GetConnectivityArray()->GetTuple1(i))
    {
      return false;
    }
  }
  return true;
}

double LargestDifference(vtkPolyData* a, vtkPolyData* b)
{
  return (GetPoints(a) - GetPoints(b)).cwiseAbs().maxCoeff();
}

} // namespace

int TestMDSEmbedding(int, char*[])
{
  meshskeleton::testing::Checker check("TestMDSEmbedding");

  vtkNew<vtkSphereSource> sphere;
  sphere->SetThetaResolution(24);
  sphere->SetPhiResolution(160);
  sphere->SetRadius(1.0);
  vtkNew<vtkTransform> scale;
  scale->Scale(Radius, Radius, HalfLength);
  vtkNew<vtkTransformPolyDataFilter> needle;
  needle->SetInputConnection(sphere->GetOutputPort());
  needle->SetTransform(scale);
  vtkNew<vtkMeshPreparation> preparation;
  preparation->SetInputConnection(needle->GetOutputPort());
  preparation->Update();
  vtkNew<vtkPolyData> straight;
  straight->DeepCopy(preparation->GetOutput());
  // Data that must pass through.
  vtkNew<vtkIntArray> pointMarker;
  pointMarker->SetName("PointMarker");
  pointMarker->SetNumberOfValues(straight->GetNumberOfPoints());
  for (vtkIdType i = 0; i < straight->GetNumberOfPoints(); ++i)
  {
    pointMarker->SetValue(i, static_cast<int>(3 * i + 1));
  }
  straight->GetPointData()->AddArray(pointMarker);
  vtkNew<vtkIntArray> cellMarker;
  cellMarker->SetName("CellMarker");
  cellMarker->SetNumberOfValues(straight->GetNumberOfCells());
  for (vtkIdType i = 0; i < straight->GetNumberOfCells(); ++i)
  {
    cellMarker->SetValue(i, static_cast<int>(7 * i));
  }
  straight->GetCellData()->AddArray(cellMarker);
  vtkSmartPointer<vtkPolyData> bent = BendNeedle(straight);

  // (a) Pose invariance. Measured (3,794 vertices, heat, defaults): the inputs differ by 13.7% of
  // the diagonal after the best rigid alignment, the embeddings by 1.28% (1.08-1.28% for seeds
  // 0-7; 1.40% with the reworked heat solver); the bend is not an exact isometry (the joint's
  // inside is shorter by Radius * pi/2 = 1.2% of the length), which sets that floor (200
  // iterations and 128 landmarks do not lower it). Tolerance 2%, about 1.5 times the measure;
  // the embeddings must also be 5 times closer than the inputs.
  const Eigen::MatrixX3d straightPoints = GetPoints(straight);
  const Eigen::MatrixX3d bentPoints = GetPoints(bent);
  const double diagonal = Diagonal(straightPoints);
  vtkSmartPointer<vtkPolyData> straightEmbedding = Embed(straight);
  vtkSmartPointer<vtkPolyData> bentEmbedding = Embed(bent);
  const double inputRms = RmsAfterAlignment(bentPoints, straightPoints) / diagonal;
  const double embeddingRms =
    RmsAfterAlignment(GetPoints(bentEmbedding), GetPoints(straightEmbedding)) / diagonal;
  std::cout << "needle: " << straight->GetNumberOfPoints() << " vertices; RMS / diagonal after "
            << "Procrustes: inputs " << inputRms << ", embeddings " << embeddingRms << "\n";
  check.True("the bent needle is a different pose", inputRms > 0.1, std::to_string(inputRms));
  check.True("embeddings of the two poses agree within 2% of the diagonal", embeddingRms <= 0.02,
    std::to_string(embeddingRms));
  check.True("embeddings 5 times closer than the poses", embeddingRms * 5.0 < inputRms);
  // Sanity of the scale: a straight needle embeds as itself (geodesic ~ Euclidean lengths).
  const double selfRms = RmsAfterAlignment(GetPoints(straightEmbedding), straightPoints) / diagonal;
  check.True("the straight needle embeds as itself (1%)", selfRms < 0.01, std::to_string(selfRms));

  // (b) Same cells, original coordinates, data passed, field data.
  for (vtkPolyData* embedded : { straightEmbedding.Get(), bentEmbedding.Get() })
  {
    vtkPolyData* input = embedded == straightEmbedding ? straight.Get() : bent.Get();
    const std::string name = embedded == straightEmbedding ? "straight: " : "bent: ";
    check.Equal(
      name + "same number of points", embedded->GetNumberOfPoints(), input->GetNumberOfPoints());
    check.True(name + "same triangles", SameCells(embedded->GetPolys(), input->GetPolys()));
    vtkDataArray* originalCoordinates = embedded->GetPointData()->GetArray("OriginalCoordinates");
    check.True(name + "OriginalCoordinates: double, 3 components",
      originalCoordinates && originalCoordinates->GetDataType() == VTK_DOUBLE &&
        originalCoordinates->GetNumberOfComponents() == 3 &&
        originalCoordinates->GetNumberOfTuples() == input->GetNumberOfPoints());
    if (originalCoordinates)
    {
      double largest = 0.0;
      for (vtkIdType i = 0; i < input->GetNumberOfPoints(); ++i)
      {
        double p[3], q[3];
        input->GetPoint(i, p);
        originalCoordinates->GetTuple(i, q);
        for (int k = 0; k < 3; ++k)
        {
          largest = std::max(largest, std::abs(p[k] - q[k]));
        }
      }
      check.True(
        name + "OriginalCoordinates = input points", largest == 0.0, std::to_string(largest));
    }
    check.True(name + "points moved", LargestDifference(embedded, input) > 0.1 * Radius);
    check.True(name + "point and cell data passed",
      embedded->GetPointData()->GetArray("PointMarker") &&
        embedded->GetCellData()->GetArray("CellMarker") &&
        embedded->GetPointData()->GetArray("PointMarker")->GetTuple1(10) == 31);
    vtkFieldData* field = embedded->GetFieldData();
    vtkDataArray* stress = field->GetArray("NormalizedStress");
    vtkIdTypeArray* landmarks = vtkIdTypeArray::SafeDownCast(field->GetArray("LandmarkIds"));
    vtkDataArray* seconds = field->GetArray("MDSSeconds");
    check.True(name + "field data NormalizedStress (2), LandmarkIds (64), MDSSeconds",
      stress && stress->GetNumberOfTuples() == 2 && landmarks &&
        landmarks->GetNumberOfTuples() == 64 && seconds && seconds->GetTuple1(0) > 0.0);
    // (c) Refinement lowers the stress.
    if (stress)
    {
      const double before = stress->GetTuple1(0), after = stress->GetTuple1(1);
      std::cout << name << "normalized stress " << before << " -> " << after << ", "
                << (seconds ? seconds->GetTuple1(0) : 0.0) << " s\n";
      check.True(name + "stress after <= before, both finite and positive",
        std::isfinite(before) && after > 0.0 && after <= before,
        std::to_string(before) + " -> " + std::to_string(after));
    }
    // Orientation: triangles keep their outward normals.
    check.True(name + "orientation kept (signed volumes agree)",
      (meshskeleton::testing::SignedVolume(embedded) > 0.0) ==
        (meshskeleton::testing::SignedVolume(input) > 0.0));
    // Aligned to the input: the embedding lies where the input does.
    check.True(name + "aligned to the input (centroids within 1% of the diagonal)",
      (GetPoints(embedded).colwise().mean() - GetPoints(input).colwise().mean()).norm() <
        0.01 * diagonal);
  }

  // (d) Determinism: the same run twice, and on one thread.
  {
    vtkSmartPointer<vtkPolyData> again = Embed(bent);
    check.True("two runs give the same points", LargestDifference(again, bentEmbedding) == 0.0);
    vtkSMPTools::Initialize(1);
    vtkSmartPointer<vtkPolyData> serial = Embed(bent);
    vtkSMPTools::Initialize(0);
    check.True("one thread gives the same points", LargestDifference(serial, bentEmbedding) == 0.0,
      std::to_string(LargestDifference(serial, bentEmbedding)));
  }

  // (e) Landmarks sampled on the edge graph (rows then computed at once): as pose invariant,
  // deterministic, and other landmarks than those sampled on the heat rows.
  {
    const int edgeGraph = vtkMDSEmbedding::EDGE_GRAPH_SAMPLING;
    vtkSmartPointer<vtkPolyData> straightGraph = Embed(straight, vtkMDSEmbedding::HEAT, edgeGraph);
    vtkSmartPointer<vtkPolyData> bentGraph = Embed(bent, vtkMDSEmbedding::HEAT, edgeGraph);
    const double rms = RmsAfterAlignment(GetPoints(bentGraph), GetPoints(straightGraph)) / diagonal;
    std::cout << "edge-graph sampling: embeddings RMS / diagonal " << rms << "\n";
    check.True("edge-graph sampling: pose invariant within 2%", rms <= 0.02, std::to_string(rms));
    vtkSMPTools::Initialize(1);
    vtkSmartPointer<vtkPolyData> serial = Embed(bent, vtkMDSEmbedding::HEAT, edgeGraph);
    vtkSMPTools::Initialize(0);
    check.True("edge-graph sampling: one thread gives the same points",
      LargestDifference(serial, bentGraph) == 0.0);
    vtkDataArray* graphIds = bentGraph->GetFieldData()->GetArray("LandmarkIds");
    vtkDataArray* rowIds = bentEmbedding->GetFieldData()->GetArray("LandmarkIds");
    check.True("edge-graph sampling: 64 landmarks, the first one the seed's",
      graphIds && rowIds && graphIds->GetNumberOfTuples() == 64 &&
        graphIds->GetTuple1(0) == rowIds->GetTuple1(0));
  }

  // (f) Above HeatMaximumVertices, HEAT is replaced by LargeMeshGeodesicMethod (Dijkstra).
  {
    const vtkIdType below = straight->GetNumberOfPoints() - 1;
    const double difference =
      LargestDifference(Embed(bent, vtkMDSEmbedding::HEAT, vtkMDSEmbedding::ROW_SAMPLING, below),
        Embed(bent, vtkMDSEmbedding::DIJKSTRA));
    check.True("a component above HeatMaximumVertices is embedded by Dijkstra rows",
      difference == 0.0, std::to_string(difference));
    vtkNew<vtkMDSEmbedding> marching;
    marching->SetInputData(bent);
    marching->SetHeatMaximumVertices(below);
    marching->SetLargeMeshGeodesicMethod(vtkMDSEmbedding::FASTMARCHING);
    marching->Update();
    const double marchingDifference =
      LargestDifference(marching->GetOutput(), Embed(bent, vtkMDSEmbedding::FASTMARCHING));
    check.True("LargeMeshGeodesicMethod FASTMARCHING gives the fast-marching embedding",
      marchingDifference == 0.0, std::to_string(marchingDifference));
  }

  // Dijkstra's edge metric is coarser but must still straighten the needle.
  {
    const double rms = RmsAfterAlignment(GetPoints(Embed(bent, vtkMDSEmbedding::DIJKSTRA)),
                         GetPoints(Embed(straight, vtkMDSEmbedding::DIJKSTRA))) /
      diagonal;
    std::cout << "Dijkstra: embeddings RMS / diagonal " << rms << "\n";
    check.True("Dijkstra: pose invariant within 4%", rms < 0.04, std::to_string(rms));
  }

  // Small meshes take the full-matrix path, with every method; progress events.
  {
    vtkNew<vtkSphereSource> small;
    small->SetThetaResolution(12);
    small->SetPhiResolution(12);
    for (int method : { vtkMDSEmbedding::DIJKSTRA, vtkMDSEmbedding::HEAT, vtkMDSEmbedding::EXACT })
    {
      const std::string name = "small sphere, method " + std::to_string(method) + ": ";
      vtkNew<vtkMDSEmbedding> embedding;
      embedding->SetInputConnection(small->GetOutputPort());
      embedding->SetGeodesicMethod(method);
      std::vector<double> progress;
      vtkNew<vtkCallbackCommand> onProgress;
      onProgress->SetClientData(&progress);
      onProgress->SetCallback(
        [](vtkObject*, unsigned long, void* clientData, void* callData) {
          static_cast<std::vector<double>*>(clientData)->push_back(*static_cast<double*>(callData));
        });
      embedding->AddObserver(vtkCommand::ProgressEvent, onProgress);
      embedding->Update();
      vtkPolyData* output = embedding->GetOutput();
      check.Equal(name + "full matrix, every vertex a row",
        output->GetFieldData()->GetArray("LandmarkIds")->GetNumberOfTuples(),
        output->GetNumberOfPoints());
      // Radius 0.5: SMACOF shrinks it a little (no exact 3-D embedding of a sphere's geodesic
      // metric), Dijkstra's longer distances make it larger (0.64 measured).
      const Eigen::MatrixX3d points = GetPoints(output);
      const double meanRadius =
        (points.rowwise() - points.colwise().mean()).rowwise().norm().mean();
      check.True(name + "embedding radius about the sphere's 0.5 (0.45..0.7)",
        meanRadius > 0.45 && meanRadius < 0.7, std::to_string(meanRadius));
      check.True(name + "progress increases to 1",
        progress.size() > 3 && std::is_sorted(progress.begin(), progress.end()) &&
          progress.back() == 1.0,
        std::to_string(progress.size()) + " events");
    }
  }

  // Two components: each embedded on its own, the first exactly as when alone.
  {
    vtkNew<vtkTransform> shift;
    shift->Translate(2, 0, 0);
    vtkNew<vtkTransformPolyDataFilter> shifted;
    shifted->SetInputData(straight);
    shifted->SetTransform(shift);
    vtkNew<vtkAppendPolyData> both;
    both->AddInputData(straight);
    both->AddInputConnection(shifted->GetOutputPort());
    vtkNew<vtkMDSEmbedding> embedding;
    embedding->SetInputConnection(both->GetOutputPort());
    embedding->Update();
    vtkPolyData* output = embedding->GetOutput();
    check.Equal("two needles: two components", embedding->GetNumberOfEmbeddedComponents(), 2);
    const vtkIdType n = straight->GetNumberOfPoints();
    const Eigen::MatrixX3d points = GetPoints(output);
    const double first = (points.topRows(n) - GetPoints(straightEmbedding)).cwiseAbs().maxCoeff();
    // The shifted copy alone, not the first embedding shifted: on this rotationally symmetric
    // needle, rounding decides between equally far landmark candidates.
    shifted->Update();
    vtkSmartPointer<vtkPolyData> shiftedEmbedding = Embed(shifted->GetOutput());
    const double second =
      (points.bottomRows(n) - GetPoints(shiftedEmbedding)).cwiseAbs().maxCoeff();
    check.True("two needles: each as when alone, in its place", first == 0.0 && second == 0.0,
      std::to_string(first) + ", " + std::to_string(second));
    check.Equal("two needles: 2 x 64 landmarks",
      output->GetFieldData()->GetArray("LandmarkIds")->GetNumberOfTuples(), 128);
    embedding->AlignToInputOff();
    embedding->Update();
    const Eigen::MatrixX3d apart = GetPoints(embedding->GetOutput());
    check.True("two needles, not aligned: side by side along x",
      apart.topRows(n).col(0).maxCoeff() < apart.bottomRows(n).col(0).minCoeff());
  }

  // Abort from a progress observer: an empty output, no error, and the next update runs again.
  {
    vtkNew<vtkMDSEmbedding> embedding;
    embedding->SetInputData(bent);
    vtkNew<vtkCallbackCommand> abortHalfWay;
    abortHalfWay->SetCallback(
      [](vtkObject* caller, unsigned long, void*, void* callData)
      {
        if (*static_cast<double*>(callData) > 0.3)
        {
          static_cast<vtkAlgorithm*>(caller)->SetAbortExecute(1);
        }
      });
    const unsigned long tag = embedding->AddObserver(vtkCommand::ProgressEvent, abortHalfWay);
    vtkNew<vtkErrorMessageObserver> errors;
    embedding->AddObserver(vtkCommand::ErrorEvent, errors);
    embedding->Update();
    check.True("abort: empty output, no error",
      embedding->GetOutput()->GetNumberOfPoints() == 0 && !errors->HasError());
    embedding->RemoveObserver(tag);
    embedding->SetAbortExecute(0); // VTK 9.2 leaves resetting the flag to the caller
    embedding->Modified();
    embedding->Update();
    check.True("after an abort, the next update embeds",
      embedding->GetOutput()->GetNumberOfPoints() == bent->GetNumberOfPoints() &&
        LargestDifference(embedding->GetOutput(), bentEmbedding) == 0.0);
  }

  // (e) Errors, not garbage.
  {
    auto expectError = [&check](
                         vtkPolyData* input, const std::string& what, const std::string& expected)
    {
      vtkNew<vtkMDSEmbedding> embedding;
      embedding->SetInputData(input);
      const std::string error = meshskeleton::testing::UpdateAndCollectError(embedding);
      check.True(what, error.find(expected) != std::string::npos, error);
    };
    expectError(meshskeleton::testing::MakeUnitSquareQuad(), "quads refused", "vtkMeshPreparation");
    vtkNew<vtkPolyData> empty;
    expectError(empty, "empty input refused", "no points");
    vtkNew<vtkPolyData> nan;
    nan->DeepCopy(straight);
    nan->GetPoints()->SetPoint(5, std::nan(""), 0, 0);
    expectError(nan, "NaN coordinate refused", "NaN");
  }
  return check.Result();
}
