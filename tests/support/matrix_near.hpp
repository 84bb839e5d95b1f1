#pragma once
// EXPECT_MATRIX_NEAR(a, b, tol): element-wise comparison of two Eigen objects of the same shape,
// reporting the first element that differs, with both matrices printed.

#include <Eigen/Core>
#include <gtest/gtest.h>
#include <sstream>

namespace nf::test {

template <class A, class B>
::testing::AssertionResult matrix_near(const char* a_expr, const char* b_expr, const char*,
                                       const Eigen::MatrixBase<A>& a, const Eigen::MatrixBase<B>& b, double tol) {
  if (a.rows() != b.rows() || a.cols() != b.cols()) {
    return ::testing::AssertionFailure() << a_expr << " is " << a.rows() << "x" << a.cols() << " but " << b_expr
                                         << " is " << b.rows() << "x" << b.cols();
  }
  for (Eigen::Index r = 0; r < a.rows(); ++r) {
    for (Eigen::Index c = 0; c < a.cols(); ++c) {
      const double d = std::abs(double(a(r, c)) - double(b(r, c)));
      if (!(d <= tol)) {
        std::ostringstream os;
        os.precision(17);
        os << a_expr << "(" << r << "," << c << ") = " << a(r, c) << " but " << b_expr << "(" << r << "," << c
           << ") = " << b(r, c) << " (difference " << d << ", tolerance " << tol << ")\n"
           << a_expr << " =\n"
           << a << "\n"
           << b_expr << " =\n"
           << b;
        return ::testing::AssertionFailure() << os.str();
      }
    }
  }
  return ::testing::AssertionSuccess();
}

}  // namespace nf::test

#define EXPECT_MATRIX_NEAR(a, b, tol) EXPECT_PRED_FORMAT3(::nf::test::matrix_near, a, b, tol)
#define ASSERT_MATRIX_NEAR(a, b, tol) ASSERT_PRED_FORMAT3(::nf::test::matrix_near, a, b, tol)
