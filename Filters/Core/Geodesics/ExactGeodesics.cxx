// SPDX-License-Identifier: BSD-3-Clause
#include "ExactGeodesics.h"

#include "Infinity.h"
#include "Timer.h"
#include "TriangleMesh.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <functional>
#include <queue>
#include <utility>

namespace meshskeleton
{

namespace
{

constexpr double TwoPi = 6.283185307179586476925286766559;

/// A window, kept in a pool while it waits in the queue.
struct Window
{
  double B0; ///< interval [B0, B1] on the edge, measured from the half-edge start vertex
  double B1;
  double SourceX; ///< unfolded pseudo-source I in the edge frame (SourceY <= 0: behind the edge)
  double SourceY;
  double Sigma; ///< distance from I to the nearest seed
  int HalfEdge; ///< the window lies on this half-edge and is about to enter its triangle
};

/// Queue entry (16 bytes, so heap sifts stay cheap): Key is a lower bound of the distance over
/// the window (sigma for vertex events); Index >= 0 is a pool slot, Index = -1 - v a vertex event.
struct QueueEntry
{
  double Key;
  int Index;
};

struct LaterEntry
{
  bool operator()(const QueueEntry& a, const QueueEntry& b) const { return a.Key > b.Key; }
};

/// Best distance to the apex through one triangle corner, with the crossing point of its ray
/// on the opposite edge ("one angle one split").
struct CornerRecord
{
  double Distance = Infinity;
  double Crossing = 0.0;
};

inline double Distance2D(double x0, double y0, double x1, double y1)
{
  const double dx = x1 - x0;
  const double dy = y1 - y0;
  return std::sqrt(dx * dx + dy * dy);
}

/**
 * Minimum over x in [b0, b1] (on the line y = 0) of |I x| - |V x|, with I = (sx, sy), sy <= 0.
 * Only |V x| matters on the line, so V is mirrored to V* = (vx, -|vy|) on the side of I. The
 * difference has at most one critical point, where the line I V* meets y = 0; it is the global
 * minimum -|I V*| when I is nearer to the line than V*, otherwise a maximum.
 */
inline double MinimumDistanceGap(double sx, double sy, double vx, double vy, double b0, double b1)
{
  const double mirroredY = -std::abs(vy);
  double gap = std::min(Distance2D(sx, sy, b0, 0.0) - Distance2D(vx, mirroredY, b0, 0.0),
    Distance2D(sx, sy, b1, 0.0) - Distance2D(vx, mirroredY, b1, 0.0));
  if (sy > mirroredY)
  {
    const double lambda = sy / (sy - mirroredY); // <= 0: the point lies beyond I, away from V*
    const double critical = sx + lambda * (vx - sx);
    if (critical > b0 && critical < b1)
    {
      gap = std::min(gap, -Distance2D(sx, sy, vx, mirroredY));
    }
  }
  return gap;
}

} // namespace

/// All the state of one query; the solver itself is only read.
class ExactGeodesicPropagation
{
public:
  ExactGeodesicPropagation(const ExactGeodesicSolver& solver, ExactGeodesicStatistics& statistics)
    : Solver(solver)
    , Mesh(solver.Mesh)
    , Statistics(statistics)
  {
    this->Distances.assign(static_cast<std::size_t>(this->Mesh.GetNumberOfVertices()), Infinity);
    this->Corners.resize(static_cast<std::size_t>(this->Mesh.GetNumberOfTriangles()) * 3);
    this->Forced.assign(this->Distances.size(), 0);
    const double triangles = static_cast<double>(this->Mesh.GetNumberOfTriangles());
    const double budget = solver.Parameters.WindowBudgetFactor * triangles * std::sqrt(triangles);
    this->WindowBudget = static_cast<std::int64_t>(std::min(9.0e18, std::max(1.0e7, budget)));
  }

