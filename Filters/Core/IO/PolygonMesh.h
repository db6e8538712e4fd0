// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file PolygonMesh.h
 * @brief What the strict parsers read: points and polygons, exactly as in the file.
 */
#ifndef MeshSkeleton_PolygonMesh_h
#define MeshSkeleton_PolygonMesh_h

#include <cstddef>
#include <vector>

namespace meshskeleton
{

struct PolygonMesh
{
  /// x, y, z of each point in turn; every value finite.
  std::vector<double> Coordinates;
  /// Polygon i has the point ids Connectivity[Offsets[i]] .. Connectivity[Offsets[i + 1] - 1],
  /// each in [0, number of points).
  std::vector<long long> Offsets{ 0 };
  std::vector<long long> Connectivity;

  std::size_t GetNumberOfPoints() const { return this->Coordinates.size() / 3; }
  std::size_t GetNumberOfPolygons() const { return this->Offsets.size() - 1; }
  /// Ends the polygon whose ids were appended to Connectivity since the last call.
  void EndPolygon() { this->Offsets.push_back(static_cast<long long>(this->Connectivity.size())); }
};

} // namespace meshskeleton

#endif
