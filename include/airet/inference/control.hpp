#pragma once
// Policies, expected free energy and action selection in pymdp v0.0.7.1's conventions
// (control.py: construct_policies, update_posterior_policies, sample_action, sample_policy).
// pymdp's "G" is the NEGATIVE expected free energy (larger is better); so is neg_efe here.
#include <cstddef>
#include <random>
#include <vector>

#include "airet/inference/model.hpp"

namespace airet::inference {

// Textbook EFE terms with C as a probability vector (thesis Eq. 2-32, the baseline's paper
// examples): risk = qo . (ln(qo + eps) - ln(C + eps)); ambiguity = H . qs with
// H = -diag(A^T ln(A + eps)). The thesis uses eps = 1e-16, the paper examples exp(-16).
double risk(const Vector& qo, const Vector& preference_probabilities, double eps = kLogEpsilon);
double ambiguity(const Matrix& A, const Vector& qs, double eps = kLogEpsilon);

// All (prod nc)^policy_len control sequences, lexicographic with the last factor of the last step
// varying fastest (itertools.product order).
std::vector<Policy> construct_policies(const std::vector<int>& num_controls, int policy_len);

struct PolicyPosterior {
  Vector neg_efe;  // pymdp's G per policy
  Vector q_pi;     // softmax(gamma * neg_efe + ln(E + 1e-16))
};

// Evaluates a fixed policy set against a model. Everything that does not depend on the current
// beliefs (log-preferences, the joint outcome likelihood, its entropy per state, the novelty
// weights) is precomputed; policies sharing a prefix share its rollout.
class PolicyEvaluator {
 public:
  PolicyEvaluator(const GenerativeModel& model, std::vector<Policy> policies, const Params& params);

  // Call after A, B, pA or pB changed (learning).
  void refresh(const GenerativeModel& model);

  // neg_efe and q_pi for the current posterior qs; `E` overrides model.E when non-null.
  PolicyPosterior evaluate(const std::vector<Vector>& qs, const Vector* E = nullptr) const;

  // MMP (pymdp 0.0.7.1's update_posterior_policies_full): each policy's G from its own belief
  // sequence qs_seq[p][t][f] (t = 0 the current step, then one per future step, as
  // Agent.get_future_qs), summed over every t, with C column t (a 1-D C tiled); q_pi =
  // softmax(gamma G - F + ln(E + 1e-16)), F the policies' variational free energies. The pB
  // information gain is not defined there (pymdp indexes the policy past its end): ModelError.
  PolicyPosterior evaluate_sequences(const std::vector<std::vector<std::vector<Vector>>>& qs_seq,
                                     const Vector& F, const Vector* E = nullptr) const;

  const std::vector<Policy>& policies() const { return policies_; }

 private:
  struct Node {
    int parent = -1;  // -1: the root (current beliefs)
    std::size_t step = 0;
    std::vector<int> action;
  };
  const GenerativeModel* model_ = nullptr;
  Params params_;
  std::vector<Policy> policies_;
  std::vector<Node> nodes_;
  std::vector<int> leaf_;      // node of each policy's last step
  std::vector<Matrix> log_C_;  // per modality: ln(softmax(C) + 1e-16) per step column
  Matrix joint_A_;             // prod(num_obs) x S, when small enough
  bool have_joint_A_ = false;
  Vector state_neg_entropy_;  // per joint state: sum_o po ln(po + e^-16) (joint form)
  std::vector<Vector> modality_neg_entropy_;  // per modality (per-modality form)
  std::vector<Matrix> wA_;                    // novelty weights for pA
  std::vector<std::vector<Matrix>> wB_;

  double states_info_gain(const Vector& qx, const std::vector<Vector>& qo) const;
};

struct ActionChoice {
  std::vector<int> action;               // per factor
  std::vector<Vector> action_marginals;  // per factor, first-step marginals of q_pi (normalised)
  std::vector<Vector> p_actions;         // softmax(alpha ln(marginal + 1e-16)) per factor
  Vector p_policies;                     // softmax(alpha ln(q_pi + 1e-16))
  std::size_t policy_index = 0;          // chosen policy (full mode) or argmax q_pi
};

// Marginal mode: argmax (first index) or a sample of p_actions per factor. Full mode: argmax q_pi
// or a sample of p_policies, then its first step.
ActionChoice select_action(const Vector& q_pi, const std::vector<Policy>& policies,
                           const std::vector<int>& num_controls, const Params& params,
                           std::mt19937_64& rng);

}  // namespace airet::inference
