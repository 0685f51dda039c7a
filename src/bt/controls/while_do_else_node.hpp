#pragma once
// WhileDoElse: a reactive IfThenElse (the condition is re-evaluated every tick).
#include "airet/bt/node.hpp"

namespace airet::bt {

class WhileDoElseNode : public ControlNode {
 public:
  using ControlNode::ControlNode;

 protected:
  NodeStatus tick() override;
};

}  // namespace airet::bt
