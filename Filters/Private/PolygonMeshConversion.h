// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file PolygonMeshConversion.h
 * @brief What the strict parsers read, as vtkPolyData (internal to MeshSkeleton::Filters).
 */
#ifndef MeshSkeleton_PolygonMeshConversion_h
#define MeshSkeleton_PolygonMeshConversion_h

#include "PolygonMesh.h"

class vtkPolyData;

namespace meshskeleton
{

/// Sets the points (double precision) and polygons of `output` to those of `mesh`.
void CopyToPolyData(const PolygonMesh& mesh, vtkPolyData* output);

} // namespace meshskeleton

#endif
