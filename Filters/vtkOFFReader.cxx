// SPDX-License-Identifier: BSD-3-Clause
#include "vtkOFFReader.h"

#include "vtkCellArray.h"
#include "vtkDoubleArray.h"
#include "vtkErrorCode.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"

#include <charconv>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <limits>
#include <sstream>
#include <string_view>
#include <vector>

vtkStandardNewMacro(vtkOFFReader);

namespace
{

/// Walks the file line by line, dropping `#` comments, blank lines and carriage returns, and
/// remembers the number of the current line for error messages.
class OFFLineScanner
{
public:
  explicit OFFLineScanner(std::string_view text)
    : Text(text)
  {
    // A UTF-8 byte order mark is not part of the keyword.
    if (this->Text.substr(0, 3) == "\xEF\xBB\xBF")
    {
      this->Position = 3;
    }
  }

  /// Next line with content, split into whitespace-separated tokens; false at the end of file.
  bool NextContentLine(std::vector<std::string_view>& tokens)
  {
    while (this->Position < this->Text.size())
    {
      const std::size_t end = this->Text.find('\n', this->Position);
      const std::size_t stop = end == std::string_view::npos ? this->Text.size() : end;
      std::string_view line = this->Text.substr(this->Position, stop - this->Position);
      this->Position = stop + 1;
      ++this->LineNumber;
      const std::size_t comment = line.find('#');
      if (comment != std::string_view::npos)
      {
        line = line.substr(0, comment);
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

  long GetLineNumber() const { return this->LineNumber; }
  /// Bytes not yet scanned: an upper bound on what the rest of the file can describe.
  std::size_t GetRemainingBytes() const
  {
    return this->Position < this->Text.size() ? this->Text.size() - this->Position : 0;
  }

private:
  static bool IsSpace(char c)
  {
    return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f';
  }

  std::string_view Text;
  std::size_t Position = 0;
  long LineNumber = 0;
};

bool ParseDouble(std::string_view token, double& value)
{
  if (!token.empty() && token.front() == '+')
  {
    token.remove_prefix(1);
  }
  const char* last = token.data() + token.size();
  const auto result = std::from_chars(token.data(), last, value);
  return result.ec == std::errc() && result.ptr == last;
}

bool ParseInteger(std::string_view token, long long& value)
{
  if (!token.empty() && token.front() == '+')
  {
    token.remove_prefix(1);
  }
  const char* last = token.data() + token.size();
  const auto result = std::from_chars(token.data(), last, value);
  return result.ec == std::errc() && result.ptr == last;
}

/// What the keyword of the first line says about the columns that follow.
struct OFFVariant
{
  bool Known = false;
  std::string Refusal; // Why a recognized variant is not read.
};

OFFVariant ClassifyKeyword(std::string_view keyword)
{
  OFFVariant variant;
  if (keyword.size() < 3 || keyword.substr(keyword.size() - 3) != "OFF")
  {
    return variant;
  }
  std::string_view prefix = keyword.substr(0, keyword.size() - 3);
  // Prefix grammar of the format: [ST][C][N][4][n]OFF.
  auto consume = [&prefix](std::string_view part)
  {
    if (prefix.substr(0, part.size()) == part)
    {
      prefix.remove_prefix(part.size());
      return true;
    }
    return false;
  };
  consume("ST");
  consume("C");
  consume("N");
  const bool fourDimensional = consume("4");
  const bool nDimensional = consume("n");
  if (!prefix.empty())
  {
    return variant;
  }
  variant.Known = true;
  if (fourDimensional)
  {
    variant.Refusal = "4-dimensional '" + std::string(keyword) + "' files are not supported";
  }
  else if (nDimensional)
  {
    variant.Refusal = "n-dimensional '" + std::string(keyword) + "' files are not supported";
  }
  return variant;
}

/// Smallest number of bytes that a vertex line ("0 0 0\n") and a triangle line ("3 0 1 2\n")
/// can take: the header's counts are checked against the file size with these before allocating.
constexpr double MinimumBytesPerVertex = 6.0;
constexpr double MinimumBytesPerFace = 8.0;

} // namespace

vtkOFFReader::vtkOFFReader()
{
  this->SetNumberOfInputPorts(0);
}

vtkOFFReader::~vtkOFFReader()
{
  this->SetFileName(nullptr);
}

bool vtkOFFReader::CanReadFile(const char* fileName)
{
  if (!fileName)
  {
    return false;
  }
  std::ifstream stream(fileName, std::ios::binary);
  std::string head(4096, '\0');
  stream.read(&head[0], static_cast<std::streamsize>(head.size()));
  head.resize(static_cast<std::size_t>(stream.gcount()));
  OFFLineScanner scanner(head);
  std::vector<std::string_view> tokens;
  if (!scanner.NextContentLine(tokens))
  {
    return false;
  }
  const OFFVariant variant = ClassifyKeyword(tokens[0]);
  return variant.Known && variant.Refusal.empty();
}

int vtkOFFReader::RequestData(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  this->ErrorMessage.clear();
  this->SetErrorCode(vtkErrorCode::NoError);

  auto fail = [this](const std::string& message, unsigned long code)
  {
    this->ErrorMessage = message;
    this->SetErrorCode(code);
    vtkErrorMacro(<< message);
    return 0;
  };

  if (!this->FileName || !*this->FileName)
  {
    return fail("No file name was set.", vtkErrorCode::NoFileNameError);
  }
  const std::string fileName = this->FileName;
  std::ifstream stream(fileName, std::ios::binary | std::ios::ate);
  if (!stream)
  {
    return fail("Cannot open '" + fileName + "'.", vtkErrorCode::CannotOpenFileError);
  }
  const std::streamoff fileSize = stream.tellg();
  if (fileSize < 0)
  {
    return fail("Cannot read '" + fileName + "'.", vtkErrorCode::CannotOpenFileError);
  }
  std::string text(static_cast<std::size_t>(fileSize), '\0');
  stream.seekg(0);
  stream.read(&text[0], fileSize);
  if (stream.gcount() != fileSize)
  {
    return fail("Cannot read '" + fileName + "'.", vtkErrorCode::PrematureEndOfFileError);
  }

  OFFLineScanner scanner(text);
  std::vector<std::string_view> tokens;
  auto where = [&]()
  { return fileName + ", line " + std::to_string(scanner.GetLineNumber()) + ": "; };
  auto formatError = [&](const std::string& message)
  { return fail(where() + message, vtkErrorCode::FileFormatError); };

  // Keyword, and the counts on the same line or on the next line with content.
  if (!scanner.NextContentLine(tokens))
  {
    return fail(fileName + ": the file is empty.", vtkErrorCode::PrematureEndOfFileError);
  }
  const OFFVariant variant = ClassifyKeyword(tokens[0]);
  if (!variant.Known)
  {
    return formatError(
      "not an OFF file: the first keyword is '" + std::string(tokens[0]) + "', not OFF.");
  }
  if (!variant.Refusal.empty())
  {
    return formatError(variant.Refusal + ".");
  }
  if (tokens.size() > 1 && tokens[1] == "BINARY")
  {
    return formatError("binary OFF files are not supported.");
  }
  if (tokens.size() > 1)
  {
    tokens.erase(tokens.begin()); // The counts follow the keyword on its line.
  }
  else if (!scanner.NextContentLine(tokens))
  {
    return fail(fileName + ": the file ends before the vertex and face counts.",
      vtkErrorCode::PrematureEndOfFileError);
  }
  if (tokens.size() < 2)
  {
    return formatError("expected the counts 'vertices faces [edges]'.");
  }
  long long numberOfVertices = 0;
  long long numberOfFaces = 0;
  if (!ParseInteger(tokens[0], numberOfVertices) || !ParseInteger(tokens[1], numberOfFaces))
  {
    return formatError("the counts '" + std::string(tokens[0]) + " " + std::string(tokens[1]) +
      "' are not integers.");
  }
  if (numberOfVertices < 0 || numberOfFaces < 0)
  {
    return formatError("negative vertex or face count.");
  }
  if (numberOfVertices > std::numeric_limits<int>::max())
  {
    return formatError("the vertex count " + std::to_string(numberOfVertices) +
      " exceeds the supported maximum of " + std::to_string(std::numeric_limits<int>::max()) + ".");
  }
  const double remainingBytes = static_cast<double>(scanner.GetRemainingBytes());
  const double neededBytes = MinimumBytesPerVertex * static_cast<double>(numberOfVertices) +
    MinimumBytesPerFace * static_cast<double>(numberOfFaces) - 1.0;
  if (neededBytes > remainingBytes)
  {
    return formatError("the header claims " + std::to_string(numberOfVertices) + " vertices and " +
      std::to_string(numberOfFaces) + " faces, more than the remaining " +
      std::to_string(scanner.GetRemainingBytes()) + " bytes of the file can hold.");
  }

  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(static_cast<vtkIdType>(numberOfVertices));
  for (long long vertex = 0; vertex < numberOfVertices; ++vertex)
  {
    if (!scanner.NextContentLine(tokens))
    {
      return fail(fileName + ": the file ends after " + std::to_string(vertex) + " of " +
          std::to_string(numberOfVertices) + " vertices.",
        vtkErrorCode::PrematureEndOfFileError);
    }
    if (tokens.size() < 3)
    {
      return formatError(
        "a vertex needs 3 coordinates, found " + std::to_string(tokens.size()) + ".");
    }
    double coordinates[3];
    for (int axis = 0; axis < 3; ++axis)
    {
      if (!ParseDouble(tokens[axis], coordinates[axis]))
      {
        return formatError("'" + std::string(tokens[axis]) + "' is not a number.");
      }
      if (!std::isfinite(coordinates[axis]))
      {
        return formatError("vertex coordinate '" + std::string(tokens[axis]) + "' is not finite.");
      }
    }
    points->SetPoint(static_cast<vtkIdType>(vertex), coordinates);
  }

  vtkNew<vtkIdTypeArray> offsets;
  vtkNew<vtkIdTypeArray> connectivity;
  offsets->SetNumberOfValues(static_cast<vtkIdType>(numberOfFaces) + 1);
  offsets->SetValue(0, 0);
  connectivity->Allocate(static_cast<vtkIdType>(3 * numberOfFaces));
  for (long long face = 0; face < numberOfFaces; ++face)
  {
    if (!scanner.NextContentLine(tokens))
    {
      return fail(fileName + ": the file ends after " + std::to_string(face) + " of " +
          std::to_string(numberOfFaces) + " faces.",
        vtkErrorCode::PrematureEndOfFileError);
    }
    long long faceSize = 0;
    if (!ParseInteger(tokens[0], faceSize))
    {
      return formatError("the face size '" + std::string(tokens[0]) + "' is not an integer.");
    }
    if (faceSize < 3)
    {
      return formatError(
        "a face needs at least 3 vertices, this one has " + std::to_string(faceSize) + ".");
    }
    if (static_cast<long long>(tokens.size()) < faceSize + 1)
    {
      return formatError("the face lists " + std::to_string(tokens.size() - 1) +
        " vertex indices, fewer than its size " + std::to_string(faceSize) + ".");
    }
    for (long long corner = 1; corner <= faceSize; ++corner)
    {
      long long index = 0;
      if (!ParseInteger(tokens[corner], index))
      {
        return formatError(
          "the vertex index '" + std::string(tokens[corner]) + "' is not an integer.");
      }
      if (index < 0 || index >= numberOfVertices)
      {
        return formatError("vertex index " + std::to_string(index) + " is out of range [0, " +
          std::to_string(numberOfVertices) + ").");
      }
      connectivity->InsertNextValue(static_cast<vtkIdType>(index));
    }
    offsets->SetValue(static_cast<vtkIdType>(face) + 1, connectivity->GetNumberOfValues());
  }

  vtkNew<vtkCellArray> polygons;
  polygons->SetData(offsets, connectivity);
  output->SetPoints(points);
  output->SetPolys(polygons);
  return 1;
}

void vtkOFFReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
  os << indent << "ErrorMessage: " << this->ErrorMessage << "\n";
}
