// SPDX-License-Identifier: BSD-3-Clause
#include "SurfacePaths.h"

#include "Infinity.h"
#include "TriangleMesh.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <utility>

namespace meshskeleton
{

namespace
{

constexpr double BarycentricTolerance = 1e-9;

/// Where a straight descent step inside one triangle ends.
struct FaceStep
{
  bool Valid = false;
  double SquaredGradient = 0.0; ///< |grad d|^2 in the triangle (steepness, to pick a triangle)
  std::array<double, 3> Barycentric = { 0.0, 0.0, 0.0 }; ///< exit point
};

class PathTracer
{
public:
  PathTracer(const TriangleMesh& mesh, const std::vector<double>& distances, std::vector<int> seeds)
    : Mesh(mesh)
    , Distances(distances)
    , Seeds(std::move(seeds))
  {
    std::sort(this->Seeds.begin(), this->Seeds.end());
  }

  SurfacePath Trace(int target);

private:
  bool IsSeed(int vertex) const
  {
    return std::binary_search(this->Seeds.begin(), this->Seeds.end(), vertex);
  }

  /// Straight walk along -grad d from barycentric `start` in `triangle`; invalid when the
  /// descent direction does not enter the triangle from there.
  FaceStep StepAcross(int triangle, const std::array<double, 3>& start) const
  {
    FaceStep step;
    const auto& corners = this->Mesh.GetTriangle(triangle);
    const Eigen::Vector3d& p0 = this->Mesh.GetPoint(corners[0]);
    const Eigen::Vector3d edge1 = this->Mesh.GetPoint(corners[1]) - p0;
    const Eigen::Vector3d edge2 = this->Mesh.GetPoint(corners[2]) - p0;
    const double g11 = edge1.squaredNorm();
    const double g12 = edge1.dot(edge2);
    const double g22 = edge2.squaredNorm();
    const double determinant = g11 * g22 - g12 * g12;
    if (!(determinant > 1e-14 * g11 * g22))
    {
      return step; // degenerate triangle: no gradient
    }
    // grad d = alpha e1 + beta e2 with grad d . e_k = d_k - d_0 (Gram system).
    const double delta1 = this->Distances[corners[1]] - this->Distances[corners[0]];
    const double delta2 = this->Distances[corners[2]] - this->Distances[corners[0]];
    const double alpha = (g22 * delta1 - g12 * delta2) / determinant;
    const double beta = (g11 * delta2 - g12 * delta1) / determinant;
    step.SquaredGradient = alpha * delta1 + beta * delta2;
    if (!(step.SquaredGradient > 0.0))
    {
      return step;
    }
    // Moving by -grad d changes the barycentric coordinates by (alpha + beta, -alpha, -beta).
    std::array<double, 3> direction = { alpha + beta, -alpha, -beta };
    const double largest =
      std::max({ std::abs(direction[0]), std::abs(direction[1]), std::abs(direction[2]) });
    for (double& component : direction)
    {
      component /= largest;
    }
    double exitParameter = Infinity;
    int exitCorner = -1;
    for (int corner = 0; corner < 3; ++corner)
    {
      if (start[corner] <= BarycentricTolerance)
      {
        if (direction[corner] < -BarycentricTolerance)
        {
          return step; // would leave the triangle immediately
        }
        direction[corner] = std::max(direction[corner], 0.0);
      }
      else if (direction[corner] < 0.0)
      {
        const double parameter = start[corner] / -direction[corner];
        if (parameter < exitParameter)
        {
          exitParameter = parameter;
          exitCorner = corner;
        }
      }
    }
    if (exitCorner < 0 || !(exitParameter > 0.0))
    {
      return step;
    }
    double sum = 0.0;
    for (int corner = 0; corner < 3; ++corner)
    {
      step.Barycentric[corner] = corner == exitCorner
        ? 0.0
        : std::max(0.0, start[corner] + exitParameter * direction[corner]);
      sum += step.Barycentric[corner];
    }
    if (!(sum > 0.0))
    {
      return step;
    }
    for (double& component : step.Barycentric)
    {
      component /= sum;
    }
    step.Valid = true;
    return step;
  }

