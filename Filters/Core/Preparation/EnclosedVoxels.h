// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file EnclosedVoxels.h
 * @brief The solid a voxelized surface bounds: every voxel that cannot be reached from the grid's
 *        border without crossing the surface. Used by the wrap of the repair stage, where the
 *        surface is a soup of parts whose union has no consistent inside test of its own.
 */
#ifndef MeshSkeleton_EnclosedVoxels_h
#define MeshSkeleton_EnclosedVoxels_h

#include <array>
#include <vector>

namespace meshskeleton
{

/// 1 for the voxels of `surface` (x fastest, then y, then z, `dimensions` voxels per axis) and
/// those they enclose, 0 for the voxels connected to the border through 6-neighbors outside the
/// surface.
std::vector<unsigned char> FillEnclosedVoxels(
  const std::array<int, 3>& dimensions, const std::vector<unsigned char>& surface);

} // namespace meshskeleton

#endif
