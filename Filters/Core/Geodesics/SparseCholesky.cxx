// SPDX-License-Identifier: BSD-3-Clause
#include "SparseCholesky.h"

#include "Parallel.h"

#ifdef MESHSKELETON_HAVE_CHOLMOD
#include <Eigen/CholmodSupport> // cholmod.h and viewAsCholmod
#include <dlfcn.h>              // run-time lookup of openblas_set_num_threads
#include <mutex>
#else
#include <Eigen/OrderingMethods>
#include <Eigen/SparseCholesky>
#include <limits>
#include <numeric>
#endif
#include <algorithm>
#include <functional>
#include <utility>

namespace meshskeleton
{

#ifdef MESHSKELETON_HAVE_CHOLMOD

namespace
{

/**
 * While alive, limits OpenBLAS (when it is the BLAS CHOLMOD resolved to) to one thread, so that
 * factorizations running concurrently on our own threads do not oversubscribe the cores. The
 * functions are looked up at run time: no link dependency, and a no-op with any other BLAS.
 * Counted over the concurrent scopes: the first one saves the thread count and the last one
 * restores it, so that a scope that ends does not hand the others' BLAS calls several threads
 * (which would change their sums' order, and their results in the last bits).
 */
class ScopedSingleThreadedBlas
{
public:
  ScopedSingleThreadedBlas()
  {
    State& state = GetState();
    std::lock_guard<std::mutex> lock(state.Mutex);
    if (state.Scopes++ == 0)
    {
      state.SetThreads =
        reinterpret_cast<void (*)(int)>(dlsym(RTLD_DEFAULT, "openblas_set_num_threads"));
      auto getThreads =
        reinterpret_cast<int (*)()>(dlsym(RTLD_DEFAULT, "openblas_get_num_threads"));
      state.PreviousThreads = 0;
      if (state.SetThreads && getThreads)
      {
        state.PreviousThreads = getThreads();
        state.SetThreads(1);
      }
    }
  }
  ~ScopedSingleThreadedBlas()
  {
    State& state = GetState();
    std::lock_guard<std::mutex> lock(state.Mutex);
    if (--state.Scopes == 0 && state.SetThreads && state.PreviousThreads > 0)
    {
      state.SetThreads(state.PreviousThreads);
    }
  }
  ScopedSingleThreadedBlas(const ScopedSingleThreadedBlas&) = delete;
  ScopedSingleThreadedBlas& operator=(const ScopedSingleThreadedBlas&) = delete;

private:
  struct State
  {
    std::mutex Mutex;
    int Scopes = 0;
    void (*SetThreads)(int) = nullptr;
    int PreviousThreads = 0;
  };
  static State& GetState()
  {
    static State state;
    return state;
  }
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
    // AMD only: on these surface Laplacians METIS/NESDIS cut the fill but cost more time than
    // they save in the numeric factorizations, and CHOLMOD's default would run both AMD and
    // METIS.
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

} // namespace

/// The ordering and the supernodal symbolic factorization; each factor starts from a copy.
struct SparseCholeskyAnalysis::Internals
{
  ~Internals()
  {
    if (this->Symbolic)
    {
      cholmod_free_factor(&this->Symbolic, this->Context.Get());
    }
  }

  CholmodContext Context;
  cholmod_factor* Symbolic = nullptr;
  std::int64_t NonZeros = 0; ///< of L (diagonal included) as predicted by the analysis
};

bool SparseCholeskyAnalysis::Analyze(
  const SparseMatrix& lower, const std::vector<Eigen::Vector3d>& /*points*/)
{
  Internals& impl = *this->Impl;
  cholmod_sparse view = ViewLowerAsCholmod(lower);
  impl.Symbolic = cholmod_analyze(&view, impl.Context.Get());
  impl.NonZeros = static_cast<std::int64_t>(impl.Context.Get()->lnz);
  return impl.Symbolic != nullptr && impl.Context.Get()->status == CHOLMOD_OK;
}

/**
 * Supernodal factor P A P^T = L L^T computed by CHOLMOD. Solves do not call CHOLMOD: they walk
 * the supernodes with Eigen's dense triangular solve and matrix-vector product, which reads the
 * factor only. That makes Solve() const and thread-safe without a cholmod_common per thread
 * (cholmod_solve writes status and workspace in its common), and keeps the row threads of
 * MultiSourceGeodesics away from multi-threaded BLAS (no oversubscription).
 */
struct SparseCholeskyFactor::Internals
{
  ~Internals()
  {
    if (this->Factor)
    {
      cholmod_free_factor(&this->Factor, this->Context.Get());
    }
  }

