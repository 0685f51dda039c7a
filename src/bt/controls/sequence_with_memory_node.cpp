#include "controls/sequence_with_memory_node.hpp"

namespace airet::bt {

NodeStatus SequenceWithMemoryNode::tick() {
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
      case NodeStatus::FAILURE:
        // Keep current_: the next tick resumes from the failed child.
        haltChildren(current_);
        return s;
      case NodeStatus::SUCCESS:
        ++current_;
        // Yield after a child that finished at once, so that a reactive parent can re-check its
        // conditions between the children (BT.CPP does the same).
        if (requiresWakeUp() && prev == NodeStatus::IDLE && current_ < count) {
          emitWakeUpSignal();
          return NodeStatus::RUNNING;
        }
        break;
      case NodeStatus::SKIPPED:
        ++current_;
        ++skipped_;
        break;
      case NodeStatus::IDLE:
        throw LogicError("[" + name() + "]: A children should not return IDLE");
    }
  }
  const bool all_skipped = skipped_ == count;
  if (current_ == count) {
    resetChildren();
    current_ = 0;
    skipped_ = 0;
  }
  return all_skipped ? NodeStatus::SKIPPED : NodeStatus::SUCCESS;
}

}  // namespace airet::bt
