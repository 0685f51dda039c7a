#include "controls/while_do_else_node.hpp"

namespace airet::bt {

NodeStatus WhileDoElseNode::tick() {
  const size_t count = children_.size();
  setStatus(NodeStatus::RUNNING);
  const NodeStatus cond = children_[0]->executeTick();
  if (cond == NodeStatus::RUNNING) return cond;
  NodeStatus s = NodeStatus::IDLE;
  if (cond == NodeStatus::SUCCESS) {
    if (count == 3) haltChild(2);
    s = children_[1]->executeTick();
  } else if (cond == NodeStatus::FAILURE) {
    if (count == 3) {
      haltChild(1);
      s = children_[2]->executeTick();
    } else {
      s = NodeStatus::FAILURE;
    }
  } else {
    return cond;
  }
  if (s == NodeStatus::RUNNING) return s;
  resetChildren();
  return s;
}

}  // namespace airet::bt
