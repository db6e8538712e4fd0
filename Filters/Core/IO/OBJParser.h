// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file OBJParser.h
 * @brief Strict parser of the geometry of Wavefront OBJ text.
 *
 * Read: `v x y z [w]` (or `v x y z r g b`, a vertex color), `f` with corners `i`, `i/t`, `i//n`
 * or `i/t/n` (indices from 1, negative ones counted back from the last vertex), and a `\` at the
 * end of a line continuing it. Texture coordinates, normals, groups, materials, smoothing, lines
 * and points are skipped; their numbers are still checked. A coordinate that is not a finite
 * number, a corner index 0 or beyond the vertices read so far, or a face of fewer than 3 corners
 * is an error naming the line.
 */
#ifndef MeshSkeleton_OBJParser_h
#define MeshSkeleton_OBJParser_h

#include "PolygonMesh.h"

#include <string>
#include <string_view>

namespace meshskeleton
{

/// Parses the OBJ `text` of the file `fileName` into `mesh`; false, with `error` set to one line
/// naming the file, the line and the reason, when its geometry is not valid.
bool ParseOBJ(
  std::string_view text, const std::string& fileName, PolygonMesh& mesh, std::string& error);

} // namespace meshskeleton

#endif
