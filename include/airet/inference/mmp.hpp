#pragma once
// Marginal message passing (MMP): state inference over a window of past observations and a
// policy's future, pymdp 0.0.7.1's algos/mmp.py::run_mmp (gradient-descent form) and
// inference.py::update_posterior_states_full, as airet.Agent(inference_algo="MMP") uses them.
//
// Shapes (F factors with ns[f] states, S = prod ns joint states, C-order as in model.hpp):
//   likelihood_seq: past_len vectors of S entries, P(o_t | s) over the joint state (NOT logged,
//                   pymdp's get_joint_likelihood_seq); past_len >= 1.
//   B:              B[f][u] (ns[f] x ns[f]), B[f][u](s', s) = P(s' | s, u).
//   actions:        rows [step][factor]: pymdp's np.vstack((prev_actions, policy)); at least
//                   infer_len - 1 rows, where infer_len = past_len + policy_len (- 1 with
//                   last_timestep). Row t is the action from window step t to t + 1.
//   prior:          F vectors (ns[f]): the belief about the first step of the window.
//   result qs_seq:  infer_len x F vectors; F: the policy's variational free energy.
#include <cstddef>
#include <vector>

#include "airet/inference/inference.hpp"  // joint_likelihood, for the window's likelihoods
#include "airet/inference/model.hpp"

namespace airet::inference {

struct MmpParams {
  int num_iter = 10;           // variational iterations (all of them run; there is no tolerance)
  double tau = 0.25;           // gradient step
  bool last_timestep = false;  // pymdp's flag: the window has one future step fewer
};

struct MmpResult {
  std::vector<std::vector<Vector>> qs_seq;  // [window step][factor]
  double F = 0;                             // free energy accumulated in the last iteration
};

// pymdp's trans_B: spm_norm(swapaxes(B[f], 0, 1)), i.e. T[f][u](v, s) = (B[f][u](s, v) + 1e-16)
// normalised over v. The backward message of run_mmp; compute once per B.
std::vector<std::vector<Matrix>> mmp_backward_transitions(
    const std::vector<std::vector<Matrix>>& B);

// run_mmp for one action sequence. Beliefs start uniform; each iteration sweeps the window
// forwards and, within a step, the factors in order, each update seeing the ones before it
// (Gauss-Seidel, as pymdp). Throws ModelError when `actions` is too short or out of range.
MmpResult run_mmp(const std::vector<Vector>& likelihood_seq,
                  const std::vector<std::vector<Matrix>>& B,
                  const std::vector<std::vector<Matrix>>& backward,
                  const std::vector<std::vector<int>>& actions, std::size_t policy_len,
                  const std::vector<Vector>& prior, const MmpParams& params);

// update_posterior_states_full: run_mmp once per policy, with `prev_actions` (rows [step][factor],
// possibly none) stacked above each policy. `priors` holds one prior (F vectors) shared by every
// policy, or one per policy (policy_sep_prior).
struct MmpPosterior {
  std::vector<std::vector<std::vector<Vector>>> qs_seq_pi;  // [policy][window step][factor]
  Vector F;                                                 // per policy
};
MmpPosterior update_posterior_states_full(const std::vector<Vector>& likelihood_seq,
                                          const std::vector<std::vector<Matrix>>& B,
                                          const std::vector<std::vector<Matrix>>& backward,
                                          const std::vector<Policy>& policies,
                                          const std::vector<std::vector<int>>& prev_actions,
                                          const std::vector<std::vector<Vector>>& priors,
                                          const MmpParams& params);

// inference.average_states_over_policies: sum_p q_pi[p] qs_pi[p][f], per factor.
std::vector<Vector> average_states_over_policies(const std::vector<std::vector<Vector>>& qs_pi,
                                                 const Vector& q_pi);

}  // namespace airet::inference
