#pragma once
// UnsetBlackboard: removes an entry.
#include "../model_ports.hpp"
#include "airet/bt/node.hpp"

namespace airet::bt {

class UnsetBlackboardNode : public SyncActionNode {
 public:
  using SyncActionNode::SyncActionNode;
  static ModelPorts providedPorts() {
    return {InputPort<std::string>("key", "Key of the entry to remove")};
  }

 protected:
  NodeStatus tick() override;
};

}  // namespace airet::bt
