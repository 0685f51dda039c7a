#pragma once
// Inverter: swaps SUCCESS and FAILURE.
#include "airet/bt/node.hpp"

namespace airet::bt {

class InverterNode : public DecoratorNode {
 public:
  using DecoratorNode::DecoratorNode;

 protected:
  NodeStatus tick() override;
};

}  // namespace airet::bt
