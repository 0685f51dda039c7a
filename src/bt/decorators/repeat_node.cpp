#include "decorators/repeat_node.hpp"

namespace airet::bt {

NodeStatus RepeatNode::tick() {
  if (!getInput("num_cycles", num_cycles_))
    throw RuntimeError("Missing parameter [num_cycles] in RepeatNode");
  bool do_loop = repeat_count_ < num_cycles_ || num_cycles_ == -1;
  setStatus(NodeStatus::RUNNING);
  while (do_loop) {
    const NodeStatus prev = child_->status();
    const NodeStatus s = child_->executeTick();
    switch (s) {
      case NodeStatus::SUCCESS:
        ++repeat_count_;
        do_loop = repeat_count_ < num_cycles_ || num_cycles_ == -1;
        resetChild();
        if (requiresWakeUp() && prev == NodeStatus::IDLE && do_loop) {
          emitWakeUpSignal();
          return NodeStatus::RUNNING;
        }
        break;
      case NodeStatus::FAILURE:
        repeat_count_ = 0;
        resetChild();
        return s;
      case NodeStatus::RUNNING:
        return s;
      case NodeStatus::SKIPPED:
        resetChild();  // the counter is kept, as in BT.CPP
        return s;
      case NodeStatus::IDLE:
        throw LogicError("[" + name() + "]: A children should not return IDLE");
    }
  }
  repeat_count_ = 0;
  return NodeStatus::SUCCESS;
}

void RepeatNode::halt() {
  repeat_count_ = 0;
  DecoratorNode::halt();
}

}  // namespace airet::bt
