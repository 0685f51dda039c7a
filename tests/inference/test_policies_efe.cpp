#include <cmath>

#include <gtest/gtest.h>

#include "airet/inference/control.hpp"
#include "airet/inference/inference.hpp"

using namespace airet::inference;

namespace {

Vector v(std::initializer_list<double> xs) {
  Vector out(static_cast<Eigen::Index>(xs.size()));
  Eigen::Index i = 0;
  for (double x : xs) out(i++) = x;
  return out;
}

// One factor (2 states, 2 controls: stay / switch), one modality.
GenerativeModel one_factor(const Matrix& A, const Vector& C) {
  GenerativeModel m;
  m.num_states = {2};
  m.num_controls = {2};
  m.num_obs = {static_cast<int>(A.rows())};
  m.A = {A};
  Matrix swap(2, 2);
  swap << 0, 1, 1, 0;
  m.B = {{Matrix::Identity(2, 2), swap}};
  m.C = {C};
  m.D = {Vector::Constant(2, 0.5)};
  return m;
}

double H(const Vector& p) {
  return -p.dot(Vector((p.array() + 1e-16).log()));
}

}  // namespace

TEST(Policies, EnumerationOrderAndCount) {
  const auto ps = construct_policies({2, 3}, 2);
  ASSERT_EQ(ps.size(), 36u);
  EXPECT_EQ(ps[0], (Policy{{0, 0}, {0, 0}}));
  EXPECT_EQ(ps[1], (Policy{{0, 0}, {0, 1}}));  // last factor of the last step fastest
  EXPECT_EQ(ps[3], (Policy{{0, 0}, {1, 0}}));
  EXPECT_EQ(ps[6], (Policy{{0, 1}, {0, 0}}));
  EXPECT_EQ(ps.back(), (Policy{{1, 2}, {1, 2}}));
}

TEST(ExpectedFreeEnergy, UtilityIsExpectedLogSoftmaxPreference) {
  Matrix A(2, 2);
  A << 0.9, 0.2, 0.1, 0.8;
  const Vector C = v({2.0, 0.0});
  GenerativeModel m = one_factor(A, C);
  Params p;
  p.use_states_info_gain = false;
  PolicyEvaluator ev(m, construct_policies(m.num_controls, 1), p);
  const Vector qs = v({0.3, 0.7});
  const PolicyPosterior post = ev.evaluate({qs});
  const Vector lnC = (softmax(C).array() + 1e-16).log();
  EXPECT_NEAR(post.neg_efe(0), (A * qs).dot(lnC), 1e-12);
  EXPECT_NEAR(post.neg_efe(1), (A * v({0.7, 0.3})).dot(lnC), 1e-12);
  EXPECT_NEAR(post.q_pi(1), softmax(16.0 * post.neg_efe + spm_log(Vector::Constant(2, 0.5)))(1),
              1e-12);
  // Adding a constant to C changes nothing (log-softmax).
  m.C = {Matrix(C.array() + 5.0)};
  PolicyEvaluator shifted(m, construct_policies(m.num_controls, 1), p);
  EXPECT_NEAR(shifted.evaluate({qs}).neg_efe(1), post.neg_efe(1), 1e-12);
}

TEST(ExpectedFreeEnergy, StateInfoGainIsMutualInformation) {
  Matrix A(2, 2);
  A << 0.9, 0.3, 0.1, 0.7;
  GenerativeModel m = one_factor(A, v({0, 0}));
  Params p;
  p.use_utility = false;
  PolicyEvaluator ev(m, construct_policies(m.num_controls, 1), p);
  const Vector qs = v({0.4, 0.6});
  const PolicyPosterior post = ev.evaluate({qs});
  const Vector qo = A * qs;
  const double e16 = std::exp(-16.0);
  double cond = 0;
  for (int s = 0; s < 2; ++s) cond += qs(s) * A.col(s).dot(Vector((A.col(s).array() + e16).log()));
  EXPECT_NEAR(post.neg_efe(0), cond + H(qo), 1e-12);
  EXPECT_GT(post.neg_efe(0), 0.0);
}

TEST(ExpectedFreeEnergy, JointAndPerModalityInfoGainDiffer) {
  // Two identical modalities of one factor: the joint MI is below the sum of the two MIs.
  GenerativeModel m;
  m.num_states = {2};
  m.num_controls = {1};
  m.num_obs = {2, 2};
  Matrix A(2, 2);
  A << 0.8, 0.3, 0.2, 0.7;
  m.A = {A, A};
  m.B = {{Matrix::Identity(2, 2)}};
  m.C = {Matrix::Zero(2, 1), Matrix::Zero(2, 1)};
  Params joint_p;
  joint_p.use_utility = false;
  Params sum_p = joint_p;
  sum_p.info_gain = InfoGain::PerModality;
  const Vector qs = v({0.5, 0.5});
  const double joint_ig =
      PolicyEvaluator(m, construct_policies({1}, 1), joint_p).evaluate({qs}).neg_efe(0);
  const double sum_ig =
      PolicyEvaluator(m, construct_policies({1}, 1), sum_p).evaluate({qs}).neg_efe(0);
  EXPECT_LT(joint_ig, sum_ig - 0.01);
  // Per-modality = 2 x the single-modality MI.
  const double e16 = std::exp(-16.0);
  double cond = 0;
  for (int s = 0; s < 2; ++s) cond += qs(s) * A.col(s).dot(Vector((A.col(s).array() + e16).log()));
  EXPECT_NEAR(sum_ig, 2 * (cond + H(A * qs)), 1e-12);
}

