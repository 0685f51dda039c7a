#include "controls/short_circuit_node.hpp"

namespace airet::bt {

NodeStatus ShortCircuitNode::tick() {
  const size_t count = children_.size();
  if (!isStatusActive(status())) skipped_ = 0;
  setStatus(NodeStatus::RUNNING);
  while (current_ < count) {
    TreeNode* child = children_[current_];
    const NodeStatus prev = child->status();
    const NodeStatus s = child->executeTick();
    switch (s) {
      case NodeStatus::RUNNING:
        return NodeStatus::RUNNING;
      case NodeStatus::SKIPPED:
        ++current_;
        ++skipped_;
        break;
      case NodeStatus::IDLE:
        throw LogicError("[" + name() + "]: A children should not return IDLE");
      default:
        if (s == stop_on_) {
          resetChildren();
          current_ = 0;
          return s;
        }
        ++current_;
        if (async_ && requiresWakeUp() && prev == NodeStatus::IDLE && current_ < count) {
          emitWakeUpSignal();
          return NodeStatus::RUNNING;
        }
        break;
    }
  }
  const bool all_skipped = skipped_ == count;
  if (current_ == count) {
    resetChildren();
    current_ = 0;
    skipped_ = 0;
  }
  return all_skipped ? NodeStatus::SKIPPED : go_on_;
}

void ShortCircuitNode::halt() {
  current_ = 0;
  skipped_ = 0;
  ControlNode::halt();
}

}  // namespace airet::bt
