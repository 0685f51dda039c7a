#pragma once
// SetBlackboard: writes `value` (a literal or an entry) into output_key.
#include "../model_ports.hpp"
#include "airet/bt/node.hpp"

namespace airet::bt {

class SetBlackboardNode : public SyncActionNode {
 public:
  using SyncActionNode::SyncActionNode;
  static ModelPorts providedPorts() {
    return {InputPort("value", "Value to be written into the output_key"),
            BidirectionalPort("output_key",
                              "Name of the blackboard entry where the value should be written")};
  }

 protected:
  NodeStatus tick() override;
};

}  // namespace airet::bt
