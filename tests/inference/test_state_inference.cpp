#include <cmath>

#include <gtest/gtest.h>

#include "airet/inference/inference.hpp"

using namespace airet::inference;

namespace {

// pymdp's run_vanilla_fpi written out independently, with the division by q_f as in pymdp.
StateBelief reference_fpi(const Vector& L, const std::vector<int>& ns,
                          const std::vector<Vector>& prior, int num_iter, double dF_tol) {
  const std::size_t F = ns.size();
  std::vector<Vector> lp(F), qs(F);
  for (std::size_t f = 0; f < F; ++f) {
    lp[f] = (prior[f].array() + 1e-16).log();
    qs[f] = Vector::Constant(ns[f], 1.0 / ns[f]);
  }
  auto vfe = [&](bool acc) {
    double v = 0;
    for (std::size_t f = 0; f < F; ++f)
      v += qs[f].dot(Vector((qs[f].array() + 1e-16).log())) - qs[f].dot(lp[f]);
    if (acc) v -= L.dot(joint(qs));
    return v;
  };
  double prev = vfe(false), dF = 1.0;
  int it = 0;
  while (it < num_iter && dF >= dF_tol) {
    const Vector LL = L.array() * joint(qs).array();
    std::vector<Vector> next(F);
    for (std::size_t f = 0; f < F; ++f) {
      std::size_t inner = 1;
      for (std::size_t g = f + 1; g < F; ++g) inner *= ns[g];
      Vector qL = Vector::Zero(ns[f]);
      for (Eigen::Index x = 0; x < LL.size(); ++x) qL((x / inner) % ns[f]) += LL(x);
      qL.array() /= qs[f].array();
      Vector a = qL + lp[f];
      a = (a.array() - a.maxCoeff()).exp();
      next[f] = a / a.sum();
    }
    qs = next;
    const double v = vfe(true);
    dF = std::abs(prev - v);
    prev = v;
    ++it;
  }
  return {qs, it};
}

GenerativeModel two_factor_model() {
  GenerativeModel m;
  m.num_states = {2, 3};
  m.num_controls = {1, 1};
  m.num_obs = {3, 2};
  Matrix a0(3, 6), a1(2, 6);
  // A non-separable likelihood, so the iteration has work to do.
  a0 << 0.7, 0.1, 0.2, 0.3, 0.25, 0.05,  //
      0.2, 0.8, 0.1, 0.3, 0.5, 0.15,     //
      0.1, 0.1, 0.7, 0.4, 0.25, 0.8;
  a1 << 0.9, 0.6, 0.2, 0.3, 0.55, 0.05,  //
      0.1, 0.4, 0.8, 0.7, 0.45, 0.95;
  m.A = {a0, a1};
  m.B = {{Matrix::Identity(2, 2)}, {Matrix::Identity(3, 3)}};
  return m;
}

}  // namespace

TEST(StateInference, OneFactorClosedForm) {
  GenerativeModel m;
  m.num_states = {3};
  m.num_controls = {1};
  m.num_obs = {2};
  Matrix a(2, 3);
  a << 0.9, 0.5, 0.2, 0.1, 0.5, 0.8;
  m.A = {a};
  Vector prior(3);
  prior << 0.5, 0.3, 0.2;
  const StateBelief b = infer_states(log_likelihood(m, {1}), m.num_states, {prior}, Params{});
  EXPECT_EQ(b.iterations, 0);
  Vector expected = a.row(1).transpose().array() * prior.array();
  expected /= expected.sum();
  for (int s = 0; s < 3; ++s) EXPECT_NEAR(b.qs[0](s), expected(s), 1e-14);
}

TEST(StateInference, MultiFactorMatchesReferenceIterationAndCount) {
  const GenerativeModel m = two_factor_model();
  Vector p0(2), p1(3);
  p0 << 0.6, 0.4;
  p1 << 0.2, 0.5, 0.3;
  for (int o0 = 0; o0 < 3; ++o0)
    for (int o1 = 0; o1 < 2; ++o1) {
      const Vector L = log_likelihood(m, {o0, o1});
      const StateBelief got = infer_states(L, m.num_states, {p0, p1}, Params{});
      const StateBelief want = reference_fpi(L, m.num_states, {p0, p1}, 10, 0.001);
      EXPECT_EQ(got.iterations, want.iterations);
      EXPECT_GE(got.iterations, 2);
      for (std::size_t f = 0; f < 2; ++f)
        for (Eigen::Index s = 0; s < got.qs[f].size(); ++s)
          EXPECT_NEAR(got.qs[f](s), want.qs[f](s), 1e-12);
    }
}

TEST(StateInference, SeparableLikelihoodConvergesInTwoIterations) {
  // A[0] depends only on factor 0 and A[1] only on factor 1: the first Jacobi step is exact, the
  // second changes nothing, so dF = 0 stops the loop after 2 iterations.
  GenerativeModel m;
  m.num_states = {2, 2};
  m.num_controls = {1, 1};
  m.num_obs = {2, 2};
  Matrix a0(2, 4), a1(2, 4);
  a0 << 0.8, 0.8, 0.3, 0.3, 0.2, 0.2, 0.7, 0.7;
  a1 << 0.9, 0.4, 0.9, 0.4, 0.1, 0.6, 0.1, 0.6;
  m.A = {a0, a1};
  const Vector u = Vector::Constant(2, 0.5);
  const StateBelief b = infer_states(log_likelihood(m, {0, 1}), m.num_states, {u, u}, Params{});
  EXPECT_EQ(b.iterations, 2);
  EXPECT_NEAR(b.qs[0](0), 0.8 / 1.1, 1e-9);
  EXPECT_NEAR(b.qs[1](0), 0.1 / 0.7, 1e-9);
}

TEST(StateInference, IterationLimitIsRespected) {
  const GenerativeModel m = two_factor_model();
  Params p;
  p.num_iter = 1;
  const Vector u2 = Vector::Constant(2, 0.5), u3 = Vector::Constant(3, 1.0 / 3);
  const StateBelief b = infer_states(log_likelihood(m, {2, 1}), m.num_states, {u2, u3}, p);
  EXPECT_EQ(b.iterations, 1);
  p.dF_tol = 0.0;
  p.num_iter = 10;
  EXPECT_EQ(infer_states(log_likelihood(m, {2, 1}), m.num_states, {u2, u3}, p).iterations, 10);
}

TEST(StateInference, ObservationOutOfRangeIsRejected) {
  const GenerativeModel m = two_factor_model();
  EXPECT_THROW(log_likelihood(m, {3, 0}), ModelError);
  EXPECT_THROW(log_likelihood(m, {0}), ModelError);
}
