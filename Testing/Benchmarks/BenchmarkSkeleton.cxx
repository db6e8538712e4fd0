// SPDX-License-Identifier: BSD-3-Clause
// Prints, for synthetic articulated shapes with known axes (3 to 8 limbs; straight, bent, folded,
// noisy), the skeleton's figures against the targets (ends = limbs, one tree, >= 98%
// inside, <= 1.5% mean distance to the axes) and the time, then the pose invariance of a pair of
// poses with the same connectivity, and the time at about 3k and 100k vertices. Asserts nothing.
// "joined" is the mean distance again with each limb axis carried on inside the body to the body's
// axis, where a connected skeleton must run (the target is judged on "axisdist" alone).
// usage: BenchmarkSkeleton [--large] [--inversion] [--refine-boundaries] [--scale S] [--write DIR]
//                          [--geodesic heat|fastmarching|exact|dijkstra] [--proxy N,N,...]
//   --large adds the 100k-vertex run; --inversion finds the cores by the paper's inversion
//   instead of flipping; --refine-boundaries moves the connecting rings to minimum cuts; --scale
//   multiplies the vertex counts of the shapes and pose pairs (4000 and 6000 by default);
//   --write DIR writes each run's skeleton and segmented mesh there as NAME-skeleton.vtp and
//   NAME-segmentation.vtp, to be looked at in ParaView; --geodesic sets every run's geodesic
//   method (default heat, vtkMeshSkeleton's); --proxy N,N,... runs only the multi-resolution
//   comparison: the 5-limb star and the quadruped at each vertex count, segmented on the proxy
//   (vtkMeshSkeleton's default ProxyVertices) and at full resolution (ProxyVertices 0), with both
//   runs' figures and their differences.
#include "ArticulatedShapes.h"
#include "SkeletonMetrics.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkMeshSkeleton.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkXMLPolyDataWriter.h"

#include <cctype>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

