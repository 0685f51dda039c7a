// The baseline's per-predicate call against reference-baseline.md §7.2 and §7.3.
#include <gtest/gtest.h>

#include <cstring>
#include <random>
#include <string>

#include "airet/inference/baseline_aip.hpp"

using namespace airet::inference;
using namespace airet::inference::baseline;

namespace {

Vector v(std::initializer_list<double> xs) {
  Vector out(static_cast<Eigen::Index>(xs.size()));
  Eigen::Index i = 0;
  for (double x : xs) out(i++) = x;
  return out;
}

Matrix make(bool to_true) {
  Matrix b = Matrix::Zero(2, 2);
  b.row(to_true ? 0 : 1).setOnes();
  return b;
}

// isHolding: Idle, Pick (-> true), Place (-> false); E = [1.01, 1, 1].
FactorMdp is_holding(const Vector& C, const Vector& D) {
  return {Matrix::Identity(2, 2),
          {Matrix::Identity(2, 2), make(true), make(false)},
          C,
          D,
          v({1.01, 1, 1}),
          std::nullopt};
}

FactorMdp is_at(const Vector& C, const Vector& D) {
  return {Matrix::Identity(2, 2),
          {Matrix::Identity(2, 2), make(true)},
          C,
          D,
          v({1.01, 1}),
          std::nullopt};
}

void expect_vec(const Vector& got, const Vector& want, double tol) {
  ASSERT_EQ(got.size(), want.size());
  for (Eigen::Index i = 0; i < got.size(); ++i) EXPECT_NEAR(got(i), want(i), tol) << "entry " << i;
}

}  // namespace

TEST(BaselineAip, HoldingGoalFromNotHoldingPicks) {
  const AipResult r = aip_select_action(is_holding(v({1, 0}), v({0, 1})));
  EXPECT_EQ(r.action, 1u);
  expect_vec(r.G, v({-2.626523, -1.626523, -2.626523}), 1e-6);
  expect_vec(r.q, v({0.213608, 0.574898, 0.211493}), 1e-6);
}

TEST(BaselineAip, OnlyTheMapOfDMatters) {
  const AipResult r = aip_select_action(is_holding(v({1, 0}), v({0.4167, 0.5833})));
  EXPECT_EQ(r.action, 1u);
  expect_vec(r.q, v({0.213608, 0.574898, 0.211493}), 1e-6);
  expect_vec(r.F, v({-0.538997, -0.538997, -0.538997}), 1e-4);
}

TEST(BaselineAip, SatisfiedGoalPrefersIdleByHabit) {
  for (const Vector& D : {v({1, 0}), v({0.5, 0.5})}) {
    const AipResult r = aip_select_action(is_holding(v({1, 0}), D));
    EXPECT_EQ(r.action, 0u);
    expect_vec(r.G, v({-0.626523, -0.626523, -1.626523}), 1e-6);
    expect_vec(r.q, v({0.424748, 0.420543, 0.154709}), 1e-6);
  }
}

TEST(BaselineAip, NotHoldingGoalPlaces) {
  const AipResult r = aip_select_action(is_holding(v({0, 1}), v({1, 0})));
  EXPECT_EQ(r.action, 2u);
  expect_vec(r.G, v({-2.626523, -2.626523, -1.626523}), 1e-6);
}

TEST(BaselineAip, PushedPreconditionAndInhibition) {
  AipResult r = aip_select_action(is_holding(v({2, 0}), v({0, 1})));
  EXPECT_EQ(r.action, 1u);
  expect_vec(r.G, v({-4.253856, -2.253856, -4.253856}), 1e-6);
  FactorMdp inhibited = is_holding(v({2, 0}), v({0, 1}));
  inhibited.E = v({1.01, 0, 1});
  r = aip_select_action(inhibited);
  EXPECT_EQ(r.action, 0u);
  expect_vec(r.q, v({0.502488, 7.4e-16, 0.497512}), 1e-6);
}

