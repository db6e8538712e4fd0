// SPDX-License-Identifier: BSD-3-Clause
#include "ProminentSegmentation.h"

#include "ConvexHull.h"
#include "EdgeGraphDijkstra.h"
#include "GeodesicSolver.h"
#include "Infinity.h"
#include "MeshComponents.h"
#include "Timer.h"
#include "TriangleMesh.h"

#include <algorithm>
#include <cmath>
#include <map>

namespace meshskeleton
{
namespace
{

/// Connected pieces (through mesh edges) of the vertices with inside(v) true. Writes the piece
/// index of each such vertex to `piece` (-1 elsewhere) and returns the vertex lists of the
/// pieces.
template <typename Inside>
std::vector<std::vector<int>> ConnectedPieces(
  const TriangleMesh& mesh, Inside&& inside, std::vector<int>& piece)
{
  const int count = mesh.GetNumberOfVertices();
  piece.assign(count, -1);
  std::vector<std::vector<int>> pieces;
  std::vector<int> stack;
  for (int seed = 0; seed < count; ++seed)
  {
    if (piece[seed] >= 0 || !inside(seed))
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
        if (piece[*n] < 0 && inside(*n))
        {
          piece[*n] = index;
          stack.push_back(*n);
        }
      }
    }
  }
  return pieces;
}

// ---- Step 3: the core SC_MDS by spherical mirroring ---------------------------------------

/// c: the area-weighted centroid of S_MDS.
Eigen::Vector3d ComputeMirrorCenter(const TriangleMesh& mesh, const Eigen::MatrixX3d& embedding)
{
  const std::vector<double> areas = mesh.ComputeVertexAreas();
  Eigen::Vector3d center = Eigen::Vector3d::Zero();
  double totalArea = 0.0;
  for (int i = 0; i < mesh.GetNumberOfVertices(); ++i)
  {
    center += areas[i] * embedding.row(i).transpose();
    totalArea += areas[i];
  }
  return center / totalArea;
}

/// Every row of `embedding` mirrored in the sphere of `radius` about `center` (see the header's
/// step 3).
Eigen::MatrixX3d MirrorPoints(const Eigen::MatrixX3d& embedding, const Eigen::Vector3d& center,
  double radius, MirrorMethod mirror)
{
  Eigen::MatrixX3d mirrored(embedding.rows(), 3);
  for (Eigen::Index i = 0; i < embedding.rows(); ++i)
  {
    const Eigen::Vector3d offset = embedding.row(i).transpose() - center;
    // A point at the center itself would go to infinity; 1e-9 R keeps it finite, outermost.
    const double squared = std::max(offset.squaredNorm(), 1e-18 * radius * radius);
    const double scale = mirror == MirrorMethod::Inversion
      ? radius * radius / squared
      : (2.0 * radius - std::sqrt(squared)) / std::sqrt(squared);
    mirrored.row(i) = (center + offset * scale).transpose();
  }
  return mirrored;
}

/// Breadth-first order of the mesh's vertices (component by component) and each one's parent
/// in it (-1 for the roots).
void ComputeBreadthFirstOrder(
  const TriangleMesh& mesh, std::vector<int>& order, std::vector<int>& parent)
{
  const int count = mesh.GetNumberOfVertices();
  order.clear();
  order.reserve(count);
  parent.assign(count, -2); // -2: not reached yet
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
}

/// The core candidates: the vertices whose mirror is a hull vertex or, when `gauge` is not
/// empty, lies within `coreTolerance` of the hull.
std::vector<char> FindCoreCandidates(int count, const ConvexHullResult& mirrorHull,
  const std::vector<double>& gauge, double coreTolerance)
{
  std::vector<char> candidate(count, 0);
  for (int vertex : mirrorHull.VertexIds)
  {
    candidate[vertex] = 1;
  }
  for (std::size_t i = 0; i < gauge.size(); ++i)
  {
    candidate[i] = candidate[i] || gauge[i] >= 1.0 - coreTolerance;
  }
  return candidate;
}

