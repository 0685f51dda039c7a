#include "actions/unset_blackboard_node.hpp"

namespace airet::bt {

NodeStatus UnsetBlackboardNode::tick() {
  std::string key;
  if (!getInput("key", key)) throw RuntimeError("missing input port [key]");
  config().blackboard->unset(key);
  return NodeStatus::SUCCESS;
}

}  // namespace airet::bt
