// SPDX-License-Identifier: BSD-3-Clause
// Tests of the MDS numerical core (LandmarkMDS and its steps, ProcrustesAlignment) without VTK.
// Prints the measured values; returns 0 when every check passes.
#include "DijkstraGeodesics.h"
#include "GeodesicSolver.h"
#include "LandmarkMDS.h"
#include "MeshEmbedding.h"
#include "MeshSkeletonTestUtilities.h"
#include "ProcrustesAlignment.h"
#include "Timer.h"
#include "TriangleMesh.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <functional>
#include <limits>
#include <memory>
#include <queue>
#include <random>
#include <string>
#include <thread>
#include <vector>

using namespace meshskeleton;
using meshskeleton::testing::IsContinuousIntegration;

namespace
{

/// Single-source Dijkstra on the edge graph, written into `distance` (N values).
void EdgeDijkstra(const TriangleMesh& mesh, int source, double* distance)
{
  const std::vector<double> row = ComputeDijkstraDistances(mesh, { source });
  std::copy(row.begin(), row.end(), distance);
}

/// Oracles over a mesh; the batched one runs the sources on two threads.
struct MeshOracle
{
  const TriangleMesh& Mesh;
  DistanceRowFunction Row() const
  {
    return [this](int source, double* row) { EdgeDijkstra(this->Mesh, source, row); };
  }
  DistanceRowsFunction Rows() const
  {
    return [this](const std::vector<int>& sources, Eigen::MatrixXd& rows)
    {
      const int count = this->Mesh.GetNumberOfVertices();
      rows.resize(static_cast<Eigen::Index>(sources.size()), count);
      auto work = [&](std::size_t first)
      {
        std::vector<double> row(count);
        for (std::size_t k = first; k < sources.size(); k += 2)
        {
          EdgeDijkstra(this->Mesh, sources[k], row.data());
          rows.row(static_cast<Eigen::Index>(k)) =
            Eigen::Map<Eigen::RowVectorXd>(row.data(), count);
        }
      };
      std::thread helper(work, 1);
      work(0);
      helper.join();
    };
  }
};

/**
 * A capsule (tube with hemispherical caps) of the given length and radius whose axis follows a
 * centerline that is straight, or bent by `bendAngle` over an arc of `bendLength` in its middle
 * (an elbow). Same connectivity for every pose, so vertex i corresponds across poses.
 */
TriangleMesh MakeCapsule(
  double length, double radius, int around, double bendAngle, double bendLength)
{
  // Profile: (axial coordinate, ring radius), from the first pole to the last.
  std::vector<std::pair<double, double>> profile;
  const double spacing = 2.0 * M_PI * radius / around;
  const int capRings = std::max(2, static_cast<int>(std::lround(0.5 * M_PI * radius / spacing)));
  for (int k = 1; k <= capRings; ++k)
  {
    const double phi = 0.5 * M_PI * k / capRings;
    profile.emplace_back(-radius * std::cos(phi), radius * std::sin(phi));
  }
  const int bodyRings = std::max(2, static_cast<int>(std::lround(length / spacing)));
  for (int k = 1; k < bodyRings; ++k)
  {
    profile.emplace_back(length * k / bodyRings, radius);
  }
  for (int k = capRings; k >= 1; --k)
  {
    const double phi = 0.5 * M_PI * k / capRings;
    profile.emplace_back(length + radius * std::cos(phi), radius * std::sin(phi));
  }

  // Centerline frame at axial coordinate a: straight before the bend, an arc in the x-y plane,
  // straight after it.
  const double bendStart = 0.5 * (length - bendLength);
  auto frame = [&](double a, Eigen::Vector3d& center, Eigen::Vector3d& tangent)
  {
    if (bendAngle == 0.0 || a <= bendStart)
    {
      center = Eigen::Vector3d(a, 0, 0);
      tangent = Eigen::Vector3d::UnitX();
      return;
    }
    const double bendRadius = bendLength / bendAngle;
    const double angle = bendAngle * std::min(1.0, (a - bendStart) / bendLength);
    center = Eigen::Vector3d(
      bendStart + bendRadius * std::sin(angle), bendRadius * (1.0 - std::cos(angle)), 0.0);
    tangent = Eigen::Vector3d(std::cos(angle), std::sin(angle), 0.0);
    if (a > bendStart + bendLength)
    {
      center += (a - bendStart - bendLength) * tangent;
    }
  };
  auto place = [&](double a, double ringRadius, double theta)
  {
    Eigen::Vector3d center, tangent;
    // Caps beyond the ends continue the end tangents.
    const double clamped = std::min(std::max(a, 0.0), length);
    frame(clamped, center, tangent);
    const Eigen::Vector3d normal(-tangent.y(), tangent.x(), 0.0);
    return Eigen::Vector3d(center + (a - clamped) * tangent +
      ringRadius * (std::cos(theta) * normal + std::sin(theta) * Eigen::Vector3d::UnitZ()));
  };

  std::vector<Eigen::Vector3d> points;
  std::vector<std::array<int, 3>> triangles;
  points.push_back(place(-radius, 0.0, 0.0));
  for (const auto& [a, ringRadius] : profile)
  {
    for (int j = 0; j < around; ++j)
    {
      points.push_back(place(a, ringRadius, 2.0 * M_PI * j / around));
    }
  }
  points.push_back(place(length + radius, 0.0, 0.0));
  const int rings = static_cast<int>(profile.size());
  const int lastPole = static_cast<int>(points.size()) - 1;
  auto ringVertex = [&](int ring, int j) { return 1 + ring * around + (j % around); };
  for (int j = 0; j < around; ++j)
  {
    triangles.push_back({ 0, ringVertex(0, j + 1), ringVertex(0, j) });
    triangles.push_back({ lastPole, ringVertex(rings - 1, j), ringVertex(rings - 1, j + 1) });
  }
  for (int ring = 0; ring + 1 < rings; ++ring)
  {
    for (int j = 0; j < around; ++j)
    {
      const int a = ringVertex(ring, j), b = ringVertex(ring, j + 1);
      const int c = ringVertex(ring + 1, j), d = ringVertex(ring + 1, j + 1);
      triangles.push_back({ a, b, d });
      triangles.push_back({ a, d, c });
    }
  }
  return TriangleMesh(std::move(points), std::move(triangles));
}

double Diagonal(const Eigen::MatrixX3d& points)
{
  return (points.colwise().maxCoeff() - points.colwise().minCoeff()).norm();
}

bool IsNonIncreasing(const std::vector<double>& history)
{
  for (std::size_t k = 1; k < history.size(); ++k)
  {
    if (history[k] > history[k - 1] * (1.0 + 1e-5) + 1e-12)
    {
      return false;
    }
  }
  return true;
}

void TestProcrustes(testing::Checker& check)
{
  std::printf("Procrustes on a rotated, reflected, translated copy\n");
  std::mt19937 generator(7);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  Eigen::MatrixX3d points(200, 3);
  for (Eigen::Index i = 0; i < points.rows(); ++i)
  {
    points.row(i) = Eigen::RowVector3d(uniform(generator), uniform(generator), uniform(generator));
  }
  const Eigen::Matrix3d rotation =
    Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  const Eigen::Matrix3d reflection = Eigen::Vector3d(1, 1, -1).asDiagonal();
  const Eigen::RowVector3d shift(3, -1, 2);
  const Eigen::MatrixX3d rigid = (points * rotation.transpose()).rowwise() + shift;
  const Eigen::MatrixX3d mirrored =
    (points * (rotation * reflection).transpose()).rowwise() + shift;
  const Eigen::MatrixX3d scaled = (2.5 * points * rotation.transpose()).rowwise() + shift;

  const double rigidRms = AlignProcrustes(points, rigid).RootMeanSquareDistance;
  const double mirroredRms = AlignProcrustes(points, mirrored).RootMeanSquareDistance;
  ProcrustesParameters noReflection;
  noReflection.AllowReflection = false;
  const double mirroredProperRms =
    AlignProcrustes(points, mirrored, noReflection).RootMeanSquareDistance;
  ProcrustesParameters scaling;
  scaling.AllowScaling = true;
  const ProcrustesResult scaledResult = AlignProcrustes(points, scaled, scaling);
  std::printf("  RMS rigid %.3g, reflected %.3g, reflected without reflection %.3g, scaled %.3g "
              "(scale %.6f)\n",
    rigidRms, mirroredRms, mirroredProperRms, scaledResult.RootMeanSquareDistance,
    scaledResult.Scale);
  check.True("rigid and reflected copies align exactly", rigidRms < 1e-12 && mirroredRms < 1e-12);
  check.True("a reflection is not undone when reflections are off", mirroredProperRms > 0.1);
  check.True("similarity alignment recovers scale 2.5",
    scaledResult.RootMeanSquareDistance < 1e-12 && std::abs(scaledResult.Scale - 2.5) < 1e-12);
}

/// `count` points uniform in the box [0, 3] x [0, 2] x [0, 1].
Eigen::MatrixX3d MakeRandomConfiguration(int count, unsigned seed)
{
  std::mt19937 generator(seed);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  Eigen::MatrixX3d points(count, 3);
  for (int i = 0; i < count; ++i)
  {
    points.row(i) =
      Eigen::RowVector3d(3.0 * uniform(generator), 2.0 * uniform(generator), uniform(generator));
  }
  return points;
}

void TestEuclideanRecovery(testing::Checker& check)
{
  std::printf("(1) Euclidean distances of a known 3-D configuration are reproduced\n");
  for (int count : { 1500, 20000 })
  {
    const Eigen::MatrixX3d truth = MakeRandomConfiguration(count, 11);
    DistanceRowFunction euclidean = [&](int source, double* row)
    {
      for (int i = 0; i < count; ++i)
      {
        row[i] = (truth.row(i) - truth.row(source)).norm();
      }
    };
    for (MDSMethod method : { MDSMethod::Landmark, MDSMethod::FullMatrix })
    {
      if (method == MDSMethod::FullMatrix && count > 3000)
      {
        continue;
      }
      LandmarkMDSParameters parameters;
      parameters.Method = method;
      parameters.NumberOfLandmarks = 32;
      const Timer timer;
      const LandmarkMDSResult result = ComputeLandmarkMDS(count, euclidean, {}, parameters);
      const double seconds = timer.GetSeconds();
      const double relativeRms =
        AlignProcrustes(result.Points, truth).RootMeanSquareDistance / Diagonal(truth);
      std::printf("  N=%d %s: RMS/diagonal %.3g, stress before %.3g after %.3g, %.3f s\n", count,
        method == MDSMethod::Landmark ? "landmark L=32" : "full matrix", relativeRms,
        result.NormalizedStressBefore, result.NormalizedStressAfter, seconds);
      check.True("embedding equals the configuration up to a rigid motion",
        result.Success && relativeRms < 1e-5);
    }
  }
}

Eigen::MatrixX3d MeshPoints(const TriangleMesh& mesh)
{
  Eigen::MatrixX3d points(mesh.GetNumberOfVertices(), 3);
  for (int i = 0; i < mesh.GetNumberOfVertices(); ++i)
  {
    points.row(i) = mesh.GetPoint(i).transpose();
  }
  return points;
}

/// Embeds two poses (same connectivity) and returns the Procrustes RMS between the embeddings
/// and between the inputs, both relative to the first pose's bounding-box diagonal.
void MeasurePose(const TriangleMesh& first, const TriangleMesh& second,
  const LandmarkMDSParameters& parameters, double& inputRms, double& embeddingRms)
{
  const MeshOracle firstOracle{ first }, secondOracle{ second };
  const int count = first.GetNumberOfVertices();
  const LandmarkMDSResult a =
    ComputeLandmarkMDS(count, firstOracle.Row(), firstOracle.Rows(), parameters);
  const LandmarkMDSResult b =
    ComputeLandmarkMDS(count, secondOracle.Row(), secondOracle.Rows(), parameters);
  const double diagonal = first.GetBoundingBoxDiagonal();
  inputRms =
    AlignProcrustes(MeshPoints(second), MeshPoints(first)).RootMeanSquareDistance / diagonal;
  embeddingRms = a.Success && b.Success
    ? AlignProcrustes(b.Points, a.Points).RootMeanSquareDistance / diagonal
    : std::numeric_limits<double>::infinity();
}

void TestPoseInvariance(testing::Checker& check)
{
  // Bending a tube is not an isometry: a geodesic crossing the joint on its inner side is
  // shorter by radius x angle, so the embedding of a bent tube stays slightly bent. The
  // pose residual therefore shrinks with the limb's radius / length; we report it for a thick
  // and a thin limb and require 2% for the thin (near-isometric) one.
  std::printf(
    "(2) straight vs bent capsule of length 10 (same connectivity, edge-graph Dijkstra)\n");
  struct Case
  {
    double Radius;
    int Around;
    double BendDegrees;
    bool Required;
    bool WithFullMatrix; // the reference path takes seconds (N rows), so only once
  };
  for (const Case& c : { Case{ 0.5, 24, 90.0, false, false }, Case{ 0.1, 12, 90.0, false, false },
         Case{ 0.05, 10, 90.0, true, false }, Case{ 0.1, 12, 45.0, true, true } })
  {
    const TriangleMesh straight = MakeCapsule(10.0, c.Radius, c.Around, 0.0, 0.0);
    const TriangleMesh bent =
      MakeCapsule(10.0, c.Radius, c.Around, c.BendDegrees * M_PI / 180.0, 2.0);
    for (MDSMethod method : { MDSMethod::Landmark, MDSMethod::FullMatrix })
    {
      if (method == MDSMethod::FullMatrix && !c.WithFullMatrix)
      {
        continue;
      }
      LandmarkMDSParameters parameters;
      parameters.Method = method;
      const Timer timer;
      double inputRms = 0.0, embeddingRms = 0.0;
      MeasurePose(straight, bent, parameters, inputRms, embeddingRms);
      std::printf(
        "  radius %.2f bend %3.0f deg N=%d %s: RMS/diagonal input %.4f -> MDS %.4f (%.2f s)\n",
        c.Radius, c.BendDegrees, straight.GetNumberOfVertices(),
        method == MDSMethod::Landmark ? "landmark L=64" : "full matrix  ", inputRms, embeddingRms,
        timer.GetSeconds());
      check.True("MDS removes most of the pose difference", embeddingRms < 0.6 * inputRms);
      if (c.Required)
      {
        check.True("pose RMS / diagonal <= 2% for a thin limb", embeddingRms <= 0.02);
      }
    }
  }
}

TriangleMesh ReadOff(const std::string& path)
{
  std::ifstream in(path);
  std::string header;
  int vertices = 0, faces = 0, edges = 0;
  if (!(in >> header >> vertices >> faces >> edges) || header != "OFF")
  {
    return {};
  }
  std::vector<Eigen::Vector3d> points(vertices);
  for (auto& point : points)
  {
    in >> point.x() >> point.y() >> point.z();
  }
  std::vector<std::array<int, 3>> triangles(faces);
  for (auto& triangle : triangles)
  {
    int corners = 0;
    in >> corners >> triangle[0] >> triangle[1] >> triangle[2];
  }
  return in ? TriangleMesh(std::move(points), std::move(triangles)) : TriangleMesh();
}

/// Same measurement on real near-isometric poses (TOSCA), when the data folder is present.
void TestToscaPoses(testing::Checker& check, const std::string& dataDirectory)
{
  std::printf("(2b) TOSCA pose pairs from %s (skipped when absent)\n", dataDirectory.c_str());
  for (const char* name : { "wolf", "centaur" })
  {
    const TriangleMesh first = ReadOff(dataDirectory + "/tosca/" + name + "0.off");
    const TriangleMesh second = ReadOff(dataDirectory + "/tosca/" + name + "1.off");
    if (first.GetNumberOfVertices() == 0 ||
      first.GetNumberOfVertices() != second.GetNumberOfVertices())
    {
      // The rest of the test still runs; under CI=true the missing data is a failure.
      std::printf("  %s: not found, skipped\n", name);
      check.True(
        "TOSCA poses are there (CI=true requires ../shared/data)", !IsContinuousIntegration());
      continue;
    }
    LandmarkMDSParameters parameters;
    parameters.Method = MDSMethod::Landmark;
    const Timer timer;
    double inputRms = 0.0, embeddingRms = 0.0;
    MeasurePose(first, second, parameters, inputRms, embeddingRms);
    std::printf("  %s N=%d landmark L=64: RMS/diagonal input %.4f -> MDS %.4f (%.2f s)\n", name,
      first.GetNumberOfVertices(), inputRms, embeddingRms, timer.GetSeconds());
    check.True("MDS reduces the pose difference", embeddingRms < inputRms);
  }
}

void TestLandmarkVersusFull(testing::Checker& check)
{
  std::printf("(3) landmark + refinement vs full matrix, stress over all pairs\n");
  const TriangleMesh mesh = MakeCapsule(6.0, 0.5, 20, 90.0 * M_PI / 180.0, 1.5);
  const MeshOracle oracle{ mesh };
  const int count = mesh.GetNumberOfVertices();
  LandmarkMDSParameters full;
  full.Method = MDSMethod::FullMatrix;
  Timer timer;
  const LandmarkMDSResult reference = ComputeLandmarkMDS(count, oracle.Row(), oracle.Rows(), full);
  const double fullSeconds = timer.GetSeconds();
  std::printf("  N=%d full: stress classical %.5f -> SMACOF %.5f, %.2f s\n", count,
    reference.NormalizedStressBefore, reference.NormalizedStressAfter, fullSeconds);
  check.True("full SMACOF stress never increases",
    reference.Success && IsNonIncreasing(reference.StressHistory));
  for (int landmarks : { 16, 32, 64 })
  {
    LandmarkMDSParameters parameters;
    parameters.Method = MDSMethod::Landmark;
    parameters.NumberOfLandmarks = landmarks;
    timer.Restart();
    const LandmarkMDSResult result =
      ComputeLandmarkMDS(count, oracle.Row(), oracle.Rows(), parameters);
    const double seconds = timer.GetSeconds();
    const double allPairs =
      ComputeNormalizedStress(result.Points, reference.LandmarkIds, reference.LandmarkDistances);
    const double ratio = allPairs / reference.NormalizedStressAfter;
    std::printf("  L=%d: landmark-row stress %.5f -> %.5f, all-pairs stress %.5f = %.3f x full, "
                "%.2f s\n",
      landmarks, result.NormalizedStressBefore, result.NormalizedStressAfter, allPairs, ratio,
      seconds);
    check.True(
      "bipartite stress never increases", result.Success && IsNonIncreasing(result.StressHistory));
    if (landmarks >= 32)
    {
      check.True("all-pairs stress within 10% of the full-matrix stress", ratio <= 1.10);
    }
  }
}

void TestDeterminismAndErrors(testing::Checker& check)
{
  std::printf("(4) determinism, thread independence, rounds, errors\n");
  const TriangleMesh mesh = MakeCapsule(10.0, 0.5, 24, 60.0 * M_PI / 180.0, 2.0);
  const MeshOracle oracle{ mesh };
  const int count = mesh.GetNumberOfVertices();
  LandmarkMDSParameters parameters;
  parameters.Method = MDSMethod::Landmark;
  const LandmarkMDSResult first =
    ComputeLandmarkMDS(count, oracle.Row(), oracle.Rows(), parameters);
  const LandmarkMDSResult second =
    ComputeLandmarkMDS(count, oracle.Row(), oracle.Rows(), parameters);
  const LandmarkMDSResult single =
    ComputeLandmarkMDS(count, oracle.Row(), oracle.Rows(), parameters, GetSerialParallelFor());
  parameters.RandomSeed = 99;
  const LandmarkMDSResult otherSeed =
    ComputeLandmarkMDS(count, oracle.Row(), oracle.Rows(), parameters);
  check.True("two runs give identical points and landmarks",
    first.Points == second.Points && first.LandmarkIds == second.LandmarkIds);
  check.True("1 thread and all threads give identical points", first.Points == single.Points);
  std::printf("  seed 0 vs seed 99: first landmarks %d vs %d, pose RMS/diagonal %.4f\n",
    first.LandmarkIds[0], otherSeed.LandmarkIds[0],
    AlignProcrustes(otherSeed.Points, first.Points).RootMeanSquareDistance /
      mesh.GetBoundingBoxDiagonal());

  parameters.RandomSeed = 0;
  parameters.LandmarksPerRound = 2;
  const LandmarkMDSResult rounds =
    ComputeLandmarkMDS(count, oracle.Row(), oracle.Rows(), parameters);
  std::printf("  2 landmarks per round: stress %.5f (1 per round: %.5f)\n",
    rounds.NormalizedStressAfter, first.NormalizedStressAfter);
  check.True("batched farthest-point rounds give a comparable embedding",
    rounds.Success && rounds.NormalizedStressAfter < 1.2 * first.NormalizedStressAfter);

  // Two copies of the capsule side by side: rows contain +infinity.
  std::vector<Eigen::Vector3d> points = mesh.GetPoints();
  std::vector<std::array<int, 3>> triangles = mesh.GetTriangles();
  for (int i = 0; i < count; ++i)
  {
    points.push_back(mesh.GetPoint(i) + Eigen::Vector3d(0, 0, 5));
  }
  for (const auto& t : mesh.GetTriangles())
  {
    triangles.push_back({ t[0] + count, t[1] + count, t[2] + count });
  }
  const TriangleMesh twoPieces(std::move(points), std::move(triangles));
  const MeshOracle twoOracle{ twoPieces };
  const LandmarkMDSResult disconnected =
    ComputeLandmarkMDS(twoPieces.GetNumberOfVertices(), twoOracle.Row(), {}, parameters);
  std::printf("  disconnected: \"%s\"\n", disconnected.Error.c_str());
  check.True(
    "infinite distances are rejected", !disconnected.Success && !disconnected.Error.empty());

  int calls = 0;
  const LandmarkMDSResult aborted = ComputeLandmarkMDS(count, oracle.Row(), {}, parameters, {},
    [&](double fraction) { return ++calls < 10 && fraction < 1.0; });
  check.True(
    "progress callback aborts", !aborted.Success && aborted.Error == "aborted" && calls == 10);
}

/// Work large enough to run in parallel gives the same bits whatever runs the vertex blocks:
/// the default std::thread runner, one thread, or uneven chunks taken in reverse order.
void TestParallelForIndependence(testing::Checker& check)
{
  std::printf("(6) results independent of the parallel-for\n");
  const ParallelFor reversedChunks = [](std::int64_t begin, std::int64_t end,
                                       const std::function<void(std::int64_t, std::int64_t)>& body)
  {
    for (std::int64_t last = end; last > begin; last -= 3)
    {
      body(std::max(begin, last - 3), last);
    }
  };
  for (const auto& [count, method] :
    { std::make_pair(20000, MDSMethod::Landmark), std::make_pair(2100, MDSMethod::FullMatrix) })
  {
    const Eigen::MatrixX3d truth = MakeRandomConfiguration(count, 3);
    // Not Euclidean (squared distances), so the refinement has work to do.
    // A copy: a structured binding cannot be captured before C++20 (clang refuses it).
    const int size = count;
    DistanceRowFunction distorted = [&truth, size](int source, double* row)
    {
      for (int i = 0; i < size; ++i)
      {
        row[i] = (truth.row(i) - truth.row(source)).squaredNorm();
      }
    };
    LandmarkMDSParameters parameters;
    parameters.Method = method;
    parameters.NumberOfLandmarks = 128;
    parameters.NumberOfIterations = 10;
    const LandmarkMDSResult threads = ComputeLandmarkMDS(count, distorted, {}, parameters);
    const LandmarkMDSResult serial =
      ComputeLandmarkMDS(count, distorted, {}, parameters, GetSerialParallelFor());
    const LandmarkMDSResult chunks =
      ComputeLandmarkMDS(count, distorted, {}, parameters, reversedChunks);
    std::printf("  N=%d %s: stress %.5f -> %.5f\n", count,
      method == MDSMethod::Landmark ? "landmark L=128" : "full matrix",
      threads.NormalizedStressBefore, threads.NormalizedStressAfter);
    check.True(
      "all threads, one thread and reversed uneven chunks give identical points and stresses",
      threads.Success && threads.Points == serial.Points && threads.Points == chunks.Points &&
        threads.StressHistory == serial.StressHistory &&
        threads.StressHistory == chunks.StressHistory);
  }
}

void TestEdgeGraphSampling(testing::Checker& check)
{
  std::printf("(5) farthest-point landmarks on the edge graph, rows in one batch\n");
  const TriangleMesh mesh = MakeCapsule(10.0, 0.5, 24, 60.0 * M_PI / 180.0, 2.0);
  const int count = mesh.GetNumberOfVertices();
  const std::vector<int> landmarks = SampleLandmarksOnEdgeGraph(mesh, 32, 5u);
  // Brute force: landmark k is the vertex farthest (lowest index among equals) from landmarks
  // 0..k-1 by full single-source Dijkstra rows.
  std::vector<double> nearest(count, std::numeric_limits<double>::infinity());
  bool farthestOrder = landmarks.size() == 32 &&
    landmarks[0] == static_cast<int>(std::mt19937(5u)() % static_cast<std::uint32_t>(count));
  for (std::size_t k = 0; k < landmarks.size() && farthestOrder; ++k)
  {
    if (k > 0)
    {
      const int expected =
        static_cast<int>(std::max_element(nearest.begin(), nearest.end()) - nearest.begin());
      // Equal distances up to rounding may pick another vertex at the same distance.
      farthestOrder = landmarks[k] == expected ||
        std::abs(nearest[landmarks[k]] - nearest[expected]) <= 1e-6 * nearest[expected];
    }
    const std::vector<double> row = ComputeDijkstraDistances(mesh, { landmarks[k] });
    for (int i = 0; i < count; ++i)
    {
      nearest[i] = std::min(nearest[i], row[i]);
    }
  }
  check.True(
    "edge-graph landmarks follow farthest-point order of full Dijkstra rows", farthestOrder);

  const std::unique_ptr<GeodesicSolver> solver =
    CreateGeodesicSolver(GeodesicMethod::Dijkstra, mesh);
  LandmarkMDSParameters parameters;
  parameters.Method = MDSMethod::Landmark;
  parameters.Sampling = LandmarkSampling::Rows;
  const LandmarkMDSResult rows = ComputeMeshEmbedding(*solver, mesh, parameters);
  parameters.Sampling = LandmarkSampling::EdgeGraph;
  const LandmarkMDSResult graph = ComputeMeshEmbedding(*solver, mesh, parameters);
  const LandmarkMDSResult again = ComputeMeshEmbedding(*solver, mesh, parameters);
  const LandmarkMDSResult single =
    ComputeMeshEmbedding(*solver, mesh, parameters, GetSerialParallelFor());
  std::printf("  stress on the rows: rows sampling %.5f, edge-graph sampling %.5f; embeddings "
              "differ by %.4f of the diagonal\n",
    rows.NormalizedStressAfter, graph.NormalizedStressAfter,
    AlignProcrustes(graph.Points, rows.Points).RootMeanSquareDistance /
      mesh.GetBoundingBoxDiagonal());
  check.True("the embedding uses the edge-graph landmarks",
    graph.Success && graph.LandmarkIds == SampleLandmarksOnEdgeGraph(mesh, 64, 0u));
  check.True("edge-graph sampling is deterministic and independent of the threads",
    graph.Points == again.Points && graph.Points == single.Points);
  check.True("edge-graph landmarks embed as well as landmarks sampled on the rows",
    graph.NormalizedStressAfter < 1.2 * rows.NormalizedStressAfter);
}

} // namespace

// Optional argument: the shared data folder (default ../shared/data, as seen from the repository).
int main(int argc, char** argv)
{
  testing::Checker check("TestMDSCore");
  TestProcrustes(check);
  TestEuclideanRecovery(check);
  TestPoseInvariance(check);
  TestToscaPoses(check, argc > 1 ? argv[1] : "../shared/data");
  TestLandmarkVersusFull(check);
  TestDeterminismAndErrors(check);
  TestEdgeGraphSampling(check);
  TestParallelForIndependence(check);
  return check.Result();
}
