// SPDX-License-Identifier: BSD-3-Clause
#include "VoxelDilation.h"

#include <algorithm>
#include <cstdint>

namespace meshskeleton
{

std::vector<unsigned char> DilateVoxels(
  const std::array<int, 3>& dimensions, const std::vector<unsigned char>& mask, int steps, int axes)
{
  // The box is separable: grow along each axis in turn, a window of 2 steps + 1 voxels.
  std::vector<unsigned char> grown = mask;
  if (steps <= 0)
  {
    return grown;
  }
  const std::int64_t size[3] = { dimensions[0], dimensions[1], dimensions[2] };
  const std::int64_t stride[3] = { 1, size[0], size[0] * size[1] };
  std::vector<unsigned char> line;
  for (int axis = 0; axis < 3; ++axis)
  {
    if (!(axes & (1 << axis)))
    {
      continue;
    }
    const int a = (axis + 1) % 3, b = (axis + 2) % 3;
    const std::int64_t n = size[axis];
    line.resize(static_cast<std::size_t>(n));
    for (std::int64_t j = 0; j < size[b]; ++j)
    {
      for (std::int64_t i = 0; i < size[a]; ++i)
      {
        const std::int64_t start = i * stride[a] + j * stride[b];
        for (std::int64_t k = 0; k < n; ++k)
        {
          line[k] = grown[start + k * stride[axis]];
        }
        // The distance to the nearest marked voxel before and after each voxel, capped.
        std::int64_t last = -static_cast<std::int64_t>(steps) - 1;
        for (std::int64_t k = 0; k < n; ++k)
        {
          if (line[k])
          {
            last = k;
          }
          if (k - last <= steps)
          {
            grown[start + k * stride[axis]] = 1;
          }
        }
        last = n + steps;
        for (std::int64_t k = n - 1; k >= 0; --k)
        {
          if (line[k])
          {
            last = k;
          }
          if (last - k <= steps)
          {
            grown[start + k * stride[axis]] = 1;
          }
        }
      }
    }
  }
  return grown;
}

} // namespace meshskeleton
