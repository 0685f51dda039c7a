#include "decorators/retry_node.hpp"

namespace airet::bt {

NodeStatus RetryNode::tick() {
  if (!getInput("num_attempts", max_attempts_))
    throw RuntimeError("Missing parameter [num_attempts] in RetryNode");
  bool do_loop = try_count_ < max_attempts_ || max_attempts_ == -1;
  setStatus(NodeStatus::RUNNING);
  while (do_loop) {
    const NodeStatus prev = child_->status();
    const NodeStatus s = child_->executeTick();
    switch (s) {
      case NodeStatus::SUCCESS:
        try_count_ = 0;
        resetChild();
        return s;
      case NodeStatus::FAILURE:
        ++try_count_;
        getInput("num_attempts", max_attempts_);
        do_loop = try_count_ < max_attempts_ || max_attempts_ == -1;
        resetChild();
        if (requiresWakeUp() && prev == NodeStatus::IDLE && do_loop) {
          emitWakeUpSignal();
          return NodeStatus::RUNNING;
        }
        break;
      case NodeStatus::RUNNING:
        return s;
      case NodeStatus::SKIPPED:
        resetChild();
        return s;
      case NodeStatus::IDLE:
        throw LogicError("[" + name() + "]: A children should not return IDLE");
    }
  }
  try_count_ = 0;
  return NodeStatus::FAILURE;
}

void RetryNode::halt() {
  try_count_ = 0;
  DecoratorNode::halt();
}

}  // namespace airet::bt
