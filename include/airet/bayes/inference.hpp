#pragma once
// Exact inference by variable elimination, and the brute-force reference it is tested against.
#include <cstddef>
#include <span>
#include <stdexcept>
#include <vector>

#include "airet/bayes/network.hpp"
#include "airet/error.hpp"

namespace airet::bayes {

// One observed (or queried) variable in one state.
struct Observation {
  VariableId variable;
  std::size_t state;
};

// The evidence has probability zero under the network, so nothing can be conditioned on it.
class ImpossibleEvidence : public airet::Error {
 public:
  explicit ImpossibleEvidence(const std::string& message) : airet::Error(message, "evidence") {}
};

// P(query | evidence) for a conjunction of observations, exactly, by variable elimination over the
// ancestors of the query and evidence variables (everything else is barren and summed away for
// free). Contradictory observations of one variable give 0. Throws ImpossibleEvidence when
// P(evidence) = 0 and ValidationError when the network is invalid.
double probability(const Network& network, std::span<const Observation> query,
                   std::span<const Observation> evidence = {});

// P(variable = s | evidence) for every state s.
std::vector<double> marginal(const Network& network, VariableId variable,
                             std::span<const Observation> evidence = {});

// P(observations): the joint probability of a partial assignment.
double joint_probability(const Network& network, std::span<const Observation> observations);

// The same quantities by summing the full joint distribution over every assignment: exponential,
// for tests and tiny networks only (throws std::length_error beyond 2^24 assignments).
double enumerate_probability(const Network& network, std::span<const Observation> query,
                             std::span<const Observation> evidence = {});

}  // namespace airet::bayes
