// SPDX-License-Identifier: BSD-3-Clause
// Writes a generated mesh that needs the preparation's repair (see RepairShapes.h) as OFF, for
// the repair's tool tests, pictures and benchmarks (generated at run time: no mesh is stored).
// usage: WriteRepairShape box-animal|box-herd|box-insect|box-ant|holed|closed|low-poly|
//                         ellipsoid-soup|pinched-holes OUT.off [N]
//   box-animal      the box-built animal (11 boxes of 8 vertices)
//   box-insect      a box-built insect whose legs and antennae are thin boxes (1-1.5% of the
//                   diagonal)
//   box-ant         a box-built ant with a big gaster and legs and antennae 1% of the diagonal
//   box-herd        N box animals (default 2) side by side, apart
//   closed, holed   the five-limbed star of WriteArticulatedShape (5 straight limbs, 4000
//                   vertices) and the same with holes cut at its limb tips and on its body
//   low-poly        the star decimated to N vertices (default 150)
//   ellipsoid-soup  a sphere and 6 sunk ellipsoids, N vertices in all (default 100000)
//   pinched-holes   a coarse sphere with holes whose rims touch at a vertex
#include "ArticulatedShapes.h"
#include "OFFWriting.h"
#include "RepairShapes.h"
#include "vtkPolyData.h"

#include <cstdlib>
#include <iostream>
#include <string>

int main(int argc, char* argv[])
{
  namespace synthetic = meshskeleton::synthetic;
  if (argc < 3 || argc > 4)
  {
    std::cerr
      << "usage: WriteRepairShape box-animal|box-herd|box-insect|box-ant|holed|closed|low-poly|"
         "ellipsoid-soup|pinched-holes OUT.off [N]\n";
    return 2;
  }
  const std::string kind = argv[1];
  const int count = argc == 4 ? std::atoi(argv[3]) : 0;
  vtkSmartPointer<vtkPolyData> mesh;
  if (kind == "box-animal" || kind == "box-herd")
  {
    mesh = synthetic::MakeBoxAnimal(kind == "box-animal" ? 1 : (count > 0 ? count : 2));
  }
  else if (kind == "box-insect" || kind == "box-ant")
  {
    mesh = kind == "box-insect" ? synthetic::MakeBoxInsect() : synthetic::MakeBoxAnt();
  }
  else if (kind == "ellipsoid-soup")
  {
    mesh = synthetic::MakeEllipsoidSoup(6, count > 0 ? count : 100000);
  }
  else if (kind == "pinched-holes")
  {
    mesh = synthetic::MakePinchedHolesSphere();
  }
  else if (kind == "closed" || kind == "holed" || kind == "low-poly")
  {
    const synthetic::ArticulatedShape star = synthetic::MakeArticulatedShape(
      synthetic::MakeStarParameters(5, synthetic::LimbPose::Straight, 0.0, 4000));
    if (!star.Success)
    {
      std::cerr << "WriteRepairShape: " << star.Error << "\n";
      return 1;
    }
    mesh = kind == "closed" ? star.PolyData
      : kind == "holed"     ? synthetic::CutHoles(star.PolyData, synthetic::StarHoleCenters(star),
                                synthetic::StarHoleRadius)
                            : synthetic::DecimateTo(star.PolyData, count > 0 ? count : 150);
  }
  else
  {
    std::cerr << "WriteRepairShape: unknown shape '" << kind << "'\n";
    return 2;
  }
  if (!synthetic::WriteOFFFile(mesh, argv[2]))
  {
    std::cerr << "WriteRepairShape: cannot write '" << argv[2] << "'\n";
    return 1;
  }
  return 0;
}
