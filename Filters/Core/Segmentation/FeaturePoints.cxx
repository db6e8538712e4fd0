// SPDX-License-Identifier: BSD-3-Clause
#include "FeaturePoints.h"

#include "ConvexHull.h"
#include "EdgeGraphDijkstra.h"
#include "Infinity.h"
#include "TriangleMesh.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace meshskeleton
{
namespace
{

/// a ranks above b: larger sum, ties broken by the larger id, so that exactly one vertex of a
/// plateau is a maximum.
inline bool Above(const std::vector<double>& sums, int a, int b)
{
  return sums[a] > sums[b] || (sums[a] == sums[b] && a > b);
}

/// Topographic prominence (0-dimensional persistence) of every one-ring maximum of `sums` on
/// the edge graph: sweeping vertices by decreasing sum with a union-find, a maximum's component
/// dies when it meets a component whose peak is higher, at the sum of the meeting vertex; the
/// prominence is the peak's sum minus that value. The global maximum gets max - min.
std::vector<double> ComputePersistence(const TriangleMesh& mesh, const std::vector<double>& sums)
{
  const int count = mesh.GetNumberOfVertices();
  std::vector<int> order(count);
  for (int v = 0; v < count; ++v)
  {
    order[v] = v;
  }
  std::sort(order.begin(), order.end(), [&](int a, int b) { return Above(sums, a, b); });
  std::vector<int> parent(count, -1); // -1: not swept yet
  std::vector<int> peak(count, -1);   // peak of the component, at its root
  auto find = [&](int v)
  {
    while (parent[v] != v)
    {
      v = parent[v] = parent[parent[v]];
    }
    return v;
  };
  std::vector<double> persistence(count, 0.0);
  for (int v : order)
  {
    parent[v] = v;
    peak[v] = v;
    for (const int* n = mesh.NeighborsBegin(v); n != mesh.NeighborsEnd(v); ++n)
    {
      if (parent[*n] < 0)
      {
        continue;
      }
      const int a = find(v);
      const int b = find(*n);
      if (a == b)
      {
        continue;
      }
      // The component with the lower peak dies here (elder rule).
      const bool aHigher = Above(sums, peak[a], peak[b]);
      const int survivor = aHigher ? a : b;
      const int dying = aHigher ? b : a;
      if (peak[dying] != v)
      {
        persistence[peak[dying]] = sums[peak[dying]] - sums[v];
      }
      parent[dying] = survivor;
    }
  }
  if (!order.empty())
  {
    persistence[order.front()] = sums[order.front()] - sums[order.back()];
  }
  return persistence;
}

} // namespace

std::vector<double> EstimateGeodesicSums(const TriangleMesh& mesh,
  const Eigen::MatrixXf& landmarkDistances, std::vector<double>* voronoiAreas)
{
  const int count = mesh.GetNumberOfVertices();
  const Eigen::Index numberOfLandmarks = landmarkDistances.rows();
  if (count == 0 || landmarkDistances.cols() != count || numberOfLandmarks == 0 ||
    !landmarkDistances.allFinite())
  {
    return {};
  }
  // A_l: area of the geodesic Voronoi cell of landmark l (each vertex goes to its nearest
  // landmark; column i of the column-major matrix is contiguous).
  const std::vector<double> vertexAreas = mesh.ComputeVertexAreas();
  Eigen::VectorXd cellAreas = Eigen::VectorXd::Zero(numberOfLandmarks);
  for (int i = 0; i < count; ++i)
  {
    Eigen::Index nearest = 0;
    landmarkDistances.col(i).minCoeff(&nearest);
    cellAreas[nearest] += vertexAreas[i];
  }
  const double totalArea = cellAreas.sum();
  if (voronoiAreas)
  {
    voronoiAreas->assign(cellAreas.data(), cellAreas.data() + numberOfLandmarks);
  }
  // GeodesicSum(v) = sum_l A_l delta(l, v) / sum_l A_l, then divided by its maximum.
  const Eigen::VectorXf weights = (cellAreas / totalArea).cast<float>();
  std::vector<double> sums(count);
  double maximum = 0.0;
  for (int i = 0; i < count; ++i)
  {
    sums[i] = static_cast<double>(weights.dot(landmarkDistances.col(i)));
    maximum = std::max(maximum, sums[i]);
  }
  if (maximum > 0.0)
  {
    for (double& value : sums)
    {
      value /= maximum;
    }
  }
  return sums;
}

FeaturePointResult ComputeFeaturePoints(const TriangleMesh& mesh, const Eigen::MatrixX3d& embedding,
  const Eigen::MatrixXf& landmarkDistances, const FeaturePointParameters& parameters)
{
  FeaturePointResult result;
  const int count = mesh.GetNumberOfVertices();
  if (embedding.rows() != count)
  {
    result.Error = "the embedding has " + std::to_string(embedding.rows()) +
      " rows for a mesh of " + std::to_string(count) + " vertices";
    return result;
  }
  result.GeodesicSums = EstimateGeodesicSums(mesh, landmarkDistances);
  if (result.GeodesicSums.empty())
  {
    result.Error = "landmark distances missing, of the wrong size or not finite (disconnected "
                   "mesh?)";
    return result;
  }
  const std::vector<double>& sums = result.GeodesicSums;

  const ConvexHullResult hull = ComputeConvexHullVertices(embedding);
  if (!hull.Success)
  {
    result.Error = "convex hull of S_MDS: " + hull.Error;
    return result;
  }
  result.HullVertexIds = hull.VertexIds;
  std::vector<char> onHull(count, 0);
  for (int vertex : hull.VertexIds)
  {
    onHull[vertex] = 1;
  }

  result.MaximumGeodesicDistance = static_cast<double>(landmarkDistances.maxCoeff());
  const double fraction =
    parameters.FineFeatures ? parameters.FineNeighborhoodFraction : parameters.NeighborhoodFraction;
  const double radius = fraction * result.MaximumGeodesicDistance;
  result.NeighborhoodRadius = radius;
  const double hullRadius = parameters.HullToleranceFraction * radius;
  const auto [lowest, highest] = std::minmax_element(sums.begin(), sums.end());
  const double range = std::max(*highest - *lowest, std::numeric_limits<double>::min());

  // Candidates: one-ring maxima, by decreasing sum.
  std::vector<int> candidates;
  for (int v = 0; v < count; ++v)
  {
    bool maximum = true;
    for (const int* n = mesh.NeighborsBegin(v); n != mesh.NeighborsEnd(v) && maximum; ++n)
    {
      maximum = Above(sums, v, *n);
    }
    if (maximum)
    {
      candidates.push_back(v);
    }
  }
  std::sort(candidates.begin(), candidates.end(), [&](int a, int b) { return Above(sums, a, b); });
  result.NumberOfCandidates = static_cast<int>(candidates.size());

  const std::vector<double> persistence = ComputePersistence(mesh, sums);
  // The geodesic ball of rho around each candidate; the scratch distances are reset after each
  // ball so that the next one costs only its own size.
  std::vector<double> distance(count, Infinity);
  std::vector<int> touched;
  EdgeGraphSearch ball;
  ball.MaximumDistance = radius;
  ball.Touched = &touched;
  std::vector<char> isFeature(count, 0);
  for (int candidate : candidates)
  {
    bool isMaximum = true;
    bool nearHull = false;
    bool nearFeature = false;
    ball.Settle = [&](int vertex, double geodesic)
    {
      if (Above(sums, vertex, candidate))
      {
        isMaximum = false;
        return false; // (a) fails: stop at once
      }
      nearHull = nearHull || (onHull[vertex] && geodesic <= hullRadius);
      nearFeature = nearFeature || isFeature[vertex];
      return true;
    };
    RunEdgeGraphDijkstra(mesh, { candidate }, distance, ball);
    for (int vertex : touched)
    {
      distance[vertex] = Infinity;
    }
    touched.clear();
    const double prominence = persistence[candidate] / range;
    // nearFeature: a tie with an accepted feature within rho; that one has the larger sum.
    if (isMaximum && nearHull && !nearFeature && prominence >= parameters.MinimumProminence)
    {
      isFeature[candidate] = 1;
      result.FeaturePointIds.push_back(candidate);
      result.FeaturePointSums.push_back(sums[candidate]);
      result.FeaturePointProminences.push_back(prominence);
    }
  }
  result.Success = true;
  return result;
}

} // namespace meshskeleton
