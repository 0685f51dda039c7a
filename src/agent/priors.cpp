#include "airet/agent/priors.hpp"

namespace airet::agent {

ActionPriors priors_from_answer(const reasoner::Answer& answer) {
  ActionPriors priors;
  priors.robot = answer.query.robot;
  priors.task = answer.query.task;
  priors.object = answer.query.object;
  priors.target = answer.query.target.value_or("");
  priors.idle_prior = answer.idle_prior;
  for (const auto& a : answer.actions) {
    CandidateAction c;
    c.id = a.id;
    c.action_type = a.action_type;
    c.arm = a.arm;
    c.side = a.side;
    c.gripper = a.gripper;
    c.gripper_type = a.gripper_type;
    c.prior = a.prior;
    c.feasible = a.feasible;
    if (!a.violations.empty()) c.why = a.violations.front().message;
    priors.candidates.push_back(std::move(c));
  }
  return priors;
}

}  // namespace airet::agent