/// Labels the largest connected piece of the candidates as the core (0), every other vertex
/// -1 (all of them when there is no candidate).
void LabelLargestCandidatePiece(
  const TriangleMesh& mesh, const std::vector<char>& candidate, std::vector<int>& label)
{
  std::vector<int> piece;
  const auto pieces = ConnectedPieces(
    mesh, [&](int v) { return candidate[v] != 0; }, piece);
  label.assign(mesh.GetNumberOfVertices(), -1);
  if (pieces.empty())
  {
    return;
  }
  std::size_t largest = 0;
  for (std::size_t p = 1; p < pieces.size(); ++p)
  {
    if (pieces[p].size() > pieces[largest].size())
    {
      largest = p;
    }
  }
  for (int vertex : pieces[largest])
  {
    label[vertex] = 0;
  }
}

/// Step 3: mirrors S_MDS, hulls it and labels the core (label 0; -1 elsewhere). Sets the
/// result's mirror sphere and candidate count; `gauge` gets ComputeHullGauge's values when the
/// parameters need them (empty otherwise, or when the center is not inside the mirrored hull).
/// Returns false with result.Error when the hull fails.
bool ComputeCore(const TriangleMesh& mesh, const Eigen::MatrixX3d& embedding,
  const ProminentSegmentationParameters& parameters, ProminentSegmentationResult& result,
  std::vector<double>& gauge)
{
  const int count = mesh.GetNumberOfVertices();
  const Eigen::Vector3d center = ComputeMirrorCenter(mesh, embedding);
  const double largest = (embedding.rowwise() - center.transpose()).rowwise().norm().maxCoeff();
  const double radius = parameters.MirrorRadiusFactor * largest;
  result.MirrorCenter = center;
  result.MirrorRadius = radius;
  const Eigen::MatrixX3d mirrored = MirrorPoints(embedding, center, radius, parameters.Mirror);
  const bool needsGauge = parameters.CoreTolerance > 0.0 || parameters.SeparateFeaturePoints;
  ConvexHullParameters hullParameters;
  hullParameters.ComputeFacetPlanes = needsGauge;
  const ConvexHullResult mirrorHull = ComputeConvexHullVertices(mirrored, hullParameters);
  if (!mirrorHull.Success)
  {
    result.Error = "convex hull of the mirrored points: " + mirrorHull.Error;
    return false;
  }
  gauge.clear();
  if (needsGauge)
  {
    // Breadth-first order on the mesh: each gauge query starts from its parent's facet.
    std::vector<int> order;
    std::vector<int> parent;
    ComputeBreadthFirstOrder(mesh, order, parent);
    gauge = ComputeHullGauge(mirrorHull, center, mirrored, order, parent);
  }
  const std::vector<char> candidate =
    FindCoreCandidates(count, mirrorHull, gauge, parameters.CoreTolerance);
  result.NumberOfCoreCandidates =
    static_cast<int>(std::count(candidate.begin(), candidate.end(), 1));
  LabelLargestCandidatePiece(mesh, candidate, result.SegmentIds);
  return true;
}

// ---- Step 3b: separation of feature points that share a piece ------------------------------

/// The union-find of step 3b's sweep, over the whole mesh but used on one piece at a time.
struct PieceSweep
{
  explicit PieceSweep(int count)
    : Parent(count, -1)
    , Features(count, 0)
  {
  }
  int Find(int v)
  {
    while (this->Parent[v] != v)
    {
      v = this->Parent[v] = this->Parent[this->Parent[v]];
    }
    return v;
  }
  std::vector<int> Parent;   ///< -1: not swept
  std::vector<int> Features; ///< feature points in the component, at its root
};

/// Where the first two components of a piece holding feature points meet, and their feature
/// points.
struct Saddle
{
  int Vertex = -1;
  std::vector<int> SideA;
  std::vector<int> SideB;
};

