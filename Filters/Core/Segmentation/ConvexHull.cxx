// SPDX-License-Identifier: BSD-3-Clause
#include "ConvexHull.h"

#include <Eigen/SVD>
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <unordered_map>

extern "C"
{
#include <libqhull_r/qhull_ra.h>
}

namespace meshskeleton
{
namespace
{

/// Runs qhull on `coordinates` (dimension x count, column per point) with `options`; appends
/// the point ids of the hull vertices. Returns qhull's exit code; message holds its error text.
int RunQhull(std::vector<double>& coordinates, int dimension, int count, const char* options,
  std::vector<int>& vertexIds, std::vector<Eigen::Vector4d>* planes,
  std::vector<std::vector<int>>* neighbors, std::string& message)
{
  // qhull writes its diagnostics to a FILE*: an in-memory stream keeps them off stderr.
  char* buffer = nullptr;
  std::size_t bufferSize = 0;
  FILE* errorStream = open_memstream(&buffer, &bufferSize);
  qhT qhullState;
  qhT* qh = &qhullState;
  qh_zero(qh, errorStream);
  std::string flags = std::string("qhull ") + options;
  const int exitCode = qh_new_qhull(qh, dimension, count, coordinates.data(), False,
    const_cast<char*>(flags.c_str()), nullptr, errorStream);
  if (exitCode == 0)
  {
    vertexT* vertex = nullptr;
    FORALLvertices
    {
      vertexIds.push_back(qh_pointid(qh, vertex->point));
    }
    if (planes && dimension == 3)
    {
      facetT* facet = nullptr;
      std::unordered_map<const facetT*, int> index;
      FORALLfacets
      {
        index.emplace(facet, static_cast<int>(planes->size()));
        planes->emplace_back(facet->normal[0], facet->normal[1], facet->normal[2], facet->offset);
      }
      neighbors->assign(planes->size(), {});
      FORALLfacets
      {
        facetT* neighbor = nullptr;
        facetT** neighborp = nullptr;
        std::vector<int>& list = (*neighbors)[index[facet]];
        FOREACHneighbor_(facet)
        {
          const auto found = index.find(neighbor);
          if (found != index.end())
          {
            list.push_back(found->second);
          }
        }
      }
    }
  }
  qh_freeqhull(qh, !qh_ALL);
  int currentLong = 0;
  int totalLong = 0;
  qh_memfreeshort(qh, &currentLong, &totalLong);
  if (errorStream)
  {
    std::fclose(errorStream);
    if (exitCode != 0 && buffer)
    {
      message.assign(buffer, bufferSize);
    }
    std::free(buffer);
  }
  return exitCode;
}

} // namespace

ConvexHullResult ComputeConvexHullVertices(
  const Eigen::MatrixX3d& points, const ConvexHullParameters& parameters)
{
  ConvexHullResult result;
  const Eigen::Index count = points.rows();
  if (count == 0)
  {
    result.Error = "no points";
    return result;
  }
  if (!points.allFinite())
  {
    result.Error = "a coordinate is not finite";
    return result;
  }
  // Principal axes and extents decide the dimension of the hull.
  const Eigen::RowVector3d centroid = points.colwise().mean();
  const Eigen::MatrixX3d centered = points.rowwise() - centroid;
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(
    Eigen::MatrixXd(centered.transpose() * centered), Eigen::ComputeFullU);
  const Eigen::Matrix3d axes = svd.matrixU();
  const Eigen::MatrixX3d local = centered * axes;
  const Eigen::RowVector3d extent = local.colwise().maxCoeff() - local.colwise().minCoeff();
  const double largest = extent[0];
  int dimension = 3;
  if (largest <= 0.0)
  {
    dimension = 0;
  }
  else if (extent[1] <= parameters.RelativeFlatness * largest)
  {
    dimension = 1;
  }
  else if (extent[2] <= parameters.RelativeFlatness * largest)
  {
    dimension = 2;
  }
  if (dimension == 3 && count < 4)
  {
    dimension = 2; // three non-collinear points: a triangle, every point is a vertex
  }
  result.Dimension = dimension;

  if (dimension == 0)
  {
    result.VertexIds = { 0 };
    result.Success = true;
    return result;
  }
  if (dimension == 1)
  {
    Eigen::Index lowest = 0;
    Eigen::Index highest = 0;
    local.col(0).minCoeff(&lowest);
    local.col(0).maxCoeff(&highest);
    result.VertexIds = { static_cast<int>(std::min(lowest, highest)),
      static_cast<int>(std::max(lowest, highest)) };
    result.Success = true;
    return result;
  }
  if (dimension == 2 && count <= 3)
  {
    for (int i = 0; i < count; ++i)
    {
      result.VertexIds.push_back(i);
    }
    result.Success = true;
    return result;
  }

  // qhull takes a packed array of `dimension` coordinates per point (it may modify it).
  std::vector<double> coordinates(static_cast<std::size_t>(count) * dimension);
  for (Eigen::Index i = 0; i < count; ++i)
  {
    for (int d = 0; d < dimension; ++d)
    {
      coordinates[static_cast<std::size_t>(i) * dimension + d] =
        dimension == 3 ? points(i, d) : local(i, d);
    }
  }
  std::string message;
  std::vector<int> vertexIds;
  const std::vector<double> original = coordinates;
  std::vector<Eigen::Vector4d>* planes =
    parameters.ComputeFacetPlanes && dimension == 3 ? &result.FacetPlanes : nullptr;
  int exitCode = RunQhull(coordinates, dimension, static_cast<int>(count), "", vertexIds, planes,
    &result.FacetNeighbors, message);
  if (exitCode == qh_ERRprec || exitCode == qh_ERRsingular)
  {
    // Precision trouble (nearly degenerate sets): joggling the input is qhull's own remedy.
    coordinates = original;
    vertexIds.clear();
    message.clear();
    result.FacetPlanes.clear();
    result.FacetNeighbors.clear();
    exitCode = RunQhull(coordinates, dimension, static_cast<int>(count), "QJ", vertexIds, planes,
      &result.FacetNeighbors, message);
    result.Joggled = true;
  }
  if (exitCode != 0)
  {
    result.Error = "qhull failed (exit code " + std::to_string(exitCode) + ")" +
      (message.empty() ? std::string() : ": " + message);
    return result;
  }
  std::sort(vertexIds.begin(), vertexIds.end());
  vertexIds.erase(std::unique(vertexIds.begin(), vertexIds.end()), vertexIds.end());
  result.VertexIds = std::move(vertexIds);
  result.Success = true;
  return result;
}

std::vector<double> ComputeHullGauge(const ConvexHullResult& hull, const Eigen::Vector3d& center,
  const Eigen::MatrixX3d& points, const std::vector<int>& order, const std::vector<int>& startFrom)
{
  const std::size_t numberOfFacets = hull.FacetPlanes.size();
  if (numberOfFacets == 0 || hull.FacetNeighbors.size() != numberOfFacets)
  {
    return {};
  }
  // Polar vertices q_f = n_f / d_f.
  std::vector<Eigen::Vector3d> polar(numberOfFacets);
  for (std::size_t f = 0; f < numberOfFacets; ++f)
  {
    const Eigen::Vector4d& plane = hull.FacetPlanes[f];
    const double distance = -(plane.head<3>().dot(center) + plane[3]);
    if (!(distance > 0.0))
    {
      return {};
    }
    polar[f] = plane.head<3>() / distance;
  }
  const Eigen::Index count = points.rows();
  std::vector<double> gauge(count, 0.0);
  std::vector<int> answer(count, 0);
  for (int i : order)
  {
    const Eigen::Vector3d offset = points.row(i).transpose() - center;
    int facet = startFrom[i] >= 0 ? answer[startFrom[i]] : 0;
    double value = polar[facet].dot(offset);
    for (bool improved = true; improved;)
    {
      improved = false;
      for (int neighbor : hull.FacetNeighbors[facet])
      {
        const double candidate = polar[neighbor].dot(offset);
        if (candidate > value)
        {
          value = candidate;
          facet = neighbor;
          improved = true;
        }
      }
    }
    answer[i] = facet;
    gauge[i] = value;
  }
  return gauge;
}

} // namespace meshskeleton
