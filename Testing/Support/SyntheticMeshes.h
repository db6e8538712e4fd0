// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file SyntheticMeshes.h
 * @brief Deterministic synthetic triangle meshes for tests and benchmarks (sphere, plane,
 * cylinder, torus, obtuse strip, disjoint spheres), all counter-clockwise seen from outside / from
 * +z.
 */
#ifndef MeshSkeleton_SyntheticMeshes_h
#define MeshSkeleton_SyntheticMeshes_h

#include "TriangleMesh.h"

#include <cstdint>

namespace meshskeleton
{
namespace synthetic
{

/// Unit icosphere (radius `radius`): icosahedron subdivided `level` times (each triangle into
/// four), vertices projected on the sphere. 10 * 4^level + 2 vertices: level 3 -> 642,
/// 5 -> 10242, 6 -> 40962, 7 -> 163842, 8 -> 655362, 9 -> 2621442.
TriangleMesh MakeIcosphere(int level, double radius = 1.0);

/// Icosphere whose vertices are moved tangentially by up to `jitter` times the local edge
/// length (uniform, deterministic `seed`) and reprojected: irregular, partly obtuse triangles.
TriangleMesh MakeJitteredIcosphere(
  int level, double jitter, std::uint32_t seed, double radius = 1.0);

/// Irregular triangulation of the unit square [0,1]^2 (z = 0): a grid of (numberOfColumns+1) x
/// (numberOfRows+1) vertices, interior vertices jittered by up to `jitter` (fraction of the
/// cell size, keep <= 0.3 so no triangle flips), each cell cut along a random diagonal.
TriangleMesh MakeIrregularPlane(
  int numberOfColumns, int numberOfRows, double jitter, std::uint32_t seed);

/// Open cylinder of axis z, z in [0, height], `numberAround` vertices per ring and
/// `numberAlong` + 1 rings; two boundary loops. Vertex (ring k, index i) is k * numberAround + i
/// at angle 2 pi i / numberAround (rings are not staggered).
TriangleMesh MakeOpenCylinder(double radius, double height, int numberAround, int numberAlong);

/// Torus of axis z, major radius `majorRadius`, minor radius `minorRadius`.
TriangleMesh MakeTorus(
  double majorRadius, double minorRadius, int numberAroundMajor, int numberAroundMinor);

/// Planar strip [0,width] x [0,height] made of flat isosceles triangles: rows of height
/// height / numberOfRows, odd rows staggered by half a cell. With a row height well below the
/// cell width the apex angles approach pi (strongly obtuse, negative cotangents), the classic
/// failure case of the extrinsic cotangent Laplacian.
TriangleMesh MakeObtuseStrip(int numberOfColumns, int numberOfRows, double width, double height);

/// Two icospheres of radius 1 and the given level, the second translated by (offset, 0, 0);
/// vertices [0, n) belong to the first, [n, 2n) to the second.
TriangleMesh MakeTwoSpheres(int level, double offset = 3.0);

} // namespace synthetic
} // namespace meshskeleton

#endif
