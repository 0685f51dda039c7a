// Golden numbers: thesis §2-2-1 (Eqs. 2-30 … 2-35) and the baseline paper's examples 1–4
// (reference-baseline.md §7.1, whose log guard is exp(-16)).
#include <cmath>

#include <gtest/gtest.h>

#include "airet/inference/control.hpp"

using namespace airet::inference;

namespace {
Vector v2(double a, double b) {
  Vector v(2);
  v << a, b;
  return v;
}
Matrix thesis_A() {
  Matrix A(2, 2);
  A << 0.9, 0.1, 0.1, 0.9;
  return A;
}
double G_of(const Matrix& A, const Vector& s, const Vector& C, double eps) {
  return risk(A * s, C, eps) + ambiguity(A, s, eps);
}
}  // namespace

TEST(GoldenThesis, ExpectedFreeEnergyOfThePlans) {
  const Matrix A = thesis_A();
  const Vector C = v2(1, 0);
  const Vector s1 = v2(0.95, 0.05), s2 = v2(0.05, 0.95);
  EXPECT_NEAR((A * s1)(0), 0.86, 1e-12);
  EXPECT_NEAR(G_of(A, s1, C, 1e-16), 5.08, 0.005);
  EXPECT_NEAR(G_of(A, s2, C, 1e-16), 31.6037, 5e-5);
}

TEST(GoldenThesis, PlanSelectionWithAndWithoutPriorOverPlans) {
  const Matrix A = thesis_A();
  const Vector C = v2(1, 0);
  const Vector G = v2(G_of(A, v2(0.95, 0.05), C, 1e-16), G_of(A, v2(0.05, 0.95), C, 1e-16));
  const Vector F = v2(1.83, 1.83);
  const double gamma = 1.0;
  const Vector no_pref = softmax(spm_log(v2(1, 1)) - F - gamma * G);
  EXPECT_NEAR(no_pref(0), 0.99, 0.01);
  EXPECT_GT(no_pref(0), 0.99);
  const Vector lnE = spm_log(v2(0, 1));
  EXPECT_NEAR(lnE(0), -36.8, 0.05);
  const Vector pref = softmax(lnE - F - gamma * G);
  // The thesis rounds to two decimals ("≈ [0.01, 0.99]"); the exact value is 3.3e-5.
  EXPECT_LT(pref(0), 0.01);
  EXPECT_GT(pref(1), 0.99);
  EXPECT_NEAR(pref(0), 3.3112e-5, 1e-8);
}

TEST(GoldenPaperExamples, Example1StateEstimation) {
  const double eps = std::exp(-16.0);
  const Matrix A = thesis_A();
  Matrix B(2, 2);
  B << 0.8, 0.2, 0.2, 0.8;
  const Vector D = v2(0.5, 0.5), o1 = v2(1, 0), o2 = v2(0, 0), s2_init = v2(0.5, 0.5);
  auto ln = [&](const Vector& x) { return Vector((x.array() + eps).log()); };
  const Vector s1 = softmax(ln(D) + ln(B.transpose() * s2_init) + ln(A * o1));
  EXPECT_NEAR(s1(0), 0.8999999, 1e-7);
  const Vector s2 = softmax(ln(B * s1) + ln(A * o2));
  EXPECT_NEAR(s2(0), 0.73999989, 1e-8);
  EXPECT_NEAR(s2(1), 0.26000011, 1e-8);
}

TEST(GoldenPaperExamples, Example2Risk) {
  const double eps = std::exp(-16.0);
  const Matrix A = thesis_A();
  EXPECT_NEAR(risk(A * v2(0.95, 0.05), v2(1, 0), eps), 1.83503664, 1e-8);
  EXPECT_NEAR(risk(A * v2(0.05, 0.95), v2(1, 0), eps), 13.35503672, 1e-8);
}

TEST(GoldenPaperExamples, Example3Ambiguity) {
  const double eps = std::exp(-16.0);
  Matrix A(2, 2);
  A << 0.7, 0.1, 0.3, 0.9;
  EXPECT_NEAR(ambiguity(A, v2(0.9, 0.1), eps), 0.58228594, 1e-7);
  EXPECT_NEAR(ambiguity(A, v2(0.1, 0.9), eps), 0.35366088, 1e-7);
}

TEST(GoldenPaperExamples, Example4PolicySelection) {
  const double eps = std::exp(-16.0);
  const Matrix A = thesis_A();
  const Vector G =
      v2(G_of(A, v2(0.95, 0.05), v2(1, 0), eps), G_of(A, v2(0.05, 0.95), v2(1, 0), eps));
  EXPECT_NEAR(G(0), 2.16, 0.005);
  EXPECT_NEAR(G(1), 13.68, 0.005);
  const Vector pi = softmax(-G - v2(1.83, 1.83));
  EXPECT_NEAR(pi(0), 0.999990071, 1e-8);
  EXPECT_NEAR(pi(1), 9.92940571e-6, 1e-11);
}
