#include "controls/if_then_else_node.hpp"

namespace airet::bt {

NodeStatus IfThenElseNode::tick() {
  const size_t count = children_.size();
  setStatus(NodeStatus::RUNNING);
  if (child_idx_ == 0) {
    const NodeStatus cond = children_[0]->executeTick();
    if (cond == NodeStatus::RUNNING) return cond;
    if (cond == NodeStatus::SUCCESS) {
      child_idx_ = 1;
    } else if (cond == NodeStatus::FAILURE) {
      if (count == 3)
        child_idx_ = 2;
      else
        return cond;
    } else {
      return cond;  // SKIPPED condition
    }
  }
  const NodeStatus s = children_[child_idx_]->executeTick();
  if (s == NodeStatus::RUNNING) return s;
  resetChildren();
  child_idx_ = 0;
  return s;
}

void IfThenElseNode::halt() {
  child_idx_ = 0;
  ControlNode::halt();
}

}  // namespace airet::bt
