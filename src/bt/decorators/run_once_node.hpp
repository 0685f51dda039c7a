#pragma once
// RunOnce: ticks the child to completion once, then skips (or repeats its status).
#include "../model_ports.hpp"
#include "airet/bt/node.hpp"

namespace airet::bt {

class RunOnceNode : public DecoratorNode {
 public:
  using DecoratorNode::DecoratorNode;
  static ModelPorts providedPorts() {
    return {InputPort<bool>("then_skip", true,
                            "If true, skip after the first execution, otherwise return the same "
                            "NodeStatus returned once by the child.")};
  }

 protected:
  NodeStatus tick() override;

 private:
  bool already_ticked_ = false;
  NodeStatus returned_ = NodeStatus::IDLE;
};

}  // namespace airet::bt