  CholmodContext Context;
  cholmod_factor* Factor = nullptr;
  std::int64_t NonZeros = 0; ///< of L, without the supernodes' explicit zeros
};

bool SparseCholeskyFactor::Factorize(
  const SparseMatrix& lower, const SparseCholeskyAnalysis& analysis)
{
  Internals& impl = *this->Impl;
  cholmod_common* common = impl.Context.Get();
  impl.Factor = cholmod_copy_factor(analysis.Impl->Symbolic, common);
  if (!impl.Factor)
  {
    return false;
  }
  impl.NonZeros = analysis.Impl->NonZeros;
  cholmod_sparse view = ViewLowerAsCholmod(lower);
  cholmod_factorize(&view, impl.Factor, common);
  // CHOLMOD_NOT_POSDEF is only a warning status: check the factor itself.
  return common->status == CHOLMOD_OK && impl.Factor->minor == impl.Factor->n &&
    impl.Factor->is_super && impl.Factor->is_ll;
}

void SparseCholeskyFactor::Solve(Eigen::VectorXd& values) const
{
  using ConstBlock = Eigen::Map<const Eigen::MatrixXd, 0, Eigen::OuterStride<>>;
  const cholmod_factor& factor = *this->Impl->Factor;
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
  auto block = [&](Eigen::Index s, Eigen::Index& first, Eigen::Index& columns, Eigen::Index& height)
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

const char* GetSparseCholeskyName()
{
  return "CHOLMOD supernodal LL^T (AMD ordering)";
}

#else // Eigen-only fallback

namespace
{

/// Eigen's factorization calls no BLAS: nothing to limit.
struct ScopedSingleThreadedBlas
{
};

/**
 * Geometric nested dissection: recursively split the vertex set at the median of its longest
 * bounding-box axis, take as separator the vertices of the lower half adjacent (in the matrix
 * graph) to the upper half, and number the separator after both halves. For surface meshes
 * the separators are ~sqrt(n) long, which makes the factorization faster than with Eigen's AMD
 * on these matrices. Returns order[newIndex] = oldIndex.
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

} // namespace

/// Geometric nested dissection ordering shared by every factorization.
struct SparseCholeskyAnalysis::Internals
{
  Permutation Ordering;        ///< P of P A P^T
  Permutation InverseOrdering; ///< P^T
};

bool SparseCholeskyAnalysis::Analyze(
  const SparseMatrix& lower, const std::vector<Eigen::Vector3d>& points)
{
  Internals& impl = *this->Impl;
  const SparseMatrix full = lower.selfadjointView<Eigen::Lower>();
  const std::vector<int> order = NestedDissection(full, points).Compute();
  impl.InverseOrdering.resize(static_cast<Eigen::Index>(order.size()));
  std::copy(order.begin(), order.end(), impl.InverseOrdering.indices().data());
  impl.Ordering = impl.InverseOrdering.inverse();
  return true;
}

/// Eigen::SimplicialLDLT of P A P^T (header-only; not supernodal, so set-up grows faster).
struct SparseCholeskyFactor::Internals
{
  // The ordering is applied by hand, so the factorization uses the natural ordering.
  Eigen::SimplicialLDLT<SparseMatrix, Eigen::Lower, Eigen::NaturalOrdering<int>> Factorization;
  const SparseCholeskyAnalysis::Internals* Analysis = nullptr;
  std::int64_t NonZeros = 0; ///< of L, diagonal included
};

bool SparseCholeskyFactor::Factorize(
  const SparseMatrix& lower, const SparseCholeskyAnalysis& analysis)
{
  Internals& impl = *this->Impl;
  SparseMatrix permuted(lower.rows(), lower.cols());
  permuted.selfadjointView<Eigen::Lower>() =
    lower.selfadjointView<Eigen::Lower>().twistedBy(analysis.Impl->Ordering);
  impl.Factorization.compute(permuted);
  impl.Analysis = analysis.Impl.get();
  if (impl.Factorization.info() != Eigen::Success)
  {
    return false;
  }
  impl.NonZeros =
    static_cast<std::int64_t>(impl.Factorization.matrixL().nestedExpression().nonZeros()) +
    lower.rows();
  return true;
}

void SparseCholeskyFactor::Solve(Eigen::VectorXd& values) const
{
  // Eigen's solve is const and thread-safe.
  const Internals& impl = *this->Impl;
  Eigen::VectorXd permuted = impl.Analysis->Ordering * values;
  permuted = impl.Factorization.solve(permuted);
  values = impl.Analysis->InverseOrdering * permuted;
}

const char* GetSparseCholeskyName()
{
  return "Eigen SimplicialLDLT (geometric nested dissection)";
}

#endif

SparseCholeskyAnalysis::SparseCholeskyAnalysis()
  : Impl(new Internals)
{
}

SparseCholeskyAnalysis::~SparseCholeskyAnalysis() = default;

SparseCholeskyFactor::SparseCholeskyFactor()
  : Impl(new Internals)
{
}

SparseCholeskyFactor::~SparseCholeskyFactor() = default;

std::int64_t SparseCholeskyFactor::GetNumberOfNonZeros() const
{
  return this->Impl->NonZeros;
}

void FactorizeConcurrently(
  const SparseCholeskyAnalysis& analysis, std::vector<SparseCholeskyJob>& jobs)
{
  const ScopedSingleThreadedBlas singleThreadedBlas;
  std::vector<std::function<void()>> tasks;
  for (SparseCholeskyJob& job : jobs)
  {
    tasks.emplace_back(
      [&job, &analysis]() { job.Succeeded = job.Factor->Factorize(*job.Matrix, analysis); });
  }
  RunConcurrently(tasks);
}

} // namespace meshskeleton