  std::vector<double> Run(const std::vector<int>& seeds)
  {
    const int numberOfVertices = this->Mesh.GetNumberOfVertices();
    for (int seed : seeds)
    {
      if (seed >= 0 && seed < numberOfVertices && !this->Forced[seed])
      {
        this->Forced[seed] = 1;
        this->Distances[seed] = 0.0;
        this->PushVertexEvent(seed, 0.0);
      }
    }

    while (!this->Queue.empty())
    {
      const QueueEntry entry = this->Queue.top();
      this->Queue.pop();
      if (entry.Index < 0)
      {
        const int vertex = -1 - entry.Index;
        if (entry.Key <= this->Distances[vertex]) // otherwise stale: a shorter event exists
        {
          this->PropagatePseudoSource(vertex);
        }
      }
      else
      {
        const Window window = this->Pool[entry.Index];
        this->FreeSlots.push_back(entry.Index);
        this->PropagateWindow(window);
      }
      if (this->Statistics.WindowsCreated > this->WindowBudget)
      {
        this->Statistics.BudgetExceeded = true;
        break;
      }
    }
    this->Queue = decltype(this->Queue)(); // release the memory before the relaxation
    this->Pool = std::vector<Window>();
    this->FreeSlots = std::vector<int>();
    this->RelaxAlongEdges();
    return std::move(this->Distances);
  }

private:
  using Frame = ExactGeodesicSolver::EdgeFrame;

  void Push(double key, int index)
  {
    this->Queue.push({ key, index });
    this->Statistics.MaximumQueueSize =
      std::max(this->Statistics.MaximumQueueSize, static_cast<std::int64_t>(this->Queue.size()));
  }

  void PushVertexEvent(int vertex, double distance) { this->Push(distance, -1 - vertex); }

  void UpdateVertex(int vertex, double distance)
  {
    if (distance < this->Distances[vertex])
    {
      this->Distances[vertex] = distance;
      if (this->Solver.PseudoSource[vertex] || this->Forced[vertex])
      {
        this->PushVertexEvent(vertex, distance);
      }
    }
  }

  /// Vertex filter (see the header): true when a vertex of one of the triangles sharing the
  /// window's edge gives a shorter path than the window at every point of its interval.
  bool IsDominated(int halfEdge, double b0, double b1, double sx, double sy, double sigma) const
  {
    const int triangle = halfEdge / 3;
    const int corner = halfEdge % 3;
    const auto& vertices = this->Mesh.GetTriangle(triangle);
    const Frame& frame = this->Solver.Frames[halfEdge];
    const double margin = this->Solver.Margin;
    auto dominates = [&](int vertex, double vx, double vy)
    {
      const double threshold = this->Distances[vertex] - sigma + margin; // inf when unknown
      // |I x| - |V x| <= |I V| (triangle inequality): cheap rejection of most windows.
      if (threshold >= 0.0 &&
        (vx - sx) * (vx - sx) + (vy - sy) * (vy - sy) <= threshold * threshold)
      {
        return false;
      }
      return MinimumDistanceGap(sx, sy, vx, vy, b0, b1) > threshold;
    };
    const int start = vertices[corner];
    if (dominates(start, 0.0, 0.0) || dominates(vertices[(corner + 1) % 3], frame.Length, 0.0) ||
      dominates(vertices[(corner + 2) % 3], frame.ApexX, frame.ApexY))
    {
      return true;
    }
    // Apexes of the triangles on the other side of the edge (the one the window came from).
    for (auto t = this->Solver.TwinOffsets[halfEdge]; t < this->Solver.TwinOffsets[halfEdge + 1];
         ++t)
    {
      const int twin = this->Solver.Twins[t];
      const Frame& twinFrame = this->Solver.Frames[twin];
      const auto& twinVertices = this->Mesh.GetTriangle(twin / 3);
      const bool sameStart = twinVertices[twin % 3] == start;
      const double vx = sameStart ? twinFrame.ApexX : frame.Length - twinFrame.ApexX;
      if (dominates(twinVertices[(twin % 3 + 2) % 3], vx, -twinFrame.ApexY))
      {
        return true;
      }
    }
    return false;
  }

