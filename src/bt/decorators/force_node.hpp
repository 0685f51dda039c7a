#pragma once
// ForceSuccess and ForceFailure: a completed child gives the forced status.
#include "airet/bt/node.hpp"

namespace airet::bt {

class ForceNode : public DecoratorNode {
 public:
  ForceNode(const std::string& n, const NodeConfig& c, NodeStatus forced)
      : DecoratorNode(n, c), forced_(forced) {}

 protected:
  NodeStatus tick() override;

 private:
  NodeStatus forced_;
};

}  // namespace airet::bt
