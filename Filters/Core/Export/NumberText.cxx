// SPDX-License-Identifier: BSD-3-Clause
#include "NumberText.h"

#include <charconv>

namespace meshskeleton
{

std::string NumberText(double value)
{
  char buffer[32]; // the longest shortest form of a double is 24 characters
  const auto result = std::to_chars(buffer, buffer + sizeof(buffer), value);
  return std::string(buffer, result.ptr);
}

} // namespace meshskeleton
