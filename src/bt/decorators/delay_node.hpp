#pragma once
// Delay: ticks the child only after delay_msec (checked when ticked).
#include <chrono>

#include "../model_ports.hpp"
#include "airet/bt/node.hpp"

namespace airet::bt {

using Clock = std::chrono::steady_clock;

class DelayNode : public DecoratorNode {
 public:
  using DecoratorNode::DecoratorNode;
  static ModelPorts providedPorts() {
    return {InputPort<unsigned>("delay_msec", "Tick the child after a few milliseconds")};
  }

 protected:
  NodeStatus tick() override;
  void halt() override;

 private:
  bool started_ = false;
  Clock::time_point deadline_;
};

}  // namespace airet::bt
