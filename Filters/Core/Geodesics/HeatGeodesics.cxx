// SPDX-License-Identifier: BSD-3-Clause
#include "HeatGeodesics.h"

#include "DisjointSets.h"
#include "LongEdgeSplitting.h"
#include "TriangleMesh.h"

#include <Eigen/SparseCore>
#ifdef MESHSKELETON_HAVE_CHOLMOD
#include <Eigen/CholmodSupport> // cholmod.h and viewAsCholmod
#include <dlfcn.h>              // run-time lookup of openblas_set_num_threads
#else
#include <Eigen/OrderingMethods>
#include <Eigen/SparseCholesky>
#endif
#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <functional>
#include <limits>
#include <numeric>
#include <thread>
#include <utility>

namespace meshskeleton
{

namespace
{

using SparseMatrix = Eigen::SparseMatrix<double, Eigen::ColMajor, int>;
using Triplet = Eigen::Triplet<double, int>;

constexpr double CotangentLimit = 1e6;
constexpr double Pi = 3.14159265358979323846;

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

/**
 * Intrinsic triangulation: the original vertices with triangles described by edge lengths only.
 * Side s of triangle T goes from Vertices[T][s] to Vertices[T][(s+1)%3] and has length
 * Lengths[T][s]; Twin[3T+s] is the opposite half-edge, or a negative value (no neighbour).
 */
struct IntrinsicTriangulation
{
  std::vector<std::array<int, 3>> Vertices;
  std::vector<std::array<double, 3>> Lengths;
  std::vector<std::int64_t> Twin;
  std::vector<char> Flippable; ///< per half-edge: manifold, consistently oriented interior edge
  std::vector<char> BoundaryVertex;
  bool HasBoundary = false;

