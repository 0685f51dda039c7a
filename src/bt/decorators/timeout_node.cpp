#include "decorators/timeout_node.hpp"

namespace airet::bt {

NodeStatus TimeoutNode::tick() {
  if (!started_) {
    unsigned msec = 0;
    if (!getInput("msec", msec)) throw RuntimeError("Missing parameter [msec] in TimeoutNode");
    started_ = true;
    deadline_ = Clock::now() + std::chrono::milliseconds(msec);
    setStatus(NodeStatus::RUNNING);
  } else if (Clock::now() >= deadline_) {
    started_ = false;
    resetChild();
    return NodeStatus::FAILURE;
  }
  const NodeStatus s = child_->executeTick();
  if (isStatusCompleted(s)) {
    started_ = false;
    resetChild();
  }
  return s;
}

void TimeoutNode::halt() {
  started_ = false;
  DecoratorNode::halt();
}

}  // namespace airet::bt
