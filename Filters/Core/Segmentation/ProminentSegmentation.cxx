// SPDX-License-Identifier: BSD-3-Clause
#include "ProminentSegmentation.h"

#include "ConvexHull.h"
#include "GeodesicSolver.h"
#include "TriangleMesh.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <map>
#include <queue>

namespace meshskeleton
{
namespace
{

using Clock = std::chrono::steady_clock;

double SecondsSince(Clock::time_point start)
{
  return std::chrono::duration<double>(Clock::now() - start).count();
}

/// Connected pieces of the vertices with key(v) >= 0, two neighbours being connected when
/// their keys are equal. Writes the piece index of each such vertex to `piece` (-1 elsewhere)
/// and returns the vertex lists of the pieces.
template <typename Key>
std::vector<std::vector<int>> ConnectedPiecesByKey(
  const TriangleMesh& mesh, Key&& key, std::vector<int>& piece)
{
  const int count = mesh.GetNumberOfVertices();
  piece.assign(count, -1);
  std::vector<std::vector<int>> pieces;
  std::vector<int> stack;
  for (int seed = 0; seed < count; ++seed)
  {
    const int seedKey = piece[seed] >= 0 ? -1 : key(seed);
    if (seedKey < 0)
    {
      continue;
    }
    const int index = static_cast<int>(pieces.size());
    pieces.emplace_back();
    piece[seed] = index;
    stack.push_back(seed);
    while (!stack.empty())
    {
      const int vertex = stack.back();
      stack.pop_back();
      pieces.back().push_back(vertex);
      for (const int* n = mesh.NeighborsBegin(vertex); n != mesh.NeighborsEnd(vertex); ++n)
      {
        if (piece[*n] < 0 && key(*n) == seedKey)
        {
          piece[*n] = index;
          stack.push_back(*n);
        }
      }
    }
  }
  return pieces;
}

/// Connected pieces of the vertices with inside(v) true.
template <typename Inside>
std::vector<std::vector<int>> ConnectedPieces(
  const TriangleMesh& mesh, Inside&& inside, std::vector<int>& piece)
{
  return ConnectedPiecesByKey(
    mesh, [&](int v) { return inside(v) ? 0 : -1; }, piece);
}

/// Geodesic Voronoi cells of `sources` (labels cellLabels) restricted to the vertices with
/// label[v] == pieceLabel, by multi-source edge-graph Dijkstra; writes the cell label.
void SplitByEdgeDijkstra(const TriangleMesh& mesh, const std::vector<int>& sources,
  const std::vector<int>& cellLabels, int pieceLabel, std::vector<int>& label)
{
  const int count = mesh.GetNumberOfVertices();
  std::vector<double> distance(count, std::numeric_limits<double>::infinity());
  std::vector<int> owner(count, -1);
  using Entry = std::pair<double, int>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> queue;
  for (std::size_t s = 0; s < sources.size(); ++s)
  {
    distance[sources[s]] = 0.0;
    owner[sources[s]] = cellLabels[s];
    queue.emplace(0.0, sources[s]);
  }
  while (!queue.empty())
  {
    const auto [value, vertex] = queue.top();
    queue.pop();
    if (value > distance[vertex])
    {
      continue;
    }
    label[vertex] = owner[vertex];
    for (const int* n = mesh.NeighborsBegin(vertex); n != mesh.NeighborsEnd(vertex); ++n)
    {
      if (label[*n] != pieceLabel)
      {
        continue;
      }
      const double candidate = value + (mesh.GetPoint(*n) - mesh.GetPoint(vertex)).norm();
      if (candidate < distance[*n])
      {
        distance[*n] = candidate;
        owner[*n] = owner[vertex];
        queue.emplace(candidate, *n);
      }
    }
  }
}

/// Multi-source edge-graph Dijkstra from the vertices with label 0 (the core), over the mesh.
std::vector<double> DistanceFromCore(const TriangleMesh& mesh, const std::vector<int>& label)
{
  const int count = mesh.GetNumberOfVertices();
  std::vector<double> distance(count, std::numeric_limits<double>::infinity());
  using Entry = std::pair<double, int>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> queue;
  for (int v = 0; v < count; ++v)
  {
    if (label[v] == 0)
    {
      distance[v] = 0.0;
      queue.emplace(0.0, v);
    }
  }
  while (!queue.empty())
  {
    const auto [value, vertex] = queue.top();
    queue.pop();
    if (value > distance[vertex])
    {
      continue;
    }
    for (const int* n = mesh.NeighborsBegin(vertex); n != mesh.NeighborsEnd(vertex); ++n)
    {
      const double candidate = value + (mesh.GetPoint(*n) - mesh.GetPoint(vertex)).norm();
      if (candidate < distance[*n])
      {
        distance[*n] = candidate;
        queue.emplace(candidate, *n);
      }
    }
  }
  return distance;
}

/// Edge-graph distances from `source` to the vertices of `targets` (stops when all are met).
std::vector<double> DistancesToTargets(
  const TriangleMesh& mesh, int source, const std::vector<int>& targets)
{
  const int count = mesh.GetNumberOfVertices();
  std::vector<double> distance(count, std::numeric_limits<double>::infinity());
  std::vector<char> isTarget(count, 0);
  for (int t : targets)
  {
    isTarget[t] = 1;
  }
  std::size_t remaining = targets.size();
  using Entry = std::pair<double, int>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> queue;
  distance[source] = 0.0;
  queue.emplace(0.0, source);
  while (!queue.empty() && remaining > 0)
  {
    const auto [value, vertex] = queue.top();
    queue.pop();
    if (value > distance[vertex])
    {
      continue;
    }
    if (isTarget[vertex])
    {
      isTarget[vertex] = 0;
      --remaining;
    }
    for (const int* n = mesh.NeighborsBegin(vertex); n != mesh.NeighborsEnd(vertex); ++n)
    {
      const double candidate = value + (mesh.GetPoint(*n) - mesh.GetPoint(vertex)).norm();
      if (candidate < distance[*n])
      {
        distance[*n] = candidate;
        queue.emplace(candidate, *n);
      }
    }
  }
  std::vector<double> result;
  for (int t : targets)
  {
    result.push_back(distance[t]);
  }
  return result;
}

/// Step 3b (see ProminentSegmentationParameters::SeparateFeaturePoints): grows the core (label
/// 0) into each piece of the complement that holds several feature points, up to the gauge
/// level of the saddle where the first two of them meet, when that saddle lies near the core.
/// Returns the number of growths.
int SeparateFeaturePoints(const TriangleMesh& mesh, const std::vector<double>& gauge,
  const std::vector<int>& featureIndexOfVertex, double distanceRatio, double junctionRatio,
  std::vector<int>& label)
{
  const int count = mesh.GetNumberOfVertices();
  int separations = 0;
  std::vector<char> settled(count, 0); // pieces left to the Voronoi split, by a vertex
  std::vector<int> parent(count, -1);
  std::vector<int> features(count, 0); // feature points in the component, at its root
  std::vector<int> piece;
  auto find = [&](int v)
  {
    while (parent[v] != v)
    {
      v = parent[v] = parent[parent[v]];
    }
    return v;
  };
  // Each growth splits a piece, so there are fewer growths than feature points.
  for (int round = 0; round < count; ++round)
  {
    const auto pieces = ConnectedPieces(
      mesh, [&](int v) { return label[v] < 0; }, piece);
    std::vector<double> coreDistance;
    bool grown = false;
    for (const auto& vertices : pieces)
    {
      const int holding = static_cast<int>(std::count_if(
        vertices.begin(), vertices.end(), [&](int v) { return featureIndexOfVertex[v] >= 0; }));
      if (holding < 2 || settled[vertices.front()])
      {
        continue;
      }
      // Sweep the piece by increasing gauge (from the tips inwards) with a union-find; the
      // first vertex joining two components that both hold a feature point is the saddle.
      std::vector<int> order = vertices;
      std::sort(order.begin(), order.end(),
        [&](int a, int b) { return gauge[a] < gauge[b] || (gauge[a] == gauge[b] && a < b); });
      int saddle = -1;
      int rootA = -1;
      int rootB = -1;
      for (int v : order)
      {
        parent[v] = v;
        features[v] = featureIndexOfVertex[v] >= 0 ? 1 : 0;
        for (const int* n = mesh.NeighborsBegin(v); n != mesh.NeighborsEnd(v) && saddle < 0; ++n)
        {
          if (parent[*n] < 0 || label[*n] >= 0)
          {
            continue;
          }
          const int a = find(v);
          const int b = find(*n);
          if (a == b)
          {
            continue;
          }
          if (features[a] > 0 && features[b] > 0)
          {
            saddle = v;
            rootA = a;
            rootB = b;
            break;
          }
          parent[a] = b;
          features[b] += features[a];
        }
        if (saddle >= 0)
        {
          break;
        }
      }
      // Nearest feature point of each of the two meeting components.
      std::vector<int> sideA, sideB;
      if (saddle >= 0)
      {
        for (int v : vertices)
        {
          if (featureIndexOfVertex[v] >= 0 && parent[v] >= 0)
          {
            const int root = find(v);
            if (root == rootA)
            {
              sideA.push_back(v);
            }
            else if (root == rootB)
            {
              sideB.push_back(v);
            }
          }
        }
      }
      for (int v : vertices)
      {
        parent[v] = -1;
        features[v] = 0;
      }
      if (saddle < 0 || sideA.empty() || sideB.empty())
      {
        settled[vertices.front()] = 1;
        continue;
      }
      // Grow only when the saddle is nearer to the core than to the feature points of both
      // sides: two limbs leaving the core (legs meeting at the crotch), not a small feature on
      // a limb (an ear on the head, the elbow of a folded limb), which the Voronoi split and
      // the joining of step 4 handle.
      if (coreDistance.empty())
      {
        coreDistance = DistanceFromCore(mesh, label);
      }
      const std::vector<double> toA = DistancesToTargets(mesh, saddle, sideA);
      const std::vector<double> toB = DistancesToTargets(mesh, saddle, sideB);
      const double nearest = std::min(
        *std::min_element(toA.begin(), toA.end()), *std::min_element(toB.begin(), toB.end()));
      const double ratio = holding >= 3 ? junctionRatio : distanceRatio;
      if (coreDistance[saddle] > ratio * nearest)
      {
        settled[vertices.front()] = 1;
        continue;
      }
      // The part of the piece at or above the saddle's level that touches the core joins it.
      const double level = gauge[saddle];
      std::vector<int> stack;
      for (int v : vertices)
      {
        if (gauge[v] < level)
        {
          continue;
        }
        for (const int* n = mesh.NeighborsBegin(v); n != mesh.NeighborsEnd(v); ++n)
        {
          if (label[*n] == 0)
          {
            label[v] = 0;
            stack.push_back(v);
            break;
          }
        }
      }
      while (!stack.empty())
      {
        const int v = stack.back();
        stack.pop_back();
        for (const int* n = mesh.NeighborsBegin(v); n != mesh.NeighborsEnd(v); ++n)
        {
          if (label[*n] < 0 && piece[*n] == piece[v] && gauge[*n] >= level)
          {
            label[*n] = 0;
            stack.push_back(*n);
          }
        }
      }
      if (label[saddle] != 0)
      {
        // The saddle's level set does not reach the core: undo, leave it to the Voronoi split.
        for (int v : vertices)
        {
          label[v] = -1;
        }
        settled[vertices.front()] = 1;
        continue;
      }
      ++separations;
      grown = true;
    }
    if (!grown)
    {
      break;
    }
  }
  return separations;
}

} // namespace

ProminentSegmentationParameters MakeProminentSegmentationParameters(MirrorMethod mirror)
{
  ProminentSegmentationParameters parameters;
  parameters.Mirror = mirror;
  if (mirror == MirrorMethod::Inversion)
  {
    parameters.CoreTolerance = 0.05;
    parameters.SeparateFeaturePoints = false;
  }
  return parameters;
}

ProminentSegmentationResult ComputeProminentSegmentation(const TriangleMesh& mesh,
  const Eigen::MatrixX3d& embedding, const Eigen::MatrixXf& landmarkDistances,
  const GeodesicSolver* solver, const ProminentSegmentationParameters& parameters)
{
  ProminentSegmentationResult result;
  const int count = mesh.GetNumberOfVertices();

  // ---- Steps 1-2: geodesic sums and feature points PF_i ------------------------------------
  auto start = Clock::now();
  const FeaturePointResult features =
    ComputeFeaturePoints(mesh, embedding, landmarkDistances, parameters.FeaturePoints);
  if (!features.Success)
  {
    result.Error = features.Error;
    return result;
  }
  result.GeodesicSums = features.GeodesicSums;
  result.NeighbourhoodRadius = features.NeighbourhoodRadius;
  result.FeatureSeconds = SecondsSince(start);

  // ---- Step 3: core SC_MDS by spherical mirroring -------------------------------------------
  start = Clock::now();
  const std::vector<double> areas = mesh.ComputeVertexAreas();
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  double totalArea = 0.0;
  for (int i = 0; i < count; ++i)
  {
    centre += areas[i] * embedding.row(i).transpose();
    totalArea += areas[i];
  }
  centre /= totalArea;
  const double largest = (embedding.rowwise() - centre.transpose()).rowwise().norm().maxCoeff();
  const double radius = parameters.MirrorRadiusFactor * largest;
  result.MirrorCentre = centre;
  result.MirrorRadius = radius;
  Eigen::MatrixX3d mirrored(count, 3);
  for (int i = 0; i < count; ++i)
  {
    const Eigen::Vector3d offset = embedding.row(i).transpose() - centre;
    // A point at the centre itself would go to infinity; 1e-9 R keeps it finite, outermost.
    const double squared = std::max(offset.squaredNorm(), 1e-18 * radius * radius);
    const double scale = parameters.Mirror == MirrorMethod::Inversion
      ? radius * radius / squared
      : (2.0 * radius - std::sqrt(squared)) / std::sqrt(squared);
    mirrored.row(i) = (centre + offset * scale).transpose();
  }
  ConvexHullParameters hullParameters;
  hullParameters.ComputeFacetPlanes =
    parameters.CoreTolerance > 0.0 || parameters.SeparateFeaturePoints;
  const ConvexHullResult mirrorHull = ComputeConvexHullVertices(mirrored, hullParameters);
  if (!mirrorHull.Success)
  {
    result.Error = "convex hull of the mirrored points: " + mirrorHull.Error;
    return result;
  }
  std::vector<char> candidate(count, 0);
  for (int vertex : mirrorHull.VertexIds)
  {
    candidate[vertex] = 1;
  }
  std::vector<double> gauge; // empty when not computed
  if (parameters.CoreTolerance > 0.0 || parameters.SeparateFeaturePoints)
  {
    // Breadth-first order on the mesh: each gauge query starts from its parent's facet.
    std::vector<int> order;
    std::vector<int> parent(count, -2);
    order.reserve(count);
    for (int root = 0; root < count; ++root)
    {
      if (parent[root] != -2)
      {
        continue;
      }
      parent[root] = -1;
      order.push_back(root);
      for (std::size_t next = order.size() - 1; next < order.size(); ++next)
      {
        const int vertex = order[next];
        for (const int* n = mesh.NeighborsBegin(vertex); n != mesh.NeighborsEnd(vertex); ++n)
        {
          if (parent[*n] == -2)
          {
            parent[*n] = vertex;
            order.push_back(*n);
          }
        }
      }
    }
    gauge = ComputeHullGauge(mirrorHull, centre, mirrored, order, parent);
    // Empty when the centre is not inside the mirrored hull: hull vertices only.
    for (std::size_t i = 0; i < gauge.size(); ++i)
    {
      candidate[i] = candidate[i] || gauge[i] >= 1.0 - parameters.CoreTolerance;
    }
  }
  result.NumberOfCoreCandidates =
    static_cast<int>(std::count(candidate.begin(), candidate.end(), 1));
  std::vector<int> piece;
  const auto candidatePieces = ConnectedPieces(
    mesh, [&](int v) { return candidate[v] != 0; }, piece);
  std::size_t largestPiece = 0;
  for (std::size_t p = 1; p < candidatePieces.size(); ++p)
  {
    if (candidatePieces[p].size() > candidatePieces[largestPiece].size())
    {
      largestPiece = p;
    }
  }
  // label: 0 core, -1 not yet assigned, b >= 1 branch b (feature index + 1 until renumbered).
  std::vector<int>& label = result.SegmentIds;
  label.assign(count, -1);
  if (!candidatePieces.empty())
  {
    for (int vertex : candidatePieces[largestPiece])
    {
      label[vertex] = 0;
    }
  }
  const std::vector<int>& featureIds = features.FeaturePointIds;
  std::vector<int> featureIndexOfVertex(count, -1);
  for (std::size_t f = 0; f < featureIds.size(); ++f)
  {
    featureIndexOfVertex[featureIds[f]] = static_cast<int>(f);
  }
  if (parameters.SeparateFeaturePoints && !gauge.empty() && !candidatePieces.empty())
  {
    result.NumberOfSeparations = SeparateFeaturePoints(mesh, gauge, featureIndexOfVertex,
      parameters.SeparationDistanceRatio, parameters.SeparationJunctionRatio, label);
  }
  result.CoreSeconds = SecondsSince(start);

  // ---- Step 4: branches S_i -----------------------------------------------------------------
  start = Clock::now();
  const auto pieces = ConnectedPieces(
    mesh, [&](int v) { return label[v] < 0; }, piece);
  // Featureless pieces are marked -2 - pieceIndex until absorbed.
  for (std::size_t p = 0; p < pieces.size(); ++p)
  {
    std::vector<int> inside;
    for (int vertex : pieces[p])
    {
      if (featureIndexOfVertex[vertex] >= 0)
      {
        inside.push_back(featureIndexOfVertex[vertex]);
      }
    }
    std::sort(inside.begin(), inside.end());
    if (inside.size() == 1)
    {
      for (int vertex : pieces[p])
      {
        label[vertex] = inside[0] + 1;
      }
      continue;
    }
    const int pieceLabel = -2 - static_cast<int>(p);
    for (int vertex : pieces[p])
    {
      label[vertex] = pieceLabel;
    }
    if (inside.empty())
    {
      continue;
    }
    // Several feature points: geodesic Voronoi cells inside the piece.
    std::vector<int> sources;
    std::vector<int> cellLabels;
    for (int f : inside)
    {
      sources.push_back(featureIds[f]);
      cellLabels.push_back(f + 1);
    }
    if (solver)
    {
      std::vector<std::vector<double>> rows;
      for (int source : sources)
      {
        rows.push_back(solver->Compute({ source }));
      }
      for (int vertex : pieces[p])
      {
        std::size_t best = 0;
        for (std::size_t s = 1; s < rows.size(); ++s)
        {
          best = rows[s][vertex] < rows[best][vertex] ? s : best;
        }
        label[vertex] = cellLabels[best];
      }
    }
    else
    {
      SplitByEdgeDijkstra(mesh, sources, cellLabels, pieceLabel, label);
    }
    // Each cell keeps the part connected to its feature point; the rest is a fragment.
    for (std::size_t s = 0; s < sources.size(); ++s)
    {
      std::vector<int> cellPiece;
      const int cellLabel = cellLabels[s];
      ConnectedPieces(
        mesh, [&](int v) { return label[v] == cellLabel; }, cellPiece);
      const int kept = cellPiece[sources[s]];
      for (int vertex : pieces[p])
      {
        if (label[vertex] == cellLabel && cellPiece[vertex] != kept)
        {
          label[vertex] = pieceLabel;
        }
      }
    }
  }

  // Absorb featureless pieces (label <= -2) into the neighbour sharing most edges.
  for (bool changed = true; changed;)
  {
    changed = false;
    std::vector<int> fragmentPiece;
    const auto fragments = ConnectedPieces(
      mesh, [&](int v) { return label[v] <= -2; }, fragmentPiece);
    for (const auto& fragment : fragments)
    {
      std::map<int, int> sharedEdges;
      for (int vertex : fragment)
      {
        for (const int* n = mesh.NeighborsBegin(vertex); n != mesh.NeighborsEnd(vertex); ++n)
        {
          if (label[*n] >= 0)
          {
            ++sharedEdges[label[*n]];
          }
        }
      }
      if (sharedEdges.empty())
      {
        continue;
      }
      // std::map iterates by increasing label: the core (0) wins ties.
      int best = sharedEdges.begin()->first;
      for (const auto& [neighbour, edges] : sharedEdges)
      {
        best = edges > sharedEdges[best] ? neighbour : best;
      }
      for (int vertex : fragment)
      {
        label[vertex] = best;
      }
      changed = true;
    }
  }
  for (int& value : label)
  {
    value = value < 0 ? 0 : value; // an isolated fragment (disconnected mesh) goes to the core
  }

  // A branch that shares more edges with another branch than with the core (a Voronoi cell
  // beyond another one, e.g. the tip of a folded limb whose elbow is a feature point too) joins
  // that branch; the joined branch keeps the feature point of larger sum (renumbering below).
  for (bool changed = true; changed;)
  {
    changed = false;
    std::map<int, std::map<int, int>> sharedEdges; // branch -> neighbour label -> edges
    for (int v = 0; v < count; ++v)
    {
      if (label[v] <= 0)
      {
        continue;
      }
      std::map<int, int>& neighbours = sharedEdges[label[v]];
      for (const int* n = mesh.NeighborsBegin(v); n != mesh.NeighborsEnd(v); ++n)
      {
        if (label[*n] != label[v])
        {
          ++neighbours[label[*n]];
        }
      }
    }
    for (const auto& [branch, neighbours] : sharedEdges)
    {
      int best = -1;
      int bestEdges = 0;
      for (const auto& [neighbour, edges] : neighbours)
      {
        if (neighbour > 0 && edges > bestEdges)
        {
          best = neighbour;
          bestEdges = edges;
        }
      }
      const auto core = neighbours.find(0);
      if (best < 0 ||
        (core != neighbours.end() && core->second >= parameters.BranchJoinRatio * bestEdges))
      {
        continue;
      }
      std::replace(label.begin(), label.end(), branch, best);
      changed = true;
      break; // neighbourhoods changed: recount
    }
  }

  // Each branch absorbs the featureless parts of its complement that do not reach the core.
  for (std::size_t f = 0; f < featureIds.size(); ++f)
  {
    const int branch = static_cast<int>(f) + 1;
    std::vector<int> complementPiece;
    const auto complement = ConnectedPieces(
      mesh, [&](int v) { return label[v] != branch; }, complementPiece);
    if (complement.size() < 2)
    {
      continue;
    }
    for (const auto& part : complement)
    {
      const bool reachesCore =
        std::any_of(part.begin(), part.end(), [&](int v) { return label[v] == 0; });
      const bool holdsFeature =
        std::any_of(part.begin(), part.end(), [&](int v) { return featureIndexOfVertex[v] >= 0; });
      if (!reachesCore && !holdsFeature)
      {
        for (int vertex : part)
        {
          label[vertex] = branch;
        }
      }
    }
  }

  // Renumber branches 1..k by decreasing feature sum (the order of featureIds): a branch's
  // feature point PF_i is the feature point of largest sum inside it; other feature points in
  // it (joined branches) and feature points in the core are discarded.
  std::vector<int> newLabel(featureIds.size() + 1, 0);
  for (std::size_t f = 0; f < featureIds.size(); ++f)
  {
    const int branch = label[featureIds[f]];
    if (branch > 0 && newLabel[branch] == 0)
    {
      newLabel[branch] = ++result.NumberOfBranches;
      result.FeaturePointIds.push_back(featureIds[f]);
      result.FeaturePointSums.push_back(features.FeaturePointSums[f]);
      result.FeaturePointProminences.push_back(features.FeaturePointProminences[f]);
    }
    else
    {
      result.DiscardedFeaturePointIds.push_back(featureIds[f]);
    }
  }
  for (int& value : label)
  {
    value = newLabel[value];
  }

  // Outputs: feature flags, connecting rings LOOP_i, ring counts, triangle labels.
  result.FeaturePointFlags.assign(count, 0);
  for (int vertex : result.FeaturePointIds)
  {
    result.FeaturePointFlags[vertex] = 1;
  }
  result.ConnectingRing.assign(count, 0);
  for (int v = 0; v < count; ++v)
  {
    if (label[v] == 0)
    {
      continue;
    }
    for (const int* n = mesh.NeighborsBegin(v); n != mesh.NeighborsEnd(v); ++n)
    {
      if (label[*n] == 0)
      {
        result.ConnectingRing[v] = label[v];
        break;
      }
    }
  }
  result.NumberOfRings.assign(result.NumberOfBranches, 0);
  std::vector<int> ringPiece;
  const auto rings = ConnectedPiecesByKey(
    mesh, [&](int v) { return result.ConnectingRing[v] > 0 ? result.ConnectingRing[v] : -1; },
    ringPiece);
  for (const auto& ring : rings)
  {
    ++result.NumberOfRings[result.ConnectingRing[ring.front()] - 1];
  }
  result.TriangleSegmentIds.resize(mesh.GetNumberOfTriangles());
  for (int t = 0; t < mesh.GetNumberOfTriangles(); ++t)
  {
    const auto& corners = mesh.GetTriangle(t);
    const int a = label[corners[0]];
    const int b = label[corners[1]];
    const int c = label[corners[2]];
    result.TriangleSegmentIds[t] = (a == b || a == c) ? a : (b == c ? b : std::min({ a, b, c }));
  }
  result.BranchSeconds = SecondsSince(start);
  result.Success = true;
  return result;
}

} // namespace meshskeleton
