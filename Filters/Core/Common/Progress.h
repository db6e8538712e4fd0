// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file Progress.h
 * @brief How a long core reports its progress and is asked to stop.
 */
#ifndef MeshSkeleton_Progress_h
#define MeshSkeleton_Progress_h

#include <functional>

namespace meshskeleton
{

/// Receives the completed fraction in [0, 1]; returning false aborts the run. An empty function
/// never aborts.
using ProgressFunction = std::function<bool(double fraction)>;

/// Calls `progress` (when set) with `fraction`; false when it asks to abort.
inline bool ReportProgress(const ProgressFunction& progress, double fraction)
{
  return !progress || progress(fraction);
}

/// The progress of a sub-step that covers [begin, end] of `progress`'s range: its fraction f is
/// reported as begin + (end - begin) f.
inline ProgressFunction MakeSubProgress(const ProgressFunction& progress, double begin, double end)
{
  return [progress, begin, end](double fraction)
  { return ReportProgress(progress, begin + (end - begin) * fraction); };
}

} // namespace meshskeleton

#endif
