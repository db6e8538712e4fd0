// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file MeshFile.h
 * @brief Reads a whole input file into memory, once, refusing what is not a regular file.
 *
 * The file is opened without blocking and checked on the open descriptor (fstat), so a FIFO, a
 * device or a directory is refused without being read or waited on, and the path is opened only
 * once (a second open could see another file, or hang on a FIFO).
 */
#ifndef MeshSkeleton_MeshFile_h
#define MeshSkeleton_MeshFile_h

#include <string>

namespace meshskeleton
{

/// The bytes of the regular file `path` in `content`; false, with `error` set to one line naming
/// the file and the reason, when it cannot be opened, is not a regular file or cannot be read.
bool ReadRegularFile(const std::string& path, std::string& content, std::string& error);

} // namespace meshskeleton

#endif
