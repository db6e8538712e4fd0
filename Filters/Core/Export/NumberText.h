// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file NumberText.h
 * @brief Numbers as the text formats write them: the shortest decimal that reads back to the same
 *        double, so that a written graph reads back exactly.
 */
#ifndef MeshSkeleton_NumberText_h
#define MeshSkeleton_NumberText_h

#include <string>

namespace meshskeleton
{

/// The shortest text of `value` that parses back to it ("0.25", "1e-07"); "nan", "inf", "-inf"
/// for the non-finite values, which the writers refuse before formatting.
std::string NumberText(double value);

} // namespace meshskeleton

#endif
