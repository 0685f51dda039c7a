#pragma once
// Timeout: halts the child and fails once msec have passed (checked when ticked).
#include <chrono>

#include "../model_ports.hpp"
#include "airet/bt/node.hpp"

namespace airet::bt {

using Clock = std::chrono::steady_clock;

class TimeoutNode : public DecoratorNode {
 public:
  using DecoratorNode::DecoratorNode;
  static ModelPorts providedPorts() {
    return {InputPort<unsigned>("msec",
                                "After a certain amount of time, halt() the child if it is still "
                                "running.")};
  }

 protected:
  NodeStatus tick() override;
  void halt() override;

 private:
  bool started_ = false;
  Clock::time_point deadline_;
};

}  // namespace airet::bt