  /// Filters and queues a window on `halfEdge` (whose triangle it will enter).
  void Emit(int halfEdge, double b0, double b1, double sx, double sy, double sigma)
  {
    if (!(b1 > b0))
    {
      return; // a zero-width window carries a single ray, which the vertex updates cover
    }
    if (this->IsDominated(halfEdge, b0, b1, sx, sy, sigma))
    {
      return;
    }
    int slot;
    if (this->FreeSlots.empty())
    {
      slot = static_cast<int>(this->Pool.size());
      this->Pool.emplace_back();
    }
    else
    {
      slot = this->FreeSlots.back();
      this->FreeSlots.pop_back();
    }
    this->Pool[slot] = { b0, b1, sx, sy, sigma, halfEdge };
    ++this->Statistics.WindowsCreated;
    this->Push(sigma + Distance2D(sx, sy, std::clamp(sx, b0, b1), 0.0), slot);
  }

  /// A pseudo-source v at distance d(v) lights each incident triangle directly (relaxing its two
  /// edges) and sends one full window through the opposite edge into the triangle beyond.
  void PropagatePseudoSource(int vertex)
  {
    if (!this->Solver.PseudoSource[vertex] && !this->Forced[vertex])
    {
      return; // convex or flat vertex: shortest paths never pass through it
    }
    ++this->Statistics.PseudoSourcesPropagated;
    const double sigma = this->Distances[vertex];
    for (const int* t = this->Mesh.TrianglesBegin(vertex); t != this->Mesh.TrianglesEnd(vertex);
         ++t)
    {
      const auto& vertices = this->Mesh.GetTriangle(*t);
      const int corner = vertices[0] == vertex ? 0 : (vertices[1] == vertex ? 1 : 2);
      const int next = vertices[(corner + 1) % 3];
      const int previous = vertices[(corner + 2) % 3];
      this->UpdateVertex(next, sigma + this->Solver.Frames[3 * *t + corner].Length);
      this->UpdateVertex(previous, sigma + this->Solver.Frames[3 * *t + (corner + 2) % 3].Length);
      const int opposite = 3 * *t + (corner + 1) % 3; // from `next` to `previous`
      const Frame& frame = this->Solver.Frames[opposite];
      double apexY = frame.ApexY;
      if (this->Solver.DegenerateTriangle[*t])
      {
        // Zero-area triangle: v lights the triangle beyond only when it lies inside the
        // opposite edge (a "cap"); the window then has its source on the edge line (y = 0),
        // which PropagateWindow handles exactly because the window spans the whole edge.
        if (!(frame.ApexX > 0.0 && frame.ApexX < frame.Length))
        {
          continue;
        }
        apexY = 0.0;
      }
      for (auto i = this->Solver.TwinOffsets[opposite]; i < this->Solver.TwinOffsets[opposite + 1];
           ++i)
      {
        const int twin = this->Solver.Twins[i];
        const bool sameStart = this->Mesh.GetTriangle(twin / 3)[twin % 3] == next;
        const double sx = sameStart ? frame.ApexX : frame.Length - frame.ApexX;
        this->Emit(twin, 0.0, frame.Length, sx, -apexY, sigma);
      }
    }
  }