namespace
{

using meshskeleton::synthetic::LimbPose;

struct Run
{
  meshskeleton::testing::SkeletonFigures Figures;
  double Seconds = 0.0;
  int Vertices = 0;
};

/// Mirror method of every run (--inversion selects vtkMeshSkeleton::INVERSION).
int MirrorMethod = vtkMeshSkeleton::FLIPPING;
/// Minimum-cut connecting rings (--refine-boundaries, vtkMeshSkeleton::SetRefineBoundaries).
bool RefineBoundaries = false;
/// Geodesic method of every run (--geodesic; default vtkMeshSkeleton's own, HEAT).
int GeodesicMethod = vtkMeshSkeleton::HEAT;
/// Factor on the vertex counts of the shapes (--scale).
double VertexScale = 1.0;
/// Directory the outputs are written to (--write); empty: none.
std::string OutputDirectory;
/// vtkMeshSkeleton's ProxyVertices for every run; negative: the filter's default.
int ProxyVertices = -1;

/// "3 folded 150" -> "3_folded_150", for file names.
std::string FileStem(const std::string& name)
{
  std::string stem = name;
  for (char& c : stem)
  {
    if (!std::isalnum(static_cast<unsigned char>(c)))
    {
      c = '_';
    }
  }
  return stem;
}

/// "heat", "fastmarching", "exact" or "dijkstra" -> vtkMeshSkeleton's constant.
bool ParseGeodesicMethod(const char* name, int& method)
{
  const struct
  {
    const char* Name;
    int Method;
  } methods[] = { { "heat", vtkMeshSkeleton::HEAT },
    { "fastmarching", vtkMeshSkeleton::FASTMARCHING }, { "exact", vtkMeshSkeleton::EXACT },
    { "dijkstra", vtkMeshSkeleton::DIJKSTRA } };
  for (const auto& m : methods)
  {
    if (std::strcmp(name, m.Name) == 0)
    {
      method = m.Method;
      return true;
    }
  }
  return false;
}

Run Skeletonize(const meshskeleton::synthetic::ArticulatedShape& shape, const std::string& name)
{
  vtkNew<vtkMeshSkeleton> filter;
  filter->SetInputData(shape.PolyData);
  filter->SetMirrorMethod(MirrorMethod);
  filter->SetRefineBoundaries(RefineBoundaries);
  filter->SetGeodesicMethod(GeodesicMethod);
  if (ProxyVertices >= 0)
  {
    filter->SetProxyVertices(ProxyVertices);
  }
  const auto start = std::chrono::steady_clock::now();
  filter->Update();
  Run run;
  run.Seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  run.Figures = meshskeleton::testing::MeasureSkeleton(filter, shape);
  if (!OutputDirectory.empty())
  {
    const char* suffixes[2] = { "-skeleton.vtp", "-segmentation.vtp" };
    for (int port = 0; port < 2; ++port)
    {
      vtkNew<vtkXMLPolyDataWriter> writer;
      writer->SetInputData(filter->GetOutput(port));
      writer->SetFileName((OutputDirectory + "/" + FileStem(name) + suffixes[port]).c_str());
      if (!writer->Write())
      {
        std::fprintf(stderr, "could not write %s\n", writer->GetFileName());
      }
    }
  }
  run.Vertices = static_cast<int>(shape.PolyData->GetNumberOfPoints());
  return run;
}

void Print(const char* name, int limbs, const Run& run)
{
  const auto& f = run.Figures;
  const bool met = f.Ends == limbs && f.Components == 1 && f.Cycles == 0 && f.Inside >= 0.98 &&
    f.MeanSymmetricDistance <= 0.015;
  std::printf("%-28s %6d %5d %5d %4d %5d %4d %6d %7.3f %8.4f %7.4f %7.2f  %s\n", name, run.Vertices,
    limbs, f.FeaturePoints, f.Ends, f.Junctions, f.Components, f.Cycles, f.Inside,
    f.MeanSymmetricDistance, f.MeanSymmetricDistanceToJoinedAxes, run.Seconds,
    met ? "met" : "NOT met");
}

/// Which synthetic shape a row uses.
struct ShapeKind
{
  bool Quadruped = false; ///< MakeQuadrupedParameters (6 limbs) instead of a star
  /// Decimated as the stars are: long triangles along the trunk, as modeling tools make them.
  bool Decimated = false;
  bool Humanoid = false; ///< MakeHumanoidParameters (5 limbs, legs side by side)
};

meshskeleton::synthetic::ArticulatedShapeParameters MakeShape(
  ShapeKind kind, int limbs, LimbPose pose, double angle, double noise)
{
  const int bodyVertices = static_cast<int>(6000 * VertexScale);
  auto parameters = kind.Quadruped
    ? meshskeleton::synthetic::MakeQuadrupedParameters(pose, angle, bodyVertices, noise)
    : (kind.Humanoid
          ? meshskeleton::synthetic::MakeHumanoidParameters(pose, angle, bodyVertices, noise)
          : meshskeleton::synthetic::MakeStarParameters(
              limbs, pose, angle, static_cast<int>(4000 * VertexScale), noise));
  if (kind.Decimated)
  {
    parameters.OversamplingFactor = 2.0;
  }
  return parameters;
}

/// The multi-resolution comparison of --proxy at each of `sizes` (vertex counts).
void CompareProxy(const std::vector<int>& sizes)
{
  std::printf("%-18s %8s %6s %5s %7s %8s %7s  %5s %7s %8s %7s  %7s %8s\n", "shape", "verts",
    "proxy", "ends", "inside", "axisdist", "seconds", "ends", "inside", "axisdist", "seconds",
    "dinside", "daxis");
  const struct
  {
    const char* Name;
    bool Quadruped;
  } shapes[] = { { "5 bent 60", false }, { "quadruped bent 60", true } };
  vtkNew<vtkMeshSkeleton> defaults;
  for (int vertices : sizes)
  {
    for (const auto& kind : shapes)
    {
      const auto parameters = kind.Quadruped
        ? meshskeleton::synthetic::MakeQuadrupedParameters(LimbPose::Joint, 60.0, vertices)
        : meshskeleton::synthetic::MakeStarParameters(5, LimbPose::Joint, 60.0, vertices);
      const auto shape = meshskeleton::synthetic::MakeArticulatedShape(parameters);
      if (!shape.Success)
      {
        std::printf("%-18s %8d shape failed: %s\n", kind.Name, vertices, shape.Error.c_str());
        continue;
      }
      ProxyVertices = -1;
      const Run proxy = Skeletonize(shape, kind.Name);
      ProxyVertices = 0;
      const Run full = Skeletonize(shape, kind.Name);
      const auto& p = proxy.Figures;
      const auto& f = full.Figures;
      std::printf("%-18s %8d %6d %5d %7.4f %8.5f %7.2f  %5d %7.4f %8.5f %7.2f  %7.4f %8.5f\n",
        kind.Name, proxy.Vertices, defaults->GetProxyVertices(), p.Ends, p.Inside,
        p.MeanSymmetricDistance, proxy.Seconds, f.Ends, f.Inside, f.MeanSymmetricDistance,
        full.Seconds, p.Inside - f.Inside, p.MeanSymmetricDistance - f.MeanSymmetricDistance);
    }
  }
}

} // namespace

