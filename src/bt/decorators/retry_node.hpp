#pragma once
// RetryUntilSuccessful: ticks a failing child again, up to num_attempts times.
#include "../model_ports.hpp"
#include "airet/bt/node.hpp"

namespace airet::bt {

class RetryNode : public DecoratorNode {
 public:
  using DecoratorNode::DecoratorNode;
  static ModelPorts providedPorts() {
    return {InputPort<int>("num_attempts",
                           "Execute again a failing child up to N times. Use -1 to create an "
                           "infinite loop.")};
  }

 protected:
  NodeStatus tick() override;
  void halt() override;

 private:
  int max_attempts_ = 1;
  int try_count_ = 0;
};

}  // namespace airet::bt