  /**
   * Unfolds window w (edge A B of triangle A B C, A at the origin, B = (L, 0), C = (cx, cy))
   * into its triangle. The ray I C crosses the edge line at p; rays through [b0, min(b1, p)]
   * leave through A C, rays through [max(b0, p), b1] through C B.
   */
  void PropagateWindow(const Window& w)
  {
    const int triangle = w.HalfEdge / 3;
    const int corner = w.HalfEdge % 3;
    const Frame& frame = this->Solver.Frames[w.HalfEdge];
    const double cx = frame.ApexX;
    const double cy = frame.ApexY;
    const double sx = w.SourceX;
    const double sy = w.SourceY;
    // No re-filter here: windows are filtered when created, and measurements showed that
    // re-testing them when popped discards almost none (the queue order is by distance).
    ++this->Statistics.WindowsPropagated;
    if (this->Solver.DegenerateTriangle[triangle])
    {
      this->PassThroughDegenerate(w);
      return;
    }

    const double crossing = sx + (cx - sx) * (-sy) / (cy - sy); // p; cy > 0 >= sy
    const double tolerance = 1e-10 * frame.Length;
    bool keepLeft = crossing > w.B0;
    bool keepRight = crossing < w.B1;
    if (crossing >= w.B0 - tolerance && crossing <= w.B1 + tolerance)
    {
      // The window covers C: candidate distance d_w(C) = sigma + |I C|.
      const int apex = this->Mesh.GetTriangle(triangle)[(corner + 2) % 3];
      const double apexDistance = w.Sigma + Distance2D(sx, sy, cx, cy);
      this->UpdateVertex(apex, apexDistance);
      CornerRecord& record = this->Corners[3 * triangle + (corner + 2) % 3];
      if (record.Distance < apexDistance - this->Solver.Margin)
      {
        // One angle one split: a shorter ray reached C through this corner, crossing A B at
        // p'. The child on the side of p' is useless.
        if (record.Crossing > crossing + tolerance)
        {
          keepRight = false;
        }
        else if (record.Crossing < crossing - tolerance)
        {
          keepLeft = false;
        }
      }
      else if (apexDistance < record.Distance)
      {
        record.Distance = apexDistance;
        record.Crossing = crossing;
      }
    }
    if (keepLeft)
    {
      this->EmitChild(w, frame, /*left=*/true, w.B0, std::min(w.B1, crossing), w.B1 >= crossing);
    }
    if (keepRight)
    {
      this->EmitChild(w, frame, /*left=*/false, std::max(w.B0, crossing), w.B1, w.B0 <= crossing);
    }
  }

