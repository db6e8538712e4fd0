// SPDX-License-Identifier: BSD-3-Clause
#include "OBJParser.h"

#include "TextLines.h"

#include <vector>

namespace meshskeleton
{

namespace
{

/// The statements of the OBJ format that carry no surface geometry: groups, materials, display
/// attributes, lines, points and free-form geometry.
bool IsSkippedStatement(std::string_view keyword)
{
  static const std::string_view skipped[] = { "g", "o", "s", "mg", "usemtl", "mtllib", "l", "p",
    "cstype", "deg", "bmat", "step", "curv", "curv2", "surf", "parm", "trim", "hole", "scrv", "sp",
    "end", "con", "bevel", "c_interp", "d_interp", "lod", "shadow_obj", "trace_obj", "ctech",
    "stech", "maplib", "usemap" };
  for (const std::string_view name : skipped)
  {
    if (keyword == name)
    {
      return true;
    }
  }
  return false;
}

} // namespace

bool ParseOBJ(
  std::string_view text, const std::string& fileName, PolygonMesh& mesh, std::string& error)
{
  mesh = PolygonMesh();
  TextLines lines(text, '#');
  std::vector<std::string_view> tokens;
  std::vector<std::string_view> continued;
  long lineNumber = 0;
  auto fail = [&](const std::string& message)
  {
    error = fileName + ", line " + std::to_string(lineNumber) + ": " + message;
    mesh = PolygonMesh();
    return false;
  };
  auto numbers = [&](std::size_t first, std::size_t last)
  {
    for (std::size_t i = first; i < last; ++i)
    {
      double value = 0.0;
      if (!ParseFiniteDouble(tokens[i], value))
      {
        return fail("'" + std::string(Excerpt(tokens[i])) + "' is not a finite number.");
      }
    }
    return true;
  };
  while (lines.NextContentLine(tokens))
  {
    lineNumber = lines.GetLineNumber();
    // A trailing backslash joins the next line to this one.
    while (!tokens.empty() && tokens.back() == "\\")
    {
      tokens.pop_back();
      if (!lines.NextContentLine(continued))
      {
        break;
      }
      tokens.insert(tokens.end(), continued.begin(), continued.end());
    }
    const std::string_view keyword = tokens[0];
    if (keyword == "v")
    {
      if (tokens.size() != 4 && tokens.size() != 5 && tokens.size() != 7)
      {
        return fail("a vertex has 3 coordinates (and an optional weight or color), this one " +
          std::to_string(tokens.size() - 1) + " values.");
      }
      for (std::size_t axis = 1; axis <= 3; ++axis)
      {
        double value = 0.0;
        if (!ParseFiniteDouble(tokens[axis], value))
        {
          return fail("vertex coordinate '" + std::string(Excerpt(tokens[axis])) +
            "' is not a finite number.");
        }
        mesh.Coordinates.push_back(value);
      }
      if (!numbers(4, tokens.size()))
      {
        return false;
      }
    }
    else if (keyword == "f")
    {
      if (tokens.size() < 4)
      {
        return fail("a face needs at least 3 corners, this one has " +
          std::to_string(tokens.size() - 1) + ".");
      }
      const long long numberOfVertices = static_cast<long long>(mesh.GetNumberOfPoints());
      for (std::size_t corner = 1; corner < tokens.size(); ++corner)
      {
        // The vertex index is what precedes the first '/'.
        const std::string_view vertex = tokens[corner].substr(0, tokens[corner].find('/'));
        long long index = 0;
        if (!ParseInteger(vertex, index))
        {
          return fail(
            "the corner '" + std::string(Excerpt(tokens[corner])) + "' is not a vertex index.");
        }
        const long long id = index < 0 ? numberOfVertices + index : index - 1;
        if (index == 0 || id < 0 || id >= numberOfVertices)
        {
          return fail("vertex index " + std::to_string(index) + " is out of range: " +
            std::to_string(numberOfVertices) + " vertices are defined before this face" +
            (index == 0 ? " (OBJ indices start at 1)." : "."));
        }
        mesh.Connectivity.push_back(id);
      }
      mesh.EndPolygon();
    }
    else if (keyword == "vt" || keyword == "vn" || keyword == "vp")
    {
      if (tokens.size() < 2 || tokens.size() > 4)
      {
        return fail("'" + std::string(keyword) + "' has " + std::to_string(tokens.size() - 1) +
          " values, not 1 to 3.");
      }
      if (!numbers(1, tokens.size()))
      {
        return false;
      }
    }
    else if (!IsSkippedStatement(keyword))
    {
      return fail("'" + std::string(Excerpt(keyword)) + "' is not an OBJ statement.");
    }
  }
  if (mesh.GetNumberOfPoints() == 0)
  {
    error = fileName + ": no vertex ('v' line) in the file: not an OBJ mesh.";
    mesh = PolygonMesh();
    return false;
  }
  return true;
}

} // namespace meshskeleton
