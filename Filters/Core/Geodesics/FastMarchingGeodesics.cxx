// SPDX-License-Identifier: BSD-3-Clause
#include "FastMarchingGeodesics.h"

#include "Infinity.h"
#include "Timer.h"
#include "TriangleMesh.h"

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <utility>

namespace meshskeleton
{

namespace
{

/**
 * Binary min-heap of vertices keyed by their tentative distance, with decrease-key (each vertex
 * is queued at most once, so the heap stays the size of the front instead of collecting a stale
 * entry per improvement). Keys are stored next to the ids so sifting does not chase the
 * distance array.
 */
class VertexHeap
{
public:
  explicit VertexHeap(int numberOfVertices)
    : Position(static_cast<std::size_t>(numberOfVertices), -1)
  {
  }
  bool Empty() const { return this->Entries.empty(); }
  /// Inserts `vertex` or lowers its key.
  void Push(int vertex, double key)
  {
    int index = this->Position[vertex];
    if (index < 0)
    {
      index = static_cast<int>(this->Entries.size());
      this->Entries.push_back({ key, vertex });
    }
    else
    {
      this->Entries[index].Key = key;
    }
    this->SiftUp(index);
  }
  /// Removes and returns the vertex of smallest key.
  int Pop()
  {
    const int top = this->Entries.front().Vertex;
    this->Position[top] = -1;
    const Entry last = this->Entries.back();
    this->Entries.pop_back();
    if (!this->Entries.empty())
    {
      this->Entries.front() = last;
      this->Position[last.Vertex] = 0;
      this->SiftDown(0);
    }
    return top;
  }

private:
  struct Entry
  {
    double Key;
    int Vertex;
  };
  void SiftUp(int index)
  {
    const Entry moving = this->Entries[index];
    while (index > 0)
    {
      const int parent = (index - 1) / 2;
      if (!(moving.Key < this->Entries[parent].Key))
      {
        break;
      }
      this->Entries[index] = this->Entries[parent];
      this->Position[this->Entries[index].Vertex] = index;
      index = parent;
    }
    this->Entries[index] = moving;
    this->Position[moving.Vertex] = index;
  }
  void SiftDown(int index)
  {
    const Entry moving = this->Entries[index];
    const int size = static_cast<int>(this->Entries.size());
    while (true)
    {
      int child = 2 * index + 1;
      if (child >= size)
      {
        break;
      }
      if (child + 1 < size && this->Entries[child + 1].Key < this->Entries[child].Key)
      {
        ++child;
      }
      if (!(this->Entries[child].Key < moving.Key))
      {
        break;
      }
      this->Entries[index] = this->Entries[child];
      this->Position[this->Entries[index].Vertex] = index;
      index = child;
    }
    this->Entries[index] = moving;
    this->Position[moving.Vertex] = index;
  }

  std::vector<Entry> Entries;
  std::vector<int> Position; ///< index in Entries, -1 when not queued
};

/// Below this sine (about 1e-10 radians) a corner is treated as degenerate: its triangle has
/// (numerically) zero area and only its edges relax.
constexpr double DegenerateSine = 1e-10;

double Cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b)
{
  return a.x() * b.y() - a.y() * b.x();
}

/**
 * Point-source update of the corner at the origin from P (distance a) and Q (distance b), Q
 * counter-clockwise of P (the origin lies left of the directed line P -> Q). The source s is
 * the intersection of the circles |s - P| = a and |s - Q| = b on the far side of PQ; returns
 * |s| when the segment from s to the origin crosses PQ (s inside the wedge P O Q), else +inf.
 */
double PointSourceUpdate(
  const Eigen::Vector2d& p, double a, const Eigen::Vector2d& q, double b, double length)
{
  // `length` = |PQ|, known from set-up for the triangle's own edge.
  if (!(length > 0.0))
  {
    return Infinity;
  }
  const Eigen::Vector2d edge = q - p;
  const double length2 = length * length;
  // Abscissa of s along PQ from P, and its squared height above the line.
  const double x = (a * a - b * b + length2) / (2.0 * length);
  double height2 = a * a - x * x;
  if (height2 < 0.0)
  {
    // |a - b| > |PQ| (up to round-off): the circles do not meet, the wave does not come
    // through this edge as one point source.
    if (height2 < -1e-12 * a * a)
    {
      return Infinity;
    }
    height2 = 0.0;
  }
  const Eigen::Vector2d along = edge / length;
  const Eigen::Vector2d away(along.y(), -along.x()); // right normal: away from the origin
  const Eigen::Vector2d source = p + x * along + std::sqrt(height2) * away;
  if (Cross(p, source) < 0.0 || Cross(source, q) < 0.0)
  {
    return Infinity;
  }
  return source.norm();
}

} // namespace

