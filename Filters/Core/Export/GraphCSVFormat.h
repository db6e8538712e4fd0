// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file GraphCSVFormat.h
 * @brief The skeleton as two CSV tables, nodes and edges, as graph tools (Gephi, pandas,
 *        igraph) import them.
 *
 * Nodes: `id,x,y,z,radius,node_type,segment,component`, one row per skeleton point (id = its
 * index). Edges: `source,target,branch,length`, one row per edge. The edges go beside the nodes'
 * file: `skeleton.csv` -> `skeleton-edges.csv` (GraphCSVEdgesFileName).
 */
#ifndef MeshSkeleton_GraphCSVFormat_h
#define MeshSkeleton_GraphCSVFormat_h

#include "SkeletonGraph.h"

#include <string>

namespace meshskeleton
{

/// The nodes' table of `graph`, with its header line.
std::string FormatGraphCSVNodes(const SkeletonGraph& graph);
/// The edges' table of `graph`, with its header line.
std::string FormatGraphCSVEdges(const SkeletonGraph& graph);
/// The edges' file beside the nodes' file `nodesFileName`: its name without a final ".csv", then
/// "-edges.csv".
std::string GraphCSVEdgesFileName(const std::string& nodesFileName);

} // namespace meshskeleton

#endif
