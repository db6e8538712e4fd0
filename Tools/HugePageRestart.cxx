// SPDX-License-Identifier: BSD-3-Clause
#include "HugePageRestart.h"

#include <cstdlib>
#include <fstream>
#include <string>
#include <sys/stat.h>
#include <unistd.h>

namespace meshskeleton
{

namespace
{

/// The kernel gives transparent huge pages to memory that asks for them, and only to that.
bool HugePagesOnRequest()
{
  std::ifstream mode("/sys/kernel/mm/transparent_hugepage/enabled");
  std::string line;
  return std::getline(mode, line) && line.find("[madvise]") != std::string::npos;
}

} // namespace

void RestartWithHugePagesIfLarge(char* argv[], const std::string& input, long long minimumBytes)
{
  const char* tunables = std::getenv("GLIBC_TUNABLES");
  const std::string given = tunables ? tunables : "";
  if (given.find("glibc.malloc.hugetlb") != std::string::npos)
  {
    return;
  }
  struct stat status;
  if (stat(input.c_str(), &status) != 0 || !S_ISREG(status.st_mode) ||
    static_cast<long long>(status.st_size) < minimumBytes || !HugePagesOnRequest())
  {
    return;
  }
  const std::string wanted = (given.empty() ? "" : given + ":") + "glibc.malloc.hugetlb=1";
  if (setenv("GLIBC_TUNABLES", wanted.c_str(), 1) != 0)
  {
    return;
  }
  execv("/proc/self/exe", argv);
  // Not restarted (no /proc, say): the run goes on as it is, in small pages.
  if (tunables)
  {
    setenv("GLIBC_TUNABLES", given.c_str(), 1);
  }
  else
  {
    unsetenv("GLIBC_TUNABLES");
  }
}

} // namespace meshskeleton
