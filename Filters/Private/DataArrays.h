// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file DataArrays.h
 * @brief Writing the filters' values into VTK arrays: field-data figures (timings, counts) and
 *        point or cell arrays from std::vector; reading arrays in their own value type
 *        (internal to MeshSkeleton::Filters).
 */
#ifndef MeshSkeleton_DataArrays_h
#define MeshSkeleton_DataArrays_h

#include "vtkArrayDispatch.h"
#include "vtkDataSetAttributes.h"
#include "vtkNew.h"
#include "vtkType.h"

#include <initializer_list>
#include <vector>

class vtkFieldData;

namespace meshskeleton
{

/// Adds a double array `name` with `values` (one tuple each) to `fieldData`: the filters' timings
/// and counts.
void AddFieldValues(
  vtkFieldData* fieldData, const char* name, std::initializer_list<double> values);
/// The same for one value.
inline void AddFieldValue(vtkFieldData* fieldData, const char* name, double value)
{
  AddFieldValues(fieldData, name, { value });
}

/// Adds an `ArrayType` array `name` holding `values` (one component) to `attributes`.
template <typename ArrayType, typename ValueType>
void AddArray(
  vtkDataSetAttributes* attributes, const char* name, const std::vector<ValueType>& values)
{
  vtkNew<ArrayType> array;
  array->SetName(name);
  array->SetNumberOfValues(static_cast<vtkIdType>(values.size()));
  for (std::size_t i = 0; i < values.size(); ++i)
  {
    array->SetValue(static_cast<vtkIdType>(i), values[i]);
  }
  attributes->AddArray(array);
}

/// The named array of `attributes`, created (empty) with `ArrayType` when missing.
template <typename ArrayType>
ArrayType* GetOrAddArray(vtkDataSetAttributes* attributes, const char* name)
{
  if (auto* existing = ArrayType::SafeDownCast(attributes->GetArray(name)))
  {
    return existing;
  }
  vtkNew<ArrayType> array;
  array->SetName(name);
  attributes->AddArray(array);
  return array;
}

/// Calls `worker` with `array` as its own array type when it is one of VTK's usual arrays, so that
/// a loop over its values makes no virtual call per value (points and connectivity of millions of
/// entries); with `array` as a vtkDataArray otherwise.
template <typename Worker>
void VisitDataArray(vtkDataArray* array, Worker&& worker)
{
  if (!vtkArrayDispatch::Dispatch::Execute(array, worker))
  {
    worker(array);
  }
}

} // namespace meshskeleton

#endif
