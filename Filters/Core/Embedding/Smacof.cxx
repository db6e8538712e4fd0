// SPDX-License-Identifier: BSD-3-Clause
#include "Smacof.h"

#include "ClassicalMDS.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace meshskeleton
{

namespace
{

/// Landmarks per step of the bipartite inner loops: fixed-size arrays of this many floats stay
/// in registers (two SSE or one AVX vector), so one pass over a vertex's column computes the
/// distances, the stress and the Guttman sums without temporaries; a scalar loop takes the
/// remainder when L is not a multiple.
constexpr Eigen::Index PackSize = 8;
using Pack = Eigen::Array<float, PackSize, 1>;

} // namespace

double ComputeNormalizedStress(const Eigen::MatrixX3d& points, const std::vector<int>& sources,
  const Eigen::MatrixXf& distances, const ParallelFor& parallelFor)
{
  const Eigen::Index numberOfVertices = points.rows();
  const Eigen::Index numberOfSources = static_cast<Eigen::Index>(sources.size());
  Eigen::ArrayXd sourcePoints[3];
  for (int k = 0; k < 3; ++k)
  {
    sourcePoints[k].resize(numberOfSources);
    for (Eigen::Index l = 0; l < numberOfSources; ++l)
    {
      sourcePoints[k](l) = points(sources[l], k);
    }
  }
  const Eigen::Index blocks = GetNumberOfVertexBlocks(numberOfVertices);
  Eigen::ArrayXd stress = Eigen::ArrayXd::Zero(blocks);
  Eigen::ArrayXd squared = Eigen::ArrayXd::Zero(blocks);
  ForEachVertexBlock(parallelFor, blocks,
    static_cast<double>(VertexBlockSize) * static_cast<double>(numberOfSources),
    [&](std::int64_t firstBlock, std::int64_t endBlock)
    {
      Eigen::ArrayXd squaredDistance(numberOfSources), delta(numberOfSources);
      for (std::int64_t block = firstBlock; block < endBlock; ++block)
      {
        const Eigen::Index end = std::min(numberOfVertices, (block + 1) * VertexBlockSize);
        for (Eigen::Index i = block * VertexBlockSize; i < end; ++i)
        {
          squaredDistance = (points(i, 0) - sourcePoints[0]).square() +
            (points(i, 1) - sourcePoints[1]).square() + (points(i, 2) - sourcePoints[2]).square();
          delta = distances.col(i).cast<double>().array();
          stress(block) += (squaredDistance.sqrt() - delta).square().sum();
          squared(block) += delta.square().sum();
        }
      }
    });
  return stress.sum() / std::max(squared.sum(), std::numeric_limits<double>::min());
}

double IterateFullSmacof(const Eigen::MatrixXd& distances, double squaredDistanceSum,
  Eigen::MatrixX3d& points, const ParallelFor& parallelFor)
{
  const Eigen::Index size = distances.rows();
  const Eigen::MatrixX3d previous = points;
  const double minimumDistance = std::max(1e-300, 1e-12 * distances.maxCoeff());
  Eigen::VectorXd rowStress(size);
  ForEachVertexBlock(parallelFor, GetNumberOfVertexBlocks(size),
    static_cast<double>(VertexBlockSize) * static_cast<double>(size),
    [&](std::int64_t firstBlock, std::int64_t endBlock)
    {
      Eigen::ArrayXd dx(size), dy(size), dz(size), distance(size), ratio(size);
      const Eigen::Index end = std::min(size, endBlock * VertexBlockSize);
      for (Eigen::Index i = firstBlock * VertexBlockSize; i < end; ++i)
      {
        const auto delta = distances.col(i).array();
        dx = previous(i, 0) - previous.col(0).array();
        dy = previous(i, 1) - previous.col(1).array();
        dz = previous(i, 2) - previous.col(2).array();
        distance = (dx.square() + dy.square() + dz.square()).sqrt();
        rowStress(i) = (distance - delta).square().sum();
        ratio = delta / distance.max(minimumDistance);
        points(i, 0) = (ratio * dx).sum() / static_cast<double>(size);
        points(i, 1) = (ratio * dy).sum() / static_cast<double>(size);
        points(i, 2) = (ratio * dz).sum() / static_cast<double>(size);
      }
    });
  return rowStress.sum() / squaredDistanceSum;
}

BipartiteSmacof::BipartiteSmacof(const Eigen::MatrixXf& distances,
  const std::vector<int>& landmarkIds, const Eigen::MatrixX3d& initial,
  const ParallelFor& parallelFor)
  : Distances(distances)
  , Runner(parallelFor)
  , NumberOfVertices(distances.cols())
  , NumberOfLandmarks(distances.rows())
  , Blocks(GetNumberOfVertexBlocks(distances.cols()))
{
  for (int k = 0; k < 3; ++k)
  {
    this->Coordinates[k] = initial.col(k).cast<float>().array();
    this->Landmarks[k].resize(this->NumberOfLandmarks);
    for (Eigen::Index l = 0; l < this->NumberOfLandmarks; ++l)
    {
      this->Landmarks[k](l) = static_cast<float>(initial(landmarkIds[l], k));
    }
  }
  this->SquaredDistanceSum =
    std::max(distances.cast<double>().squaredNorm(), std::numeric_limits<double>::min());
  // Coincident points get this distance in the ratio delta/d: finite, and dx = 0 there anyway.
  this->MinimumDistance = std::max(1e-18f, 1e-7f * distances.maxCoeff());
  this->BlockStress.resize(this->Blocks);
  this->BlockLandmarkSums.resize(3 * this->NumberOfLandmarks, this->Blocks);
}

double BipartiteSmacof::Iterate()
{
  this->UpdateBlocks(true);
  for (int k = 0; k < 3; ++k)
  {
    this->Landmarks[k] =
      (this->BlockLandmarkSums.middleRows(k * this->NumberOfLandmarks, this->NumberOfLandmarks)
          .rowwise()
          .sum() /
        static_cast<double>(this->NumberOfVertices))
        .cast<float>()
        .array();
  }
  return this->BlockStress.sum() / this->SquaredDistanceSum;
}

double BipartiteSmacof::Stress()
{
  this->UpdateBlocks(false);
  return this->BlockStress.sum() / this->SquaredDistanceSum;
}

Eigen::MatrixX3d BipartiteSmacof::GetPoints() const
{
  Eigen::MatrixX3d points(this->NumberOfVertices, 3);
  for (int k = 0; k < 3; ++k)
  {
    points.col(k) = this->Coordinates[k].cast<double>().matrix();
  }
  return points;
}

void BipartiteSmacof::UpdateBlocks(bool update)
{
  ForEachVertexBlock(this->Runner, this->Blocks,
    static_cast<double>(VertexBlockSize) * static_cast<double>(this->NumberOfLandmarks),
    [this, update](std::int64_t firstBlock, std::int64_t endBlock)
    {
      // Per-chunk sums: UpdateBlock zeroes them for each block, so blocks stay independent.
      Eigen::ArrayXf sum[3];
      for (int k = 0; k < 3; ++k)
      {
        sum[k].resize(this->NumberOfLandmarks);
      }
      for (std::int64_t block = firstBlock; block < endBlock; ++block)
      {
        this->UpdateBlock(block, sum, update);
      }
    });
}

void BipartiteSmacof::UpdateBlock(Eigen::Index block, Eigen::ArrayXf (&sumArrays)[3], bool update)
{
  const Eigen::Index begin = block * VertexBlockSize;
  const Eigen::Index end = std::min(this->NumberOfVertices, begin + VertexBlockSize);
  const Eigen::Index count = this->NumberOfLandmarks;
  const Eigen::Index packEnd = count - count % PackSize;
  const float minimumSquaredDistance = this->MinimumDistance * this->MinimumDistance;
  const float inverseCount = 1.0f / static_cast<float>(count);
  const float* landmark[3];
  float* sum[3];
  float landmarkSum[3];
  double positionSum[3] = { 0.0, 0.0, 0.0 };
  for (int k = 0; k < 3; ++k)
  {
    landmark[k] = this->Landmarks[k].data();
    landmarkSum[k] = this->Landmarks[k].sum();
    sumArrays[k].setZero();
    sum[k] = sumArrays[k].data();
  }
  double stress = 0.0;
  for (Eigen::Index i = begin; i < end; ++i)
  {
    const float* delta = this->Distances.data() + i * count; // column i: delta_il over l
    const float x[3] = { this->Coordinates[0](i), this->Coordinates[1](i),
      this->Coordinates[2](i) };
    // Vertex half-step: x_i <- mean_l [ y_l + delta_il (x_i - y_l) / ||x_i - y_l|| ].
    // One reciprocal square root r gives both d = s r (s = squared distance) and delta / d.
    Pack stressPack = Pack::Zero();
    Pack guttman[3] = { Pack::Zero(), Pack::Zero(), Pack::Zero() };
    for (Eigen::Index l = 0; l < packEnd; l += PackSize)
    {
      const Eigen::Map<const Pack> target(delta + l);
      const Pack offset0 = x[0] - Eigen::Map<const Pack>(landmark[0] + l);
      const Pack offset1 = x[1] - Eigen::Map<const Pack>(landmark[1] + l);
      const Pack offset2 = x[2] - Eigen::Map<const Pack>(landmark[2] + l);
      const Pack squared = offset0 * offset0 + offset1 * offset1 + offset2 * offset2;
      const Pack inverse = squared.max(minimumSquaredDistance).rsqrt();
      const Pack residual = squared * inverse - target;
      stressPack += residual * residual;
      const Pack ratio = target * inverse;
      guttman[0] += ratio * offset0;
      guttman[1] += ratio * offset1;
      guttman[2] += ratio * offset2;
    }
    float vertexStress = stressPack.sum();
    float vertexGuttman[3] = { guttman[0].sum(), guttman[1].sum(), guttman[2].sum() };
    for (Eigen::Index l = packEnd; l < count; ++l)
    {
      const float offset[3] = { x[0] - landmark[0][l], x[1] - landmark[1][l],
        x[2] - landmark[2][l] };
      const float squared = offset[0] * offset[0] + offset[1] * offset[1] + offset[2] * offset[2];
      const float inverse = 1.0f / std::sqrt(std::max(squared, minimumSquaredDistance));
      const float residual = squared * inverse - delta[l];
      vertexStress += residual * residual;
      for (int k = 0; k < 3; ++k)
      {
        vertexGuttman[k] += delta[l] * inverse * offset[k];
      }
    }
    stress += static_cast<double>(vertexStress);
    if (!update)
    {
      continue;
    }
    float position[3];
    for (int k = 0; k < 3; ++k)
    {
      position[k] = (landmarkSum[k] + vertexGuttman[k]) * inverseCount;
      this->Coordinates[k](i) = position[k];
      positionSum[k] += static_cast<double>(position[k]);
    }

    // This vertex's share of the landmark half-step:
    // y_l <- (1/N) sum_i [ x_i + delta_il (y_l - x_i) / ||y_l - x_i|| ]; the x_i part is
    // summed once per block (positionSum).
    for (Eigen::Index l = 0; l < packEnd; l += PackSize)
    {
      const Eigen::Map<const Pack> target(delta + l);
      const Pack offset0 = Eigen::Map<const Pack>(landmark[0] + l) - position[0];
      const Pack offset1 = Eigen::Map<const Pack>(landmark[1] + l) - position[1];
      const Pack offset2 = Eigen::Map<const Pack>(landmark[2] + l) - position[2];
      const Pack ratio = (offset0 * offset0 + offset1 * offset1 + offset2 * offset2)
                           .max(minimumSquaredDistance)
                           .rsqrt() *
        target;
      Eigen::Map<Pack>(sum[0] + l) += ratio * offset0;
      Eigen::Map<Pack>(sum[1] + l) += ratio * offset1;
      Eigen::Map<Pack>(sum[2] + l) += ratio * offset2;
    }
    for (Eigen::Index l = packEnd; l < count; ++l)
    {
      const float offset[3] = { landmark[0][l] - position[0], landmark[1][l] - position[1],
        landmark[2][l] - position[2] };
      const float ratio = delta[l] /
        std::sqrt(std::max(offset[0] * offset[0] + offset[1] * offset[1] + offset[2] * offset[2],
          minimumSquaredDistance));
      for (int k = 0; k < 3; ++k)
      {
        sum[k][l] += ratio * offset[k];
      }
    }
  }
  this->BlockStress(block) = stress;
  if (update)
  {
    for (int k = 0; k < 3; ++k)
    {
      this->BlockLandmarkSums.col(block).segment(k * count, count) =
        (sumArrays[k].cast<double>() + positionSum[k]).matrix();
    }
  }
}

} // namespace meshskeleton
