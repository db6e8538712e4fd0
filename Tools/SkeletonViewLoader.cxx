// SPDX-License-Identifier: BSD-3-Clause
#include "SkeletonViewLoader.h"

#include <dlfcn.h>

namespace meshskeleton
{

const SkeletonViewFunctions* LoadSkeletonView(std::string& error)
{
  static std::string loadError;
  static const SkeletonViewFunctions* const functions = []() -> const SkeletonViewFunctions*
  {
    // The library stays loaded until exit: VTK's object factories keep its rendering overrides.
    void* library = dlopen(MESHSKELETON_VIEW_LIBRARY, RTLD_NOW | RTLD_LOCAL);
    if (!library)
    {
      loadError = std::string("the picture library cannot be loaded: ") + dlerror();
      return nullptr;
    }
    using Entry = const SkeletonViewFunctions* (*)();
    auto entry = reinterpret_cast<Entry>(dlsym(library, "MeshSkeletonViewFunctions"));
    if (!entry)
    {
      loadError = std::string("the picture library has no entry point: ") + dlerror();
      return nullptr;
    }
    return entry();
  }();
  error = loadError;
  return functions;
}

} // namespace meshskeleton
