// SPDX-License-Identifier: BSD-3-Clause
#include "MeshFileParser.h"

#include "LegacyVTKCheck.h"
#include "OBJParser.h"
#include "OFFParser.h"
#include "PLYParser.h"
#include "STLParser.h"

#include <algorithm>
#include <cctype>

namespace meshskeleton
{

MeshFileFormat FindMeshFileFormat(const std::string& fileName)
{
  const std::size_t dot = fileName.find_last_of('.');
  const std::size_t slash = fileName.find_last_of('/');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash))
  {
    return MeshFileFormat::Unsupported;
  }
  std::string extension = fileName.substr(dot + 1);
  std::transform(extension.begin(), extension.end(), extension.begin(),
    [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  const std::pair<const char*, MeshFileFormat> formats[] = { { "off", MeshFileFormat::OFF },
    { "obj", MeshFileFormat::OBJ }, { "ply", MeshFileFormat::PLY }, { "stl", MeshFileFormat::STL },
    { "vtk", MeshFileFormat::LegacyVTK }, { "vtp", MeshFileFormat::XMLPolyData } };
  for (const auto& format : formats)
  {
    if (extension == format.first)
    {
      return format.second;
    }
  }
  return MeshFileFormat::Unsupported;
}

const char* GetSupportedMeshExtensions()
{
  return "off obj ply stl vtp vtk";
}

bool ParseMeshFile(MeshFileFormat format, std::string_view text, const std::string& fileName,
  PolygonMesh& mesh, std::string& error)
{
  mesh = PolygonMesh();
  switch (format)
  {
    case MeshFileFormat::OFF:
      return ParseOFF(text, fileName, mesh, error);
    case MeshFileFormat::OBJ:
      return ParseOBJ(text, fileName, mesh, error);
    case MeshFileFormat::PLY:
      return ParsePLY(text, fileName, mesh, error);
    case MeshFileFormat::STL:
      return ParseSTL(text, fileName, mesh, error);
    case MeshFileFormat::LegacyVTK:
      return CheckLegacyVTK(text, fileName, error);
    default:
      error = fileName + ": not a format parsed here.";
      return false;
  }
}

} // namespace meshskeleton
