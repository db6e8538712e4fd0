// SPDX-License-Identifier: BSD-3-Clause
#include "MeshConversion.h"

#include "DataArrays.h"
#include "PolyDataInputGate.h"
#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkDataArrayRange.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"

#include <limits>

namespace meshskeleton
{

bool ConvertToTriangleMesh(vtkPolyData* input, TriangleMesh& mesh, std::string& error)
{
  if (!input || input->GetNumberOfPoints() == 0)
  {
    error = "The input mesh has no points.";
    return false;
  }
  if (input->GetNumberOfPoints() > std::numeric_limits<int>::max())
  {
    error = "The input mesh has more points than supported (2^31 - 1).";
    return false;
  }
  if (!CheckPolyDataInput(input, error))
  {
    return false;
  }
  if (input->GetNumberOfPolys() == 0 || input->GetNumberOfStrips() > 0 ||
    input->GetNumberOfLines() > 0 || input->GetNumberOfVerts() > 0)
  {
    error = "The input must be a triangle mesh (polygons only); run vtkMeshPreparation first.";
    return false;
  }
  std::vector<Eigen::Vector3d> points(static_cast<std::size_t>(input->GetNumberOfPoints()));
  VisitDataArray(input->GetPoints()->GetData(),
    [&points](auto* coordinates)
    {
      const auto tuples = vtk::DataArrayTupleRange<3>(coordinates);
      for (vtkIdType i = 0; i < tuples.size(); ++i)
      {
        for (int axis = 0; axis < 3; ++axis)
        {
          points[static_cast<std::size_t>(i)][axis] = static_cast<double>(tuples[i][axis]);
        }
      }
    });
  std::vector<std::array<int, 3>> triangles;
  triangles.reserve(static_cast<std::size_t>(input->GetNumberOfPolys()));
  if (input->GetPolys()->IsHomogeneous() == 3)
  {
    VisitDataArray(input->GetPolys()->GetConnectivityArray(),
      [&triangles](auto* connectivity)
      {
        const auto ids = vtk::DataArrayValueRange<1>(connectivity);
        for (vtkIdType t = 0; 3 * t + 2 < ids.size(); ++t)
        {
          triangles.push_back({ static_cast<int>(ids[3 * t]), static_cast<int>(ids[3 * t + 1]),
            static_cast<int>(ids[3 * t + 2]) });
        }
      });
    mesh = TriangleMesh(std::move(points), std::move(triangles));
    return true;
  }
  auto iterator = vtk::TakeSmartPointer(input->GetPolys()->NewIterator());
  for (iterator->GoToFirstCell(); !iterator->IsDoneWithTraversal(); iterator->GoToNextCell())
  {
    vtkIdType size;
    const vtkIdType* ids;
    iterator->GetCurrentCell(size, ids);
    if (size != 3)
    {
      error = "The input has a polygon with " + std::to_string(size) +
        " corners; run vtkMeshPreparation first to triangulate it.";
      return false;
    }
    triangles.push_back(
      { static_cast<int>(ids[0]), static_cast<int>(ids[1]), static_cast<int>(ids[2]) });
  }
  mesh = TriangleMesh(std::move(points), std::move(triangles));
  return true;
}

} // namespace meshskeleton
