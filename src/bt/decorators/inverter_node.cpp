#include "decorators/inverter_node.hpp"

namespace airet::bt {

NodeStatus InverterNode::tick() {
  setStatus(NodeStatus::RUNNING);
  const NodeStatus s = child_->executeTick();
  switch (s) {
    case NodeStatus::SUCCESS:
      resetChild();
      return NodeStatus::FAILURE;
    case NodeStatus::FAILURE:
      resetChild();
      return NodeStatus::SUCCESS;
    case NodeStatus::IDLE:
      throw LogicError("[" + name() + "]: A children should not return IDLE");
    default:
      return s;
  }
}

}  // namespace airet::bt
