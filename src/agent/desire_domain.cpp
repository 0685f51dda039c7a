#include "desire_domain.hpp"

#include <stdexcept>

namespace airet::agent::detail {
namespace {

using inference::ActionTemplate;
using inference::Literal;

void add(DesireDomain& d, ActionTemplate action, ActionBinding binding) {
  d.domain.actions.push_back(std::move(action));
  d.bindings.push_back(std::move(binding));
}

// The baseline's habit for idle is 1.01 (its templates favour idle on ties); in Airet mode the
// reasoner's idle prior replaces it.
void add_idle(DesireDomain& d) {
  add(d, {"idle", {}, {}, {}, 1.01}, {Task::idle, {}, skills::SkillRequest{}});
}

// The candidates that may serve this desire, in the order the priors list them.
std::vector<CandidateAction> candidates_for(const DesireSpec& spec, const ActionPriors* priors) {
  std::vector<CandidateAction> out;
  if (priors == nullptr) return out;
  for (const auto& c : priors->candidates) {
    if (!spec.side.empty() && c.side != spec.side) continue;
    out.push_back(c);
  }
  return out;
}

void require(const std::string& value, const char* what, const DesireSpec& spec) {
  if (value.empty())
    throw std::invalid_argument("desired state " + spec.predicate + " needs a " + what);
}

}  // namespace

DesireDomain build_desire_domain(const DesireSpec& spec, const ActionPriors* priors,
                                 const AgentContext& context) {
  DesireDomain d;
  if (spec.predicate == "isHolding") {
    require(spec.object, "object", spec);
    d.domain.predicates = {"isHolding", "isReachable"};
    d.observed = {{"isHolding", skills::Predicate::is_holding, spec.object, ""},
                  {"isReachable", skills::Predicate::is_reachable, spec.object, ""}};
    add_idle(d);
    add(d, {"moveToReach", {{"object", spec.object}}, {}, {{"isReachable", true, {}}}, 1.0},
        {Task::move, {}, skills::SkillRequest("move_to_reach").with("object", spec.object)});
    for (const auto& c : candidates_for(spec, priors)) {
      add(d,
          {c.id,
           {{"arm", c.arm}, {"object", spec.object}},
           {{"isReachable", true, {}}},
           {{"isHolding", true, {}}},
           1.0},
          {Task::pick, c,
           skills::SkillRequest("pick").with("arm", c.arm).with("object", spec.object)});
    }
  } else if (spec.predicate == "isPlacedAt") {
    require(spec.object, "object", spec);
    require(spec.target, "target", spec);
    d.domain.predicates = {"isPlacedAt", "isHolding", "isAt"};
    d.observed = {{"isPlacedAt", skills::Predicate::is_placed_at, spec.object, spec.target},
                  {"isHolding", skills::Predicate::is_holding, spec.object, ""},
                  {"isAt", skills::Predicate::is_at, spec.target, ""}};
    add_idle(d);
    add(d, {"moveBase", {{"location", spec.target}}, {}, {{"isAt", true, {}}}, 1.0},
        {Task::move, {}, skills::SkillRequest("move_base").with("location", spec.target)});
    // Only the arm believed to hold the object can place it.
    const auto holder = context.held_by.find(spec.object);
    for (const auto& c : candidates_for(spec, priors)) {
      if (holder != context.held_by.end() && c.arm != holder->second) continue;
      add(d,
          {c.id,
           {{"arm", c.arm}, {"target", spec.target}},
           {{"isHolding", true, {}}, {"isAt", true, {}}},
           {{"isPlacedAt", true, {}}, {"isHolding", false, {}}},
           1.0},
          {Task::place, c,
           skills::SkillRequest("place").with("arm", c.arm).with("target", spec.target)});
    }
  } else if (spec.predicate == "isAt") {
    require(spec.target, "target (the location)", spec);
    d.domain.predicates = {"isAt"};
    d.observed = {{"isAt", skills::Predicate::is_at, spec.target, ""}};
    add_idle(d);
    add(d, {"moveBase", {{"location", spec.target}}, {}, {{"isAt", true, {}}}, 1.0},
        {Task::move, {}, skills::SkillRequest("move_base").with("location", spec.target)});
  } else if (spec.predicate == "isReachable") {
    require(spec.object, "object", spec);
    d.domain.predicates = {"isReachable"};
    d.observed = {{"isReachable", skills::Predicate::is_reachable, spec.object, ""}};
    add_idle(d);
    add(d, {"moveToReach", {{"object", spec.object}}, {}, {{"isReachable", true, {}}}, 1.0},
        {Task::move, {}, skills::SkillRequest("move_to_reach").with("object", spec.object)});
  } else {
    throw std::invalid_argument("unknown desired predicate '" + spec.predicate +
                                "' (isHolding, isPlacedAt, isAt, isReachable)");
  }
  d.goal.desired = {Literal{spec.predicate, spec.value, {}}};
  d.domain.validate();
  return d;
}

std::vector<double> habits_of(const DesireDomain& domain, const ActionPriors* priors) {
  std::vector<double> E;
  E.reserve(domain.bindings.size());
  for (const auto& b : domain.bindings) {
    if (b.task == Task::idle)
      E.push_back(priors != nullptr ? priors->idle_prior : 1.0);
    else if (b.task == Task::move)
      E.push_back(1.0);
    else
      E.push_back(b.candidate.prior);
  }
  return E;
}

}  // namespace airet::agent::detail
