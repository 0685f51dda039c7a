#pragma once
// Airet and the baseline are two strategies behind one interface: where the priors over plans E
// come from, which selector decides, and what a fault report or a skill's outcome changes. The
// behaviour-tree nodes only talk to this interface; they never ask which mode they are in.
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "airet/agent/hand_and_slots.hpp"
#include "airet/agent/priors.hpp"
#include "airet/agent/retry.hpp"
#include "airet/agent/robot.hpp"
#include "airet/agent/selector.hpp"
#include "airet/inference/action_selection.hpp"
#include "airet/reasoner/reasoner.hpp"
#include "airet/skills/fault_signal.hpp"

namespace airet::agent {

enum class Mode { Airet, Baseline };
const char* to_string(Mode mode);
std::optional<Mode> parse_mode(std::string_view text);  // "airet" | "baseline"

// A task as a Reason node asks it.
struct TaskRequest {
  std::string robot;
  Task task = Task::pick;  // pick | place | move
  std::string object;
  std::string target;
};

// A pick or place that ended (not cancelled), as the robot itself saw it: the backend's cause.
struct SkillEnded {
  Task task = Task::pick;  // pick | place
  CandidateAction candidate;
  std::string object, target;
  bool success = false;
  std::string cause;  // skills::cause, empty on success
};

// What a fault report did to the agent's knowledge, for the mission's story.
struct FaultResponse {
  bool knowledge_changed = false;
  std::string message;
};

class Strategy {
 public:
  virtual ~Strategy() = default;
  virtual Mode mode() const = 0;
  // Where E comes from: the candidate actions of one task with their priors.
  virtual std::shared_ptr<ActionPriors> priors(const TaskRequest& request) = 0;
  // Which selector decides, for one grounded desire.
  virtual std::unique_ptr<Selector> make_selector(inference::Domain domain) const = 0;
  // A fault report from fault detection.
  virtual FaultResponse on_fault(const skills::FaultSignal& signal) = 0;
  // A pick or place ended (for learning the reliabilities); `candidate` is the action executed.
  virtual void on_outcome(const CandidateAction& candidate, bool success) = 0;
  // What the pick or place changed in the knowledge (hand contents, slot occupancy): one line per
  // changed fact, for the mission's story. The default knows nothing and changes nothing.
  virtual std::vector<std::string> on_skill_ended(const SkillEnded&) { return {}; }
  // When a failed action is tried again (retry.hpp).
  virtual RetryRules retry_rules() const { return {}; }
};

// Airet: E from the reasoner over the knowledge base; faults become knowledge updates.
class AiretStrategy final : public Strategy {
 public:
  AiretStrategy(reasoner::Reasoner& reasoner, inference::SelectorOptions options = {});
  Mode mode() const override { return Mode::Airet; }
  std::shared_ptr<ActionPriors> priors(const TaskRequest& request) override;
  std::unique_ptr<Selector> make_selector(inference::Domain domain) const override;
  FaultResponse on_fault(const skills::FaultSignal& signal) override;
  void on_outcome(const CandidateAction& candidate, bool success) override;
  // Keeps airet:holds and airet:occupiedBy true (HandAndSlots), through the knowledge room.
  std::vector<std::string> on_skill_ended(const SkillEnded& ended) override;
  RetryRules retry_rules() const override { return rules_; }
  void set_retry_rules(RetryRules rules) { rules_ = rules; }

 private:
  void check_the_place_after(ActionPriors& priors, const reasoner::Query& pick);

  reasoner::Reasoner& reasoner_;
  inference::SelectorOptions options_;
  HandAndSlots hands_;
  RetryRules rules_;
};

// The baseline (Pezzato et al.): no reasoner; one template per arm of the declared configuration
// in a fixed side order, equal habits; fault reports are logged and ignored; no knowledge to keep
// up to date; failures are retried until the per-desire attempt cap, whatever their cause.
class BaselineStrategy final : public Strategy {
 public:
  BaselineStrategy(RobotConfiguration robot,
                   std::vector<std::string> side_order = {"right", "left"},
                   inference::SelectorOptions options = {});
  Mode mode() const override { return Mode::Baseline; }
  std::shared_ptr<ActionPriors> priors(const TaskRequest& request) override;
  std::unique_ptr<Selector> make_selector(inference::Domain domain) const override;
  FaultResponse on_fault(const skills::FaultSignal& signal) override;
  void on_outcome(const CandidateAction&, bool) override {}
  RetryRules retry_rules() const override { return unbounded_retries; }

 private:
  RobotConfiguration robot_;
  std::vector<std::string> side_order_;
  inference::SelectorOptions options_;
};

}  // namespace airet::agent
