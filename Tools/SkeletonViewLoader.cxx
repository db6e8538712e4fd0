// SPDX-License-Identifier: BSD-3-Clause
#include "SkeletonViewLoader.h"

#include <dlfcn.h>
#include <limits.h>
#include <unistd.h>

namespace meshskeleton
{

const SkeletonViewFunctions* LoadSkeletonView(std::string& error)
{
  static std::string loadError;
  static const SkeletonViewFunctions* const functions = []() -> const SkeletonViewFunctions*
  {
    // By its path from the program's own folder first: under AddressSanitizer, dlopen is
    // called from the sanitizer's runtime, whose run path is not the program's. The library
    // stays loaded until exit: VTK's object factories keep its rendering overrides.
    void* library = nullptr;
    char program[PATH_MAX];
    const ssize_t length = readlink("/proc/self/exe", program, sizeof(program) - 1);
    if (length > 0)
    {
      const std::string path(program, static_cast<std::size_t>(length));
      const std::string folder = path.substr(0, path.find_last_of('/'));
      const std::string beside = folder + "/" MESHSKELETON_BIN_TO_LIB "/" MESHSKELETON_VIEW_LIBRARY;
      library = dlopen(beside.c_str(), RTLD_NOW | RTLD_LOCAL);
    }
    if (!library)
    {
      library = dlopen(MESHSKELETON_VIEW_LIBRARY, RTLD_NOW | RTLD_LOCAL);
    }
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
