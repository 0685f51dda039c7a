#pragma once
// Repeat: ticks a successful child again, up to num_cycles times.
#include "../model_ports.hpp"
#include "airet/bt/node.hpp"

namespace airet::bt {

class RepeatNode : public DecoratorNode {
 public:
  using DecoratorNode::DecoratorNode;
  static ModelPorts providedPorts() {
    return {InputPort<int>("num_cycles",
                           "Repeat a successful child up to N times. Use -1 to create an infinite "
                           "loop.")};
  }

 protected:
  NodeStatus tick() override;
  void halt() override;

 private:
  int num_cycles_ = 0;
  int repeat_count_ = 0;
};

}  // namespace airet::bt
