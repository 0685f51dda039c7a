#include <gtest/gtest.h>

#include <vector>

#include "airet/bayes/learning.hpp"

using namespace airet::bayes;

TEST(BayesLearning, PriorMeanAndStrength) {
  const auto beta = BetaReliability::from_mean(0.98, 50);
  EXPECT_NEAR(beta.alpha, 49.0, 1e-12);
  EXPECT_NEAR(beta.beta, 1.0, 1e-12);
  EXPECT_NEAR(beta.mean(), 0.98, 1e-12);
  EXPECT_THROW(BetaReliability::from_mean(1.2, 10), std::invalid_argument);
  EXPECT_THROW(BetaReliability::from_mean(0.5, 0), std::invalid_argument);
}

TEST(BayesLearning, OutcomesMoveTheMeanStrengthControlsHowFast) {
  auto weak = BetaReliability::from_mean(0.9, 10);
  auto strong = BetaReliability::from_mean(0.9, 1000);
  for (int i = 0; i < 10; ++i) {
    weak.observe(0, 1);
    strong.observe(0, 1);
  }
  EXPECT_NEAR(weak.mean(), 9.0 / 20.0, 1e-12);
  EXPECT_LT(weak.mean(), 0.5);
  EXPECT_GT(strong.mean(), 0.88);
  EXPECT_THROW(weak.observe(-1, 0), std::invalid_argument);
}

TEST(BayesLearning, FailureBlamesTheLeastReliableFactorMost) {
  const std::vector<double> r{0.99, 0.9, 0.5};
  const auto blame = failure_responsibilities(r);
  const double any_fails = 1 - 0.99 * 0.9 * 0.5;
  ASSERT_EQ(blame.size(), 3u);
  EXPECT_NEAR(blame[0], 0.01 / any_fails, 1e-12);
  EXPECT_NEAR(blame[2], 0.5 / any_fails, 1e-12);
  EXPECT_LT(blame[0], blame[1]);
  EXPECT_LT(blame[1], blame[2]);
  // A single factor is certainly to blame.
  EXPECT_NEAR(failure_responsibilities(std::vector<double>{0.7})[0], 1.0, 1e-12);
  EXPECT_EQ(failure_responsibilities(std::vector<double>{1.0, 1.0})[0], 0.0);
}
