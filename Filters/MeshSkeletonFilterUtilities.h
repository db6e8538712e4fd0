// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file MeshSkeletonFilterUtilities.h
 * @brief Glue between the VTK filters and the numerical cores (internal, not installed): the
 *        conversion of a vtkPolyData into the cores' TriangleMesh, and the vtkSMPTools
 *        parallel-for the cores take.
 */
#ifndef MeshSkeletonFilterUtilities_h
#define MeshSkeletonFilterUtilities_h

#include "Core/MultiSourceGeodesics.h"
#include "Core/TriangleMesh.h"

#include <string>

class vtkPolyData;

namespace meshskeleton
{

/// Copies the points and triangles of `input` into `mesh`. Fails, with `error` set, when the
/// input has no points, a cell that is not a triangle (run vtkMeshPreparation first), or more
/// points than the cores index (2^31 - 1).
bool ConvertToTriangleMesh(vtkPolyData* input, TriangleMesh& mesh, std::string& error);

/// A ParallelFor running on vtkSMPTools. VTK's default SMP backend is Sequential; when it is,
/// and VTK_SMP_BACKEND_IN_USE does not ask for it, this selects STDThread.
ParallelFor MakeSMPParallelFor();

} // namespace meshskeleton

#endif
