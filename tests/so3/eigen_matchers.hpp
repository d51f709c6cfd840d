#pragma once
// EXPECT_NEAR for Eigen types (manif's EXPECT_EIGEN_NEAR): compares element-wise with an absolute
// tolerance and prints both matrices and the largest difference on failure.
#include <gtest/gtest.h>
#include <Eigen/Core>

#include <sstream>

namespace rotviz::so3::testing {

template <typename A, typename B>
::testing::AssertionResult eigen_near(const char* a_expr, const char* b_expr, const char*,
                                      const Eigen::MatrixBase<A>& a, const Eigen::MatrixBase<B>& b,
                                      double tol) {
  if (a.rows() != b.rows() || a.cols() != b.cols())
    return ::testing::AssertionFailure() << a_expr << " and " << b_expr << " differ in shape";
  const double diff = (a - b).cwiseAbs().maxCoeff();
  if (diff <= tol) return ::testing::AssertionSuccess();
  std::ostringstream os;
  os.precision(17);
  os << a_expr << " and " << b_expr << " differ by " << diff << " > " << tol << "\n"
     << a_expr << " =\n"
     << a << "\n"
     << b_expr << " =\n"
     << b;
  return ::testing::AssertionFailure() << os.str();
}

}  // namespace rotviz::so3::testing

#define EXPECT_EIGEN_NEAR(a, b, tol) \
  EXPECT_PRED_FORMAT3(::rotviz::so3::testing::eigen_near, a, b, tol)
#define ASSERT_EIGEN_NEAR(a, b, tol) \
  ASSERT_PRED_FORMAT3(::rotviz::so3::testing::eigen_near, a, b, tol)
