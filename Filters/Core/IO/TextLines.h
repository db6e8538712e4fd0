// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file TextLines.h
 * @brief The line and number reading that the text formats (OFF, OBJ, ASCII PLY and STL) share.
 */
#ifndef MeshSkeleton_TextLines_h
#define MeshSkeleton_TextLines_h

#include <cstddef>
#include <string_view>
#include <vector>

namespace meshskeleton
{

/// Walks a text line by line (ends "\n", "\r\n" or a lone "\r"), drops what follows the comment
/// character and blank lines, and remembers the number of the current line for error messages.
class TextLines
{
public:
  /// `comment`: the character that starts a comment, or '\0' for none.
  TextLines(std::string_view text, char comment);

  /// The next line with content, split into whitespace-separated tokens; false at the end.
  bool NextContentLine(std::vector<std::string_view>& tokens);

  /// The number (from 1) of the line NextContentLine returned last.
  long GetLineNumber() const { return this->LineNumber; }
  /// Bytes not yet scanned: an upper bound on what the rest of the text can describe.
  std::size_t GetRemainingBytes() const { return this->Text.size() - this->Position; }
  /// Where the scan is, as an offset into the text.
  std::size_t GetPosition() const { return this->Position; }

private:
  std::string_view Text;
  char Comment;
  std::size_t Position = 0;
  long LineNumber = 0;
};

/// `token` as a finite double (an optional '+' first); false for anything else, NaN and Inf
/// included.
bool ParseFiniteDouble(std::string_view token, double& value);

/// `token` as a decimal integer (an optional '+' first); false when it is not one or overflows.
bool ParseInteger(std::string_view token, long long& value);

/// `token`, shortened to at most 40 characters for an error message.
std::string_view Excerpt(std::string_view token);

/// How many elements of at least `minimumBytes` each `remainingBytes` can hold: what a parser may
/// reserve for a count read from a header, so that a corrupt count cannot exhaust memory.
std::size_t CapacityFor(long long count, std::size_t remainingBytes, std::size_t minimumBytes);

} // namespace meshskeleton

#endif
