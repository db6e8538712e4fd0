// SPDX-License-Identifier: BSD-3-Clause
#include "MeshSkeletonFilterUtilities.h"

#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkCellData.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"

#include <cmath>
#include <cstdlib>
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
  if (input->GetNumberOfPolys() == 0 || input->GetNumberOfStrips() > 0 ||
    input->GetNumberOfLines() > 0 || input->GetNumberOfVerts() > 0)
  {
    error = "The input must be a triangle mesh (polygons only); run vtkMeshPreparation first.";
    return false;
  }
  std::vector<Eigen::Vector3d> points(static_cast<std::size_t>(input->GetNumberOfPoints()));
  for (vtkIdType i = 0; i < input->GetNumberOfPoints(); ++i)
  {
    input->GetPoint(i, points[static_cast<std::size_t>(i)].data());
  }
  std::vector<std::array<int, 3>> triangles;
  triangles.reserve(static_cast<std::size_t>(input->GetNumberOfPolys()));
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

ParallelFor MakeSMPParallelFor()
{
  if (!std::getenv("VTK_SMP_BACKEND_IN_USE") &&
    std::string(vtkSMPTools::GetBackend()) == "Sequential")
  {
    vtkSMPTools::SetBackend("STDThread");
  }
  return [](std::int64_t begin, std::int64_t end,
           const std::function<void(std::int64_t, std::int64_t)>& body)
  {
    // Grain 1: rows (one geodesic solve each) are expensive and of uneven cost.
    vtkSMPTools::For(
      begin, end, 1, [&body](std::int64_t first, std::int64_t last) { body(first, last); });
  };
}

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

GeodesicMethod ToGeodesicMethod(int method)
{
  switch (method)
  {
    case 0:
      return GeodesicMethod::Dijkstra;
    case 2:
      return GeodesicMethod::Exact;
    case 3:
      return GeodesicMethod::FastMarching;
    default:
      return GeodesicMethod::Heat;
  }
}

SegmentationArrays::SegmentationArrays(int numberOfVertices, int numberOfTriangles)
  : SegmentId(numberOfVertices, -1)
  , FeaturePoint(numberOfVertices, 0)
  , ConnectingRing(numberOfVertices, 0)
  , GeodesicSum(numberOfVertices, 0.0)
  , CellSegmentId(numberOfTriangles, -1)
{
}

void StoreSegmentation(const ProminentSegmentationResult& segmentation,
  const std::vector<int>& vertices, const std::vector<int>& triangles, int branchOffset,
  SegmentationArrays& arrays, const Eigen::MatrixX3d* embedding)
{
  if (embedding && embedding->rows() == static_cast<Eigen::Index>(vertices.size()))
  {
    if (arrays.EmbeddedCoordinates.empty())
    {
      arrays.EmbeddedCoordinates.assign(
        3 * arrays.SegmentId.size(), std::numeric_limits<double>::quiet_NaN());
    }
    for (std::size_t k = 0; k < vertices.size(); ++k)
    {
      for (int c = 0; c < 3; ++c)
      {
        arrays.EmbeddedCoordinates[3 * static_cast<std::size_t>(vertices[k]) + c] =
          (*embedding)(static_cast<Eigen::Index>(k), c);
      }
    }
  }
  auto global = [branchOffset](int segment) { return segment > 0 ? segment + branchOffset : 0; };
  for (std::size_t k = 0; k < vertices.size(); ++k)
  {
    const int vertex = vertices[k];
    arrays.SegmentId[vertex] = global(segmentation.SegmentIds[k]);
    arrays.FeaturePoint[vertex] = segmentation.FeaturePointFlags[k];
    arrays.ConnectingRing[vertex] = global(segmentation.ConnectingRing[k]);
    arrays.GeodesicSum[vertex] = segmentation.GeodesicSums[k];
  }
  for (std::size_t k = 0; k < triangles.size(); ++k)
  {
    arrays.CellSegmentId[triangles[k]] = global(segmentation.TriangleSegmentIds[k]);
  }
  for (std::size_t i = 0; i < segmentation.FeaturePointIds.size(); ++i)
  {
    arrays.FeaturePointIds.push_back(vertices[segmentation.FeaturePointIds[i]]);
    arrays.FeaturePointSegments.push_back(branchOffset + static_cast<int>(i) + 1);
    arrays.FeaturePointSums.push_back(segmentation.FeaturePointSums[i]);
  }
}

