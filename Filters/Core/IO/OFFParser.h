// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file OFFParser.h
 * @brief Strict parser of Object File Format (OFF) text, as used by the Princeton Shape and
 *        Segmentation Benchmarks and TOSCA.
 *
 * Accepted: the `OFF` keyword followed by the counts `vertices faces [edges]` on the same line or
 * on a later one; `#` comments and blank lines anywhere; lines ended by "\n", "\r\n" or "\r". One
 * vertex per line: `x y z`, then the columns its keyword announces (`N`: a normal, `ST`: texture
 * coordinates, `C`: a color of 3 or 4 components; a color may also follow in plain OFF). One face
 * per line: `n i_1 ... i_n` (n >= 3), then an optional color (1, 3 or 4 values). The variants
 * `COFF`, `NOFF`, `CNOFF`, `STOFF` and their combinations are read with these columns ignored;
 * `4OFF`, `nOFF` and `OFF BINARY` are refused by name.
 *
 * Everything else is an error naming the line: a token that is not a number, a vertex line with
 * the wrong number of columns (several vertices on one line, or a count that is off by some), a
 * face of fewer than 3 vertices or with an index out of range, a file that ends early, and
 * content after the last face. A count read from the header reserves no more memory than the
 * rest of the file can describe.
 */
#ifndef MeshSkeleton_OFFParser_h
#define MeshSkeleton_OFFParser_h

#include "PolygonMesh.h"

#include <string>
#include <string_view>

namespace meshskeleton
{

/// Parses the OFF `text` of the file `fileName` (named in the messages) into `mesh`; false, with
/// `error` set to one line naming the file, the line and the reason, when it is not valid OFF.
bool ParseOFF(
  std::string_view text, const std::string& fileName, PolygonMesh& mesh, std::string& error);

/// True when the first keyword of `text` is one of the OFF variants that ParseOFF reads.
bool HasReadableOFFKeyword(std::string_view text);

} // namespace meshskeleton

#endif
