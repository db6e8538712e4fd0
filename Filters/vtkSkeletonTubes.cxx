// SPDX-License-Identifier: BSD-3-Clause
#include "vtkSkeletonTubes.h"

#include "vtkCellData.h"
#include "vtkColorSeries.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkTubeFilter.h"

#include <algorithm>

vtkStandardNewMacro(vtkSkeletonTubes);

int vtkSkeletonTubes::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0]);
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  if (!input || input->GetNumberOfLines() == 0)
  {
    return 1; // nothing to draw: an empty output
  }
  const double floor = this->MinimumRadiusFraction * input->GetLength();
  vtkDataArray* radius = input->GetPointData()->GetArray("Radius");
  vtkNew<vtkDoubleArray> tubeRadius;
  tubeRadius->SetName("TubeRadius");
  tubeRadius->SetNumberOfValues(input->GetNumberOfPoints());
  for (vtkIdType i = 0; i < input->GetNumberOfPoints(); ++i)
  {
    const double local = radius ? this->RadiusScale * radius->GetComponent(i, 0) : 0.0;
    tubeRadius->SetValue(i, std::max(local, floor));
  }
  vtkNew<vtkPolyData> lines;
  lines->ShallowCopy(input);
  lines->GetPointData()->AddArray(tubeRadius);
  lines->GetPointData()->SetActiveScalars("TubeRadius");

  vtkNew<vtkTubeFilter> tubes;
  tubes->SetInputData(lines);
  tubes->SetVaryRadiusToVaryRadiusByAbsoluteScalar();
  tubes->SetNumberOfSides(this->NumberOfSides);
  tubes->CappingOn();
  tubes->SidesShareVerticesOn();
  tubes->Update();
  output->ShallowCopy(tubes->GetOutput());
  output->GetPointData()->SetActiveAttribute(-1, vtkDataSetAttributes::SCALARS);
  output->GetCellData()->SetActiveScalars("BranchId");
  this->UpdateProgress(1.0);
  return 1;
}

void vtkSkeletonTubes::GetSegmentColor(int segment, double rgb[3])
{
  if (segment <= 0)
  {
    rgb[0] = rgb[1] = rgb[2] = 0.55; // the core: neutral, so that the branches stand out
    return;
  }
  vtkNew<vtkColorSeries> series;
  series->SetColorScheme(vtkColorSeries::BREWER_QUALITATIVE_SET1);
  const int branchColors = series->GetNumberOfColors() - 1; // the last one is gray
  const vtkColor3ub color = series->GetColor((segment - 1) % branchColors);
  for (int k = 0; k < 3; ++k)
  {
    rgb[k] = color[k] / 255.0;
  }
}

void vtkSkeletonTubes::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "RadiusScale: " << this->RadiusScale << "\n";
  os << indent << "MinimumRadiusFraction: " << this->MinimumRadiusFraction << "\n";
  os << indent << "NumberOfSides: " << this->NumberOfSides << "\n";
}
