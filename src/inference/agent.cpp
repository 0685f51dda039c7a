#include "airet/inference/agent.hpp"

#include "airet/inference/inference.hpp"
#include "airet/inference/learning.hpp"

namespace airet::inference {
namespace {

std::vector<Policy> prepare(GenerativeModel& model, Params& params,
                            std::optional<std::vector<Policy>>& policies,
                            const std::set<Learn>& learn) {
  std::vector<Policy> out;
  check_model_size(model, params, !policies);
  if (policies) {
    validate_policies(model, *policies);
    params.policy_len = static_cast<int>(policies->front().size());
    out = std::move(*policies);
  } else {
    if (params.policy_len < 1) throw ModelError("params.policy_len: must be at least 1");
    out = construct_policies(model.num_controls, params.policy_len);
  }
  complete_and_validate(model, params, out.size());
  if (learn.count(Learn::A) && !model.pA) throw ModelError("learn: \"A\" needs pA");
  if (learn.count(Learn::B) && !model.pB) throw ModelError("learn: \"B\" needs pB");
  if (learn.count(Learn::D) && !model.pD) throw ModelError("learn: \"D\" needs pD");
  return out;
}

}  // namespace

Agent::Agent(GenerativeModel model, Params params, std::optional<std::vector<Policy>> policies,
             std::set<Learn> learn)
    : model_(std::move(model)),
      params_(params),
      learn_(std::move(learn)),
      evaluator_(model_, prepare(model_, params_, policies, learn_), params_),
      rng_(params.seed) {
  reset();
}

void Agent::reset() {
  qs_ = model_.D;
  action_.reset();
  steps_ = 0;
}

void Agent::set_action(const std::vector<int>& action) {
  if (action.size() != model_.num_factors())
    throw ModelError("actions_taken: expected one action per factor");
  for (std::size_t f = 0; f < action.size(); ++f)
    if (action[f] < 0 || action[f] >= model_.num_controls[f])
      throw ModelError("actions_taken[" + std::to_string(f) + "]: action " +
                       std::to_string(action[f]) + " out of range");
  action_ = action;
}

StepResult Agent::step(const std::vector<int>& obs) {
  StepResult out;
  const std::vector<Vector> prior = action_ ? predict_states(model_.B, qs_, *action_) : model_.D;
  const std::vector<Vector> qs_prev = qs_;
  StateBelief belief = infer_states(log_likelihood(model_, obs), model_.num_states, prior, params_);
  qs_ = belief.qs;
  bool changed = false;
  if (learn_.count(Learn::A)) {
    learn_A(model_, obs, qs_, params_.lr_pA);
    changed = true;
  }
  if (learn_.count(Learn::B) && action_) {
    learn_B(model_, *action_, qs_, qs_prev, params_.lr_pB);
    changed = true;
  }
  if (learn_.count(Learn::D) && steps_ == 0) learn_D(model_, qs_, params_.lr_pD);
  if (changed) evaluator_.refresh(model_);
  out.posterior = evaluator_.evaluate(qs_);
  out.choice =
      select_action(out.posterior.q_pi, evaluator_.policies(), model_.num_controls, params_, rng_);
  action_ = out.choice.action;
  out.qs = qs_;
  out.fpi_iterations = belief.iterations;
  ++steps_;
  return out;
}

}  // namespace airet::inference
