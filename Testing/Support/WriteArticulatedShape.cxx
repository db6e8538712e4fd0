// SPDX-License-Identifier: BSD-3-Clause
// Writes a synthetic articulated shape as OFF, for the tool's tests (generated at test time, so
// no mesh is stored in the repository).
// usage: WriteArticulatedShape NUMBER_OF_LIMBS straight|joint|arc ANGLE_DEGREES VERTICES OUT.off
//        [JOINT_BLEND_FRACTION]   (1 rounds the crease of a folded limb, as BenchmarkSkeleton does)
#include "ArticulatedShapes.h"
#include "vtkCellArray.h"
#include "vtkPolyData.h"

#include <cstdlib>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <string>

int main(int argc, char* argv[])
{
  if (argc != 6 && argc != 7)
  {
    std::cerr << "usage: WriteArticulatedShape LIMBS straight|joint|arc ANGLE VERTICES OUT.off "
                 "[JOINT_BLEND]\n";
    return 2;
  }
  const std::string pose = argv[2];
  const meshskeleton::synthetic::LimbPose limbPose = pose == "joint"
    ? meshskeleton::synthetic::LimbPose::Joint
    : (pose == "arc" ? meshskeleton::synthetic::LimbPose::Arc
                     : meshskeleton::synthetic::LimbPose::Straight);
  auto parameters = meshskeleton::synthetic::MakeStarParameters(
    std::atoi(argv[1]), limbPose, std::atof(argv[3]), std::atoi(argv[4]));
  if (argc == 7)
  {
    for (auto& limb : parameters.Limbs)
    {
      limb.JointBlendFraction = std::atof(argv[6]);
    }
  }
  const meshskeleton::synthetic::ArticulatedShape shape =
    meshskeleton::synthetic::MakeArticulatedShape(parameters);
  if (!shape.Success)
  {
    std::cerr << "WriteArticulatedShape: " << shape.Error << "\n";
    return 1;
  }
  vtkPolyData* mesh = shape.PolyData;
  std::ofstream out(argv[5]);
  out << "OFF\n" << mesh->GetNumberOfPoints() << " " << mesh->GetNumberOfPolys() << " 0\n";
  out << std::setprecision(9);
  for (vtkIdType i = 0; i < mesh->GetNumberOfPoints(); ++i)
  {
    double p[3];
    mesh->GetPoint(i, p);
    out << p[0] << " " << p[1] << " " << p[2] << "\n";
  }
  const vtkIdType* ids;
  vtkIdType size;
  auto polys = mesh->GetPolys();
  polys->InitTraversal();
  while (polys->GetNextCell(size, ids))
  {
    out << size;
    for (vtkIdType k = 0; k < size; ++k)
    {
      out << " " << ids[k];
    }
    out << "\n";
  }
  return out ? 0 : 1;
}
