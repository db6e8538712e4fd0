// SPDX-License-Identifier: BSD-3-Clause
#include "SurfaceRepair.h"

#include "HoleFilling.h"
#include "MeshConversion.h"
#include "PartContact.h"
#include "SurfaceRefinement.h"
#include "SurfaceWrap.h"
#include "vtkAppendPolyData.h"
#include "vtkCellArray.h"
#include "vtkNew.h"
#include "vtkPolyData.h"

#include <algorithm>
#include <array>

namespace meshskeleton
{

namespace
{

/// The low-poly parts of `surface` (those `plan` marks; `topology` numbers the parts of its
/// points) with their long edges split, and the other parts as they are.
vtkSmartPointer<vtkPolyData> RefineParts(
  vtkPolyData* surface, const MeshTopology& topology, const RepairPlan& plan)
{
  vtkNew<vtkCellArray> refine, keep;
  vtkIdType size;
  const vtkIdType* ids;
  vtkCellArray* polys = surface->GetPolys();
  for (vtkIdType cell = 0; cell < polys->GetNumberOfCells(); ++cell)
  {
    polys->GetCellAtId(cell, size, ids);
    const int part = topology.ComponentOfVertex[ids[0]];
    (plan.PartsToRefine[part] ? refine : keep)->InsertNextCell(size, ids);
  }
  vtkNew<vtkPolyData> lowPoly, rest;
  lowPoly->SetPoints(surface->GetPoints());
  lowPoly->SetPolys(refine);
  rest->SetPoints(surface->GetPoints());
  rest->SetPolys(keep);
  vtkNew<vtkAppendPolyData> append;
  append->AddInputData(SplitLongEdges(lowPoly, plan.RefinedEdgeLength));
  append->AddInputData(rest);
  append->Update();
  return append->GetOutput();
}

/// The triangles of `surface` on the parts too thin for the wrap's grid (`plan.ThinPartAxes`;
/// `topology` numbers the parts of its points), one set per choice of axes to grow along.
std::vector<ThinSurface> GetThinParts(vtkPolyData* surface, const MeshTopology& topology,
  const RepairPlan& plan, const RepairParameters& parameters)
{
  std::vector<ThinSurface> thin;
  if (parameters.ThinPartDilation <= 0 ||
    std::all_of(plan.ThinPartAxes.begin(), plan.ThinPartAxes.end(), [](char a) { return a == 0; }))
  {
    return thin;
  }
  std::array<vtkSmartPointer<vtkCellArray>, 8> cells;
  vtkIdType size;
  const vtkIdType* ids;
  vtkCellArray* polys = surface->GetPolys();
  for (vtkIdType cell = 0; cell < polys->GetNumberOfCells(); ++cell)
  {
    polys->GetCellAtId(cell, size, ids);
    const int axes = plan.ThinPartAxes[topology.ComponentOfVertex[ids[0]]];
    if (axes != 0)
    {
      if (!cells[axes])
      {
        cells[axes] = vtkSmartPointer<vtkCellArray>::New();
      }
      cells[axes]->InsertNextCell(size, ids);
    }
  }
  for (int axes = 1; axes < 8; ++axes)
  {
    if (cells[axes])
    {
      auto triangles = vtkSmartPointer<vtkPolyData>::New();
      triangles->SetPoints(surface->GetPoints());
      triangles->SetPolys(cells[axes]);
      thin.push_back({ triangles, axes, parameters.ThinPartDilation });
    }
  }
  return thin;
}

} // namespace

SurfaceRepairResult RepairPreparedSurface(vtkPolyData* prepared, const TriangleMesh& mesh,
  const MeshTopology& topology, const RepairParameters& parameters)
{
  SurfaceRepairResult result;
  if (parameters.Mode == RepairMode::Off)
  {
    return result;
  }
  const std::vector<PartMeasures> parts = MeasureParts(mesh, topology);
  const std::vector<BoundaryLoop> loops = topology.NumberOfBoundaryLoops > 0
    ? FindBoundaryLoops(mesh, topology)
    : std::vector<BoundaryLoop>();
  const bool touch = parameters.Mode == RepairMode::Auto && parts.size() > 1 &&
    topology.NumberOfNonManifoldEdges == 0 &&
    DoPartsTouch(
      prepared, mesh, topology, parts, parameters.ContactFraction * mesh.GetBoundingBoxDiagonal());
  result.Plan = PlanRepair(mesh, topology, parts, loops, touch, parameters);
  const RepairPlan& plan = result.Plan;
  if (plan.IsEmpty())
  {
    return result;
  }
  if (plan.Wrap)
  {
    result.Repaired = WrapSurface(prepared, GetThinParts(prepared, topology, plan, parameters),
      plan.VoxelSize, parameters.WrappedVertices);
    return result;
  }
  vtkSmartPointer<vtkPolyData> surface = prepared;
  if (plan.FillHoles)
  {
    surface = FillHoles(surface, mesh, plan.HolesToFill, plan.PatchEdgeLength, plan.FlatLids);
  }
  if (plan.Refine)
  {
    // The filled surface numbers its parts as the prepared mesh does (by smallest vertex, and
    // the patch points come after the prepared mesh's).
    TriangleMesh filled;
    std::string error;
    if (surface != prepared && !ConvertToTriangleMesh(surface, filled, error))
    {
      result.Repaired = surface;
      return result;
    }
    surface =
      RefineParts(surface, surface == prepared ? topology : AnalyzeMeshTopology(filled), plan);
  }
  result.Repaired = surface;
  return result;
}

} // namespace meshskeleton
