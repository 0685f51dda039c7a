#pragma once
// Adaptive action selection with preconditions: the action planner a behaviour-tree node calls.
//
// Symbolic predicates are binary state factors (index 0 = true, as the baseline); action
// templates carry preconditions and effects (side effects included); the desired state comes
// from the behaviour tree; the reasoner's prior per action enters as the habit E. Unmet
// preconditions are pushed as higher-priority desires and retired once satisfied.
//
// Two flavours:
//  * Baseline — reference-baseline.md §1.3/§3.2 exactly: one MDP per predicate, fixed factor
//    order, first-index ties, "all idle" = SUCCESS, beliefs reset every call (ROS isNew bug),
//    every action gets the goal's parameters.
//  * Airet — one joint model over all predicates evaluated by the pymdp-convention engine,
//    SUCCESS only when the goal is believed with probability >= success_belief, FAILURE when no
//    available action (with a useful prior) reaches it, a real Bayesian filter, a bounded
//    cycle-free desire stack, and parameters bound to the sub-goal that needs them.
#include <cstddef>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "airet/inference/baseline_aip.hpp"

namespace airet::inference {

using Bindings = std::map<std::string, std::string>;

// A predicate with the value wanted (or required, or produced). Parameter values of a
// precondition may name an action parameter as "$name"; it is substituted when pushed.
struct Literal {
  std::string predicate;
  bool value = true;
  Bindings parameters;
  bool operator==(const Literal& o) const { return predicate == o.predicate && value == o.value; }
};

struct ActionTemplate {
  std::string name;  // "pickLeft", "moveBase", "idle", ...
  Bindings parameters;
  std::vector<Literal> preconditions;
  std::vector<Literal>
      effects;         // first = the main effect (the baseline's factor); rest = side effects
  double habit = 1.0;  // default E when the reasoner gives none
};

struct Domain {
  std::vector<std::string> predicates;  // factor order (the baseline's fixed priority order)
  std::vector<ActionTemplate> actions;  // must contain exactly one action without effects: idle

  std::size_t predicate_index(const std::string& name) const;  // throws std::invalid_argument
  std::size_t idle_action() const;                             // throws if none
  void validate() const;                                       // throws std::invalid_argument
};

struct Goal {
  std::vector<Literal> desired;  // the baseline flavour accepts exactly one literal
};

// Latest symbolic observation per predicate (true/false); a missing predicate is unobserved.
using Observations = std::map<std::string, bool>;

enum class Status { Running, Success, Failure };
enum class Flavour { Baseline, Airet };

const char* to_string(Status s);

struct Decision {
  Status status = Status::Running;
  std::optional<std::size_t> action;  // index into Domain::actions (none: baseline crash path)
  std::string action_name;
  Bindings parameters;          // bound to the desire the action serves
  std::vector<Literal> serves;  // that desire (a goal literal or a pushed precondition)
  std::vector<std::vector<Literal>> desires;  // the desire stack after the call, goal first
  std::vector<double> q_pi;     // per domain action, for the desire that was planned last
  std::vector<double> neg_efe;  // per domain action (Airet: engine's G; baseline: the factor's G)
  std::vector<double> belief;   // P(predicate true) per predicate after perception
  std::string reason;           // human-readable why
};

struct SelectorOptions {
  Flavour flavour = Flavour::Airet;
  // Airet flavour
  double gamma = 1.0;           // policy precision; with C = 1 nat, idle and pick cross at E ~ 0.37
  double preference = 1.0;      // C (nats) of a desired literal; pushed preconditions use the same
  double success_belief = 0.9;  // belief needed for SUCCESS / a satisfied precondition
  double observation_reliability = 0.95;  // P(observed value | true value)
  double effect_probability = 0.5;        // per call, that the running action's effect happened
  double drift = 0.02;                    // per call, that a predicate flips on its own
  std::size_t max_depth = 6;              // bound on nested pushed preconditions
  // Baseline flavour
  bool baseline_reset_beliefs = true;  // the ROS server's isNew = 1 on every call (§3.4)
  double baseline_kappa = 0.2;
};

class ActionSelector {
 public:
  explicit ActionSelector(Domain domain, SelectorOptions options = {});

  // One decision. E_per_action (aligned with Domain::actions; empty = template habits) is the
  // reasoner's prior; the baseline flavour ignores it (the baseline has no reasoner).
  Decision decide(const Goal& goal, const Observations& obs,
                  const std::vector<double>& E_per_action = {});

