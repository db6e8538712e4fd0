// SPDX-License-Identifier: BSD-3-Clause
#include "BoundaryRefinement.h"

#include "EdgeGraphDijkstra.h"
#include "Infinity.h"
#include "MeshComponents.h"
#include "ProminentSegmentation.h"
#include "Timer.h"
#include "TriangleMesh.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <boost/graph/adjacency_list.hpp>
#include <boost/graph/boykov_kolmogorov_max_flow.hpp>
#include <cmath>
#include <string>
#include <utility>

namespace meshskeleton
{
namespace
{

/// The flow network of one band: band faces plus source and sink, each undirected dual edge as
/// two arcs that are each other's reverse (what boykov_kolmogorov_max_flow expects).
using FlowTraits = boost::adjacency_list_traits<boost::vecS, boost::vecS, boost::directedS>;
using FlowGraph =
  boost::adjacency_list<boost::vecS, boost::vecS, boost::directedS, boost::no_property,
    boost::property<boost::edge_capacity_t, double,
      boost::property<boost::edge_residual_capacity_t, double,
        boost::property<boost::edge_reverse_t, FlowTraits::edge_descriptor>>>>;

/// Face adjacency across edges: Neighbor[3 t + j] is the triangle across edge (c_j, c_{j+1})
/// of triangle t, or -1 on a boundary or non-manifold edge.
std::vector<int> ComputeFaceNeighbors(const TriangleMesh& mesh)
{
  const int count = mesh.GetNumberOfTriangles();
  std::vector<int> neighbors(3 * static_cast<std::size_t>(count), -1);
  for (int t = 0; t < count; ++t)
  {
    const auto& corners = mesh.GetTriangle(t);
    for (int j = 0; j < 3; ++j)
    {
      const int a = corners[j];
      const int b = corners[(j + 1) % 3];
      int found = -1;
      int others = 0;
      for (const int* u = mesh.TrianglesBegin(a); u != mesh.TrianglesEnd(a); ++u)
      {
        if (*u == t)
        {
          continue;
        }
        const auto& other = mesh.GetTriangle(*u);
        if (other[0] == b || other[1] == b || other[2] == b)
        {
          found = *u;
          ++others;
        }
      }
      neighbors[3 * static_cast<std::size_t>(t) + j] = others == 1 ? found : -1;
    }
  }
  return neighbors;
}

/// Unit normal of triangle t (zero for a degenerate one).
Eigen::Vector3d FaceNormal(const TriangleMesh& mesh, int t)
{
  const auto& c = mesh.GetTriangle(t);
  const Eigen::Vector3d n =
    (mesh.GetPoint(c[1]) - mesh.GetPoint(c[0])).cross(mesh.GetPoint(c[2]) - mesh.GetPoint(c[0]));
  const double length = n.norm();
  return length > 0.0 ? Eigen::Vector3d(n / length) : Eigen::Vector3d::Zero();
}

/// The corner of triangle t that is not on edge (a, b).
int OppositeCorner(const TriangleMesh& mesh, int t, int a, int b)
{
  for (int corner : mesh.GetTriangle(t))
  {
    if (corner != a && corner != b)
    {
      return corner;
    }
  }
  return mesh.GetTriangle(t)[0];
}

/// Length of the face boundary between the faces labeled `branch` and those labeled 0.
double BoundaryLength(const TriangleMesh& mesh, const std::vector<int>& faceNeighbors,
  const std::vector<int>& triangleLabels, int branch)
{
  double length = 0.0;
  for (int t = 0; t < mesh.GetNumberOfTriangles(); ++t)
  {
    if (triangleLabels[t] != branch)
    {
      continue;
    }
    const auto& c = mesh.GetTriangle(t);
    for (int j = 0; j < 3; ++j)
    {
      const int g = faceNeighbors[3 * static_cast<std::size_t>(t) + j];
      if (g >= 0 && triangleLabels[g] == 0)
      {
        length += (mesh.GetPoint(c[(j + 1) % 3]) - mesh.GetPoint(c[j])).norm();
      }
    }
  }
  return length;
}

/// The invariants of ProminentSegmentation's step 4 that a refined branch must keep (see the
/// header's step 5).
bool KeepsInvariants(const TriangleMesh& mesh, const std::vector<int>& featurePointIds,
  const std::vector<int>& labels, int branch, const std::vector<int>& ringsBefore)
{
  const int numberOfBranches = static_cast<int>(featurePointIds.size());
  for (int b = 1; b <= numberOfBranches; ++b)
  {
    if (labels[featurePointIds[b - 1]] != b)
    {
      return false;
    }
  }
  if (CountLabelPieces(mesh, labels, branch) != 1 || CountLabelPieces(mesh, labels, 0) != 1)
  {
    return false;
  }
  const std::vector<int> rings =
    CountConnectingRings(mesh, ComputeConnectingRings(mesh, labels), numberOfBranches);
  for (int b = 1; b <= numberOfBranches; ++b)
  {
    const int before = ringsBefore[b - 1];
    if (b == branch ? (rings[b - 1] > std::max(before, 1) || rings[b - 1] < 1)
                    : rings[b - 1] != before)
    {
      return false;
    }
  }
  return true;
}

/// Checks RefineBoundaries' input apart from the triangle labels; the error, or empty.
std::string CheckInput(const TriangleMesh& mesh, const std::vector<int>& featurePointIds,
  const std::vector<int>& vertexLabels, const BoundaryRefinementParameters& parameters)
{
  const int numberOfVertices = mesh.GetNumberOfVertices();
  const int numberOfBranches = static_cast<int>(featurePointIds.size());
  if (static_cast<int>(vertexLabels.size()) != numberOfVertices)
  {
    return "The vertex labels must have one value per mesh vertex.";
  }
  if (!(parameters.BandWidth > 0.0) || !(parameters.BranchFraction > 0.0) ||
    !(parameters.ConvexWeight >= 0.0) || !(parameters.MinimumBandEdges >= 0.0) ||
    !(parameters.DisplacementCost >= 0.0))
  {
    return "BandWidth and BranchFraction must be positive, ConvexWeight, "
           "MinimumBandEdges and DisplacementCost non-negative.";
  }
  for (int b = 1; b <= numberOfBranches; ++b)
  {
    const int feature = featurePointIds[b - 1];
    if (feature < 0 || feature >= numberOfVertices || vertexLabels[feature] != b)
    {
      return "Feature point " + std::to_string(b) + " is not a vertex of its branch.";
    }
  }
  for (int label : vertexLabels)
  {
    if (label < 0 || label > numberOfBranches)
    {
      return "A vertex label lies outside 0.." + std::to_string(numberOfBranches) + ".";
    }
  }
  return std::string();
}

/// Step 1: LOOP_i (increasing vertex ids) and its scale r_i, the mean distance of its vertices
/// from their centroid.
struct Ring
{
  std::vector<int> Vertices;
  double Radius = 0.0;
};

Ring ComputeRing(const TriangleMesh& mesh, const std::vector<int>& vertexLabels, int branch)
{
  Ring ring;
  for (int v = 0; v < mesh.GetNumberOfVertices(); ++v)
  {
    if (vertexLabels[v] != branch)
    {
      continue;
    }
    for (const int* n = mesh.NeighborsBegin(v); n != mesh.NeighborsEnd(v); ++n)
    {
      if (vertexLabels[*n] == 0)
      {
        ring.Vertices.push_back(v);
        break;
      }
    }
  }
  const int ringSize = static_cast<int>(ring.Vertices.size());
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  for (int v : ring.Vertices)
  {
    centroid += mesh.GetPoint(v);
  }
  centroid /= std::max(1, ringSize);
  for (int v : ring.Vertices)
  {
    ring.Radius += (mesh.GetPoint(v) - centroid).norm() / ringSize;
  }
  return ring;
}

/// Step 2: the band's faces, the S_i or S_0 faces whose three corners lie within the band's
/// half-widths of the ring (see the header). `distance` (+inf everywhere) is scratch and left
/// so; `node` (-1 everywhere) gets each band face's index in the band.
std::vector<int> FindBandFaces(const TriangleMesh& mesh, const std::vector<int>& vertexLabels,
  const std::vector<int>& triangleLabels, int branch, int feature, const Ring& ring, double width,
  double branchFraction, std::vector<double>& distance, std::vector<int>& node)
{
  double branchWidth = width;
  // The branch side is searched far enough to meet PF_i whenever it limits the band.
  const double branchSearch = std::max(width, width / branchFraction);
  double coreReach = 0.0;    // largest settled core distance
  bool coreExhausted = true; // every core vertex was settled below the width
  std::vector<int> touched;
  EdgeGraphSearch search;
  search.Touched = &touched;
  search.Settle = [&](int v, double value)
  {
    if (v == feature)
    {
      // The band stops short of the tip: the cut is a junction, not a thin place of the limb.
      branchWidth = std::min(branchWidth, branchFraction * value);
    }
    if (vertexLabels[v] == 0)
    {
      coreReach = std::max(coreReach, value);
    }
    return true;
  };
  // Each side has its own reach.
  search.CanEnter = [&](int n, double candidate)
  {
    const int label = vertexLabels[n];
    if (label != 0 && label != branch)
    {
      return false;
    }
    if (candidate > (label == 0 ? width : branchSearch))
    {
      coreExhausted = coreExhausted && label != 0;
      return false;
    }
    return true;
  };
  RunEdgeGraphDijkstra(mesh, ring.Vertices, distance, search);
  const double coreWidth = coreExhausted ? 0.5 * coreReach : width;
  auto inBand = [&](int v)
  {
    const int label = vertexLabels[v];
    return (label == branch && distance[v] < branchWidth) ||
      (label == 0 && distance[v] < coreWidth);
  };
  std::vector<int> band;
  for (int v : touched)
  {
    for (const int* u = mesh.TrianglesBegin(v); u != mesh.TrianglesEnd(v); ++u)
    {
      const int t = *u;
      const int label = triangleLabels[t];
      if (node[t] >= 0 || (label != 0 && label != branch))
      {
        continue;
      }
      const auto& c = mesh.GetTriangle(t);
      if (inBand(c[0]) && inBand(c[1]) && inBand(c[2]))
      {
        node[t] = static_cast<int>(band.size());
        band.push_back(t);
      }
    }
  }
  for (int v : touched)
  {
    distance[v] = Infinity;
  }
  return band;
}

/// Step 3's dual edges of the band: between two band faces (each pair once), or from a band
/// face to the source (a face of S_i outside the band) or the sink (of S_0).
struct DualEdge
{
  int From;
  int To; // -1 source, -2 sink
  double Length;
  double AngularDistance;
};

struct DualGraph
{
  std::vector<DualEdge> Edges;
  double AngularSum = 0.0;
  bool TouchesSource = false;
  bool TouchesSink = false;
};

DualGraph BuildDualGraph(const TriangleMesh& mesh, const std::vector<int>& faceNeighbors,
  const std::vector<int>& triangleLabels, const std::vector<int>& band,
  const std::vector<int>& node, int branch, double convexWeight)
{
  DualGraph dual;
  for (int f : band)
  {
    const Eigen::Vector3d normal = FaceNormal(mesh, f);
    const auto& c = mesh.GetTriangle(f);
    for (int j = 0; j < 3; ++j)
    {
      const int g = faceNeighbors[3 * static_cast<std::size_t>(f) + j];
      if (g < 0)
      {
        continue;
      }
      int to;
      if (node[g] >= 0)
      {
        if (g < f)
        {
          continue; // each band-band edge once
        }
        to = node[g];
      }
      else if (triangleLabels[g] == branch)
      {
        to = -1;
        dual.TouchesSource = true;
      }
      else if (triangleLabels[g] == 0)
      {
        to = -2;
        dual.TouchesSink = true;
      }
      else
      {
        continue; // another branch: not part of this cut
      }
      const int a = c[j];
      const int b = c[(j + 1) % 3];
      const double cosine = std::clamp(normal.dot(FaceNormal(mesh, g)), -1.0, 1.0);
      const bool concave =
        normal.dot(mesh.GetPoint(OppositeCorner(mesh, g, a, b)) - mesh.GetPoint(a)) > 0.0;
      const double angular = (concave ? 1.0 : convexWeight) * (1.0 - cosine);
      dual.Edges.push_back({ node[f], to, (mesh.GetPoint(b) - mesh.GetPoint(a)).norm(), angular });
      dual.AngularSum += angular;
    }
  }
  return dual;
}

/// Step 3's minimum cut: true per band face when it lies on the source's (the branch's) side.
/// `displacement` is the data term's cost per unit of area (DisplacementCost / r_i).
std::vector<bool> CutBand(const TriangleMesh& mesh, const std::vector<int>& triangleLabels,
  const std::vector<int>& band, const DualGraph& dual, int branch, double displacement)
{
  const double meanAngular = dual.AngularSum / static_cast<double>(dual.Edges.size());
  const int bandSize = static_cast<int>(band.size());
  FlowGraph graph(bandSize + 2);
  const int source = bandSize;
  const int sink = bandSize + 1;
  auto capacity = boost::get(boost::edge_capacity, graph);
  auto reverse = boost::get(boost::edge_reverse, graph);
  auto residual = boost::get(boost::edge_residual_capacity, graph);
  auto addArc = [&](int from, int to, double forward, double backward)
  {
    const auto arc = boost::add_edge(from, to, graph).first;
    const auto back = boost::add_edge(to, from, graph).first;
    capacity[arc] = forward;
    capacity[back] = backward;
    reverse[arc] = back;
    reverse[back] = arc;
  };
  for (const DualEdge& edge : dual.Edges)
  {
    const double c =
      meanAngular > 0.0 ? edge.Length / (1.0 + edge.AngularDistance / meanAngular) : edge.Length;
    if (edge.To == -1)
    {
      addArc(source, edge.From, c, 0.0);
    }
    else if (edge.To == -2)
    {
      addArc(edge.From, sink, c, 0.0);
    }
    else
    {
      addArc(edge.From, edge.To, c, c);
    }
  }
  // The data term: a face leaving its initial side costs `displacement` per unit of area, so
  // the ring moves only where a crease (or a much shorter loop) pays for it.
  if (displacement > 0.0)
  {
    for (int k = 0; k < bandSize; ++k)
    {
      const auto& c = mesh.GetTriangle(band[k]);
      const double area = 0.5 *
        (mesh.GetPoint(c[1]) - mesh.GetPoint(c[0]))
          .cross(mesh.GetPoint(c[2]) - mesh.GetPoint(c[0]))
          .norm();
      if (triangleLabels[band[k]] == branch)
      {
        addArc(source, k, displacement * area, 0.0);
      }
      else
      {
        addArc(k, sink, displacement * area, 0.0);
      }
    }
  }
  std::vector<boost::default_color_type> color(bandSize + 2);
  boost::boykov_kolmogorov_max_flow(graph, capacity, residual, reverse, color.data(),
    boost::get(boost::vertex_index, graph), source, sink);
  std::vector<bool> onSourceSide(bandSize);
  for (int k = 0; k < bandSize; ++k)
  {
    onSourceSide[k] = color[k] == boost::black_color; // the source tree is black
  }
  return onSourceSide;
}

/// The labels a cut changed, to undo it.
struct LabelChanges
{
  std::vector<int> PreviousTriangleLabels;               ///< per band face
  std::vector<std::pair<int, int>> PreviousVertexLabels; ///< (vertex, label), in change order
};

/// Step 4: the band's faces take the side of the cut, and the vertices of the faces that
/// changed side are branch i when one of their faces is. Returns whether a face changed.
bool ApplyCut(const TriangleMesh& mesh, const std::vector<int>& band,
  const std::vector<bool>& onSourceSide, int branch, std::vector<int>& triangleLabels,
  std::vector<int>& vertexLabels, LabelChanges& changes)
{
  const int bandSize = static_cast<int>(band.size());
  bool changed = false;
  changes.PreviousTriangleLabels.reserve(band.size());
  for (int k = 0; k < bandSize; ++k)
  {
    const int t = band[k];
    changes.PreviousTriangleLabels.push_back(triangleLabels[t]);
    const int side = onSourceSide[k] ? branch : 0;
    changed = changed || side != triangleLabels[t];
    triangleLabels[t] = side;
  }
  if (!changed)
  {
    return false;
  }
  for (int k = 0; k < bandSize; ++k)
  {
    if (triangleLabels[band[k]] == changes.PreviousTriangleLabels[k])
    {
      continue;
    }
    for (int v : mesh.GetTriangle(band[k]))
    {
      bool toBranch = false;
      for (const int* u = mesh.TrianglesBegin(v); u != mesh.TrianglesEnd(v); ++u)
      {
        toBranch = toBranch || triangleLabels[*u] == branch;
      }
      const int label = toBranch ? branch : 0;
      if (label != vertexLabels[v])
      {
        changes.PreviousVertexLabels.emplace_back(v, vertexLabels[v]);
        vertexLabels[v] = label;
      }
    }
  }
  return true;
}

/// Step 5's rejection: restores the labels ApplyCut changed.
void UndoCut(const std::vector<int>& band, const LabelChanges& changes,
  std::vector<int>& triangleLabels, std::vector<int>& vertexLabels)
{
  for (std::size_t k = 0; k < band.size(); ++k)
  {
    triangleLabels[band[k]] = changes.PreviousTriangleLabels[k];
  }
  for (auto it = changes.PreviousVertexLabels.rbegin(); it != changes.PreviousVertexLabels.rend();
       ++it)
  {
    vertexLabels[it->first] = it->second;
  }
}

} // namespace

BoundaryRefinementResult RefineBoundaries(const TriangleMesh& mesh,
  const std::vector<int>& featurePointIds, std::vector<int>& vertexLabels,
  std::vector<int>& triangleLabels, const BoundaryRefinementParameters& parameters)
{
  const Timer timer;
  BoundaryRefinementResult result;
  const int numberOfTriangles = mesh.GetNumberOfTriangles();
  const int numberOfBranches = static_cast<int>(featurePointIds.size());
  result.Error = CheckInput(mesh, featurePointIds, vertexLabels, parameters);
  if (!result.Error.empty())
  {
    return result;
  }
  if (triangleLabels.empty())
  {
    triangleLabels = ComputeTriangleSegmentIds(mesh, vertexLabels);
  }
  else if (static_cast<int>(triangleLabels.size()) != numberOfTriangles)
  {
    result.Error = "The triangle labels must have one value per triangle.";
    return result;
  }

  const std::vector<int> faceNeighbors = ComputeFaceNeighbors(mesh);
  const double meanEdge = mesh.GetMeanEdgeLength();
  std::vector<int> ringsBefore =
    CountConnectingRings(mesh, ComputeConnectingRings(mesh, vertexLabels), numberOfBranches);
  result.RingLengthsBefore.assign(numberOfBranches, 0.0);
  result.RingLengthsAfter.assign(numberOfBranches, 0.0);

  // Scratch per band, reset after each branch so that the cost stays proportional to the band.
  std::vector<double> distance(mesh.GetNumberOfVertices(), Infinity);
  std::vector<int> node(numberOfTriangles, -1); // band face -> flow node

  for (int branch = 1; branch <= numberOfBranches; ++branch)
  {
    const double lengthBefore = BoundaryLength(mesh, faceNeighbors, triangleLabels, branch);
    result.RingLengthsBefore[branch - 1] = lengthBefore;
    result.RingLengthsAfter[branch - 1] = lengthBefore;
    if (!(lengthBefore > 0.0))
    {
      continue;
    }
    const Ring ring = ComputeRing(mesh, vertexLabels, branch);
    const double width =
      std::max(parameters.BandWidth * ring.Radius, parameters.MinimumBandEdges * meanEdge);
    const std::vector<int> band = FindBandFaces(mesh, vertexLabels, triangleLabels, branch,
      featurePointIds[branch - 1], ring, width, parameters.BranchFraction, distance, node);
    const DualGraph dual = BuildDualGraph(
      mesh, faceNeighbors, triangleLabels, band, node, branch, parameters.ConvexWeight);
    LabelChanges changes;
    const bool changed = !band.empty() && dual.TouchesSource && dual.TouchesSink &&
      ApplyCut(mesh, band,
        CutBand(mesh, triangleLabels, band, dual, branch,
          parameters.DisplacementCost / std::max(ring.Radius, 1e-300)),
        branch, triangleLabels, vertexLabels, changes);
    // Step 5: keep the cut only if the invariants hold.
    if (changed)
    {
      if (KeepsInvariants(mesh, featurePointIds, vertexLabels, branch, ringsBefore))
      {
        ++result.NumberOfRefinedBranches;
        ringsBefore =
          CountConnectingRings(mesh, ComputeConnectingRings(mesh, vertexLabels), numberOfBranches);
        result.RingLengthsAfter[branch - 1] =
          BoundaryLength(mesh, faceNeighbors, triangleLabels, branch);
      }
      else
      {
        ++result.NumberOfRejectedBranches;
        UndoCut(band, changes, triangleLabels, vertexLabels);
      }
    }
    for (int t : band)
    {
      node[t] = -1;
    }
  }
  result.Success = true;
  result.Seconds = timer.GetSeconds();
  return result;
}

BoundaryRefinementResult RefineSegmentationBoundaries(const TriangleMesh& mesh,
  ProminentSegmentationResult& segmentation, const BoundaryRefinementParameters& parameters)
{
  BoundaryRefinementResult result = RefineBoundaries(mesh, segmentation.FeaturePointIds,
    segmentation.SegmentIds, segmentation.TriangleSegmentIds, parameters);
  if (result.Success)
  {
    segmentation.ConnectingRing = ComputeConnectingRings(mesh, segmentation.SegmentIds);
    segmentation.NumberOfRings =
      CountConnectingRings(mesh, segmentation.ConnectingRing, segmentation.NumberOfBranches);
  }
  return result;
}

} // namespace meshskeleton
