// SPDX-License-Identifier: BSD-3-Clause
// Reads a mesh of any supported format, prepares it and prints its topology: the first stage of
// the skeleton pipeline used from C++.
// usage: PrepareMesh MESH_FILE
#include "vtkMeshFileReader.h"
#include "vtkMeshPreparation.h"
#include "vtkNew.h"
#include "vtkPolyData.h"

#include <iostream>

int main(int argc, char* argv[])
{
  if (argc != 2)
  {
    std::cerr << "usage: PrepareMesh MESH_FILE\n";
    return 2;
  }
  vtkNew<vtkMeshFileReader> reader;
  reader->SetFileName(argv[1]);
  vtkNew<vtkMeshPreparation> preparation;
  preparation->SetInputConnection(reader->GetOutputPort());
  preparation->Update();
  if (*reader->GetErrorMessage())
  {
    return 1; // The reader has said why.
  }
  std::cout << preparation->GetOutput()->GetNumberOfPoints() << " vertices, "
            << preparation->GetOutput()->GetNumberOfPolys() << " triangles, "
            << preparation->GetNumberOfComponents() << " component(s), genus "
            << preparation->GetGenus() << "\n";
  return 0;
}