TEST(BaselineAip, IsAtMovesOrCannotFalsify) {
  AipResult r = aip_select_action(is_at(v({1, 0}), v({0, 1})));
  EXPECT_EQ(r.action, 1u);
  expect_vec(r.q, v({0.270902, 0.729098}), 1e-6);
  r = aip_select_action(is_at(v({0, 1}), v({1, 0})));
  EXPECT_EQ(r.action, 0u);
  expect_vec(r.G, v({-2.626523, -2.626523}), 1e-6);
  expect_vec(r.q, v({0.502488, 0.497512}), 1e-6);
}

TEST(BaselineAip, NoPreferenceMeansIdle) {
  const AipResult r = aip_select_action(is_holding(v({0, 0}), v({0, 1})));
  EXPECT_EQ(r.action, 0u);
  expect_vec(r.G, v({-1.386294, -1.386294, -1.386294}), 1e-6);
}

TEST(BaselinePerception, BeliefTrajectoryWithFiltering) {
  const FactorMdp mdp = is_at(v({0, 0}), v({0.5, 0.5}));
  Vector d = v({0.5, 0.5});
  const double up[] = {0.583333, 0.652778, 0.710648, 0.758873,
                       0.799061, 0.832551, 0.860459, 0.883716};
  for (double want : up) {
    d = perceive(mdp, d, 0, 0.2);
    EXPECT_NEAR(d(0), want, 1e-6);
  }
  const double down[] = {0.736430, 0.613692, 0.511410, 0.426175,
                         0.355146, 0.295955, 0.246629, 0.205524};
  for (int i = 0; i < 8; ++i) {
    d = perceive(mdp, d, 1, 0.2);
    EXPECT_NEAR(d(0), down[i], 1e-6);
    EXPECT_EQ(argmax(d), i < 3 ? 0u : 1u);  // the estimate flips on the 4th contrary observation
  }
}

TEST(BaselinePerception, ResetEveryCallGivesTheLatestObservationOnly) {
  const FactorMdp mdp = is_at(v({0, 0}), v({0.5, 0.5}));
  const Vector d = perceive(mdp, v({0.5, 0.5}), 1, 0.2);
  EXPECT_NEAR(d(0), 0.416667, 1e-6);
}

// ---- FactorPlanner: the same bits as aip_select_action and perceive ---------------------------

namespace {

// Equal as stored doubles, -0 and +0 apart (memcmp of the representation).
void expect_same_bits(const Matrix& got, const Matrix& want, const char* what) {
  ASSERT_EQ(got.rows(), want.rows()) << what;
  ASSERT_EQ(got.cols(), want.cols()) << what;
  for (Eigen::Index i = 0; i < got.size(); ++i)
    EXPECT_EQ(std::memcmp(&got.data()[i], &want.data()[i], sizeof(double)), 0)
        << what << " entry " << i << ": " << got.data()[i] << " vs " << want.data()[i];
}

void expect_same_result(const AipResult& got, const AipResult& want) {
  EXPECT_EQ(got.action, want.action);
  expect_same_bits(got.q, want.q, "q");
  expect_same_bits(got.G, want.G, "G");
  expect_same_bits(got.F, want.F, "F");
  expect_same_bits(got.X, want.X, "X");
}

// A value the selector produces or a random one, with exact zeros, ones and ties among them.
double draw(std::mt19937_64& rng) {
  std::uniform_int_distribution<int> kind(0, 5);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  switch (kind(rng)) {
    case 0:
      return 0.0;
    case 1:
      return 1.0;
    case 2:
      return 2.0;
    case 3:
      return 1e-16;
    default:
      return u(rng);
  }
}

}  // namespace

