#pragma once
// Discrete Bayesian networks: named variables with named states and one conditional probability
// table (CPT) each. The network is a plain value; inference lives in inference.hpp.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "airet/error.hpp"

namespace airet::bayes {

using VariableId = std::uint32_t;

// A CPT row per assignment of the parents (mixed radix, the LAST parent varying fastest), each row
// holding P(state | that assignment) for every state of the variable, in state order.
struct Variable {
  std::string name;
  std::vector<std::string> states;
  std::vector<VariableId> parents;
  std::vector<double> cpt;
};

// Thrown by Network::validate and by inference on an invalid network. what() names the variable
// and the row at fault.
class ValidationError : public airet::Error {
 public:
  explicit ValidationError(const std::string& message) : airet::Error(message, "network") {}
};

// A directed cycle; cycle() lists the variable names along it, first name repeated at the end.
class CycleError : public ValidationError {
 public:
  explicit CycleError(std::vector<std::string> cycle);
  const std::vector<std::string>& cycle() const { return cycle_; }

 private:
  std::vector<std::string> cycle_;
};

class Network {
 public:
  // Names are unique; at least one state. Returns the new variable's id (ids are dense, from 0).
  VariableId add_variable(std::string name, std::vector<std::string> states);
  // A two-state variable with states {"false", "true"}: state 1 means "true".
  VariableId add_boolean(std::string name);

  // Sets the parents and the CPT of `child` (layout as documented on Variable). Checked fully by
  // validate(); here only the table size is checked.
  void set_cpt(VariableId child, std::vector<VariableId> parents, std::vector<double> table);

  std::size_t size() const { return variables_.size(); }
  const Variable& variable(VariableId id) const { return variables_.at(id); }
  std::optional<VariableId> find(std::string_view name) const;
  std::size_t cardinality(VariableId id) const { return variables_[id].states.size(); }

  // Every variable has a CPT of the right size, entries in [0, 1] (finite), each row sums to 1
  // within 1e-9, parents exist and are distinct, and the graph is acyclic. Throws ValidationError
  // (CycleError for a cycle). The result is cached until the network changes.
  void validate() const;

  // Parents before children; ties broken by id, so the order is deterministic.
  std::vector<VariableId> topological_order() const;

 private:
  std::vector<Variable> variables_;
  std::unordered_map<std::string, VariableId> by_name_;
  mutable bool validated_ = false;
};

}  // namespace airet::bayes
