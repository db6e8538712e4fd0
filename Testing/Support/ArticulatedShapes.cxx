// SPDX-License-Identifier: BSD-3-Clause
#include "ArticulatedShapes.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <random>
#include <thread>
#include <vtkCallbackCommand.h>
#include <vtkCellArray.h>
#include <vtkCleanPolyData.h>
#include <vtkCommand.h>
#include <vtkDecimatePro.h>
#include <vtkExecutive.h>
#include <vtkFloatArray.h>
#include <vtkFlyingEdges3D.h>
#include <vtkIdList.h>
#include <vtkImageData.h>
#include <vtkLoopSubdivisionFilter.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkQuadricDecimation.h>
#include <vtkTriangleFilter.h>

namespace meshskeleton
{
namespace synthetic
{
namespace
{

constexpr double Pi = 3.14159265358979323846;

/// A round cone between A and B with radii RadiusA, RadiusB; Limb -1 is the body.
struct Bone
{
  Eigen::Vector3d A;
  Eigen::Vector3d B;
  double RadiusA;
  double RadiusB;
  int Limb;
  /// Arc length along the limb axis (from the attachment point) at A and B.
  double ArcA;
  double ArcB;
  /// Smooth-minimum width with the limb's previous bones (0: plain minimum).
  double JointBlend = 0.0;
};

struct Skeleton
{
  std::vector<Bone> Bones;
  std::vector<std::vector<Eigen::Vector3d>> Axes;
  std::vector<int> AxisLimbIndex;
  std::vector<double> LimbLengths;
  std::vector<double> BlendWidths; ///< smooth-minimum width per limb
};

/// Closest-point parameter t in [0, 1] on the bone and the surface distance |x - c(t)| - r(t)
/// (exact for capsules, a close approximation for gently tapered cones).
double BoneDistance(const Bone& bone, const Eigen::Vector3d& x, double& t)
{
  const Eigen::Vector3d axis = bone.B - bone.A;
  const double lengthSquared = axis.squaredNorm();
  t = lengthSquared > 0.0 ? std::clamp((x - bone.A).dot(axis) / lengthSquared, 0.0, 1.0) : 0.0;
  return (x - (bone.A + t * axis)).norm() - (bone.RadiusA + t * (bone.RadiusB - bone.RadiusA));
}

/// Polynomial smooth minimum of width k (Quilez): equals min(a, b) when |a - b| >= k, and
/// stays 1-Lipschitz, so the sampled field keeps bounding the distance to its zero set.
double SmoothMinimum(double a, double b, double k)
{
  if (k <= 0.0)
  {
    return std::min(a, b);
  }
  const double h = std::max(k - std::abs(a - b), 0.0) / k;
  return std::min(a, b) - 0.25 * h * h * k;
}

double ImplicitFunction(const Skeleton& skeleton, const Eigen::Vector3d& x)
{
  double t = 0.0;
  double value = std::numeric_limits<double>::infinity();
  double limbValue = std::numeric_limits<double>::infinity();
  int currentLimb = -2;
  // Bones are stored limb by limb: plain minimum within a limb, smooth minimum between limbs.
  for (const Bone& bone : skeleton.Bones)
  {
    if (bone.Limb != currentLimb)
    {
      if (currentLimb == -1)
      {
        value = limbValue;
      }
      else if (currentLimb >= 0)
      {
        value = SmoothMinimum(value, limbValue, skeleton.BlendWidths[currentLimb]);
      }
      currentLimb = bone.Limb;
      limbValue = std::numeric_limits<double>::infinity();
    }
    limbValue = SmoothMinimum(limbValue, BoneDistance(bone, x, t), bone.JointBlend);
  }
  if (currentLimb == -1)
  {
    return limbValue;
  }
  return SmoothMinimum(value, limbValue, skeleton.BlendWidths[currentLimb]);
}

Eigen::Vector3d DefaultBendAxis(const Eigen::Vector3d& direction, const Eigen::Vector3d& bodyAxis)
{
  Eigen::Vector3d axis = direction.cross(bodyAxis);
  if (axis.norm() < 1e-6)
  {
    axis = direction.cross(Eigen::Vector3d::UnitZ());
  }
  if (axis.norm() < 1e-6)
  {
    axis = direction.cross(Eigen::Vector3d::UnitX());
  }
  return axis.normalized();
}

/// Builds the bones and the true axes; false with `error` on invalid parameters.
bool BuildSkeleton(
  const ArticulatedShapeParameters& parameters, Skeleton& skeleton, std::string& error)
{
  if (parameters.BodyRadius <= 0.0 || parameters.BodyHalfLength < 0.0 ||
    parameters.BodyAxis.norm() == 0.0)
  {
    error = "invalid body (radius must be > 0, half length >= 0, axis non-zero)";
    return false;
  }
  const Eigen::Vector3d bodyAxis = parameters.BodyAxis.normalized();
  const Eigen::Vector3d bodyStart = parameters.BodyCenter - parameters.BodyHalfLength * bodyAxis;
  const Eigen::Vector3d bodyEnd = parameters.BodyCenter + parameters.BodyHalfLength * bodyAxis;
  const Bone body{ bodyStart, bodyEnd, parameters.BodyRadius, parameters.BodyRadius, -1, 0.0, 0.0 };
  skeleton.Bones.push_back(body);
  skeleton.Axes.push_back({ bodyStart, bodyEnd });
  skeleton.AxisLimbIndex.push_back(-1);

  for (std::size_t limbIndex = 0; limbIndex < parameters.Limbs.size(); ++limbIndex)
  {
    const LimbSpecification& limb = parameters.Limbs[limbIndex];
    if (limb.Direction.norm() == 0.0 || limb.Length <= 0.0 || limb.RootRadius <= 0.0 ||
      limb.TipRadius <= 0.0 || limb.JointFraction <= 0.0 || limb.JointFraction >= 1.0 ||
      limb.ArcSegments < 2)
    {
      error = "invalid limb " + std::to_string(limbIndex);
      return false;
    }
    const Eigen::Vector3d direction = limb.Direction.normalized();
    const Eigen::Vector3d root = parameters.BodyCenter +
      std::clamp(limb.BodyAxisParameter, -1.0, 1.0) * parameters.BodyHalfLength * bodyAxis;
    // Attachment: where the ray from the root leaves the body capsule (bisection on its
    // distance, which is negative at the root and positive beyond the capsule's extent).
    double inside = 0.0;
    double outside = 2.0 * (parameters.BodyRadius + parameters.BodyHalfLength) + 1.0;
    for (int iteration = 0; iteration < 60; ++iteration)
    {
      double t = 0.0;
      const double middle = 0.5 * (inside + outside);
      (BoneDistance(body, root + middle * direction, t) < 0.0 ? inside : outside) = middle;
    }
    const Eigen::Vector3d attachment = root + inside * direction;

    // Axis polyline from the attachment point to the tip.
    const Eigen::Vector3d bendAxis = limb.BendAxis.norm() > 0.0
      ? Eigen::Vector3d(limb.BendAxis.normalized())
      : DefaultBendAxis(direction, bodyAxis);
    const double angle = limb.JointAngleDegrees * Pi / 180.0;
    std::vector<Eigen::Vector3d> axis{ attachment };
    if (limb.Pose == LimbPose::Straight || angle == 0.0)
    {
      axis.push_back(attachment + limb.Length * direction);
    }
    else if (limb.Pose == LimbPose::Joint)
    {
      const Eigen::Vector3d joint = attachment + limb.JointFraction * limb.Length * direction;
      const Eigen::Vector3d second = Eigen::AngleAxisd(angle, bendAxis) * direction;
      axis.push_back(joint);
      axis.push_back(joint + (1.0 - limb.JointFraction) * limb.Length * second);
    }
    else
    {
      const double step = limb.Length / limb.ArcSegments;
      for (int segment = 0; segment < limb.ArcSegments; ++segment)
      {
        // Segment directions turn by angle / (segments - 1) at each joint: first segment along
        // Direction, last one turned by the full angle.
        const double turn = angle * segment / (limb.ArcSegments - 1);
        axis.push_back(axis.back() + step * (Eigen::AngleAxisd(turn, bendAxis) * direction));
      }
    }
    skeleton.Axes.push_back(axis);
    skeleton.AxisLimbIndex.push_back(static_cast<int>(limbIndex));
    skeleton.LimbLengths.push_back(limb.Length);
    skeleton.BlendWidths.push_back(parameters.BlendFraction * limb.RootRadius);

    // Bones: the first one starts at the root inside the body so that the union is solid.
    auto radiusAt = [&](double arc)
    {
      const double fraction = std::clamp(arc / limb.Length, 0.0, 1.0);
      return limb.RootRadius + fraction * (limb.TipRadius - limb.RootRadius);
    };
    double arc = 0.0;
    for (std::size_t k = 0; k + 1 < axis.size(); ++k)
    {
      const double length = (axis[k + 1] - axis[k]).norm();
      const Eigen::Vector3d start = k == 0 ? root : axis[k];
      const double startArc = k == 0 ? -inside : arc;
      skeleton.Bones.push_back({ start, axis[k + 1], radiusAt(startArc), radiusAt(arc + length),
        static_cast<int>(limbIndex), startArc, arc + length,
        k == 0 ? 0.0 : limb.JointBlendFraction * radiusAt(arc) });
      arc += length;
    }
  }
  return true;
}

/// Samples the implicit function on `image` (two threads over z slabs). Blocks of 8^3 voxels
/// whose center is farther from the surface than the block's half diagonal (plus two voxels)
/// have one sign throughout (the field is 1-Lipschitz) and take the center value, which keeps
/// the signs right and leaves the interpolation on sign-changing edges exact.
void SampleImplicitFunction(const Skeleton& skeleton, vtkImageData* image)
{
  int dimensions[3];
  double origin[3];
  double spacing[3];
  image->GetDimensions(dimensions);
  image->GetOrigin(origin);
  image->GetSpacing(spacing);
  vtkNew<vtkFloatArray> scalars;
  scalars->SetName("ImplicitFunction");
  scalars->SetNumberOfValues(
    static_cast<vtkIdType>(dimensions[0]) * dimensions[1] * static_cast<vtkIdType>(dimensions[2]));
  float* values = scalars->GetPointer(0);
  constexpr int BlockSize = 8;
  const int blocks[3] = { (dimensions[0] + BlockSize - 1) / BlockSize,
    (dimensions[1] + BlockSize - 1) / BlockSize, (dimensions[2] + BlockSize - 1) / BlockSize };
  const double halfDiagonal = 0.5 * std::sqrt(3.0) * BlockSize * spacing[0];
  auto work = [&](int firstBlockZ, int blockStride)
  {
    for (int bz = firstBlockZ; bz < blocks[2]; bz += blockStride)
    {
      for (int by = 0; by < blocks[1]; ++by)
      {
        for (int bx = 0; bx < blocks[0]; ++bx)
        {
          const int begin[3] = { bx * BlockSize, by * BlockSize, bz * BlockSize };
          const int end[3] = { std::min(begin[0] + BlockSize, dimensions[0]),
            std::min(begin[1] + BlockSize, dimensions[1]),
            std::min(begin[2] + BlockSize, dimensions[2]) };
          const Eigen::Vector3d center(origin[0] + (begin[0] + 0.5 * BlockSize) * spacing[0],
            origin[1] + (begin[1] + 0.5 * BlockSize) * spacing[1],
            origin[2] + (begin[2] + 0.5 * BlockSize) * spacing[2]);
          const double centerValue = ImplicitFunction(skeleton, center);
          const bool uniform = std::abs(centerValue) > 1.2 * halfDiagonal + 2.0 * spacing[0];
          for (int k = begin[2]; k < end[2]; ++k)
          {
            for (int j = begin[1]; j < end[1]; ++j)
            {
              for (int i = begin[0]; i < end[0]; ++i)
              {
                const vtkIdType index = i +
                  static_cast<vtkIdType>(dimensions[0]) *
                    (j + static_cast<vtkIdType>(dimensions[1]) * k);
                values[index] = static_cast<float>(uniform
                    ? centerValue
                    : ImplicitFunction(skeleton,
                        Eigen::Vector3d(origin[0] + i * spacing[0], origin[1] + j * spacing[1],
                          origin[2] + k * spacing[2])));
              }
            }
          }
        }
      }
    }
  };
  std::thread helper(work, 1, 2);
  work(0, 2);
  helper.join();
  image->GetPointData()->SetScalars(scalars);
}

double EstimateArea(const ArticulatedShapeParameters& parameters)
{
  double area =
    4.0 * Pi * parameters.BodyRadius * (parameters.BodyRadius + parameters.BodyHalfLength);
  for (const LimbSpecification& limb : parameters.Limbs)
  {
    area += Pi * (limb.RootRadius + limb.TipRadius) * limb.Length +
      2.0 * Pi * limb.TipRadius * limb.TipRadius;
  }
  return area;
}

/// Points and triangles of `polyData` (triangles only) into plain arrays.
void ExtractTriangles(vtkPolyData* polyData, std::vector<Eigen::Vector3d>& points,
  std::vector<std::array<int, 3>>& triangles)
{
  points.resize(static_cast<std::size_t>(polyData->GetNumberOfPoints()));
  for (vtkIdType i = 0; i < polyData->GetNumberOfPoints(); ++i)
  {
    polyData->GetPoint(i, points[static_cast<std::size_t>(i)].data());
  }
  triangles.clear();
  vtkCellArray* polys = polyData->GetPolys();
  vtkNew<vtkIdList> cell;
  polys->InitTraversal();
  while (polys->GetNextCell(cell))
  {
    if (cell->GetNumberOfIds() == 3)
    {
      triangles.push_back({ static_cast<int>(cell->GetId(0)), static_cast<int>(cell->GetId(1)),
        static_cast<int>(cell->GetId(2)) });
    }
  }
}

vtkSmartPointer<vtkPolyData> MakePolyData(
  const std::vector<Eigen::Vector3d>& points, const std::vector<std::array<int, 3>>& triangles)
{
  vtkNew<vtkPoints> vtkpoints;
  vtkpoints->SetDataTypeToDouble();
  vtkpoints->SetNumberOfPoints(static_cast<vtkIdType>(points.size()));
  for (std::size_t i = 0; i < points.size(); ++i)
  {
    vtkpoints->SetPoint(static_cast<vtkIdType>(i), points[i].data());
  }
  vtkNew<vtkCellArray> cells;
  cells->AllocateExact(
    static_cast<vtkIdType>(triangles.size()), 3 * static_cast<vtkIdType>(triangles.size()));
  for (const auto& triangle : triangles)
  {
    const vtkIdType ids[3] = { triangle[0], triangle[1], triangle[2] };
    cells->InsertNextCell(3, ids);
  }
  auto polyData = vtkSmartPointer<vtkPolyData>::New();
  polyData->SetPoints(vtkpoints);
  polyData->SetPolys(cells);
  return polyData;
}

/// Drops points used by no triangle (decimation leaves none, but cleaning may).
void RemoveUnusedPoints(
  std::vector<Eigen::Vector3d>& points, std::vector<std::array<int, 3>>& triangles)
{
  std::vector<int> newIndex(points.size(), -1);
  std::vector<Eigen::Vector3d> used;
  for (auto& triangle : triangles)
  {
    for (int& vertex : triangle)
    {
      if (newIndex[vertex] < 0)
      {
        newIndex[vertex] = static_cast<int>(used.size());
        used.push_back(points[vertex]);
      }
      vertex = newIndex[vertex];
    }
  }
  points.swap(used);
}

/// Area-weighted vertex normals (unnormalized sums of triangle normals, then normalized).
std::vector<Eigen::Vector3d> ComputeVertexNormals(
  const std::vector<Eigen::Vector3d>& points, const std::vector<std::array<int, 3>>& triangles)
{
  std::vector<Eigen::Vector3d> normals(points.size(), Eigen::Vector3d::Zero());
  for (const auto& triangle : triangles)
  {
    const Eigen::Vector3d normal =
      (points[triangle[1]] - points[triangle[0]]).cross(points[triangle[2]] - points[triangle[0]]);
    for (int vertex : triangle)
    {
      normals[vertex] += normal;
    }
  }
  for (auto& normal : normals)
  {
    const double length = normal.norm();
    normal = length > 0.0 ? Eigen::Vector3d(normal / length) : Eigen::Vector3d::Zero();
  }
  return normals;
}

double MeanEdgeLength(
  const std::vector<Eigen::Vector3d>& points, const std::vector<std::array<int, 3>>& triangles)
{
  // Each interior edge is seen twice on a closed mesh; the mean is the same.
  double sum = 0.0;
  for (const auto& triangle : triangles)
  {
    for (int k = 0; k < 3; ++k)
    {
      sum += (points[triangle[k]] - points[triangle[(k + 1) % 3]]).norm();
    }
  }
  return triangles.empty() ? 0.0 : sum / (3.0 * triangles.size());
}

/// Nearest bone by surface distance gives the limb and the arc parameter of every vertex.
void LabelVertices(const Skeleton& skeleton, const std::vector<Eigen::Vector3d>& points,
  std::vector<int>& vertexLimb, std::vector<double>& vertexParameter)
{
  vertexLimb.assign(points.size(), -1);
  vertexParameter.assign(points.size(), 0.0);
  for (std::size_t i = 0; i < points.size(); ++i)
  {
    double best = std::numeric_limits<double>::infinity();
    for (const Bone& bone : skeleton.Bones)
    {
      double t = 0.0;
      const double distance = BoneDistance(bone, points[i], t);
      if (distance < best)
      {
        best = distance;
        vertexLimb[i] = bone.Limb;
        vertexParameter[i] = bone.Limb < 0
          ? 0.0
          : (bone.ArcA + t * (bone.ArcB - bone.ArcA)) / skeleton.LimbLengths[bone.Limb];
      }
    }
  }
}

/// The parameters of a shape with a capsule body along `axis` and no limbs yet. No decimation:
/// the quadric error of a cylinder is zero along its axis, and decimating a capsule body left
/// no vertex within 0.7 of its middle (triangles spanning the whole trunk).
ArticulatedShapeParameters MakeCapsuleBody(const Eigen::Vector3d& axis, double halfLength,
  double radius, int targetNumberOfVertices, double noiseAmplitude)
{
  ArticulatedShapeParameters parameters;
  parameters.TargetNumberOfVertices = targetNumberOfVertices;
  parameters.NoiseAmplitude = noiseAmplitude;
  parameters.OversamplingFactor = 1.0;
  parameters.BodyAxis = axis;
  parameters.BodyHalfLength = halfLength;
  parameters.BodyRadius = radius;
  return parameters;
}

/// A limb of the families below (see LimbSpecification for the fields).
LimbSpecification MakeLimb(const Eigen::Vector3d& direction, double bodyAxisParameter,
  double length, double rootRadius, double tipRadius, LimbPose pose = LimbPose::Straight,
  double jointAngleDegrees = 0.0)
{
  LimbSpecification limb;
  limb.Direction = direction;
  limb.BodyAxisParameter = bodyAxisParameter;
  limb.Length = length;
  limb.RootRadius = rootRadius;
  limb.TipRadius = tipRadius;
  limb.Pose = pose;
  limb.JointAngleDegrees = jointAngleDegrees;
  return limb;
}

} // namespace

MeshTopologyReport ComputeTopology(vtkPolyData* polyData)
{
  std::vector<Eigen::Vector3d> points;
  std::vector<std::array<int, 3>> triangles;
  ExtractTriangles(polyData, points, triangles);
  MeshTopologyReport report;
  report.NumberOfVertices = static_cast<int>(points.size());
  report.NumberOfTriangles = static_cast<int>(triangles.size());
  std::vector<std::uint64_t> edges;
  edges.reserve(3 * triangles.size());
  std::vector<int> parent(points.size());
  std::iota(parent.begin(), parent.end(), 0);
  auto find = [&](int v)
  {
    while (parent[v] != v)
    {
      v = parent[v] = parent[parent[v]];
    }
    return v;
  };
  std::vector<char> used(points.size(), 0);
  for (const auto& triangle : triangles)
  {
    for (int k = 0; k < 3; ++k)
    {
      const std::uint64_t a = static_cast<std::uint64_t>(triangle[k]);
      const std::uint64_t b = static_cast<std::uint64_t>(triangle[(k + 1) % 3]);
      edges.push_back(std::min(a, b) << 32 | std::max(a, b));
      parent[find(triangle[k])] = find(triangle[(k + 1) % 3]);
      used[triangle[k]] = 1;
    }
  }
  std::sort(edges.begin(), edges.end());
  int numberOfEdges = 0;
  for (std::size_t i = 0; i < edges.size();)
  {
    std::size_t j = i;
    while (j < edges.size() && edges[j] == edges[i])
    {
      ++j;
    }
    ++numberOfEdges;
    report.NumberOfBoundaryEdges += (j - i == 1) ? 1 : 0;
    report.NumberOfNonManifoldEdges += (j - i > 2) ? 1 : 0;
    i = j;
  }
  for (std::size_t v = 0; v < points.size(); ++v)
  {
    report.NumberOfComponents +=
      (used[v] && find(static_cast<int>(v)) == static_cast<int>(v)) ? 1 : 0;
  }
  report.EulerCharacteristic = report.NumberOfVertices - numberOfEdges + report.NumberOfTriangles;
  return report;
}

TriangleMesh ToTriangleMesh(vtkPolyData* polyData)
{
  std::vector<Eigen::Vector3d> points;
  std::vector<std::array<int, 3>> triangles;
  ExtractTriangles(polyData, points, triangles);
  return TriangleMesh(std::move(points), std::move(triangles));
}

ArticulatedShape MakeArticulatedShape(const ArticulatedShapeParameters& parameters)
{
  ArticulatedShape shape;
  Skeleton skeleton;
  if (!BuildSkeleton(parameters, skeleton, shape.Error))
  {
    return shape;
  }
  if (parameters.TargetNumberOfVertices < 100)
  {
    shape.Error = "TargetNumberOfVertices must be at least 100";
    return shape;
  }
  const bool subdivide = parameters.TargetNumberOfVertices > parameters.MaximumContourVertices;
  // Loop subdivision turns V vertices into 4 V - 6 on a closed genus-0 mesh.
  const int decimatedTarget =
    subdivide ? (parameters.TargetNumberOfVertices + 6) / 4 : parameters.TargetNumberOfVertices;
  const double contourVertices = std::max(1.0, parameters.OversamplingFactor) * decimatedTarget;
  // Marching cubes puts about (|n_x| + |n_y| + |n_z|) ~ 1.5 vertices per h^2 of surface.
  const double spacing = std::sqrt(1.5 * EstimateArea(parameters) / contourVertices);

  Eigen::Vector3d lower = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector3d upper = -lower;
  for (const Bone& bone : skeleton.Bones)
  {
    const double radius = std::max(bone.RadiusA, bone.RadiusB);
    lower = lower.cwiseMin(bone.A.cwiseMin(bone.B) - Eigen::Vector3d::Constant(radius));
    upper = upper.cwiseMax(bone.A.cwiseMax(bone.B) + Eigen::Vector3d::Constant(radius));
  }
  lower -= Eigen::Vector3d::Constant(3.0 * spacing);
  upper += Eigen::Vector3d::Constant(3.0 * spacing);
  vtkNew<vtkImageData> image;
  image->SetOrigin(lower.data());
  image->SetSpacing(spacing, spacing, spacing);
  image->SetDimensions(static_cast<int>(std::ceil((upper[0] - lower[0]) / spacing)) + 1,
    static_cast<int>(std::ceil((upper[1] - lower[1]) / spacing)) + 1,
    static_cast<int>(std::ceil((upper[2] - lower[2]) / spacing)) + 1);
  SampleImplicitFunction(skeleton, image);
  shape.GridSpacing = spacing;

  vtkNew<vtkFlyingEdges3D> contour;
  contour->SetInputData(image);
  contour->SetValue(0, 0.0);
  contour->ComputeNormalsOff();
  contour->ComputeGradientsOff();
  contour->ComputeScalarsOff();
  // Merging coincident points (a grid value of exactly 0) can only leave degenerate triangles,
  // which are removed instead of being turned into lines.
  vtkNew<vtkCleanPolyData> clean;
  clean->SetInputConnection(contour->GetOutputPort());
  clean->ConvertPolysToLinesOff();
  clean->ConvertLinesToPointsOff();
  clean->ConvertStripsToPolysOff();
  clean->PointMergingOn();
  clean->SetTolerance(0.0);
  clean->Update();
  vtkPolyData* contoured = clean->GetOutput();
  const vtkIdType contouredPoints = contoured->GetNumberOfPoints();
  if (contouredPoints < 4)
  {
    shape.Error = "the contour is empty";
    return shape;
  }

  // A failed VTK step is reported as the shape's Error, one line, not by VTK's output window.
  vtkNew<vtkCallbackCommand> quiet;
  auto quietly = [&quiet](vtkAlgorithm* algorithm)
  {
    algorithm->AddObserver(vtkCommand::ErrorEvent, quiet);
    algorithm->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, quiet);
    algorithm->Update();
    return vtkPolyData::SafeDownCast(algorithm->GetOutputDataObject(0));
  };
  // The contour decimated to the target: by quadric collapses (the better triangles), or, when
  // `keepTopology`, by vtkDecimatePro without splitting, which keeps the surface manifold.
  auto decimate = [&](bool keepTopology) -> vtkSmartPointer<vtkPolyData>
  {
    if (contouredPoints <= decimatedTarget)
    {
      return contoured;
    }
    const double reduction = 1.0 - static_cast<double>(decimatedTarget) / contouredPoints;
    if (keepTopology)
    {
      vtkNew<vtkDecimatePro> decimator;
      decimator->SetInputData(contoured);
      decimator->SetTargetReduction(reduction);
      decimator->PreserveTopologyOn();
      decimator->SplittingOff();
      decimator->BoundaryVertexDeletionOff();
      return quietly(decimator);
    }
    vtkNew<vtkQuadricDecimation> decimator;
    decimator->SetInputData(contoured);
    decimator->SetTargetReduction(reduction);
    decimator->VolumePreservationOn();
    return quietly(decimator);
  };
  vtkSmartPointer<vtkPolyData> refined = decimate(false);
  if (subdivide)
  {
    // The quadric collapses can leave non-manifold edges (the 4- and 6-limb stars at about 2M
    // vertices, decimated to 480k), which Loop subdivision refuses: the slower decimation that
    // keeps the topology is used then.
    for (const bool keepTopology : { false, true })
    {
      const vtkSmartPointer<vtkPolyData> decimated = keepTopology ? decimate(true) : refined;
      vtkNew<vtkLoopSubdivisionFilter> loop;
      loop->SetInputData(decimated);
      loop->SetNumberOfSubdivisions(1);
      refined = quietly(loop);
      if (refined->GetNumberOfPolys() > 0)
      {
        break;
      }
      shape.Error = "the Loop subdivision of the decimated contour (" +
        std::to_string(decimated->GetNumberOfPoints()) +
        " vertices) failed: it is not a manifold surface";
    }
  }
  if (refined->GetNumberOfPolys() == 0)
  {
    if (shape.Error.empty())
    {
      shape.Error = "the decimation of the contour left no triangle";
    }
    return shape;
  }
  shape.Error.clear();