  /// Converts a barycentric point of `triangle` into a path point (snapping near vertices).
  SurfacePathPoint MakePoint(int triangle, const std::array<double, 3>& barycentric) const
  {
    const auto& corners = this->Mesh.GetTriangle(triangle);
    SurfacePathPoint point;
    int zeroCount = 0;
    int largestCorner = 0;
    for (int corner = 0; corner < 3; ++corner)
    {
      zeroCount += barycentric[corner] <= BarycentricTolerance ? 1 : 0;
      if (barycentric[corner] > barycentric[largestCorner])
      {
        largestCorner = corner;
      }
    }
    if (zeroCount >= 2)
    {
      return this->MakeVertexPoint(corners[largestCorner]);
    }
    // On the edge opposite the (single) zero coordinate.
    int zeroCorner = 0;
    for (int corner = 0; corner < 3; ++corner)
    {
      if (barycentric[corner] < barycentric[zeroCorner])
      {
        zeroCorner = corner;
      }
    }
    const int cornerA = (zeroCorner + 1) % 3;
    const int cornerB = (zeroCorner + 2) % 3;
    point.VertexA = corners[cornerA];
    point.VertexB = corners[cornerB];
    point.Parameter = barycentric[cornerB] / (barycentric[cornerA] + barycentric[cornerB]);
    point.Position = (1.0 - point.Parameter) * this->Mesh.GetPoint(point.VertexA) +
      point.Parameter * this->Mesh.GetPoint(point.VertexB);
    return point;
  }

  SurfacePathPoint MakeVertexPoint(int vertex) const
  {
    SurfacePathPoint point;
    point.VertexA = vertex;
    point.Position = this->Mesh.GetPoint(vertex);
    return point;
  }

  /// A seed among the corners of `triangle`, or -1.
  int SeedCorner(int triangle) const
  {
    for (int corner : this->Mesh.GetTriangle(triangle))
    {
      if (this->IsSeed(corner))
      {
        return corner;
      }
    }
    return -1;
  }

  /// Neighbor with the steepest strictly decreasing distance, or -1 at a local minimum.
  int SteepestNeighbor(int vertex) const
  {
    int best = -1;
    double bestSlope = 0.0;
    for (const int* neighbor = this->Mesh.NeighborsBegin(vertex);
         neighbor != this->Mesh.NeighborsEnd(vertex); ++neighbor)
    {
      const double drop = this->Distances[*neighbor] - this->Distances[vertex];
      if (!(drop < 0.0))
      {
        continue;
      }
      const double length = (this->Mesh.GetPoint(*neighbor) - this->Mesh.GetPoint(vertex)).norm();
      const double slope = length > 0.0 ? drop / length : -std::numeric_limits<double>::max();
      if (slope < bestSlope)
      {
        bestSlope = slope;
        best = *neighbor;
      }
    }
    return best;
  }

