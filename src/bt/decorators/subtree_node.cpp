#include "decorators/subtree_node.hpp"

namespace airet::bt {

NodeStatus SubTreeNode::tick() {
  if (status() == NodeStatus::IDLE) setStatus(NodeStatus::RUNNING);
  const NodeStatus s = child_->executeTick();
  if (isStatusCompleted(s)) resetChild();
  return s;
}

}  // namespace airet::bt