  void Build(const TriangleMesh& mesh)
  {
    const std::int64_t numberOfTriangles = mesh.GetNumberOfTriangles();
    this->Vertices = mesh.GetTriangles();
    this->Lengths.resize(static_cast<std::size_t>(numberOfTriangles));
    for (std::int64_t t = 0; t < numberOfTriangles; ++t)
    {
      for (int side = 0; side < 3; ++side)
      {
        this->Lengths[t][side] = (mesh.GetPoint(this->Vertices[t][(side + 1) % 3]) -
          mesh.GetPoint(this->Vertices[t][side]))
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

  double CotangentOpposite(std::int64_t halfEdge) const
  {
    const auto& lengths = this->Lengths[halfEdge / 3];
    const int side = static_cast<int>(halfEdge % 3);
    const double a = lengths[side];
    const double b = lengths[(side + 1) % 3];
    const double c = lengths[(side + 2) % 3];
    return CotangentFromLengths(a, b, c, AreaFromLengths(a, b, c));
  }

  /// Flips edge `h` if it is not locally Delaunay and the flip is well defined; returns true
  /// when flipped.
  bool FlipIfNotDelaunay(std::int64_t h)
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
    const double angleA = AngleFromLengths(lengthBC, lengthAB, lengthCA) +
      AngleFromLengths(lengthDB, lengthAB, lengthAD);
    const double angleB = AngleFromLengths(lengthCA, lengthAB, lengthBC) +
      AngleFromLengths(lengthAD, lengthAB, lengthDB);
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

  /// Flips until every flippable edge is locally Delaunay (bounded number of flips).
  std::int64_t MakeDelaunay()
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
};

/// Runs the jobs on up to hardware_concurrency threads (the calling thread included).
void RunConcurrently(const std::vector<std::function<void()>>& jobs)
{
  const std::size_t numberOfThreads =
    std::min<std::size_t>(jobs.size(), std::max(1u, std::thread::hardware_concurrency()));
  if (numberOfThreads <= 1)
  {
    for (const auto& job : jobs)
    {
      job();
    }
    return;
  }
  std::vector<std::thread> threads;
  for (std::size_t first = 1; first < numberOfThreads; ++first)
  {
    threads.emplace_back(
      [&jobs, first, numberOfThreads]()
      {
        for (std::size_t j = first; j < jobs.size(); j += numberOfThreads)
        {
          jobs[j]();
        }
      });
  }
  for (std::size_t j = 0; j < jobs.size(); j += numberOfThreads)
  {
    jobs[j]();
  }
  for (auto& thread : threads)
  {
    thread.join();
  }
}

#ifdef MESHSKELETON_HAVE_CHOLMOD

/**
 * While alive, limits OpenBLAS (when it is the BLAS CHOLMOD resolved to) to one thread, so that
 * factorisations running concurrently on our own threads do not oversubscribe the cores. The
 * functions are looked up at run time: no link dependency, and a no-op with any other BLAS.
 */
class ScopedSingleThreadedBlas
{
public:
  ScopedSingleThreadedBlas()
  {
    this->SetThreads =
      reinterpret_cast<void (*)(int)>(dlsym(RTLD_DEFAULT, "openblas_set_num_threads"));
    auto getThreads = reinterpret_cast<int (*)()>(dlsym(RTLD_DEFAULT, "openblas_get_num_threads"));
    if (this->SetThreads && getThreads)
    {
      this->PreviousThreads = getThreads();
      this->SetThreads(1);
    }
  }
  ~ScopedSingleThreadedBlas()
  {
    if (this->SetThreads && this->PreviousThreads > 0)
    {
      this->SetThreads(this->PreviousThreads);
    }
  }
  ScopedSingleThreadedBlas(const ScopedSingleThreadedBlas&) = delete;
  ScopedSingleThreadedBlas& operator=(const ScopedSingleThreadedBlas&) = delete;

private:
  void (*SetThreads)(int) = nullptr;
  int PreviousThreads = 0;
};

/// One cholmod_common (CHOLMOD's parameters, workspace and status). CHOLMOD is thread-safe
/// only with one of these per concurrent call, so every analysis and factor owns its own.
class CholmodContext
{
public:
  CholmodContext()
  {
    cholmod_start(&this->Common);
    this->Common.supernodal = CHOLMOD_SUPERNODAL;
    // AMD only: on these surface Laplacians METIS/NESDIS cut the fill by ~30% but cost ~1 s
    // more per 160k vertices than they save in the two numeric factorisations (measured), and
    // CHOLMOD's default would run both AMD and METIS.
    this->Common.nmethods = 1;
    this->Common.method[0].ordering = CHOLMOD_AMD;
    this->Common.postorder = 1;
    this->Common.print = 0;
  }
  ~CholmodContext() { cholmod_finish(&this->Common); }
  CholmodContext(const CholmodContext&) = delete;
  CholmodContext& operator=(const CholmodContext&) = delete;
  cholmod_common* Get() { return &this->Common; }

private:
  cholmod_common Common;
};

/// Lower triangle of a symmetric matrix as a CHOLMOD view (no copy).
cholmod_sparse ViewLowerAsCholmod(const SparseMatrix& lower)
{
  cholmod_sparse view = Eigen::viewAsCholmod(lower.selfadjointView<Eigen::Lower>());
  return view;
}

/// Fill-reducing ordering and supernodal symbolic factorisation, shared by every matrix with
/// the same pattern (each factor starts from a copy).
class CholeskyAnalysis
{
public:
  ~CholeskyAnalysis()
  {
    if (this->Symbolic)
    {
      cholmod_free_factor(&this->Symbolic, this->Context.Get());
    }
  }
  bool Analyze(const SparseMatrix& lower, const std::vector<Eigen::Vector3d>& /*points*/)
  {
    cholmod_sparse view = ViewLowerAsCholmod(lower);
    this->Symbolic = cholmod_analyze(&view, this->Context.Get());
    this->NonZeros = static_cast<std::int64_t>(this->Context.Get()->lnz);
    return this->Symbolic != nullptr && this->Context.Get()->status == CHOLMOD_OK;
  }
  cholmod_factor* GetSymbolic() const { return this->Symbolic; }
  /// Non-zeros of L (diagonal included) as predicted by the analysis.
  std::int64_t GetNumberOfNonZeros() const { return this->NonZeros; }

private:
  CholmodContext Context;
  cholmod_factor* Symbolic = nullptr;
  std::int64_t NonZeros = 0;
};

/**
 * Supernodal Cholesky factor P A P^T = L L^T computed by CHOLMOD. Solves do not call CHOLMOD:
 * they walk the supernodes with Eigen's dense triangular solve and matrix-vector product, which
 * reads the factor only. That makes Solve() const and thread-safe without a cholmod_common per
 * thread (cholmod_solve writes status and workspace in its common), and keeps the row threads
 * of MultiSourceGeodesics away from multi-threaded BLAS (no oversubscription).
 */
class CholeskyFactor
{
public:
  ~CholeskyFactor()
  {
    if (this->Factor)
    {
      cholmod_free_factor(&this->Factor, this->Context.Get());
    }
  }

  bool Factorize(const SparseMatrix& lower, const CholeskyAnalysis& analysis)
  {
    cholmod_common* common = this->Context.Get();
    this->Factor = cholmod_copy_factor(analysis.GetSymbolic(), common);
    if (!this->Factor)
    {
      return false;
    }
    this->NonZeros = analysis.GetNumberOfNonZeros();
    cholmod_sparse view = ViewLowerAsCholmod(lower);
    cholmod_factorize(&view, this->Factor, common);
    // CHOLMOD_NOT_POSDEF is only a warning status: check the factor itself.
    return common->status == CHOLMOD_OK && this->Factor->minor == this->Factor->n &&
      this->Factor->is_super && this->Factor->is_ll;
  }

  /// Non-zeros of L, diagonal included (without the supernodes' explicit zeros).
  std::int64_t GetNumberOfNonZeros() const { return this->NonZeros; }

  /// values <- A^{-1} values.
  void Solve(Eigen::VectorXd& values) const
  {
    using ConstBlock = Eigen::Map<const Eigen::MatrixXd, 0, Eigen::OuterStride<>>;
    const cholmod_factor& factor = *this->Factor;
    const auto n = static_cast<Eigen::Index>(factor.n);
    const auto* permutation = static_cast<const int*>(factor.Perm);
    const auto* firstColumn = static_cast<const int*>(factor.super);
    const auto* rowStart = static_cast<const int*>(factor.pi);
    const auto* valueStart = static_cast<const int*>(factor.px);
    const auto* rows = static_cast<const int*>(factor.s);
    const auto* entries = static_cast<const double*>(factor.x);
    const auto numberOfSupernodes = static_cast<Eigen::Index>(factor.nsuper);

    Eigen::VectorXd y(n);
    for (Eigen::Index k = 0; k < n; ++k)
    {
      y[k] = values[permutation[k]];
    }
    Eigen::VectorXd scratch(static_cast<Eigen::Index>(factor.maxesize) + 1);
    // Supernode s holds columns [first, first + columns) as a dense column-major block of
    // `height` rows (their indices at rows + rowStart[s]); its top square is lower triangular.
    auto block = [&](
                   Eigen::Index s, Eigen::Index& first, Eigen::Index& columns, Eigen::Index& height)
    {
      first = firstColumn[s];
      columns = firstColumn[s + 1] - first;
      height = rowStart[s + 1] - rowStart[s];
      return ConstBlock(entries + valueStart[s], height, columns, Eigen::OuterStride<>(height));
    };
    // Forward: L z = y.
    for (Eigen::Index s = 0; s < numberOfSupernodes; ++s)
    {
      Eigen::Index first, columns, height;
      const ConstBlock l = block(s, first, columns, height);
      auto head = y.segment(first, columns);
      l.topRows(columns).triangularView<Eigen::Lower>().solveInPlace(head);
      const Eigen::Index below = height - columns;
      if (below > 0)
      {
        scratch.head(below).noalias() = l.bottomRows(below) * head;
        const int* belowRows = rows + rowStart[s] + columns;
        for (Eigen::Index i = 0; i < below; ++i)
        {
          y[belowRows[i]] -= scratch[i];
        }
      }
    }
    // Backward: L^T x = z.
    for (Eigen::Index s = numberOfSupernodes - 1; s >= 0; --s)
    {
      Eigen::Index first, columns, height;
      const ConstBlock l = block(s, first, columns, height);
      auto head = y.segment(first, columns);
      const Eigen::Index below = height - columns;
      if (below > 0)
      {
        const int* belowRows = rows + rowStart[s] + columns;
        for (Eigen::Index i = 0; i < below; ++i)
        {
          scratch[i] = y[belowRows[i]];
        }
        head.noalias() -= l.bottomRows(below).transpose() * scratch.head(below);
      }
      l.topRows(columns).triangularView<Eigen::Lower>().transpose().solveInPlace(head);
    }
    for (Eigen::Index k = 0; k < n; ++k)
    {
      values[permutation[k]] = y[k];
    }
  }

private:
  CholmodContext Context;
  cholmod_factor* Factor = nullptr;
  std::int64_t NonZeros = 0;
};

#else // Eigen-only fallback

/**
 * Geometric nested dissection: recursively split the vertex set at the median of its longest
 * bounding-box axis, take as separator the vertices of the lower half adjacent (in the matrix
 * graph) to the upper half, and number the separator after both halves. For surface meshes
 * the separators are ~sqrt(n) long, which roughly halves the factorisation time compared with
 * Eigen's AMD on these matrices. Returns order[newIndex] = oldIndex.
 */
class NestedDissection
{
public:
  NestedDissection(const SparseMatrix& fullPattern, const std::vector<Eigen::Vector3d>& points)
    : Pattern(fullPattern)
    , Points(points)
    , Mark(static_cast<std::size_t>(fullPattern.cols()), 0)
  {
  }

  std::vector<int> Compute()
  {
    std::vector<int> vertices(static_cast<std::size_t>(this->Pattern.cols()));
    std::iota(vertices.begin(), vertices.end(), 0);
    this->Order.clear();
    this->Order.reserve(vertices.size());
    this->Split(vertices);
    return std::move(this->Order);
  }

private:
  void Split(std::vector<int>& vertices)
  {
    constexpr std::size_t LeafSize = 128;
    if (vertices.size() <= LeafSize)
    {
      this->Order.insert(this->Order.end(), vertices.begin(), vertices.end());
      return;
    }
    Eigen::Vector3d lower = Eigen::Vector3d::Constant(std::numeric_limits<double>::max());
    Eigen::Vector3d upper = -lower;
    for (int v : vertices)
    {
      lower = lower.cwiseMin(this->Points[v]);
      upper = upper.cwiseMax(this->Points[v]);
    }
    int axis = 0;
    (upper - lower).maxCoeff(&axis);
    const std::size_t middle = vertices.size() / 2;
    std::nth_element(vertices.begin(), vertices.begin() + static_cast<std::ptrdiff_t>(middle),
      vertices.end(), [&](int a, int b) { return this->Points[a][axis] < this->Points[b][axis]; });
    const int upperStamp = ++this->Stamp;
    for (std::size_t i = middle; i < vertices.size(); ++i)
    {
      this->Mark[vertices[i]] = upperStamp;
    }
    std::vector<int> lowerPart;
    std::vector<int> separator;
    lowerPart.reserve(middle);
    for (std::size_t i = 0; i < middle; ++i)
    {
      const int v = vertices[i];
      bool touchesUpper = false;
      for (SparseMatrix::InnerIterator it(this->Pattern, v); it; ++it)
      {
        if (this->Mark[it.index()] == upperStamp)
        {
          touchesUpper = true;
          break;
        }
      }
      (touchesUpper ? separator : lowerPart).push_back(v);
    }
    std::vector<int> upperPart(
      vertices.begin() + static_cast<std::ptrdiff_t>(middle), vertices.end());
    std::vector<int>().swap(vertices);
    this->Split(lowerPart);
    this->Split(upperPart);
    this->Order.insert(this->Order.end(), separator.begin(), separator.end());
  }

  const SparseMatrix& Pattern;
  const std::vector<Eigen::Vector3d>& Points;
  std::vector<int> Mark;
  int Stamp = 0;
  std::vector<int> Order;
};

using Permutation = Eigen::PermutationMatrix<Eigen::Dynamic, Eigen::Dynamic, int>;

/// Geometric nested dissection ordering shared by every factorisation (fallback path).
class CholeskyAnalysis
{
public:
  bool Analyze(const SparseMatrix& lower, const std::vector<Eigen::Vector3d>& points)
  {
    const SparseMatrix full = lower.selfadjointView<Eigen::Lower>();
    const std::vector<int> order = NestedDissection(full, points).Compute();
    this->InverseOrdering.resize(static_cast<Eigen::Index>(order.size()));
    std::copy(order.begin(), order.end(), this->InverseOrdering.indices().data());
    this->Ordering = this->InverseOrdering.inverse();
    return true;
  }

  Permutation Ordering;        ///< P of P A P^T
  Permutation InverseOrdering; ///< P^T
};

/// Eigen::SimplicialLDLT of P A P^T (header-only; not supernodal, so set-up grows faster).
class CholeskyFactor
{
public:
  bool Factorize(const SparseMatrix& lower, const CholeskyAnalysis& analysis)
  {
    SparseMatrix permuted(lower.rows(), lower.cols());
    permuted.selfadjointView<Eigen::Lower>() =
      lower.selfadjointView<Eigen::Lower>().twistedBy(analysis.Ordering);
    this->Factorization.compute(permuted);
    this->Analysis = &analysis;
    if (this->Factorization.info() != Eigen::Success)
    {
      return false;
    }
    this->NonZeros =
      static_cast<std::int64_t>(this->Factorization.matrixL().nestedExpression().nonZeros()) +
      lower.rows();
    return true;
  }

  /// Non-zeros of L, diagonal included.
  std::int64_t GetNumberOfNonZeros() const { return this->NonZeros; }

  /// values <- A^{-1} values (Eigen's solve is const and thread-safe).
  void Solve(Eigen::VectorXd& values) const
  {
    Eigen::VectorXd permuted = this->Analysis->Ordering * values;
    permuted = this->Factorization.solve(permuted);
    values = this->Analysis->InverseOrdering * permuted;
  }

private:
  // The ordering is applied by hand, so the factorisation uses the natural ordering.
  Eigen::SimplicialLDLT<SparseMatrix, Eigen::Lower, Eigen::NaturalOrdering<int>> Factorization;
  const CholeskyAnalysis* Analysis = nullptr;
  std::int64_t NonZeros = 0;
};

#endif

} // namespace

struct HeatGeodesicSolver::Internals
{
  int NumberOfVertices = 0;         ///< of the triangulation solved on (with split edges)
  int OriginalNumberOfVertices = 0; ///< of the input mesh: the distances returned
  int NumberOfAddedVertices = 0;    ///< midpoints of split long edges
  double TimeStep = 0.0;
  double SetupSeconds = 0.0;
  std::int64_t Flips = 0;
  std::string Error;
  bool HasBoundary = false;
  bool UseNeumann = true;
  bool UseDirichlet = false;

  // Per intrinsic triangle: corners, the cotangent at each corner, the area and the side
  // lengths (side s joins corners s and s+1; used to anchor the distance at the seeds).
  std::vector<std::array<int, 3>> Triangles;
  std::vector<std::array<double, 3>> Cotangents;
  std::vector<std::array<double, 3>> Lengths;
  std::vector<double> Areas;

  std::vector<int> Component; ///< component id per vertex
  int NumberOfComponents = 0;
  std::vector<char> BoundaryVertex;
  std::vector<char> PinnedVertex; ///< one per component, phi fixed to 0 there

  CholeskyAnalysis Analysis; ///< shared by every factorisation (identical patterns)
  CholeskyFactor HeatNeumann;
  CholeskyFactor HeatDirichlet;
  CholeskyFactor Poisson;

  void Setup(const TriangleMesh& mesh, const GeodesicOptions& options);
};

void HeatGeodesicSolver::Internals::Setup(const TriangleMesh& input, const GeodesicOptions& options)
{
  this->OriginalNumberOfVertices = input.GetNumberOfVertices();
  if (input.GetNumberOfVertices() == 0)
  {
    this->Error = "empty mesh";
    return;
  }
  for (const auto& triangle : input.GetTriangles())
  {
    for (int corner : triangle)
    {
      if (corner < 0 || corner >= input.GetNumberOfVertices())
      {
        this->Error = "triangle refers to a vertex out of range";
        return;
      }
    }
  }
  // Long thin triangles: their edges are split, the original vertices keep their indices.
  LongEdgeSplittingResult split;
  if (options.HeatLongEdgeFactor > 0.0 && input.GetMeanEdgeLength() > 0.0)
  {
    split = SplitLongEdges(input, options.HeatLongEdgeFactor * input.GetMeanEdgeLength());
  }
  this->NumberOfAddedVertices = split.NumberOfAddedVertices;
  const TriangleMesh& mesh = split.NumberOfAddedVertices > 0 ? split.Mesh : input;
  const int numberOfVertices = mesh.GetNumberOfVertices();
  this->NumberOfVertices = numberOfVertices;

  IntrinsicTriangulation intrinsic;
  intrinsic.Build(mesh);
  if (options.HeatIntrinsicDelaunay)
  {
    this->Flips = intrinsic.MakeDelaunay();
  }
  this->HasBoundary = intrinsic.HasBoundary;
  this->BoundaryVertex = std::move(intrinsic.BoundaryVertex);

  // Per-triangle geometry. Corner c is opposite side (c+1)%3 (side s = Vertices[s]->[s+1]).
  const double minimumCotangent = options.HeatIntrinsicDelaunay ? -CotangentLimit : 0.0;
  const std::size_t numberOfTriangles = intrinsic.Vertices.size();
  this->Triangles = std::move(intrinsic.Vertices);
  this->Lengths = std::move(intrinsic.Lengths);
  this->Cotangents.resize(numberOfTriangles);
  this->Areas.resize(numberOfTriangles);
  for (std::size_t t = 0; t < numberOfTriangles; ++t)
  {
    const auto& lengths = this->Lengths[t];
    const double area = AreaFromLengths(lengths[0], lengths[1], lengths[2]);
    this->Areas[t] = area;
    for (int corner = 0; corner < 3; ++corner)
    {
      const double opposite = lengths[(corner + 1) % 3];
      const double cotangent =
        CotangentFromLengths(opposite, lengths[(corner + 2) % 3], lengths[corner], area);
      this->Cotangents[t][corner] = std::max(cotangent, minimumCotangent);
    }
  }
  intrinsic = IntrinsicTriangulation();

  // Components through triangles; one pinned vertex (the smallest index) per component.
  {
    DisjointSets<int> components(numberOfVertices);
    for (const auto& triangle : this->Triangles)
    {
      components.Union(triangle[0], triangle[1]);
      components.Union(triangle[0], triangle[2]);
    }
    this->Component.assign(static_cast<std::size_t>(numberOfVertices), -1);
    this->PinnedVertex.assign(static_cast<std::size_t>(numberOfVertices), 0);
    this->NumberOfComponents = 0;
    for (int v = 0; v < numberOfVertices; ++v)
    {
      const int root = components.Find(v);
      if (root == v)
      {
        this->Component[v] = this->NumberOfComponents++;
        this->PinnedVertex[v] = 1;
      }
      else
      {
        this->Component[v] = this->Component[root]; // root < v, already numbered
      }
    }
  }

  // Assemble L (positive semi-definite cotangent Laplacian, w_ij = (cot a + cot b) / 2) and
  // the lumped mass M_ii = sum of A_T / 3. Only the lower triangle is stored.
  std::vector<double> mass(static_cast<std::size_t>(numberOfVertices), 0.0);
  std::vector<double> laplacianDiagonal(static_cast<std::size_t>(numberOfVertices), 0.0);
  std::vector<Triplet> offDiagonal;
  offDiagonal.reserve(3 * numberOfTriangles);
  for (std::size_t t = 0; t < numberOfTriangles; ++t)
  {
    const auto& triangle = this->Triangles[t];
    for (int corner = 0; corner < 3; ++corner)
    {
      mass[triangle[corner]] += this->Areas[t] / 3.0;
      const int i = triangle[(corner + 1) % 3];
      const int j = triangle[(corner + 2) % 3];
      const double weight = 0.5 * this->Cotangents[t][corner];
      laplacianDiagonal[i] += weight;
      laplacianDiagonal[j] += weight;
      offDiagonal.emplace_back(std::max(i, j), std::min(i, j), -weight);
    }
  }

  // h = mean edge length, not the maximum: one long edge must not inflate t (see the header).
  // The input's, so that splitting a few long edges leaves t as it was.
  const double meanEdgeLength = input.GetMeanEdgeLength();
  this->TimeStep = options.HeatTimeFactor * meanEdgeLength * meanEdgeLength;
  if (!(this->TimeStep > 0.0) || !std::isfinite(this->TimeStep))
  {
    this->Error = "non-positive heat time step (degenerate mesh or HeatTimeFactor <= 0)";
    return;
  }

  // Build a matrix with pattern diag + offDiagonal; rows/columns flagged in `identityRows` are
  // replaced by the identity with explicit zeros, which keeps the pattern (hence the ordering
  // and the symbolic factorisation) shared.
  auto buildMatrix =
    [&](double massScale, double laplacianScale, const std::vector<char>* identityRows)
  {
    std::vector<Triplet> triplets;
    triplets.reserve(offDiagonal.size() + static_cast<std::size_t>(numberOfVertices));
    for (int v = 0; v < numberOfVertices; ++v)
    {
      double value = massScale * mass[v] + laplacianScale * laplacianDiagonal[v];
      if ((identityRows && (*identityRows)[v]) || !(value > 0.0))
      {
        value = 1.0; // also covers isolated vertices (no mass, no Laplacian)
      }
      triplets.emplace_back(v, v, value);
    }
    for (const auto& entry : offDiagonal)
    {
      const bool removed =
        identityRows && ((*identityRows)[entry.row()] || (*identityRows)[entry.col()]);
      triplets.emplace_back(
        entry.row(), entry.col(), removed ? 0.0 : laplacianScale * entry.value());
    }
    SparseMatrix matrix(numberOfVertices, numberOfVertices);
    matrix.setFromTriplets(triplets.begin(), triplets.end());
    return matrix;
  };

  this->UseNeumann = !this->HasBoundary || options.HeatBoundary != HeatBoundaryCondition::Dirichlet;
  this->UseDirichlet = this->HasBoundary && options.HeatBoundary != HeatBoundaryCondition::Neumann;
  struct FactorizationJob
  {
    CholeskyFactor* Factor;
    SparseMatrix Matrix;
    const char* Name;
    bool Succeeded;
  };
  // Neumann is always factorised: it is also the fallback when every seed lies on the boundary.
  std::vector<FactorizationJob> jobs;
  jobs.push_back(
    { &this->HeatNeumann, buildMatrix(1.0, this->TimeStep, nullptr), "heat (Neumann)", false });
  if (this->UseDirichlet)
  {
    jobs.push_back({ &this->HeatDirichlet, buildMatrix(1.0, this->TimeStep, &this->BoundaryVertex),
      "heat (Dirichlet)", false });
  }
  jobs.push_back({ &this->Poisson, buildMatrix(0.0, 1.0, &this->PinnedVertex), "Poisson", false });
  offDiagonal = std::vector<Triplet>();

  if (!this->Analysis.Analyze(jobs.front().Matrix, mesh.GetPoints()))
  {
    this->Error = "analysis (fill-reducing ordering) of the heat matrix failed";
    return;
  }
  // The numeric factorisations are independent: run them on separate threads, BLAS limited to
  // one thread meanwhile so that the two levels of parallelism do not oversubscribe the cores.
  {
#ifdef MESHSKELETON_HAVE_CHOLMOD
    const ScopedSingleThreadedBlas singleThreadedBlas;
#endif
    std::vector<std::function<void()>> tasks;
    for (FactorizationJob& job : jobs)
    {
      tasks.emplace_back(
        [&job, this]() { job.Succeeded = job.Factor->Factorize(job.Matrix, this->Analysis); });
    }
    RunConcurrently(tasks);
  }
  for (const FactorizationJob& job : jobs)
  {
    if (!job.Succeeded)
    {
      this->Error = std::string("factorisation of the ") + job.Name + " matrix failed";
      return;
    }
  }
}

HeatGeodesicSolver::HeatGeodesicSolver(const TriangleMesh& mesh, const GeodesicOptions& options)
  : Impl(new Internals)
{
  const auto start = std::chrono::steady_clock::now();
  this->Impl->Setup(mesh, options);
  this->Impl->SetupSeconds =
    std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

HeatGeodesicSolver::~HeatGeodesicSolver() = default;

bool HeatGeodesicSolver::IsValid() const
{
  return this->Impl->Error.empty();
}

std::string HeatGeodesicSolver::GetError() const
{
  return this->Impl->Error;
}

double HeatGeodesicSolver::GetSetupSeconds() const
{
  return this->Impl->SetupSeconds;
}

double HeatGeodesicSolver::GetTimeStep() const
{
  return this->Impl->TimeStep;
}

int HeatGeodesicSolver::GetNumberOfAddedVertices() const
{
  return this->Impl->NumberOfAddedVertices;
}

std::int64_t HeatGeodesicSolver::GetNumberOfFlips() const
{
  return this->Impl->Flips;
}

int HeatGeodesicSolver::GetNumberOfComponents() const
{
  return this->Impl->NumberOfComponents;
}

bool HeatGeodesicSolver::HasBoundary() const
{
  return this->Impl->HasBoundary;
}

std::int64_t HeatGeodesicSolver::GetNumberOfFactorNonZeros() const
{
  return this->IsValid() ? this->Impl->Poisson.GetNumberOfNonZeros() : 0;
}

const char* HeatGeodesicSolver::GetFactorizationName()
{
#ifdef MESHSKELETON_HAVE_CHOLMOD
  return "CHOLMOD supernodal LL^T (AMD ordering)";
#else
  return "Eigen SimplicialLDLT (geometric nested dissection)";
#endif
}

std::vector<double> HeatGeodesicSolver::Compute(const std::vector<int>& seeds) const
{
  const Internals& impl = *this->Impl;
  const int numberOfVertices = impl.NumberOfVertices;
  const double infinity = std::numeric_limits<double>::infinity();
  std::vector<double> distances(static_cast<std::size_t>(numberOfVertices), infinity);

  std::vector<char> isSeed(static_cast<std::size_t>(numberOfVertices), 0);
  bool anySeed = false;
  for (int seed : seeds)
  {
    if (seed >= 0 && seed < impl.OriginalNumberOfVertices) // midpoints are not the caller's
    {
      isSeed[seed] = 1;
      anySeed = true;
    }
  }
  if (!this->IsValid() || !anySeed)
  {
    distances.resize(static_cast<std::size_t>(impl.OriginalNumberOfVertices), infinity);
    return distances;
  }

  // 1. Heat flow: (M + tL) u = delta_seeds.
  Eigen::VectorXd rhs = Eigen::VectorXd::Zero(numberOfVertices);
  for (int v = 0; v < numberOfVertices; ++v)
  {
    rhs[v] = isSeed[v] ? 1.0 : 0.0;
  }
  Eigen::VectorXd heat;
  bool haveDirichlet = false;
  if (impl.UseDirichlet)
  {
    heat = rhs;
    for (int v = 0; v < numberOfVertices; ++v)
    {
      if (impl.BoundaryVertex[v])
      {
        heat[v] = 0.0; // pinned to 0: a boundary seed cannot act as a source
      }
    }
    haveDirichlet = heat.any();
    if (haveDirichlet)
    {
      impl.HeatDirichlet.Solve(heat);
    }
  }
  if (impl.UseNeumann || !haveDirichlet)
  {
    impl.HeatNeumann.Solve(rhs);
    heat = haveDirichlet ? Eigen::VectorXd(0.5 * (heat + rhs)) : rhs;
  }

  // 2-3. Normalised gradient X = -grad u / |grad u| and its integrated divergence
  // b_i = sum_T A_T grad(hat_i) . X_T = -(K_T u)_i / |grad u|_T, K_T the triangle stiffness.
  // u is rescaled per triangle by its largest value so far-field values cannot underflow in
  // the squares (X is scale invariant).
  Eigen::VectorXd divergence = Eigen::VectorXd::Zero(numberOfVertices);
  const std::size_t numberOfTriangles = impl.Triangles.size();
  for (std::size_t t = 0; t < numberOfTriangles; ++t)
  {
    const auto& triangle = impl.Triangles[t];
    const double area = impl.Areas[t];
    if (!(area > 0.0))
    {
      continue;
    }
    const double scale = std::max(
      { std::abs(heat[triangle[0]]), std::abs(heat[triangle[1]]), std::abs(heat[triangle[2]]) });
    if (!(scale > 0.0) || !std::isfinite(scale))
    {
      continue;
    }
    std::array<double, 3> value;
    for (int corner = 0; corner < 3; ++corner)
    {
      value[corner] = heat[triangle[corner]] / scale;
    }
    // (K u)_i = 1/2 sum over the two edges (i,j) of cot(opposite corner) (u_i - u_j);
    // u^T K u = 1/2 sum over edges cot (u_i - u_j)^2 = A |grad u|^2.
    std::array<double, 3> stiffnessTimesValue = { 0.0, 0.0, 0.0 };
    double energy = 0.0;
    for (int corner = 0; corner < 3; ++corner)
    {
      const int i = (corner + 1) % 3;
      const int j = (corner + 2) % 3;
      const double halfCotangent = 0.5 * impl.Cotangents[t][corner];
      const double difference = value[i] - value[j];
      stiffnessTimesValue[i] += halfCotangent * difference;
      stiffnessTimesValue[j] -= halfCotangent * difference;
      energy += halfCotangent * difference * difference;
    }
    if (!(energy > 0.0))
    {
      continue;
    }
    const double inverseGradientNorm = std::sqrt(area / energy);
    for (int corner = 0; corner < 3; ++corner)
    {
      divergence[triangle[corner]] -= stiffnessTimesValue[corner] * inverseGradientNorm;
    }
  }

  // 3. Poisson: L phi = b with one pinned vertex per component.
  for (int v = 0; v < numberOfVertices; ++v)
  {
    if (impl.PinnedVertex[v])
    {
      divergence[v] = 0.0;
    }
  }
  impl.Poisson.Solve(divergence);
  const Eigen::VectorXd& potential = divergence;

  // 4. Shift per component. phi is least accurate at the seed itself (the cone singularity of
  // the distance is smoothed over ~sqrt(t)), so the constant is taken on the seed's one-ring,
  // where the exact distance is known: the (intrinsic) edge length. Each seed proposes
  // mean_j (phi_j - |seed j|) over its non-seed neighbours (phi_seed without any), and the
  // component takes the smallest proposal, as phi - shift must stay >= 0 near every seed.
  std::vector<double> anchorSum(static_cast<std::size_t>(numberOfVertices), 0.0);
  std::vector<int> anchorCount(static_cast<std::size_t>(numberOfVertices), 0);
  for (std::size_t t = 0; t < numberOfTriangles; ++t)
  {
    const auto& triangle = impl.Triangles[t];
    for (int corner = 0; corner < 3; ++corner)
    {
      const int seed = triangle[corner];
      if (!isSeed[seed])
      {
        continue;
      }
      const int next = triangle[(corner + 1) % 3];
      const int previous = triangle[(corner + 2) % 3];
      if (!isSeed[next])
      {
        anchorSum[seed] += potential[next] - impl.Lengths[t][corner];
        ++anchorCount[seed];
      }
      if (!isSeed[previous])
      {
        anchorSum[seed] += potential[previous] - impl.Lengths[t][(corner + 2) % 3];
        ++anchorCount[seed];
      }
    }
  }
  std::vector<double> shift(static_cast<std::size_t>(impl.NumberOfComponents), infinity);
  for (int v = 0; v < numberOfVertices; ++v)
  {
    if (isSeed[v])
    {
      const double proposal = anchorCount[v] > 0 ? anchorSum[v] / anchorCount[v] : potential[v];
      double& componentShift = shift[impl.Component[v]];
      componentShift = std::min(componentShift, proposal);
    }
  }
  for (int v = 0; v < numberOfVertices; ++v)
  {
    const double componentShift = shift[impl.Component[v]];
    if (std::isfinite(componentShift))
    {
      distances[v] = isSeed[v] ? 0.0 : std::max(0.0, potential[v] - componentShift);
    }
  }
  distances.resize(static_cast<std::size_t>(impl.OriginalNumberOfVertices)); // midpoints out
  return distances;
}

} // namespace meshskeleton
