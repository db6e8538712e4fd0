// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file MeshConversion.h
 * @brief The filters' input as the cores' TriangleMesh (internal to MeshSkeleton::Filters).
 */
#ifndef MeshSkeleton_MeshConversion_h
#define MeshSkeleton_MeshConversion_h

#include "TriangleMesh.h"

#include <string>

class vtkPolyData;

namespace meshskeleton
{

/// Copies the points and triangles of `input` into `mesh`. Fails, with `error` set, when the
/// input has no points, a cell that is not a triangle (run vtkMeshPreparation first), or more
/// points than the cores index (2^31 - 1).
bool ConvertToTriangleMesh(vtkPolyData* input, TriangleMesh& mesh, std::string& error);

} // namespace meshskeleton

#endif
