// SPDX-License-Identifier: BSD-3-Clause
#include "SegmentationArrays.h"

#include "DataArrays.h"
#include "TriangleMesh.h"
#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDoubleArray.h"
#include "vtkIntArray.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"

#include <cmath>
#include <limits>

namespace meshskeleton
{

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

} // namespace meshskeleton
