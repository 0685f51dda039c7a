#pragma once
// The decision loop: a behaviour tree with the Airet nodes drives one robot through any
// skills::RobotBackend. Tick the tree; while it runs, let the backend wait until a running skill
// ends (the backend knows when: RobotBackend::next_skill_end) or, when none runs, for one
// perception period; repeat until the tree is done or the time budget is spent.
//
//   airet::agent::AiretStrategy strategy(reasoner);
//   airet::agent::Agent agent(backend, strategy, {.tree = "trees/pick.xml", .robot = "Tiago1"});
//   auto outcome = agent.run();
#include <cstddef>
#include <filesystem>
#include <functional>
#include <map>
#include <string>

#include "airet/agent/context.hpp"
#include "airet/bt/factory.hpp"
#include "airet/bt/types.hpp"

namespace airet::agent {

struct AgentOptions {
  std::filesystem::path tree;  // BehaviorTree.CPP v4 XML; its main tree is run
  std::string tree_xml;        // or the XML itself (used when `tree` is empty)
  std::string robot = "Tiago1";
  std::map<std::string, std::string> blackboard;  // initial root blackboard (robot is added)
  double time_budget_s = 300;                     // backend seconds
  std::size_t max_ticks = 100000;
  double tick_period_s = 0.5;  // the perception-action loop's period when no skill runs
  std::size_t max_skill_attempts = 50;
  // Registers further nodes (your own conditions and actions) before the tree is built.
  std::function<void(bt::BehaviorTreeFactory&)> register_nodes;
  std::function<void(const Event&)> on_event;  // sees every event as it happens
  bool keep_events = true;                     // keep them in the log as well
};

struct AgentOutcome {
  bt::NodeStatus status = bt::NodeStatus::IDLE;  // RUNNING: the time budget ran out
  std::size_t ticks = 0;
  double elapsed_s = 0;  // backend time at the end
};

class Agent {
 public:
  // Builds the tree (throws bt errors naming the file for a broken tree). `backend` and
  // `strategy` must outlive the agent.
  Agent(skills::RobotBackend& backend, Strategy& strategy, AgentOptions options);
  Agent(const Agent&) = delete;
  Agent& operator=(const Agent&) = delete;

  bt::NodeStatus tick();  // one tick of the root
  // Lets the backend wait until the next thing worth a tick; false once the budget is spent.
  bool wait();
  // Ticks and waits until the tree is no longer RUNNING or the budget is spent; a tree still
  // running at the end is halted (its skills cancelled).
  AgentOutcome run();
  void halt();  // halts the tree: running skills are cancelled

  std::size_t ticks() const { return ticks_; }
  AgentContext& context() { return context_; }
  const MissionLog& log() const { return context_.log; }
  const AgentOptions& options() const { return options_; }

 private:
  skills::RobotBackend& backend_;
  AgentOptions options_;
  AgentContext context_;
  bt::BehaviorTreeFactory factory_;
  bt::Tree tree_;
  std::size_t ticks_ = 0;
};

}  // namespace airet::agent
