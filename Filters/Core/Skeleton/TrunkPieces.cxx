// SPDX-License-Identifier: BSD-3-Clause
#include "TrunkPieces.h"

#include "DisjointSets.h"
#include "TriangleMesh.h"

#include <algorithm>

namespace meshskeleton
{

namespace
{

/// The slabs of a core and how their vertices connect.
struct Slabs
{
  const TriangleMesh& Mesh;
  const std::vector<int>& CoreVertices;
  const std::vector<int>& RingOfVertex;
  const std::vector<double>& Areas;
  const std::vector<int>& SegmentIds;
  int NumberOfRings = 0;
  int NumberOfSegments = 0;
  std::vector<int> LocalOf;                 // mesh vertex -> core index, -1 outside the core
  std::vector<std::vector<int>> VerticesOf; // per ring, its core indices
  std::vector<double> RingArea;

  double AreaOf(const std::vector<int>& piece) const
  {
    double area = 0.0;
    for (int k : piece)
    {
      area += this->Areas[this->CoreVertices[k]];
    }
    return area;
  }

  /// Joins the vertices of ring `ring` that an edge joins to each other or to a vertex of a ring
  /// for which `joined(ring)` holds, and those along the hole of one branch: the hole is the
  /// limb's cross-section, and the arcs it leaves in front of and behind it are one ring around
  /// the body.
  template <typename Joined>
  void JoinRing(int ring, DisjointSets<int>& sets, Joined joined) const
  {
    std::vector<int> alongHole(this->NumberOfSegments, -1);
    for (int k : this->VerticesOf[ring])
    {
      const int vertex = this->CoreVertices[k];
      for (const int* it = this->Mesh.NeighborsBegin(vertex); it != this->Mesh.NeighborsEnd(vertex);
           ++it)
      {
        const int j = this->LocalOf[*it];
        if (j >= 0 && (this->RingOfVertex[j] == ring || joined(this->RingOfVertex[j])))
        {
          sets.Union(k, j);
        }
        else if (j < 0 && this->SegmentIds[*it] > 0)
        {
          int& first = alongHole[this->SegmentIds[*it]];
          first < 0 ? void(first = k) : void(sets.Union(first, k));
        }
      }
    }
  }
};

} // namespace

TrunkPiecesResult FollowTrunkPieces(const TriangleMesh& mesh, const std::vector<int>& coreVertices,
  const std::vector<int>& ringOfVertex, int numberOfRings, const std::vector<double>& areas,
  const std::vector<int>& segmentIds, const TrunkPiecesParameters& parameters)
{
  TrunkPiecesResult result;
  const int n = static_cast<int>(coreVertices.size());
  if (n == 0 || ringOfVertex.size() != coreVertices.size() || numberOfRings < 1 ||
    static_cast<int>(areas.size()) != mesh.GetNumberOfVertices() ||
    static_cast<int>(segmentIds.size()) != mesh.GetNumberOfVertices())
  {
    return result;
  }
  Slabs slabs{ mesh, coreVertices, ringOfVertex, areas, segmentIds };
  slabs.NumberOfRings = numberOfRings;
  slabs.NumberOfSegments = 1 + std::max(0, *std::max_element(segmentIds.begin(), segmentIds.end()));
  slabs.LocalOf.assign(mesh.GetNumberOfVertices(), -1);
  slabs.VerticesOf.assign(numberOfRings, {});
  slabs.RingArea.assign(numberOfRings, 0.0);
  for (int k = 0; k < n; ++k)
  {
    if (ringOfVertex[k] < 0 || ringOfVertex[k] >= numberOfRings)
    {
      return result;
    }
    slabs.LocalOf[coreVertices[k]] = k;
    slabs.VerticesOf[ringOfVertex[k]].push_back(k);
    slabs.RingArea[ringOfVertex[k]] += areas[coreVertices[k]];
  }

  // The trunk starts in the largest piece (joined within its slab) of the largest slab.
  const int startRing = static_cast<int>(
    std::max_element(slabs.RingArea.begin(), slabs.RingArea.end()) - slabs.RingArea.begin());
  DisjointSets<int> withinSlab(n);
  slabs.JoinRing(startRing, withinSlab, [](int) { return false; });
  std::vector<double> startArea(n, 0.0);
  for (int k : slabs.VerticesOf[startRing])
  {
    startArea[withinSlab.Find(k)] += areas[coreVertices[k]];
  }
  const int startRoot =
    static_cast<int>(std::max_element(startArea.begin(), startArea.end()) - startArea.begin());
  std::vector<int> start;
  for (int k : slabs.VerticesOf[startRing])
  {
    if (withinSlab.Find(k) == startRoot)
    {
      start.push_back(k);
    }
  }

  std::vector<std::vector<int>> followed(numberOfRings);
  followed[startRing] = start;
  for (const int step : { -1, 1 })
  {
    // Walking by `step`, a slab's pieces are the parts of it that connect beyond it (the slabs
    // farther on): the two arcs of a slab that meet again further on are one piece; the thighs
    // below a crotch, which never meet again, are two. Labels from the sweep from the far end.
    DisjointSets<int> beyond(n);
    std::vector<int> label(n, -1);
    for (int index = 0; index < numberOfRings; ++index)
    {
      const int ring = step < 0 ? index : numberOfRings - 1 - index;
      slabs.JoinRing(
        ring, beyond, [ring, step](int other) { return step < 0 ? other < ring : other > ring; });
      for (int k : slabs.VerticesOf[ring])
      {
        label[k] = beyond.Find(k);
      }
    }
    // The pieces of the next slab that touch `piece` and are not fragments, largest first.
    auto candidatesOf = [&](const std::vector<int>& piece)
    {
      std::vector<std::vector<int>> candidates;
      const int next = piece.empty() ? -1 : ringOfVertex[piece.front()] + step;
      if (next < 0 || next >= numberOfRings)
      {
        return candidates;
      }
      std::vector<int> labels;
      for (int k : piece)
      {
        const int vertex = coreVertices[k];
        for (const int* it = mesh.NeighborsBegin(vertex); it != mesh.NeighborsEnd(vertex); ++it)
        {
          const int j = slabs.LocalOf[*it];
          if (j >= 0 && ringOfVertex[j] == next)
          {
            labels.push_back(label[j]);
          }
        }
      }
      std::sort(labels.begin(), labels.end());
      labels.erase(std::unique(labels.begin(), labels.end()), labels.end());
      for (int touched : labels)
      {
        std::vector<int> candidate;
        for (int k : slabs.VerticesOf[next])
        {
          if (label[k] == touched)
          {
            candidate.push_back(k);
          }
        }
        if (slabs.AreaOf(candidate) >= parameters.MinimumPieceAreaFraction * slabs.RingArea[next])
        {
          candidates.push_back(std::move(candidate));
        }
      }
      std::sort(candidates.begin(), candidates.end(),
        [&slabs](const std::vector<int>& a, const std::vector<int>& b)
        { return slabs.AreaOf(a) > slabs.AreaOf(b); });
      return candidates;
    };
    auto isFork = [&](const std::vector<std::vector<int>>& candidates)
    {
      return candidates.size() >= 2 &&
        slabs.AreaOf(candidates[1]) >= parameters.ForkAreaRatio * slabs.AreaOf(candidates[0]);
    };
    // A limb's stub runs on to its end without forking; the trunk forks again further on (a
    // palm past the thumb's root reaches the fingers' roots).
    auto forksAgain = [&](std::vector<int> piece)
    {
      for (auto next = candidatesOf(piece); !next.empty(); next = candidatesOf(piece))
      {
        if (isFork(next))
        {
          return true;
        }
        piece = std::move(next.front());
      }
      return false;
    };
    std::vector<int> current = start;
    for (auto candidates = candidatesOf(current); !candidates.empty();
         candidates = candidatesOf(current))
    {
      if (isFork(candidates))
      {
        // Past a fork the trunk goes on only into the one piece that forks again.
        std::vector<std::vector<int>> onward;
        for (std::vector<int>& candidate : candidates)
        {
          if (forksAgain(candidate))
          {
            onward.push_back(std::move(candidate));
          }
        }
        if (onward.size() != 1)
        {
          ++result.NumberOfForks;
          break;
        }
        candidates = std::move(onward);
      }
      current = std::move(candidates.front());
      followed[ringOfVertex[current.front()]] = current;
    }
  }
  const int rings = static_cast<int>(std::count_if(followed.begin(), followed.end(),
    [](const std::vector<int>& piece) { return !piece.empty(); }));
  result.PieceVertices = std::move(followed);
  result.Success = rings >= std::max(1, parameters.MinimumRings);
  return result;
}

} // namespace meshskeleton
