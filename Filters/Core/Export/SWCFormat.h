// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file SWCFormat.h
 * @brief The skeleton as SWC, the neuron morphology format that NEURON, navis and skeletor read.
 *
 * One line per node, `id type x y z radius parent`, ids from 1, each node after its parent and
 * parent -1 at a root; `#` lines are comments. Each connected piece of the skeleton is one tree,
 * rooted at the center of its core (RootSkeletonGraph). The root has type 1 (soma) and every other
 * node type 3 (dendrite): SWC's types name neuron parts, which a skeleton has none of, and tools
 * split sections where the type changes. The segments are in the graph formats.
 */
#ifndef MeshSkeleton_SWCFormat_h
#define MeshSkeleton_SWCFormat_h

#include "SkeletonGraph.h"

#include <string>

namespace meshskeleton
{

/// The SWC text of `graph` rooted as `rooted` (every array of `graph` one value per node).
std::string FormatSWC(const SkeletonGraph& graph, const RootedSkeletonGraph& rooted);

} // namespace meshskeleton

#endif
