#include <gtest/gtest.h>

#include "airet/inference/agent.hpp"
#include "airet/inference/learning.hpp"

using namespace airet::inference;

namespace {
GenerativeModel model_with_priors() {
  GenerativeModel m;
  m.num_states = {2};
  m.num_controls = {2};
  m.num_obs = {2};
  Matrix A(2, 2);
  A << 0.75, 0.0, 0.25, 1.0;  // A[0][0][1] is a structural zero
  m.A = {A};
  Matrix swap(2, 2);
  swap << 0.5, 0.5, 0.5, 0.5;
  m.B = {{Matrix::Identity(2, 2), swap}};
  Matrix pA(2, 2);
  pA << 3.0, 0.0, 1.0, 2.0;
  m.pA = std::vector<Matrix>{pA};
  Matrix pb0(2, 2), pb1(2, 2);
  pb0 << 1, 0, 0, 1;
  pb1 << 1, 1, 1, 1;
  m.pB = std::vector<std::vector<Matrix>>{{pb0, pb1}};
  Vector pD(2);
  pD << 1.0, 1.0;
  m.pD = std::vector<Vector>{pD};
  return m;
}
Vector v2(double a, double b) {
  Vector v(2);
  v << a, b;
  return v;
}
}  // namespace

TEST(Learning, UpdateAAddsObservationTimesBeliefWhereAIsPositive) {
  GenerativeModel m = model_with_priors();
  learn_A(m, {0}, {v2(0.6, 0.4)}, 0.5);
  const Matrix& pA = (*m.pA)[0];
  EXPECT_DOUBLE_EQ(pA(0, 0), 3.0 + 0.5 * 0.6);
  EXPECT_DOUBLE_EQ(pA(0, 1), 0.0);  // masked: structural zero stays zero
  EXPECT_DOUBLE_EQ(pA(1, 0), 1.0);
  EXPECT_NEAR(m.A[0](0, 0), 3.3 / 4.3, 1e-15);
}

TEST(Learning, UpdateBCreditsTheTakenAction) {
  GenerativeModel m = model_with_priors();
  learn_B(m, {1}, {v2(0.9, 0.1)}, {v2(0.2, 0.8)}, 1.0);
  const Matrix& pb1 = (*m.pB)[0][1];
  EXPECT_DOUBLE_EQ(pb1(0, 1), 1.0 + 0.9 * 0.8);
  EXPECT_DOUBLE_EQ((*m.pB)[0][0](0, 0), 1.0);  // other actions untouched
  EXPECT_NEAR(m.B[0][1].col(1).sum(), 1.0, 1e-15);
}

TEST(Learning, UpdateDAccumulatesTheFirstPosterior) {
  GenerativeModel m = model_with_priors();
  learn_D(m, {v2(0.7, 0.3)}, 2.0);
  EXPECT_DOUBLE_EQ((*m.pD)[0](0), 1.0 + 1.4);
  EXPECT_NEAR(m.D[0](0), 2.4 / 4.0, 1e-15);
}

TEST(Learning, AgentLearnsAfterInferenceBeforePlanning) {
  Params p;
  Agent learner(model_with_priors(), p, {}, {Learn::A, Learn::B});
  Agent fixed(model_with_priors(), p);
  const StepResult a = learner.step({0});
  const StepResult b = fixed.step({0});
  // Same posterior (learning comes after inference) but different plans (A changed before).
  EXPECT_NEAR(a.qs[0](0), b.qs[0](0), 1e-15);
  EXPECT_NE(a.posterior.neg_efe(0), b.posterior.neg_efe(0));
  EXPECT_GT(learner.model().pA->at(0)(0, 0), 3.0);
}
