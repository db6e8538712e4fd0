// SPDX-License-Identifier: BSD-3-Clause
// vtkMeshSkeleton on synthetic articulated shapes with known axes: one end per limb, one tree
// (connected, no cycle) for a genus-0 mesh, the skeleton inside the mesh, and close to the true
// axes; and the same topology and branch lengths for two poses of one shape. Every shape runs
// twice, the second time with the boundary refinement (RefineBoundaries), which must keep one
// feature point and one branch per limb and the same skeleton figures, except that the round body's
// core curve may gain two ends.
#include "ArticulatedShapes.h"
#include "GeodesicSolver.h"
#include "HeatGeodesics.h"
#include "MeshSkeletonTestUtilities.h"
#include "SkeletonMetrics.h"
#include "vtkAppendPolyData.h"
#include "vtkCallbackCommand.h"
#include "vtkCellArray.h"
#include "vtkDataArray.h"
#include "vtkErrorMessageObserver.h"
#include "vtkMath.h"
#include "vtkMeshPreparation.h"
#include "vtkMeshSkeleton.h"
#include "vtkNew.h"
#include "vtkNodeRingSkeleton.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkProminentSegmentation.h"
#include "vtkSphereSource.h"

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <limits>
#include <numeric>
#include <string>
#include <vector>

using meshskeleton::synthetic::LimbPose;

