#include <cmath>

#include <gtest/gtest.h>

#include "airet/inference/maths.hpp"

using namespace airet::inference;

TEST(InferenceMaths, SoftmaxSubtractsMaxAndNormalises) {
  Vector x(3);
  x << 1000.0, 1001.0, 999.0;  // would overflow without the max subtraction
  const Vector p = softmax(x);
  EXPECT_NEAR(p.sum(), 1.0, 1e-15);
  EXPECT_NEAR(p(1) / p(0), std::exp(1.0), 1e-12);
}

TEST(InferenceMaths, SpmLogUsesTheGuard) {
  EXPECT_NEAR(spm_log(0.0), std::log(1e-16), 1e-12);
  EXPECT_NEAR(spm_log(0.5), std::log(0.5 + 1e-16), 1e-15);
}

TEST(InferenceMaths, JointIsCOrderOuterProduct) {
  Vector a(2), b(3);
  a << 0.2, 0.8;
  b << 0.1, 0.3, 0.6;
  const Vector j = joint({a, b});
  ASSERT_EQ(j.size(), 6);
  EXPECT_DOUBLE_EQ(j(1), 0.2 * 0.3);  // (s0=0, s1=1): the last factor varies fastest
  EXPECT_DOUBLE_EQ(j(3), 0.8 * 0.1);
}

TEST(InferenceMaths, ArgmaxTakesTheFirstMaximum) {
  Vector x(4);
  x << 0.1, 0.4, 0.4, 0.1;
  EXPECT_EQ(argmax(x), 1u);
}

TEST(InferenceMaths, EntropyOfUniform) {
  EXPECT_NEAR(entropy(Vector::Constant(4, 0.25)), std::log(4.0), 1e-12);
}

TEST(InferenceMaths, WnormMatchesSpmFormulaAndMask) {
  Matrix p(2, 1);
  p << 2.0, 0.0;
  const Matrix w = wnorm_masked(p);
  EXPECT_NEAR(w(0, 0), 1.0 / (2.0 + 2e-16) - 1.0 / (2.0 + 1e-16), 1e-15);
  EXPECT_EQ(w(1, 0), 0.0);  // structural zero is masked
}