FastMarchingGeodesicSolver::FastMarchingGeodesicSolver(
  const TriangleMesh& mesh, const FastMarchingParameters& parameters)
  : Mesh(mesh)
  , Parameters(parameters)
{
  const Timer timer;
  const int numberOfTriangles = mesh.GetNumberOfTriangles();
  const std::size_t numberOfCorners = 3 * static_cast<std::size_t>(numberOfTriangles);
  // reserve + push_back: every field is written below, so no zero-filling pass over ~100 bytes
  // per triangle (0.2 GB at a million vertices).
  this->Geometry.reserve(static_cast<std::size_t>(numberOfTriangles));
  for (int t = 0; t < numberOfTriangles; ++t)
  {
    const std::array<int, 3>& triangle = mesh.GetTriangle(t);
    TriangleGeometry geometry;
    geometry.Vertices = triangle;
    geometry.Virtual = { -1, -1, -1 };
    for (int i = 0; i < 3; ++i)
    {
      const Eigen::Vector3d& c = mesh.GetPoint(triangle[i]);
      const Eigen::Vector3d toP = mesh.GetPoint(triangle[(i + 1) % 3]) - c;
      const Eigen::Vector3d toQ = mesh.GetPoint(triangle[(i + 2) % 3]) - c;
      const double lp = toP.norm();
      const double lq = toQ.norm();
      geometry.Length[i] = lp;
      geometry.Cos[i] = 0.0;
      geometry.Sin[i] = 0.0;
      // Cross and dot products rather than the law of cosines: accurate for needle triangles.
      const double scale = lp * lq;
      if (scale > 0.0)
      {
        const double sine = toP.cross(toQ).norm() / scale;
        if (sine > DegenerateSine)
        {
          geometry.Sin[i] = sine;
          geometry.Cos[i] = toP.dot(toQ) / scale;
        }
      }
    }
    this->Geometry.push_back(geometry);
  }
  if (this->Parameters.MaximumUnfoldings > 0)
  {
    for (std::size_t k = 0; k < numberOfCorners; ++k)
    {
      const TriangleGeometry& geometry = this->Geometry[k / 3];
      if (geometry.Sin[k % 3] > 0.0 && geometry.Cos[k % 3] < 0.0)
      {
        ++this->NumberOfObtuseCorners;
        this->FindVirtualVertex(static_cast<int>(k));
      }
    }
  }
  // Reverse index: accepting a virtual vertex w revisits the corners that use it.
  const int numberOfVertices = mesh.GetNumberOfVertices();
  this->UserOffsets.assign(static_cast<std::size_t>(numberOfVertices) + 1, 0);
  for (const VirtualVertex& virtualVertex : this->Virtuals)
  {
    ++this->UserOffsets[virtualVertex.Vertex + 1];
  }
  for (int v = 0; v < numberOfVertices; ++v)
  {
    this->UserOffsets[v + 1] += this->UserOffsets[v];
  }
  this->Users.resize(this->Virtuals.size());
  std::vector<std::int64_t> fill(this->UserOffsets.begin(), this->UserOffsets.end() - 1);
  for (const VirtualVertex& virtualVertex : this->Virtuals)
  {
    this->Users[fill[virtualVertex.Vertex]++] = virtualVertex.Corner;
  }
  this->SetupSeconds = timer.GetSeconds();
}

FastMarchingGeodesicSolver::~FastMarchingGeodesicSolver() = default;