/// Sweeps the piece `vertices` by increasing gauge (from the tips inwards) with a union-find;
/// the first vertex joining two components that both hold a feature point is the saddle.
/// Leaves `sweep` reset.
Saddle FindSaddle(const TriangleMesh& mesh, const std::vector<double>& gauge,
  const std::vector<int>& featureIndexOfVertex, const std::vector<int>& label,
  const std::vector<int>& vertices, PieceSweep& sweep)
{
  std::vector<int> order = vertices;
  std::sort(order.begin(), order.end(),
    [&](int a, int b) { return gauge[a] < gauge[b] || (gauge[a] == gauge[b] && a < b); });
  Saddle saddle;
  int rootA = -1;
  int rootB = -1;
  for (int v : order)
  {
    sweep.Parent[v] = v;
    sweep.Features[v] = featureIndexOfVertex[v] >= 0 ? 1 : 0;
    for (const int* n = mesh.NeighborsBegin(v); n != mesh.NeighborsEnd(v) && saddle.Vertex < 0; ++n)
    {
      if (sweep.Parent[*n] < 0 || label[*n] >= 0)
      {
        continue;
      }
      const int a = sweep.Find(v);
      const int b = sweep.Find(*n);
      if (a == b)
      {
        continue;
      }
      if (sweep.Features[a] > 0 && sweep.Features[b] > 0)
      {
        saddle.Vertex = v;
        rootA = a;
        rootB = b;
        break;
      }
      sweep.Parent[a] = b;
      sweep.Features[b] += sweep.Features[a];
    }
    if (saddle.Vertex >= 0)
    {
      break;
    }
  }
  if (saddle.Vertex >= 0)
  {
    for (int v : vertices)
    {
      if (featureIndexOfVertex[v] >= 0 && sweep.Parent[v] >= 0)
      {
        const int root = sweep.Find(v);
        if (root == rootA)
        {
          saddle.SideA.push_back(v);
        }
        else if (root == rootB)
        {
          saddle.SideB.push_back(v);
        }
      }
    }
  }
  for (int v : vertices)
  {
    sweep.Parent[v] = -1;
    sweep.Features[v] = 0;
  }
  return saddle;
}

/// Edge-graph distance from `source` to the nearest of `targets` (+inf when none is reached):
/// the search stops at the first target it settles.
double DistanceToNearestTarget(
  const TriangleMesh& mesh, int source, const std::vector<int>& targets)
{
  const int count = mesh.GetNumberOfVertices();
  std::vector<char> isTarget(count, 0);
  for (int t : targets)
  {
    isTarget[t] = 1;
  }
  double nearest = Infinity;
  EdgeGraphSearch search;
  search.Settle = [&](int vertex, double distance)
  {
    if (isTarget[vertex])
    {
      nearest = distance;
      return false;
    }
    return true;
  };
  std::vector<double> distance(count, Infinity);
  RunEdgeGraphDijkstra(mesh, { source }, distance, search);
  return nearest;
}

/// Edge-graph distances from the core (label 0) over the whole mesh.
std::vector<double> ComputeDistancesFromCore(
  const TriangleMesh& mesh, const std::vector<int>& label)
{
  std::vector<int> core;
  for (int v = 0; v < mesh.GetNumberOfVertices(); ++v)
  {
    if (label[v] == 0)
    {
      core.push_back(v);
    }
  }
  return ComputeEdgeGraphDistances(mesh, core);
}

