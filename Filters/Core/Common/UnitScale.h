// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file UnitScale.h
 * @brief Scale-free numerics: the power of two that brings coordinates into [-1, 1].
 *
 * The preparation and the pipeline work on coordinates multiplied by 2^k, where k puts the
 * largest magnitude in [0.5, 1), and map their results back by 2^-k. Multiplying by a power of two
 * is exact both ways (short of the subnormal range), so a mesh already of unit size gives the same
 * bits, while a mesh of size 1e-200 or 1e150 no longer underflows areas or overflows squared
 * lengths. Coordinates are not translated: a translation is not exact, and a mesh far from the
 * origin relative to its size has lost its precision in the file already.
 */
#ifndef MeshSkeleton_UnitScale_h
#define MeshSkeleton_UnitScale_h

#include <cmath>

namespace meshskeleton
{

/// The exponent k with 2^k * `largestMagnitude` in [0.5, 1); 0 when it is 0 or not finite.
inline int UnitScaleExponent(double largestMagnitude)
{
  if (!(largestMagnitude > 0.0) || !std::isfinite(largestMagnitude))
  {
    return 0;
  }
  int exponent = 0;
  std::frexp(largestMagnitude, &exponent);
  return -exponent;
}

} // namespace meshskeleton

#endif
