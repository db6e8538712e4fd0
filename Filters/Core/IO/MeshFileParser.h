// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file MeshFileParser.h
 * @brief The formats the tools read, told by extension, and the strict parser of each.
 *
 * `.off`, `.obj`, `.ply` and `.stl` are parsed here (OFFParser.h, OBJParser.h, PLYParser.h,
 * STLParser.h); `.vtk` is checked here (LegacyVTKCheck.h) and read by VTK; `.vtp` is read by VTK.
 * The extension is compared without regard to case.
 */
#ifndef MeshSkeleton_MeshFileParser_h
#define MeshSkeleton_MeshFileParser_h

#include "PolygonMesh.h"

#include <string>
#include <string_view>

namespace meshskeleton
{

enum class MeshFileFormat
{
  Unsupported,
  OFF,
  OBJ,
  PLY,
  STL,
  LegacyVTK,
  XMLPolyData
};

/// The format of `fileName` from its extension.
MeshFileFormat FindMeshFileFormat(const std::string& fileName);

/// "off obj ply stl vtp vtk".
const char* GetSupportedMeshExtensions();

/// For the formats parsed here, `text` (the bytes of `fileName`) into `mesh`; for `.vtk`, the
/// check alone (`mesh` left empty). False, with `error` set to one line naming the file and the
/// reason, when the file is not valid, and for the formats not handled here.
bool ParseMeshFile(MeshFileFormat format, std::string_view text, const std::string& fileName,
  PolygonMesh& mesh, std::string& error);

} // namespace meshskeleton

#endif