void FastMarchingGeodesicSolver::FindVirtualVertex(int corner)
{
  // Kimmel-Sethian's obtuse-angle treatment: unfold the triangles beyond pq into the corner's
  // plane, always across the edge that the acute section of c crosses, until a vertex lies
  // inside the section (directions at most 90 degrees from both cp and cq).
  const int triangleId = corner / 3;
  const int i = corner % 3;
  const std::array<int, 3>& triangle = this->Mesh.GetTriangle(triangleId);
  const int c = triangle[i];
  const TriangleGeometry& geometry = this->Geometry[triangleId];
  const Eigen::Vector2d pDirection(1.0, 0.0);
  const Eigen::Vector2d qDirection(geometry.Cos[i], geometry.Sin[i]);
  int vertexA = triangle[(i + 1) % 3];
  int vertexB = triangle[(i + 2) % 3];
  Eigen::Vector2d a = geometry.Length[i] * pDirection;
  Eigen::Vector2d b = geometry.Length[(i + 2) % 3] * qDirection;
  int current = triangleId;
  for (int step = 0; step < this->Parameters.MaximumUnfoldings; ++step)
  {
    // The one other triangle across edge (A, B); stop at boundaries and non-manifold edges.
    int next = -1;
    int count = 0;
    for (const int* t = this->Mesh.TrianglesBegin(vertexA); t != this->Mesh.TrianglesEnd(vertexA);
         ++t)
    {
      const std::array<int, 3>& candidate = this->Mesh.GetTriangle(*t);
      if (*t != current &&
        (candidate[0] == vertexB || candidate[1] == vertexB || candidate[2] == vertexB))
      {
        next = *t;
        ++count;
      }
    }
    if (count != 1)
    {
      return;
    }
    const std::array<int, 3>& across = this->Mesh.GetTriangle(next);
    int vertexD = -1;
    for (int j = 0; j < 3; ++j)
    {
      if (across[j] != vertexA && across[j] != vertexB)
      {
        vertexD = across[j];
      }
    }
    if (vertexD < 0 || vertexD == c)
    {
      return;
    }
    const Eigen::Vector3d& pointD = this->Mesh.GetPoint(vertexD);
    const double ad = (pointD - this->Mesh.GetPoint(vertexA)).norm();
    const double bd = (pointD - this->Mesh.GetPoint(vertexB)).norm();
    const Eigen::Vector2d edge = b - a;
    const double length = edge.norm();
    if (!(length > 0.0))
    {
      return;
    }
    const double x = (ad * ad - bd * bd + length * length) / (2.0 * length);
    const double height2 = ad * ad - x * x;
    if (!(height2 > 0.0))
    {
      return; // degenerate triangle across: no reliable unfolding
    }
    const Eigen::Vector2d along = edge / length;
    const Eigen::Vector2d d =
      a + x * along + std::sqrt(height2) * Eigen::Vector2d(along.y(), -along.x());
    const double tolerance = 1e-12 * d.norm();
    const double towardP = d.dot(pDirection);
    const double towardQ = d.dot(qDirection);
    if (towardP > tolerance && towardQ > tolerance)
    {
      this->Geometry[triangleId].Virtual[i] = static_cast<int>(this->Virtuals.size());
      this->Virtuals.push_back({ corner, vertexD, d.x(), d.y() });
      return;
    }
    if (towardP <= tolerance && towardQ <= tolerance)
    {
      return; // behind c: the strip folded back
    }
    if (towardP <= tolerance)
    {
      // D lies beyond the section on q's side: the section leaves through edge (A, D).
      if (Cross(a, d) <= 0.0)
      {
        return;
      }
      vertexB = vertexD;
      b = d;
    }
    else
    {
      if (Cross(d, b) <= 0.0)
      {
        return;
      }
      vertexA = vertexD;
      a = d;
    }
    current = next;
  }
}

double FastMarchingGeodesicSolver::UpdateCorner(const TriangleGeometry& triangle, int i,
  const std::vector<VertexState>& states, FastMarchingStatistics& statistics) const
{
  const int next = i == 2 ? 0 : i + 1;
  const int previous = i == 0 ? 2 : i - 1;
  const VertexState& stateP = states[triangle.Vertices[next]];
  const VertexState& stateQ = states[triangle.Vertices[previous]];
  const double lp = triangle.Length[i];
  const double lq = triangle.Length[previous];
  const double tp = stateP.Accepted ? stateP.Distance : Infinity;
  const double tq = stateQ.Accepted ? stateQ.Distance : Infinity;
  double best = std::min(tp + lp, tq + lq);
  const Eigen::Vector2d pointP(lp, 0.0);
  const Eigen::Vector2d pointQ(lq * triangle.Cos[i], lq * triangle.Sin[i]);
  if (triangle.Sin[i] > 0.0 && tp < Infinity && tq < Infinity)
  {
    const double value = PointSourceUpdate(pointP, tp, pointQ, tq, triangle.Length[next]);
    if (value < Infinity)
    {
      ++statistics.TriangleUpdates;
      best = std::min(best, value);
    }
  }
  const int virtualIndex = triangle.Virtual[i];
  if (virtualIndex >= 0)
  {
    const VirtualVertex& virtualVertex = this->Virtuals[virtualIndex];
    const VertexState& stateW = states[virtualVertex.Vertex];
    if (stateW.Accepted)
    {
      const double tw = stateW.Distance;
      const Eigen::Vector2d pointW(virtualVertex.X, virtualVertex.Y);
      best = std::min(best, tw + pointW.norm());
      if (tp < Infinity)
      {
        best = std::min(best, PointSourceUpdate(pointP, tp, pointW, tw, (pointW - pointP).norm()));
      }
      if (tq < Infinity)
      {
        best = std::min(best, PointSourceUpdate(pointW, tw, pointQ, tq, (pointQ - pointW).norm()));
      }
    }
  }
  return best;
}

