// SPDX-License-Identifier: BSD-3-Clause
// Time of the segmentation stage (ComputeProminentSegmentation: geodesic sums, feature points,
// mirrored core, branches, rings) after MDS, on synthetic articulated shapes of 3k and 100k
// vertices (Testing/Support/ArticulatedShapes). Targets: <= 0.05 s at 3k, <= 2 s at 100k.
//
// The geodesic rows (heat method) and the embedding (ComputeLandmarkMDS, 64 landmarks) are
// computed first and timed separately; the segmentation is then run three times and the best
// time is reported with its per-step split, the feature and branch counts. Then the optional
// boundary refinement (RefineSegmentationBoundaries, BoundaryRefinement.h) runs three times on
// copies of that segmentation: its best time, the refined and rejected branches and the total
// ring length before and after.
//
// Usage: BenchmarkSegmentation [N ...]   (default 3000 100000)
#include "ArticulatedShapes.h"
#include "BoundaryRefinement.h"
#include "GeodesicSolver.h"
#include "LandmarkMDS.h"
#include "MultiSourceGeodesics.h"
#include "ProminentSegmentation.h"
#include "TriangleMesh.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>
#include <vtkPolyData.h>

using namespace meshskeleton;

namespace
{

using Clock = std::chrono::steady_clock;

double Seconds(Clock::time_point start)
{
  return std::chrono::duration<double>(Clock::now() - start).count();
}

void Run(int targetVertices, int numberOfLimbs, synthetic::LimbPose pose, double angle)
{
  auto start = Clock::now();
  const synthetic::ArticulatedShape shape = synthetic::MakeArticulatedShape(
    synthetic::MakeStarParameters(numberOfLimbs, pose, angle, targetVertices));
  if (!shape.Success)
  {
    std::printf("shape failed: %s\n", shape.Error.c_str());
    return;
  }
  const TriangleMesh mesh = synthetic::ToTriangleMesh(shape.PolyData);
  const double shapeSeconds = Seconds(start);
  const int count = mesh.GetNumberOfVertices();

  start = Clock::now();
  const auto solver = CreateGeodesicSolver(GeodesicMethod::Heat, mesh);
  LandmarkMDSParameters parameters;
  parameters.LandmarksPerRound = 2;
  const LandmarkMDSResult mds = ComputeLandmarkMDS(
    count,
    [&](int source, double* row)
    {
      const std::vector<double> distances = solver->Compute({ source });
      std::copy(distances.begin(), distances.end(), row);
    },
    [&](const std::vector<int>& sources, Eigen::MatrixXd& rows)
    { rows = ComputeSourceDistanceMatrix(*solver, sources); },
    parameters);
  const double mdsSeconds = Seconds(start);
  if (!mds.Success)
  {
    std::printf("MDS failed: %s\n", mds.Error.c_str());
    return;
  }

  double best = 1e300;
  ProminentSegmentationResult result;
  for (int repeat = 0; repeat < 3; ++repeat)
  {
    start = Clock::now();
    ProminentSegmentationResult run =
      ComputeProminentSegmentation(mesh, mds.Points, mds.LandmarkDistances, solver.get());
    const double seconds = Seconds(start);
    if (seconds < best)
    {
      best = seconds;
      result = std::move(run);
    }
  }
  const double target = count <= 10000 ? 0.05 : 2.0;
  std::printf("%7d vertices, %d limbs (%s %g deg): shape %.2f s, heat+MDS %.2f s | segmentation "
              "%.4f s (sums+features %.4f, core %.4f, branches %.4f) target %.2f s %s | "
              "%zu feature points, %d branches, %zu discarded, %d core candidates\n",
    count, numberOfLimbs, pose == synthetic::LimbPose::Straight ? "straight" : "bent", angle,
    shapeSeconds, mdsSeconds, best, result.FeatureSeconds, result.CoreSeconds, result.BranchSeconds,
    target, best <= target ? "met" : "MISSED", result.FeaturePointIds.size(),
    result.NumberOfBranches, result.DiscardedFeaturePointIds.size(), result.NumberOfCoreCandidates);

  double bestRefinement = 1e300;
  BoundaryRefinementResult refinement;
  for (int repeat = 0; repeat < 3; ++repeat)
  {
    ProminentSegmentationResult copy = result;
    BoundaryRefinementResult run = RefineSegmentationBoundaries(mesh, copy);
    if (run.Success && run.Seconds < bestRefinement)
    {
      bestRefinement = run.Seconds;
      refinement = std::move(run);
    }
  }
  double before = 0.0;
  double after = 0.0;
  for (std::size_t b = 0; b < refinement.RingLengthsBefore.size(); ++b)
  {
    before += refinement.RingLengthsBefore[b];
    after += refinement.RingLengthsAfter[b];
  }
  std::printf("%7d vertices: boundary refinement %.4f s (%.0f%% of the segmentation), %d refined, "
              "%d rejected, total ring length %.3f -> %.3f\n",
    count, bestRefinement, 100.0 * bestRefinement / best, refinement.NumberOfRefinedBranches,
    refinement.NumberOfRejectedBranches, before, after);
}

} // namespace

int main(int argc, char* argv[])
{
  std::vector<int> sizes;
  for (int i = 1; i < argc; ++i)
  {
    sizes.push_back(std::atoi(argv[i]));
  }
  if (sizes.empty())
  {
    sizes = { 3000, 100000 };
  }
  for (int size : sizes)
  {
    Run(size, 5, synthetic::LimbPose::Straight, 0.0);
    Run(size, 8, synthetic::LimbPose::Joint, 60.0);
  }
  return 0;
}
