// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file OFFWriting.h
 * @brief Writes a vtkPolyData's points and polygons as an OFF file, for the shape generators
 *        (the tests make their meshes at run time: none is stored in the repository).
 */
#ifndef MeshSkeleton_OFFWriting_h
#define MeshSkeleton_OFFWriting_h

#include <string>

class vtkPolyData;

namespace meshskeleton
{
namespace synthetic
{

/// Writes `mesh` to `fileName` (9 significant digits); false when the file could not be written.
bool WriteOFFFile(vtkPolyData* mesh, const std::string& fileName);

} // namespace synthetic
} // namespace meshskeleton

#endif
