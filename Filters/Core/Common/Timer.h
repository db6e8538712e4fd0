// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file Timer.h
 * @brief Wall-clock seconds of a stage, as the cores and filters report them.
 */
#ifndef MeshSkeleton_Timer_h
#define MeshSkeleton_Timer_h

#include <chrono>

namespace meshskeleton
{

/// Measures from its construction (or the last Restart) to each GetSeconds().
class Timer
{
public:
  Timer()
    : Start(std::chrono::steady_clock::now())
  {
  }
  void Restart() { this->Start = std::chrono::steady_clock::now(); }
  double GetSeconds() const
  {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - this->Start).count();
  }

private:
  std::chrono::steady_clock::time_point Start;
};

} // namespace meshskeleton

#endif