int main(int argc, char* argv[])
{
  bool large = false;
  std::vector<int> proxySizes;
  for (int a = 1; a < argc; ++a)
  {
    if (std::strcmp(argv[a], "--large") == 0)
    {
      large = true;
    }
    else if (std::strcmp(argv[a], "--inversion") == 0)
    {
      MirrorMethod = vtkMeshSkeleton::INVERSION;
    }
    else if (std::strcmp(argv[a], "--scale") == 0 && a + 1 < argc &&
      std::atof(argv[a + 1]) >= 0.25 && std::atof(argv[a + 1]) <= 25.0)
    {
      VertexScale = std::atof(argv[++a]);
    }
    else if (std::strcmp(argv[a], "--refine-boundaries") == 0)
    {
      RefineBoundaries = true;
    }
    else if (std::strcmp(argv[a], "--geodesic") == 0 && a + 1 < argc &&
      ParseGeodesicMethod(argv[a + 1], GeodesicMethod))
    {
      ++a;
    }
    else if (std::strcmp(argv[a], "--write") == 0 && a + 1 < argc)
    {
      OutputDirectory = argv[++a];
    }
    else if (std::strcmp(argv[a], "--proxy") == 0 && a + 1 < argc)
    {
      for (const char* p = argv[++a]; *p;)
      {
        char* end = nullptr;
        const long size = std::strtol(p, &end, 10);
        if (end == p || size < 1000 || size > 10000000)
        {
          std::fprintf(stderr, "--proxy takes vertex counts in [1000, 10000000]: %s\n", argv[a]);
          return 2;
        }
        proxySizes.push_back(static_cast<int>(size));
        p = *end == ',' ? end + 1 : end;
      }
    }
    else
    {
      std::fprintf(stderr,
        "usage: BenchmarkSkeleton [--large] [--inversion] [--refine-boundaries]"
        " [--scale S] [--write DIR] [--geodesic heat|fastmarching|exact|dijkstra]"
        " [--proxy N,N,...]   (S in [0.25, 25])\n");
      return 2;
    }
  }
  if (!proxySizes.empty())
  {
    CompareProxy(proxySizes);
    return 0;
  }
  std::printf("%-28s %6s %5s %5s %4s %5s %4s %6s %7s %8s %7s %7s\n", "shape", "verts", "limbs",
    "feat", "ends", "junct", "comp", "cycles", "inside", "axisdist", "joined", "seconds");
  const struct
  {
    int Limbs;
    LimbPose Pose;
    double Angle;
    double Noise;
    const char* Name;
    ShapeKind Kind;
  } cases[] = {
    { 3, LimbPose::Straight, 0.0, 0.0, "3 straight" },
    { 4, LimbPose::Straight, 0.0, 0.0, "4 straight" },
    { 5, LimbPose::Joint, 60.0, 0.0, "5 bent 60" },
    { 6, LimbPose::Arc, 90.0, 0.0, "6 arc 90" },
    { 7, LimbPose::Joint, 90.0, 0.0, "7 bent 90" },
    { 8, LimbPose::Straight, 0.0, 0.3, "8 straight noisy" },
    { 5, LimbPose::Arc, 90.0, 0.3, "5 arc 90 noisy" },
    { 6, LimbPose::Arc, 90.0, 0.3, "6 arc 90 noisy" },
    { 3, LimbPose::Joint, 120.0, 0.0, "3 folded 120" },
    { 3, LimbPose::Joint, 150.0, 0.0, "3 folded 150" },
    { 6, LimbPose::Straight, 0.0, 0.0, "quadruped straight", { true } },
    { 6, LimbPose::Joint, 60.0, 0.0, "quadruped bent 60", { true } },
    { 6, LimbPose::Arc, 90.0, 0.3, "quadruped arc 90 noisy", { true } },
    { 6, LimbPose::Joint, 60.0, 0.0, "quadruped bent 60 decimated", { true, true } },
    { 5, LimbPose::Straight, 0.0, 0.0, "humanoid straight", { false, false, true } },
    { 5, LimbPose::Joint, 40.0, 0.3, "humanoid bent 40 noisy", { false, false, true } },
  };
  for (const auto& c : cases)
  {
    auto parameters = MakeShape(c.Kind, c.Limbs, c.Pose, c.Angle, c.Noise);
    if (c.Angle >= 150.0)
    {
      for (auto& limb : parameters.Limbs)
      {
        limb.JointBlendFraction =
          1.0; // A folded limb needs a rounded crease (see ArticulatedShapes.h).
      }
    }
    const auto shape = meshskeleton::synthetic::MakeArticulatedShape(parameters);
    if (!shape.Success)
    {
      std::printf("%-28s shape failed: %s\n", c.Name, shape.Error.c_str());
      continue;
    }
    Print(c.Name, c.Limbs, Skeletonize(shape, c.Name));
  }

  // Pose invariance: the same mesh skinned into a second pose (same vertex order, so a feature
  // vertex names one surface point in both). Target: same ends and junctions, branch lengths
  // within 10%.
  struct PoseCase
  {
    int Limbs;
    LimbPose Pose;
    double AngleA, AngleB;
    const char* Name;
    ShapeKind Kind;
  };
  const PoseCase poseCases[] = {
    { 5, LimbPose::Joint, 20.0, 80.0, "5 joint 20/80" },
    { 3, LimbPose::Joint, 0.0, 90.0, "3 joint 0/90" },
    { 4, LimbPose::Joint, 30.0, 100.0, "4 joint 30/100" },
    { 6, LimbPose::Joint, 10.0, 60.0, "6 joint 10/60" },
    { 4, LimbPose::Arc, 30.0, 90.0, "4 arc 30/90" },
    { 7, LimbPose::Arc, 20.0, 70.0, "7 arc 20/70" },
    { 6, LimbPose::Joint, 10.0, 70.0, "quadruped 10/70", { true } },
    { 6, LimbPose::Arc, 0.0, 90.0, "quadruped arc 0/90", { true } },
    { 6, LimbPose::Joint, 10.0, 70.0, "quadruped 10/70 decimated", { true, true } },
    { 5, LimbPose::Joint, 10.0, 70.0, "humanoid 10/70", { false, false, true } },
  };
  std::printf("\n%-26s %9s %9s %8s %7s %7s %7s\n", "pose pair", "ends", "junctions", "matched",
    "worst", "mean", "total");
  for (const PoseCase& c : poseCases)
  {
    auto make = [&c](double angle) { return MakeShape(c.Kind, c.Limbs, c.Pose, angle, 0.0); };
    const auto pair = meshskeleton::synthetic::MakePosePair(make(c.AngleA), make(c.AngleB));
    if (!pair.Success)
    {
      std::printf("%-26s pose pair failed: %s\n", c.Name, pair.Error.c_str());
      continue;
    }
    const Run a = Skeletonize(pair.PoseA, std::string(c.Name) + " A");
    const Run b = Skeletonize(pair.PoseB, std::string(c.Name) + " B");
    const meshskeleton::testing::PoseComparison comparison =
      meshskeleton::testing::ComparePoses(a.Figures, b.Figures, pair.PoseA);
    const bool met = comparison.SameEnds && comparison.SameJunctions &&
      comparison.MatchedBranches == c.Limbs && comparison.WorstLengthDeviation <= 0.1;
    std::printf("%-26s %4d/%-4d %4d/%-4d %4d/%-3d %7.3f %7.3f %7.3f  %s\n", c.Name, a.Figures.Ends,
      b.Figures.Ends, a.Figures.Junctions, b.Figures.Junctions, comparison.MatchedBranches,
      comparison.Branches, comparison.WorstLengthDeviation, comparison.MeanLengthDeviation,
      b.Figures.TotalLength / a.Figures.TotalLength, met ? "met" : "NOT met");
  }
  std::printf("\n");

  // Speed, end to end (targets: 0.2 s at 3k vertices, 10 s at 100k).
  for (int vertices : { 3000, large ? 100000 : 0 })
  {
    if (vertices == 0)
    {
      continue;
    }
    const auto shape = meshskeleton::synthetic::MakeArticulatedShape(
      meshskeleton::synthetic::MakeStarParameters(5, LimbPose::Joint, 60.0, vertices));
    const std::string name = "speed, " + std::to_string(vertices) + " target";
    Print(name.c_str(), 5, Skeletonize(shape, name));
  }
  return 0;
}
