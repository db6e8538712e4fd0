// SPDX-License-Identifier: BSD-3-Clause
#include "IntrinsicDelaunay.h"

#include "TriangleMesh.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace meshskeleton
{

namespace
{

constexpr double Pi = 3.14159265358979323846;

/// Angle opposite side `a` (law of cosines, clamped).
double AngleFromLengths(double a, double b, double c)
{
  const double denominator = 2.0 * b * c;
  if (denominator <= 0.0)
  {
    return 0.0;
  }
  return std::acos(std::clamp((b * b + c * c - a * a) / denominator, -1.0, 1.0));
}

} // namespace

/// Triangle area from its side lengths (Kahan's stable Heron formula); 0 when degenerate.
double AreaFromLengths(double a, double b, double c)
{
  if (a < b)
  {
    std::swap(a, b);
  }
  if (a < c)
  {
    std::swap(a, c);
  }
  if (b < c)
  {
    std::swap(b, c);
  }
  const double product = (a + (b + c)) * (c - (a - b)) * (c + (a - b)) * (a + (b - c));
  return product > 0.0 ? 0.25 * std::sqrt(product) : 0.0;
}

/// Cotangent of the angle opposite side `a` in a triangle of sides a, b, c and area `area`.
double CotangentFromLengths(double a, double b, double c, double area)
{
  const double numerator = b * b + c * c - a * a;
  if (area <= 0.0)
  {
    return numerator >= 0.0 ? CotangentLimit : -CotangentLimit;
  }
  return std::clamp(numerator / (4.0 * area), -CotangentLimit, CotangentLimit);
}

void IntrinsicTriangulation::Build(const TriangleMesh& mesh)
{
  const std::int64_t numberOfTriangles = mesh.GetNumberOfTriangles();
  this->Vertices = mesh.GetTriangles();
  this->Lengths.resize(static_cast<std::size_t>(numberOfTriangles));
  for (std::int64_t t = 0; t < numberOfTriangles; ++t)
  {
    for (int side = 0; side < 3; ++side)
    {
      this->Lengths[t][side] =
        (mesh.GetPoint(this->Vertices[t][(side + 1) % 3]) - mesh.GetPoint(this->Vertices[t][side]))
          .norm();
    }
  }

  // Pair half-edges by sorting on the unordered vertex pair.
  const std::int64_t numberOfHalfEdges = 3 * numberOfTriangles;
  std::vector<std::pair<std::uint64_t, std::int64_t>> keys(
    static_cast<std::size_t>(numberOfHalfEdges));
  for (std::int64_t h = 0; h < numberOfHalfEdges; ++h)
  {
    const int from = this->Vertices[h / 3][h % 3];
    const int to = this->Vertices[h / 3][(h % 3 + 1) % 3];
    keys[h] = { UndirectedEdgeKey(from, to), h };
  }
  std::sort(keys.begin(), keys.end());
  this->Twin.assign(static_cast<std::size_t>(numberOfHalfEdges), -1);
  this->Flippable.assign(static_cast<std::size_t>(numberOfHalfEdges), 0);
  this->BoundaryVertex.assign(static_cast<std::size_t>(mesh.GetNumberOfVertices()), 0);
  this->HasBoundary = false;
  for (std::size_t begin = 0; begin < keys.size();)
  {
    std::size_t end = begin + 1;
    while (end < keys.size() && keys[end].first == keys[begin].first)
    {
      ++end;
    }
    if (end - begin == 1)
    {
      const std::int64_t h = keys[begin].second;
      this->BoundaryVertex[this->Vertices[h / 3][h % 3]] = 1;
      this->BoundaryVertex[this->Vertices[h / 3][(h % 3 + 1) % 3]] = 1;
      this->HasBoundary = true;
    }
    else if (end - begin == 2)
    {
      const std::int64_t first = keys[begin].second;
      const std::int64_t second = keys[begin + 1].second;
      this->Twin[first] = second;
      this->Twin[second] = first;
      // Flips assume opposite orientation of the two half-edges.
      const bool consistent =
        this->Vertices[first / 3][first % 3] != this->Vertices[second / 3][second % 3];
      this->Flippable[first] = this->Flippable[second] = consistent ? 1 : 0;
    }
    // More than two triangles on an edge: non-manifold, left unpaired and never flipped.
    begin = end;
  }
}

double IntrinsicTriangulation::CotangentOpposite(std::int64_t halfEdge) const
{
  const auto& lengths = this->Lengths[halfEdge / 3];
  const int side = static_cast<int>(halfEdge % 3);
  const double a = lengths[side];
  const double b = lengths[(side + 1) % 3];
  const double c = lengths[(side + 2) % 3];
  return CotangentFromLengths(a, b, c, AreaFromLengths(a, b, c));
}

bool IntrinsicTriangulation::FlipIfNotDelaunay(std::int64_t h)
{
  const std::int64_t g = this->Twin[h];
  if (g < 0 || !this->Flippable[h])
  {
    return false;
  }
  // Locally Delaunay when the opposite angles sum to at most pi (cot sum >= 0).
  if (this->CotangentOpposite(h) + this->CotangentOpposite(g) >= -1e-12)
  {
    return false;
  }
  const std::int64_t t = h / 3;
  const std::int64_t u = g / 3;
  const int s = static_cast<int>(h % 3);
  const int r = static_cast<int>(g % 3);
  // Triangle t = (a, b, c) with h = a->b; triangle u = (b, a, d) with g = b->a.
  const int a = this->Vertices[t][s];
  const int b = this->Vertices[t][(s + 1) % 3];
  const int c = this->Vertices[t][(s + 2) % 3];
  const int d = this->Vertices[u][(r + 2) % 3];
  if (c == d || t == u)
  {
    return false;
  }
  const double lengthAB = this->Lengths[t][s];
  const double lengthBC = this->Lengths[t][(s + 1) % 3];
  const double lengthCA = this->Lengths[t][(s + 2) % 3];
  const double lengthAD = this->Lengths[u][(r + 1) % 3];
  const double lengthDB = this->Lengths[u][(r + 2) % 3];
  // The quadrilateral a, d, b, c must be strictly convex at a and b.
  const double angleA =
    AngleFromLengths(lengthBC, lengthAB, lengthCA) + AngleFromLengths(lengthDB, lengthAB, lengthAD);
  const double angleB =
    AngleFromLengths(lengthCA, lengthAB, lengthBC) + AngleFromLengths(lengthAD, lengthAB, lengthDB);
  if (angleA >= Pi - 1e-9 || angleB >= Pi - 1e-9)
  {
    return false;
  }
  // New diagonal c-d from a planar layout of the two triangles: a at the origin, b on +x.
  const double xC =
    (lengthAB * lengthAB + lengthCA * lengthCA - lengthBC * lengthBC) / (2 * lengthAB);
  const double yC = std::sqrt(std::max(0.0, lengthCA * lengthCA - xC * xC));
  const double xD =
    (lengthAB * lengthAB + lengthAD * lengthAD - lengthDB * lengthDB) / (2 * lengthAB);
  const double yD = -std::sqrt(std::max(0.0, lengthAD * lengthAD - xD * xD));
  const double lengthCD = std::hypot(xC - xD, yC - yD);
  if (!(lengthCD > 0.0))
  {
    return false;
  }

  // Outer half-edges and their twins, before rewriting.
  const std::int64_t halfEdgeBC = 3 * t + (s + 1) % 3;
  const std::int64_t halfEdgeCA = 3 * t + (s + 2) % 3;
  const std::int64_t halfEdgeAD = 3 * u + (r + 1) % 3;
  const std::int64_t halfEdgeDB = 3 * u + (r + 2) % 3;
  const std::int64_t twinBC = this->Twin[halfEdgeBC];
  const std::int64_t twinCA = this->Twin[halfEdgeCA];
  const std::int64_t twinAD = this->Twin[halfEdgeAD];
  const std::int64_t twinDB = this->Twin[halfEdgeDB];
  const char flipBC = this->Flippable[halfEdgeBC];
  const char flipCA = this->Flippable[halfEdgeCA];
  const char flipAD = this->Flippable[halfEdgeAD];
  const char flipDB = this->Flippable[halfEdgeDB];

  // New t = (a, d, c), new u = (d, b, c); both counter-clockwise like the quad a, d, b, c.
  this->Vertices[t] = { a, d, c };
  this->Lengths[t] = { lengthAD, lengthCD, lengthCA };
  this->Vertices[u] = { d, b, c };
  this->Lengths[u] = { lengthDB, lengthBC, lengthCD };
  auto link = [this](std::int64_t halfEdge, std::int64_t twin, char flippable)
  {
    this->Twin[halfEdge] = twin;
    this->Flippable[halfEdge] = flippable;
    if (twin >= 0)
    {
      this->Twin[twin] = halfEdge;
    }
  };
  link(3 * t + 0, twinAD, flipAD);
  link(3 * t + 2, twinCA, flipCA);
  link(3 * u + 0, twinDB, flipDB);
  link(3 * u + 1, twinBC, flipBC);
  link(3 * t + 1, 3 * u + 2, 1);
  return true;
}

std::int64_t IntrinsicTriangulation::MakeDelaunay()
{
  const auto numberOfHalfEdges = static_cast<std::int64_t>(this->Twin.size());
  std::vector<std::int64_t> stack;
  std::vector<char> queued(static_cast<std::size_t>(numberOfHalfEdges), 0);
  for (std::int64_t h = 0; h < numberOfHalfEdges; ++h)
  {
    if (this->Twin[h] > h)
    {
      stack.push_back(h);
      queued[h] = 1;
    }
  }
  std::int64_t flips = 0;
  const std::int64_t maximumFlips = 20 * numberOfHalfEdges + 1000;
  while (!stack.empty() && flips < maximumFlips)
  {
    const std::int64_t h = stack.back();
    stack.pop_back();
    queued[h] = 0;
    const std::int64_t g = this->Twin[h];
    if (g >= 0)
    {
      queued[g] = 0;
    }
    if (!this->FlipIfNotDelaunay(h))
    {
      continue;
    }
    ++flips;
    // After the flip t = h/3 and u = g/3 hold the four outer edges at sides 0, 2 and 0, 1.
    const std::int64_t t = h / 3;
    const std::int64_t u = g / 3;
    for (std::int64_t outer : { 3 * t + 0, 3 * t + 2, 3 * u + 0, 3 * u + 1 })
    {
      const std::int64_t twin = this->Twin[outer];
      if (twin >= 0 && !queued[outer] && !queued[twin])
      {
        queued[outer] = 1;
        stack.push_back(outer);
      }
    }
  }
  return flips;
}

} // namespace meshskeleton