/// Grows the core into the part of the piece `vertices` (piece index `piece`) at or above the
/// saddle's gauge level that touches the core. Returns false, leaving the piece unassigned (-1),
/// when that part does not reach the saddle.
bool GrowCoreToSaddleLevel(const TriangleMesh& mesh, const std::vector<double>& gauge,
  const std::vector<int>& piece, const std::vector<int>& vertices, int saddle,
  std::vector<int>& label)
{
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
  if (label[saddle] == 0)
  {
    return true;
  }
  for (int v : vertices)
  {
    label[v] = -1;
  }
  return false;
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
  PieceSweep sweep(count);
  std::vector<int> piece;
  // Each growth splits a piece, so there are fewer growths than feature points.
  for (int round = 0; round < count; ++round)
  {
    const auto pieces = ConnectedPieces(
      mesh, [&](int v) { return label[v] < 0; }, piece);
    std::vector<double> coreDistance; // of the core as the round found it
    bool grown = false;
    for (const auto& vertices : pieces)
    {
      const int holding = static_cast<int>(std::count_if(
        vertices.begin(), vertices.end(), [&](int v) { return featureIndexOfVertex[v] >= 0; }));
      if (holding < 2 || settled[vertices.front()])
      {
        continue;
      }
      const Saddle saddle = FindSaddle(mesh, gauge, featureIndexOfVertex, label, vertices, sweep);
      if (saddle.Vertex < 0 || saddle.SideA.empty() || saddle.SideB.empty())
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
        coreDistance = ComputeDistancesFromCore(mesh, label);
      }
      const double nearest = std::min(DistanceToNearestTarget(mesh, saddle.Vertex, saddle.SideA),
        DistanceToNearestTarget(mesh, saddle.Vertex, saddle.SideB));
      const double ratio = holding >= 3 ? junctionRatio : distanceRatio;
      if (coreDistance[saddle.Vertex] > ratio * nearest ||
        !GrowCoreToSaddleLevel(mesh, gauge, piece, vertices, saddle.Vertex, label))
      {
        // Too far from the core, or the saddle's level set does not reach the core: left to
        // the Voronoi split.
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

// ---- Step 4: the branches S_i ---------------------------------------------------------------

/// Geodesic Voronoi cells of `sources` (labels cellLabels) restricted to the vertices with
/// label[v] == pieceLabel, by multi-source edge-graph Dijkstra; writes the cell label.
void SplitByEdgeDijkstra(const TriangleMesh& mesh, const std::vector<int>& sources,
  const std::vector<int>& cellLabels, int pieceLabel, std::vector<int>& label)
{
  std::vector<int> owner(mesh.GetNumberOfVertices(), -1);
  for (std::size_t s = 0; s < sources.size(); ++s)
  {
    owner[sources[s]] = cellLabels[s];
  }
  EdgeGraphSearch search;
  search.Owner = &owner;
  search.CanEnter = [&](int vertex, double) { return label[vertex] == pieceLabel; };
  search.Settle = [&](int vertex, double)
  {
    label[vertex] = owner[vertex];
    return true;
  };
  std::vector<double> distance(mesh.GetNumberOfVertices(), Infinity);
  RunEdgeGraphDijkstra(mesh, sources, distance, search);
}

/// The same cells from the solver's distances of each source over the whole mesh.
void SplitBySolverDistances(const GeodesicSolver& solver, const std::vector<int>& sources,
  const std::vector<int>& cellLabels, const std::vector<int>& vertices, std::vector<int>& label)
{
  std::vector<std::vector<double>> rows;
  for (int source : sources)
  {
    rows.push_back(solver.Compute({ source }));
  }
  for (int vertex : vertices)
  {
    std::size_t best = 0;
    for (std::size_t s = 1; s < rows.size(); ++s)
    {
      best = rows[s][vertex] < rows[best][vertex] ? s : best;
    }
    label[vertex] = cellLabels[best];
  }
}

/// Splits the piece `vertices` (labeled pieceLabel) holding the feature points of indices
/// `inside` (two or more) into their geodesic Voronoi cells (label index + 1); each cell keeps
/// the part connected to its feature point, the rest goes back to pieceLabel (a fragment).
void SplitIntoVoronoiCells(const TriangleMesh& mesh, const GeodesicSolver* solver,
  const std::vector<int>& featureIds, const std::vector<int>& inside,
  const std::vector<int>& vertices, int pieceLabel, std::vector<int>& label)
{
  std::vector<int> sources;
  std::vector<int> cellLabels;
  for (int f : inside)
  {
    sources.push_back(featureIds[f]);
    cellLabels.push_back(f + 1);
  }
  if (solver)
  {
    SplitBySolverDistances(*solver, sources, cellLabels, vertices, label);
  }
  else
  {
    SplitByEdgeDijkstra(mesh, sources, cellLabels, pieceLabel, label);
  }
  for (std::size_t s = 0; s < sources.size(); ++s)
  {
    std::vector<int> cellPiece;
    const int cellLabel = cellLabels[s];
    ConnectedPieces(
      mesh, [&](int v) { return label[v] == cellLabel; }, cellPiece);
    const int kept = cellPiece[sources[s]];
    for (int vertex : vertices)
    {
      if (label[vertex] == cellLabel && cellPiece[vertex] != kept)
      {
        label[vertex] = pieceLabel;
      }
    }
  }
}

/// Labels the pieces of the complement of the core: a piece holding one feature point becomes
/// its branch (feature index + 1), a piece holding several is split into Voronoi cells, a
/// featureless piece or fragment is marked -2 - (piece index) for AbsorbFeaturelessPieces.
void LabelComplementPieces(const TriangleMesh& mesh, const GeodesicSolver* solver,
  const std::vector<int>& featureIds, const std::vector<int>& featureIndexOfVertex,
  std::vector<int>& label)
{
  std::vector<int> piece;
  const auto pieces = ConnectedPieces(
    mesh, [&](int v) { return label[v] < 0; }, piece);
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
    if (!inside.empty())
    {
      SplitIntoVoronoiCells(mesh, solver, featureIds, inside, pieces[p], pieceLabel, label);
    }
  }
}

/// Absorbs the featureless pieces (label <= -2) into the neighboring segment they share most
/// edges with (the core on ties), repeatedly; what is left (a disconnected part) goes to the
/// core.
void AbsorbFeaturelessPieces(const TriangleMesh& mesh, std::vector<int>& label)
{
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
      for (const auto& [neighbor, edges] : sharedEdges)
      {
        best = edges > sharedEdges[best] ? neighbor : best;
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
}

/// A branch that shares more edges with another branch than with the core (a Voronoi cell
/// beyond another one, e.g. the tip of a folded limb whose elbow is a feature point too) joins
/// that branch; the joined branch keeps the feature point of larger sum (RenumberBranches).
void JoinBranchesBeyondBranches(
  const TriangleMesh& mesh, double branchJoinRatio, std::vector<int>& label)
{
  for (bool changed = true; changed;)
  {
    changed = false;
    std::map<int, std::map<int, int>> sharedEdges; // branch -> neighbor label -> edges
    for (int v = 0; v < mesh.GetNumberOfVertices(); ++v)
    {
      if (label[v] <= 0)
      {
        continue;
      }
      std::map<int, int>& neighbors = sharedEdges[label[v]];
      for (const int* n = mesh.NeighborsBegin(v); n != mesh.NeighborsEnd(v); ++n)
      {
        if (label[*n] != label[v])
        {
          ++neighbors[label[*n]];
        }
      }
    }
    for (const auto& [branch, neighbors] : sharedEdges)
    {
      int best = -1;
      int bestEdges = 0;
      for (const auto& [neighbor, edges] : neighbors)
      {
        if (neighbor > 0 && edges > bestEdges)
        {
          best = neighbor;
          bestEdges = edges;
        }
      }
      const auto core = neighbors.find(0);
      if (best < 0 || (core != neighbors.end() && core->second >= branchJoinRatio * bestEdges))
      {
        continue;
      }
      std::replace(label.begin(), label.end(), branch, best);
      changed = true;
      break; // neighborhoods changed: recount
    }
  }
}

/// Each branch absorbs the featureless parts of its complement that do not reach the core, so
/// that on a genus-0 mesh it is a disk.
void AbsorbEnclosedParts(const TriangleMesh& mesh, int numberOfFeatures,
  const std::vector<int>& featureIndexOfVertex, std::vector<int>& label)
{
  for (int branch = 1; branch <= numberOfFeatures; ++branch)
  {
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
}

/// Renumbers the branches 1..k by decreasing feature sum (the order of the feature points): a
/// branch's feature point PF_i is the feature point of largest sum inside it; other feature
/// points in it (joined branches) and feature points in the core are discarded.
void RenumberBranches(const FeaturePointResult& features, ProminentSegmentationResult& result)
{
  const std::vector<int>& featureIds = features.FeaturePointIds;
  std::vector<int>& label = result.SegmentIds;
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

std::vector<int> ComputeConnectingRings(const TriangleMesh& mesh, const std::vector<int>& labels)
{
  const int count = mesh.GetNumberOfVertices();
  std::vector<int> ring(count, 0);
  for (int v = 0; v < count; ++v)
  {
    if (labels[v] <= 0)
    {
      continue;
    }
    for (const int* n = mesh.NeighborsBegin(v); n != mesh.NeighborsEnd(v); ++n)
    {
      if (labels[*n] == 0)
      {
        ring[v] = labels[v];
        break;
      }
    }
  }
  return ring;
}

std::vector<int> CountConnectingRings(
  const TriangleMesh& mesh, const std::vector<int>& connectingRing, int numberOfBranches)
{
  return CountLabelPieces(mesh, connectingRing, 1, numberOfBranches);
}

std::vector<int> ComputeTriangleSegmentIds(
  const TriangleMesh& mesh, const std::vector<int>& vertexLabels)
{
  std::vector<int> triangleLabels(mesh.GetNumberOfTriangles());
  for (int t = 0; t < mesh.GetNumberOfTriangles(); ++t)
  {
    const auto& corners = mesh.GetTriangle(t);
    const int a = vertexLabels[corners[0]];
    const int b = vertexLabels[corners[1]];
    const int c = vertexLabels[corners[2]];
    triangleLabels[t] = (a == b || a == c) ? a : (b == c ? b : std::min({ a, b, c }));
  }
  return triangleLabels;
}

ProminentSegmentationResult ComputeProminentSegmentation(const TriangleMesh& mesh,
  const Eigen::MatrixX3d& embedding, const Eigen::MatrixXf& landmarkDistances,
  const GeodesicSolver* solver, const ProminentSegmentationParameters& parameters)
{
  ProminentSegmentationResult result;
  const int count = mesh.GetNumberOfVertices();

  // Steps 1-2: geodesic sums and feature points PF_i.
  Timer timer;
  const FeaturePointResult features =
    ComputeFeaturePoints(mesh, embedding, landmarkDistances, parameters.FeaturePoints);
  if (!features.Success)
  {
    result.Error = features.Error;
    return result;
  }
  result.GeodesicSums = features.GeodesicSums;
  result.NeighborhoodRadius = features.NeighborhoodRadius;
  result.FeatureSeconds = timer.GetSeconds();

  // Step 3: the core SC_MDS (label 0: core, -1: not yet assigned, b >= 1: branch b, the
  // feature index + 1 until renumbered), and 3b: the separation of feature points.
  timer.Restart();
  std::vector<double> gauge;
  if (!ComputeCore(mesh, embedding, parameters, result, gauge))
  {
    return result;
  }
  std::vector<int>& label = result.SegmentIds;
  const std::vector<int>& featureIds = features.FeaturePointIds;
  std::vector<int> featureIndexOfVertex(count, -1);
  for (std::size_t f = 0; f < featureIds.size(); ++f)
  {
    featureIndexOfVertex[featureIds[f]] = static_cast<int>(f);
  }
  const bool hasCore = std::find(label.begin(), label.end(), 0) != label.end();
  if (parameters.SeparateFeaturePoints && !gauge.empty() && hasCore)
  {
    result.NumberOfSeparations = SeparateFeaturePoints(mesh, gauge, featureIndexOfVertex,
      parameters.SeparationDistanceRatio, parameters.SeparationJunctionRatio, label);
  }
  result.CoreSeconds = timer.GetSeconds();

  // Step 4: the branches S_i, their feature points and rings LOOP_i.
  timer.Restart();
  LabelComplementPieces(mesh, solver, featureIds, featureIndexOfVertex, label);
  AbsorbFeaturelessPieces(mesh, label);
  JoinBranchesBeyondBranches(mesh, parameters.BranchJoinRatio, label);
  AbsorbEnclosedParts(mesh, static_cast<int>(featureIds.size()), featureIndexOfVertex, label);
  RenumberBranches(features, result);
  result.FeaturePointFlags.assign(count, 0);
  for (int vertex : result.FeaturePointIds)
  {
    result.FeaturePointFlags[vertex] = 1;
  }
  result.ConnectingRing = ComputeConnectingRings(mesh, label);
  result.NumberOfRings = CountConnectingRings(mesh, result.ConnectingRing, result.NumberOfBranches);
  result.TriangleSegmentIds = ComputeTriangleSegmentIds(mesh, label);
  result.BranchSeconds = timer.GetSeconds();
  result.Success = true;
  return result;
}

} // namespace meshskeleton
