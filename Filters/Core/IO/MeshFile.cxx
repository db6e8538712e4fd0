// SPDX-License-Identifier: BSD-3-Clause
#include "MeshFile.h"

#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace meshskeleton
{

namespace
{

/// Closes the descriptor when it goes out of scope.
class Descriptor
{
public:
  explicit Descriptor(int descriptor)
    : Value(descriptor)
  {
  }
  ~Descriptor()
  {
    if (this->Value >= 0)
    {
      ::close(this->Value);
    }
  }
  Descriptor(const Descriptor&) = delete;
  Descriptor& operator=(const Descriptor&) = delete;
  int Get() const { return this->Value; }

private:
  int Value;
};

const char* KindOfFile(mode_t mode)
{
  if (S_ISDIR(mode))
  {
    return "a directory";
  }
  if (S_ISFIFO(mode))
  {
    return "a FIFO";
  }
  if (S_ISSOCK(mode))
  {
    return "a socket";
  }
  if (S_ISCHR(mode) || S_ISBLK(mode))
  {
    return "a device";
  }
  return "not a regular file";
}

} // namespace

bool ReadRegularFile(const std::string& path, std::string& content, std::string& error)
{
  content.clear();
  // O_NONBLOCK: opening a FIFO without a writer would otherwise wait for one.
  const Descriptor file(::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC));
  if (file.Get() < 0)
  {
    error = "Cannot open '" + path + "': " + std::strerror(errno) + ".";
    return false;
  }
  struct stat status;
  if (::fstat(file.Get(), &status) != 0)
  {
    error = "Cannot open '" + path + "': " + std::strerror(errno) + ".";
    return false;
  }
  if (!S_ISREG(status.st_mode))
  {
    error = path + ": " + KindOfFile(status.st_mode) + ", not a mesh file.";
    return false;
  }
  // A regular file never blocks; the size is a hint (the file may change while it is read).
  content.reserve(static_cast<std::size_t>(status.st_size));
  char buffer[1 << 16];
  for (;;)
  {
    const ssize_t count = ::read(file.Get(), buffer, sizeof(buffer));
    if (count < 0 && errno == EINTR)
    {
      continue;
    }
    if (count < 0)
    {
      error = "Cannot read '" + path + "': " + std::strerror(errno) + ".";
      content.clear();
      return false;
    }
    if (count == 0)
    {
      return true;
    }
    content.append(buffer, static_cast<std::size_t>(count));
  }
}

} // namespace meshskeleton
