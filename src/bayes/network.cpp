#include "airet/bayes/network.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include <fmt/format.h>

namespace airet::bayes {

namespace {

std::string join_cycle(const std::vector<std::string>& names) {
  std::string text;
  for (const auto& name : names) text += (text.empty() ? "" : " -> ") + name;
  return text;
}

}  // namespace

CycleError::CycleError(std::vector<std::string> cycle)
    : ValidationError("cycle in the Bayesian network: " + join_cycle(cycle)),
      cycle_(std::move(cycle)) {}

VariableId Network::add_variable(std::string name, std::vector<std::string> states) {
  if (states.empty()) throw ValidationError(fmt::format("variable '{}' has no states", name));
  if (by_name_.contains(name))
    throw ValidationError(fmt::format("variable '{}' is defined twice", name));
  const auto id = static_cast<VariableId>(variables_.size());
  by_name_.emplace(name, id);
  variables_.push_back(Variable{std::move(name), std::move(states), {}, {}});
  validated_ = false;
  return id;
}

VariableId Network::add_boolean(std::string name) {
  return add_variable(std::move(name), {"false", "true"});
}

void Network::set_cpt(VariableId child, std::vector<VariableId> parents,
                      std::vector<double> table) {
  Variable& v = variables_.at(child);
  std::size_t rows = 1;
  for (VariableId p : parents) {
    if (p >= variables_.size())
      throw ValidationError(fmt::format("variable '{}' has an unknown parent #{}", v.name, p));
    rows *= variables_[p].states.size();
  }
  if (table.size() != rows * v.states.size())
    throw ValidationError(
        fmt::format("variable '{}': CPT has {} entries, expected {} ({} rows of {})", v.name,
                    table.size(), rows * v.states.size(), rows, v.states.size()));
  v.parents = std::move(parents);
  v.cpt = std::move(table);
  validated_ = false;
}

std::optional<VariableId> Network::find(std::string_view name) const {
  const auto it = by_name_.find(std::string(name));
  if (it == by_name_.end()) return std::nullopt;
  return it->second;
}

void Network::validate() const {
  if (validated_) return;
  for (const Variable& v : variables_) {
    std::size_t rows = 1;
    for (std::size_t i = 0; i < v.parents.size(); ++i) {
      if (v.parents[i] >= variables_.size())
        throw ValidationError(fmt::format("variable '{}' has an unknown parent", v.name));
      if (std::find(v.parents.begin(), v.parents.begin() + static_cast<std::ptrdiff_t>(i),
                    v.parents[i]) != v.parents.begin() + static_cast<std::ptrdiff_t>(i))
        throw ValidationError(fmt::format("variable '{}' lists parent '{}' twice", v.name,
                                          variables_[v.parents[i]].name));
      rows *= variables_[v.parents[i]].states.size();
    }
    const std::size_t k = v.states.size();
    if (v.cpt.size() != rows * k)
      throw ValidationError(fmt::format("variable '{}' has {} CPT entries, expected {}", v.name,
                                        v.cpt.size(), rows * k));
    for (std::size_t r = 0; r < rows; ++r) {
      double sum = 0;
      for (std::size_t s = 0; s < k; ++s) {
        const double p = v.cpt[r * k + s];
        if (!std::isfinite(p) || p < 0.0 || p > 1.0)
          throw ValidationError(
              fmt::format("variable '{}', CPT row {}: P({}) = {} is not a probability in [0, 1]",
                          v.name, r, v.states[s], p));
        sum += p;
      }
      if (std::abs(sum - 1.0) > 1e-9)
        throw ValidationError(fmt::format(
            "variable '{}', CPT row {}: probabilities sum to {}, not 1", v.name, r, sum));
    }
  }
  (void)topological_order();  // throws CycleError
  validated_ = true;
}

std::vector<VariableId> Network::topological_order() const {
  const std::size_t n = variables_.size();
  // Depth-first search; a grey node met again closes a cycle, which is reported by name.
  enum class Mark : unsigned char { white, grey, black };
  std::vector<Mark> mark(n, Mark::white);
  std::vector<VariableId> order;
  order.reserve(n);
  std::vector<VariableId> path;
  struct Frame {
    VariableId id;
    std::size_t next_parent;
  };
  std::vector<Frame> stack;
  for (VariableId root = 0; root < n; ++root) {
    if (mark[root] != Mark::white) continue;
    stack.push_back({root, 0});
    mark[root] = Mark::grey;
    path.push_back(root);
    while (!stack.empty()) {
      Frame& top = stack.back();
      const auto& parents = variables_[top.id].parents;
      if (top.next_parent < parents.size()) {
        const VariableId p = parents[top.next_parent++];
        if (mark[p] == Mark::grey) {
          // path holds the chain child -> parent -> ...; the cycle runs from p's position on.
          std::vector<std::string> names;
          const auto start = std::find(path.begin(), path.end(), p);
          for (auto it = start; it != path.end(); ++it) names.push_back(variables_[*it].name);
          names.push_back(variables_[p].name);
          throw CycleError(std::move(names));
        }
        if (mark[p] == Mark::white) {
          mark[p] = Mark::grey;
          path.push_back(p);
          stack.push_back({p, 0});
        }
        continue;
      }
      mark[top.id] = Mark::black;
      order.push_back(top.id);
      path.pop_back();
      stack.pop_back();
    }
  }
  return order;
}

}  // namespace airet::bayes