  void reset();  // forget beliefs, pushed desires and the last action (new mission)

  const Domain& domain() const { return domain_; }
  const SelectorOptions& options() const { return options_; }
  std::vector<double> belief() const;  // P(predicate true)
  // Baseline flavour: the preference scores C per predicate (for trace tests).
  const std::vector<Vector>& baseline_preferences() const { return baseline_C_; }

 private:
  Decision decide_baseline(const Goal& goal, const Observations& obs);
  Decision decide_airet(const Goal& goal, const Observations& obs, const std::vector<double>& E);

  Domain domain_;
  SelectorOptions options_;
  // Airet state
  std::vector<double> p_true_;
  std::vector<std::vector<Literal>> stack_;  // pushed layers (goal excluded)
  std::vector<std::size_t> pushed_by_;       // action that pushed each layer
  std::vector<Literal> last_goal_;
  std::optional<std::size_t> last_action_;
  // Baseline state (one MDP per predicate)
  struct BaselineFactor {
    std::vector<std::size_t> actions;  // domain action per local action (0 = idle)
    baseline::FactorMdp mdp;
    Vector E_default;
    std::optional<std::size_t> u;     // last local action (persists across calls, §3.4 stale u)
    baseline::FactorPlanner planner;  // mdp's A and B, prepared once
  };
  std::vector<BaselineFactor> factors_;
  std::vector<Vector> baseline_C_;
  std::vector<Vector> baseline_d_;
  // decide_baseline's per-call state, kept so that its storage is reused
  std::vector<Vector> baseline_D_, baseline_E_;
  std::vector<baseline::AipResult> baseline_last_;
  std::vector<char> baseline_ran_;  // baseline_last_[k] is from this call
};

// --- The planning snapshot, for explanation and sweeps (thesis §4-3, Figures 4-6/4-7) --------

struct SnapshotEvaluation {
  std::vector<double> q_pi;     // per domain action
  std::vector<double> neg_efe;  // per domain action
  std::size_t chosen = 0;       // argmax q_pi, first index on ties
};

// The Airet flavour's policy posterior over the domain's actions for one desire, given the
// beliefs P(predicate true) and E per action.
SnapshotEvaluation evaluate_snapshot(const Domain& domain, const std::vector<Literal>& desired,
                                     const std::vector<double>& p_true,
                                     const std::vector<double>& E_per_action,
                                     const SelectorOptions& options = {});

struct HabitSweepPoint {
  double prior = 0;          // E given to every varied action
  std::vector<double> q_pi;  // per domain action
  std::size_t chosen = 0;
};

// Sets E of `varied` actions to each value in `priors` (others from `E_base`) and evaluates.
std::vector<HabitSweepPoint> sweep_habit(const Domain& domain, const std::vector<Literal>& desired,
                                         const std::vector<double>& p_true,
                                         const std::vector<double>& E_base,
                                         const std::vector<std::size_t>& varied,
                                         const std::vector<double>& priors,
                                         const SelectorOptions& options = {});

// The prior at which the best varied action and `reference` (e.g. idle) are equally probable
// (bisection on [0, 1]); nullopt if they do not cross there.
std::optional<double> habit_crossing(const Domain& domain, const std::vector<Literal>& desired,
                                     const std::vector<double>& p_true,
                                     const std::vector<double>& E_base,
                                     const std::vector<std::size_t>& varied, std::size_t reference,
                                     const SelectorOptions& options = {});

// --- Ready-made domains (data, not code paths: agents build their own the same way) ---------

// The baseline's 2021 TIAGo templates (§2.1): predicates isHolding, isReachable, isAt,
// isSpotEmpty, isPlacedAt; actions idle(E 1.01), pick, placeOnPlate, moveMPC, moveBase, push,
// place. With side_effects the Airet extras are added (place and placeOnPlate free the hand,
// moveBase makes the object unreachable). single_arm adds "push needs a free hand" (§7.5 D).
Domain baseline_tiago_domain(bool side_effects = false, bool single_arm = false);

// The MATLAB example.m templates (§2.2): isHolding (idle, pick, place), isReachable (idle,
// moveMPC), isAt (idle, moveBase); pick needs reachable and a free hand.
Domain baseline_matlab_domain();

// The thesis §4-3 snapshot: isHolding, isReachable; idle, pickLeft, pickRight, place.
Domain thesis_pick_domain();

}  // namespace airet::inference
