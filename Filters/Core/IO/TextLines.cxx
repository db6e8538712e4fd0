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
  // One pass over each line's characters finds its end, its comment and its tokens: files of
  // millions of lines are read here.
  const char* const text = this->Text.data();
  const std::size_t size = this->Text.size();
  while (this->Position < size)
  {
    ++this->LineNumber;
    tokens.clear();
    std::size_t cursor = this->Position, first = std::string_view::npos;
    bool comment = false;
    for (; cursor < size && text[cursor] != '\n' && text[cursor] != '\r'; ++cursor)
    {
      const char c = text[cursor];
      if (comment)
      {
        continue;
      }
      const bool separator = IsSpace(c) || (c == this->Comment && c != '\0');
      comment = c == this->Comment && c != '\0';
      if (separator && first != std::string_view::npos)
      {
        tokens.push_back(this->Text.substr(first, cursor - first));
        first = std::string_view::npos;
      }
      else if (!separator && first == std::string_view::npos)
      {
        first = cursor;
      }
    }
    if (first != std::string_view::npos)
    {
      tokens.push_back(this->Text.substr(first, cursor - first));
    }
    this->Position = cursor;
    if (cursor < size)
    {
      const bool crlf = text[cursor] == '\r' && cursor + 1 < size && text[cursor + 1] == '\n';
      this->Position += crlf ? 2 : 1;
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
