#pragma once
// When a failed pick or place is tried again (docs/agent.md, "Retry rules"). The decision reads
// only what the robot itself can know: the skill's failure cause (never the simulator's truth)
// and the reasoner's violations, which make an action infeasible before it is ever tried.
#include <cstddef>
#include <limits>
#include <string_view>

namespace airet::agent {

enum class FailureKind {
  Permanent,    // repeating cannot change it: does not fit, hand not free, object damaged, ...
  Transient,    // it may work next time: a missed grasp, an overheated gripper, a busy arm, ...
  NotAFailure,  // cancelled by the tree: says nothing about the action
};

// The kind of a backend failure cause (skills::cause); an unknown cause is transient, so it is
// retried, but only within the bound.
FailureKind classify_failure(std::string_view cause);

struct RetryRules {
  // A permanent failure bars that action (task, arm, object, target) for the rest of the mission;
  // "hand not free" bars every pick of that arm until its hand is known emptied.
  bool bar_permanent = true;
  // Attempts of one action within one desired-state activation after which transient failures
  // stop it (the desire then declines or another arm takes over).
  std::size_t transient_attempts = 3;
};

// The baseline's rules (Pezzato et al.): no classification, retried until the per-desire cap.
inline constexpr RetryRules unbounded_retries{false, std::numeric_limits<std::size_t>::max()};

}  // namespace airet::agent
