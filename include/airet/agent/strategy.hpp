#pragma once
// Airet and the baseline are two strategies behind one interface: where the priors over plans E
// come from, which selector decides, and what a fault report or a skill's outcome changes. The
// behaviour-tree nodes only talk to this interface; they never ask which mode they are in.
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "airet/agent/priors.hpp"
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
  std::string task;  // "pick" | "place" | "move"
  std::string object;
  std::string target;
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

 private:
  reasoner::Reasoner& reasoner_;
  inference::SelectorOptions options_;
};

// The baseline (Pezzato et al.): no reasoner; one template per arm of the declared configuration
// in a fixed side order, equal habits; fault reports are logged and ignored.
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

 private:
  RobotConfiguration robot_;
  std::vector<std::string> side_order_;
  inference::SelectorOptions options_;
};

}  // namespace airet::agent