namespace
{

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

} // namespace

void WriteFeaturePoints(
  const TriangleMesh& mesh, const SegmentationArrays& arrays, vtkPolyData* featurePoints)
{
  vtkNew<vtkPoints> positions;
  positions->SetDataTypeToDouble();
  vtkNew<vtkCellArray> vertices;
  for (int vertex : arrays.FeaturePointIds)
  {
    const vtkIdType id = positions->InsertNextPoint(mesh.GetPoint(vertex).data());
    vertices->InsertNextCell(1, &id);
  }
  featurePoints->SetPoints(positions);
  featurePoints->SetVerts(vertices);
  AddArray<vtkIntArray>(featurePoints->GetPointData(), "PointId", arrays.FeaturePointIds);
  AddArray<vtkIntArray>(featurePoints->GetPointData(), "SegmentId", arrays.FeaturePointSegments);
  AddArray<vtkDoubleArray>(featurePoints->GetPointData(), "GeodesicSum", arrays.FeaturePointSums);
}

Eigen::MatrixX3d ReadEmbeddedCoordinates(vtkPolyData* mesh, const std::vector<int>& vertices)
{
  vtkDataArray* array = mesh->GetPointData()->GetArray("EmbeddedCoordinates");
  if (!array || array->GetNumberOfComponents() != 3 ||
    array->GetNumberOfTuples() != mesh->GetNumberOfPoints())
  {
    return Eigen::MatrixX3d();
  }
  Eigen::MatrixX3d rows(static_cast<Eigen::Index>(vertices.size()), 3);
  for (std::size_t k = 0; k < vertices.size(); ++k)
  {
    double value[3];
    array->GetTuple(vertices[k], value);
    if (!std::isfinite(value[0]) || !std::isfinite(value[1]) || !std::isfinite(value[2]))
    {
      return Eigen::MatrixX3d();
    }
    rows.row(static_cast<Eigen::Index>(k)) << value[0], value[1], value[2];
  }
  return rows;
}

void AddSegmentationArrays(vtkPolyData* mesh, const SegmentationArrays& arrays)
{
  if (!arrays.EmbeddedCoordinates.empty())
  {
    vtkNew<vtkDoubleArray> embedded;
    embedded->SetName("EmbeddedCoordinates");
    embedded->SetNumberOfComponents(3);
    embedded->SetNumberOfTuples(static_cast<vtkIdType>(arrays.SegmentId.size()));
    for (std::size_t i = 0; i < arrays.EmbeddedCoordinates.size(); ++i)
    {
      embedded->SetValue(static_cast<vtkIdType>(i), arrays.EmbeddedCoordinates[i]);
    }
    mesh->GetPointData()->AddArray(embedded);
  }
  AddArray<vtkIntArray>(mesh->GetPointData(), "SegmentId", arrays.SegmentId);
  AddArray<vtkIntArray>(mesh->GetPointData(), "FeaturePoint", arrays.FeaturePoint);
  AddArray<vtkIntArray>(mesh->GetPointData(), "ConnectingRing", arrays.ConnectingRing);
  AddArray<vtkDoubleArray>(mesh->GetPointData(), "GeodesicSum", arrays.GeodesicSum);
  AddArray<vtkIntArray>(mesh->GetCellData(), "SegmentId", arrays.CellSegmentId);
  mesh->GetPointData()->SetActiveScalars("SegmentId");
}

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
