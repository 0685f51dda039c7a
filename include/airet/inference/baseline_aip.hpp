#pragma once
// The baseline's per-predicate active-inference call (Pezzato et al., AIP.py / aip.m), as specified
// in reference-baseline.md §1.3: horizon T = 2, four Gauss-Seidel sweeps, the MAP-hallucinated
// outcome when no observation is given, G without ambiguity, q = softmax(ln E + G + F), gamma = 1.
#include <array>
#include <optional>
#include <vector>

#include "airet/inference/maths.hpp"

namespace airet::inference::baseline {

// One state factor of the baseline (binary in every template; n states are accepted).
struct FactorMdp {
  Matrix A;               // n x n likelihood (identity in the templates)
  std::vector<Matrix> B;  // per local action (n x n, next x current)
  Vector C;               // raw preference scores (0 none, 1 goal, 2 pushed precondition)
  Vector D;               // initial-state prior (normalised in the call)
  Vector E;               // habits per local action (normalised in the call)
  std::optional<int> o;   // the observation, for perception copies
};

struct AipResult {
  std::size_t action = 0;  // argmax q at t = 0 (first index on ties)
  Vector q;                // policy posterior at t = 0
  Vector G;                // the baseline's "negative G" at t = 0 (sum over tau = 0, 1)
  Vector F;                // the baseline's free-energy accumulator at t = 0 (last sweep)
  Matrix X;                // n x 2 Bayesian model average over the window, after t = 1
};

AipResult aip_select_action(const FactorMdp& mdp);

// The perception copy's belief update: runs the call with the observation and C = 0, then
// d <- norm(d + kappa * X(:, 0)).
Vector perceive(const FactorMdp& template_mdp, const Vector& d, int observation, double kappa);

// The baseline's norm(): columns divided by their sum, a zero column becomes uniform.
Matrix norm_columns(const Matrix& m);

// aip_select_action and perceive for one factor whose A and B stay fixed while C, D, E and the
// observation change from call to call (the selector's per-predicate MDPs). What depends on A
// and B alone is computed once; a two-state factor (every template's) runs on fixed-size
// vectors without heap allocation, and `out` keeps its storage between calls. The results are
// bit for bit those of aip_select_action / perceive (same operations in the same order,
// tests/inference/test_baseline_aip.cpp); other sizes call aip_select_action itself. Both calls
// are pure functions of their inputs, so the last few inputs and results are kept: a decision
// loop asks the same (a reset belief observed again, the same preferences) over and over.
class FactorPlanner {
 public:
  FactorPlanner() = default;
  FactorPlanner(const Matrix& A, const std::vector<Matrix>& B);

  // aip_select_action({A, B, C, D, E, o}), written into `out`.
  void select(const Vector& C, const Vector& D, const Vector& E, std::optional<int> o,
              AipResult& out);
  // perceive({A, B, C, D, E, -}, d, observation, kappa), written into `d`.
  void perceive(const Vector& E, Vector& d, int observation, double kappa);

 private:
  using V2 = Eigen::Vector2d;
  using M2 = Eigen::Matrix2d;
  void select2(const V2& lnC, const V2& Draw, const Vector& Eraw, std::optional<int> o,
               AipResult& out);

  Matrix A_;  // as given (the general path)
  std::vector<Matrix> B_;
  bool two_ = false;  // A and every B are 2 x 2, and there is at least one action
  M2 A2_, lnA2_;      // norm(A) and its log
  std::vector<M2> Bf2_, lnBf2_, lnBb2_;
  std::vector<std::array<V2, 2>> x2_;  // per action, the window's beliefs
  Vector E_, lnE_, G_, F_, sum_, q_;   // per action, reused
  AipResult scratch_;                  // perceive's result
  struct Recent {
    std::vector<double> key;  // the inputs, compared bit for bit
    AipResult result;         // select's
    Vector d;                 // perceive's
  };
  static constexpr std::size_t kRecent = 8;
  std::vector<Recent> recent_select_, recent_perceive_;
  std::size_t next_select_ = 0, next_perceive_ = 0;  // the entry replaced next once full
  std::vector<double> key_;
};

}  // namespace airet::inference::baseline