  /**
   * Child of w through edge A C (left) or C B (right) for the rays through [t0, t1] on A B.
   * `reachesApex`: the ray through the inner end (t1 for left, t0 for right) is the ray I C.
   * The child is expressed in the frame of every half-edge twin of that edge (one for a
   * manifold edge, none on the boundary).
   */
  void EmitChild(
    const Window& w, const Frame& frame, bool left, double t0, double t1, bool reachesApex)
  {
    const int triangle = w.HalfEdge / 3;
    const int corner = w.HalfEdge % 3;
    const auto& vertices = this->Mesh.GetTriangle(triangle);
    const double length = frame.Length;
    const double cx = frame.ApexX;
    const double cy = frame.ApexY;
    const double sx = w.SourceX;
    const double sy = w.SourceY;

    // Fraction mu along the child edge, from A (left) or from B (right) towards C, where the
    // ray I -> (t, 0) meets it (2D cross products, simplified with A at the origin).
    auto fractionLeft = [&](double t)
    {
      const double denominator = cx * sy + cy * (t - sx);
      return denominator != 0.0 ? std::clamp(sy * t / denominator, 0.0, 1.0) : 1.0;
    };
    auto fractionRight = [&](double t)
    {
      const double denominator = -(cx - length) * sy - cy * (t - sx);
      return denominator != 0.0 ? std::clamp(sy * (length - t) / denominator, 0.0, 1.0) : 1.0;
    };
    double mu0;
    double mu1;
    int childHalfEdge;
    int baseVertex; // the child-edge end at mu = 0 (A or B)
    double baseX;   // its x coordinate (0 or L)
    if (left)
    {
      mu0 = fractionLeft(t0);
      mu1 = reachesApex ? 1.0 : fractionLeft(t1);
      childHalfEdge = 3 * triangle + (corner + 2) % 3; // C -> A
      baseVertex = vertices[corner];
      baseX = 0.0;
    }
    else
    {
      mu0 = reachesApex ? 1.0 : fractionRight(t0);
      mu1 = fractionRight(t1);
      childHalfEdge = 3 * triangle + (corner + 1) % 3; // B -> C
      baseVertex = vertices[(corner + 1) % 3];
      baseX = length;
    }
    const double childLength = this->Solver.Frames[childHalfEdge].Length;
    // Other vertex of triangle A B C, off the child edge (B for left, A for right): it lies on
    // the same side of the child edge as I.
    const double offX = left ? length : 0.0;

    for (auto i = this->Solver.TwinOffsets[childHalfEdge];
         i < this->Solver.TwinOffsets[childHalfEdge + 1]; ++i)
    {
      const int twin = this->Solver.Twins[i];
      const bool fromBase = this->Mesh.GetTriangle(twin / 3)[twin % 3] == baseVertex;
      // New frame: origin P (base or C), unit axis u towards the other end.
      double originX;
      double originY;
      double ux;
      double uy;
      if (fromBase)
      {
        originX = baseX;
        originY = 0.0;
        ux = (cx - baseX) / childLength;
        uy = cy / childLength;
      }
      else
      {
        originX = cx;
        originY = cy;
        ux = (baseX - cx) / childLength;
        uy = -cy / childLength;
      }
      const double rx = sx - originX;
      const double ry = sy - originY;
      double newX = rx * ux + ry * uy;
      double newY = ux * ry - uy * rx;
      const double offSide = ux * (0.0 - originY) - uy * (offX - originX);
      if (offSide > 0.0)
      {
        newY = -newY; // put the triangle A B C (hence I) on the negative side
      }
      newY = std::min(newY, 0.0);
      double b0 = fromBase ? mu0 * childLength : (1.0 - mu0) * childLength;
      double b1 = fromBase ? mu1 * childLength : (1.0 - mu1) * childLength;
      if (b0 > b1)
      {
        std::swap(b0, b1);
      }
      b0 = std::clamp(b0, 0.0, childLength);
      b1 = std::clamp(b1, 0.0, childLength);
      this->Emit(twin, b0, b1, newX, newY, w.Sigma);
    }
  }

  /**
   * Zero-area triangle A B C (C on the line of A B, at x = cx): it has no interior, so every
   * ray of w leaves at the same point through the edge (A C or C B) that covers it on the line.
   * The child keeps the source, mirrored to the back side (the triangle beyond is in front).
   */
  void PassThroughDegenerate(const Window& w)
  {
    const int triangle = w.HalfEdge / 3;
    const int corner = w.HalfEdge % 3;
    const auto& vertices = this->Mesh.GetTriangle(triangle);
    const Frame& frame = this->Solver.Frames[w.HalfEdge];
    const double length = frame.Length;
    const double cx = frame.ApexX;
    const int a = vertices[corner];
    const int b = vertices[(corner + 1) % 3];
    const int c = vertices[(corner + 2) % 3];
    const double tolerance = 1e-10 * length;
    if (cx >= w.B0 - tolerance && cx <= w.B1 + tolerance)
    {
      this->UpdateVertex(c, w.Sigma + Distance2D(w.SourceX, w.SourceY, cx, 0.0));
    }
    // Child half-edges C -> A and B -> C, with the x coordinates of their end vertices.
    const int childHalfEdges[2] = { 3 * triangle + (corner + 2) % 3,
      3 * triangle + (corner + 1) % 3 };
    const int childVertices[2][2] = { { c, a }, { b, c } };
    const double childX[2][2] = { { cx, 0.0 }, { length, cx } };
    for (int k = 0; k < 2; ++k)
    {
      const double low = std::max(w.B0, std::min(childX[k][0], childX[k][1]));
      const double high = std::min(w.B1, std::max(childX[k][0], childX[k][1]));
      if (!(high > low))
      {
        continue;
      }
      const int h = childHalfEdges[k];
      for (auto i = this->Solver.TwinOffsets[h]; i < this->Solver.TwinOffsets[h + 1]; ++i)
      {
        const int twin = this->Solver.Twins[i];
        const bool fromFirst = this->Mesh.GetTriangle(twin / 3)[twin % 3] == childVertices[k][0];
        const double originX = fromFirst ? childX[k][0] : childX[k][1];
        const double otherX = fromFirst ? childX[k][1] : childX[k][0];
        const double direction = otherX >= originX ? 1.0 : -1.0;
        const double childLength = this->Solver.Frames[twin].Length;
        double b0 = std::clamp((low - originX) * direction, 0.0, childLength);
        double b1 = std::clamp((high - originX) * direction, 0.0, childLength);
        if (b0 > b1)
        {
          std::swap(b0, b1);
        }
        this->Emit(twin, b0, b1, (w.SourceX - originX) * direction, -std::abs(w.SourceY), w.Sigma);
      }
    }
  }

