// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file TGFFormat.h
 * @brief The skeleton as TGF, the joints-and-bones graph that libigl (readTGF) and animation rigs
 *        read.
 *
 * One line per joint, `index x y z`, indices from 1 in the skeleton's point order; a line `#`;
 * then one line per bone, `parent child 1 0 0` (the flags: a bone, not a pseudo-edge, not a cage
 * edge), pointing away from the root of its tree (RootSkeletonGraph), as a rig's bones do. TGF has
 * no comments, and no radii.
 */
#ifndef MeshSkeleton_TGFFormat_h
#define MeshSkeleton_TGFFormat_h

#include "SkeletonGraph.h"

#include <string>

namespace meshskeleton
{

/// The TGF text of `graph` with its bones oriented by `rooted`.
std::string FormatTGF(const SkeletonGraph& graph, const RootedSkeletonGraph& rooted);

} // namespace meshskeleton

#endif
