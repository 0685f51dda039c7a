#include "airet/agent/selector.hpp"

namespace airet::agent {
namespace {

inference::SelectorOptions with_flavour(inference::SelectorOptions options,
                                        inference::Flavour flavour) {
  options.flavour = flavour;
  return options;
}

}  // namespace

AiretSelector::AiretSelector(inference::Domain domain, inference::SelectorOptions options)
    : selector_(std::move(domain), with_flavour(options, inference::Flavour::Airet)) {}

inference::Decision AiretSelector::decide(const inference::Goal& goal,
                                          const inference::Observations& observations,
                                          const std::vector<double>& E) {
  return selector_.decide(goal, observations, E);
}

BaselineSelector::BaselineSelector(inference::Domain domain, inference::SelectorOptions options)
    : selector_(std::move(domain), with_flavour(options, inference::Flavour::Baseline)) {}

inference::Decision BaselineSelector::decide(const inference::Goal& goal,
                                             const inference::Observations& observations,
                                             const std::vector<double>& E) {
  // The baseline has no reasoner: its planner uses the templates' habits whatever E says.
  return selector_.decide(goal, observations, E);
}

}  // namespace airet::agent