  /// Dijkstra on the edge graph seeded with every computed distance: a safety net that only
  /// changes vertices the windows missed (or all of them when the budget was exceeded).
  void RelaxAlongEdges()
  {
    using Entry = std::pair<double, int>;
    std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> heap;
    const int numberOfVertices = this->Mesh.GetNumberOfVertices();
    for (int v = 0; v < numberOfVertices; ++v)
    {
      if (this->Distances[v] < Infinity)
      {
        heap.emplace(this->Distances[v], v);
      }
    }
    std::vector<unsigned char> repaired(static_cast<std::size_t>(numberOfVertices), 0);
    while (!heap.empty())
    {
      const auto [distance, vertex] = heap.top();
      heap.pop();
      if (distance > this->Distances[vertex])
      {
        continue;
      }
      const Eigen::Vector3d& point = this->Mesh.GetPoint(vertex);
      for (const int* n = this->Mesh.NeighborsBegin(vertex); n != this->Mesh.NeighborsEnd(vertex);
           ++n)
      {
        const double candidate = distance + (this->Mesh.GetPoint(*n) - point).norm();
        // Round-off level improvements are not repairs.
        if (candidate < this->Distances[*n] * (1.0 - 1e-12) - this->Solver.Margin)
        {
          this->Distances[*n] = candidate;
          repaired[*n] = 1;
          heap.emplace(candidate, *n);
        }
      }
    }
    for (unsigned char flag : repaired)
    {
      this->Statistics.VerticesRepaired += flag;
    }
  }

