// Matrix assertions that print both sides and their difference (cf. manif's gtest_eigen_utils).
#pragma once

#include <gtest/gtest.h>
#include <Eigen/Core>
#include <sstream>

namespace arcid::test {

template <typename A, typename B>
::testing::AssertionResult near(const Eigen::MatrixBase<A>& actual,
                                const Eigen::MatrixBase<B>& expected, double tolerance) {
  if (actual.rows() == expected.rows() && actual.cols() == expected.cols() &&
      (actual - expected).cwiseAbs().maxCoeff() <= tolerance) {
    return ::testing::AssertionSuccess();
  }
  std::ostringstream os;
  os.precision(17);
  os << "\nactual:\n" << actual << "\nexpected:\n" << expected;
  if (actual.rows() == expected.rows() && actual.cols() == expected.cols()) {
    os << "\ndifference (max " << (actual - expected).cwiseAbs().maxCoeff() << " > " << tolerance
       << "):\n"
       << (actual - expected);
  }
  return ::testing::AssertionFailure() << os.str();
}

}  // namespace arcid::test

#define ARCID_EXPECT_NEAR(actual, expected, tol) \
  EXPECT_TRUE(::arcid::test::near((actual), (expected), (tol)))
