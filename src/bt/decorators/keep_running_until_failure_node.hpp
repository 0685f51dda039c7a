#pragma once
// KeepRunningUntilFailure: RUNNING while the child succeeds.
#include "airet/bt/node.hpp"

namespace airet::bt {

class KeepRunningUntilFailureNode : public DecoratorNode {
 public:
  using DecoratorNode::DecoratorNode;

 protected:
  NodeStatus tick() override;
};

}  // namespace airet::bt