  const ExactGeodesicSolver& Solver;
  const TriangleMesh& Mesh;
  ExactGeodesicStatistics& Statistics;
  std::vector<double> Distances;     ///< d(v): best distance found so far
  std::vector<CornerRecord> Corners; ///< per triangle corner
  std::vector<unsigned char> Forced; ///< seeds: always propagated as pseudo-sources
  std::priority_queue<QueueEntry, std::vector<QueueEntry>, LaterEntry> Queue;
  std::vector<Window> Pool;   ///< queued windows
  std::vector<int> FreeSlots; ///< recycled pool slots
  std::int64_t WindowBudget = 0;
};

ExactGeodesicSolver::ExactGeodesicSolver(
  const TriangleMesh& mesh, const ExactGeodesicParameters& parameters)
  : Mesh(mesh)
  , Parameters(parameters)
{
  const Timer timer;
  const int numberOfTriangles = mesh.GetNumberOfTriangles();
  const int numberOfVertices = mesh.GetNumberOfVertices();
  const std::size_t numberOfHalfEdges = static_cast<std::size_t>(numberOfTriangles) * 3;

  // Unfolding frames and zero-area triangles.
  this->Frames.resize(numberOfHalfEdges);
  this->DegenerateTriangle.assign(static_cast<std::size_t>(numberOfTriangles), 0);
  this->PseudoSource.assign(static_cast<std::size_t>(numberOfVertices), 0);
  std::vector<double> angleSums(static_cast<std::size_t>(numberOfVertices), 0.0);
  for (int t = 0; t < numberOfTriangles; ++t)
  {
    const auto& vertices = mesh.GetTriangle(t);
    double longest = 0.0;
    for (int e = 0; e < 3; ++e)
    {
      const Eigen::Vector3d& a = mesh.GetPoint(vertices[e]);
      const Eigen::Vector3d edge = mesh.GetPoint(vertices[(e + 1) % 3]) - a;
      const Eigen::Vector3d toApex = mesh.GetPoint(vertices[(e + 2) % 3]) - a;
      EdgeFrame& frame = this->Frames[3 * static_cast<std::size_t>(t) + e];
      frame.Length = edge.norm();
      longest = std::max(longest, frame.Length);
      if (frame.Length > 0.0)
      {
        frame.ApexX = toApex.dot(edge) / frame.Length;
        frame.ApexY = toApex.cross(edge).norm() / frame.Length;
      }
      else
      {
        frame.ApexX = 0.0;
        frame.ApexY = 0.0;
      }
      // Interior angle at corner e (atan2 is accurate for tiny and near-pi angles).
      const Eigen::Vector3d back = mesh.GetPoint(vertices[(e + 2) % 3]) - a;
      angleSums[vertices[e]] += std::atan2(edge.cross(back).norm(), edge.dot(back));
    }
    for (int e = 0; e < 3; ++e)
    {
      const EdgeFrame& frame = this->Frames[3 * static_cast<std::size_t>(t) + e];
      // Zero area, or so thin that unfolding through it is meaningless: height < 1e-12 * size.
      if (!(frame.Length > 0.0) || !(frame.ApexY > 1e-12 * longest) ||
        !std::isfinite(frame.ApexX + frame.ApexY))
      {
        this->DegenerateTriangle[t] = 1;
      }
    }
    if (this->DegenerateTriangle[t])
    {
      for (int corner : vertices)
      {
        this->PseudoSource[corner] = 1; // paths may have to bend around the skipped triangle
      }
    }
  }

  // Half-edges sharing an undirected edge: sort (min vertex, max vertex, half-edge).
  struct Key
  {
    int Low;
    int High;
    int HalfEdge;
  };
  std::vector<Key> keys(numberOfHalfEdges);
  for (std::size_t h = 0; h < numberOfHalfEdges; ++h)
  {
    const auto& vertices = mesh.GetTriangle(static_cast<int>(h / 3));
    const int a = vertices[h % 3];
    const int b = vertices[(h % 3 + 1) % 3];
    keys[h] = { std::min(a, b), std::max(a, b), static_cast<int>(h) };
  }
  std::sort(keys.begin(), keys.end(),
    [](const Key& x, const Key& y)
    {
      return x.Low != y.Low ? x.Low < y.Low
                            : (x.High != y.High ? x.High < y.High : x.HalfEdge < y.HalfEdge);
    });
  std::vector<int> groupBegin(numberOfHalfEdges);
  std::vector<int> groupEnd(numberOfHalfEdges);
  for (std::size_t i = 0; i < numberOfHalfEdges;)
  {
    std::size_t j = i;
    while (j < numberOfHalfEdges && keys[j].Low == keys[i].Low && keys[j].High == keys[i].High)
    {
      ++j;
    }
    for (std::size_t k = i; k < j; ++k)
    {
      groupBegin[keys[k].HalfEdge] = static_cast<int>(i);
      groupEnd[keys[k].HalfEdge] = static_cast<int>(j);
    }
    if (j - i != 2)
    {
      // Boundary (1) or non-manifold (> 2) edge: geodesics may bend at its end points.
      this->PseudoSource[keys[i].Low] = 1;
      this->PseudoSource[keys[i].High] = 1;
    }
    i = j;
  }
  this->TwinOffsets.assign(numberOfHalfEdges + 1, 0);
  for (std::size_t h = 0; h < numberOfHalfEdges; ++h)
  {
    this->TwinOffsets[h + 1] = this->TwinOffsets[h] + (groupEnd[h] - groupBegin[h] - 1);
  }
  this->Twins.resize(static_cast<std::size_t>(this->TwinOffsets.back()));
  for (std::size_t h = 0; h < numberOfHalfEdges; ++h)
  {
    auto cursor = this->TwinOffsets[h];
    for (int k = groupBegin[h]; k < groupEnd[h]; ++k)
    {
      if (keys[k].HalfEdge != static_cast<int>(h))
      {
        this->Twins[cursor++] = keys[k].HalfEdge;
      }
    }
  }

  // Saddles, and non-manifold vertices (triangle fans touching at the vertex): a single
  // closed fan has as many triangles as neighbors, and its triangles are edge-connected.
  for (int v = 0; v < numberOfVertices; ++v)
  {
    if (angleSums[v] > TwoPi + parameters.SaddleAngleTolerance)
    {
      this->PseudoSource[v] = 1;
    }
    const auto fanSize = this->Mesh.TrianglesEnd(v) - this->Mesh.TrianglesBegin(v);
    const auto neighborCount = this->Mesh.NeighborsEnd(v) - this->Mesh.NeighborsBegin(v);
    if (fanSize != neighborCount)
    {
      this->PseudoSource[v] = 1;
      continue;
    }
    if (this->PseudoSource[v] || fanSize == 0)
    {
      continue;
    }
    // Flood the fan through the half-edges incident to v.
    std::vector<int> fan(mesh.TrianglesBegin(v), mesh.TrianglesEnd(v));
    std::vector<unsigned char> reached(fan.size(), 0);
    std::vector<int> stack{ 0 };
    reached[0] = 1;
    std::size_t reachedCount = 1;
    while (!stack.empty())
    {
      const int t = fan[stack.back()];
      stack.pop_back();
      const auto& vertices = mesh.GetTriangle(t);
      for (int e = 0; e < 3; ++e)
      {
        if (vertices[e] != v && vertices[(e + 1) % 3] != v)
        {
          continue;
        }
        const std::size_t h = 3 * static_cast<std::size_t>(t) + e;
        for (auto i = this->TwinOffsets[h]; i < this->TwinOffsets[h + 1]; ++i)
        {
          const int other = this->Twins[i] / 3;
          const auto found = std::find(fan.begin(), fan.end(), other) - fan.begin();
          if (found < static_cast<long>(fan.size()) && !reached[found])
          {
            reached[found] = 1;
            ++reachedCount;
            stack.push_back(static_cast<int>(found));
          }
        }
      }
    }
    if (reachedCount != fan.size())
    {
      this->PseudoSource[v] = 1;
    }
  }

  this->Margin = 1e-10 * std::max(mesh.GetMeanEdgeLength(), 1e-300);
  this->SetupSeconds = timer.GetSeconds();
}

ExactGeodesicSolver::~ExactGeodesicSolver() = default;

std::vector<double> ExactGeodesicSolver::Compute(const std::vector<int>& seeds) const
{
  return this->Compute(seeds, nullptr);
}

std::vector<double> ExactGeodesicSolver::Compute(
  const std::vector<int>& seeds, ExactGeodesicStatistics* statistics) const
{
  ExactGeodesicStatistics local;
  ExactGeodesicPropagation propagation(*this, statistics ? *statistics : local);
  if (statistics)
  {
    *statistics = ExactGeodesicStatistics();
  }
  return propagation.Run(seeds);
}

int ExactGeodesicSolver::GetNumberOfPseudoSourceVertices() const
{
  return static_cast<int>(std::count(this->PseudoSource.begin(), this->PseudoSource.end(), 1));
}

std::unique_ptr<GeodesicSolver> CreateExactGeodesicSolver(
  const TriangleMesh& mesh, const ExactGeodesicParameters& parameters)
{
  return std::make_unique<ExactGeodesicSolver>(mesh, parameters);
}

} // namespace meshskeleton
