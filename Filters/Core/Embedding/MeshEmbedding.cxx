// SPDX-License-Identifier: BSD-3-Clause
#include "MeshEmbedding.h"

#include "Timer.h"
#include "TriangleMesh.h"

#include <algorithm>

namespace meshskeleton
{

namespace
{

/// Share of the progress range spent on the edge-graph sampling (it is a few Dijkstra sweeps,
/// cheap next to the rows).
constexpr double SamplingProgressShare = 0.05;

DistanceRowFunction MakeRowFunction(const GeodesicSolver& solver, int numberOfVertices)
{
  return [&solver, numberOfVertices](int source, double* rowOut)
  {
    const std::vector<double> distances = solver.Compute({ source });
    std::copy(distances.begin(), distances.begin() + numberOfVertices, rowOut);
  };
}

DistanceRowsFunction MakeRowsFunction(const GeodesicSolver& solver, int numberOfVertices,
  const ParallelFor& parallelFor, const std::function<bool()>& shouldStop)
{
  return [&solver, parallelFor, shouldStop, numberOfVertices](
           const std::vector<int>& sources, Eigen::MatrixXd& out)
  {
    out.resize(static_cast<Eigen::Index>(sources.size()), numberOfVertices);
    if (shouldStop && shouldStop())
    {
      out.setZero(); // The core asks for progress after the rows, and stops then.
      return;
    }
    ForEachSourceDistances(
      solver, sources,
      [&out, numberOfVertices](std::int64_t index, const std::vector<double>& distances)
      {
        for (int vertex = 0; vertex < numberOfVertices; ++vertex)
        {
          out(static_cast<Eigen::Index>(index), vertex) = distances[vertex];
        }
      },
      parallelFor);
  };
}

bool UsesEdgeGraphSampling(int numberOfVertices, const LandmarkMDSParameters& parameters)
{
  if (!parameters.LandmarkIds.empty() || parameters.Method == MDSMethod::FullMatrix ||
    (parameters.Method == MDSMethod::Automatic &&
      numberOfVertices <= parameters.FullMatrixMaximumVertices))
  {
    return false; // fixed landmarks, or every vertex is a source
  }
  switch (parameters.Sampling)
  {
    case LandmarkSampling::Rows:
      return false;
    case LandmarkSampling::EdgeGraph:
      return true;
    case LandmarkSampling::Automatic:
      break;
  }
  return numberOfVertices >= parameters.EdgeGraphSamplingMinimumVertices;
}

} // namespace

LandmarkMDSResult ComputeMeshEmbedding(const GeodesicSolver& solver, int numberOfVertices,
  const LandmarkMDSParameters& parameters, const ParallelFor& parallelFor,
  const ProgressFunction& progress, const std::function<bool()>& shouldStop)
{
  return ComputeLandmarkMDS(numberOfVertices, MakeRowFunction(solver, numberOfVertices),
    MakeRowsFunction(solver, numberOfVertices, parallelFor, shouldStop), parameters, parallelFor,
    progress);
}

LandmarkMDSResult ComputeMeshEmbedding(const GeodesicSolver& solver, const TriangleMesh& mesh,
  const LandmarkMDSParameters& parameters, const ParallelFor& parallelFor,
  const ProgressFunction& progress, const std::function<bool()>& shouldStop)
{
  const int numberOfVertices = mesh.GetNumberOfVertices();
  if (!UsesEdgeGraphSampling(numberOfVertices, parameters))
  {
    return ComputeMeshEmbedding(
      solver, numberOfVertices, parameters, parallelFor, progress, shouldStop);
  }
  const Timer sampling;
  LandmarkMDSParameters fixed = parameters;
  fixed.LandmarkIds = SampleLandmarksOnEdgeGraph(
    mesh, std::max(4, parameters.NumberOfLandmarks), parameters.RandomSeed, shouldStop);
  const double samplingSeconds = sampling.GetSeconds();
  if ((shouldStop && shouldStop()) || !ReportProgress(progress, SamplingProgressShare))
  {
    LandmarkMDSResult aborted;
    aborted.Error = "aborted";
    return aborted;
  }
  LandmarkMDSResult result = ComputeMeshEmbedding(solver, numberOfVertices, fixed, parallelFor,
    progress ? MakeSubProgress(progress, SamplingProgressShare, 1.0) : ProgressFunction(),
    shouldStop);
  result.SelectionSeconds += samplingSeconds;
  return result;
}

} // namespace meshskeleton