  const TriangleMesh& Mesh;
  const std::vector<double>& Distances;
  std::vector<int> Seeds;
};

SurfacePath PathTracer::Trace(int target)
{
  SurfacePath path;
  const int numberOfVertices = this->Mesh.GetNumberOfVertices();
  if (target < 0 || target >= numberOfVertices ||
    static_cast<int>(this->Distances.size()) != numberOfVertices)
  {
    return path;
  }
  std::vector<SurfacePathPoint>& points = path.Points;
  points.push_back(this->MakeVertexPoint(target));
  if (this->IsSeed(target))
  {
    path.ReachedSeed = true;
    return path;
  }
  if (!std::isfinite(this->Distances[target]))
  {
    return path;
  }

  auto finishAtSeed = [&](int seed)
  {
    points.push_back(this->MakeVertexPoint(seed));
    path.ReachedSeed = true;
  };

  // Face-crossing phase, bounded: a geodesic crosses each triangle at most a few times.
  const std::int64_t maximumSteps =
    4 * static_cast<std::int64_t>(this->Mesh.GetNumberOfTriangles()) + 64;
  int previousTriangle = -1;
  bool stuck = false;
  for (std::int64_t stepCount = 0; stepCount < maximumSteps && !path.ReachedSeed && !stuck;
       ++stepCount)
  {
    SurfacePathPoint& current = points.back();
    if (current.IsVertex())
    {
      const int vertex = current.VertexA;
      if (this->IsSeed(vertex))
      {
        path.ReachedSeed = true;
        break;
      }
      // In the one-ring of a seed: the connecting edge is the last segment.
      int bestTriangle = -1;
      FaceStep bestStep;
      int seed = -1;
      for (const int* triangle = this->Mesh.TrianglesBegin(vertex);
           triangle != this->Mesh.TrianglesEnd(vertex) && seed < 0; ++triangle)
      {
        seed = this->SeedCorner(*triangle);
        const auto& corners = this->Mesh.GetTriangle(*triangle);
        std::array<double, 3> start = { 0.0, 0.0, 0.0 };
        for (int corner = 0; corner < 3; ++corner)
        {
          start[corner] = corners[corner] == vertex ? 1.0 : 0.0;
        }
        const FaceStep step = this->StepAcross(*triangle, start);
        if (step.Valid && step.SquaredGradient > bestStep.SquaredGradient)
        {
          bestStep = step;
          bestTriangle = *triangle;
        }
      }
      if (seed >= 0)
      {
        finishAtSeed(seed);
        break;
      }
      if (bestTriangle >= 0)
      {
        current.Triangle = bestTriangle;
        points.push_back(this->MakePoint(bestTriangle, bestStep.Barycentric));
        previousTriangle = bestTriangle;
        continue;
      }
      // No triangle descends from here: steepest edge.
      const int next = this->SteepestNeighbor(vertex);
      if (next < 0)
      {
        stuck = true;
        break;
      }
      path.UsedEdgeFallback = true;
      points.push_back(this->MakeVertexPoint(next));
      previousTriangle = -1;
      continue;
    }

    // On edge (A, B): continue into a triangle on the other side of the edge.
    const int vertexA = current.VertexA;
    const int vertexB = current.VertexB;
    int nextTriangle = -1;
    FaceStep nextStep;
    int seed = -1;
    int seedTriangle = -1;
    for (const int* triangle = this->Mesh.TrianglesBegin(vertexA);
         triangle != this->Mesh.TrianglesEnd(vertexA) && seed < 0; ++triangle)
    {
      const auto& corners = this->Mesh.GetTriangle(*triangle);
      if (*triangle == previousTriangle ||
        std::find(corners.begin(), corners.end(), vertexB) == corners.end())
      {
        continue;
      }
      seed = this->SeedCorner(*triangle);
      seedTriangle = *triangle;
      std::array<double, 3> start = { 0.0, 0.0, 0.0 };
      for (int corner = 0; corner < 3; ++corner)
      {
        start[corner] = corners[corner] == vertexA ? 1.0 - current.Parameter
          : corners[corner] == vertexB             ? current.Parameter
                                                   : 0.0;
      }
      const FaceStep step = this->StepAcross(*triangle, start);
      if (step.Valid && step.SquaredGradient > nextStep.SquaredGradient)
      {
        nextStep = step;
        nextTriangle = *triangle;
      }
    }
    if (seed >= 0)
    {
      current.Triangle = seedTriangle;
      finishAtSeed(seed); // straight inside the triangle holding the seed
      break;
    }
    if (nextTriangle >= 0)
    {
      current.Triangle = nextTriangle;
      points.push_back(this->MakePoint(nextTriangle, nextStep.Barycentric));
      previousTriangle = nextTriangle;
      continue;
    }
    // Valley along the edge (or boundary edge): slide to its lower end.
    const int lower = this->Distances[vertexA] <= this->Distances[vertexB] ? vertexA : vertexB;
    points.push_back(this->MakeVertexPoint(lower));
    previousTriangle = -1;
  }

  if (!path.ReachedSeed)
  {
    // Edge steepest descent: the vertex distance strictly decreases, so at most N steps.
    SurfacePathPoint last = points.back();
    int vertex = last.VertexA;
    if (!last.IsVertex())
    {
      vertex = this->Distances[last.VertexA] <= this->Distances[last.VertexB] ? last.VertexA
                                                                              : last.VertexB;
      points.push_back(this->MakeVertexPoint(vertex));
    }
    for (int count = 0; count < numberOfVertices && !path.ReachedSeed; ++count)
    {
      if (this->IsSeed(vertex))
      {
        path.ReachedSeed = true;
        break;
      }
      const int next = this->SteepestNeighbor(vertex);
      if (next < 0)
      {
        break;
      }
      path.UsedEdgeFallback = true;
      points.push_back(this->MakeVertexPoint(next));
      vertex = next;
    }
  }
  std::reverse(points.begin(), points.end());
  // After reversing, "Triangle" must describe the segment towards the next point.
  for (std::size_t i = 0; i + 1 < points.size(); ++i)
  {
    points[i].Triangle = points[i + 1].Triangle;
  }
  if (!points.empty())
  {
    points.back().Triangle = -1;
  }
  return path;
}

} // namespace

double SurfacePath::ComputeLength() const
{
  double length = 0.0;
  for (std::size_t i = 1; i < this->Points.size(); ++i)
  {
    length += (this->Points[i].Position - this->Points[i - 1].Position).norm();
  }
  return length;
}

SurfacePath TraceSurfacePath(const TriangleMesh& mesh, const std::vector<double>& distances,
  const std::vector<int>& seeds, int target)
{
  return PathTracer(mesh, distances, seeds).Trace(target);
}

} // namespace meshskeleton
