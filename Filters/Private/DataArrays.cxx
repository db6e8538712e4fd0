// SPDX-License-Identifier: BSD-3-Clause
#include "DataArrays.h"

#include "vtkDoubleArray.h"
#include "vtkFieldData.h"

namespace meshskeleton
{

void AddFieldValues(vtkFieldData* fieldData, const char* name, std::initializer_list<double> values)
{
  vtkNew<vtkDoubleArray> array;
  array->SetName(name);
  array->SetNumberOfValues(static_cast<vtkIdType>(values.size()));
  vtkIdType index = 0;
  for (double value : values)
  {
    array->SetValue(index++, value);
  }
  fieldData->AddArray(array);
}

} // namespace meshskeleton