int TestMeshSkeleton(int, char*[])
{
  meshskeleton::testing::Checker check("TestMeshSkeleton");
  // The targets for a genus-0 articulated shape.
  auto checkSkeleton = [&check](const std::string& name,
                         const meshskeleton::testing::SkeletonFigures& figures, int limbs)
  {
    check.Equal(name + ": one end per limb", figures.Ends, limbs);
    check.Equal(name + ": one connected skeleton", figures.Components, 1);
    check.Equal(name + ": no cycle", figures.Cycles, 0);
    check.True(name + ": at least 98% of the skeleton inside", figures.Inside >= 0.98,
      std::to_string(figures.Inside));
    check.True(name + ": mean distance to the true axes at most 1.5% of the diagonal",
      figures.MeanSymmetricDistance <= 0.015, std::to_string(figures.MeanSymmetricDistance));
  };
  const struct
  {
    int Limbs;
    LimbPose Pose;
    double Angle;
    int Vertices;
    double Noise;
    const char* Name;
  } cases[] = {
    { 3, LimbPose::Straight, 0.0, 3000, 0.0, "3 straight limbs" },
    { 5, LimbPose::Joint, 60.0, 4000, 0.0, "5 limbs bent 60 degrees" },
    { 8, LimbPose::Straight, 0.0, 6000, 0.3, "8 straight limbs, noisy" },
    { 4, LimbPose::Arc, 90.0, 5000, 0.0, "4 arced limbs" },
    // Folded back past the elbow: the rings must follow the limb round the bend.
    { 3, LimbPose::Joint, 120.0, 4000, 0.0, "3 limbs folded 120 degrees" },
  };
  for (const auto& shapeCase : cases)
  {
    const auto shape =
      meshskeleton::synthetic::MakeArticulatedShape(meshskeleton::synthetic::MakeStarParameters(
        shapeCase.Limbs, shapeCase.Pose, shapeCase.Angle, shapeCase.Vertices, shapeCase.Noise));
    if (!check.True(std::string(shapeCase.Name) + ": shape generated", shape.Success, shape.Error))
    {
      continue;
    }
    for (const bool refine : { false, true })
    {
      vtkNew<vtkMeshSkeleton> filter;
      filter->SetInputData(shape.PolyData);
      filter->SetRefineBoundaries(refine);
      filter->Update();
      const meshskeleton::testing::SkeletonFigures figures =
        meshskeleton::testing::MeasureSkeleton(filter, shape);
      const std::string name = std::string(shapeCase.Name) + (refine ? ", refined boundaries" : "");
      if (refine)
      {
        std::cout << name << ": " << filter->GetNumberOfRefinedBranches() << " rings refined, "
                  << filter->GetNumberOfRejectedRefinements() << " kept\n";
        check.Equal(name + ": one branch per limb", filter->GetNumberOfBranches(), shapeCase.Limbs);
      }
      std::cout << name << ": " << figures.FeaturePoints << " feature points, " << figures.Ends
                << " ends, " << figures.Junctions << " junctions, " << figures.Components
                << " component(s), " << figures.Cycles << " cycle(s), inside " << figures.Inside
                << ", mean distance to the axes " << figures.MeanSymmetricDistance
                << " of the diagonal\n";
      check.Equal(name + ": one feature point per limb", figures.FeaturePoints, shapeCase.Limbs);
      // With refinement too: the smaller core of a round body can turn its principal curve, and
      // the free ends that gave are pruned as spurs (SkeletonTree.h, step 3).
      checkSkeleton(name, figures, shapeCase.Limbs);
    }
  }
  // The large-mesh path (Dijkstra rows, fast-marching rings), forced on a small shape.
  {
    const auto shape = meshskeleton::synthetic::MakeArticulatedShape(
      meshskeleton::synthetic::MakeStarParameters(5, LimbPose::Joint, 60.0, 4000, 0.0));
    vtkNew<vtkMeshSkeleton> filter;
    filter->SetInputData(shape.PolyData);
    filter->SetHeatMaximumVertices(1000);
    filter->Update();
    const meshskeleton::testing::SkeletonFigures figures =
      meshskeleton::testing::MeasureSkeleton(filter, shape);
    const std::string name = "5 limbs, large-mesh geodesics";
    std::cout << name << ": " << figures.Ends << " ends, inside " << figures.Inside
              << ", mean distance to the axes " << figures.MeanSymmetricDistance << "\n";
    checkSkeleton(name, figures, 5);
  }
  // A decimated quadruped: its trunk is long thin triangles (edges up to 40 mean lengths), which
  // the heat method cannot cross without splitting them (HeatGeodesics.h).
  {
    auto parameters =
      meshskeleton::synthetic::MakeQuadrupedParameters(LimbPose::Joint, 60.0, 6000, 0.0);
    parameters.OversamplingFactor = 2.0;
    const auto shape = meshskeleton::synthetic::MakeArticulatedShape(parameters);
    const meshskeleton::TriangleMesh mesh = meshskeleton::synthetic::ToTriangleMesh(shape.PolyData);
    meshskeleton::GeodesicSolverParameters unsplit;
    unsplit.HeatLongEdgeFactor = 0.0;
    const double before = meshskeleton::CheckHeatAccuracy(
      meshskeleton::HeatGeodesicSolver(mesh, unsplit), mesh, 0, 0.05)
                            .Deviation;
    const double after =
      meshskeleton::CheckHeatAccuracy(meshskeleton::HeatGeodesicSolver(mesh), mesh, 0, 0.05)
        .Deviation;
    std::cout << "decimated quadruped: heat deviates " << before << " from fast marching, " << after
              << " with its long edges split\n";
    check.True("decimated quadruped: splitting brings heat within 5% of fast marching",
      after < 0.05 && before > 1.5 * after,
      std::to_string(before) + " -> " + std::to_string(after));
    vtkNew<vtkMeshSkeleton> filter;
    filter->SetInputData(shape.PolyData);
    filter->Update();
    const meshskeleton::testing::SkeletonFigures figures =
      meshskeleton::testing::MeasureSkeleton(filter, shape);
    std::cout << "decimated quadruped: " << figures.Ends << " ends, inside " << figures.Inside
              << ", mean distance to the axes " << figures.MeanSymmetricDistance << "\n";
    checkSkeleton("decimated quadruped", figures, 6);
  }
  // Pose invariance: one mesh skinned into two poses (same vertex order) gives the same ends and
  // junctions, and every branch (matched by feature vertex) keeps its length within 10%.
  const struct
  {
    int Limbs;
    LimbPose Pose;
    double AngleA, AngleB;
    const char* Name;
  } poseCases[] = {
    { 3, LimbPose::Joint, 0.0, 90.0, "3 limbs straight and bent 90 degrees" },
    { 4, LimbPose::Arc, 30.0, 90.0, "4 limbs arced 30 and 90 degrees" },
  };
  for (const auto& poseCase : poseCases)
  {
    const std::string name = poseCase.Name;
    const auto pair =
      meshskeleton::synthetic::MakePosePair(meshskeleton::synthetic::MakeStarParameters(
                                              poseCase.Limbs, poseCase.Pose, poseCase.AngleA, 4000),
        meshskeleton::synthetic::MakeStarParameters(
          poseCase.Limbs, poseCase.Pose, poseCase.AngleB, 4000));
    if (!check.True(name + ": pose pair generated", pair.Success, pair.Error))
    {
      continue;
    }
    meshskeleton::testing::SkeletonFigures figures[2];
    for (int pose = 0; pose < 2; ++pose)
    {
      vtkNew<vtkMeshSkeleton> filter;
      filter->SetInputData(pose == 0 ? pair.PoseA.PolyData : pair.PoseB.PolyData);
      filter->Update();
      figures[pose] =
        meshskeleton::testing::MeasureSkeleton(filter, pose == 0 ? pair.PoseA : pair.PoseB);
    }
    const meshskeleton::testing::PoseComparison comparison =
      meshskeleton::testing::ComparePoses(figures[0], figures[1], pair.PoseA);
    std::cout << name << ": ends " << figures[0].Ends << "/" << figures[1].Ends << ", junctions "
              << figures[0].Junctions << "/" << figures[1].Junctions << ", "
              << comparison.MatchedBranches << " of " << comparison.Branches
              << " branches matched, worst length deviation " << comparison.WorstLengthDeviation
              << "\n";
    check.True(name + ": same ends", comparison.SameEnds);
    check.True(name + ": same junctions", comparison.SameJunctions);
    check.Equal(name + ": every branch matched", comparison.MatchedBranches, poseCase.Limbs);
    check.True(name + ": branch lengths within 10%", comparison.WorstLengthDeviation <= 0.1,
      std::to_string(comparison.WorstLengthDeviation));
  }
  // A round core is its center; RoundCoreAxisRatio 1 fits a curve through it all the same.
  {
    const auto shape = meshskeleton::synthetic::MakeArticulatedShape(
      meshskeleton::synthetic::MakeStarParameters(5, LimbPose::Joint, 60.0, 4000, 0.0));
    int corePoints[2] = { 0, 0 };
    for (int variant = 0; variant < 2; ++variant)
    {
      vtkNew<vtkMeshSkeleton> filter;
      filter->SetInputData(shape.PolyData);
      if (variant == 1)
      {
        filter->SetRoundCoreAxisRatio(1.0);
      }
      filter->Update();
      corePoints[variant] =
        meshskeleton::testing::CountPointsWithValue(filter->GetOutput(0), "SegmentId", 0);
    }
    std::cout << "round core: " << corePoints[0] << " core point(s) by default, " << corePoints[1]
              << " with RoundCoreAxisRatio 1\n";
    check.Equal("a spherical body's core is one point", corePoints[0], 1);
    check.True("RoundCoreAxisRatio 1 gives the sphere a core curve", corePoints[1] > 1,
      std::to_string(corePoints[1]));
  }
  // A sphere has no branch: its skeleton is its center, a single point, which is inside (the
  // length-weighted inside fraction of a skeleton without length used to read 0).
  {
    vtkNew<vtkSphereSource> sphere;
    sphere->SetThetaResolution(40);
    sphere->SetPhiResolution(20);
    vtkNew<vtkMeshSkeleton> filter;
    filter->SetInputConnection(sphere->GetOutputPort());
    filter->Update();
    vtkPolyData* skeleton = filter->GetOutput(0);
    std::cout << "sphere: " << filter->GetNumberOfBranches() << " branches, "
              << skeleton->GetNumberOfPoints() << " skeleton point(s), inside fraction "
              << filter->GetInsideFraction() << "\n";
    check.Equal(
      "a sphere's skeleton is one point", skeleton->GetNumberOfPoints(), static_cast<vtkIdType>(1));
    check.True("a sphere's center counts as inside", filter->GetInsideFraction() == 1.0,
      std::to_string(filter->GetInsideFraction()));
  }
  // The stages one by one give the composite's skeleton: vtkProminentSegmentation leaves S_MDS
  // (EmbeddedCoordinates), on which vtkNodeRingSkeleton cuts the core's central rings, as
  // vtkMeshSkeleton does. The quadruped's core is elongated, so the embedding matters there.
  {
    const std::string name = "quadruped by stages";
    const auto shape = meshskeleton::synthetic::MakeArticulatedShape(
      meshskeleton::synthetic::MakeQuadrupedParameters(LimbPose::Joint, 60.0, 6000));
    if (check.True(name + ": shape generated", shape.Success, shape.Error))
    {
      vtkNew<vtkMeshSkeleton> composite;
      composite->SetInputData(shape.PolyData);
      composite->Update();
      vtkNew<vtkProminentSegmentation> segmentation;
      segmentation->SetInputData(shape.PolyData);
      vtkNew<vtkNodeRingSkeleton> stages;
      stages->SetInputConnection(segmentation->GetOutputPort());
      stages->Update();
      check.True(name + ": the segmentation carries EmbeddedCoordinates",
        segmentation->GetOutput()->GetPointData()->GetArray("EmbeddedCoordinates") != nullptr);
      // The largest distance between the same points of two skeletons; 1e300 when their
      // numbers of points differ.
      auto largestDifference = [](vtkPolyData* a, vtkPolyData* b)
      {
        double largest = a->GetNumberOfPoints() == b->GetNumberOfPoints() ? 0.0 : 1e300;
        for (vtkIdType i = 0; largest < 1e300 && i < a->GetNumberOfPoints(); ++i)
        {
          double p[3], q[3];
          a->GetPoint(i, p);
          b->GetPoint(i, q);
          largest = std::max(largest, std::sqrt(vtkMath::Distance2BetweenPoints(p, q)));
        }
        return largest;
      };
      vtkPolyData* a = composite->GetOutput(0);
      vtkPolyData* b = stages->GetOutput();
      const double largest = largestDifference(a, b);
      std::cout << name << ": " << a->GetNumberOfPoints() << " and " << b->GetNumberOfPoints()
                << " skeleton points, largest difference " << largest << "\n";
      check.True(name + ": the same skeleton as vtkMeshSkeleton",
        largest <= 1e-9 * shape.PolyData->GetLength(), std::to_string(largest));
      // The preparation given on port 1 (as mesh-skeleton gives its own) is not done again, and
      // the skeleton and the segmented mesh are those of the filter's own preparation.
      vtkNew<vtkMeshPreparation> preparation;
      preparation->SetInputData(shape.PolyData);
      preparation->SetRepair(composite->GetRepair());
      vtkNew<vtkMeshSkeleton> givenPreparation;
      givenPreparation->SetInputData(0, shape.PolyData);
      givenPreparation->SetInputConnection(1, preparation->GetOutputPort());
      givenPreparation->Update();
      const double givenDifference = largestDifference(a, givenPreparation->GetOutput(0));
      check.True(name + ": a given preparation gives the same skeleton", givenDifference == 0.0,
        std::to_string(givenDifference));
      check.Equal(name + ": a given preparation gives the same segmented mesh",
        givenPreparation->GetOutput(1)->GetNumberOfPoints(),
        composite->GetOutput(1)->GetNumberOfPoints());
      // Without the embedding the rings are cut in the mesh's coordinates, as the paper does.
      vtkNew<vtkPolyData> plain;
      plain->ShallowCopy(segmentation->GetOutput());
      plain->GetPointData()->RemoveArray("EmbeddedCoordinates");
      vtkNew<vtkNodeRingSkeleton> fallback;
      fallback->SetInputData(plain);
      fallback->Update();
      const int fallbackEnds =
        meshskeleton::testing::CountPointsWithValue(fallback->GetOutput(), "NodeType", 1);
      check.Equal(name + ": without the embedding, one end per limb too", fallbackEnds, 6);
    }
  }
  // Separate shapes, skeletonized concurrently, give each the skeleton it has alone, point for
  // point; the trees come in component order, each with one end per limb.
  {
    const int limbs[] = { 3, 6, 5 };
    vtkNew<vtkAppendPolyData> together;
    std::vector<vtkSmartPointer<vtkPolyData>> alone;
    double offset = 0.0;
    for (const int count : limbs)
    {
      const auto shape = meshskeleton::synthetic::MakeArticulatedShape(count == 6
          ? meshskeleton::synthetic::MakeQuadrupedParameters(LimbPose::Joint, 30.0, 5000)
          : meshskeleton::synthetic::MakeStarParameters(count, LimbPose::Joint, 45.0, 3000));
      if (!check.True("separate shapes: shape generated", shape.Success, shape.Error))
      {
        return check.Result();
      }
      // Side by side along x, a diagonal apart.
      double bounds[6];
      shape.PolyData->GetBounds(bounds);
      auto moved = vtkSmartPointer<vtkPolyData>::New();
      moved->DeepCopy(shape.PolyData);
      for (vtkIdType i = 0; i < moved->GetNumberOfPoints(); ++i)
      {
        double point[3];
        moved->GetPoint(i, point);
        point[0] += offset - bounds[0];
        moved->GetPoints()->SetPoint(i, point);
      }
      offset += bounds[1] - bounds[0] + shape.PolyData->GetLength();
      together->AddInputData(moved);
      alone.push_back(moved);
    }
    vtkNew<vtkMeshSkeleton> all;
    all->SetInputConnection(together->GetOutputPort());
    all->Update();
    vtkPolyData* trees = all->GetOutput(0);
    vtkDataArray* componentIds = trees->GetPointData()->GetArray("ComponentId");
    check.Equal("separate shapes: one tree each", all->GetNumberOfSkeletonComponents(), 3);
    for (int component = 0; componentIds && component < 3; ++component)
    {
      const std::string name = "separate shapes, component " + std::to_string(component);
      vtkNew<vtkMeshSkeleton> one;
      one->SetInputData(alone[component]);
      one->Update();
      vtkPolyData* lone = one->GetOutput(0);
      vtkIdType matched = 0, different = 0;
      for (vtkIdType i = 0; i < trees->GetNumberOfPoints(); ++i)
      {
        if (componentIds->GetTuple1(i) != component)
        {
          continue;
        }
        double p[3], q[3] = { 0.0, 0.0, 0.0 };
        trees->GetPoint(i, p);
        if (matched < lone->GetNumberOfPoints())
        {
          lone->GetPoint(matched, q);
        }
        different += p[0] == q[0] && p[1] == q[1] && p[2] == q[2] ? 0 : 1;
        ++matched;
      }
      std::cout << name << ": " << matched << " skeleton points, " << lone->GetNumberOfPoints()
                << " alone, " << different << " different\n";
      check.Equal(name + ": as many points as alone", matched, lone->GetNumberOfPoints());
      check.Equal(name + ": the same points as alone", different, static_cast<vtkIdType>(0));
      check.Equal(name + ": one end per limb",
        meshskeleton::testing::CountPointsWithValue(lone, "NodeType", 1), limbs[component]);
    }
  }
  // Abort from a progress observer in the second of two components, after the first one's
  // results were stored: the three filters alike leave every output empty, without an error.
  {
    const auto shape = meshskeleton::synthetic::MakeArticulatedShape(
      meshskeleton::synthetic::MakeStarParameters(3, LimbPose::Straight, 0.0, 3000));
    vtkNew<vtkAppendPolyData> twice;
    twice->AddInputData(shape.PolyData);
    twice->AddInputData(shape.PolyData);
    vtkNew<vtkProminentSegmentation> segmentation;
    segmentation->SetInputConnection(twice->GetOutputPort());
    segmentation->Update();
    vtkNew<vtkMeshSkeleton> composite;
    composite->SetInputConnection(twice->GetOutputPort());
    vtkNew<vtkProminentSegmentation> segmentationStage;
    segmentationStage->SetInputConnection(twice->GetOutputPort());
    vtkNew<vtkNodeRingSkeleton> skeletonStage;
    skeletonStage->SetInputData(segmentation->GetOutput());
    vtkNew<vtkCallbackCommand> abortLate;
    abortLate->SetCallback(
      [](vtkObject* caller, unsigned long, void*, void* callData)
      {
        if (*static_cast<double*>(callData) > 0.75)
        {
          static_cast<vtkAlgorithm*>(caller)->SetAbortExecute(1);
        }
      });
    for (vtkAlgorithm* filter :
      std::initializer_list<vtkAlgorithm*>{ composite, segmentationStage, skeletonStage })
    {
      const std::string name = std::string("abort ") + filter->GetClassName();
      filter->AddObserver(vtkCommand::ProgressEvent, abortLate);
      vtkNew<vtkErrorMessageObserver> errors;
      filter->AddObserver(vtkCommand::ErrorEvent, errors);
      filter->Update();
      check.True(name + ": no error", !errors->HasError(), errors->GetErrorMessage());
      for (int port = 0; port < filter->GetNumberOfOutputPorts(); ++port)
      {
        vtkPolyData* output = vtkPolyData::SafeDownCast(filter->GetOutputDataObject(port));
        check.True(name + ": output " + std::to_string(port) + " empty",
          output && output->GetNumberOfPoints() == 0 && output->GetNumberOfCells() == 0);
      }
    }
  }
  return check.Result();
}
