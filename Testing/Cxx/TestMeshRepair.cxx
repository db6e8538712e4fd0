// SPDX-License-Identifier: BSD-3-Clause
// The preparation's repair stage through vtkMeshSkeleton, on generated meshes (RepairShapes.h):
// soups of 8-vertex boxes are wrapped into one tree per touching group with one end per limb,
// also an insect whose legs and antennae are one or two voxels thick;
// holes cut into a closed shape are filled and give its ends and skeleton; a low-poly shape is
// refined and gives one end per limb; an open box is closed by a flat lid, a sheet left open; a
// sphere whose holes touch at a vertex is closed at any scale and gives one node; a closed, fine
// mesh is left as it is (a check, no remesh); the segmentation lands on the input's own points and
// cells.
#include "ArticulatedShapes.h"
#include "MeshSkeletonTestUtilities.h"
#include "RepairShapes.h"
#include "SkeletonMetrics.h"
#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkMath.h"
#include "vtkMeshPreparation.h"
#include "vtkMeshSkeleton.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkStringArray.h"
#include "vtkTransform.h"
#include "vtkTransformPolyDataFilter.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

namespace
{

using meshskeleton::testing::Checker;
using meshskeleton::testing::CountPointsWithValue;
namespace synthetic = meshskeleton::synthetic;

struct Run
{
  vtkSmartPointer<vtkMeshSkeleton> Filter;
  std::string Repair;
  double FilledHoles = 0.0;
  double OpenLoops = 0.0;
  int Ends = 0;
};

Run Skeletonize(vtkPolyData* mesh, int repair = vtkMeshPreparation::REPAIR_AUTO)
{
  Run run;
  run.Filter = vtkSmartPointer<vtkMeshSkeleton>::New();
  run.Filter->SetInputData(mesh);
  run.Filter->SetRepair(repair);
  run.Filter->Update();
  vtkPolyData* skeleton = run.Filter->GetOutput(0);
  vtkFieldData* fieldData = skeleton->GetFieldData();
  if (auto* description = vtkStringArray::SafeDownCast(fieldData->GetAbstractArray("Repair")))
  {
    run.Repair = description->GetValue(0);
  }
  if (vtkDataArray* filled = fieldData->GetArray("NumberOfFilledHoles"))
  {
    run.FilledHoles = filled->GetTuple1(0);
  }
  if (vtkDataArray* open = fieldData->GetArray("NumberOfOpenBoundaryLoops"))
  {
    run.OpenLoops = open->GetTuple1(0);
  }
  run.Ends = CountPointsWithValue(skeleton, "NodeType", 1);
  return run;
}

/// A unit box of 8 vertices whose top face is missing (`withWalls`), or that top face alone, a
/// flat sheet.
vtkSmartPointer<vtkPolyData> MakeOpenBox(bool withWalls)
{
  vtkNew<vtkPoints> points;
  for (int k = 0; k < 8; ++k)
  {
    points->InsertNextPoint(k & 1, (k >> 1) & 1, (k >> 2) & 1);
  }
  // Outward-wound faces; the top (z = 1) is 4 5 7 6.
  const std::vector<std::array<vtkIdType, 3>> walls{ { 0, 2, 3 }, { 0, 3, 1 }, { 0, 1, 5 },
    { 0, 5, 4 }, { 1, 3, 7 }, { 1, 7, 5 }, { 3, 2, 6 }, { 3, 6, 7 }, { 2, 0, 4 }, { 2, 4, 6 } };
  const std::vector<std::array<vtkIdType, 3>> top{ { 4, 5, 7 }, { 4, 7, 6 } };
  vtkNew<vtkCellArray> triangles;
  for (const auto& triangle : withWalls ? walls : top)
  {
    triangles->InsertNextCell(3, triangle.data());
  }
  auto box = vtkSmartPointer<vtkPolyData>::New();
  box->SetPoints(points);
  box->SetPolys(triangles);
  return box;
}

double Diagonal(vtkPolyData* mesh)
{
  double b[6];
  mesh->GetBounds(b);
  return std::sqrt(
    (b[1] - b[0]) * (b[1] - b[0]) + (b[3] - b[2]) * (b[3] - b[2]) + (b[5] - b[4]) * (b[5] - b[4]));
}

/// Mean distance from each point of `a` to the nearest of `b`.
double MeanNearest(vtkPolyData* a, vtkPolyData* b, int nodeType = -1)
{
  vtkDataArray* typesA = a->GetPointData()->GetArray("NodeType");
  vtkDataArray* typesB = b->GetPointData()->GetArray("NodeType");
  double sum = 0.0;
  int count = 0;
  for (vtkIdType i = 0; i < a->GetNumberOfPoints(); ++i)
  {
    if (nodeType >= 0 && typesA->GetTuple1(i) != nodeType)
    {
      continue;
    }
    double p[3];
    a->GetPoint(i, p);
    double best = std::numeric_limits<double>::infinity();
    for (vtkIdType j = 0; j < b->GetNumberOfPoints(); ++j)
    {
      if (nodeType >= 0 && typesB->GetTuple1(j) != nodeType)
      {
        continue;
      }
      double q[3];
      b->GetPoint(j, q);
      best = std::min(best, std::sqrt(vtkMath::Distance2BetweenPoints(p, q)));
    }
    sum += best;
    ++count;
  }
  return count > 0 ? sum / count : std::numeric_limits<double>::infinity();
}

/// Largest distance from an end of `a` to the nearest end of `b`.
double WorstEndDistance(vtkPolyData* a, vtkPolyData* b)
{
  vtkDataArray* typesA = a->GetPointData()->GetArray("NodeType");
  vtkDataArray* typesB = b->GetPointData()->GetArray("NodeType");
  double worst = 0.0;
  for (vtkIdType i = 0; i < a->GetNumberOfPoints(); ++i)
  {
    if (typesA->GetTuple1(i) != 1)
    {
      continue;
    }
    double p[3], best = std::numeric_limits<double>::infinity();
    a->GetPoint(i, p);
    for (vtkIdType j = 0; j < b->GetNumberOfPoints(); ++j)
    {
      if (typesB->GetTuple1(j) == 1)
      {
        double q[3];
        b->GetPoint(j, q);
        best = std::min(best, std::sqrt(vtkMath::Distance2BetweenPoints(p, q)));
      }
    }
    worst = std::max(worst, best);
  }
  return worst;
}

/// The segmented output is the input mesh: its points and cells, each with a segment.
void CheckOnInput(
  Checker& check, const std::string& name, vtkMeshSkeleton* filter, vtkPolyData* input)
{
  vtkPolyData* segmented = filter->GetOutput(1);
  check.Equal(name + ": segmentation on the input's points", segmented->GetNumberOfPoints(),
    input->GetNumberOfPoints());
  check.Equal(name + ": and cells", segmented->GetNumberOfCells(), input->GetNumberOfCells());
  vtkDataArray* points = segmented->GetPointData()->GetArray("SegmentId");
  vtkDataArray* cells = segmented->GetCellData()->GetArray("SegmentId");
  if (check.True(name + ": SegmentId arrays", points && cells))
  {
    double lowest = 0.0;
    for (vtkIdType i = 0; i < points->GetNumberOfTuples(); ++i)
    {
      lowest = std::min(lowest, points->GetTuple1(i));
    }
    check.True(name + ": every point in a segment", lowest >= 0.0);
  }
}

/// A soup of `boxes` with thin limbs whose tips are `tips`, skeletonized with Auto: wrapped into
/// one tree with exactly one end near each tip and `ends` ends in all (-1: not counted), inside
/// the wrap and near the union of the boxes.
void CheckThinLimbs(Checker& check, const std::string& shape, vtkPolyData* soup,
  const std::vector<Eigen::AlignedBox3d>& boxes, const std::vector<Eigen::Vector3d>& tips, int ends)
{
  const double diagonal = Diagonal(soup);
  const Run run = Skeletonize(soup);
  const std::string name = shape + ", Auto";
  check.True(name + ": wrapped", run.Repair == "wrap", run.Repair);
  check.Equal(name + ": one tree", run.Filter->GetNumberOfSkeletonComponents(), 1);
  if (ends >= 0)
  {
    check.Equal(name + ": one end per limb", run.Ends, ends);
  }
  vtkPolyData* skeleton = run.Filter->GetOutput(0);
  vtkDataArray* types = skeleton->GetPointData()->GetArray("NodeType");
  auto point = [&](vtkIdType i)
  {
    double p[3];
    skeleton->GetPoint(i, p);
    return Eigen::Vector3d(p[0], p[1], p[2]);
  };
  // Each tip has its own end, within 2% of the diagonal (the wrap rounds a thin box's tip over a
  // voxel, 0.7% of the diagonal, and the end lies a ring or two inside).
  int tipsWithOneEnd = 0;
  for (const Eigen::Vector3d& tip : tips)
  {
    int near = 0;
    for (vtkIdType i = 0; i < skeleton->GetNumberOfPoints(); ++i)
    {
      near += types->GetTuple1(i) == 1 && (point(i) - tip).norm() <= 0.02 * diagonal ? 1 : 0;
    }
    tipsWithOneEnd += near == 1 ? 1 : 0;
  }
  check.Equal(name + ": one end at each limb's tip", tipsWithOneEnd, static_cast<int>(tips.size()));
  check.Measured(name + ": inside the wrap", run.Filter->GetInsideFraction() >= 0.98,
    run.Filter->GetInsideFraction(), 0.98);
  // Within 1.5% of the diagonal of a box: the wrap grows a limb thinner than a voxel by a voxel
  // (0.7% of the diagonal) on each side, and its contour lies up to half a voxel further out, so
  // a skeleton centered in the wrap's limb cannot be placed more finely than that.
  int inside = 0;
  for (vtkIdType i = 0; i < skeleton->GetNumberOfPoints(); ++i)
  {
    inside += std::any_of(boxes.begin(), boxes.end(),
                [&](const Eigen::AlignedBox3d& box)
                { return box.exteriorDistance(point(i)) <= 0.015 * diagonal; })
      ? 1
      : 0;
  }
  const double insideUnion =
    static_cast<double>(inside) / std::max<vtkIdType>(1, skeleton->GetNumberOfPoints());
  check.Measured(name + ": within 1.5% of the diagonal of the union of the boxes",
    insideUnion >= 0.98, insideUnion, 0.98);
  CheckOnInput(check, name, run.Filter, soup);
}

} // namespace

