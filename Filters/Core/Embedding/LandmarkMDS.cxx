// SPDX-License-Identifier: BSD-3-Clause
#include "LandmarkMDS.h"

#include "ClassicalMDS.h"
#include "Timer.h"

#include <algorithm>
#include <functional>
#include <limits>
#include <utility>

namespace meshskeleton
{
namespace
{

// Share of the progress range spent on distance rows (they dominate the run time).
constexpr double RowProgressShare = 0.7;

LandmarkMDSResult Fail(LandmarkMDSResult result, std::string error)
{
  result.Success = false;
  result.Error = std::move(error);
  return result;
}

/// One run of ComputeLandmarkMDS on the full matrix or on landmarks: what every phase reads
/// and reports to.
class LandmarkMDSRun
{
public:
  LandmarkMDSRun(int numberOfVertices, DistanceRowFetcher& fetcher,
    const LandmarkMDSParameters& parameters, const ParallelFor& parallelFor,
    const ProgressFunction& progress)
    : NumberOfVertices(numberOfVertices)
    , Fetcher(fetcher)
    , Parameters(parameters)
    , Runner(parallelFor)
    , Progress(progress)
  {
  }

  /// Classical MDS and standard SMACOF on all N rows.
  LandmarkMDSResult RunFullMatrix() const;
  /// Landmark rows (fixed or farthest-point), Nystrom and bipartite SMACOF.
  LandmarkMDSResult RunLandmarks() const;

private:
  /// The fetcher's afterRow: reports the rows done out of `numberOfRows` over the rows' share.
  DistanceRowFetcher::AfterRowFunction MakeRowProgress(int numberOfRows) const;
  /// Runs up to NumberOfIterations refinement steps (`iterate` returns the stress of the
  /// configuration it started from) into StressHistory and IterationsDone, stopping at
  /// RelativeTolerance; false when the progress asks to abort.
  bool RunStressIterations(const std::function<double()>& iterate, LandmarkMDSResult& result) const;
  /// The normalized stress of the result's points against its rows.
  double MeasureStress(const LandmarkMDSResult& result) const
  {
    return ComputeNormalizedStress(
      result.Points, result.LandmarkIds, result.LandmarkDistances, this->Runner);
  }

