// SPDX-License-Identifier: BSD-3-Clause
#include "SMPParallelFor.h"

#include "vtkSMPTools.h"

#include <cstdlib>
#include <string>

namespace meshskeleton
{

void SelectThreadedSMPBackend()
{
  if (!std::getenv("VTK_SMP_BACKEND_IN_USE") &&
    std::string(vtkSMPTools::GetBackend()) == "Sequential")
  {
    vtkSMPTools::SetBackend("STDThread");
  }
}

ParallelFor MakeSMPParallelFor()
{
  SelectThreadedSMPBackend();
  return [](std::int64_t begin, std::int64_t end,
           const std::function<void(std::int64_t, std::int64_t)>& body)
  {
    // Grain 1: rows (one geodesic solve each) are expensive and of uneven cost.
    vtkSMPTools::For(
      begin, end, 1, [&body](std::int64_t first, std::int64_t last) { body(first, last); });
  };
}

} // namespace meshskeleton
