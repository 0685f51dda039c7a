#include "controls/reactive_node.hpp"

namespace airet::bt {

NodeStatus ReactiveNode::tick() {
  bool all_skipped = true;
  if (status() == NodeStatus::IDLE) running_child_ = -1;
  setStatus(NodeStatus::RUNNING);
  const NodeStatus stop = sequence_ ? NodeStatus::FAILURE : NodeStatus::SUCCESS;
  for (size_t index = 0; index < children_.size(); ++index) {
    const NodeStatus s = children_[index]->executeTick();
    all_skipped = all_skipped && s == NodeStatus::SKIPPED;
    if (s == NodeStatus::RUNNING) {
      for (size_t i = 0; i < children_.size(); ++i)
        if (i != index) haltChild(i);
      // BT.CPP does not throw by default when another child becomes the running one.
      if (running_child_ == -1) running_child_ = static_cast<int>(index);
      return NodeStatus::RUNNING;
    }
    if (s == stop) {
      resetChildren();
      return s;
    }
    if (s == NodeStatus::SKIPPED) haltChild(index);
    if (s == NodeStatus::IDLE)
      throw LogicError("[" + name() + "]: A children should not return IDLE");
  }
  resetChildren();
  if (all_skipped) return NodeStatus::SKIPPED;
  return sequence_ ? NodeStatus::SUCCESS : NodeStatus::FAILURE;
}

void ReactiveNode::halt() {
  running_child_ = -1;
  ControlNode::halt();
}

}  // namespace airet::bt
