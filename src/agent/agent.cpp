#include "airet/agent/agent.hpp"

#include <algorithm>

#include "airet/agent/nodes.hpp"

namespace airet::agent {

Agent::Agent(skills::RobotBackend& backend, Strategy& strategy, AgentOptions options)
    : backend_(backend), options_(std::move(options)) {
  context_.robot = options_.robot;
  context_.backend = &backend_;
  context_.strategy = &strategy;
  context_.max_skill_attempts = options_.max_skill_attempts;
  context_.log.on_event = options_.on_event;
  context_.log.set_keep_events(options_.keep_events);

  register_agent_nodes(factory_, context_);
  if (options_.register_nodes) options_.register_nodes(factory_);
  if (!options_.tree.empty())
    factory_.registerBehaviorTreeFromFile(options_.tree);
  else
    factory_.registerBehaviorTreeFromText(options_.tree_xml);
  auto blackboard = bt::Blackboard::create();
  blackboard->set("robot", options_.robot);
  for (const auto& [key, value] : options_.blackboard) blackboard->set(key, value);
  tree_ = factory_.createTree("", blackboard);
}

bt::NodeStatus Agent::tick() {
  ++ticks_;
  return tree_.tickExactlyOnce();
}

bool Agent::wait() {
  const double now = backend_.now();
  if (now >= options_.time_budget_s || ticks_ >= options_.max_ticks) return false;
  // The next thing that can change what the tree decides: a running skill ending (an idle
  // decision is a running idle skill), or else the next perception period.
  double next = backend_.next_skill_end().value_or(now + options_.tick_period_s);
  // Not std::clamp: its bounds cross when `now` is within 1 ms of the budget.
  next = std::min(std::max(next, now + 1e-3), options_.time_budget_s);
  backend_.wait_until(next);
  return true;
}

AgentOutcome Agent::run() {
  bt::NodeStatus status = bt::NodeStatus::RUNNING;
  do {
    status = tick();
  } while (status == bt::NodeStatus::RUNNING && wait());
  if (status == bt::NodeStatus::RUNNING) halt();
  return {status, ticks_, backend_.now()};
}

void Agent::halt() {
  tree_.haltTree();
}

}  // namespace airet::agent
