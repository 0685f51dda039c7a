#pragma once
// The part of the ROS bridge that talks to Airet's rooms: one knowledge base (with its journal)
// and one reasoner, behind a header written in C++17 without ROS. It exists because ROS 1's
// generated message headers (and roscpp's serialization) use std::allocator<T>::rebind, which
// C++20 removed: the translation units that include ROS headers are compiled as C++17 and reach
// the C++20 core only through this header (docs/ros.md, "Build").
//
// Thread safety: every member function may be called from any thread; they take turns (one
// recursive mutex). A mission holds it only while its tree ticks, so services answer between
// ticks.
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "airet/error.hpp"

namespace airet::skills {
class RobotBackend;
}

namespace airet::ros {

struct CoreOptions {
  std::vector<std::string> kb;  // files or folders
  // The journal every update is appended to. "": the journal beside the last kb path (where
  // `airet kb set` writes and `airet reason` reads); "none": no journal.
  std::string journal;
  // The reasoner's options (reasoner::Options, same defaults).
  double infeasible_prior = 1e-16;
  double idle_prior = 1.0;
  double default_failed_prior = 0.03;
  bool learning = false;
  double learning_strength = 20.0;
};

// The journal the options name: "" for none.
std::string update_journal(const CoreOptions& options);

struct ReasonQuery {
  std::string robot;
  std::string task;  // pick | place | move
  std::string object;
  std::string target;  // place: where to; else empty
  std::vector<std::string> working;
  std::vector<std::string> failed;
};

// The reasoner's answer as plain fields (reasoner::Answer without the C++20 headers): the
// node fills its airet_msgs/Reason response from it without a JSON document in between (a
// document per call cost more than the reasoning itself). Empty strings stand for the JSON's
// nulls.
struct ReasonViolation {
  std::string constraint, kind, subject;
  bool has_value = false, has_limit = false;
  double value = 0, limit = 0;
  std::string message, missing;
};

struct ReasonFactor {
  std::string node;
  double value = 0;
  std::string parent;
};

struct ReasonAction {
  std::string id, action_type, arm, side, gripper, gripper_type;
  bool feasible = false, decidable = true;
  double prior = 0, reliability = 0;
  std::vector<ReasonViolation> violations;
  std::vector<ReasonFactor> factors;
};

struct ReasonAnswer {
  std::string robot, task, object, target;  // the query, names as local names
  std::vector<ReasonAction> actions;
  double idle_prior = 1.0;
  double elapsed_us = 0;  // inside the reasoner
};

struct FactText {
  std::string subject, property, value;  // prefixed names, Turtle literals
  bool inferred = false;
};

struct KnowledgeUpdate {
  std::uint64_t version = 0;
  std::string subject;               // local name
  std::vector<std::string> added;    // "property value"
  std::vector<std::string> removed;  // "property value"
  // fault_topic | repair_topic | report_fault | report_repair | set_knowledge | mission
  std::string cause;
};

// A behaviour tree for the Airet agent (agent room), run with this core's knowledge and reasoner
// on a robot backend.
struct MissionRequest {
  std::string tree;  // BehaviorTree.CPP v4 XML file
  std::string robot;
  std::map<std::string, std::string> blackboard;  // the root blackboard (robot is added)
  double time_budget_s = 300;                     // backend seconds
  double tick_period_s = 0.5;                     // as the harness: the perception period
};

struct MissionProgress {
  std::string status;  // RUNNING | SUCCESS | FAILURE
  std::uint32_t ticks = 0;
  double elapsed_s = 0;     // backend time since the mission started
  std::string last_action;  // the last skill executed, "pick left fail PickServo…"; "" none yet
  // The agent's decisions since the previous progress call, oldest first: each a choice of the
  // selector or a decline (the robot stays idle), as a Decision message carries it:
  // {"time","task","object","target","status","chosen","chosen_prior","reason","answer"} with
  // "answer" the Reason answer the decision was made on (the `reason --json` document, null
  // when the tree reasoned nothing yet).
  std::vector<nlohmann::ordered_json> decisions;
};

struct MissionReport {
  std::string status;  // SUCCESS | FAILURE | TIMEOUT | CANCELLED
  std::uint32_t ticks = 0;
  double elapsed_s = 0;
  std::vector<std::string> actions;  // "task side outcome action_id", in order
  // {"status","ticks","elapsed_s","actions":[...],"events":[...]}: each action as `airet run
  // --json` writes it, each event as a line of `airet run --trace` (without "trial").
  nlohmann::ordered_json report;
};

// Knowledge being loaded on a thread of its own (start-up: loading overlaps registering with
// the ROS master). A Core made with options naming the same kb paths and journal takes it.
class Preloaded;
std::shared_ptr<Preloaded> preload(const CoreOptions& options);

class Core {
 public:
  // Loads the knowledge, replays the journals beside the kb paths and opens the update journal
  // (or takes `preloaded` when it was started with the same kb paths and journal). Throws
  // airet::Error naming file and line for knowledge that does not load.
  explicit Core(const CoreOptions& options, std::shared_ptr<Preloaded> preloaded = nullptr);
  ~Core();
  Core(const Core&) = delete;
  Core& operator=(const Core&) = delete;

  // The `airet reason --json` document (ARCHITECTURE.md), each action with its "reliability"
  // too. Throws airet::Error (kind "query") for an unknown name or task.
  nlohmann::ordered_json reason(const ReasonQuery& query);
  // The same answer as plain fields (no JSON document is built).
  ReasonAnswer reason_answer(const ReasonQuery& query);
  // Journalled updates; each returns the knowledge version after it. Throw airet::Error.
  // `cause` is told to on_update's callback.
  std::uint64_t report_fault(const std::string& component, bool out_of_service = false,
                             const std::string& cause = "report_fault");
  std::uint64_t report_repair(const std::string& component,
                              const std::string& cause = "report_repair");
  // As `airet kb set` (add: keep the other values; remove: remove this value). Returns whether
  // anything changed. Refused (airet::Error kind "knowledge", nothing written) when the update
  // would make `airet kb check` report an error it does not report now, as `kb set` and
  // airetd's PUT /v1/knowledge refuse it (reasoner::check_store, knowledge::new_errors).
  bool set(const std::string& subject, const std::string& property, const std::string& value,
           bool add, bool remove);
  std::vector<FactText> facts(const std::string& subject, const std::string& property) const;
  std::uint64_t version() const;
  std::string journal() const;  // "" when none

  // Runs `run` with the core's turn and returns true when no other thread has the turn now;
  // else returns false at once, without running it. `run` may call the core.
  bool run_if_free(const std::function<void()>& run);

  // Called after every update with the asserted facts it added and removed (on the thread that
  // made the update, with the core's turn held: do not call the core from it).
  void on_update(std::function<void(const KnowledgeUpdate&)> callback);

  // Runs the mission to its end in the calling thread: the agent ticks the tree with this core's
  // reasoner (fault signals from the backend and the outcomes of picks and places become
  // journalled updates, cause "mission") and waits on the backend between ticks. `progress`
  // is called after every tick; returning false halts the tree (status CANCELLED). Throws
  // airet::Error for a tree that does not load or whose ports do not fit the knowledge.
  MissionReport run_mission(const MissionRequest& request, skills::RobotBackend& backend,
                            const std::function<bool(const MissionProgress&)>& progress);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace airet::ros
