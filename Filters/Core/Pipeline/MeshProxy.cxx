// SPDX-License-Identifier: BSD-3-Clause
#include "MeshProxy.h"

#include "DisjointSets.h"
#include "EdgeGraphDijkstra.h"
#include "Infinity.h"
#include "TriangleGeometry.h"

#include <algorithm>
#include <deque>
#include <utility>

namespace meshskeleton
{

namespace
{

/// Where a vertex of the source lies on the proxy: a triangle and the weights of its corners.
struct ProxyLocation
{
  std::array<int, 3> Corners{ { 0, 0, 0 } };
  Eigen::Vector3d Weights = Eigen::Vector3d(1.0, 0.0, 0.0);
  /// The corner nearest to the closest point (0, 1 or 2).
  int NearestCorner = 0;
};

/// The closest point to `point` on the proxy's triangles around proxy vertex `vertex`.
ProxyLocation LocateOnProxy(const TriangleMesh& proxy, int vertex, const Eigen::Vector3d& point)
{
  ProxyLocation location;
  location.Corners = { { vertex, vertex, vertex } };
  double best = Infinity;
  for (const int* t = proxy.TrianglesBegin(vertex); t != proxy.TrianglesEnd(vertex); ++t)
  {
    const std::array<int, 3>& corners = proxy.GetTriangle(*t);
    const Eigen::Vector3d& a = proxy.GetPoint(corners[0]);
    const Eigen::Vector3d& b = proxy.GetPoint(corners[1]);
    const Eigen::Vector3d& c = proxy.GetPoint(corners[2]);
    const Eigen::Vector3d closest = ComputeClosestPointOnTriangle(point, a, b, c);
    const double distance = (closest - point).squaredNorm();
    if (distance < best)
    {
      best = distance;
      location.Corners = corners;
      location.Weights = ComputeBarycentricCoordinates(closest, a, b, c).cwiseMax(0.0);
      location.Weights /= location.Weights.sum();
      const Eigen::Vector3d distances(
        (closest - a).squaredNorm(), (closest - b).squaredNorm(), (closest - c).squaredNorm());
      distances.minCoeff(&location.NearestCorner);
    }
  }
  return location;
}

/// Gives every piece of a label but its main one (a branch's piece that holds its feature point,
/// else its largest; the core's largest) the label of the main piece that reaches it first
/// through the mesh's edges: each label is one connected region, as it was on the proxy. Near a
/// boundary, the nearest-corner rule can leave a few vertices cut off from their label's region.
void MergeLabelIslands(const TriangleMesh& mesh, int numberOfBranches,
  const std::vector<int>& featurePointIds, std::vector<int>& labels)
{
  const int numberOfVertices = mesh.GetNumberOfVertices();
  DisjointSets<int> pieces(numberOfVertices);
  for (int vertex = 0; vertex < numberOfVertices; ++vertex)
  {
    for (const int* n = mesh.NeighborsBegin(vertex); n != mesh.NeighborsEnd(vertex); ++n)
    {
      if (*n > vertex && labels[*n] == labels[vertex])
      {
        pieces.Union(vertex, *n);
      }
    }
  }
  std::vector<int> root(numberOfVertices), size(numberOfVertices, 0);
  for (int vertex = 0; vertex < numberOfVertices; ++vertex)
  {
    root[vertex] = pieces.Find(vertex);
    ++size[root[vertex]];
  }
  std::vector<int> mainPiece(numberOfBranches + 1, -1);
  std::vector<char> fixed(numberOfBranches + 1, 0);
  for (int branch = 1; branch <= numberOfBranches; ++branch)
  {
    const int id =
      branch - 1 < static_cast<int>(featurePointIds.size()) ? featurePointIds[branch - 1] : -1;
    if (id >= 0 && labels[id] == branch)
    {
      mainPiece[branch] = root[id];
      fixed[branch] = 1;
    }
  }
  for (int vertex = 0; vertex < numberOfVertices; ++vertex)
  {
    const int label = labels[vertex];
    if (!fixed[label] && (mainPiece[label] < 0 || size[root[vertex]] > size[mainPiece[label]]))
    {
      mainPiece[label] = root[vertex];
    }
  }
  std::vector<char> settled(numberOfVertices, 0);
  std::deque<int> queue;
  for (int vertex = 0; vertex < numberOfVertices; ++vertex)
  {
    if (root[vertex] == mainPiece[labels[vertex]])
    {
      settled[vertex] = 1;
      queue.push_back(vertex);
    }
  }
  while (!queue.empty())
  {
    const int vertex = queue.front();
    queue.pop_front();
    for (const int* n = mesh.NeighborsBegin(vertex); n != mesh.NeighborsEnd(vertex); ++n)
    {
      if (!settled[*n])
      {
        settled[*n] = 1;
        labels[*n] = labels[vertex];
        queue.push_back(*n);
      }
    }
  }
}

/// Gives each vertex that has no triangle whose three corners carry its label the label most of
/// its other-labeled neighbors carry, until there is none, except at the feature points: such a
/// vertex juts into another part, and a branch's sub-mesh (the triangles inside it, see
/// NodeRings.h) would leave it out of its ring.
void RemoveLabelSpikes(const TriangleMesh& mesh, const std::vector<unsigned char>& featurePoints,
  std::vector<int>& labels)
{
  // Each pass removes the spikes the last one left; a jagged band a few vertices wide takes a few.
  constexpr int MaximumPasses = 8;
  std::vector<std::pair<int, int>> counts;
  for (int pass = 0; pass < MaximumPasses; ++pass)
  {
    bool changed = false;
    for (int vertex = 0; vertex < mesh.GetNumberOfVertices(); ++vertex)
    {
      const int label = labels[vertex];
      bool inside = featurePoints[vertex] != 0;
      for (const int* t = mesh.TrianglesBegin(vertex); t != mesh.TrianglesEnd(vertex) && !inside;
           ++t)
      {
        const std::array<int, 3>& corners = mesh.GetTriangle(*t);
        inside =
          labels[corners[0]] == label && labels[corners[1]] == label && labels[corners[2]] == label;
      }
      if (inside)
      {
        continue;
      }
      counts.clear();
      for (const int* n = mesh.NeighborsBegin(vertex); n != mesh.NeighborsEnd(vertex); ++n)
      {
        const int other = labels[*n];
        auto found = std::find_if(counts.begin(), counts.end(),
          [other](const std::pair<int, int>& count) { return count.first == other; });
        if (other == label)
        {
          continue;
        }
        if (found == counts.end())
        {
          counts.emplace_back(other, 1);
        }
        else
        {
          ++found->second;
        }
      }
      if (!counts.empty())
      {
        labels[vertex] = std::max_element(counts.begin(), counts.end(),
          [](const std::pair<int, int>& a, const std::pair<int, int>& b) {
            return a.second < b.second;
          })->first;
        changed = true;
      }
    }
    if (!changed)
    {
      return;
    }
  }
}

} // namespace

std::vector<int> FindNearestProxyVertices(const TriangleMesh& mesh, const MeshProxy& proxy)
{
  std::vector<int> nearest(mesh.GetNumberOfVertices(), -1);
  for (int p = 0; p < proxy.Mesh.GetNumberOfVertices(); ++p)
  {
    nearest[proxy.NearestMeshVertex[p]] = p;
  }
  std::vector<double> distances(mesh.GetNumberOfVertices(), Infinity);
  EdgeGraphSearch search;
  search.Owner = &nearest;
  RunEdgeGraphDijkstra(mesh, proxy.NearestMeshVertex, distances, search);
  return nearest;
}

ProminentSegmentationResult TransferProxySegmentation(const TriangleMesh& mesh,
  const MeshProxy& proxy, const std::vector<int>& nearestProxyVertex,
  const ProminentSegmentationResult& proxySegmentation, const Eigen::MatrixX3d& proxyEmbedding,
  Eigen::MatrixX3d& embedding, const ParallelFor& parallelFor)
{
  // The figures of the whole shape are the proxy's; every per-vertex field is replaced below.
  ProminentSegmentationResult result = proxySegmentation;

  const int numberOfVertices = mesh.GetNumberOfVertices();
  const bool hasEmbedding = proxyEmbedding.rows() == proxy.Mesh.GetNumberOfVertices();
  result.SegmentIds.assign(numberOfVertices, 0);
  result.GeodesicSums.assign(numberOfVertices, 0.0);
  embedding.resize(hasEmbedding ? numberOfVertices : 0, 3);
  // In blocks of vertices: the parallel-for may hand out one index at a time.
  constexpr std::int64_t BlockSize = 4096;
  const std::int64_t numberOfBlocks = (numberOfVertices + BlockSize - 1) / BlockSize;
  RunParallelFor(parallelFor, numberOfBlocks,
    [&](std::int64_t firstBlock, std::int64_t lastBlock)
    {
      const std::int64_t end = std::min<std::int64_t>(lastBlock * BlockSize, numberOfVertices);
      for (std::int64_t v = firstBlock * BlockSize; v < end; ++v)
      {
        const int vertex = static_cast<int>(v);
        const ProxyLocation location =
          LocateOnProxy(proxy.Mesh, nearestProxyVertex[vertex], mesh.GetPoint(vertex));
        result.SegmentIds[vertex] =
          proxySegmentation.SegmentIds[location.Corners[location.NearestCorner]];
        double sum = 0.0;
        Eigen::RowVector3d row = Eigen::RowVector3d::Zero();
        for (int k = 0; k < 3; ++k)
        {
          sum += location.Weights[k] * proxySegmentation.GeodesicSums[location.Corners[k]];
          if (hasEmbedding)
          {
            row += location.Weights[k] * proxyEmbedding.row(location.Corners[k]);
          }
        }
        result.GeodesicSums[vertex] = sum;
        if (hasEmbedding)
        {
          embedding.row(vertex) = row;
        }
      }
    });

  result.FeaturePointFlags.assign(numberOfVertices, 0);
  auto toMesh = [&proxy](const std::vector<int>& proxyIds)
  {
    std::vector<int> ids;
    for (int id : proxyIds)
    {
      ids.push_back(id < 0 ? id : proxy.NearestMeshVertex[id]);
    }
    return ids;
  };
  result.FeaturePointIds = toMesh(proxySegmentation.FeaturePointIds);
  result.DiscardedFeaturePointIds = toMesh(proxySegmentation.DiscardedFeaturePointIds);
  for (int i = 0; i < static_cast<int>(result.FeaturePointIds.size()); ++i)
  {
    const int id = result.FeaturePointIds[i];
    if (id >= 0)
    {
      // PF_i stays in its branch, wherever the labels' boundary fell.
      result.SegmentIds[id] = i + 1;
      result.FeaturePointFlags[id] = 1;
    }
  }
  for (int id : result.DiscardedFeaturePointIds)
  {
    if (id >= 0)
    {
      result.FeaturePointFlags[id] = 1;
    }
  }
  RemoveLabelSpikes(mesh, result.FeaturePointFlags, result.SegmentIds);
  MergeLabelIslands(mesh, result.NumberOfBranches, result.FeaturePointIds, result.SegmentIds);
  result.TriangleSegmentIds = ComputeTriangleSegmentIds(mesh, result.SegmentIds);
  result.ConnectingRing = ComputeConnectingRings(mesh, result.SegmentIds);
  result.NumberOfRings = CountConnectingRings(mesh, result.ConnectingRing, result.NumberOfBranches);
  return result;
}

} // namespace meshskeleton
