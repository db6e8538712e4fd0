// SPDX-License-Identifier: BSD-3-Clause
#include "GraphCSVFormat.h"

#include "NumberText.h"

#include <sstream>

namespace meshskeleton
{

std::string FormatGraphCSVNodes(const SkeletonGraph& graph)
{
  std::ostringstream text;
  text << "id,x,y,z,radius,node_type,segment,component\n";
  for (int node = 0; node < graph.GetNumberOfNodes(); ++node)
  {
    const auto& point = graph.Points[node];
    text << node << ',' << NumberText(point[0]) << ',' << NumberText(point[1]) << ','
         << NumberText(point[2]) << ',' << NumberText(graph.Radii[node]) << ','
         << graph.NodeTypes[node] << ',' << graph.SegmentIds[node] << ','
         << graph.ComponentIds[node] << '\n';
  }
  return text.str();
}

std::string FormatGraphCSVEdges(const SkeletonGraph& graph)
{
  std::ostringstream text;
  text << "source,target,branch,length\n";
  for (int edge = 0; edge < graph.GetNumberOfEdges(); ++edge)
  {
    text << graph.Edges[edge][0] << ',' << graph.Edges[edge][1] << ',' << graph.EdgeBranchIds[edge]
         << ',' << NumberText(graph.GetEdgeLength(edge)) << '\n';
  }
  return text.str();
}

std::string GraphCSVEdgesFileName(const std::string& nodesFileName)
{
  const std::string extension = ".csv";
  const bool hasExtension = nodesFileName.size() >= extension.size() &&
    nodesFileName.compare(nodesFileName.size() - extension.size(), extension.size(), extension) ==
      0;
  return (hasExtension ? nodesFileName.substr(0, nodesFileName.size() - extension.size())
                       : nodesFileName) +
    "-edges.csv";
}

} // namespace meshskeleton
