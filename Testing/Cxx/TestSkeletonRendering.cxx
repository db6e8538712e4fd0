// SPDX-License-Identifier: BSD-3-Clause
// The skeleton over its translucent mesh, as mesh-skeleton --png draws it, compared with a
// baseline image: a synthetic five-limbed shape, the box-built animal (wrapped by the repair),
// or a mesh file given on the command line (CGAL's dino; from ../shared, a Princeton bird, whose
// thin flat wings and tail once zigzagged, and a humanoid, whose legs meet the core at the
// pelvis).
// usage: TestSkeletonRendering synthetic|box-animal|MESH_FILE TEMP_DIR -V BASELINE.png -T DIR
#include "ArticulatedShapes.h"
#include "MeshSkeletonTestUtilities.h"
#include "RepairShapes.h"
#include "SkeletonView.h"
#include "vtkMeshFileReader.h"
#include "vtkMeshSkeleton.h"
#include "vtkNew.h"
#include "vtkPNGReader.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkTesting.h"

#include <filesystem>
#include <iostream>
#include <string>

int TestSkeletonRendering(int argc, char* argv[])
{
  std::string why;
  if (!meshskeleton::CanRender(why))
  {
    std::cerr << "SKIPPED: " << why << "\n";
    return meshskeleton::testing::SkipReturnCode;
  }
  if (argc < 3)
  {
    std::cerr << "usage: TestSkeletonRendering synthetic|MESH_FILE TEMP_DIR -V BASELINE -T DIR\n";
    return EXIT_FAILURE;
  }
  const std::string source = argv[1];
  vtkSmartPointer<vtkPolyData> mesh;
  if (source == "synthetic")
  {
    const auto shape =
      meshskeleton::synthetic::MakeArticulatedShape(meshskeleton::synthetic::MakeStarParameters(
        5, meshskeleton::synthetic::LimbPose::Joint, 60.0, 3000));
    if (!shape.Success)
    {
      std::cerr << shape.Error << "\n";
      return EXIT_FAILURE;
    }
    mesh = shape.PolyData;
  }
  else if (source == "box-animal")
  {
    mesh = meshskeleton::synthetic::MakeBoxAnimal();
  }
  else
  {
    if (!meshskeleton::testing::RequireSharedFile(source))
    {
      return EXIT_FAILURE;
    }
    vtkNew<vtkMeshFileReader> reader;
    reader->SetFileName(source.c_str());
    reader->Update();
    mesh = reader->GetOutput();
  }
  vtkNew<vtkMeshSkeleton> skeleton;
  skeleton->SetInputData(mesh);
  skeleton->Update();
  // Not the name vtkTesting gives the image it writes beside the baseline.
  const std::string picture = std::string(argv[2]) + "/SkeletonView-" +
    (source == "synthetic" || source == "box-animal"
        ? source
        : std::filesystem::path(source).stem().string()) +
    ".png";
  if (!meshskeleton::WriteSkeletonView(skeleton->GetOutput(1), skeleton->GetOutput(0),
        skeleton->GetOutput(2), picture, 400, 320, why))
  {
    std::cerr << why << "\n";
    return EXIT_FAILURE;
  }
  vtkNew<vtkPNGReader> image;
  image->SetFileName(picture.c_str());
  vtkNew<vtkTesting> testing;
  for (int i = 0; i < argc; ++i)
  {
    testing->AddArgument(argv[i]);
  }
  if (!testing->IsValidImageSpecified())
  {
    std::cerr << "no baseline image given (-V)\n";
    return EXIT_FAILURE;
  }
  return testing->RegressionTest(image, 10.0) == vtkTesting::PASSED ? EXIT_SUCCESS : EXIT_FAILURE;
}