TEST(BaselinePlanner, SameBitsAsTheCallOnTemplatesAndRandomFactors) {
  std::mt19937_64 rng(20261221);
  std::vector<FactorMdp> cases;
  for (const Vector& C : {v({0, 0}), v({1, 0}), v({0, 1}), v({2, 0}), v({2, 1})})
    for (const Vector& D : {v({0, 1}), v({1, 0}), v({0.5, 0.5}), v({0.4167, 0.5833})}) {
      cases.push_back(is_holding(C, D));
      cases.push_back(is_at(C, D));
      FactorMdp inhibited = is_holding(C, D);
      inhibited.E = v({1.01, 0, 1});
      cases.push_back(inhibited);
    }
  for (int i = 0; i < 400; ++i) {
    const int P = 1 + i % 5;  // up to 5 actions: sums over actions of 3 and more terms
    FactorMdp m;
    m.A = i % 3 == 0 ? Matrix(Matrix::Identity(2, 2))
                     : Matrix(Matrix::NullaryExpr(2, 2, [&] { return draw(rng); }));
    for (int p = 0; p < P; ++p) m.B.push_back(Matrix::NullaryExpr(2, 2, [&] { return draw(rng); }));
    m.C = Vector::NullaryExpr(2, [&] { return draw(rng); });
    m.D = Vector::NullaryExpr(2, [&] { return draw(rng); });
    m.E = Vector::NullaryExpr(P, [&] { return draw(rng); });
    if (i % 4 == 1) m.o = static_cast<int>(rng() % 2);
    cases.push_back(m);
  }
  AipResult reused;  // one result written again and again, as the selector does
  for (std::size_t c = 0; c < cases.size(); ++c) {
    SCOPED_TRACE("case " + std::to_string(c));
    const FactorMdp& m = cases[c];
    FactorPlanner planner(m.A, m.B);
    planner.select(m.C, m.D, m.E, m.o, reused);
    expect_same_result(reused, aip_select_action(m));
    Vector d = m.D;
    for (int observation : {0, 1, 1, 0}) {
      const Vector want = perceive(m, d, observation, 0.2);
      planner.perceive(m.E, d, observation, 0.2);
      expect_same_bits(d, want, "perceive");
    }
  }
}

TEST(BaselinePlanner, RepeatedInputsGiveTheSameBitsAsBefore) {
  // One planner asked about 12 inputs in turn, three rounds: more than it keeps (entries are
  // replaced), and every answer, computed or kept, is the call's.
  std::vector<FactorMdp> inputs;
  for (const Vector& C : {v({1, 0}), v({0, 1}), v({2, 0})})
    for (const Vector& D : {v({0, 1}), v({1, 0}), v({0.5, 0.5}), v({0.4167, 0.5833})})
      inputs.push_back(is_holding(C, D));
  inputs[5].E = v({1.01, 0, 1});
  FactorPlanner planner(inputs[0].A, inputs[0].B);
  AipResult r;
  for (int round = 0; round < 3; ++round)
    for (std::size_t i = 0; i < inputs.size(); ++i) {
      SCOPED_TRACE("round " + std::to_string(round) + " input " + std::to_string(i));
      const FactorMdp& m = inputs[(i * 5 + static_cast<std::size_t>(round)) % inputs.size()];
      planner.select(m.C, m.D, m.E, std::nullopt, r);
      expect_same_result(r, aip_select_action(m));
      for (int observation : {0, 1}) {
        Vector d = v({0.5, 0.5});  // the belief the selector resets before every perception
        planner.perceive(m.E, d, observation, round == 2 ? 0.3 : 0.2);
        expect_same_bits(d, perceive(m, v({0.5, 0.5}), observation, round == 2 ? 0.3 : 0.2),
                         "perceive");
      }
    }
}

TEST(BaselinePlanner, OtherSizesGiveTheCallsResult) {
  FactorMdp m;
  m.A = Matrix::Identity(3, 3);
  m.B = {Matrix::Identity(3, 3), Matrix::Constant(3, 3, 1.0)};
  m.C = v({1, 0, 0});
  m.D = v({0.2, 0.3, 0.5});
  m.E = v({1.01, 1});
  FactorPlanner planner(m.A, m.B);
  AipResult r;
  planner.select(m.C, m.D, m.E, std::nullopt, r);
  const AipResult want = aip_select_action(m);
  expect_same_result(r, want);
  EXPECT_EQ(r.X.rows(), 3);
  Vector d = m.D;
  planner.perceive(m.E, d, 2, 0.2);
  expect_same_bits(d, perceive(m, m.D, 2, 0.2), "perceive");
}
