#include <random>

#include <gtest/gtest.h>

#include "airet/inference/control.hpp"

using namespace airet::inference;

namespace {
Vector v(std::initializer_list<double> xs) {
  Vector out(static_cast<Eigen::Index>(xs.size()));
  Eigen::Index i = 0;
  for (double x : xs) out(i++) = x;
  return out;
}
}  // namespace

TEST(ActionChoice, MarginalUsesFirstStepAndFirstIndexOnTies) {
  const auto policies = construct_policies({3}, 2);  // 9 policies
  Vector q = Vector::Zero(9);
  q(1) = 0.25;  // [0, 1]
  q(3) = 0.25;  // [1, 0]
  q(5) = 0.5;   // [1, 2]
  q(8) = 0.0;
  std::mt19937_64 rng(0);
  // First-step marginal: action 0 -> 0.25, action 1 -> 0.75.
  ActionChoice c = select_action(q, policies, {3}, Params{}, rng);
  EXPECT_NEAR(c.action_marginals[0](1), 0.75, 1e-15);
  EXPECT_EQ(c.action[0], 1);
  Vector tie = Vector::Zero(9);
  tie(0) = 0.5;  // [0, 0]
  tie(4) = 0.5;  // [1, 1]
  c = select_action(tie, policies, {3}, Params{}, rng);
  EXPECT_EQ(c.action[0], 0);  // the first index wins
  EXPECT_NEAR(c.p_actions[0](0), softmax(16.0 * spm_log(c.action_marginals[0]))(0), 1e-15);
}

TEST(ActionChoice, FullModeTakesTheBestPolicysFirstStep) {
  const auto policies = construct_policies({2, 2}, 1);
  const Vector q = v({0.1, 0.2, 0.6, 0.1});
  Params p;
  p.sampling_mode = SamplingMode::Full;
  std::mt19937_64 rng(0);
  const ActionChoice c = select_action(q, policies, {2, 2}, p, rng);
  EXPECT_EQ(c.policy_index, 2u);
  EXPECT_EQ(c.action, (std::vector<int>{1, 0}));
  EXPECT_NEAR(c.p_policies(2), softmax(16.0 * spm_log(q))(2), 1e-15);
}

TEST(ActionChoice, StochasticIsSeededAndFollowsAlpha) {
  const auto policies = construct_policies({2}, 1);
  const Vector q = v({0.4, 0.6});
  Params p;
  p.action_selection = ActionSelection::Stochastic;
  p.alpha = 1.0;  // p_actions = marginal itself
  std::mt19937_64 a(7), b(7);
  int ones = 0;
  for (int i = 0; i < 4000; ++i) {
    const int x = select_action(q, policies, {2}, p, a).action[0];
    EXPECT_EQ(x, select_action(q, policies, {2}, p, b).action[0]);  // reproducible
    ones += x;
  }
  EXPECT_NEAR(ones / 4000.0, 0.6, 0.04);
}
