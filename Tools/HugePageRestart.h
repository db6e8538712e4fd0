// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file HugePageRestart.h
 * @brief Restarts mesh-skeleton, before any work, with glibc's allocator asking for transparent
 *        huge pages, when the input is large and the kernel gives them only on request.
 *
 * On a large mesh most of the run goes through arrays of millions of entries (the mesh's
 * adjacency, the inside tester's tree, the searches' heaps and distances, meshoptimizer's
 * tables), in 4 KiB pages: one page fault per page and a TLB miss on most random accesses. With
 * the kernel's transparent huge pages set to `madvise`, glibc's malloc backs its large blocks
 * with 2 MiB pages only when the tunable glibc.malloc.hugetlb is 1, and tunables are read when
 * the process starts: hence a restart of the same program, with the same arguments (figures in
 * DESIGN.md, Start-up and scaling). The results do not change: only where the memory lies.
 */
#ifndef MeshSkeletonHugePageRestart_h
#define MeshSkeletonHugePageRestart_h

#include <string>

namespace meshskeleton
{

/// Replaces the running program by itself (`argv`, the same process id) with
/// glibc.malloc.hugetlb=1 added to GLIBC_TUNABLES, when the file `input` has at least
/// `minimumBytes` bytes, the kernel's transparent huge pages are set to `madvise` and
/// GLIBC_TUNABLES does not set glibc.malloc.hugetlb already (so that a restarted program goes
/// on, and `glibc.malloc.hugetlb=0` turns the restart off). Returns when it does not restart,
/// or when the restart failed, with the environment as it was.
void RestartWithHugePagesIfLarge(char* argv[], const std::string& input, long long minimumBytes);

} // namespace meshskeleton

#endif
