// SPDX-License-Identifier: BSD-3-Clause
#include "HeatGeodesics.h"

#include "DisjointSets.h"
#include "Infinity.h"
#include "IntrinsicDelaunay.h"
#include "LongEdgeSplitting.h"
#include "SparseCholesky.h"
#include "Timer.h"
#include "TriangleMesh.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <utility>

namespace meshskeleton
{

namespace
{

using Triplet = Eigen::Triplet<double, int>;

/// L (positive semi-definite cotangent Laplacian, w_ij = (cot a + cot b) / 2) and the lumped
/// mass M_ii = sum of A_T / 3, from which every matrix of the solver is built.
struct LaplacianAndMass
{
  std::vector<double> Mass;
  std::vector<double> LaplacianDiagonal;
  std::vector<Triplet> OffDiagonal; ///< lower triangle only

  /// The matrix massScale M + laplacianScale L. Rows and columns flagged in `identityRows` are
  /// replaced by the identity with explicit zeros, which keeps the pattern (hence the ordering
  /// and the symbolic factorization) shared.
  SparseMatrix BuildMatrix(
    double massScale, double laplacianScale, const std::vector<char>* identityRows) const
  {
    const int numberOfVertices = static_cast<int>(this->Mass.size());
    std::vector<Triplet> triplets;
    triplets.reserve(this->OffDiagonal.size() + static_cast<std::size_t>(numberOfVertices));
    for (int v = 0; v < numberOfVertices; ++v)
    {
      double value = massScale * this->Mass[v] + laplacianScale * this->LaplacianDiagonal[v];
      if ((identityRows && (*identityRows)[v]) || !(value > 0.0))
      {
        value = 1.0; // also covers isolated vertices (no mass, no Laplacian)
      }
      triplets.emplace_back(v, v, value);
    }
    for (const auto& entry : this->OffDiagonal)
    {
      const bool removed =
        identityRows && ((*identityRows)[entry.row()] || (*identityRows)[entry.col()]);
      triplets.emplace_back(
        entry.row(), entry.col(), removed ? 0.0 : laplacianScale * entry.value());
    }
    SparseMatrix matrix(numberOfVertices, numberOfVertices);
    matrix.setFromTriplets(triplets.begin(), triplets.end());
    return matrix;
  }
};

} // namespace

struct HeatGeodesicSolver::Internals
{
  int NumberOfVertices = 0;         ///< of the triangulation solved on (with split edges)
  int OriginalNumberOfVertices = 0; ///< of the input mesh: the distances returned
  int NumberOfAddedVertices = 0;    ///< midpoints of split long edges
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

  SparseCholeskyAnalysis Analysis; ///< shared by every factorization (identical patterns)
  SparseCholeskyFactor HeatNeumann;
  SparseCholeskyFactor HeatDirichlet;
  SparseCholeskyFactor Poisson;

  void Setup(const TriangleMesh& mesh, const GeodesicSolverParameters& parameters);
  /// Triangles, Lengths, Areas and Cotangents of the intrinsic triangulation of `mesh`.
  void BuildTriangles(const TriangleMesh& mesh, const GeodesicSolverParameters& parameters);
  /// Component and PinnedVertex: components through triangles, one pinned vertex (the
  /// smallest index) per component.
  void NumberComponents();
  LaplacianAndMass AssembleLaplacianAndMass() const;
  /// Factorizes the heat matrices M + tL (Neumann; Dirichlet with boundary) and the pinned L.
  void Factorize(LaplacianAndMass laplacian, double timeStep, const TriangleMesh& mesh,
    const GeodesicSolverParameters& parameters);
};

void HeatGeodesicSolver::Internals::Setup(
  const TriangleMesh& input, const GeodesicSolverParameters& parameters)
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
  if (parameters.HeatLongEdgeFactor > 0.0 && input.GetMeanEdgeLength() > 0.0)
  {
    split = SplitLongEdges(input, parameters.HeatLongEdgeFactor * input.GetMeanEdgeLength());
  }
  this->NumberOfAddedVertices = split.NumberOfAddedVertices;
  const TriangleMesh& mesh = split.NumberOfAddedVertices > 0 ? split.Mesh : input;
  this->NumberOfVertices = mesh.GetNumberOfVertices();

  this->BuildTriangles(mesh, parameters);
  this->NumberComponents();
  LaplacianAndMass laplacian = this->AssembleLaplacianAndMass();

  // h = mean edge length, not the maximum: one long edge must not inflate t (see the header).
  // The input's, so that splitting a few long edges leaves t as it was.
  const double meanEdgeLength = input.GetMeanEdgeLength();
  const double timeStep = parameters.HeatTimeFactor * meanEdgeLength * meanEdgeLength;
  if (!(timeStep > 0.0) || !std::isfinite(timeStep))
  {
    this->Error = "non-positive heat time step (degenerate mesh or HeatTimeFactor <= 0)";
    return;
  }
  this->Factorize(std::move(laplacian), timeStep, mesh, parameters);
}

