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
    priors.candidates.push_back(
        {a, a.prior, a.feasible, a.violations.empty() ? "" : a.violations.front().message});
  }
  return priors;
}

}  // namespace airet::agent
