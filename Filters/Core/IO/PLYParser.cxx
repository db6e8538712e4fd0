// SPDX-License-Identifier: BSD-3-Clause
#include "PLYParser.h"

#include "TextLines.h"

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <vector>

namespace meshskeleton
{

namespace
{

/// A scalar type of the format.
struct ScalarType
{
  std::size_t Size = 0; // 0: not a type name.
  bool Floating = false;
  bool Signed = false;
};

ScalarType FindScalarType(std::string_view name)
{
  struct Entry
  {
    std::string_view Name;
    ScalarType Type;
  };
  static const Entry types[] = { { "char", { 1, false, true } }, { "int8", { 1, false, true } },
    { "uchar", { 1, false, false } }, { "uint8", { 1, false, false } },
    { "short", { 2, false, true } }, { "int16", { 2, false, true } },
    { "ushort", { 2, false, false } }, { "uint16", { 2, false, false } },
    { "int", { 4, false, true } }, { "int32", { 4, false, true } }, { "uint", { 4, false, false } },
    { "uint32", { 4, false, false } }, { "float", { 4, true, true } },
    { "float32", { 4, true, true } }, { "double", { 8, true, true } },
    { "float64", { 8, true, true } } };
  for (const Entry& entry : types)
  {
    if (entry.Name == name)
    {
      return entry.Type;
    }
  }
  return ScalarType();
}

struct Property
{
  std::string Name;
  bool List = false;
  ScalarType CountType; // Lists only.
  ScalarType Type;
};

struct Element
{
  std::string Name;
  long long Count = 0;
  std::vector<Property> Properties;
  int Coordinate[3] = { -1, -1, -1 }; // Property indices of x, y, z (vertex).
  int Indices = -1;                   // Property index of the vertex index list (face).

  /// The fewest bytes one instance takes: binary sizes, or "0 " per value in ASCII.
  std::size_t MinimumBytes(bool ascii) const
  {
    std::size_t bytes = 0;
    for (const Property& property : this->Properties)
    {
      bytes += ascii ? 2 : property.List ? property.CountType.Size : property.Type.Size;
    }
    return bytes == 0 ? 1 : bytes;
  }
};

enum class Format
{
  Ascii,
  LittleEndian,
  BigEndian
};

bool IsLittleEndianHost()
{
  const std::uint16_t probe = 1;
  unsigned char first;
  std::memcpy(&first, &probe, 1);
  return first == 1;
}

/// Reads the binary values of the data part in turn.
class BinaryCursor
{
public:
  BinaryCursor(std::string_view data, bool swap)
    : Data(data)
    , Swap(swap)
  {
  }

  /// The next value of `type` as a double; false at the end of the data.
  bool Read(const ScalarType& type, double& value)
  {
    if (this->Data.size() - this->Position < type.Size)
    {
      return false;
    }
    unsigned char bytes[8];
    std::memcpy(bytes, this->Data.data() + this->Position, type.Size);
    this->Position += type.Size;
    if (this->Swap)
    {
      for (std::size_t i = 0; i < type.Size / 2; ++i)
      {
        std::swap(bytes[i], bytes[type.Size - 1 - i]);
      }
    }
    value = Decode(type, bytes);
    return true;
  }

  std::size_t GetRemainingBytes() const { return this->Data.size() - this->Position; }

private:
  static double Decode(const ScalarType& type, const unsigned char* bytes)
  {
    if (type.Floating)
    {
      if (type.Size == 4)
      {
        float value;
        std::memcpy(&value, bytes, 4);
        return value;
      }
      double value;
      std::memcpy(&value, bytes, 8);
      return value;
    }
    switch (type.Size)
    {
      case 1:
        return type.Signed ? static_cast<double>(static_cast<std::int8_t>(bytes[0])) : bytes[0];
      case 2:
      {
        std::uint16_t value;
        std::memcpy(&value, bytes, 2);
        return type.Signed ? static_cast<double>(static_cast<std::int16_t>(value)) : value;
      }
      default:
      {
        std::uint32_t value;
        std::memcpy(&value, bytes, 4);
        return type.Signed ? static_cast<double>(static_cast<std::int32_t>(value)) : value;
      }
    }
  }