  std::vector<Eigen::Vector3d> points;
  std::vector<std::array<int, 3>> triangles;
  ExtractTriangles(refined, points, triangles);
  RemoveUnusedPoints(points, triangles);

  // Counter-clockwise seen from outside: positive signed volume.
  double volume = 0.0;
  for (const auto& triangle : triangles)
  {
    volume += points[triangle[0]].dot(points[triangle[1]].cross(points[triangle[2]]));
  }
  if (volume < 0.0)
  {
    for (auto& triangle : triangles)
    {
      std::swap(triangle[1], triangle[2]);
    }
  }

  if (parameters.NoiseAmplitude > 0.0)
  {
    const std::vector<Eigen::Vector3d> normals = ComputeVertexNormals(points, triangles);
    const double amplitude = parameters.NoiseAmplitude * MeanEdgeLength(points, triangles);
    std::mt19937 generator(parameters.Seed);
    for (std::size_t i = 0; i < points.size(); ++i)
    {
      // Own mapping of the 32-bit draw to [-1, 1], identical on every standard library.
      const double uniform = 2.0 * (static_cast<double>(generator()) / 4294967295.0) - 1.0;
      points[i] += amplitude * uniform * normals[i];
    }
  }

  LabelVertices(skeleton, points, shape.VertexLimb, shape.VertexLimbParameter);
  shape.PolyData = MakePolyData(points, triangles);
  shape.Axes = skeleton.Axes;
  shape.AxisLimbIndex = skeleton.AxisLimbIndex;
  shape.Topology = ComputeTopology(shape.PolyData);
  shape.Success = true;
  return shape;
}

ArticulatedShapeParameters MakeStarParameters(int numberOfLimbs, LimbPose pose,
  double jointAngleDegrees, int targetNumberOfVertices, double noiseAmplitude)
{
  ArticulatedShapeParameters parameters;
  parameters.TargetNumberOfVertices = targetNumberOfVertices;
  parameters.NoiseAmplitude = noiseAmplitude;
  const double golden = Pi * (3.0 - std::sqrt(5.0));
  for (int i = 0; i < numberOfLimbs; ++i)
  {
    // Fibonacci spiral: z evenly spaced, azimuth advancing by the golden angle.
    const double z = 1.0 - (2.0 * i + 1.0) / numberOfLimbs;
    const double r = std::sqrt(std::max(0.0, 1.0 - z * z));
    LimbSpecification limb;
    limb.Direction = Eigen::Vector3d(r * std::cos(golden * i), r * std::sin(golden * i), z);
    limb.Length = 2.5 * (1.0 + 0.15 * std::cos(2.4 * i));
    limb.Pose = pose;
    limb.JointAngleDegrees = jointAngleDegrees;
    if (pose == LimbPose::Joint && std::abs(jointAngleDegrees) >= 120.0)
    {
      // Folded back: a longer limb whose first segment is the longer one keeps the tip off the
      // body (a handle otherwise); a thinner limb leaves a slit between the two halves along
      // most of the second one, so that geodesics from the tip must go round the elbow.
      limb.Length *= 1.4;
      limb.JointFraction = 0.55;
      limb.RootRadius = limb.TipRadius = 0.2;
      limb.JointBlendFraction = 1.0;
    }
    parameters.Limbs.push_back(limb);
  }
  return parameters;
}

ArticulatedShapeParameters MakeQuadrupedParameters(
  LimbPose pose, double jointAngleDegrees, int targetNumberOfVertices, double noiseAmplitude)
{
  ArticulatedShapeParameters parameters =
    MakeCapsuleBody(Eigen::Vector3d::UnitX(), 1.6, 0.7, targetNumberOfVertices, noiseAmplitude);
  for (const double end : { -0.8, 0.8 })
  {
    for (const double side : { -0.45, 0.45 })
    {
      parameters.Limbs.push_back(
        MakeLimb({ 0.0, side, -1.0 }, end, 2.0, 0.28, 0.22, pose, jointAngleDegrees));
    }
  }
  parameters.Limbs.push_back(MakeLimb({ 1.0, 0.0, 0.4 }, 1.0, 2.4, 0.18, 0.12));  // tail
  parameters.Limbs.push_back(MakeLimb({ -1.0, 0.0, 0.7 }, -1.0, 1.6, 0.4, 0.35)); // head
  return parameters;
}

ArticulatedShapeParameters MakeHumanoidParameters(
  LimbPose pose, double jointAngleDegrees, int targetNumberOfVertices, double noiseAmplitude)
{
  ArticulatedShapeParameters parameters =
    MakeCapsuleBody(Eigen::Vector3d::UnitZ(), 0.9, 0.55, targetNumberOfVertices, noiseAmplitude);
  for (const double side : { -1.0, 1.0 })
  {
    parameters.Limbs.push_back(
      MakeLimb({ 0.15 * side, 0.0, -1.0 }, -1.0, 3.0, 0.28, 0.18, pose, jointAngleDegrees)); // leg
    parameters.Limbs.push_back(
      MakeLimb({ side, 0.0, -0.3 }, 0.8, 2.2, 0.18, 0.13, pose, jointAngleDegrees)); // arm
  }
  parameters.Limbs.push_back(MakeLimb(Eigen::Vector3d::UnitZ(), 1.0, 0.9, 0.2, 0.3)); // head
  return parameters;
}

PosePair MakePosePair(
  const ArticulatedShapeParameters& poseA, const ArticulatedShapeParameters& poseB)
{
  PosePair pair;
  if (poseA.Limbs.size() != poseB.Limbs.size() || poseA.BodyRadius != poseB.BodyRadius ||
    poseA.BodyHalfLength != poseB.BodyHalfLength || poseA.BodyCenter != poseB.BodyCenter)
  {
    pair.Error = "the poses must share the body and the number of limbs";
    return pair;
  }
  for (std::size_t i = 0; i < poseA.Limbs.size(); ++i)
  {
    const LimbSpecification& a = poseA.Limbs[i];
    const LimbSpecification& b = poseB.Limbs[i];
    if (a.Pose != b.Pose || a.Length != b.Length || a.JointFraction != b.JointFraction ||
      a.ArcSegments != b.ArcSegments)
    {
      pair.Error = "limb " + std::to_string(i) + " differs in pose type, length or segments";
      return pair;
    }
  }
  // Straight limbs with angle 0 keep one segment; a bent partner needs the same segments, so
  // an angle of 0 in a Joint or Arc limb still builds its joints (tiny non-zero angle).
  auto withJoints = [](ArticulatedShapeParameters parameters)
  {
    for (LimbSpecification& limb : parameters.Limbs)
    {
      if (limb.Pose != LimbPose::Straight && limb.JointAngleDegrees == 0.0)
      {
        limb.JointAngleDegrees = 1e-9;
      }
    }
    return parameters;
  };
  const ArticulatedShapeParameters parametersA = withJoints(poseA);
  const ArticulatedShapeParameters parametersB = withJoints(poseB);
  Skeleton skeletonA;
  Skeleton skeletonB;
  if (!BuildSkeleton(parametersA, skeletonA, pair.Error) ||
    !BuildSkeleton(parametersB, skeletonB, pair.Error))
  {
    return pair;
  }
  pair.PoseA = MakeArticulatedShape(parametersA);
  if (!pair.PoseA.Success)
  {
    pair.Error = pair.PoseA.Error;
    return pair;
  }

  // Rigid motion of every bone: rotation of its direction (minimal, composed limb by limb
  // through the joints' minimal rotations) about its start point, then translation.
  const std::size_t numberOfBones = skeletonA.Bones.size();
  std::vector<Eigen::Matrix3d> rotations(numberOfBones, Eigen::Matrix3d::Identity());
  for (std::size_t b = 1; b < numberOfBones; ++b)
  {
    const Eigen::Vector3d from = skeletonA.Bones[b].B - skeletonA.Bones[b].A;
    const Eigen::Vector3d to = skeletonB.Bones[b].B - skeletonB.Bones[b].A;
    rotations[b] = Eigen::Quaterniond::FromTwoVectors(from, to).toRotationMatrix();
  }

  std::vector<Eigen::Vector3d> points;
  std::vector<std::array<int, 3>> triangles;
  ExtractTriangles(pair.PoseA.PolyData, points, triangles);
  constexpr double BlendWidth = 0.5;
  std::vector<double> distances(numberOfBones);
  std::vector<Eigen::Vector3d> moved(points.size());
  for (std::size_t i = 0; i < points.size(); ++i)
  {
    double nearest = std::numeric_limits<double>::infinity();
    std::size_t nearestBone = 0;
    for (std::size_t b = 0; b < numberOfBones; ++b)
    {
      double t = 0.0;
      distances[b] = BoneDistance(skeletonA.Bones[b], points[i], t);
      if (distances[b] < nearest)
      {
        nearest = distances[b];
        nearestBone = b;
      }
    }
    const Bone& closest = skeletonA.Bones[nearestBone];
    const double sigma = BlendWidth * 0.5 * (closest.RadiusA + closest.RadiusB);
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    double weightSum = 0.0;
    for (std::size_t b = 0; b < numberOfBones; ++b)
    {
      const double excess = (distances[b] - nearest) / sigma;
      if (excess > 4.0)
      {
        continue;
      }
      const double weight = std::exp(-excess * excess);
      sum += weight * (skeletonB.Bones[b].A + rotations[b] * (points[i] - skeletonA.Bones[b].A));
      weightSum += weight;
    }
    moved[i] = sum / weightSum;
  }

  pair.PoseB.PolyData = MakePolyData(moved, triangles);
  pair.PoseB.Axes = skeletonB.Axes;
  pair.PoseB.AxisLimbIndex = skeletonB.AxisLimbIndex;
  LabelVertices(skeletonB, moved, pair.PoseB.VertexLimb, pair.PoseB.VertexLimbParameter);
  pair.PoseB.Topology = ComputeTopology(pair.PoseB.PolyData);
  pair.PoseB.GridSpacing = pair.PoseA.GridSpacing;
  pair.PoseB.Success = true;
  pair.Success = true;
  return pair;
}

} // namespace synthetic
} // namespace meshskeleton
