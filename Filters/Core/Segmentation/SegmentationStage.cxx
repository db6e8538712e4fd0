// SPDX-License-Identifier: BSD-3-Clause
#include "SegmentationStage.h"

#include "Infinity.h"
#include "MeshEmbedding.h"
#include "Timer.h"
#include "TriangleMesh.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

namespace meshskeleton
{

namespace
{

/// The progress shares of the three steps: solver, embedding (or rows), segmentation.
constexpr double SolverShare = 1.0 / 7.0;
constexpr double EmbeddingShare = 5.0 / 7.0;

SegmentationStageResult& Fail(SegmentationStageResult& result, const std::string& error)
{
  result.Success = false;
  result.Error = error;
  result.Solver.reset();
  return result;
}

/// Heat's accuracy check of `result`'s solver into `result`; its seconds count in the geodesics'.
void CheckSolver(const TriangleMesh& mesh, const SegmentationStageParameters& parameters,
  SegmentationStageResult& result)
{
  const Timer timer;
  result.HeatCheck = CheckHeatAccuracy(
    *result.Solver, mesh, parameters.MDS.RandomSeed, parameters.HeatAccuracyTolerance);
  result.GeodesicSeconds += timer.GetSeconds();
}

/// Sets up the solver of `parameters` on `mesh` into `result`, and checks it unless `check` is
/// false; false (with Error) on failure.
bool SetUpSolver(const TriangleMesh& mesh, const SegmentationStageParameters& parameters,
  SegmentationStageResult& result, bool check = true)
{
  const Timer timer;
  result.Solver = CreateGeodesicSolver(parameters.Geodesic, mesh, parameters.GeodesicParameters);
  if (!result.Solver || !result.Solver->IsValid())
  {
    Fail(result,
      "The geodesic solver could not be set up: " +
        (result.Solver ? result.Solver->GetError() : std::string("method not available")));
    return false;
  }
  result.GeodesicSeconds = timer.GetSeconds();
  if (check)
  {
    CheckSolver(mesh, parameters, result);
  }
  return true;
}

/// Runs the segmentation on the embedding and rows of `result`; false (with Error) on failure.
bool Segment(const TriangleMesh& mesh, const Eigen::MatrixXf& landmarkDistances,
  const SegmentationStageParameters& parameters, SegmentationStageResult& result)
{
  const Timer timer;
  result.Segmentation = ComputeProminentSegmentation(
    mesh, result.Embedding, landmarkDistances, result.Solver.get(), parameters.Segmentation);
  if (!result.Segmentation.Success)
  {
    Fail(result, "The segmentation failed: " + result.Segmentation.Error);
    return false;
  }
  if (parameters.RefineBoundaries)
  {
    // Jagged rings of the mirror hull -> minimum cuts along the creases (BoundaryRefinement.h).
    result.Refinement =
      RefineSegmentationBoundaries(mesh, result.Segmentation, parameters.Refinement);
    if (!result.Refinement.Success)
    {
      Fail(result, "The boundary refinement failed: " + result.Refinement.Error);
      return false;
    }
    result.RefinementSeconds = result.Refinement.Seconds;
  }
  result.SegmentationSeconds = timer.GetSeconds();
  return true;
}

} // namespace

SegmentationStageResult ComputeSegmentationStage(const TriangleMesh& mesh,
  const SegmentationStageParameters& parameters, const ParallelFor& parallelFor,
  const ProgressFunction& progress)
{
  SegmentationStageResult result;
  bool stopped = false;
  auto report = [&](double fraction)
  {
    stopped = stopped || (progress && !progress(fraction));
    return !stopped;
  };

  // Geodesics (section 3): one solver for every later distance.
  if (!SetUpSolver(mesh, parameters, result, false))
  {
    return result;
  }
  if (!report(SolverShare))
  {
    return std::move(Fail(result, "aborted"));
  }

  // S -> S_MDS (section 4). Heat's accuracy check (a fast-marching solve beside a heat solve)
  // only gives a warning: it runs beside the landmark rows, which are computed one after the
  // other on one core.
  const Timer timer;
  LandmarkMDSResult embedding;
  RunConcurrently({ [&]()
                    {
                      embedding = ComputeMeshEmbedding(
                        *result.Solver, mesh, parameters.MDS, parallelFor,
                        [&](double fraction)
                        { return report(SolverShare + EmbeddingShare * fraction); },
                        [&]() { return stopped; });
                    },
                    [&]() { CheckSolver(mesh, parameters, result); } },
    parallelFor);
  if (stopped)
  {
    return std::move(Fail(result, "aborted"));
  }
  if (!embedding.Success)
  {
    return std::move(Fail(result, "The MDS embedding failed: " + embedding.Error));
  }
  result.Embedding = embedding.Points;
  result.LandmarkIds = embedding.LandmarkIds;
  result.NormalizedStressBefore = embedding.NormalizedStressBefore;
  result.NormalizedStressAfter = embedding.NormalizedStressAfter;
  result.MDSSeconds = timer.GetSeconds();

  // Core S_0 and branches S_i (sections 4 and 5.1); the landmark rows give the geodesic sums.
  if (!Segment(mesh, embedding.LandmarkDistances, parameters, result))
  {
    return result;
  }
  if (!report(1.0))
  {
    return std::move(Fail(result, "aborted"));
  }
  result.Success = true;
  return result;
}

SegmentationStageResult ComputeSegmentationFromEmbedding(const TriangleMesh& mesh,
  const Eigen::MatrixX3d& embedding, const std::vector<int>& landmarkIds,
  const SegmentationStageParameters& parameters, const ParallelFor& parallelFor,
  const ProgressFunction& progress)
{
  SegmentationStageResult result;
  const int numberOfVertices = mesh.GetNumberOfVertices();
  if (embedding.rows() != numberOfVertices || !embedding.allFinite())
  {
    return std::move(Fail(result,
      "The embedding must have one finite point per mesh vertex (" +
        std::to_string(embedding.rows()) + " rows for " + std::to_string(numberOfVertices) +
        " vertices)."));
  }
  for (int id : landmarkIds)
  {
    if (id < 0 || id >= numberOfVertices)
    {
      return std::move(Fail(result, "Landmark id " + std::to_string(id) + " is out of range."));
    }
  }
  if (!SetUpSolver(mesh, parameters, result))
  {
    return result;
  }
  if (progress && !progress(SolverShare))
  {
    return std::move(Fail(result, "aborted"));
  }
  result.Embedding = embedding;

  // The landmark rows, recomputed on the original coordinates.
  const Timer timer;
  Eigen::MatrixXf rows;
  if (!landmarkIds.empty())
  {
    result.LandmarkIds = landmarkIds;
    const DistanceMatrix distances =
      ComputeSourceDistanceMatrix(*result.Solver, landmarkIds, parallelFor);
    rows = distances.cast<float>();
  }
  else
  {
    // Farthest-point sampling, one row at a time.
    const int count = std::max(1, std::min(parameters.MDS.NumberOfLandmarks, numberOfVertices));
    std::mt19937 generator(parameters.MDS.RandomSeed);
    int next = static_cast<int>(generator() % static_cast<std::uint32_t>(numberOfVertices));
    std::vector<double> nearest(numberOfVertices, Infinity);
    rows.resize(count, numberOfVertices);
    for (int row = 0; row < count; ++row)
    {
      result.LandmarkIds.push_back(next);
      const std::vector<double> distances = result.Solver->Compute({ next });
      int farthest = next;
      for (int vertex = 0; vertex < numberOfVertices; ++vertex)
      {
        rows(row, vertex) = static_cast<float>(distances[vertex]);
        nearest[vertex] = std::min(nearest[vertex], distances[vertex]);
        if (std::isfinite(nearest[vertex]) && nearest[vertex] > nearest[farthest])
        {
          farthest = vertex;
        }
      }
      if (progress && !progress(SolverShare + EmbeddingShare * (row + 1) / count))
      {
        return std::move(Fail(result, "aborted"));
      }
      if (farthest == next || nearest[farthest] <= 0.0)
      {
        rows.conservativeResize(row + 1, numberOfVertices);
        break;
      }
      next = farthest;
    }
  }
  result.MDSSeconds = timer.GetSeconds();
  if (progress && !progress(SolverShare + EmbeddingShare))
  {
    return std::move(Fail(result, "aborted"));
  }

  if (!Segment(mesh, rows, parameters, result))
  {
    return result;
  }
  if (progress && !progress(1.0))
  {
    return std::move(Fail(result, "aborted"));
  }
  result.Success = true;
  return result;
}

} // namespace meshskeleton
