// SPDX-License-Identifier: BSD-3-Clause
// libFuzzer harness: the strict OFF parser on arbitrary bytes.
#include "FuzzChecks.h"
#include "OFFParser.h"

#include <cstddef>
#include <cstdint>
#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  meshskeleton::PolygonMesh mesh;
  std::string error;
  const bool parsed = meshskeleton::ParseOFF(
    std::string_view(reinterpret_cast<const char*>(data), size), "fuzz.off", mesh, error);
  meshskeleton::CheckParse(parsed, mesh, error);
  return 0;
}
