// SPDX-License-Identifier: BSD-3-Clause
#include "EnclosedVoxels.h"

#include <cstdint>

namespace meshskeleton
{

std::vector<unsigned char> FillEnclosedVoxels(
  const std::array<int, 3>& dimensions, const std::vector<unsigned char>& surface)
{
  const std::int64_t nx = dimensions[0], ny = dimensions[1], nz = dimensions[2];
  std::vector<unsigned char> solid(surface.size(), 1);
  std::vector<std::int64_t> front;
  auto reach = [&](std::int64_t i, std::int64_t j, std::int64_t k)
  {
    const std::int64_t index = i + nx * (j + ny * k);
    if (solid[index] && !surface[index])
    {
      solid[index] = 0;
      front.push_back(index);
    }
  };
  for (std::int64_t k = 0; k < nz; ++k)
  {
    for (std::int64_t j = 0; j < ny; ++j)
    {
      for (std::int64_t i = 0; i < nx; ++i)
      {
        if (i == 0 || j == 0 || k == 0 || i == nx - 1 || j == ny - 1 || k == nz - 1)
        {
          reach(i, j, k);
        }
      }
    }
  }
  while (!front.empty())
  {
    const std::int64_t index = front.back();
    front.pop_back();
    const std::int64_t i = index % nx, j = (index / nx) % ny, k = index / (nx * ny);
    if (i > 0)
      reach(i - 1, j, k);
    if (i + 1 < nx)
      reach(i + 1, j, k);
    if (j > 0)
      reach(i, j - 1, k);
    if (j + 1 < ny)
      reach(i, j + 1, k);
    if (k > 0)
      reach(i, j, k - 1);
    if (k + 1 < nz)
      reach(i, j, k + 1);
  }
  return solid;
}

} // namespace meshskeleton
