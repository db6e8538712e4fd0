// SPDX-License-Identifier: BSD-3-Clause
#include "STLParser.h"

#include "TextLines.h"

#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <map>
#include <vector>

namespace meshskeleton
{

namespace
{

/// Merges exactly equal points (0 and -0 alike), keeping the order of first appearance.
class PointMerger
{
public:
  explicit PointMerger(PolygonMesh& mesh)
    : Mesh(mesh)
  {
  }

  long long Insert(const std::array<double, 3>& point)
  {
    std::array<double, 3> key = point;
    for (double& value : key)
    {
      value = value == 0.0 ? 0.0 : value;
    }
    const auto found =
      this->Ids.emplace(key, static_cast<long long>(this->Mesh.GetNumberOfPoints()));
    if (found.second)
    {
      this->Mesh.Coordinates.insert(this->Mesh.Coordinates.end(), point.begin(), point.end());
    }
    return found.first->second;
  }

private:
  PolygonMesh& Mesh;
  std::map<std::array<double, 3>, long long> Ids;
};

bool ParseBinarySTL(std::string_view text, const std::string& fileName, std::uint32_t count,
  PolygonMesh& mesh, std::string& error)
{
  PointMerger merger(mesh);
  mesh.Connectivity.reserve(3 * static_cast<std::size_t>(count));
  for (std::uint32_t triangle = 0; triangle < count; ++triangle)
  {
    // Per triangle: a normal, three corners (12 little-endian floats), a 16-bit attribute.
    const char* record = text.data() + 84 + 50 * static_cast<std::size_t>(triangle);
    for (int corner = 1; corner <= 3; ++corner)
    {
      std::array<double, 3> point;
      for (int axis = 0; axis < 3; ++axis)
      {
        unsigned char bytes[4];
        std::memcpy(bytes, record + 12 * corner + 4 * axis, 4);
        const std::uint32_t bits = bytes[0] | (bytes[1] << 8) | (bytes[2] << 16) |
          (static_cast<std::uint32_t>(bytes[3]) << 24);
        float value;
        std::memcpy(&value, &bits, 4);
        if (!std::isfinite(value))
        {
          error =
            fileName + ", triangle " + std::to_string(triangle) + ": a coordinate is not finite.";
          mesh = PolygonMesh();
          return false;
        }
        point[static_cast<std::size_t>(axis)] = value;
      }
      mesh.Connectivity.push_back(merger.Insert(point));
    }
    mesh.EndPolygon();
  }
  return true;
}

bool ParseAsciiSTL(
  std::string_view text, const std::string& fileName, PolygonMesh& mesh, std::string& error)
{
  TextLines lines(text, '\0');
  std::vector<std::string_view> tokens;
  auto fail = [&](const std::string& message)
  {
    error = fileName + ", line " + std::to_string(lines.GetLineNumber()) + ": " + message;
    mesh = PolygonMesh();
    return false;
  };
  // The next line must start with `keyword` and have `size` tokens (0: any number).
  auto expect = [&](std::string_view keyword, std::string_view second, std::size_t size)
  {
    if (!lines.NextContentLine(tokens))
    {
      error = fileName + ": the file ends where '" + std::string(keyword) + "' was expected.";
      mesh = PolygonMesh();
      return false;
    }
    if (tokens[0] != keyword || (!second.empty() && (tokens.size() < 2 || tokens[1] != second)) ||
      (size != 0 && tokens.size() != size))
    {
      return fail("expected '" + std::string(keyword) + (second.empty() ? "" : " ") +
        std::string(second) + "', found '" + std::string(Excerpt(tokens[0])) + "'.");
    }
    return true;
  };
  auto numbers = [&](std::size_t first, std::array<double, 3>& values)
  {
    for (std::size_t axis = 0; axis < 3; ++axis)
    {
      if (!ParseFiniteDouble(tokens[first + axis], values[axis]))
      {
        return fail("'" + std::string(Excerpt(tokens[first + axis])) + "' is not a finite number.");
      }
    }
    return true;
  };
  PointMerger merger(mesh);
  bool inSolid = false;
  std::array<double, 3> values;
  while (lines.NextContentLine(tokens))
  {
    if (!inSolid)
    {
      if (tokens[0] != "solid")
      {
        return fail("expected 'solid', found '" + std::string(Excerpt(tokens[0])) + "'.");
      }
      inSolid = true;
      continue;
    }
    if (tokens[0] == "endsolid")
    {
      inSolid = false;
      continue;
    }
    if (tokens[0] != "facet" || tokens.size() != 5 || tokens[1] != "normal")
    {
      return fail("expected 'facet normal nx ny nz' or 'endsolid', found '" +
        std::string(Excerpt(tokens[0])) + "'.");
    }
    if (!numbers(2, values) || !expect("outer", "loop", 2))
    {
      return false;
    }
    for (int corner = 0; corner < 3; ++corner)
    {
      if (!expect("vertex", "", 4) || !numbers(1, values))
      {
        return false;
      }
      mesh.Connectivity.push_back(merger.Insert(values));
    }
    if (!expect("endloop", "", 1) || !expect("endfacet", "", 1))
    {
      return false;
    }
    mesh.EndPolygon();
  }
  if (inSolid)
  {
    error = fileName + ": the file ends before 'endsolid'.";
    mesh = PolygonMesh();
    return false;
  }
  return true;
}

} // namespace

bool ParseSTL(
  std::string_view text, const std::string& fileName, PolygonMesh& mesh, std::string& error)
{
  mesh = PolygonMesh();
  std::uint32_t count = 0;
  if (text.size() >= 84)
  {
    const unsigned char* bytes = reinterpret_cast<const unsigned char*>(text.data()) + 80;
    count =
      bytes[0] | (bytes[1] << 8) | (bytes[2] << 16) | (static_cast<std::uint32_t>(bytes[3]) << 24);
  }
  const double binarySize = 84.0 + 50.0 * count;
  const std::size_t start = text.find_first_not_of(" \t\r\n");
  const bool startsAsText = start != std::string_view::npos && text.substr(start, 5) == "solid";
  // A binary header may begin with "solid" too: the size decides, unless the text ends its solid.
  const bool endsAsText =
    text.rfind("endsolid") != std::string_view::npos && text.find('\0') == std::string_view::npos;
  if (text.size() >= 84 && static_cast<double>(text.size()) == binarySize &&
    !(startsAsText && endsAsText))
  {
    return ParseBinarySTL(text, fileName, count, mesh, error);
  }
  if (startsAsText)
  {
    return ParseAsciiSTL(text, fileName, mesh, error);
  }
  if (text.size() < 84)
  {
    error = fileName + ": not an STL file: " + std::to_string(text.size()) +
      " bytes, too short for a binary STL (84 bytes at least), and not ASCII ('solid').";
  }
  else
  {
    error = fileName + ": not a valid STL file: as binary its header counts " +
      std::to_string(count) + " triangles (84 + 50 x " + std::to_string(count) + " = " +
      std::to_string(static_cast<long long>(binarySize)) + " bytes) but the file has " +
      std::to_string(text.size()) + " bytes, and it is not ASCII ('solid').";
  }
  return false;
}

} // namespace meshskeleton
