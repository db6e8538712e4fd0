// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file PLYParser.h
 * @brief Strict parser of Stanford PLY (ASCII, binary little- and big-endian).
 *
 * Read: the `x y z` properties of the `vertex` element and the `vertex_indices` (or
 * `vertex_index`) list of the `face` element; every other element and property is read past and
 * dropped. The header's counts are checked against the bytes after it before anything is
 * allocated; an ASCII element must be one line with exactly its values; a binary file must end
 * exactly after its last element; a coordinate must be finite and a face index in range. Anything
 * else is an error naming the line (ASCII) or the element (binary).
 */
#ifndef MeshSkeleton_PLYParser_h
#define MeshSkeleton_PLYParser_h

#include "PolygonMesh.h"

#include <string>
#include <string_view>

namespace meshskeleton
{

/// Parses the PLY `text` of the file `fileName` into `mesh`; false, with `error` set to one line
/// naming the file and the reason, when it is not valid PLY.
bool ParsePLY(
  std::string_view text, const std::string& fileName, PolygonMesh& mesh, std::string& error);

} // namespace meshskeleton

#endif
