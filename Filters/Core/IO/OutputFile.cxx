// SPDX-License-Identifier: BSD-3-Clause
#include "OutputFile.h"

#include <cerrno>
#include <climits>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <sys/stat.h>
#include <unistd.h>
#include <vector>

namespace meshskeleton
{

namespace
{

/// The folder part of `path` ("." when it has none) and its name part.
void SplitPath(const std::string& path, std::string& folder, std::string& name)
{
  const std::size_t slash = path.find_last_of('/');
  folder = slash == std::string::npos ? "." : slash == 0 ? "/" : path.substr(0, slash);
  name = slash == std::string::npos ? path : path.substr(slash + 1);
}

/// The folder of `path` resolved (links, "." and "..") followed by its name; "" when the folder
/// does not exist.
std::string ResolvedPath(const std::string& path)
{
  std::string folder, name;
  SplitPath(path, folder, name);
  char resolved[PATH_MAX];
  if (!::realpath(folder.c_str(), resolved))
  {
    return std::string();
  }
  return std::string(resolved) + "/" + name;
}

} // namespace

bool FileExists(const std::string& path)
{
  struct stat status;
  return ::stat(path.c_str(), &status) == 0;
}

bool IsSameFile(const std::string& a, const std::string& b)
{
  struct stat first, second;
  const bool firstExists = ::stat(a.c_str(), &first) == 0;
  const bool secondExists = ::stat(b.c_str(), &second) == 0;
  if (firstExists && secondExists)
  {
    return first.st_dev == second.st_dev && first.st_ino == second.st_ino;
  }
  if (firstExists != secondExists)
  {
    return false;
  }
  const std::string resolved = ResolvedPath(a);
  return !resolved.empty() && resolved == ResolvedPath(b);
}

std::string CheckOutputPath(const std::string& path)
{
  std::string folder, name;
  SplitPath(path, folder, name);
  if (name.empty())
  {
    return "'" + path + "' names a folder, not a file";
  }
  struct stat status;
  if (::stat(folder.c_str(), &status) != 0 || !S_ISDIR(status.st_mode))
  {
    return "the folder '" + folder + "' does not exist";
  }
  if (::access(folder.c_str(), W_OK | X_OK) != 0)
  {
    return "the folder '" + folder + "' is not writable";
  }
  if (::stat(path.c_str(), &status) == 0 && !S_ISREG(status.st_mode))
  {
    return "it exists and is not a regular file";
  }
  return std::string();
}

OutputFile::OutputFile(const std::string& target)
  : Target(target)
{
  std::string folder, name;
  SplitPath(target, folder, name);
  std::vector<char> pattern(folder.begin(), folder.end());
  const std::string suffix = "/." + name + ".XXXXXX";
  pattern.insert(pattern.end(), suffix.begin(), suffix.end());
  pattern.push_back('\0');
  const int descriptor = ::mkstemp(pattern.data());
  if (descriptor < 0)
  {
    this->Error = std::strerror(errno);
    return;
  }
  // mkstemp makes the file private; the output gets the permissions a new file would get.
  const mode_t mask = ::umask(0);
  ::umask(mask);
  ::fchmod(descriptor, 0666 & ~mask);
  ::close(descriptor);
  this->TemporaryPath = pattern.data();
}

OutputFile::~OutputFile()
{
  if (!this->Committed && !this->TemporaryPath.empty())
  {
    ::unlink(this->TemporaryPath.c_str());
  }
}

bool OutputFile::Commit()
{
  if (this->TemporaryPath.empty())
  {
    return false;
  }
  if (::rename(this->TemporaryPath.c_str(), this->Target.c_str()) != 0)
  {
    this->Error = std::strerror(errno);
    return false;
  }
  this->Committed = true;
  return true;
}

} // namespace meshskeleton
