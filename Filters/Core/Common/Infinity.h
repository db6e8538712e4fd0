// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file Infinity.h
 * @brief The distance of what is not reached: the cores mark unreachable vertices with +inf
 *        (the filters write NaN).
 */
#ifndef MeshSkeleton_Infinity_h
#define MeshSkeleton_Infinity_h

#include <limits>

namespace meshskeleton
{

constexpr double Infinity = std::numeric_limits<double>::infinity();

} // namespace meshskeleton

#endif