TEST(ExpectedFreeEnergy, TimeIndexedPreferencesAndMultiStepSum) {
  Matrix A = Matrix::Identity(2, 2);
  Matrix C(2, 2);
  C << 0.0, 3.0, 1.0, 0.0;  // step 0 prefers outcome 1, step 1 prefers outcome 0
  GenerativeModel m = one_factor(A, Vector::Zero(2));
  m.C = {C};
  Params p;
  p.use_states_info_gain = false;
  p.policy_len = 2;
  const auto policies = construct_policies(m.num_controls, 2);
  PolicyEvaluator ev(m, policies, p);
  const PolicyPosterior post = ev.evaluate({v({1.0, 0.0})});
  const Matrix lnC = (softmax_columns(C).array() + 1e-16).log();
  // policy [switch, switch]: state 1 at step 0, state 0 at step 1.
  EXPECT_NEAR(post.neg_efe(3), lnC(1, 0) + lnC(0, 1), 1e-12);
  // policy [stay, stay]
  EXPECT_NEAR(post.neg_efe(0), lnC(0, 0) + lnC(0, 1), 1e-12);
  EXPECT_EQ(argmax(post.q_pi), 3u);  // the only policy meeting both steps' preferences
}

TEST(ExpectedFreeEnergy, PrefixSharingEqualsSeparateEvaluation) {
  Matrix A(3, 2);
  A << 0.6, 0.1, 0.3, 0.2, 0.1, 0.7;
  GenerativeModel m = one_factor(A, v({1.0, 0.0, -1.0}));
  Params p;
  p.policy_len = 3;
  const auto policies = construct_policies(m.num_controls, 3);
  const Vector qs = v({0.35, 0.65});
  const PolicyPosterior all = PolicyEvaluator(m, policies, p).evaluate({qs});
  for (std::size_t i = 0; i < policies.size(); ++i) {
    GenerativeModel single = m;
    const double alone = PolicyEvaluator(single, {policies[i]}, p).evaluate({qs}).neg_efe(0);
    EXPECT_NEAR(all.neg_efe(static_cast<Eigen::Index>(i)), alone, 1e-13);
  }
}

TEST(ExpectedFreeEnergy, HabitsEnterAsLogPriorAndZeroPrunes) {
  GenerativeModel m = one_factor(Matrix::Identity(2, 2), v({1.0, 0.0}));
  Params p;
  const Vector qs = v({0.0, 1.0});
  PolicyEvaluator ev(m, construct_policies(m.num_controls, 1), p);
  const Vector E = v({1.0, 0.0});
  const PolicyPosterior post = ev.evaluate({qs}, &E);
  EXPECT_NEAR(post.q_pi(0), softmax(16.0 * post.neg_efe + spm_log(E))(0), 1e-12);
  EXPECT_GT(post.neg_efe(1), post.neg_efe(0));  // switching reaches the preferred outcome...
  EXPECT_GT(post.q_pi(0), 0.99);                // ...but E = 0 prunes it
}

TEST(ExpectedFreeEnergy, ParameterInfoGainForPA) {
  Matrix A(2, 2);
  A << 0.5, 0.5, 0.5, 0.5;
  GenerativeModel m = one_factor(A, v({0, 0}));
  Matrix pA(2, 2);
  pA << 1.0, 10.0, 1.0, 10.0;  // state 0 is barely known: visiting it is informative
  m.pA = std::vector<Matrix>{pA};
  Params p;
  p.use_utility = false;
  p.use_states_info_gain = false;
  p.use_param_info_gain = true;
  PolicyEvaluator ev(m, construct_policies(m.num_controls, 1), p);
  const PolicyPosterior post = ev.evaluate({v({1.0, 0.0})});
  const Matrix W = wnorm_masked(pA);
  EXPECT_NEAR(post.neg_efe(0), -(A * v({1, 0})).dot(W * v({1, 0})), 1e-12);
  EXPECT_GT(post.neg_efe(0), post.neg_efe(1));  // stay in the unknown state
}

TEST(ExpectedFreeEnergy, ParameterInfoGainForPB) {
  GenerativeModel m = one_factor(Matrix::Identity(2, 2), v({0, 0}));
  Matrix stay_p(2, 2), swap_p(2, 2);
  stay_p << 20.0, 0.0, 0.0, 20.0;  // a certain transition: nothing to learn
  swap_p << 0.2, 1.0, 1.0, 0.2;
  m.pB = std::vector<std::vector<Matrix>>{{stay_p, swap_p}};
  Params p;
  p.use_utility = false;
  p.use_states_info_gain = false;
  p.use_param_info_gain = true;
  PolicyEvaluator ev(m, construct_policies(m.num_controls, 1), p);
  const Vector qs = v({0.8, 0.2});
  const PolicyPosterior post = ev.evaluate({qs});
  const Matrix W1 = wnorm_masked(swap_p);
  Matrix swap(2, 2);
  swap << 0, 1, 1, 0;
  EXPECT_NEAR(post.neg_efe(1), -(swap * qs).dot(W1 * qs), 1e-12);
  EXPECT_GT(post.neg_efe(1), post.neg_efe(0));  // the less-known transition is more novel
}
