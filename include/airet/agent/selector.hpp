#pragma once
// Which selector decides: Airet's adaptive action selection, or the baseline's (Pezzato et al.)
// one-MDP-per-predicate planner. Two types, so that tuning one cannot change the other.
#include <memory>
#include <vector>

#include "airet/inference/action_selection.hpp"

namespace airet::agent {

class Selector {
 public:
  virtual ~Selector() = default;
  // One decision for the goal given the latest observations and E per domain action.
  virtual inference::Decision decide(const inference::Goal& goal,
                                     const inference::Observations& observations,
                                     const std::vector<double>& E) = 0;
  virtual const inference::Domain& domain() const = 0;
};

// Airet: one joint model over the predicates, E from the reasoner, a Bayesian filter.
class AiretSelector final : public Selector {
 public:
  AiretSelector(inference::Domain domain, inference::SelectorOptions options);
  inference::Decision decide(const inference::Goal& goal,
                             const inference::Observations& observations,
                             const std::vector<double>& E) override;
  const inference::Domain& domain() const override { return selector_.domain(); }

 private:
  inference::ActionSelector selector_;
};

// The baseline exactly as its public code behaves (reference-baseline.md): habits, not E.
class BaselineSelector final : public Selector {
 public:
  BaselineSelector(inference::Domain domain, inference::SelectorOptions options);
  inference::Decision decide(const inference::Goal& goal,
                             const inference::Observations& observations,
                             const std::vector<double>& E) override;
  const inference::Domain& domain() const override { return selector_.domain(); }

 private:
  inference::ActionSelector selector_;
};

}  // namespace airet::agent
