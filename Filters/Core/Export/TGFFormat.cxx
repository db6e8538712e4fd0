// SPDX-License-Identifier: BSD-3-Clause
#include "TGFFormat.h"

#include "NumberText.h"

#include <sstream>

namespace meshskeleton
{

std::string FormatTGF(const SkeletonGraph& graph, const RootedSkeletonGraph& rooted)
{
  std::ostringstream text;
  for (int node = 0; node < graph.GetNumberOfNodes(); ++node)
  {
    const auto& point = graph.Points[node];
    text << node + 1 << ' ' << NumberText(point[0]) << ' ' << NumberText(point[1]) << ' '
         << NumberText(point[2]) << '\n';
  }
  text << "#\n";
  for (int node : rooted.Order)
  {
    if (rooted.Parents[node] >= 0)
    {
      text << rooted.Parents[node] + 1 << ' ' << node + 1 << " 1 0 0\n";
    }
  }
  return text.str();
}

} // namespace meshskeleton