void HeatGeodesicSolver::Internals::BuildTriangles(
  const TriangleMesh& mesh, const GeodesicSolverParameters& parameters)
{
  IntrinsicTriangulation intrinsic;
  intrinsic.Build(mesh);
  if (parameters.HeatIntrinsicDelaunay)
  {
    this->Flips = intrinsic.MakeDelaunay();
  }
  this->HasBoundary = intrinsic.HasBoundary;
  this->BoundaryVertex = std::move(intrinsic.BoundaryVertex);

  // Corner c is opposite side (c+1)%3 (side s = Vertices[s]->[s+1]). Without the intrinsic
  // Delaunay triangulation, the negative part of obtuse angles is dropped instead.
  const double minimumCotangent = parameters.HeatIntrinsicDelaunay ? -CotangentLimit : 0.0;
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
}

void HeatGeodesicSolver::Internals::NumberComponents()
{
  const int numberOfVertices = this->NumberOfVertices;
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

LaplacianAndMass HeatGeodesicSolver::Internals::AssembleLaplacianAndMass() const
{
  const auto numberOfVertices = static_cast<std::size_t>(this->NumberOfVertices);
  const std::size_t numberOfTriangles = this->Triangles.size();
  LaplacianAndMass laplacian;
  laplacian.Mass.assign(numberOfVertices, 0.0);
  laplacian.LaplacianDiagonal.assign(numberOfVertices, 0.0);
  laplacian.OffDiagonal.reserve(3 * numberOfTriangles);
  for (std::size_t t = 0; t < numberOfTriangles; ++t)
  {
    const auto& triangle = this->Triangles[t];
    for (int corner = 0; corner < 3; ++corner)
    {
      laplacian.Mass[triangle[corner]] += this->Areas[t] / 3.0;
      const int i = triangle[(corner + 1) % 3];
      const int j = triangle[(corner + 2) % 3];
      const double weight = 0.5 * this->Cotangents[t][corner];
      laplacian.LaplacianDiagonal[i] += weight;
      laplacian.LaplacianDiagonal[j] += weight;
      laplacian.OffDiagonal.emplace_back(std::max(i, j), std::min(i, j), -weight);
    }
  }
  return laplacian;
}

void HeatGeodesicSolver::Internals::Factorize(LaplacianAndMass laplacian, double timeStep,
  const TriangleMesh& mesh, const GeodesicSolverParameters& parameters)
{
  this->UseNeumann =
    !this->HasBoundary || parameters.HeatBoundary != HeatBoundaryCondition::Dirichlet;
  this->UseDirichlet =
    this->HasBoundary && parameters.HeatBoundary != HeatBoundaryCondition::Neumann;
  // Neumann is always factorized: it is also the fallback when every seed lies on the boundary.
  std::vector<SparseMatrix> matrices;
  std::vector<SparseCholeskyFactor*> factors;
  std::vector<const char*> names;
  matrices.push_back(laplacian.BuildMatrix(1.0, timeStep, nullptr));
  factors.push_back(&this->HeatNeumann);
  names.push_back("heat (Neumann)");
  if (this->UseDirichlet)
  {
    matrices.push_back(laplacian.BuildMatrix(1.0, timeStep, &this->BoundaryVertex));
    factors.push_back(&this->HeatDirichlet);
    names.push_back("heat (Dirichlet)");
  }
  matrices.push_back(laplacian.BuildMatrix(0.0, 1.0, &this->PinnedVertex));
  factors.push_back(&this->Poisson);
  names.push_back("Poisson");
  laplacian = LaplacianAndMass();

  if (!this->Analysis.Analyze(matrices.front(), mesh.GetPoints()))
  {
    this->Error = "analysis (fill-reducing ordering) of the heat matrix failed";
    return;
  }
  std::vector<SparseCholeskyJob> jobs(matrices.size());
  for (std::size_t k = 0; k < jobs.size(); ++k)
  {
    jobs[k].Matrix = &matrices[k];
    jobs[k].Factor = factors[k];
  }
  FactorizeConcurrently(this->Analysis, jobs);
  for (std::size_t k = 0; k < jobs.size(); ++k)
  {
    if (!jobs[k].Succeeded)
    {
      this->Error = std::string("factorization of the ") + names[k] + " matrix failed";
      return;
    }
  }
}

HeatGeodesicSolver::HeatGeodesicSolver(
  const TriangleMesh& mesh, const GeodesicSolverParameters& parameters)
  : Impl(new Internals)
{
  const Timer timer;
  this->Impl->Setup(mesh, parameters);
  this->Impl->SetupSeconds = timer.GetSeconds();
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
  return GetSparseCholeskyName();
}

std::vector<double> HeatGeodesicSolver::Compute(const std::vector<int>& seeds) const
{
  const Internals& impl = *this->Impl;
  const int numberOfVertices = impl.NumberOfVertices;
  std::vector<double> distances(static_cast<std::size_t>(numberOfVertices), Infinity);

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
    distances.resize(static_cast<std::size_t>(impl.OriginalNumberOfVertices), Infinity);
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

  // 2-3. Normalized gradient X = -grad u / |grad u| and its integrated divergence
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
  // mean_j (phi_j - |seed j|) over its non-seed neighbors (phi_seed without any), and the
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
  std::vector<double> shift(static_cast<std::size_t>(impl.NumberOfComponents), Infinity);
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
