#include "airet/inference/action_selection.hpp"
// GCC 12 reports a false -Wrestrict inside std::string's operator+ at -O3 (GCC bug 105329).
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wrestrict"
#endif

#include <algorithm>
#include <cmath>
#include <numeric>
#include <set>
#include <stdexcept>

namespace airet::inference {

const char* to_string(Status s) {
  switch (s) {
    case Status::Running:
      return "RUNNING";
    case Status::Success:
      return "SUCCESS";
    case Status::Failure:
      return "FAILURE";
  }
  return "?";
}

std::size_t Domain::predicate_index(const std::string& name) const {
  for (std::size_t i = 0; i < predicates.size(); ++i)
    if (predicates[i] == name) return i;
  throw std::invalid_argument("unknown predicate \"" + name + "\"");
}

std::size_t Domain::idle_action() const {
  for (std::size_t a = 0; a < actions.size(); ++a)
    if (actions[a].effects.empty()) return a;
  throw std::invalid_argument("the domain has no idle action (an action without effects)");
}

void Domain::validate() const {
  if (predicates.empty()) throw std::invalid_argument("domain: no predicates");
  if (predicates.size() > 16) throw std::invalid_argument("domain: more than 16 predicates");
  std::size_t idles = 0;
  for (const ActionTemplate& a : actions) {
    if (a.effects.empty()) ++idles;
    for (const Literal& l : a.effects) predicate_index(l.predicate);
    for (const Literal& l : a.preconditions) predicate_index(l.predicate);
    if (!(a.habit >= 0))
      throw std::invalid_argument("domain: action " + a.name + " has a negative habit");
  }
  if (idles != 1) throw std::invalid_argument("domain: needs exactly one idle action (no effects)");
}

ActionSelector::ActionSelector(Domain domain, SelectorOptions options)
    : domain_(std::move(domain)), options_(options) {
  domain_.validate();
  const std::size_t n = domain_.predicates.size();
  const std::size_t idle = domain_.idle_action();
  // The baseline's per-predicate MDPs: local action 0 is idle, then every action whose main
  // (first) effect is on that predicate, in domain order.
  for (std::size_t k = 0; k < n; ++k) {
    BaselineFactor f;
    f.actions.push_back(idle);
    for (std::size_t a = 0; a < domain_.actions.size(); ++a)
      if (!domain_.actions[a].effects.empty() &&
          domain_.actions[a].effects.front().predicate == domain_.predicates[k])
        f.actions.push_back(a);
    f.mdp.A = Matrix::Identity(2, 2);
    f.E_default.resize(static_cast<Eigen::Index>(f.actions.size()));
    for (std::size_t l = 0; l < f.actions.size(); ++l) {
      const ActionTemplate& t = domain_.actions[f.actions[l]];
      f.E_default(static_cast<Eigen::Index>(l)) = t.habit;
      Matrix b = Matrix::Identity(2, 2);
      if (l > 0) {
        b.setZero();
        b.row(t.effects.front().value ? 0 : 1).setOnes();
      }
      f.mdp.B.push_back(b);
    }
    f.mdp.E = f.E_default;
    f.mdp.C = Vector::Zero(2);
    f.mdp.D = Vector::Constant(2, 0.5);
    f.planner = baseline::FactorPlanner(f.mdp.A, f.mdp.B);
    factors_.push_back(std::move(f));
  }
  reset();
}

void ActionSelector::reset() {
  const std::size_t n = domain_.predicates.size();
  p_true_.assign(n, 0.5);
  stack_.clear();
  pushed_by_.clear();
  last_goal_.clear();
  last_action_.reset();
  baseline_C_.assign(n, Vector::Zero(2));
  baseline_d_.assign(n, Vector::Constant(2, 0.5));
  for (auto& f : factors_) f.u.reset();
}

std::vector<double> ActionSelector::belief() const {
  if (options_.flavour == Flavour::Airet) return p_true_;
  std::vector<double> out;
  for (const Vector& d : baseline_d_) out.push_back(d(0));
  return out;
}

Decision ActionSelector::decide(const Goal& goal, const Observations& obs,
                                const std::vector<double>& E_per_action) {
  if (goal.desired.empty()) throw std::invalid_argument("decide: the goal has no desired literal");
  for (const Literal& l : goal.desired) domain_.predicate_index(l.predicate);
  for (const auto& [name, value] : obs) domain_.predicate_index(name);
  if (options_.flavour == Flavour::Baseline) return decide_baseline(goal, obs);
  std::vector<double> E = E_per_action;
  if (E.empty())
    for (const ActionTemplate& a : domain_.actions) E.push_back(a.habit);
  if (E.size() != domain_.actions.size())
    throw std::invalid_argument("decide: E_per_action has " + std::to_string(E.size()) +
                                " entries, the domain has " +
                                std::to_string(domain_.actions.size()) + " actions");
  for (double e : E)
    if (!(e >= 0) || !std::isfinite(e))
      throw std::invalid_argument("decide: E_per_action must be finite and >= 0");
  return decide_airet(goal, obs, E);
}

// ---------------------------------------------------------------------------------------------
// Baseline flavour (reference-baseline.md §3.2).

Decision ActionSelector::decide_baseline(const Goal& goal, const Observations& obs) {
  if (goal.desired.size() != 1)
    throw std::invalid_argument("baseline flavour: the goal must be exactly one literal");
  const std::size_t n = factors_.size();
  const std::size_t g = domain_.predicate_index(goal.desired[0].predicate);
  const Eigen::Index v = goal.desired[0].value ? 0 : 1;
  Decision out;
  // 1-2. Perceive every factor in order; the action MDPs copy each belief as it is returned.
  auto& D = baseline_D_;
  D.resize(n);
  std::vector<Eigen::Index> s(n);
  for (std::size_t k = 0; k < n; ++k) {
    if (options_.baseline_reset_beliefs)
      for (auto& d : baseline_d_) d.setConstant(0.5);
    const auto it = obs.find(domain_.predicates[k]);
    if (it != obs.end())  // baseline::perceive(factors_[k].mdp, …), in place
      factors_[k].planner.perceive(factors_[k].mdp.E, baseline_d_[k], it->second ? 0 : 1,
                                   options_.baseline_kappa);
    D[k] = baseline_d_[k];
    s[k] = static_cast<Eigen::Index>(argmax(D[k]));
  }
  for (std::size_t k = 0; k < n; ++k) out.belief.push_back(D[k](0));
  // 3. Habits back to their defaults.
  auto& E = baseline_E_;
  E.resize(n);
  for (std::size_t k = 0; k < n; ++k) E[k] = factors_[k].E_default;
  // 4. Retire satisfied pushes.
  for (std::size_t k = 0; k < n; ++k)
    for (Eigen::Index j = 0; j < 2; ++j)
      if (baseline_C_[k](j) == 2 && s[k] == j) baseline_C_[k](j) = 0;
  // 5. Priority masking: while a push is pending the goal is suspended.
  bool high = false;
  for (const Vector& c : baseline_C_) high = high || c.maxCoeff() > 1;
  for (Vector& c : baseline_C_)
    for (Eigen::Index j = 0; j < 2; ++j)
      if (c(j) == 1) c(j) = 0;
  if (!high) baseline_C_[g](v) = 1;

  auto active = [&](std::size_t k) { return baseline_C_[k].maxCoeff() > 0; };
  auto& last = baseline_last_;
  last.resize(n);
  baseline_ran_.assign(n, 0);
  auto run_factor = [&](std::size_t k) {
    // baseline::aip_select_action(factors_[k].mdp with C, D and E of this call)
    factors_[k].planner.select(baseline_C_[k], D[k], E[k], std::nullopt, last[k]);
    baseline_ran_[k] = 1;
    factors_[k].u = last[k].action;
  };
  auto run_active = [&] {
    bool any_action = false;
    for (std::size_t k = 0; k < n; ++k)
      if (active(k)) {
        run_factor(k);
        any_action = any_action || *factors_[k].u != 0;
      }
    return any_action;
  };
  auto explain = [&](std::size_t k) {
    out.q_pi.assign(domain_.actions.size(), 0.0);
    out.neg_efe.assign(domain_.actions.size(), 0.0);
    if (!baseline_ran_[k]) return;
    for (std::size_t l = 0; l < factors_[k].actions.size(); ++l) {
      out.q_pi[factors_[k].actions[l]] = last[k].q(static_cast<Eigen::Index>(l));
      out.neg_efe[factors_[k].actions[l]] = last[k].G(static_cast<Eigen::Index>(l));
    }
  };
  auto finish = [&](Status status, std::optional<std::size_t> action, std::string reason) {
    out.status = status;
    out.action = action;
    if (action) {
      out.action_name = domain_.actions[*action].name;
      out.parameters = domain_.actions[*action].parameters;
      // The baseline gives every action the parameters of the active BT node (§4).
      for (const auto& [key, value] : goal.desired[0].parameters) out.parameters[key] = value;
    }
    out.serves = goal.desired;
    out.desires = {goal.desired};
    for (std::size_t k = 0; k < n; ++k)
      for (Eigen::Index j = 0; j < 2; ++j)
        if (baseline_C_[k](j) == 2) out.desires.push_back({{domain_.predicates[k], j == 0, {}}});
    out.reason = std::move(reason);
    return out;
  };
  // 6. First pass.
  if (!run_active()) {
    explain(g);
    return finish(Status::Success, domain_.idle_action(), "every active factor prefers idle");
  }
  // 7. Repair loop. The baseline's own loop always terminates on these templates (every pass
  // inhibits an action); the bound only guards against a domain that would not.
  std::optional<std::pair<std::size_t, std::size_t>> selected;
  for (int pass = 0; pass < 1000; ++pass) {
    for (std::size_t k = 0; k < n && !selected; ++k) {
      if (!active(k) || !factors_[k].u || *factors_[k].u == 0) continue;
      const std::size_t u = *factors_[k].u;
      const ActionTemplate& t = domain_.actions[factors_[k].actions[u]];
      bool unmet = false;
      for (const Literal& pre : t.preconditions) {
        const std::size_t f = domain_.predicate_index(pre.predicate);
        const Eigen::Index j = pre.value ? 0 : 1;
        if (s[f] != j) {
          baseline_C_[f](j) = 2;
          E[k](static_cast<Eigen::Index>(u)) = 0;
          unmet = true;
        }
      }
      if (!unmet) selected = std::make_pair(k, u);
    }
    if (!run_active()) {
      if (selected) explain(selected->first);
      return finish(Status::Failure,
                    selected ? std::optional(factors_[selected->first].actions[selected->second])
                             : std::nullopt,
                    selected ? "every factor prefers idle after repair"
                             : "every factor prefers idle after repair and no action was selected "
                               "(the baseline crashes here)");
    }
    if (selected) {
      explain(selected->first);
      return finish(Status::Running, factors_[selected->first].actions[selected->second],
                    "first executable action in factor order");
    }
  }
  return finish(Status::Failure, std::nullopt, "repair loop did not terminate");
}

// ---------------------------------------------------------------------------------------------
// Airet flavour.

namespace {

bool same_goal(const std::vector<Literal>& a, const std::vector<Literal>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (!(a[i] == b[i]) || a[i].parameters != b[i].parameters) return false;
  return true;
}

}  // namespace

Decision ActionSelector::decide_airet(const Goal& goal, const Observations& obs,
                                      const std::vector<double>& E) {
  const std::size_t n = domain_.predicates.size();
  const std::size_t idle = domain_.idle_action();
  if (!same_goal(goal.desired, last_goal_)) {
    stack_.clear();
    pushed_by_.clear();
    last_goal_ = goal.desired;
  }
  // 1. Bayesian filter per predicate: predict with drift and the running action's effects, then
  // weigh the observation by its reliability.
  const double r = options_.observation_reliability;
  for (std::size_t i = 0; i < n; ++i) {
    double p = p_true_[i];
    p = (1 - options_.drift) * p + options_.drift * (1 - p);
    if (last_action_)
      for (const Literal& e : domain_.actions[*last_action_].effects)
        if (e.predicate == domain_.predicates[i])
          p = (1 - options_.effect_probability) * p +
              options_.effect_probability * (e.value ? 1.0 : 0.0);
    const auto it = obs.find(domain_.predicates[i]);
    if (it != obs.end()) {
      const double lt = it->second ? r : 1 - r, lf = it->second ? 1 - r : r;
      p = p * lt / (p * lt + (1 - p) * lf);
    }
    p_true_[i] = p;
  }
  auto belief = [&](const Literal& l) {
    const double p = p_true_[domain_.predicate_index(l.predicate)];
    return l.value ? p : 1 - p;
  };
  auto satisfied = [&](const Literal& l) { return belief(l) >= options_.success_belief; };

  Decision out;
  out.belief = p_true_;
  auto finish = [&](Status status, std::size_t action, std::vector<Literal> serves, Bindings params,
                    std::string reason) {
    out.status = status;
    out.action = action;
    out.action_name = domain_.actions[action].name;
    out.parameters = std::move(params);
    out.serves = std::move(serves);
    out.desires = {goal.desired};
    out.desires.insert(out.desires.end(), stack_.begin(), stack_.end());
    out.reason = std::move(reason);
    last_action_ = action;
    return out;
  };

  // 2. SUCCESS only when every goal literal is believed.
  if (std::all_of(goal.desired.begin(), goal.desired.end(), satisfied)) {
    stack_.clear();
    pushed_by_.clear();
    const SnapshotEvaluation snap = evaluate_snapshot(domain_, goal.desired, p_true_, E, options_);
    out.q_pi = snap.q_pi;
    out.neg_efe = snap.neg_efe;
    return finish(Status::Success, idle, goal.desired, {}, "the desired state is believed");
  }
  // 3. Retire satisfied pushed desires; a satisfied layer makes the layers above it obsolete.
  for (std::size_t k = 0; k < stack_.size(); ++k) {
    auto& layer = stack_[k];
    layer.erase(std::remove_if(layer.begin(), layer.end(), satisfied), layer.end());
    if (layer.empty()) {
      stack_.resize(k);
      pushed_by_.resize(k);
      break;
    }
  }

  auto unmet_of = [&](const std::vector<Literal>& layer) {
    std::vector<Literal> u;
    for (const Literal& l : layer)
      if (!satisfied(l)) u.push_back(l);
    return u;
  };
  auto in_stack = [&](const Literal& l) {
    if (std::find(goal.desired.begin(), goal.desired.end(), l) != goal.desired.end()) return true;
    for (const auto& layer : stack_)
      if (std::find(layer.begin(), layer.end(), l) != layer.end()) return true;
    return false;
  };
  auto achievable = [&](const Literal& l) {
    for (std::size_t a = 0; a < domain_.actions.size(); ++a)
      if (E[a] > 0)
        for (const Literal& e : domain_.actions[a].effects)
          if (e == l) return true;
    return false;
  };

  struct Found {
    std::size_t action;
    std::vector<Literal> serves;
    Bindings parameters;
  };
  std::string why;
  // Ranks the actions for one layer by q(pi) (ties: first index) and takes the first one that
  // helps and whose preconditions hold or can be pushed; recursion depth is bounded.
  auto plan = [&](auto&& self, const std::vector<Literal>& layer, std::size_t depth,
                  const std::set<std::size_t>& inhibited) -> std::optional<Found> {
    std::vector<double> Ecall = E;
    for (std::size_t a : inhibited) Ecall[a] = 0;

    const SnapshotEvaluation snap = evaluate_snapshot(domain_, layer, p_true_, Ecall, options_);
    out.q_pi = snap.q_pi;
    out.neg_efe = snap.neg_efe;
    auto helps = [&](const ActionTemplate& t) {
      for (const Literal& l : layer)
        if (std::find(t.effects.begin(), t.effects.end(), l) != t.effects.end()) return true;
      return false;
    };
    bool reachable = false;
    for (std::size_t a = 0; a < domain_.actions.size(); ++a)
      reachable = reachable || (Ecall[a] > 0 && helps(domain_.actions[a]));
    if (!reachable) {
      why = "no available action reaches {" + layer.front().predicate +
            (layer.front().value ? "" : "=false") + "}";
      return std::nullopt;
    }
    std::vector<std::size_t> order(domain_.actions.size());
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(),
                     [&](std::size_t a, std::size_t b) { return snap.q_pi[a] > snap.q_pi[b]; });
    for (std::size_t a : order) {
      if (a == idle) {
        why = "idle is preferred to every remaining action for {" + layer.front().predicate +
              (layer.front().value ? "" : "=false") + "} (their prior E is too low)";
        return std::nullopt;
      }
      const ActionTemplate& t = domain_.actions[a];
      if (Ecall[a] <= 0) continue;
      std::vector<Literal> serves;
      for (const Literal& l : layer)
        if (std::find(t.effects.begin(), t.effects.end(), l) != t.effects.end())
          serves.push_back(l);
      if (serves.empty()) continue;
      Bindings params = t.parameters;
      for (const Literal& l : serves)
        for (const auto& [k, v] : l.parameters) params[k] = v;
      std::vector<Literal> unmet;
      for (Literal pre : t.preconditions) {
        for (auto& [k, v] : pre.parameters)
          if (!v.empty() && v[0] == '$') {
            const auto it = params.find(v.substr(1));
            if (it != params.end()) v = it->second;
          }
        if (!satisfied(pre)) unmet.push_back(pre);
      }
      if (unmet.empty()) return Found{a, serves, params};
      if (depth + 1 > options_.max_depth) continue;
      if (std::any_of(unmet.begin(), unmet.end(), in_stack)) continue;  // would be a cycle
      if (!std::all_of(unmet.begin(), unmet.end(), achievable)) continue;
      stack_.push_back(unmet);
      pushed_by_.push_back(a);
      if (auto found = self(self, unmet, depth + 1, {})) return found;
      stack_.pop_back();
      pushed_by_.pop_back();
    }
    why = "no available action reaches {" + layer.front().predicate +
          (layer.front().value ? "" : "=false") + "}";
    return std::nullopt;
  };

  std::vector<std::set<std::size_t>> inhibited(stack_.size() + 1);
  while (true) {
    const std::size_t depth = stack_.size();
    const std::vector<Literal> layer = unmet_of(depth == 0 ? goal.desired : stack_.back());
    if (auto found = plan(plan, layer, depth, inhibited[depth]))
      return finish(Status::Running, found->action, found->serves, found->parameters,
                    depth == 0 && stack_.empty() ? "best action for the goal"
                                                 : "best action for a pushed precondition");
    if (depth == 0) break;
    // This sub-goal cannot be reached: drop it and forbid the action that needed it.
    const std::size_t blocked = pushed_by_.back();
    stack_.pop_back();
    pushed_by_.pop_back();
    inhibited.resize(stack_.size() + 1);
    inhibited[stack_.size()].insert(blocked);
  }
  return finish(Status::Failure, idle, goal.desired, {}, why);
}

}  // namespace airet::inference
