#pragma once
// Everything the Airet behaviour-tree nodes share while one agent runs: the robot's backend, the
// strategy (Airet or baseline), and the mission log they write to.
#include <functional>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "airet/agent/strategy.hpp"
#include "airet/reasoner/reasoner.hpp"
#include "airet/skills/backend.hpp"
#include "airet/vocabulary.hpp"

namespace airet::agent {

// One skill execution, as the case-study table lists it: the candidate's description (id is the
// skill's name when the candidate has none, "idle" for a declined task) and how it went.
struct ExecutedAction : reasoner::ActionDescription {
  Task task = Task::idle;
  std::string object, target;
  Outcome outcome = Outcome::fail;  // declined: idle chosen, the task is rejected
  std::string cause;                // the backend's failure cause, or why idle was chosen
  double started_at = 0, ended_at = 0;
};
nlohmann::ordered_json to_json(const ExecutedAction& action);

// A line of the mission's story: what was decided or observed, and why.
struct Event {
  double time = 0;  // backend time, seconds
  EventKind kind = EventKind::mission;
  std::string message;
  nlohmann::ordered_json data;
};
// {"time", "kind", "message", "data"}: the event as the trace, `demo --json` and the ROS report
// write it.
nlohmann::ordered_json to_json(const Event& event);

class MissionLog {
 public:
  std::function<void(const Event&)> on_event;  // progress printing, trace writing

  void add(Event event);
  void add_action(ExecutedAction action);
  const std::vector<Event>& events() const { return events_; }
  const std::vector<ExecutedAction>& actions() const { return actions_; }
  void set_keep_events(bool keep) { keep_events_ = keep; }
  // Whether an event added now goes anywhere (kept, or seen by on_event). Nodes skip building
  // events nobody receives (Monte-Carlo trials after the first keep none).
  bool listening() const { return keep_events_ || static_cast<bool>(on_event); }

 private:
  bool keep_events_ = true;
  std::vector<Event> events_;
  std::vector<ExecutedAction> actions_;
};

// An action a permanent failure has barred for the rest of the mission (retry.hpp).
struct BarredAction {
  Task task = Task::pick;
  std::string arm;
  std::string object;  // empty: every object (a pick with a hand that is not free)
  std::string target;
  std::string cause;
  // The failure damaged the object (tipped over, broken): no pick or place of it, by any arm and
  // to any target, is tried again; the mission cannot be put right by the robot any more.
  bool object_damaged = false;
};

struct AgentContext {
  std::string robot;                        // the default for Reason nodes without a `robot`
  skills::RobotBackend* backend = nullptr;  // skills, perception, fault signals, time
  Strategy* strategy = nullptr;             // where E comes from, which selector decides
  std::size_t max_skill_attempts = 50;      // per desired-state activation: a guard, not a policy
  double idle_wait_s = 1.0;                 // how long an idle decision waits before re-deciding

  MissionLog log;
  // Which arm holds which object, as the agent believes from its own successful picks.
  std::map<std::string, std::string> held_by;
  // Actions a permanent failure barred (never retried in this mission).
  std::vector<BarredAction> barred;
  // Each DesiredState node's "report a skill of mine that has ended": UpdateKnowledge calls them
  // before it applies fault reports, so a failure is told (and its knowledge updates made)
  // before the fault report it caused.
  // In the order the nodes were built (deterministic).
  std::vector<std::pair<const void*, std::function<void()>>> settle_ended_skills;

  double now() const { return backend != nullptr ? backend->now() : 0.0; }
};

}  // namespace airet::agent
