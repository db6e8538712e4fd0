// SPDX-License-Identifier: BSD-3-Clause
#include "GraphJSONFormat.h"

#include "NumberText.h"

#include <sstream>

namespace meshskeleton
{

std::string FormatGraphJSON(const SkeletonGraph& graph)
{
  std::ostringstream text;
  text << "{\"directed\": false, \"multigraph\": false,\n"
       << " \"graph\": {\"name\": \"curve skeleton\", \"written_by\": \"MeshSkeleton\", "
       << "\"node_type\": {\"0\": \"interior\", \"1\": \"end\", \"2\": \"junction\"}},\n"
       << " \"nodes\": [";
  for (int node = 0; node < graph.GetNumberOfNodes(); ++node)
  {
    const auto& point = graph.Points[node];
    text << (node > 0 ? ",\n  " : "\n  ") << "{\"id\": " << node << ", \"position\": ["
         << NumberText(point[0]) << ", " << NumberText(point[1]) << ", " << NumberText(point[2])
         << "], \"radius\": " << NumberText(graph.Radii[node])
         << ", \"node_type\": " << graph.NodeTypes[node]
         << ", \"segment\": " << graph.SegmentIds[node]
         << ", \"component\": " << graph.ComponentIds[node] << "}";
  }
  text << "],\n \"links\": [";
  for (int edge = 0; edge < graph.GetNumberOfEdges(); ++edge)
  {
    text << (edge > 0 ? ",\n  " : "\n  ") << "{\"source\": " << graph.Edges[edge][0]
         << ", \"target\": " << graph.Edges[edge][1]
         << ", \"branch\": " << graph.EdgeBranchIds[edge]
         << ", \"length\": " << NumberText(graph.GetEdgeLength(edge)) << "}";
  }
  text << "]}\n";
  return text.str();
}

} // namespace meshskeleton