  std::string_view Data;
  bool Swap;
  std::size_t Position = 0;
};

} // namespace

bool ParsePLY(
  std::string_view text, const std::string& fileName, PolygonMesh& mesh, std::string& error)
{
  mesh = PolygonMesh();
  TextLines lines(text, '\0');
  std::vector<std::string_view> tokens;
  auto failAt = [&](const std::string& place, const std::string& message)
  {
    error = fileName + place + ": " + message;
    mesh = PolygonMesh();
    return false;
  };
  auto fail = [&](const std::string& message)
  { return failAt(", line " + std::to_string(lines.GetLineNumber()), message); };

  // The header.
  if (text.substr(0, 3) != "ply" || !lines.NextContentLine(tokens) || tokens.size() != 1 ||
    tokens[0] != "ply")
  {
    return failAt("", "not a PLY file: it does not start with the line 'ply'.");
  }
  Format format = Format::Ascii;
  bool formatSeen = false;
  std::vector<Element> elements;
  for (;;)
  {
    if (!lines.NextContentLine(tokens))
    {
      return failAt("", "the PLY header has no 'end_header' line.");
    }
    const std::string_view keyword = tokens[0];
    if (keyword == "end_header" && tokens.size() == 1)
    {
      break;
    }
    if (keyword == "comment" || keyword == "obj_info")
    {
      continue;
    }
    if (keyword == "format")
    {
      if (tokens.size() != 3 || tokens[2] != "1.0")
      {
        return fail("expected 'format ascii|binary_little_endian|binary_big_endian 1.0'.");
      }
      if (tokens[1] == "ascii")
      {
        format = Format::Ascii;
      }
      else if (tokens[1] == "binary_little_endian")
      {
        format = Format::LittleEndian;
      }
      else if (tokens[1] == "binary_big_endian")
      {
        format = Format::BigEndian;
      }
      else
      {
        return fail("unknown PLY format '" + std::string(Excerpt(tokens[1])) + "'.");
      }
      formatSeen = true;
    }
    else if (keyword == "element")
    {
      Element element;
      if (tokens.size() != 3 || !ParseInteger(tokens[2], element.Count) || element.Count < 0)
      {
        return fail("expected 'element NAME COUNT' with a count of 0 or more.");
      }
      element.Name = std::string(tokens[1]);
      elements.push_back(element);
    }
    else if (keyword == "property")
    {
      if (elements.empty())
      {
        return fail("a property before any element.");
      }
      Property property;
      if (tokens.size() == 5 && tokens[1] == "list")
      {
        property.List = true;
        property.CountType = FindScalarType(tokens[2]);
        property.Type = FindScalarType(tokens[3]);
        property.Name = std::string(tokens[4]);
        if (property.CountType.Size == 0 || property.CountType.Floating || property.Type.Size == 0)
        {
          return fail("expected 'property list COUNT_TYPE TYPE NAME' with an integer count "
                      "type.");
        }
      }
      else if (tokens.size() == 3)
      {
        property.Type = FindScalarType(tokens[1]);
        property.Name = std::string(tokens[2]);
        if (property.Type.Size == 0)
        {
          return fail("unknown property type '" + std::string(Excerpt(tokens[1])) + "'.");
        }
      }
      else
      {
        return fail("expected 'property TYPE NAME' or 'property list COUNT_TYPE TYPE NAME'.");
      }
      Element& element = elements.back();
      const int index = static_cast<int>(element.Properties.size());
      const char* axes[3] = { "x", "y", "z" };
      for (int axis = 0; axis < 3; ++axis)
      {
        if (element.Name == "vertex" && property.Name == axes[axis] && !property.List)
        {
          element.Coordinate[axis] = index;
        }
      }
      if (element.Name == "face" && property.List &&
        (property.Name == "vertex_indices" || property.Name == "vertex_index"))
      {
        element.Indices = index;
      }
      element.Properties.push_back(property);
    }
    else
    {
      return fail("unknown PLY header line '" + std::string(Excerpt(keyword)) + "'.");
    }
  }
  if (!formatSeen)
  {
    return failAt("", "the PLY header has no 'format' line.");
  }
  const bool ascii = format == Format::Ascii;
  const std::size_t headerEnd = lines.GetPosition();
  const Element* vertices = nullptr;
  double neededBytes = 0.0;
  for (const Element& element : elements)
  {
    if (element.Name == "vertex")
    {
      vertices = &element;
    }
    neededBytes +=
      static_cast<double>(element.Count) * static_cast<double>(element.MinimumBytes(ascii));
  }
  if (!vertices || vertices->Coordinate[0] < 0 || vertices->Coordinate[1] < 0 ||
    vertices->Coordinate[2] < 0)
  {
    return failAt("", "the PLY header declares no vertex element with x, y and z properties.");
  }
  if (vertices->Count > std::numeric_limits<int>::max())
  {
    return failAt("",
      "the vertex count " + std::to_string(vertices->Count) + " exceeds the supported maximum of " +
        std::to_string(std::numeric_limits<int>::max()) + ".");
  }
  const std::size_t dataBytes = text.size() - headerEnd;
  if (neededBytes > static_cast<double>(dataBytes))
  {
    std::string counts;
    for (const Element& element : elements)
    {
      counts += (counts.empty() ? "" : ", ") + std::to_string(element.Count) + " " + element.Name;
    }
    return failAt("",
      "the header declares " + counts + " elements, more than the " + std::to_string(dataBytes) +
        " bytes after it can hold.");
  }

  // The data: elements in the order of the header, each instance in turn.
  const long long numberOfVertices = vertices->Count;
  BinaryCursor cursor(text.substr(headerEnd),
    format != Format::Ascii && (format == Format::LittleEndian) != IsLittleEndianHost());
  std::vector<double> values;
  for (const Element& element : elements)
  {
    const bool isVertex = &element == vertices;
    const bool isFace = element.Name == "face" && element.Indices >= 0;
    if (isVertex)
    {
      mesh.Coordinates.reserve(3 * static_cast<std::size_t>(element.Count));
    }
    for (long long instance = 0; instance < element.Count; ++instance)
    {
      const std::string what = element.Name + " " + std::to_string(instance);
      auto failHere = [&](const std::string& message)
      { return ascii ? fail(what + ": " + message) : failAt(", " + what, message); };
      std::size_t token = 0;
      if (ascii && !lines.NextContentLine(tokens))
      {
        return failAt("",
          "the file ends after " + std::to_string(instance) + " of " +
            std::to_string(element.Count) + " " + element.Name + " elements.");
      }
      // One value of `type`: the next token, or the next bytes.
      auto next = [&](const ScalarType& type, double& value)
      {
        if (!ascii)
        {
          if (!cursor.Read(type, value))
          {
            return failAt(
              "", "the file ends inside " + what + " of " + std::to_string(element.Count) + ".");
          }
          return true;
        }
        if (token >= tokens.size())
        {
          return failHere("the line has " + std::to_string(tokens.size()) +
            " values, fewer than the header declares: do its counts match the file?");
        }
        long long integer = 0;
        const bool parsed = type.Floating ? ParseFiniteDouble(tokens[token], value)
                                          : ParseInteger(tokens[token], integer);
        if (!parsed)
        {
          return failHere("'" + std::string(Excerpt(tokens[token])) + "' is not " +
            (type.Floating ? "a finite number." : "an integer."));
        }
        if (!type.Floating)
        {
          // Within the declared type, so that counts and indices convert back exactly.
          const double bits = 8.0 * static_cast<double>(type.Size);
          const double lowest = type.Signed ? -std::ldexp(1.0, static_cast<int>(bits) - 1) : 0.0;
          const double highest = std::ldexp(1.0, static_cast<int>(bits) - (type.Signed ? 1 : 0));
          value = static_cast<double>(integer);
          if (value < lowest || value >= highest)
          {
            return failHere("'" + std::string(Excerpt(tokens[token])) +
              "' is out of the range of "
              "its type.");
          }
        }
        ++token;
        return true;
      };
      long long cornerStart = static_cast<long long>(mesh.Connectivity.size());
      for (std::size_t p = 0; p < element.Properties.size(); ++p)
      {
        const Property& property = element.Properties[p];
        double value = 0.0;
        if (!property.List)
        {
          if (!next(property.Type, value))
          {
            return false;
          }
          for (int axis = 0; axis < 3; ++axis)
          {
            if (isVertex && element.Coordinate[axis] == static_cast<int>(p))
            {
              if (!std::isfinite(value))
              {
                return failHere("a coordinate is not finite.");
              }
              values.resize(3);
              values[static_cast<std::size_t>(axis)] = value;
            }
          }
          continue;
        }
        double count = 0.0;
        if (!next(property.CountType, count))
        {
          return false;
        }
        const std::size_t itemBytes = ascii ? 2 : property.Type.Size;
        const std::size_t left = ascii ? tokens.size() - token : cursor.GetRemainingBytes();
        if (count < 0 || count * static_cast<double>(ascii ? 1 : itemBytes) > left)
        {
          return failHere("the list '" + property.Name + "' claims " +
            std::to_string(static_cast<long long>(count)) + " items, more than " +
            (ascii ? "the line holds." : "the rest of the file holds."));
        }
        const bool indices = isFace && element.Indices == static_cast<int>(p);
        if (indices && count < 3)
        {
          return failHere("a face needs at least 3 vertices, this one has " +
            std::to_string(static_cast<long long>(count)) + ".");
        }
        for (long long item = 0; item < static_cast<long long>(count); ++item)
        {
          if (!next(property.Type, value))
          {
            return false;
          }
          if (indices)
          {
            if (property.Type.Floating)
            {
              return failHere("the vertex indices of '" + property.Name + "' are not integers.");
            }
            if (value < 0 || value >= static_cast<double>(numberOfVertices))
            {
              return failHere("vertex index " + std::to_string(static_cast<long long>(value)) +
                " is out of range [0, " + std::to_string(numberOfVertices) + ").");
            }
            mesh.Connectivity.push_back(static_cast<long long>(value));
          }
        }
      }
      if (ascii && token != tokens.size())
      {
        return failHere("the line has " + std::to_string(tokens.size()) +
          " values, more than "
          "the " +
          std::to_string(token) + " the header declares: do its counts match the file?");
      }
      if (isVertex)
      {
        mesh.Coordinates.insert(mesh.Coordinates.end(), values.begin(), values.end());
      }
      if (isFace && static_cast<long long>(mesh.Connectivity.size()) > cornerStart)
      {
        mesh.EndPolygon();
      }
    }
  }
  if (ascii && lines.NextContentLine(tokens))
  {
    return fail("content after the last element the header declares: do its counts match the "
                "file?");
  }
  if (!ascii && cursor.GetRemainingBytes() > 0)
  {
    return failAt("",
      std::to_string(cursor.GetRemainingBytes()) +
        " bytes after the last element the header declares: do its counts match the file?");
  }
  return true;
}

} // namespace meshskeleton
