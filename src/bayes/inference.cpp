#include "airet/bayes/inference.hpp"

#include <algorithm>
#include <limits>

#include <fmt/format.h>

namespace airet::bayes {

namespace {

// A table over a sorted set of variables; the LAST variable varies fastest.
struct Factor {
  std::vector<VariableId> vars;
  std::vector<std::size_t> cards;
  std::vector<double> values;
};

// Restrictions: for each variable, the single allowed state or `free`.
constexpr std::size_t kFree = std::numeric_limits<std::size_t>::max();
constexpr std::size_t kContradiction = kFree - 1;

// The CPT of `id` as a factor, with observed variables fixed (and dropped from the scope).
Factor cpt_factor(const Network& net, VariableId id, const std::vector<std::size_t>& fixed) {
  const Variable& v = net.variable(id);
  // Scope of the CPT in its own layout: parents..., child (child fastest).
  std::vector<VariableId> layout = v.parents;
  layout.push_back(id);
  std::vector<std::size_t> layout_cards;
  layout_cards.reserve(layout.size());
  for (VariableId u : layout) layout_cards.push_back(net.cardinality(u));

  Factor f;
  for (VariableId u : layout)
    if (fixed[u] == kFree) f.vars.push_back(u);
  std::sort(f.vars.begin(), f.vars.end());
  f.cards.reserve(f.vars.size());
  std::size_t size = 1;
  for (VariableId u : f.vars) {
    f.cards.push_back(net.cardinality(u));
    size *= net.cardinality(u);
  }
  f.values.assign(size, 0.0);
  // Stride of each layout position inside the result factor (0 when fixed).
  std::vector<std::size_t> stride(layout.size(), 0);
  {
    std::size_t s = 1;
    for (std::size_t i = f.vars.size(); i-- > 0;) {
      for (std::size_t j = 0; j < layout.size(); ++j)
        if (layout[j] == f.vars[i]) stride[j] = s;
      s *= f.cards[i];
    }
  }
  // Walk every CPT entry whose fixed coordinates match.
  std::vector<std::size_t> counter(layout.size(), 0);
  for (std::size_t j = 0; j < layout.size(); ++j)
    if (fixed[layout[j]] != kFree) counter[j] = fixed[layout[j]];
  while (true) {
    std::size_t cpt_index = 0;
    std::size_t out_index = 0;
    for (std::size_t j = 0; j < layout.size(); ++j) {
      cpt_index = cpt_index * layout_cards[j] + counter[j];
      out_index += counter[j] * stride[j];
    }
    f.values[out_index] = v.cpt[cpt_index];
    std::size_t j = layout.size();
    while (j-- > 0) {
      if (fixed[layout[j]] != kFree) continue;
      if (++counter[j] < layout_cards[j]) break;
      counter[j] = 0;
    }
    if (j == static_cast<std::size_t>(-1)) break;
  }
  return f;
}

Factor multiply(const Factor& a, const Factor& b) {
  Factor r;
  std::set_union(a.vars.begin(), a.vars.end(), b.vars.begin(), b.vars.end(),
                 std::back_inserter(r.vars));
  const std::size_t n = r.vars.size();
  r.cards.resize(n);
  std::vector<std::size_t> stride_a(n, 0), stride_b(n, 0);
  {
    std::size_t sa = 1, sb = 1;
    std::size_t ia = a.vars.size(), ib = b.vars.size();
    for (std::size_t i = n; i-- > 0;) {
      const VariableId u = r.vars[i];
      if (ia > 0 && a.vars[ia - 1] == u) {
        --ia;
        r.cards[i] = a.cards[ia];
        stride_a[i] = sa;
        sa *= a.cards[ia];
      }
      if (ib > 0 && b.vars[ib - 1] == u) {
        --ib;
        r.cards[i] = b.cards[ib];
        stride_b[i] = sb;
        sb *= b.cards[ib];
      }
    }
  }
  std::size_t size = 1;
  for (std::size_t c : r.cards) size *= c;
  r.values.resize(size);
  std::vector<std::size_t> counter(n, 0);
  std::size_t ja = 0, jb = 0;
  for (std::size_t k = 0; k < size; ++k) {
    r.values[k] = a.values[ja] * b.values[jb];
    for (std::size_t i = n; i-- > 0;) {
      if (++counter[i] < r.cards[i]) {
        ja += stride_a[i];
        jb += stride_b[i];
        break;
      }
      counter[i] = 0;
      ja -= stride_a[i] * (r.cards[i] - 1);
      jb -= stride_b[i] * (r.cards[i] - 1);
    }
  }
  return r;
}

Factor sum_out(const Factor& f, VariableId var) {
  const auto pos =
      static_cast<std::size_t>(std::find(f.vars.begin(), f.vars.end(), var) - f.vars.begin());
  Factor r;
  r.vars = f.vars;
  r.vars.erase(r.vars.begin() + static_cast<std::ptrdiff_t>(pos));
  r.cards = f.cards;
  r.cards.erase(r.cards.begin() + static_cast<std::ptrdiff_t>(pos));
  std::size_t inner = 1;  // product of the cardinalities after `pos`
  for (std::size_t i = pos + 1; i < f.cards.size(); ++i) inner *= f.cards[i];
  const std::size_t card = f.cards[pos];
  const std::size_t outer = f.values.size() / (inner * card);
  r.values.assign(outer * inner, 0.0);
  for (std::size_t o = 0; o < outer; ++o)
    for (std::size_t c = 0; c < card; ++c)
      for (std::size_t i = 0; i < inner; ++i)
        r.values[o * inner + i] += f.values[(o * card + c) * inner + i];
  return r;
}

std::vector<std::size_t> restrictions(const Network& net, std::span<const Observation> a,
                                      std::span<const Observation> b) {
  std::vector<std::size_t> fixed(net.size(), kFree);
  for (auto part : {a, b}) {
    for (const Observation& o : part) {
      if (o.variable >= net.size())
        throw ValidationError(fmt::format("observation of unknown variable #{}", o.variable));
      if (o.state >= net.cardinality(o.variable))
        throw ValidationError(
            fmt::format("variable '{}' has no state #{}", net.variable(o.variable).name, o.state));
      std::size_t& slot = fixed[o.variable];
      if (slot == kFree)
        slot = o.state;
      else if (slot != o.state)
        slot = kContradiction;
    }
  }
  return fixed;
}

// P(all restrictions hold), by variable elimination over their ancestors.
double eliminate(const Network& net, const std::vector<std::size_t>& fixed) {
  const std::size_t n = net.size();
  std::vector<VariableId> stack;
  std::vector<bool> relevant(n, false);
  for (VariableId id = 0; id < n; ++id) {
    if (fixed[id] == kContradiction) return 0.0;
    if (fixed[id] != kFree) {
      relevant[id] = true;
      stack.push_back(id);
    }
  }
  // Variables that are not ancestors of an observation are barren: their CPTs sum to 1.
  while (!stack.empty()) {
    const VariableId id = stack.back();
    stack.pop_back();
    for (VariableId p : net.variable(id).parents)
      if (!relevant[p]) {
        relevant[p] = true;
        stack.push_back(p);
      }
  }
  double scalar = 1.0;
  std::vector<Factor> factors;
  for (VariableId id = 0; id < n; ++id) {
    if (!relevant[id]) continue;
    Factor f = cpt_factor(net, id, fixed);
    if (f.vars.empty())
      scalar *= f.values[0];
    else
      factors.push_back(std::move(f));
  }
  if (scalar == 0.0) return 0.0;
  // Greedy elimination: always the free variable whose elimination builds the smallest table.
  std::vector<VariableId> pending;
  for (VariableId id = 0; id < n; ++id)
    if (relevant[id] && fixed[id] == kFree) pending.push_back(id);
  std::vector<VariableId> scope;  // of the candidate's product, to price it
  while (!pending.empty()) {
    std::size_t best = 0;
    std::size_t best_cost = std::numeric_limits<std::size_t>::max();
    for (std::size_t k = 0; k < pending.size(); ++k) {
      const VariableId v = pending[k];
      scope.clear();
      std::size_t cost = 1;
      for (const Factor& f : factors) {
        if (!std::binary_search(f.vars.begin(), f.vars.end(), v)) continue;
        for (std::size_t i = 0; i < f.vars.size(); ++i)
          if (std::find(scope.begin(), scope.end(), f.vars[i]) == scope.end()) {
            scope.push_back(f.vars[i]);
            cost *= f.cards[i];
          }
      }
      if (cost < best_cost) {
        best_cost = cost;
        best = k;
      }
    }
    const VariableId v = pending[best];
    pending.erase(pending.begin() + static_cast<std::ptrdiff_t>(best));
    Factor product;
    bool any = false;
    std::vector<Factor> rest;
    rest.reserve(factors.size());
    for (Factor& f : factors) {
      if (!std::binary_search(f.vars.begin(), f.vars.end(), v)) {
        rest.push_back(std::move(f));
      } else if (!any) {
        product = std::move(f);
        any = true;
      } else {
        product = multiply(product, f);
      }
    }
    factors = std::move(rest);
    if (!any) continue;
    Factor summed = sum_out(product, v);
    if (summed.vars.empty())
      scalar *= summed.values[0];
    else
      factors.push_back(std::move(summed));
  }
  // Every variable is eliminated, so any factor left is a scalar.
  for (const Factor& f : factors) scalar *= f.values[0];
  return scalar;
}

}  // namespace

double joint_probability(const Network& network, std::span<const Observation> observations) {
  network.validate();
  return eliminate(network, restrictions(network, observations, {}));
}

double probability(const Network& network, std::span<const Observation> query,
                   std::span<const Observation> evidence) {
  network.validate();
  const double p_evidence =
      evidence.empty() ? 1.0 : eliminate(network, restrictions(network, evidence, {}));
  if (p_evidence <= 0.0) throw ImpossibleEvidence("the evidence has probability 0");
  const double p_joint = eliminate(network, restrictions(network, query, evidence));
  return std::clamp(p_joint / p_evidence, 0.0, 1.0);
}

std::vector<double> marginal(const Network& network, VariableId variable,
                             std::span<const Observation> evidence) {
  network.validate();
  if (variable >= network.size())
    throw ValidationError(fmt::format("marginal of unknown variable #{}", variable));
  const double p_evidence =
      evidence.empty() ? 1.0 : eliminate(network, restrictions(network, evidence, {}));
  if (p_evidence <= 0.0) throw ImpossibleEvidence("the evidence has probability 0");
  std::vector<double> result(network.cardinality(variable));
  for (std::size_t s = 0; s < result.size(); ++s) {
    const Observation q{variable, s};
    result[s] = std::clamp(
        eliminate(network, restrictions(network, {&q, 1}, evidence)) / p_evidence, 0.0, 1.0);
  }
  return result;
}

double enumerate_probability(const Network& network, std::span<const Observation> query,
                             std::span<const Observation> evidence) {
  network.validate();
  const std::size_t n = network.size();
  double total = 1;
  for (VariableId id = 0; id < n; ++id) total *= static_cast<double>(network.cardinality(id));
  if (total > static_cast<double>(1u << 24))
    throw std::length_error("enumerate_probability: more than 2^24 joint assignments");
  const auto q_fixed = restrictions(network, query, evidence);
  const auto e_fixed = restrictions(network, evidence, {});
  std::vector<std::size_t> assignment(n, 0);
  double p_joint = 0, p_evidence = 0;
  while (true) {
    double p = 1;
    for (VariableId id = 0; id < n && p > 0; ++id) {
      const Variable& v = network.variable(id);
      std::size_t row = 0;
      for (VariableId parent : v.parents)
        row = row * network.cardinality(parent) + assignment[parent];
      p *= v.cpt[row * v.states.size() + assignment[id]];
    }
    auto matches = [&](const std::vector<std::size_t>& fixed) {
      for (VariableId id = 0; id < n; ++id)
        if (fixed[id] != kFree && fixed[id] != assignment[id]) return false;
      return true;
    };
    if (matches(e_fixed)) p_evidence += p;
    if (matches(q_fixed)) p_joint += p;
    std::size_t i = n;
    while (i-- > 0) {
      if (++assignment[i] < network.cardinality(static_cast<VariableId>(i))) break;
      assignment[i] = 0;
    }
    if (i == static_cast<std::size_t>(-1)) break;
  }
  if (p_evidence <= 0.0) throw ImpossibleEvidence("the evidence has probability 0");
  return p_joint / p_evidence;
}

}  // namespace airet::bayes
