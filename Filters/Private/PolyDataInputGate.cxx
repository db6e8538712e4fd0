// SPDX-License-Identifier: BSD-3-Clause
#include "PolyDataInputGate.h"

#include "DataArrays.h"
#include "vtkCellArray.h"
#include "vtkDataArray.h"
#include "vtkDataArrayRange.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"

#include <cmath>

namespace meshskeleton
{

namespace
{

/// "" when `cells` is consistent and refers to points in [0, numberOfPoints); else the reason.
std::string CheckCells(vtkCellArray* cells, const char* kind, vtkIdType numberOfPoints)
{
  if (!cells || cells->GetNumberOfCells() == 0)
  {
    return std::string();
  }
  // IsValid: offsets start at 0, never decrease and end at the size of the connectivity.
  if (!cells->IsValid())
  {
    return std::string("the ") + kind +
      " cell array is inconsistent (its offsets do not fit "
      "its connectivity)";
  }
  std::string reason;
  VisitDataArray(cells->GetConnectivityArray(),
    [&](auto* connectivity)
    {
      vtkIdType position = 0;
      for (const auto id : vtk::DataArrayValueRange<1>(connectivity))
      {
        if (id < 0 || id >= numberOfPoints)
        {
          reason = std::string("a cell of the ") + kind + " refers to point " +
            std::to_string(static_cast<long long>(id)) + ", outside [0, " +
            std::to_string(static_cast<long long>(numberOfPoints)) + ") (connectivity entry " +
            std::to_string(static_cast<long long>(position)) + ")";
          return;
        }
        ++position;
      }
    });
  return reason;
}

} // namespace

bool CheckPolyDataInput(vtkPolyData* input, std::string& error)
{
  if (!input)
  {
    error = "No input mesh.";
    return false;
  }
  const vtkIdType numberOfPoints = input->GetNumberOfPoints();
  if (vtkPoints* points = input->GetPoints())
  {
    bool finite = true;
    VisitDataArray(points->GetData(),
      [&finite](auto* coordinates)
      {
        for (const auto value : vtk::DataArrayValueRange(coordinates))
        {
          finite = finite && std::isfinite(static_cast<double>(value));
        }
      });
    if (!finite)
    {
      error = "The input has a point with a NaN or infinite coordinate.";
      return false;
    }
  }
  const std::pair<vtkCellArray*, const char*> cellArrays[] = { { input->GetVerts(), "vertices" },
    { input->GetLines(), "lines" }, { input->GetPolys(), "polygons" },
    { input->GetStrips(), "triangle strips" } };
  for (const auto& cells : cellArrays)
  {
    const std::string reason = CheckCells(cells.first, cells.second, numberOfPoints);
    if (!reason.empty())
    {
      error = "The input is not a valid mesh: " + reason + ".";
      return false;
    }
  }
  return true;
}

} // namespace meshskeleton
