// SPDX-License-Identifier: BSD-3-Clause
#include "vtkMeshSkeletonAlgorithm.h"

vtkMeshSkeletonAlgorithm::vtkMeshSkeletonAlgorithm(int geodesicMethod)
  : GeodesicMethod(geodesicMethod)
{
}

vtkMeshSkeletonAlgorithm::~vtkMeshSkeletonAlgorithm() = default;

void vtkMeshSkeletonAlgorithm::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "GeodesicMethod: " << this->GeodesicMethod << "\n";
}
