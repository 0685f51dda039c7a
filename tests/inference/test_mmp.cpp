// Marginal message passing (mmp.hpp). The step-by-step match with pymdp's run_mmp is checked in
// tests/python/test_agent_mmp.py against a numpy reference; here: what the scheme must converge
// to, and its refusals.
#include <gtest/gtest.h>

#include "airet/inference/mmp.hpp"

using namespace airet::inference;

namespace {

std::vector<std::vector<Matrix>> flip_or_stay() {
  Matrix stay = Matrix::Identity(2, 2), flip(2, 2);
  flip << 0, 1, 1, 0;
  return {{stay, flip}};
}

}  // namespace

TEST(Mmp, OneObservedStepConvergesToBayesRule) {
  // One observation, one future step: step 0 has no backward message (pymdp's future_cutoff),
  // so its gradient flow ends at softmax(ln P(o|s) + ln prior), the exact posterior.
  const auto B = flip_or_stay();
  const Vector lik = (Vector(2) << 0.9, 0.2).finished();
  const Vector prior = (Vector(2) << 0.3, 0.7).finished();
  MmpParams p;
  p.num_iter = 400;
  const MmpResult r = run_mmp({lik}, B, mmp_backward_transitions(B), {{1}}, 1, {prior}, p);
  ASSERT_EQ(r.qs_seq.size(), 2u);
  const Vector bayes = (lik.array() * prior.array()).matrix() / lik.dot(prior);
  EXPECT_NEAR(r.qs_seq[0][0](0), bayes(0), 1e-9);
  // The next step is the flip of it (no observation there).
  EXPECT_NEAR(r.qs_seq[1][0](1), bayes(0), 1e-6);
  for (const auto& step : r.qs_seq) EXPECT_NEAR(step[0].sum(), 1.0, 1e-12);
}

TEST(Mmp, BackwardTransitionsAreNormalisedTransposes) {
  Matrix b(2, 2);
  b << 0.8, 0.5, 0.2, 0.5;
  const auto T = mmp_backward_transitions({{b}});
  // T(v, s) = B(s, v) / sum_v' B(s, v') (+1e-16 each).
  EXPECT_NEAR(T[0][0](0, 0), 0.8 / 1.3, 1e-12);
  EXPECT_NEAR(T[0][0](1, 0), 0.5 / 1.3, 1e-12);
  EXPECT_NEAR(T[0][0](0, 1), 0.2 / 0.7, 1e-12);
  EXPECT_NEAR(T[0][0].col(1).sum(), 1.0, 1e-12);
}

TEST(Mmp, RefusesAWindowWithoutItsActions) {
  const auto B = flip_or_stay();
  const Vector lik = Vector::Constant(2, 0.5);
  const Vector prior = Vector::Constant(2, 0.5);
  // Two observations and a 1-step policy need 2 action rows; one given.
  EXPECT_THROW(run_mmp({lik, lik}, B, mmp_backward_transitions(B), {{0}}, 1, {prior}, {}),
               ModelError);
  EXPECT_THROW(run_mmp({lik}, B, mmp_backward_transitions(B), {{2}}, 1, {prior}, {}), ModelError);
  EXPECT_THROW(run_mmp({Vector::Ones(3)}, B, mmp_backward_transitions(B), {{0}}, 1, {prior}, {}),
               ModelError);
}

TEST(Mmp, PosteriorsPerPolicyAndTheirAverage) {
  const auto B = flip_or_stay();
  const Vector lik = (Vector(2) << 0.9, 0.1).finished();
  const std::vector<Policy> policies = {{{0}}, {{1}}};
  const MmpPosterior post = update_posterior_states_full(
      {lik}, B, mmp_backward_transitions(B), policies, {}, {{Vector::Constant(2, 0.5)}}, {});
  ASSERT_EQ(post.qs_seq_pi.size(), 2u);
  // Staying keeps the likely state likely, flipping swaps it.
  EXPECT_GT(post.qs_seq_pi[0][1][0](0), 0.5);
  EXPECT_LT(post.qs_seq_pi[1][1][0](0), 0.5);
  const auto avg = average_states_over_policies({post.qs_seq_pi[0][1], post.qs_seq_pi[1][1]},
                                                (Vector(2) << 0.25, 0.75).finished());
  EXPECT_NEAR(avg[0](0), 0.25 * post.qs_seq_pi[0][1][0](0) + 0.75 * post.qs_seq_pi[1][1][0](0),
              1e-15);
  EXPECT_THROW(update_posterior_states_full({lik}, B, mmp_backward_transitions(B), policies, {},
                                            {{Vector::Constant(2, 0.5)}, {}, {}}, {}),
               ModelError);
}
