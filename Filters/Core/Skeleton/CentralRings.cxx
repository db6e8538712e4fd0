// SPDX-License-Identifier: BSD-3-Clause
#include "CentralRings.h"

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

namespace meshskeleton
{

PrincipalAxes ComputePrincipalAxes(
  const std::vector<Eigen::Vector3d>& positions, const std::vector<double>* weights)
{
  PrincipalAxes result;
  const int n = static_cast<int>(positions.size());
  if (n == 0 || (weights && static_cast<int>(weights->size()) != n))
  {
    return result;
  }
  auto weightOf = [weights](int i) { return weights ? (*weights)[i] : 1.0; };
  // First moments (m_100, m_010, m_001): the gravity center O.
  Eigen::Vector3d center = Eigen::Vector3d::Zero();
  double totalWeight = 0.0;
  for (int i = 0; i < n; ++i)
  {
    if (!positions[i].allFinite() || !std::isfinite(weightOf(i)) || weightOf(i) < 0.0)
    {
      return result;
    }
    center += weightOf(i) * positions[i];
    totalWeight += weightOf(i);
  }
  if (!(totalWeight > 0.0))
  {
    return result;
  }
  center /= totalWeight;
  // Central second moments: the covariance whose eigenvectors are the PCA axes.
  Eigen::Matrix3d moments = Eigen::Matrix3d::Zero();
  for (int i = 0; i < n; ++i)
  {
    const Eigen::Vector3d offset = positions[i] - center;
    moments.noalias() += weightOf(i) * offset * offset.transpose();
  }
  moments /= totalWeight;
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(moments);
  for (int c = 0; c < 3; ++c)
  {
    Eigen::Vector3d axis = eigen.eigenvectors().col(2 - c); // decreasing eigenvalue
    Eigen::Index largest = 0;
    axis.cwiseAbs().maxCoeff(&largest);
    result.Axes.col(c) = axis(largest) < 0.0 ? Eigen::Vector3d(-axis) : axis; // deterministic sign
    result.Deviations(c) = std::sqrt(std::max(eigen.eigenvalues()(2 - c), 0.0));
  }
  result.Axes.col(2) = result.Axes.col(0).cross(result.Axes.col(1));
  result.Center = center;
  result.Success = true;
  return result;
}

CentralRingsResult ComputeCentralRings(const std::vector<Eigen::Vector3d>& positions,
  const CentralRingsParameters& parameters, const std::vector<Eigen::Vector3d>* centerPositions)
{
  CentralRingsResult result;
  const int n = static_cast<int>(positions.size());
  if (centerPositions && static_cast<int>(centerPositions->size()) != n)
  {
    result.Error = "centerPositions must hold one position per vertex";
    return result;
  }
  // The slabs are cut on `positions`; the centers are means of `centerPositions` when given.
  const std::vector<Eigen::Vector3d>& vertices = positions;
  const std::vector<Eigen::Vector3d>& centered = centerPositions ? *centerPositions : positions;
  const int minimumPerRing = std::max(1, parameters.MinimumVerticesPerRing);
  if (n < minimumPerRing || n == 0)
  {
    result.Error = "fewer vertices than MinimumVerticesPerRing";
    return result;
  }
  for (int i = 0; i < n; ++i)
  {
    if (!vertices[i].allFinite() || !centered[i].allFinite())
    {
      result.Error = "non-finite vertex";
      return result;
    }
  }
  // The gravity center O and the axes A, B, C from the (unweighted, as the paper's) moments.
  const PrincipalAxes principal = ComputePrincipalAxes(vertices);
  const Eigen::Vector3d center = principal.Center;
  const Eigen::Matrix3d axes = principal.Axes;
  result.AxisDeviations = principal.Deviations;
  result.GravityCenter = center;
  result.Axes = axes;

  // Slabs of thickness h0 along A.
  std::vector<double> heights(n);
  double lowest = 0.0, highest = 0.0;
  for (int i = 0; i < n; ++i)
  {
    heights[i] = (vertices[i] - center).dot(axes.col(0));
    lowest = i == 0 ? heights[i] : std::min(lowest, heights[i]);
    highest = i == 0 ? heights[i] : std::max(highest, heights[i]);
  }
  const int slabs =
    std::max(1, std::min(std::max(1, parameters.NumberOfRings), n / minimumPerRing));
  const double extent = highest - lowest;
  result.SlabThickness = extent / slabs;
  std::vector<int> slabOfVertex(n, 0);
  std::vector<int> slabCounts(slabs, 0);
  for (int i = 0; i < n; ++i)
  {
    const int slab = extent > 0.0
      ? std::min(slabs - 1, static_cast<int>((heights[i] - lowest) / result.SlabThickness))
      : 0;
    slabOfVertex[i] = slab;
    ++slabCounts[slab];
  }
  // Merge sparse slabs forward; a sparse remainder at the top joins the last ring.
  std::vector<int> ringOfSlab(slabs, 0);
  int rings = 0, pending = 0;
  for (int slab = 0; slab < slabs; ++slab)
  {
    ringOfSlab[slab] = rings;
    pending += slabCounts[slab];
    if (pending >= minimumPerRing)
    {
      ++rings;
      pending = 0;
    }
  }
  if (pending > 0)
  {
    if (rings == 0)
    {
      rings = 1;
    }
    for (int slab = slabs - 1; slab >= 0 && ringOfSlab[slab] == rings; --slab)
    {
      ringOfSlab[slab] = rings - 1;
    }
  }

  result.Centers.assign(rings, Eigen::Vector3d::Zero());
  result.Radii.assign(rings, 0.0);
  result.VertexCounts.assign(rings, 0);
  result.RingOfVertex.resize(n);
  for (int i = 0; i < n; ++i)
  {
    const int ring = ringOfSlab[slabOfVertex[i]];
    result.RingOfVertex[i] = ring;
    result.Centers[ring] += centered[i];
    ++result.VertexCounts[ring];
  }
  for (int ring = 0; ring < rings; ++ring)
  {
    result.Centers[ring] /= result.VertexCounts[ring];
  }
  for (int i = 0; i < n; ++i)
  {
    const int ring = result.RingOfVertex[i];
    result.Radii[ring] += (centered[i] - result.Centers[ring]).norm();
  }
  for (int ring = 0; ring < rings; ++ring)
  {
    result.Radii[ring] /= result.VertexCounts[ring];
  }
  result.Success = true;
  return result;
}

} // namespace meshskeleton
