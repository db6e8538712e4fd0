// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file LegacyVTKCheck.h
 * @brief Checks a legacy VTK polydata file (`.vtk`) against its own sizes before VTK reads it.
 *
 * vtkPolyDataReader allocates what a count says before it reads the values, so a 150-byte file
 * can claim gigabytes. This walks the file's sections (points, cells in the layouts of versions
 * before and from 5.0, point and cell data: scalars, color scalars, lookup tables, vectors,
 * normals, texture coordinates, tensors, ids, fields, metadata) and checks, before anything is
 * allocated, that each block fits in the bytes that remain; that an ASCII block's values are
 * numbers; and that POINT_DATA and CELL_DATA count the points and cells there are. What it does
 * not know it leaves to VTK's reader (whose output the input gate then checks).
 */
#ifndef MeshSkeleton_LegacyVTKCheck_h
#define MeshSkeleton_LegacyVTKCheck_h

#include <string>
#include <string_view>

namespace meshskeleton
{

/// False, with `error` set to one line naming the file `fileName` and the reason, when the
/// legacy VTK `text` is not polydata or declares more than it holds.
bool CheckLegacyVTK(std::string_view text, const std::string& fileName, std::string& error);

} // namespace meshskeleton

#endif
