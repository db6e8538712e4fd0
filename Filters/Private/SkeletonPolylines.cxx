// SPDX-License-Identifier: BSD-3-Clause
#include "SkeletonPolylines.h"

#include "DataArrays.h"
#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDoubleArray.h"
#include "vtkIntArray.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"

#include <vector>

namespace meshskeleton
{

void AppendSkeletonTree(
  const SkeletonTree& tree, int branchOffset, int component, vtkPolyData* skeleton)
{
  if (!skeleton->GetPoints())
  {
    vtkNew<vtkPoints> points;
    points->SetDataTypeToDouble();
    skeleton->SetPoints(points);
  }
  if (skeleton->GetNumberOfLines() == 0)
  {
    // GetLines() of a polydata without lines is a shared empty placeholder: give it its own.
    vtkNew<vtkCellArray> lines;
    skeleton->SetLines(lines);
  }
  vtkPoints* points = skeleton->GetPoints();
  vtkCellArray* lines = skeleton->GetLines();
  vtkPointData* pointData = skeleton->GetPointData();
  auto* radius = GetOrAddArray<vtkDoubleArray>(pointData, "Radius");
  auto* segment = GetOrAddArray<vtkIntArray>(pointData, "SegmentId");
  auto* nodeType = GetOrAddArray<vtkIntArray>(pointData, "NodeType");
  auto* componentId = GetOrAddArray<vtkIntArray>(pointData, "ComponentId");
  auto* branchId = GetOrAddArray<vtkIntArray>(skeleton->GetCellData(), "BranchId");
  auto global = [branchOffset](int id) { return id > 0 ? id + branchOffset : 0; };

  const vtkIdType first = points->GetNumberOfPoints();
  for (int node = 0; node < tree.GetNumberOfNodes(); ++node)
  {
    points->InsertNextPoint(tree.Points[node].data());
    radius->InsertNextValue(node < static_cast<int>(tree.Radii.size()) ? tree.Radii[node] : 0.0);
    segment->InsertNextValue(global(tree.SegmentIds[node]));
    nodeType->InsertNextValue(tree.NodeTypes[node]);
    componentId->InsertNextValue(component);
  }

  // Chains: maximal paths through nodes of degree 2 whose two edges come from the same curve.
  std::vector<std::vector<int>> incident(tree.Points.size());
  for (std::size_t edge = 0; edge < tree.Edges.size(); ++edge)
  {
    incident[tree.Edges[edge][0]].push_back(static_cast<int>(edge));
    incident[tree.Edges[edge][1]].push_back(static_cast<int>(edge));
  }
  auto continues = [&](int node, int edge)
  {
    if (incident[node].size() != 2)
    {
      return -1;
    }
    const int next = incident[node][0] == edge ? incident[node][1] : incident[node][0];
    return tree.EdgeSegmentIds[next] == tree.EdgeSegmentIds[edge] ? next : -1;
  };
  std::vector<char> visited(tree.Edges.size(), 0);
  auto walk = [&](int start, int edge)
  {
    std::vector<vtkIdType> chain{ first + start };
    int node = start;
    const int chainSegment = tree.EdgeSegmentIds[edge];
    while (edge >= 0 && !visited[edge])
    {
      visited[edge] = 1;
      node = tree.Edges[edge][0] == node ? tree.Edges[edge][1] : tree.Edges[edge][0];
      chain.push_back(first + node);
      edge = continues(node, edge);
    }
    lines->InsertNextCell(static_cast<vtkIdType>(chain.size()), chain.data());
    branchId->InsertNextValue(global(chainSegment));
  };
  for (int node = 0; node < tree.GetNumberOfNodes(); ++node)
  {
    for (int edge : incident[node])
    {
      if (!visited[edge] && continues(node, edge) < 0)
      {
        walk(node, edge);
      }
    }
  }
  for (std::size_t edge = 0; edge < tree.Edges.size(); ++edge)
  {
    if (!visited[edge]) // only on cycles, which a tree has none of
    {
      walk(tree.Edges[edge][0], static_cast<int>(edge));
    }
  }
}

} // namespace meshskeleton
