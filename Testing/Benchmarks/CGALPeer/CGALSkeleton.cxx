// SPDX-License-Identifier: BSD-3-Clause
// The peer of BenchmarkScaling.py: reads a closed triangle mesh (OFF), computes its curve skeleton
// with CGAL's Mean_curvature_flow_skeletonization and its default parameters, writes the skeleton's
// edges as CGAL's examples do (one "2 x y z x y z" line per edge) and prints one JSON line: the
// vertices, the seconds of reading and of the skeleton, the skeleton's nodes, edges and ends.
// usage: CGALSkeleton MESH.off SKELETON.polylines.txt
#include <CGAL/Mean_curvature_flow_skeletonization.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>
#include <boost/graph/adjacency_list.hpp>
#include <chrono>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <limits>

namespace
{
using Kernel = CGAL::Simple_cartesian<double>;
using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;
using Skeletonization = CGAL::Mean_curvature_flow_skeletonization<Mesh>;

double SecondsSince(std::chrono::steady_clock::time_point start)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}
} // namespace

int main(int argc, char* argv[])
{
  if (argc != 3)
  {
    std::cerr << "usage: CGALSkeleton MESH.off SKELETON.polylines.txt\n";
    return 2;
  }
  const auto start = std::chrono::steady_clock::now();
  Mesh mesh;
  std::ifstream input(argv[1]);
  if (!input || !CGAL::IO::read_OFF(input, mesh) || !CGAL::is_triangle_mesh(mesh) ||
    !CGAL::is_closed(mesh))
  {
    std::cerr << "CGALSkeleton: " << argv[1] << " is not a readable closed triangle mesh\n";
    return 1;
  }
  const double readSeconds = SecondsSince(start);

  const auto skeletonStart = std::chrono::steady_clock::now();
  Skeletonization::Skeleton skeleton;
  Skeletonization skeletonization(mesh);
  skeletonization(skeleton);
  const double skeletonSeconds = SecondsSince(skeletonStart);

  std::ofstream output(argv[2]);
  output << std::setprecision(std::numeric_limits<double>::max_digits10);
  int ends = 0;
  for (const auto vertex : CGAL::make_range(vertices(skeleton)))
  {
    ends += degree(vertex, skeleton) == 1 ? 1 : 0;
  }
  for (const auto edge : CGAL::make_range(edges(skeleton)))
  {
    const auto& a = skeleton[source(edge, skeleton)].point;
    const auto& b = skeleton[target(edge, skeleton)].point;
    output << "2 " << a << " " << b << "\n";
  }
  if (!output)
  {
    std::cerr << "CGALSkeleton: cannot write " << argv[2] << "\n";
    return 4;
  }
  std::cout << "{\"vertices\": " << mesh.number_of_vertices()
            << ", \"read_seconds\": " << readSeconds
            << ", \"skeleton_seconds\": " << skeletonSeconds
            << ", \"skeleton_nodes\": " << num_vertices(skeleton)
            << ", \"skeleton_edges\": " << num_edges(skeleton) << ", \"ends\": " << ends << "}\n";
  return 0;
}
