#include "decorators/force_node.hpp"

namespace airet::bt {

NodeStatus ForceNode::tick() {
  setStatus(NodeStatus::RUNNING);
  const NodeStatus s = child_->executeTick();
  if (isStatusCompleted(s)) {
    resetChild();
    return forced_;
  }
  return s;
}

}  // namespace airet::bt
