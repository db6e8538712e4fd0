// SPDX-License-Identifier: BSD-3-Clause
// Writes a synthetic articulated shape as OFF, for the tool's tests (generated at test time, so
// no mesh is stored in the repository).
// usage: WriteArticulatedShape NUMBER_OF_LIMBS|quadruped|humanoid straight|joint|arc ANGLE_DEGREES
//        VERTICES OUT.off [JOINT_BLEND_FRACTION [AXES.txt]]   (quadruped, humanoid:
//        MakeQuadrupedParameters, MakeHumanoidParameters, the legs (and arms) in the pose; 1
//        rounds the crease of a folded limb, as BenchmarkSkeleton does; AXES.txt gets the true
//        axes, one "x y z" line per point and an empty line after each axis, body first)
#include "ArticulatedShapes.h"
#include "OFFWriting.h"
#include "vtkPolyData.h"

#include <cstdlib>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <string>

int main(int argc, char* argv[])
{
  if (argc < 6 || argc > 8)
  {
    std::cerr
      << "usage: WriteArticulatedShape LIMBS|quadruped|humanoid straight|joint|arc ANGLE VERTICES "
         "OUT.off [JOINT_BLEND [AXES.txt]]\n";
    return 2;
  }
  const std::string pose = argv[2];
  const meshskeleton::synthetic::LimbPose limbPose = pose == "joint"
    ? meshskeleton::synthetic::LimbPose::Joint
    : (pose == "arc" ? meshskeleton::synthetic::LimbPose::Arc
                     : meshskeleton::synthetic::LimbPose::Straight);
  const std::string family = argv[1];
  auto parameters = family == "quadruped"
    ? meshskeleton::synthetic::MakeQuadrupedParameters(
        limbPose, std::atof(argv[3]), std::atoi(argv[4]))
    : (family == "humanoid" ? meshskeleton::synthetic::MakeHumanoidParameters(
                                limbPose, std::atof(argv[3]), std::atoi(argv[4]))
                            : meshskeleton::synthetic::MakeStarParameters(std::atoi(argv[1]),
                                limbPose, std::atof(argv[3]), std::atoi(argv[4])));
  if (argc >= 7)
  {
    for (auto& limb : parameters.Limbs)
    {
      limb.JointBlendFraction = std::atof(argv[6]);
    }
  }
  const meshskeleton::synthetic::ArticulatedShape shape =
    meshskeleton::synthetic::MakeArticulatedShape(parameters);
  if (!shape.Success || shape.PolyData->GetNumberOfPolys() == 0)
  {
    std::cerr << "WriteArticulatedShape: " << argv[5]
              << ": no shape: " << (shape.Success ? "it has no triangle" : shape.Error) << "\n";
    return 1;
  }
  if (!meshskeleton::synthetic::WriteOFFFile(shape.PolyData, argv[5]))
  {
    std::cerr << "WriteArticulatedShape: cannot write " << argv[5] << "\n";
    return 1;
  }
  if (argc == 8)
  {
    std::ofstream axes(argv[7]);
    axes << std::setprecision(9);
    for (const auto& axis : shape.Axes)
    {
      for (const Eigen::Vector3d& point : axis)
      {
        axes << point.x() << " " << point.y() << " " << point.z() << "\n";
      }
      axes << "\n";
    }
    if (!axes)
    {
      return 1;
    }
  }
  return 0;
}
