// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file STLParser.h
 * @brief Strict parser of STL, binary and ASCII.
 *
 * A binary file is 84 bytes (an 80-byte header, a 32-bit triangle count n) and 50 bytes per
 * triangle: it is read as binary exactly when its size is 84 + 50 n. Otherwise it must be ASCII
 * (`solid`, then `facet normal` / `outer loop` / three `vertex x y z` / `endloop` / `endfacet`
 * blocks, `endsolid`); a size that matches neither is refused with both figures. Points that are
 * exactly equal are merged, in the order they first appear (as vtkSTLReader does), so that the
 * triangles share their corners.
 */
#ifndef MeshSkeleton_STLParser_h
#define MeshSkeleton_STLParser_h

#include "PolygonMesh.h"

#include <string>
#include <string_view>

namespace meshskeleton
{

/// Parses the STL `text` of the file `fileName` into `mesh`; false, with `error` set to one line
/// naming the file (and the line, for ASCII) and the reason, when it is not valid STL.
bool ParseSTL(
  std::string_view text, const std::string& fileName, PolygonMesh& mesh, std::string& error);

} // namespace meshskeleton

#endif
