// SPDX-License-Identifier: BSD-3-Clause
#include "MeshEmbedding.h"

#include <algorithm>

namespace meshskeleton
{

LandmarkMDSResult ComputeMeshEmbedding(const GeodesicSolver& solver, int numberOfVertices,
  const LandmarkMDSParameters& parameters, const ParallelFor& parallelFor,
  const ProgressFunction& progress, const std::function<bool()>& shouldStop)
{
  const DistanceRowFunction row = [&solver, numberOfVertices](int source, double* rowOut)
  {
    const std::vector<double> distances = solver.Compute({ source });
    std::copy(distances.begin(), distances.begin() + numberOfVertices, rowOut);
  };
  const DistanceRowsFunction rows = [&solver, &parallelFor, &shouldStop, numberOfVertices](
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
  return ComputeLandmarkMDS(numberOfVertices, row, rows, parameters, progress);
}

} // namespace meshskeleton