  int NumberOfVertices;
  DistanceRowFetcher& Fetcher;
  const LandmarkMDSParameters& Parameters;
  const ParallelFor& Runner;
  const ProgressFunction& Progress;
};

DistanceRowFetcher::AfterRowFunction LandmarkMDSRun::MakeRowProgress(int numberOfRows) const
{
  return [&progress = this->Progress, numberOfRows, rowsDone = 0]() mutable
  {
    return !progress || progress(RowProgressShare * static_cast<double>(++rowsDone) / numberOfRows);
  };
}

bool LandmarkMDSRun::RunStressIterations(
  const std::function<double()>& iterate, LandmarkMDSResult& result) const
{
  const int iterations = this->Parameters.NumberOfIterations;
  for (int iteration = 0; iteration < iterations; ++iteration)
  {
    const double stress = iterate();
    result.IterationsDone = iteration + 1;
    const bool converged = !result.StressHistory.empty() &&
      result.StressHistory.back() - stress <
        this->Parameters.RelativeTolerance * result.StressHistory.back();
    result.StressHistory.push_back(stress);
    if (converged)
    {
      return true;
    }
    if (this->Progress &&
      !this->Progress(RowProgressShare + (1.0 - RowProgressShare) * (iteration + 1) / iterations))
    {
      return false;
    }
  }
  return true;
}

LandmarkMDSResult LandmarkMDSRun::RunFullMatrix() const
{
  const int numberOfVertices = this->NumberOfVertices;
  const Timer timer;
  LandmarkMDSResult result;
  result.UsedFullMatrix = true;
  result.LandmarkIds.resize(numberOfVertices);
  for (int vertex = 0; vertex < numberOfVertices; ++vertex)
  {
    result.LandmarkIds[vertex] = vertex;
  }
  Eigen::MatrixXd distances(numberOfVertices, numberOfVertices);
  std::string error = this->Fetcher.Fetch(
    result.LandmarkIds,
    [&](int k, const double* row, Eigen::Index stride)
    {
      for (int vertex = 0; vertex < numberOfVertices; ++vertex)
      {
        distances(vertex, k) = row[vertex * stride];
      }
    },
    this->MakeRowProgress(numberOfVertices));
  if (!error.empty())
  {
    return Fail(std::move(result), error);
  }
  result.RowsSeconds = this->Fetcher.GetOracleSeconds();
  result.SelectionSeconds = timer.GetSeconds() - result.RowsSeconds;
  const Timer embedding;
  distances = 0.5 * (distances + distances.transpose()).eval();
  result.LandmarkDistances = distances.cast<float>();
  result.Points = ComputeClassicalMDS(distances);
  result.NormalizedStressBefore = this->MeasureStress(result);
  result.EmbeddingSeconds = embedding.GetSeconds();

  const Timer refinement;
  const double squaredSum = std::max(distances.squaredNorm(), std::numeric_limits<double>::min());
  if (!this->RunStressIterations([&]()
        { return IterateFullSmacof(distances, squaredSum, result.Points, this->Runner); },
        result))
  {
    return Fail(std::move(result), "aborted");
  }
  result.NormalizedStressAfter = this->MeasureStress(result);
  result.StressHistory.push_back(result.NormalizedStressAfter);
  result.RefinementSeconds = refinement.GetSeconds();
  result.Success = true;
  return result;
}

LandmarkMDSResult LandmarkMDSRun::RunLandmarks() const
{
  const int numberOfVertices = this->NumberOfVertices;
  const LandmarkMDSParameters& parameters = this->Parameters;
  const Timer timer;
  LandmarkMDSResult result;
  std::string error;
  if (!parameters.LandmarkIds.empty())
  {
    for (int id : parameters.LandmarkIds)
    {
      if (id < 0 || id >= numberOfVertices)
      {
        return Fail(std::move(result), "landmark id " + std::to_string(id) + " out of range");
      }
    }
    result.LandmarkIds = parameters.LandmarkIds;
    const int count = static_cast<int>(result.LandmarkIds.size());
    result.LandmarkDistances.resize(count, numberOfVertices);
    error = this->Fetcher.Fetch(
      result.LandmarkIds,
      [&](int k, const double* row, Eigen::Index stride)
      {
        for (int vertex = 0; vertex < numberOfVertices; ++vertex)
        {
          result.LandmarkDistances(k, vertex) = static_cast<float>(row[vertex * stride]);
        }
      },
      this->MakeRowProgress(count));
  }
  else
  {
    const int numberOfLandmarks =
      std::min(numberOfVertices, std::max(4, parameters.NumberOfLandmarks));
    error = SampleFarthestPoints(numberOfVertices, numberOfLandmarks, parameters.RandomSeed,
      parameters.LandmarksPerRound, this->Fetcher, result.LandmarkIds, result.LandmarkDistances,
      this->MakeRowProgress(numberOfLandmarks));
  }
  result.RowsSeconds = this->Fetcher.GetOracleSeconds();
  result.SelectionSeconds = timer.GetSeconds() - result.RowsSeconds;
  if (!error.empty())
  {
    return Fail(std::move(result), error);
  }

  const Timer embedding;
  result.Points = EmbedByLandmarks(result.LandmarkIds, result.LandmarkDistances, this->Runner);
  result.NormalizedStressBefore = this->MeasureStress(result);
  result.EmbeddingSeconds = embedding.GetSeconds();
  if (parameters.NumberOfIterations <= 0)
  {
    result.NormalizedStressAfter = result.NormalizedStressBefore;
    result.Success = true;
    return result;
  }

  const Timer refinementTimer;
  BipartiteSmacof refinement(
    result.LandmarkDistances, result.LandmarkIds, result.Points, this->Runner);
  if (!this->RunStressIterations([&refinement]() { return refinement.Iterate(); }, result))
  {
    return Fail(std::move(result), "aborted");
  }
  result.StressHistory.push_back(refinement.Stress());
  result.Points = refinement.GetPoints();
  result.NormalizedStressAfter = this->MeasureStress(result);
  result.RefinementSeconds = refinementTimer.GetSeconds();
  result.Success = true;
  return result;
}

} // namespace

LandmarkMDSResult ComputeLandmarkMDS(int numberOfVertices, const DistanceRowFunction& rowFunction,
  const DistanceRowsFunction& rowsFunction, const LandmarkMDSParameters& parameters,
  const ParallelFor& parallelFor, const ProgressFunction& progress)
{
  LandmarkMDSResult result;
  if (numberOfVertices < 0)
  {
    return Fail(std::move(result), "negative number of vertices");
  }
  if (!rowFunction && !rowsFunction)
  {
    return Fail(std::move(result), "no distance oracle given");
  }
  if (numberOfVertices == 0)
  {
    result.Success = true;
    return result;
  }
  DistanceRowFetcher fetcher(
    numberOfVertices, rowFunction, rowsFunction, parameters.MaximumRowsPerBatch);
  const bool full = parameters.Method == MDSMethod::FullMatrix ||
    (parameters.Method == MDSMethod::Automatic &&
      numberOfVertices <= parameters.FullMatrixMaximumVertices && parameters.LandmarkIds.empty());
  const LandmarkMDSRun run(numberOfVertices, fetcher, parameters, parallelFor, progress);
  result = full ? run.RunFullMatrix() : run.RunLandmarks();
  if (result.Success && progress)
  {
    progress(1.0);
  }
  return result;
}

} // namespace meshskeleton
