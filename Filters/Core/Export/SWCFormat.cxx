// SPDX-License-Identifier: BSD-3-Clause
#include "SWCFormat.h"

#include "NumberText.h"

#include <sstream>

namespace meshskeleton
{

namespace
{
constexpr int SWCSoma = 1;
constexpr int SWCDendrite = 3;
} // namespace

std::string FormatSWC(const SkeletonGraph& graph, const RootedSkeletonGraph& rooted)
{
  std::ostringstream text;
  text << "# curve skeleton written by MeshSkeleton\n"
       << "# " << rooted.Roots.size()
       << " tree(s), each rooted (type 1) at the center of its core\n"
       << "# id type x y z radius parent\n";
  std::vector<int> swcId(graph.Points.size(), -1);
  int next = 1;
  for (int node : rooted.Order)
  {
    swcId[node] = next++;
    const int parent = rooted.Parents[node];
    const auto& point = graph.Points[node];
    text << swcId[node] << ' ' << (parent < 0 ? SWCSoma : SWCDendrite) << ' '
         << NumberText(point[0]) << ' ' << NumberText(point[1]) << ' ' << NumberText(point[2])
         << ' ' << NumberText(graph.Radii[node]) << ' ' << (parent < 0 ? -1 : swcId[parent])
         << '\n';
  }
  return text.str();
}

} // namespace meshskeleton
