// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file OutputFile.h
 * @brief Output files that are complete or absent: checked before any work, written to a
 *        temporary file in their own folder and renamed over the target only when complete, the
 *        outputs of one run all together.
 *
 * Files are compared by identity (device and inode) where they exist and by their resolved
 * folder and name where they do not, so `./in.off` is `in.off`, and a link is its target.
 */
#ifndef MeshSkeleton_OutputFile_h
#define MeshSkeleton_OutputFile_h

#include <memory>
#include <string>
#include <vector>

namespace meshskeleton
{

/// True when the paths `a` and `b` name the same file (existing or to be created).
bool IsSameFile(const std::string& a, const std::string& b);

/// True when `path` names an existing file of any kind (link targets followed).
bool FileExists(const std::string& path);

/// "" when `path` can be written as an output (its folder exists and is writable; if it exists,
/// it is a regular file); otherwise the reason, as "the folder 'x' does not exist".
std::string CheckOutputPath(const std::string& path);

/// A temporary file beside the target, renamed over it by Commit(); removed when not committed.
class OutputFile
{
public:
  /// Creates the temporary file for `target`; GetError() says why when it could not.
  explicit OutputFile(const std::string& target);
  ~OutputFile();
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;

  /// Where to write: the temporary file ("" when it could not be created).
  const std::string& GetTemporaryPath() const { return this->TemporaryPath; }
  const std::string& GetTarget() const { return this->Target; }
  const std::string& GetError() const { return this->Error; }

  /// Renames the temporary file over the target; false, with GetError() set, when it failed.
  bool Commit();

private:
  std::string Target;
  std::string TemporaryPath;
  std::string Error;
  bool Committed = false;
};

/// The outputs of one run, complete or absent together: each is written to its temporary file,
/// and Commit() renames them all only once every one was written. A rename that fails part way
/// undoes the renames before it: a replaced file is restored from a hard link kept beside it.
/// Files not committed are removed with the set.
class OutputFileSet
{
public:
  OutputFileSet() = default;
  ~OutputFileSet();
  OutputFileSet(const OutputFileSet&) = delete;
  OutputFileSet& operator=(const OutputFileSet&) = delete;

  /// A new temporary file for `target`; nullptr, with GetError() set, when it could not be made.
  OutputFile* Add(const std::string& target);

  /// Renames every file over its target; on a failure, none is (GetError() names the file).
  bool Commit();

  const std::string& GetError() const { return this->Error; }

private:
  std::vector<std::unique_ptr<OutputFile>> Files;
  std::string Error;
};

} // namespace meshskeleton

#endif
