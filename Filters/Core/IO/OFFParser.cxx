// SPDX-License-Identifier: BSD-3-Clause
#include "OFFParser.h"

#include "TextLines.h"

#include <limits>
#include <vector>

namespace meshskeleton
{

namespace
{

/// What the keyword of the first line says about the columns that follow.
struct OFFVariant
{
  bool Known = false;
  std::string Refusal;   // Why a recognized variant is not read.
  int VertexColumns = 3; // Coordinates, normal and texture coordinates.
  bool ColorRequired = false;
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
  const bool textures = consume("ST");
  variant.ColorRequired = consume("C");
  const bool normals = consume("N");
  const bool fourDimensional = consume("4");
  const bool nDimensional = consume("n");
  if (!prefix.empty())
  {
    return variant;
  }
  variant.Known = true;
  variant.VertexColumns = 3 + (normals ? 3 : 0) + (textures ? 2 : 0);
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
/// take: what a count may reserve.
constexpr std::size_t MinimumBytesPerVertex = 6;
constexpr std::size_t MinimumBytesPerFace = 8;

} // namespace

bool HasReadableOFFKeyword(std::string_view text)
{
  TextLines lines(text.substr(0, 4096), '#');
  std::vector<std::string_view> tokens;
  if (!lines.NextContentLine(tokens))
  {
    return false;
  }
  const OFFVariant variant = ClassifyKeyword(tokens[0]);
  return variant.Known && variant.Refusal.empty() && (tokens.size() < 2 || tokens[1] != "BINARY");
}

bool ParseOFF(
  std::string_view text, const std::string& fileName, PolygonMesh& mesh, std::string& error)
{
  mesh = PolygonMesh();
  TextLines lines(text, '#');
  std::vector<std::string_view> tokens;
  auto fail = [&](const std::string& message)
  {
    error = fileName + ", line " + std::to_string(lines.GetLineNumber()) + ": " + message;
    mesh = PolygonMesh();
    return false;
  };
  auto failAtEnd = [&](const std::string& message)
  {
    error = fileName + ": " + message;
    mesh = PolygonMesh();
    return false;
  };

  // Keyword, and the counts on the same line or on the next line with content.
  if (!lines.NextContentLine(tokens))
  {
    return failAtEnd("the file is empty.");
  }
  const OFFVariant variant = ClassifyKeyword(tokens[0]);
  if (!variant.Known)
  {
    return fail(
      "not an OFF file: the first keyword is '" + std::string(Excerpt(tokens[0])) + "', not OFF.");
  }
  if (!variant.Refusal.empty())
  {
    return fail(variant.Refusal + ".");
  }
  if (tokens.size() > 1 && tokens[1] == "BINARY")
  {
    return fail("binary OFF files are not supported.");
  }
  if (tokens.size() > 1)
  {
    tokens.erase(tokens.begin()); // The counts follow the keyword on its line.
  }
  else if (!lines.NextContentLine(tokens))
  {
    return failAtEnd("the file ends before the vertex and face counts.");
  }
  if (tokens.size() < 2 || tokens.size() > 3)
  {
    return fail("expected the counts 'vertices faces [edges]', found " +
      std::to_string(tokens.size()) + " values.");
  }
  long long numberOfVertices = 0;
  long long numberOfFaces = 0;
  long long numberOfEdges = 0;
  if (!ParseInteger(tokens[0], numberOfVertices) || !ParseInteger(tokens[1], numberOfFaces) ||
    (tokens.size() == 3 && !ParseInteger(tokens[2], numberOfEdges)))
  {
    return fail("the counts '" + std::string(Excerpt(tokens[0])) + " " +
      std::string(Excerpt(tokens[1])) + "' are not integers.");
  }
  if (numberOfVertices < 0 || numberOfFaces < 0)
  {
    return fail("negative vertex or face count.");
  }
  if (numberOfVertices > std::numeric_limits<int>::max())
  {
    return fail("the vertex count " + std::to_string(numberOfVertices) +
      " exceeds the supported maximum of " + std::to_string(std::numeric_limits<int>::max()) + ".");
  }
  const std::string counts = "the header's counts (" + std::to_string(numberOfVertices) +
    " vertices, " + std::to_string(numberOfFaces) + " faces)";
  // A vertex line read as the first face means the vertex count is too small.
  const std::string vertexCountHint =
    ": is the header's vertex count (" + std::to_string(numberOfVertices) + ") too small?";

  mesh.Coordinates.reserve(
    3 * CapacityFor(numberOfVertices, lines.GetRemainingBytes(), MinimumBytesPerVertex));
  for (long long vertex = 0; vertex < numberOfVertices; ++vertex)
  {
    if (!lines.NextContentLine(tokens))
    {
      return failAtEnd("the file ends after " + std::to_string(vertex) + " of " +
        std::to_string(numberOfVertices) + " vertices.");
    }
    // The columns of the variant, then an optional color (required by the C variants).
    const std::size_t columns = tokens.size() - static_cast<std::size_t>(variant.VertexColumns);
    const bool columnsFit = tokens.size() >= static_cast<std::size_t>(variant.VertexColumns) &&
      ((!variant.ColorRequired && columns == 0) || columns == 3 || columns == 4);
    if (!columnsFit)
    {
      return fail("vertex " + std::to_string(vertex) + " has " + std::to_string(tokens.size()) +
        " values, not " + std::to_string(variant.VertexColumns) +
        (variant.ColorRequired ? " and a color" : " (and an optional color)") +
        (tokens.size() > static_cast<std::size_t>(variant.VertexColumns) + 4
            ? ": several vertices on one line?"
            : ": do " + counts + " match the file?"));
    }
    for (int axis = 0; axis < 3; ++axis)
    {
      double value = 0.0;
      if (!ParseFiniteDouble(tokens[axis], value))
      {
        return fail(
          "vertex coordinate '" + std::string(Excerpt(tokens[axis])) + "' is not a finite number.");
      }
      mesh.Coordinates.push_back(value);
    }
    for (std::size_t column = 3; column < tokens.size(); ++column)
    {
      double value = 0.0;
      if (!ParseFiniteDouble(tokens[column], value))
      {
        return fail("'" + std::string(Excerpt(tokens[column])) + "' is not a number.");
      }
    }
  }

  const std::size_t faceCapacity =
    CapacityFor(numberOfFaces, lines.GetRemainingBytes(), MinimumBytesPerFace);
  mesh.Offsets.reserve(faceCapacity + 1);
  mesh.Connectivity.reserve(3 * faceCapacity);
  for (long long face = 0; face < numberOfFaces; ++face)
  {
    if (!lines.NextContentLine(tokens))
    {
      return failAtEnd("the file ends after " + std::to_string(face) + " of " +
        std::to_string(numberOfFaces) + " faces.");
    }
    long long faceSize = 0;
    if (!ParseInteger(tokens[0], faceSize))
    {
      return fail("the face size '" + std::string(Excerpt(tokens[0])) + "' is not an integer" +
        (face == 0 ? vertexCountHint : "."));
    }
    if (faceSize < 3)
    {
      return fail("a face needs at least 3 vertices, this one has " + std::to_string(faceSize) +
        (face == 0 ? vertexCountHint : "."));
    }
    const long long extra = static_cast<long long>(tokens.size()) - 1 - faceSize;
    if (extra < 0)
    {
      return fail("the face lists " + std::to_string(tokens.size() - 1) +
        " vertex indices, fewer than its size " + std::to_string(faceSize) + ".");
    }
    if (extra != 0 && extra != 1 && extra != 3 && extra != 4)
    {
      return fail("the face of size " + std::to_string(faceSize) + " has " + std::to_string(extra) +
        " values after its indices, not a color: several faces on one "
        "line?");
    }
    for (long long corner = 1; corner <= faceSize; ++corner)
    {
      long long index = 0;
      if (!ParseInteger(tokens[corner], index))
      {
        return fail(
          "the vertex index '" + std::string(Excerpt(tokens[corner])) + "' is not an integer.");
      }
      if (index < 0 || index >= numberOfVertices)
      {
        return fail("vertex index " + std::to_string(index) + " is out of range [0, " +
          std::to_string(numberOfVertices) + ").");
      }
      mesh.Connectivity.push_back(index);
    }
    for (std::size_t column = static_cast<std::size_t>(faceSize) + 1; column < tokens.size();
         ++column)
    {
      double value = 0.0;
      if (!ParseFiniteDouble(tokens[column], value))
      {
        return fail("'" + std::string(Excerpt(tokens[column])) + "' is not a number.");
      }
    }
    mesh.EndPolygon();
  }
  if (lines.NextContentLine(tokens))
  {
    return fail("content after the last of the " + std::to_string(numberOfFaces) +
      " faces the header declares ('" + std::string(Excerpt(tokens[0])) +
      "'): is the face count too small?");
  }
  return true;
}

} // namespace meshskeleton
