#pragma once
// State inference: pymdp v0.0.7.1's VANILLA fixed-point iteration (algos/fpi.py::run_vanilla_fpi).
#include <vector>

#include "airet/inference/model.hpp"

namespace airet::inference {

// P(o | s) = prod_m A[m][o_m, :] over the joint states for one observation (an index per
// modality): pymdp's get_joint_likelihood. Throws ModelError("obs[m]: ...") for a wrong count or
// an index out of range.
Vector joint_likelihood(const GenerativeModel& model, const std::vector<int>& obs);

// ln(joint_likelihood + 1e-16), as pymdp's VANILLA inference takes it.
Vector log_likelihood(const GenerativeModel& model, const std::vector<int>& obs);

struct StateBelief {
  std::vector<Vector> qs;  // posterior marginal per factor
  int iterations = 0;      // fpi iterations run (0 for the one-factor closed form)
};

// One factor: softmax(L + ln(prior + 1e-16)). Several: Jacobi updates from uniform, stopping after
// num_iter iterations or when |dF| < dF_tol (dF starts at params.dF), exactly as pymdp.
StateBelief infer_states(const Vector& log_lik, const std::vector<int>& num_states,
                         const std::vector<Vector>& prior, const Params& params);

// Variational free energy of pymdp's calc_free_energy (log_prior already logged); the accuracy
// term is included when log_lik is non-null.
double free_energy(const std::vector<Vector>& qs, const std::vector<Vector>& log_prior,
                   const Vector* log_lik);

// Predicted marginals one step ahead: B[f][:, :, action[f]] qs[f].
std::vector<Vector> predict_states(const std::vector<std::vector<Matrix>>& B,
                                   const std::vector<Vector>& qs, const std::vector<int>& action);

}  // namespace airet::inference
