#pragma once
// Grounds one encoded desire (predicate, object, target) into an action-selection domain: the
// predicates to observe, the action templates with preconditions and effects, and for each
// template the skill that executes it and the prior E it receives.
#include <string>
#include <vector>

#include "airet/agent/context.hpp"
#include "airet/agent/priors.hpp"
#include "airet/inference/action_selection.hpp"
#include "airet/skills/perception.hpp"
#include "airet/skills/skill.hpp"

namespace airet::agent::detail {

struct DesireSpec {
  std::string predicate;  // isHolding | isPlacedAt | isAt | isReachable
  std::string object;
  std::string target;  // isPlacedAt: the place; isAt: the location
  bool value = true;
  std::string side;  // restricts the candidates to one arm side ("" = any)
};

struct ActionBinding {
  Task task = Task::idle;
  CandidateAction candidate;
  skills::SkillRequest request;  // empty skill name for idle
};

struct ObservedPredicate {
  std::string predicate;  // the domain's name
  skills::Predicate query;
  std::string subject, argument;
};

struct DesireDomain {
  inference::Domain domain;
  std::vector<ActionBinding> bindings;  // aligned with domain.actions
  std::vector<ObservedPredicate> observed;
  inference::Goal goal;
};

// Throws std::invalid_argument for an unknown predicate or a missing object/target.
DesireDomain build_desire_domain(const DesireSpec& spec, const ActionPriors* priors,
                                 const AgentContext& context);

// E per domain action: the candidates' priors, the idle prior for idle, 1 for moves.
std::vector<double> habits_of(const DesireDomain& domain, const ActionPriors* priors);

}  // namespace airet::agent::detail
