#pragma once
// What a reasoning node hands to the desired-state nodes: the candidate actions of one task with
// their prior over plans E (from the reasoner in Airet mode, the baseline's habits otherwise).
#include <memory>
#include <string>
#include <vector>

#include "airet/reasoner/reasoner.hpp"

namespace airet::agent {

// An action the agent may choose. Its description (reasoner::ActionDescription) is the reasoner's
// in Airet mode; in baseline mode, id is "<task><Side>", action_type is empty and the arm fields
// are the declared arm's.
struct CandidateAction : reasoner::ActionDescription {
  double prior = 1.0;  // E as the engine receives it
  bool feasible = true;
  std::string why;  // first violation message, or "" when feasible
};

struct ActionPriors {
  std::string robot;
  Task task = Task::pick;  // pick | place | move
  std::string object;
  std::string target;
  std::vector<CandidateAction> candidates;
  double idle_prior = 1.0;
  std::shared_ptr<const reasoner::Answer> answer;  // null in baseline mode
};

using ActionPriorsPtr = std::shared_ptr<const ActionPriors>;

// The candidates of a reasoner answer, in its order.
ActionPriors priors_from_answer(const reasoner::Answer& answer);

}  // namespace airet::agent
