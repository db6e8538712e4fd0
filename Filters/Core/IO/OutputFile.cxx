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

OutputFileSet::~OutputFileSet() = default;

OutputFile* OutputFileSet::Add(const std::string& target)
{
  this->Files.push_back(std::make_unique<OutputFile>(target));
  OutputFile* file = this->Files.back().get();
  if (file->GetTemporaryPath().empty())
  {
    this->Error = "cannot write '" + target + "': " + file->GetError();
    return nullptr;
  }
  return file;
}

bool OutputFileSet::Commit()
{
  for (const auto& file : this->Files)
  {
    if (file->GetTemporaryPath().empty())
    {
      this->Error = "cannot write '" + file->GetTarget() + "': " + file->GetError();
      return false;
    }
  }
  // A hard link to each file about to be replaced, so that a failed rename can put it back.
  std::vector<std::string> backups(this->Files.size());
  std::vector<char> existed(this->Files.size(), 0);
  for (std::size_t i = 0; i < this->Files.size(); ++i)
  {
    const std::string& target = this->Files[i]->GetTarget();
    existed[i] = FileExists(target) ? 1 : 0;
    if (existed[i])
    {
      const std::string candidate = this->Files[i]->GetTemporaryPath() + ".old";
      if (::link(target.c_str(), candidate.c_str()) == 0)
      {
        backups[i] = candidate;
      }
    }
  }
  std::size_t renamed = 0;
  for (; renamed < this->Files.size(); ++renamed)
  {
    if (!this->Files[renamed]->Commit())
    {
      this->Error = "cannot write '" + this->Files[renamed]->GetTarget() +
        "': " + this->Files[renamed]->GetError();
      break;
    }
  }
  const bool committed = renamed == this->Files.size();
  for (std::size_t i = 0; i < this->Files.size(); ++i)
  {
    const std::string& target = this->Files[i]->GetTarget();
    if (!committed && i < renamed)
    {
      // Undone: the file it replaced back, or none where there was none.
      if (!backups[i].empty())
      {
        ::rename(backups[i].c_str(), target.c_str());
      }
      else if (!existed[i])
      {
        ::unlink(target.c_str());
      }
    }
    if (!backups[i].empty())
    {
      ::unlink(backups[i].c_str());
    }
  }
  return committed;
}

} // namespace meshskeleton
