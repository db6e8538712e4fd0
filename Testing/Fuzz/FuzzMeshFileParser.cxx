// SPDX-License-Identifier: BSD-3-Clause
// libFuzzer harness: the format-dispatching parser (every format the cores parse or check). The
// first byte chooses the format, the rest is the file.
#include "FuzzChecks.h"
#include "MeshFileParser.h"

#include <cstddef>
#include <cstdint>
#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  if (size == 0)
  {
    return 0;
  }
  static const char* const names[] = { "fuzz.off", "fuzz.obj", "fuzz.ply", "fuzz.stl", "fuzz.vtk" };
  const std::string name = names[data[0] % 5];
  const meshskeleton::MeshFileFormat format = meshskeleton::FindMeshFileFormat(name);
  meshskeleton::PolygonMesh mesh;
  std::string error;
  const bool parsed = meshskeleton::ParseMeshFile(
    format, std::string_view(reinterpret_cast<const char*>(data) + 1, size - 1), name, mesh, error);
  meshskeleton::CheckParse(parsed, mesh, error);
  return 0;
}
