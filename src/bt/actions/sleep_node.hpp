#pragma once
// Sleep: RUNNING for msec (checked when ticked).
#include <chrono>

#include "../model_ports.hpp"
#include "airet/bt/node.hpp"

namespace airet::bt {

using Clock = std::chrono::steady_clock;

class SleepNode : public StatefulActionNode {
 public:
  using StatefulActionNode::StatefulActionNode;
  static ModelPorts providedPorts() { return {InputPort<unsigned>("msec")}; }
  NodeStatus onStart() override {
    unsigned msec = 0;
    if (!getInput("msec", msec)) throw RuntimeError("Missing parameter [msec] in SleepNode");
    if (msec == 0) return NodeStatus::SUCCESS;
    deadline_ = Clock::now() + std::chrono::milliseconds(msec);
    return NodeStatus::RUNNING;
  }
  NodeStatus onRunning() override {
    return Clock::now() >= deadline_ ? NodeStatus::SUCCESS : NodeStatus::RUNNING;
  }
  void onHalted() override {}

 private:
  Clock::time_point deadline_;
};

}  // namespace airet::bt
