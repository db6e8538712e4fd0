// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file MeshSkeletonTestUtilities.h
 * @brief Small helpers shared by the C++ tests: named checks that print what they measured, and
 *        the rule for data from ../shared (missing: skipped locally, a failure under CI=true).
 */
#ifndef MeshSkeletonTestUtilities_h
#define MeshSkeletonTestUtilities_h

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <string>
#include <utility>

namespace meshskeleton
{
namespace testing
{

/// VTK's return code for a skipped test (ctest SKIP_RETURN_CODE).
constexpr int SkipReturnCode = 125;

/// Named checks: each prints "ok" or "FAILED" with its details; Result() is the exit status.
class Checker
{
public:
  explicit Checker(std::string testName)
    : TestName(std::move(testName))
  {
  }

  bool True(const std::string& what, bool condition, const std::string& detail = std::string())
  {
    std::cout << (condition ? "  ok     " : "  FAILED ") << what
              << (detail.empty() ? "" : " [" + detail + "]") << "\n";
    this->Failures += condition ? 0 : 1;
    return condition;
  }

  template <typename A, typename B>
  bool Equal(const std::string& what, const A& actual, const B& expected)
  {
    return this->True(what, actual == static_cast<A>(expected),
      "got " + std::to_string(actual) + ", expected " + std::to_string(expected));
  }

  bool Near(const std::string& what, double actual, double expected, double tolerance)
  {
    return this->True(what, std::abs(actual - expected) <= tolerance,
      "got " + std::to_string(actual) + ", expected " + std::to_string(expected) + " +- " +
        std::to_string(tolerance));
  }

  /// Checks `condition` and prints the value it was decided on against its limit, so that the
  /// log shows the margin of a passing check too (the tolerances are set from these values).
  bool Measured(const std::string& what, bool condition, double measured, double limit)
  {
    char detail[64];
    std::snprintf(detail, sizeof(detail), "measured %.6g, limit %.6g", measured, limit);
    return this->True(what, condition, detail);
  }

  bool HasFailures() const { return this->Failures > 0; }

  int Result() const
  {
    std::cout << this->TestName << ": " << this->Failures << " check(s) failed\n";
    return this->Failures == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
  }

private:
  std::string TestName;
  int Failures = 0;
};

/// CI=true: shared data that is missing is a failure there, not a skip.
inline bool IsContinuousIntegration()
{
  const char* ci = std::getenv("CI");
  return ci && std::string(ci) == "true";
}

/// True when `path` can be read. Otherwise says why: under CI=true a missing shared file is a
/// failure (the caller must fail), elsewhere the test is skipped (exit with SkipReturnCode).
inline bool RequireSharedFile(const std::string& path)
{
  if (std::ifstream(path))
  {
    return true;
  }
  if (IsContinuousIntegration())
  {
    std::cerr << "FAILED: " << path << " is missing, and CI=true requires ../shared/data\n";
    std::exit(EXIT_FAILURE);
  }
  std::cerr << "SKIPPED: " << path << " is missing (../shared/data is not beside the checkout)\n";
  std::exit(SkipReturnCode);
}

} // namespace testing
} // namespace meshskeleton

#endif
