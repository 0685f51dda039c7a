#pragma once
// Everything the Airet behaviour-tree nodes share during one mission: the mode, the knowledge and
// reasoner (Airet mode only), the skill backend, and the mission log they write to.
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "airet/inference/action_selection.hpp"
#include "airet/knowledge/knowledge_base.hpp"
#include "airet/reasoner/reasoner.hpp"
#include "airet/skills/fault_signal.hpp"
#include "airet/skills/perception.hpp"
#include "airet/skills/skill.hpp"

namespace airet::agent {

enum class Mode { Airet, Baseline };
const char* to_string(Mode mode);
std::optional<Mode> parse_mode(std::string_view text);  // "airet" | "baseline"

// An arm as the skill backend knows it; the baseline builds its action templates from these.
struct ArmDescription {
  std::string name;
  std::string side;  // "left" | "right"
  std::string gripper;
  std::string gripper_type;  // ontology class name: "ServoElectricGripper", "VacuumGripper"
};

// One skill execution, as the case-study table lists it.
struct ExecutedAction {
  std::string task;  // "pick" | "place" | "move" | "idle"
  std::string action_id;
  std::string arm, side, gripper, gripper_type;
  std::string object, target;
  std::string outcome;  // "success" | "fail" | "declined" (idle chosen: the task is rejected)
  std::string cause;    // the backend's failure cause, or why idle was chosen
  double started_at = 0, ended_at = 0;
};
nlohmann::ordered_json to_json(const ExecutedAction& action);

// A line of the mission's story: what was decided or observed, and why.
struct Event {
  double time = 0;   // backend time, seconds
  std::string kind;  // "reason" | "decision" | "skill" | "fault" | "knowledge" | "mission"
  std::string message;
  nlohmann::ordered_json data;
};

class MissionLog {
 public:
  std::function<void(const Event&)> on_event;  // progress printing, trace writing

  void add(Event event);
  void add_action(ExecutedAction action);
  const std::vector<Event>& events() const { return events_; }
  const std::vector<ExecutedAction>& actions() const { return actions_; }
  void set_keep_events(bool keep) { keep_events_ = keep; }

 private:
  bool keep_events_ = true;
  std::vector<Event> events_;
  std::vector<ExecutedAction> actions_;
};

struct AgentContext {
  Mode mode = Mode::Airet;
  std::string robot;
  knowledge::KnowledgeBase* knowledge = nullptr;  // Airet mode
  reasoner::Reasoner* reasoner = nullptr;         // Airet mode
  skills::SkillExecutor* skills = nullptr;
  skills::Perception* perception = nullptr;
  skills::FaultSignalSource* faults = nullptr;
  std::function<double()> clock;  // backend time, seconds

  std::vector<ArmDescription> arms;  // the robot's arms, as the backend knows them
  std::vector<std::string> baseline_order = {"right",
                                             "left"};  // the baseline's fixed template order
  inference::SelectorOptions selector;                 // flavour is set from `mode`
  std::size_t max_skill_attempts = 50;  // per desired-state activation: a guard, not a policy

  MissionLog log;
  // Which arm holds which object, as the agent believes from its own successful picks.
  std::map<std::string, std::string> held_by;
  // When the earliest running skill is expected to end (the runner advances time to it).
  std::optional<double> next_event_time;

  double now() const { return clock ? clock() : 0.0; }
};

}  // namespace airet::agent
