// SPDX-License-Identifier: BSD-3-Clause
#include "LegacyVTKCheck.h"

#include "TextLines.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

namespace meshskeleton
{

namespace
{

std::string Lower(std::string_view text)
{
  std::string lower(text);
  std::transform(lower.begin(), lower.end(), lower.begin(),
    [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return lower;
}

/// `value`, a count that may exceed any integer type, as decimal text.
std::string Figure(double value)
{
  char text[64];
  std::snprintf(text, sizeof(text), "%.0f", value);
  return text;
}

/// Bytes per binary value of a legacy type name; 0 for `bit` (packed), -1 when unknown.
int TypeSize(const std::string& type)
{
  if (type == "bit")
  {
    return 0;
  }
  if (type == "unsigned_char" || type == "char" || type == "signed_char" || type == "vtktypeint8" ||
    type == "vtktypeuint8")
  {
    return 1;
  }
  if (type == "unsigned_short" || type == "short" || type == "vtktypeint16" ||
    type == "vtktypeuint16")
  {
    return 2;
  }
  // vtkIdType is written as a 32-bit int by the legacy writer.
  if (type == "unsigned_int" || type == "int" || type == "float" || type == "vtkidtype" ||
    type == "vtktypeint32" || type == "vtktypeuint32")
  {
    return 4;
  }
  if (type == "unsigned_long" || type == "long" || type == "double" || type == "vtktypeint64" ||
    type == "vtktypeuint64")
  {
    return 8;
  }
  return -1;
}

/// Reads the file as VTK's reader does: whitespace-separated keywords, and blocks of values
/// that are tokens (ASCII) or raw bytes after the keyword's line (binary).
class LegacyWalker
{
public:
  explicit LegacyWalker(std::string_view text)
    : Text(text)
  {
  }

  void SetPosition(std::size_t position) { this->Position = std::min(position, this->Text.size()); }
  void SetBinary(bool binary) { this->BinaryBlocks = binary; }
  bool IsBinary() const { return this->BinaryBlocks; }

  /// The next whitespace-separated token; empty at the end.
  std::string_view NextToken()
  {
    while (this->Position < this->Text.size() &&
      std::isspace(static_cast<unsigned char>(this->Text[this->Position])))
    {
      ++this->Position;
    }
    const std::size_t first = this->Position;
    while (this->Position < this->Text.size() &&
      !std::isspace(static_cast<unsigned char>(this->Text[this->Position])))
    {
      ++this->Position;
    }
    return this->Text.substr(first, this->Position - first);
  }

  bool NextInteger(long long& value) { return ParseInteger(this->NextToken(), value); }

  /// Skips the rest of the current line.
  void SkipLine()
  {
    const std::size_t end = this->Text.find('\n', this->Position);
    this->Position = end == std::string_view::npos ? this->Text.size() : end + 1;
  }

  /// Skips `count` values of `type`; false, with `error` set, when they are not there.
  bool SkipBlock(double count, const std::string& type, const std::string& what, std::string& error)
  {
    const int size = TypeSize(type);
    if (size < 0)
    {
      error = "unknown data type '" + type + "' for " + what + ".";
      return false;
    }
    const std::size_t remaining = this->Text.size() - this->Position;
    if (this->BinaryBlocks)
    {
      this->SkipLine(); // The data starts after the keyword's line.
      const double bytes = size == 0 ? std::ceil(count / 8.0) : count * size;
      const std::size_t left = this->Text.size() - this->Position;
      if (!(bytes <= static_cast<double>(left)))
      {
        error = what + " declares " + Figure(count) + " values (" + Figure(bytes) +
          " bytes), more than the " + std::to_string(left) + " bytes left in the file.";
        return false;
      }
      this->Position += static_cast<std::size_t>(bytes);
      return true;
    }
    if (!(2.0 * count <= static_cast<double>(remaining) + 1.0))
    {
      error = what + " declares " + Figure(count) + " values, more than the " +
        std::to_string(remaining) + " bytes left in the file hold.";
      return false;
    }
    for (long long i = 0; i < static_cast<long long>(count); ++i)
    {
      const std::string_view token = this->NextToken();
      double value = 0.0;
      if (token.empty())
      {
        error = "the file ends after " + std::to_string(i) + " of the " + Figure(count) +
          " values of " + what + ".";
        return false;
      }
      if (!ParseFiniteDouble(token, value))
      {
        error = "'" + std::string(Excerpt(token)) + "' in " + what + " is not a finite number.";
        return false;
      }
    }
    return true;
  }

private:
  std::string_view Text;
  bool BinaryBlocks = false;
  std::size_t Position = 0;
};

} // namespace

bool CheckLegacyVTK(std::string_view text, const std::string& fileName, std::string& error)
{
  auto fail = [&](const std::string& message)
  {
    error = fileName + ": " + message;
    return false;
  };
  // Header: version line, title line, ASCII or BINARY.
  TextLines lines(text, '\0');
  std::vector<std::string_view> tokens;
  if (text.substr(0, 22) != "# vtk DataFile Version" || !lines.NextContentLine(tokens))
  {
    return fail("not a legacy VTK file: it does not start with '# vtk DataFile Version'.");
  }
  const double version = tokens.size() >= 5 ? std::atof(std::string(tokens[4]).c_str()) : 0.0;
  const std::size_t versionEnd = text.find('\n');
  const std::size_t titleEnd =
    versionEnd == std::string_view::npos ? versionEnd : text.find('\n', versionEnd + 1);
  if (titleEnd == std::string_view::npos)
  {
    return fail("the file ends inside its header.");
  }
  LegacyWalker file(text);
  file.SetPosition(titleEnd + 1);
  const std::string encoding = Lower(file.NextToken());
  if (encoding != "ascii" && encoding != "binary")
  {
    return fail("the third line must be ASCII or BINARY, not '" + encoding.substr(0, 40) + "'.");
  }
  file.SetBinary(encoding == "binary");

  if (Lower(file.NextToken()) != "dataset")
  {
    return fail("expected 'DATASET POLYDATA' after the header.");
  }
  const std::string dataset = Lower(file.NextToken());
  if (dataset != "polydata")
  {
    return fail(
      "the dataset is '" + dataset.substr(0, 40) + "', not POLYDATA: not a surface mesh.");
  }
  long long numberOfPoints = -1, numberOfCells = 0, attributeCount = -1;
  std::string message;
  for (std::string keyword = Lower(file.NextToken()); !keyword.empty();
       keyword = Lower(file.NextToken()))
  {
    long long count = 0, size = 0, components = 1;
    if (keyword == "points")
    {
      const std::string type =
        (file.NextInteger(count) && count >= 0) ? Lower(file.NextToken()) : "";
      if (type.empty())
      {
        return fail("expected 'POINTS count type'.");
      }
      if (!file.SkipBlock(3.0 * count, type, "POINTS", message))
      {
        return fail(message);
      }
      numberOfPoints = count;
    }
    else if (keyword == "vertices" || keyword == "lines" || keyword == "polygons" ||
      keyword == "triangle_strips")
    {
      if (!file.NextInteger(count) || !file.NextInteger(size) || count < 0 || size < 0)
      {
        return fail("expected '" + keyword + " count size' with counts of 0 or more.");
      }
      if (version >= 5.0)
      {
        // Offsets (count of them) then connectivity (size of it), each with its own type.
        if (Lower(file.NextToken()) != "offsets")
        {
          return fail("expected OFFSETS after " + keyword + ".");
        }
        if (!file.SkipBlock(static_cast<double>(count), Lower(file.NextToken()), keyword, message))
        {
          return fail(message);
        }
        if (Lower(file.NextToken()) != "connectivity")
        {
          return fail("expected CONNECTIVITY after the offsets of " + keyword + ".");
        }
        if (!file.SkipBlock(static_cast<double>(size), Lower(file.NextToken()), keyword, message))
        {
          return fail(message);
        }
        numberOfCells += count > 0 ? count - 1 : 0;
      }
      else
      {
        if (!file.SkipBlock(static_cast<double>(size), "int", keyword, message))
        {
          return fail(message);
        }
        numberOfCells += count;
      }
    }
    else if (keyword == "point_data" || keyword == "cell_data")
    {
      const long long expected = keyword == "point_data" ? numberOfPoints : numberOfCells;
      if (!file.NextInteger(attributeCount) || attributeCount != expected)
      {
        return fail(keyword + " must count the " + std::to_string(expected) +
          (keyword == "point_data" ? " points" : " cells") + " of the file.");
      }
    }
    else if (keyword == "scalars" || keyword == "vectors" || keyword == "normals" ||
      keyword == "tensors" || keyword == "tensors6" || keyword == "texture_coordinates" ||
      keyword == "global_ids" || keyword == "pedigree_ids" || keyword == "color_scalars")
    {
      if (attributeCount < 0)
      {
        return fail(keyword + " before POINT_DATA or CELL_DATA.");
      }
      file.NextToken(); // The array's name.
      std::string type = "float";
      if (keyword == "texture_coordinates" || keyword == "color_scalars")
      {
        if (!file.NextInteger(components) || components < 1 || components > 4)
        {
          return fail("bad number of components in " + keyword + ".");
        }
        type = keyword == "color_scalars" ? (file.IsBinary() ? "unsigned_char" : "float")
                                          : Lower(file.NextToken());
      }
      else
      {
        type = Lower(file.NextToken());
        components = keyword == "vectors" || keyword == "normals" ? 3
          : keyword == "tensors"                                  ? 9
          : keyword == "tensors6"                                 ? 6
                                                                  : 1;
      }
      if (keyword == "scalars")
      {
        // An optional component count, then LOOKUP_TABLE name.
        std::string next = Lower(file.NextToken());
        if (next != "lookup_table")
        {
          if (!ParseInteger(next, components) || components < 1 || components > 4)
          {
            return fail("bad number of components in SCALARS.");
          }
          next = Lower(file.NextToken());
        }
        if (next != "lookup_table")
        {
          return fail("expected LOOKUP_TABLE after SCALARS.");
        }
        file.NextToken();
      }
      if (!file.SkipBlock(static_cast<double>(attributeCount) * components, type, keyword, message))
      {
        return fail(message);
      }
    }
    else if (keyword == "lookup_table")
    {
      file.NextToken();
      if (!file.NextInteger(count) || count < 0 ||
        !file.SkipBlock(4.0 * count, file.IsBinary() ? "unsigned_char" : "float", keyword, message))
      {
        return fail(message.empty() ? "expected 'LOOKUP_TABLE name size'." : message);
      }
    }
    else if (keyword == "field")
    {
      file.NextToken();
      long long arrays = 0;
      if (!file.NextInteger(arrays) || arrays < 0)
      {
        return fail("expected 'FIELD name count'.");
      }
      for (long long a = 0; a < arrays; ++a)
      {
        const std::string name(file.NextToken());
        long long tuples = 0;
        if (!file.NextInteger(components) || !file.NextInteger(tuples) || components < 0 ||
          tuples < 0)
        {
          return fail(
            "expected 'name components tuples type' for field array " + std::to_string(a) + ".");
        }
        const std::string type = Lower(file.NextToken());
        if (type == "string" || type == "utf8_string" || type == "variant")
        {
          return true; // Lengths unknown in advance: VTK's reader takes it from here.
        }
        if (!file.SkipBlock(static_cast<double>(components) * static_cast<double>(tuples), type,
              "field array '" + name.substr(0, 40) + "'", message))
        {
          return fail(message);
        }
      }
    }
    else if (keyword == "metadata")
    {
      return true; // Free text up to a blank line: VTK's reader takes it from here.
    }
    else
    {
      return fail("unknown keyword '" + keyword.substr(0, 40) + "'.");
    }
  }
  if (numberOfPoints < 0)
  {
    return fail("no POINTS in the file.");
  }
  return true;
}

} // namespace meshskeleton
