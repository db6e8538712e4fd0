// SPDX-License-Identifier: BSD-3-Clause
#include "SkeletonGraphConversion.h"

#include "SkeletonTree.h"
#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <utility>

namespace meshskeleton
{

namespace
{

/// The values of the named one-component array of `attributes`, or `count` times `fallback`.
template <typename T>
std::vector<T> ArrayValues(
  vtkDataSetAttributes* attributes, const char* name, vtkIdType offset, vtkIdType count, T fallback)
{
  std::vector<T> values(static_cast<std::size_t>(count), fallback);
  vtkDataArray* array = attributes->GetArray(name);
  if (array && array->GetNumberOfTuples() >= offset + count)
  {
    for (vtkIdType i = 0; i < count; ++i)
    {
      values[i] = static_cast<T>(array->GetComponent(offset + i, 0));
    }
  }
  return values;
}

} // namespace

bool ConvertToSkeletonGraph(vtkPolyData* skeleton, SkeletonGraph& graph, std::string& error)
{
  graph = SkeletonGraph();
  if (!skeleton || skeleton->GetNumberOfLines() == 0)
  {
    error = "the input has no lines: a skeleton is written from the skeleton output";
    return false;
  }
  if (skeleton->GetNumberOfPolys() > 0 || skeleton->GetNumberOfStrips() > 0)
  {
    error = "the input has " + std::to_string(skeleton->GetNumberOfPolys()) +
      " polygons: a mesh, not a skeleton";
    return false;
  }
  const vtkIdType n = skeleton->GetNumberOfPoints();
  graph.Points.resize(static_cast<std::size_t>(n));
  for (vtkIdType i = 0; i < n; ++i)
  {
    skeleton->GetPoint(i, graph.Points[i].data());
  }
  vtkPointData* pointData = skeleton->GetPointData();
  graph.Radii = ArrayValues<double>(pointData, "Radius", 0, n, 0.0);
  graph.SegmentIds = ArrayValues<int>(pointData, "SegmentId", 0, n, 0);
  graph.ComponentIds = ArrayValues<int>(pointData, "ComponentId", 0, n, 0);
  for (vtkIdType i = 0; i < n; ++i)
  {
    const auto& p = graph.Points[i];
    if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]) ||
      !std::isfinite(graph.Radii[i]))
    {
      error = "point " + std::to_string(i) + " has a non-finite coordinate or radius";
      return false;
    }
  }

  // Lines come after the vertices in the cell numbering of a vtkPolyData.
  const vtkIdType firstLine = skeleton->GetNumberOfVerts();
  const std::vector<int> lineBranches = ArrayValues<int>(
    skeleton->GetCellData(), "BranchId", firstLine, skeleton->GetNumberOfLines(), 0);
  std::set<std::pair<int, int>> seen;
  vtkCellArray* lines = skeleton->GetLines();
  vtkIdType count = 0;
  const vtkIdType* ids = nullptr;
  lines->InitTraversal();
  for (vtkIdType line = 0; lines->GetNextCell(count, ids); ++line)
  {
    for (vtkIdType k = 0; k + 1 < count; ++k)
    {
      const int a = static_cast<int>(ids[k]);
      const int b = static_cast<int>(ids[k + 1]);
      if (a != b && seen.insert({ std::min(a, b), std::max(a, b) }).second)
      {
        graph.Edges.push_back({ a, b });
        graph.EdgeBranchIds.push_back(lineBranches[line]);
      }
    }
  }

  std::vector<int> degrees(static_cast<std::size_t>(n), 0);
  for (const auto& edge : graph.Edges)
  {
    ++degrees[edge[0]];
    ++degrees[edge[1]];
  }
  graph.NodeTypes = ArrayValues<int>(pointData, "NodeType", 0, n, -1);
  for (vtkIdType i = 0; i < n; ++i)
  {
    if (graph.NodeTypes[i] < 0) // no NodeType array: the skeleton filters' rule
    {
      graph.NodeTypes[i] = degrees[i] <= 1 ? SkeletonNodeEnd
        : degrees[i] >= 3                  ? SkeletonNodeJunction
                                           : SkeletonNodeInterior;
    }
  }
  return true;
}

} // namespace meshskeleton
