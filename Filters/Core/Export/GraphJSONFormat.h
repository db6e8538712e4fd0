// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file GraphJSONFormat.h
 * @brief The skeleton as a JSON node/edge list in networkx's node-link layout, which
 *        `networkx.node_link_graph` reads as it is.
 *
 * `{"directed": false, "multigraph": false, "graph": {...}, "nodes": [...], "links": [...]}`:
 * a node `{"id", "position": [x, y, z], "radius", "node_type", "segment", "component"}` per
 * skeleton point (id = the point's index), a link `{"source", "target", "branch", "length"}` per
 * edge (branch: the BranchId of its polyline; length: Euclidean).
 */
#ifndef MeshSkeleton_GraphJSONFormat_h
#define MeshSkeleton_GraphJSONFormat_h

#include "SkeletonGraph.h"

#include <string>

namespace meshskeleton
{

/// The JSON text of `graph` (every array one value per node or edge; finite numbers only).
std::string FormatGraphJSON(const SkeletonGraph& graph);

} // namespace meshskeleton

#endif