std::vector<double> FastMarchingGeodesicSolver::Compute(const std::vector<int>& seeds) const
{
  return this->Compute(seeds, nullptr);
}

std::vector<double> FastMarchingGeodesicSolver::Compute(
  const std::vector<int>& seeds, FastMarchingStatistics* statistics) const
{
  FastMarchingStatistics counters;
  const int numberOfVertices = this->Mesh.GetNumberOfVertices();
  // Distance and flags side by side: an update reads both for each of its vertices.
  std::vector<VertexState> states(
    static_cast<std::size_t>(numberOfVertices), VertexState{ Infinity, 0, 0 });
  VertexHeap heap(numberOfVertices);
  for (int seed : seeds)
  {
    if (seed >= 0 && seed < numberOfVertices && states[seed].Distance != 0.0)
    {
      states[seed].Distance = 0.0;
      heap.Push(seed, 0.0);
    }
  }
  const int reopenLimit = std::clamp(this->Parameters.ReopenLimit, 0, 255);

  // Lowers the vertex of corner i of `triangle` to its update if that improves it; re-opens it
  // (bounded) when it was already accepted.
  auto relax = [&](const TriangleGeometry& triangle, int i)
  {
    const int c = triangle.Vertices[i];
    VertexState& state = states[c];
    // Only an obtuse corner can lower a vertex below its accepted neighbors (see the header),
    // so accepted vertices are reconsidered through obtuse corners only: this halves the work.
    if (state.Accepted && (state.Reopenings >= reopenLimit || !(triangle.Cos[i] < 0.0)))
    {
      return;
    }
    const double current = state.Distance;
    const double value = this->UpdateCorner(triangle, i, states, counters);
    if (state.Accepted)
    {
      // Only a real improvement is worth propagating again.
      if (!(value < current * (1.0 - 1e-10)))
      {
        return;
      }
      state.Accepted = 0;
      ++state.Reopenings;
      ++counters.Reopened;
    }
    else if (!(value < current))
    {
      return;
    }
    state.Distance = value;
    heap.Push(c, value);
  };

  while (!heap.Empty())
  {
    const int vertex = heap.Pop();
    states[vertex].Accepted = 1;
    ++counters.Accepted;
    // The incident triangles are scattered in memory: request them all before the first is used,
    // so that their cache misses overlap instead of queueing (the loop below is memory-bound).
    for (const int* t = this->Mesh.TrianglesBegin(vertex); t != this->Mesh.TrianglesEnd(vertex);
         ++t)
    {
#if defined(__GNUC__) || defined(__clang__)
      const char* address = reinterpret_cast<const char*>(&this->Geometry[*t]);
      __builtin_prefetch(address);
      __builtin_prefetch(address + sizeof(TriangleGeometry) - 1);
#else
      static_cast<void>(t);
#endif
    }
    for (const int* t = this->Mesh.TrianglesBegin(vertex); t != this->Mesh.TrianglesEnd(vertex);
         ++t)
    {
      const TriangleGeometry& triangle = this->Geometry[*t];
      for (int j = 0; j < 3; ++j)
      {
        if (triangle.Vertices[j] != vertex)
        {
          relax(triangle, j);
        }
      }
    }
    for (std::int64_t u = this->UserOffsets[vertex]; u < this->UserOffsets[vertex + 1]; ++u)
    {
      const int corner = this->Users[u];
      relax(this->Geometry[corner / 3], corner % 3);
    }
  }
  if (statistics)
  {
    *statistics = counters;
  }
  std::vector<double> distances(static_cast<std::size_t>(numberOfVertices));
  for (int v = 0; v < numberOfVertices; ++v)
  {
    distances[v] = states[v].Distance;
  }
  return distances;
}

} // namespace meshskeleton
