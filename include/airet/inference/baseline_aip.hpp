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

}  // namespace airet::inference::baseline
