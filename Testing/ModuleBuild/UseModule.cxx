// SPDX-License-Identifier: BSD-3-Clause
// Links the module built as a VTK remote module and runs one of its classes.
#include "vtkMeshPreparation.h"
#include "vtkNew.h"
#include "vtkOFFReader.h"

int main(int argc, char* argv[])
{
  if (argc != 2)
  {
    return 2;
  }
  vtkNew<vtkOFFReader> reader;
  reader->SetFileName(argv[1]);
  vtkNew<vtkMeshPreparation> preparation;
  preparation->SetInputConnection(reader->GetOutputPort());
  preparation->Update();
  return preparation->GetGenus() == 0 && preparation->GetNumberOfComponents() == 1 ? 0 : 1;
}
