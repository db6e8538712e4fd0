// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file VoxelDilation.h
 * @brief A voxel mask grown by whole voxels. Used by the wrap of the repair stage, where a part
 *        thinner than the grid leaves a line of single voxels that the blur before the contour
 *        would take away (a thin leg or antenna of a box-built insect).
 */
#ifndef MeshSkeleton_VoxelDilation_h
#define MeshSkeleton_VoxelDilation_h

#include <array>
#include <vector>

namespace meshskeleton
{

/// `mask` (x fastest, then y, then z, `dimensions` voxels per axis) with every voxel within
/// `steps` voxels of a marked one, along the axes whose bit is set in `axes` (1 x, 2 y, 4 z),
/// marked too: a box of 2 steps + 1 voxels along those axes round each marked voxel (all three:
/// the 26-neighborhood). Nothing grows beyond the grid.
std::vector<unsigned char> DilateVoxels(const std::array<int, 3>& dimensions,
  const std::vector<unsigned char>& mask, int steps, int axes = 7);

} // namespace meshskeleton

#endif
