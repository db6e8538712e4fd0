// SPDX-License-Identifier: BSD-3-Clause
#include "vtkSkeletonTGFWriter.h"

#include "vtkObjectFactory.h"

vtkStandardNewMacro(vtkSkeletonTGFWriter);

void vtkSkeletonTGFWriter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
}
