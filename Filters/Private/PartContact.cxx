// SPDX-License-Identifier: BSD-3-Clause
#include "PartContact.h"

#include "vtkCellArray.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkSelectEnclosedPoints.h"
#include "vtkSmartPointer.h"
#include "vtkStaticCellLocator.h"

#include <map>

namespace meshskeleton
{

namespace
{

/// The triangles of each part over the points of `prepared`, with a locator, made on demand.
class PartSurfaces
{
public:
  PartSurfaces(vtkPolyData* prepared, const TriangleMesh& mesh, const MeshTopology& topology)
    : Prepared(prepared)
    , Triangles(static_cast<std::size_t>(topology.NumberOfComponents))
    , Vertices(static_cast<std::size_t>(topology.NumberOfComponents))
  {
    for (int vertex = 0; vertex < mesh.GetNumberOfVertices(); ++vertex)
    {
      this->Vertices[topology.ComponentOfVertex[vertex]].push_back(vertex);
    }
    for (int t = 0; t < mesh.GetNumberOfTriangles(); ++t)
    {
      this->Triangles[topology.ComponentOfVertex[mesh.GetTriangle(t)[0]]].push_back(t);
    }
    this->Mesh = &mesh;
  }

  vtkPolyData* GetSurface(int part)
  {
    this->Build(part);
    return this->Surfaces[part];
  }

  const std::vector<int>& GetVertices(int part) const { return this->Vertices[part]; }

  vtkStaticCellLocator* GetLocator(int part)
  {
    this->Build(part);
    return this->Locators[part];
  }

private:
  void Build(int part)
  {
    if (this->Surfaces.count(part))
    {
      return;
    }
    vtkNew<vtkCellArray> cells;
    cells->AllocateExact(static_cast<vtkIdType>(this->Triangles[part].size()), 3);
    for (const int t : this->Triangles[part])
    {
      const std::array<int, 3>& corners = this->Mesh->GetTriangle(t);
      const vtkIdType ids[3] = { corners[0], corners[1], corners[2] };
      cells->InsertNextCell(3, ids);
    }
    auto surface = vtkSmartPointer<vtkPolyData>::New();
    surface->SetPoints(this->Prepared->GetPoints());
    surface->SetPolys(cells);
    auto locator = vtkSmartPointer<vtkStaticCellLocator>::New();
    locator->SetDataSet(surface);
    locator->BuildLocator();
    this->Surfaces[part] = surface;
    this->Locators[part] = locator;
  }

  vtkPolyData* Prepared;
  const TriangleMesh* Mesh = nullptr;
  std::vector<std::vector<int>> Triangles;
  std::vector<std::vector<int>> Vertices;
  std::map<int, vtkSmartPointer<vtkPolyData>> Surfaces;
  std::map<int, vtkSmartPointer<vtkStaticCellLocator>> Locators;
};

/// Whether a vertex of part `a` lies within `tolerance` of part `b`, or an edge of `a` crosses
/// `b`'s triangles (only `a`'s vertices and edges inside `b`'s grown box are tested).
bool TouchesFrom(int a, int b, const TriangleMesh& mesh, const std::vector<PartMeasures>& parts,
  PartSurfaces& surfaces, double tolerance)
{
  Eigen::AlignedBox3d box = parts[b].Bounds;
  box.min().array() -= tolerance;
  box.max().array() += tolerance;
  vtkStaticCellLocator* locator = nullptr;
  for (const int vertex : surfaces.GetVertices(a))
  {
    const Eigen::Vector3d& p = mesh.GetPoint(vertex);
    // Edges from this vertex to larger neighbors whose box meets b's: one crossing suffices.
    for (const int* n = mesh.NeighborsBegin(vertex); n != mesh.NeighborsEnd(vertex); ++n)
    {
      if (*n < vertex)
      {
        continue;
      }
      const Eigen::Vector3d& q = mesh.GetPoint(*n);
      Eigen::AlignedBox3d edgeBox(p.cwiseMin(q), p.cwiseMax(q));
      if (!box.intersects(edgeBox))
      {
        continue;
      }
      locator = locator ? locator : surfaces.GetLocator(b);
      double p1[3] = { p.x(), p.y(), p.z() }, p2[3] = { q.x(), q.y(), q.z() };
      double t, x[3], pcoords[3];
      int subId;
      if (locator->IntersectWithLine(p1, p2, 0.0, t, x, pcoords, subId))
      {
        return true;
      }
    }
    if (!box.contains(p))
    {
      continue;
    }
    locator = locator ? locator : surfaces.GetLocator(b);
    double point[3] = { p.x(), p.y(), p.z() }, closest[3], distance2;
    vtkIdType cellId;
    int subId;
    locator->FindClosestPoint(point, closest, cellId, subId, distance2);
    if (distance2 <= tolerance * tolerance)
    {
      return true;
    }
  }
  return false;
}

/// Whether part `inner`, inside the box of the closed part `outer`, lies inside it (one vertex
/// is tested: the parts do not touch, so the part is all inside or all outside).
bool IsInside(int inner, int outer, const TriangleMesh& mesh,
  const std::vector<PartMeasures>& parts, PartSurfaces& surfaces)
{
  if (!parts[outer].Closed || !parts[outer].Bounds.contains(parts[inner].Bounds))
  {
    return false;
  }
  const Eigen::Vector3d& p = mesh.GetPoint(surfaces.GetVertices(inner).front());
  vtkNew<vtkSelectEnclosedPoints> enclosed;
  enclosed->Initialize(surfaces.GetSurface(outer));
  double point[3] = { p.x(), p.y(), p.z() };
  const bool inside = enclosed->IsInsideSurface(point) != 0;
  enclosed->Complete();
  return inside;
}

} // namespace

bool DoPartsTouch(vtkPolyData* prepared, const TriangleMesh& mesh, const MeshTopology& topology,
  const std::vector<PartMeasures>& parts, double tolerance)
{
  const std::vector<std::pair<int, int>> nearby = FindNearbyParts(parts, tolerance);
  if (nearby.empty())
  {
    return false;
  }
  PartSurfaces surfaces(prepared, mesh, topology);
  for (const auto& [a, b] : nearby)
  {
    if (TouchesFrom(a, b, mesh, parts, surfaces, tolerance) ||
      TouchesFrom(b, a, mesh, parts, surfaces, tolerance) ||
      IsInside(a, b, mesh, parts, surfaces) || IsInside(b, a, mesh, parts, surfaces))
    {
      return true;
    }
  }
  return false;
}

} // namespace meshskeleton
