#pragma once
// TryCatch (4.9): the first N-1 children run as a Sequence; if one fails, the last child (the
// catch) runs to completion and TryCatch returns FAILURE. With catch_on_halt the catch also runs
// (one tick) when TryCatch is halted while trying.
#include "../model_ports.hpp"
#include "airet/bt/node.hpp"

namespace airet::bt {

class TryCatchNode : public ControlNode {
 public:
  using ControlNode::ControlNode;
  static ModelPorts providedPorts() {
    return {InputPort<bool>("catch_on_halt", false,
                            "If true, execute the catch child when the node is halted during the "
                            "try-block")};
  }

 protected:
  NodeStatus tick() override;
  void halt() override;

 private:
  size_t current_ = 0;
  size_t skipped_ = 0;
  bool catching_ = false;
};

}  // namespace airet::bt
