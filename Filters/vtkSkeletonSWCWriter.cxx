// SPDX-License-Identifier: BSD-3-Clause
#include "vtkSkeletonSWCWriter.h"

#include "vtkObjectFactory.h"

vtkStandardNewMacro(vtkSkeletonSWCWriter);

void vtkSkeletonSWCWriter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
}
