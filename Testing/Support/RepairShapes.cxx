// SPDX-License-Identifier: BSD-3-Clause
#include "RepairShapes.h"

#include "ArticulatedShapes.h"
#include "vtkAppendPolyData.h"
#include "vtkCellArray.h"
#include "vtkCubeSource.h"
#include "vtkIdList.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkQuadricDecimation.h"
#include "vtkSphereSource.h"
#include "vtkTransform.h"
#include "vtkTransformPolyDataFilter.h"
#include "vtkTriangleFilter.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace meshskeleton
{
namespace synthetic
{

namespace
{

/// A closed box of 8 vertices and 12 triangles between `low` and `high`.
vtkSmartPointer<vtkPolyData> MakeBox(const Eigen::Vector3d& low, const Eigen::Vector3d& high)
{
  vtkNew<vtkPoints> points;
  for (int k = 0; k < 8; ++k)
  {
    points->InsertNextPoint(
      k & 1 ? high.x() : low.x(), k & 2 ? high.y() : low.y(), k & 4 ? high.z() : low.z());
  }
  // Quads wound counter-clockwise seen from outside, split into triangles.
  const int quads[6][4] = { { 0, 2, 3, 1 }, { 4, 5, 7, 6 }, { 0, 1, 5, 4 }, { 2, 6, 7, 3 },
    { 0, 4, 6, 2 }, { 1, 3, 7, 5 } };
  vtkNew<vtkCellArray> triangles;
  for (const auto& quad : quads)
  {
    const vtkIdType first[3] = { quad[0], quad[1], quad[2] };
    const vtkIdType second[3] = { quad[0], quad[2], quad[3] };
    triangles->InsertNextCell(3, first);
    triangles->InsertNextCell(3, second);
  }
  auto box = vtkSmartPointer<vtkPolyData>::New();
  box->SetPoints(points);
  box->SetPolys(triangles);
  return box;
}

} // namespace

vtkSmartPointer<vtkPolyData> MakeBoxAnimal(int copies, double gap)
{
  vtkNew<vtkAppendPolyData> append;
  const double bodyLength = 3.0;
  for (int copy = 0; copy < copies; ++copy)
  {
    const Eigen::Vector3d shift(0.0, 0.0, copy * (1.0 + gap) * bodyLength);
    auto add = [&](Eigen::Vector3d low, Eigen::Vector3d high)
    { append->AddInputData(MakeBox(low + shift, high + shift)); };
    add({ -1.5, -0.5, -0.5 }, { 1.5, 0.5, 0.5 });    // body
    add({ 1.3, -0.1, -0.35 }, { 2.3, 0.6, 0.35 });   // head, overlapping the body
    add({ -2.8, 0.1, -0.12 }, { -1.5, 0.35, 0.12 }); // tail, touching the body's back face
    for (const double x : { -1.0, 1.0 })
    {
      for (const double z : { -0.3, 0.3 })
      {
        const double side = z < 0 ? -1.0 : 1.0;
        // Upper leg sunk into the body, lower leg overlapping the upper one.
        add({ x - 0.15, -1.4, z - 0.15 + side * 0.05 }, { x + 0.15, -0.3, z + 0.15 + side * 0.05 });
        add({ x - 0.12, -2.4, z - 0.12 + side * 0.05 }, { x + 0.12, -1.3, z + 0.12 + side * 0.05 });
      }
    }
  }
  append->Update();
  return append->GetOutput();
}

namespace
{
// The box insect's sizes: a diagonal of 14.3 (bounds x -9..3, y -3.1..3.1, z -2.7..2).
constexpr double InsectLeg = 0.2145;    // 1.5% of the diagonal
constexpr double InsectAntenna = 0.143; // 1%
constexpr double InsectFootY = 3.1, InsectFootZ = -2.7;
constexpr double InsectLegX[3] = { -0.9, -0.05, 0.8 };
constexpr double InsectAntennaY = 0.3, InsectAntennaTop = 1.4, InsectAntennaTipX = 3.0;

/// The thin limbs of the box insect and the box ant: two antennae (up out of the head at x 1.7,
/// then forward from the top of that segment) and three legs per side (an upper segment out of
/// the body's side, sunk into it, and a lower one down from its end).
struct BoxLimbs
{
  double Antenna, Leg;
  double AntennaY, AntennaTop, AntennaTipX;
  const double* LegX; // three
  double LegInnerY, FootY, FootZ;
};

void AppendBoxLimbs(std::vector<Eigen::AlignedBox3d>& boxes, const BoxLimbs& limbs)
{
  using Point = Eigen::Vector3d;
  const double antenna = limbs.Antenna, leg = limbs.Leg;
  for (const double y : { -limbs.AntennaY, limbs.AntennaY })
  {
    const double x = 1.7;
    boxes.emplace_back(Point(x - 0.5 * antenna, y - 0.5 * antenna, 0.3),
      Point(x + 0.5 * antenna, y + 0.5 * antenna, limbs.AntennaTop));
    boxes.emplace_back(Point(x - 0.5 * antenna, y - 0.5 * antenna, limbs.AntennaTop - antenna),
      Point(limbs.AntennaTipX, y + 0.5 * antenna, limbs.AntennaTop));
  }
  for (const double side : { -1.0, 1.0 })
  {
    for (int k = 0; k < 3; ++k)
    {
      const double x = limbs.LegX[k];
      const double inner = side * limbs.LegInnerY, outer = side * limbs.FootY;
      const double knee = outer - side * leg;
      boxes.emplace_back(Point(x - 0.5 * leg, std::min(inner, outer), -0.5 * leg),
        Point(x + 0.5 * leg, std::max(inner, outer), 0.5 * leg));
      boxes.emplace_back(Point(x - 0.5 * leg, std::min(knee, outer), limbs.FootZ),
        Point(x + 0.5 * leg, std::max(knee, outer), 0.5 * leg));
    }
  }
}

/// The limbs' tips: per side the three feet, then the antenna's tip.
std::vector<Eigen::Vector3d> BoxLimbTips(const BoxLimbs& limbs)
{
  std::vector<Eigen::Vector3d> tips;
  for (const double side : { -1.0, 1.0 })
  {
    for (int k = 0; k < 3; ++k)
    {
      tips.emplace_back(limbs.LegX[k], side * (limbs.FootY - 0.5 * limbs.Leg), limbs.FootZ);
    }
    tips.emplace_back(
      limbs.AntennaTipX, side * limbs.AntennaY, limbs.AntennaTop - 0.5 * limbs.Antenna);
  }
  return tips;
}

constexpr BoxLimbs InsectLimbs{ InsectAntenna, InsectLeg, InsectAntennaY, InsectAntennaTop,
  InsectAntennaTipX, InsectLegX, 1.8, InsectFootY, InsectFootZ };
} // namespace

std::vector<Eigen::AlignedBox3d> BoxInsectParts()
{
  using Box = Eigen::AlignedBox3d;
  using Point = Eigen::Vector3d;
  std::vector<Box> boxes{
    Box(Point(-7.6, -2.0, -1.5), Point(1.0, 2.0, 2.0)),  // body
    Box(Point(-9.0, -0.3, -0.1), Point(-7.4, 0.3, 0.5)), // tail, overlapping the body's back
    Box(Point(1.0, -0.5, -0.35), Point(1.9, 0.5, 0.45)), // head, touching the body's front
  };
  AppendBoxLimbs(boxes, InsectLimbs);
  return boxes;
}

std::vector<Eigen::Vector3d> BoxInsectTips()
{
  std::vector<Eigen::Vector3d> tips = BoxLimbTips(InsectLimbs);
  tips.emplace_back(-9.0, 0.0, 0.2); // the tail's
  return tips;
}

namespace
{
// The box ant's sizes: a diagonal of 14.8 (bounds x -9.4..3, y -3..3, z -2.5..3).
constexpr double AntLimb = 0.148; // legs and antennae, 1% of the diagonal
constexpr double AntFootY = 1.9, AntFootZ = -1.8;
constexpr double AntLegX[3] = { -0.9, -0.05, 0.8 };
constexpr double AntAntennaY = 0.3, AntAntennaTop = 1.4, AntAntennaTipX = 3.0;
constexpr BoxLimbs AntLimbs{ AntLimb, AntLimb, AntAntennaY, AntAntennaTop, AntAntennaTipX, AntLegX,
  0.3, AntFootY, AntFootZ };

vtkSmartPointer<vtkPolyData> MakeBoxSoup(const std::vector<Eigen::AlignedBox3d>& boxes)
{
  vtkNew<vtkAppendPolyData> append;
  for (const Eigen::AlignedBox3d& box : boxes)
  {
    append->AddInputData(MakeBox(box.min(), box.max()));
  }
  append->Update();
  return append->GetOutput();
}
} // namespace

vtkSmartPointer<vtkPolyData> MakeBoxInsect()
{
  return MakeBoxSoup(BoxInsectParts());
}

std::vector<Eigen::AlignedBox3d> BoxAntParts()
{
  using Box = Eigen::AlignedBox3d;
  using Point = Eigen::Vector3d;
  std::vector<Box> boxes{
    Box(Point(-9.4, -3.0, -2.5), Point(-1.4, 3.0, 3.0)),  // gaster, overlapping the thorax
    Box(Point(-1.6, -0.45, -0.4), Point(1.0, 0.45, 0.4)), // thorax
    Box(Point(1.0, -0.5, -0.35), Point(1.9, 0.5, 0.45)),  // head, touching the thorax's front
  };
  AppendBoxLimbs(boxes, AntLimbs);
  return boxes;
}

std::vector<Eigen::Vector3d> BoxAntTips()
{
  return BoxLimbTips(AntLimbs);
}

vtkSmartPointer<vtkPolyData> MakeBoxAnt()
{
  return MakeBoxSoup(BoxAntParts());
}

std::vector<Eigen::Vector3d> StarHoleCenters(const ArticulatedShape& star)
{
  std::vector<Eigen::Vector3d> centers;
  std::vector<Eigen::Vector3d> directions;
  const Eigen::Vector3d body = star.Axes[0].front();
  for (std::size_t axis = 1; axis < star.Axes.size(); ++axis)
  {
    // The tip center lies a tip radius (the star's 0.3) inside the surface tip.
    const std::vector<Eigen::Vector3d>& limb = star.Axes[axis];
    const Eigen::Vector3d direction = (limb.back() - limb[limb.size() - 2]).normalized();
    centers.push_back(limb.back() + 0.3 * direction);
    directions.push_back((limb.front() - body).normalized());
  }
  // The body: of the six axis directions, the one furthest from every limb.
  Eigen::Vector3d best = Eigen::Vector3d::UnitX();
  double bestCosine = 2.0;
  for (int axis = 0; axis < 3; ++axis)
  {
    for (const double sign : { -1.0, 1.0 })
    {
      const Eigen::Vector3d candidate = sign * Eigen::Vector3d::Unit(axis);
      double cosine = -1.0;
      for (const Eigen::Vector3d& direction : directions)
      {
        cosine = std::max(cosine, candidate.dot(direction));
      }
      if (cosine < bestCosine)
      {
        bestCosine = cosine;
        best = candidate;
      }
    }
  }
  centers.push_back(body + best); // body radius 1
  return centers;
}

vtkSmartPointer<vtkPolyData> CutHoles(
  vtkPolyData* closed, const std::vector<Eigen::Vector3d>& centers, double radius)
{
  vtkNew<vtkCellArray> kept;
  vtkNew<vtkIdList> ids;
  for (vtkIdType cell = 0; cell < closed->GetNumberOfPolys(); ++cell)
  {
    closed->GetPolys()->GetCellAtId(cell, ids);
    Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
    for (vtkIdType k = 0; k < ids->GetNumberOfIds(); ++k)
    {
      double p[3];
      closed->GetPoint(ids->GetId(k), p);
      centroid += Eigen::Vector3d(p[0], p[1], p[2]) / static_cast<double>(ids->GetNumberOfIds());
    }
    bool inHole = false;
    for (const Eigen::Vector3d& center : centers)
    {
      inHole = inHole || (centroid - center).norm() < radius;
    }
    if (!inHole)
    {
      kept->InsertNextCell(ids);
    }
  }
  auto holed = vtkSmartPointer<vtkPolyData>::New();
  holed->SetPoints(closed->GetPoints());
  holed->SetPolys(kept);
  return holed;
}

vtkSmartPointer<vtkPolyData> MakePinchedHolesSphere()
{
  vtkNew<vtkSphereSource> sphere;
  sphere->SetThetaResolution(12);
  sphere->SetPhiResolution(14);
  sphere->SetRadius(1.5);
  sphere->SetCenter(1.5, 1.5, 1.5);
  sphere->Update();
  vtkPolyData* closed = sphere->GetOutput();
  double onEquator[3] = { 3.0, 1.5, 1.5 };
  const vtkIdType pinch = closed->FindPoint(onEquator);
  vtkNew<vtkCellArray> kept;
  std::vector<std::array<vtkIdType, 3>> removed;
  vtkNew<vtkIdList> ids;
  for (vtkIdType cell = 0; cell < closed->GetNumberOfPolys(); ++cell)
  {
    closed->GetPolys()->GetCellAtId(cell, ids);
    const std::array<vtkIdType, 3> triangle = { ids->GetId(0), ids->GetId(1), ids->GetId(2) };
    // Two triangles round the pinch share an edge when they share a second vertex.
    auto sharesEdge = [&](const std::array<vtkIdType, 3>& other)
    {
      int shared = 0;
      for (const vtkIdType a : triangle)
      {
        shared += std::count(other.begin(), other.end(), a) > 0 ? 1 : 0;
      }
      return shared >= 2;
    };
    if (std::count(triangle.begin(), triangle.end(), pinch) > 0 &&
      std::none_of(removed.begin(), removed.end(), sharesEdge))
    {
      removed.push_back(triangle);
    }
    else
    {
      kept->InsertNextCell(ids);
    }
  }
  auto holed = vtkSmartPointer<vtkPolyData>::New();
  holed->SetPoints(closed->GetPoints());
  holed->SetPolys(kept);
  return holed;
}

vtkSmartPointer<vtkPolyData> DecimateTo(vtkPolyData* mesh, int vertices)
{
  vtkNew<vtkQuadricDecimation> decimation;
  decimation->SetInputData(mesh);
  decimation->SetTargetReduction(
    1.0 - static_cast<double>(vertices) / static_cast<double>(mesh->GetNumberOfPoints()));
  decimation->VolumePreservationOn();
  decimation->Update();
  return decimation->GetOutput();
}

vtkSmartPointer<vtkPolyData> MakeEllipsoidSoup(int limbs, int vertices)
{
  // Each part a UV sphere of about vertices / (limbs + 1) points: theta = 2 phi resolution.
  const int perPart = vertices / (limbs + 1);
  const int phi = static_cast<int>(std::sqrt(perPart / 2.0));
  vtkNew<vtkAppendPolyData> append;
  for (int part = 0; part <= limbs; ++part)
  {
    vtkNew<vtkSphereSource> sphere;
    sphere->SetThetaResolution(2 * phi);
    sphere->SetPhiResolution(phi);
    sphere->SetRadius(1.0);
    vtkNew<vtkTransform> transform;
    if (part > 0)
    {
      // Limbs spread round the equator, alternately tilted up and down, sunk 0.3 into the body.
      const double angle = 360.0 * (part - 1) / limbs;
      transform->RotateY(angle);
      transform->RotateZ(part % 2 ? 20.0 : -20.0);
      transform->Translate(2.2, 0.0, 0.0);
      transform->Scale(1.5, 0.3, 0.3);
    }
    vtkNew<vtkTransformPolyDataFilter> placed;
    placed->SetInputConnection(sphere->GetOutputPort());
    placed->SetTransform(transform);
    append->AddInputConnection(placed->GetOutputPort());
  }
  append->Update();
  return append->GetOutput();
}

} // namespace synthetic
} // namespace meshskeleton
