// SPDX-License-Identifier: BSD-3-Clause
#include "TextLines.h"

#include <algorithm>
#include <charconv>
#include <cmath>

namespace meshskeleton
{

namespace
{

bool IsSpace(char c)
{
  return c == ' ' || c == '\t' || c == '\v' || c == '\f';
}

std::string_view WithoutPlus(std::string_view token)
{
  if (!token.empty() && token.front() == '+')
  {
    token.remove_prefix(1);
  }
  return token;
}

} // namespace

TextLines::TextLines(std::string_view text, char comment)
  : Text(text)
  , Comment(comment)
{
  // A UTF-8 byte order mark is not part of the first keyword.
  if (this->Text.substr(0, 3) == "\xEF\xBB\xBF")
  {
    this->Position = 3;
  }
}

bool TextLines::NextContentLine(std::vector<std::string_view>& tokens)
{
  while (this->Position < this->Text.size())
  {
    const std::size_t stop = this->Text.find_first_of("\r\n", this->Position);
    const std::size_t end = stop == std::string_view::npos ? this->Text.size() : stop;
    std::string_view line = this->Text.substr(this->Position, end - this->Position);
    this->Position = end;
    if (this->Position < this->Text.size())
    {
      const bool crlf = this->Text[this->Position] == '\r' &&
        this->Position + 1 < this->Text.size() && this->Text[this->Position + 1] == '\n';
      this->Position += crlf ? 2 : 1;
    }
    ++this->LineNumber;
    if (this->Comment != '\0')
    {
      line = line.substr(0, line.find(this->Comment));
    }
    tokens.clear();
    std::size_t cursor = 0;
    while (cursor < line.size())
    {
      while (cursor < line.size() && IsSpace(line[cursor]))
      {
        ++cursor;
      }
      const std::size_t first = cursor;
      while (cursor < line.size() && !IsSpace(line[cursor]))
      {
        ++cursor;
      }
      if (cursor > first)
      {
        tokens.push_back(line.substr(first, cursor - first));
      }
    }
    if (!tokens.empty())
    {
      return true;
    }
  }
  return false;
}

bool ParseFiniteDouble(std::string_view token, double& value)
{
  token = WithoutPlus(token);
  const char* last = token.data() + token.size();
  const auto result = std::from_chars(token.data(), last, value);
  return result.ec == std::errc() && result.ptr == last && std::isfinite(value);
}

bool ParseInteger(std::string_view token, long long& value)
{
  token = WithoutPlus(token);
  const char* last = token.data() + token.size();
  const auto result = std::from_chars(token.data(), last, value);
  return result.ec == std::errc() && result.ptr == last;
}

std::string_view Excerpt(std::string_view token)
{
  return token.substr(0, 40);
}

std::size_t CapacityFor(long long count, std::size_t remainingBytes, std::size_t minimumBytes)
{
  if (count <= 0)
  {
    return 0;
  }
  return std::min(static_cast<std::size_t>(count), remainingBytes / minimumBytes + 1);
}

} // namespace meshskeleton
