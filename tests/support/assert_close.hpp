// One tolerance rule for physics assertions: |actual - expected| <= rel * max(|expected|, scale).
// `scale` stops a relative tolerance from collapsing to zero when the expected value is ~0
// (cf. OpenMM's ASSERT_EQUAL_TOL). Every use states its tolerance and why next to it.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace dem::test {

inline ::testing::AssertionResult close_rel(double actual, double expected, double rel, double scale = 1e-300) {
  const double tol = rel * std::max(std::fabs(expected), scale);
  if (std::fabs(actual - expected) <= tol) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "actual " << actual << " vs expected " << expected << ": |diff| = "
                                       << std::fabs(actual - expected) << " > tol " << tol << " (rel " << rel << ")";
}

}  // namespace dem::test
#define EXPECT_CLOSE_REL(actual, expected, rel) EXPECT_TRUE(::dem::test::close_rel((actual), (expected), (rel)))

#include <cstdio>
namespace dem::test {
// Prints a measured value beside its reference, for the record (closing notes quote these lines).
inline void report(const char* what, double measured, double expected) {
  std::printf("[measured] %s: %.9g (reference %.9g, rel diff %.3g)\n", what, measured, expected,
              expected != 0 ? (measured - expected) / expected : measured - expected);
}
}  // namespace dem::test
