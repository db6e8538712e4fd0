// SPDX-License-Identifier: BSD-3-Clause
#include "DistributedMesh.h"

#include "vtkAppendPolyData.h"
#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkIdList.h"
#include "vtkInformation.h"
#include "vtkMultiProcessController.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <algorithm>
#include <tuple>
#include <vector>

namespace
{

/// Whether every piece has point and cell global ids and only polygons (the cells whose order
/// global ids can restore; verts, lines and strips would shift the cell ids of the data).
bool CanReassemble(const std::vector<vtkPolyData*>& pieces)
{
  for (vtkPolyData* piece : pieces)
  {
    if (piece->GetNumberOfPoints() > 0 &&
      (!piece->GetPointData()->GetGlobalIds() || !piece->GetCellData()->GetGlobalIds() ||
        piece->GetNumberOfVerts() + piece->GetNumberOfLines() + piece->GetNumberOfStrips() > 0))
    {
      return false;
    }
  }
  return true;
}

/// The pieces in global-id order, shared points and triangles once; nullptr when the point ids
/// do not number the points densely from 0 (then they are not the serial mesh's).
vtkSmartPointer<vtkPolyData> Reassemble(const std::vector<vtkPolyData*>& pieces)
{
  vtkPolyData* first = nullptr;
  vtkIdType numberOfPoints = 0;
  for (vtkPolyData* piece : pieces)
  {
    vtkDataArray* ids = piece->GetPointData()->GetGlobalIds();
    for (vtkIdType i = 0; ids && i < ids->GetNumberOfTuples(); ++i)
    {
      numberOfPoints = std::max(numberOfPoints, static_cast<vtkIdType>(ids->GetTuple1(i)) + 1);
    }
    first = first ? first : (piece->GetNumberOfPoints() > 0 ? piece : nullptr);
  }
  if (!first)
  {
    return nullptr;
  }
  auto whole = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> points;
  points->SetDataType(first->GetPoints()->GetDataType());
  points->SetNumberOfPoints(numberOfPoints);
  whole->GetPointData()->CopyAllocate(first->GetPointData(), numberOfPoints);
  std::vector<char> placed(static_cast<std::size_t>(numberOfPoints), 0);
  // (global cell id, piece, cell id in the piece), sorted: the serial cell order.
  std::vector<std::tuple<vtkIdType, std::size_t, vtkIdType>> cells;
  for (std::size_t p = 0; p < pieces.size(); ++p)
  {
    vtkPolyData* piece = pieces[p];
    if (piece->GetNumberOfPoints() == 0)
    {
      continue;
    }
    vtkDataArray* pointIds = piece->GetPointData()->GetGlobalIds();
    for (vtkIdType i = 0; i < piece->GetNumberOfPoints(); ++i)
    {
      const auto id = static_cast<vtkIdType>(pointIds->GetTuple1(i));
      if (id < 0)
      {
        return nullptr;
      }
      points->SetPoint(id, piece->GetPoint(i));
      whole->GetPointData()->CopyData(piece->GetPointData(), i, id);
      placed[static_cast<std::size_t>(id)] = 1;
    }
    vtkDataArray* cellIds = piece->GetCellData()->GetGlobalIds();
    for (vtkIdType c = 0; c < piece->GetNumberOfCells(); ++c)
    {
      cells.emplace_back(static_cast<vtkIdType>(cellIds->GetTuple1(c)), p, c);
    }
  }
  if (std::find(placed.begin(), placed.end(), 0) != placed.end())
  {
    return nullptr;
  }
  std::sort(cells.begin(), cells.end());
  cells.erase(std::unique(cells.begin(), cells.end(),
                [](const auto& a, const auto& b) { return std::get<0>(a) == std::get<0>(b); }),
    cells.end());

  vtkNew<vtkCellArray> polygons;
  whole->GetCellData()->CopyAllocate(first->GetCellData(), static_cast<vtkIdType>(cells.size()));
  vtkNew<vtkIdList> corners;
  for (const auto& [globalId, p, c] : cells)
  {
    vtkPolyData* piece = pieces[p];
    vtkDataArray* pointIds = piece->GetPointData()->GetGlobalIds();
    piece->GetCellPoints(c, corners);
    for (vtkIdType k = 0; k < corners->GetNumberOfIds(); ++k)
    {
      corners->SetId(k, static_cast<vtkIdType>(pointIds->GetTuple1(corners->GetId(k))));
    }
    whole->GetCellData()->CopyData(piece->GetCellData(), c, polygons->InsertNextCell(corners));
  }
  whole->SetPoints(points);
  whole->SetPolys(polygons);
  return whole;
}

vtkSmartPointer<vtkPolyData> Append(const std::vector<vtkPolyData*>& pieces)
{
  vtkNew<vtkAppendPolyData> append;
  for (vtkPolyData* piece : pieces)
  {
    append->AddInputData(piece);
  }
  append->Update();
  return append->GetOutput();
}

} // namespace

namespace meshskeleton
{

bool GatherDistributedMesh(
  vtkPolyData* input, vtkInformation* outputInformation, vtkSmartPointer<vtkPolyData>& whole)
{
  whole = input;
  vtkMultiProcessController* controller = vtkMultiProcessController::GetGlobalController();
  const int pieces =
    outputInformation->Has(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_PIECES())
    ? outputInformation->Get(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_PIECES())
    : 1;
  if (!controller || controller->GetNumberOfProcesses() < 2 ||
    pieces != controller->GetNumberOfProcesses())
  {
    return true;
  }
  vtkNew<vtkPolyData> piece;
  if (input)
  {
    piece->ShallowCopy(input);
  }
  std::vector<vtkSmartPointer<vtkDataObject>> gathered;
  controller->Gather(piece, gathered, 0);
  if (controller->GetLocalProcessId() != 0)
  {
    whole = nullptr;
    return false;
  }
  std::vector<vtkPolyData*> parts;
  for (const auto& object : gathered)
  {
    if (auto* part = vtkPolyData::SafeDownCast(object))
    {
      parts.push_back(part);
    }
  }
  whole = CanReassemble(parts) ? Reassemble(parts) : nullptr;
  if (!whole)
  {
    whole = Append(parts);
  }
  return true;
}

} // namespace meshskeleton