int TestMeshRepair(int, char*[])
{
  Checker check("TestMeshRepair");

  // The box-built animal: 11 boxes that overlap or touch, each under MinimumComponentVertices.
  {
    vtkSmartPointer<vtkPolyData> animal = synthetic::MakeBoxAnimal();
    const Run off = Skeletonize(animal, vtkMeshPreparation::REPAIR_OFF);
    check.Equal("box animal, Off: no part big enough, no skeleton",
      off.Filter->GetNumberOfSkeletonComponents(), 0);
    for (const int mode : { vtkMeshPreparation::REPAIR_AUTO, vtkMeshPreparation::REPAIR_WRAP })
    {
      const std::string name = std::string("box animal, ") + (mode == 3 ? "Auto" : "Wrap");
      const Run run = Skeletonize(animal, mode);
      check.True(name + ": wrapped", run.Repair == "wrap", run.Repair);
      check.Equal(name + ": one tree", run.Filter->GetNumberOfSkeletonComponents(), 1);
      check.Equal(name + ": one end per limb", run.Ends, synthetic::BoxAnimalLimbs);
      check.Measured(name + ": inside the union", run.Filter->GetInsideFraction() >= 0.98,
        run.Filter->GetInsideFraction(), 0.98);
      CheckOnInput(check, name, run.Filter, animal);
    }
  }
  // Two animals apart: one tree each.
  {
    vtkSmartPointer<vtkPolyData> herd = synthetic::MakeBoxAnimal(2);
    const Run run = Skeletonize(herd);
    check.Equal("two box animals: one tree each", run.Filter->GetNumberOfSkeletonComponents(), 2);
    check.Equal("two box animals: one end per limb", run.Ends, 2 * synthetic::BoxAnimalLimbs);
  }

  // Soups with legs and antennae of boxes 1-1.5% of the diagonal thick beside a big body: the
  // insect (one to two voxels thick on the wrap's grid) and the ant (under one voxel on the
  // grid its gaster alone would set). The wrap must keep each limb thick enough for its end, and
  // the skeleton stay in the union of the boxes. The ant's gaster, a box far bigger than the
  // rest, may or may not give an end of its own: only its thin limbs' ends are counted.
  CheckThinLimbs(check, "box insect", synthetic::MakeBoxInsect(), synthetic::BoxInsectParts(),
    synthetic::BoxInsectTips(), synthetic::BoxInsectLimbs);
  CheckThinLimbs(check, "box ant", synthetic::MakeBoxAnt(), synthetic::BoxAntParts(),
    synthetic::BoxAntTips(), -1);

  const synthetic::ArticulatedShape star = synthetic::MakeArticulatedShape(
    synthetic::MakeStarParameters(5, synthetic::LimbPose::Straight, 0.0, 4000));
  if (!check.True("star generated", star.Success, star.Error))
  {
    return check.Result();
  }
  const Run closed = Skeletonize(star.PolyData);
  check.True("closed star: nothing to repair", closed.Repair == "none", closed.Repair);
  check.Equal("closed star: five ends", closed.Ends, 5);
  {
    // Auto on a closed, fine mesh is a check: the same skeleton as without repair.
    const Run off = Skeletonize(star.PolyData, vtkMeshPreparation::REPAIR_OFF);
    check.Equal("closed star: Auto and Off, same skeleton points",
      closed.Filter->GetOutput(0)->GetNumberOfPoints(),
      off.Filter->GetOutput(0)->GetNumberOfPoints());
    check.True("closed star: Auto and Off, same skeleton",
      MeanNearest(closed.Filter->GetOutput(0), off.Filter->GetOutput(0)) == 0.0);
    check.Equal("closed star: segmentation on the prepared mesh itself",
      closed.Filter->GetOutput(1)->GetNumberOfPoints(), star.PolyData->GetNumberOfPoints());
  }

  // Holes at the limb tips and on the body (some 6% of the area).
  {
    vtkSmartPointer<vtkPolyData> holed = synthetic::CutHoles(
      star.PolyData, synthetic::StarHoleCenters(star), synthetic::StarHoleRadius);
    const double diagonal = Diagonal(star.PolyData);
    for (const int mode :
      { vtkMeshPreparation::REPAIR_AUTO, vtkMeshPreparation::REPAIR_FILL_HOLES })
    {
      const std::string name = std::string("holed star, ") + (mode == 3 ? "Auto" : "FillHoles");
      const Run run = Skeletonize(holed, mode);
      check.True(name + ": filled", run.Repair == "fill-holes", run.Repair);
      check.Equal(name + ": six holes filled", run.FilledHoles, 6.0);
      check.Equal(name + ": none left open", run.OpenLoops, 0.0);
      check.Equal(name + ": the closed star's ends", run.Ends, closed.Ends);
      // An end cannot be surer than the surface cut away round it: within a hole's radius.
      const double ends = WorstEndDistance(run.Filter->GetOutput(0), closed.Filter->GetOutput(0));
      check.Measured(name + ": ends where the closed star's are (fraction of the diagonal)",
        ends <= synthetic::StarHoleRadius, ends / diagonal, synthetic::StarHoleRadius / diagonal);
      const double chamfer = 0.5 *
        (MeanNearest(run.Filter->GetOutput(0), closed.Filter->GetOutput(0)) +
          MeanNearest(closed.Filter->GetOutput(0), run.Filter->GetOutput(0)));
      check.Measured(name + ": skeleton chamfer to the closed star's (fraction of the diagonal)",
        chamfer <= 0.01 * diagonal, chamfer / diagonal, 0.01);
      CheckOnInput(check, name, run.Filter, holed);
    }
  }

  // A coarse sphere whose holes touch at a vertex, their rims as long as the mesh's longest
  // edges: filled at every scale (a rim edge split by the patch refinement would leave a
  // T-junction open), and, closed, a sphere: one node at its center.
  {
    vtkSmartPointer<vtkPolyData> pinched = synthetic::MakePinchedHolesSphere();
    int open = 0;
    constexpr int Scales = 40;
    for (int k = 0; k < Scales; ++k)
    {
      vtkNew<vtkTransform> scaling;
      const double scale = 1.0 + 0.037 * k;
      scaling->Scale(scale, scale, scale);
      vtkNew<vtkTransformPolyDataFilter> scaled;
      scaled->SetInputData(pinched);
      scaled->SetTransform(scaling);
      vtkNew<vtkMeshPreparation> preparation;
      preparation->SetInputConnection(scaled->GetOutputPort());
      preparation->SetRepair(vtkMeshPreparation::REPAIR_FILL_HOLES);
      preparation->Update();
      open += preparation->GetNumberOfOpenBoundaryLoops() > 0 ? 1 : 0;
    }
    check.Equal("pinched holes: closed at every scale (scales left open)", open, 0);
    const Run run = Skeletonize(pinched);
    check.True(
      "pinched holes, Auto: filled and refined", run.Repair == "fill-holes+refine", run.Repair);
    check.Equal("pinched holes, Auto: none left open", run.OpenLoops, 0.0);
    vtkPolyData* skeleton = run.Filter->GetOutput(0);
    check.Equal("pinched holes, Auto: one node", skeleton->GetNumberOfPoints(), 1);
    double bounds[6], center[3] = { 0.0, 0.0, 0.0 };
    pinched->GetBounds(bounds);
    for (int axis = 0; axis < 3; ++axis)
    {
      center[axis] = 0.5 * (bounds[2 * axis] + bounds[2 * axis + 1]);
    }
    if (skeleton->GetNumberOfPoints() == 1)
    {
      const double offset =
        std::sqrt(vtkMath::Distance2BetweenPoints(skeleton->GetPoint(0), center));
      // Within a tenth of the radius (the holes and the fill shift the centroid a little).
      const double radius = 0.5 * (bounds[1] - bounds[0]);
      check.Measured("pinched holes, Auto: the node at the center (fraction of the radius)",
        offset <= 0.1 * radius, offset / radius, 0.1);
    }
    CheckOnInput(check, "pinched holes", run.Filter, pinched);
  }

  // A box with a missing face: its rim spans the part, but it is planar and the box lies on one
  // side of it, so it is a cut, closed by a flat lid (no dome above z = 1), and the closed box is
  // refined and skeletonized. The face alone is a sheet, whose rim lies in its own plane: left.
  {
    vtkSmartPointer<vtkPolyData> box = MakeOpenBox(true);
    vtkNew<vtkMeshPreparation> preparation;
    preparation->SetInputData(box);
    preparation->SetRepair(vtkMeshPreparation::REPAIR_AUTO);
    preparation->Update();
    check.True("open box, Auto: filled and refined",
      std::string(preparation->GetRepairDescription()) == "fill-holes+refine",
      preparation->GetRepairDescription());
    check.Equal("open box, Auto: none left open", preparation->GetNumberOfOpenBoundaryLoops(), 0);
    double bounds[6];
    preparation->GetOutput()->GetBounds(bounds);
    check.Measured("open box, Auto: a flat lid (height above the rim)", bounds[5] <= 1.0 + 1e-9,
      bounds[5] - 1.0, 1e-9);
    const Run run = Skeletonize(box);
    check.True("open box, Auto: a skeleton",
      run.Filter->GetNumberOfSkeletonComponents() == 1 && run.Ends >= 2, std::to_string(run.Ends));
    check.Measured("open box, Auto: inside the box", run.Filter->GetInsideFraction() >= 0.98,
      run.Filter->GetInsideFraction(), 0.98);
    vtkNew<vtkMeshPreparation> sheet;
    sheet->SetInputData(MakeOpenBox(false));
    sheet->SetRepair(vtkMeshPreparation::REPAIR_AUTO);
    sheet->Update();
    check.Equal("flat sheet, Auto: its rim left open", sheet->GetNumberOfOpenBoundaryLoops(), 1);
  }

  // Low-poly: the star decimated to 100-200 vertices.
  for (const int vertices : { 100, 150, 200 })
  {
    vtkSmartPointer<vtkPolyData> lowPoly = synthetic::DecimateTo(star.PolyData, vertices);
    const std::string name =
      "star of " + std::to_string(lowPoly->GetNumberOfPoints()) + " vertices";
    const Run run = Skeletonize(lowPoly);
    check.True(name + ": refined", run.Repair == "refine", run.Repair);
    check.Equal(name + ": one end per limb", run.Ends, 5);
    CheckOnInput(check, name, run.Filter, lowPoly);
  }
  return check.Result();
}
