#include "decorators/delay_node.hpp"

namespace airet::bt {

NodeStatus DelayNode::tick() {
  if (!started_) {
    unsigned msec = 0;
    if (!getInput("delay_msec", msec))
      throw RuntimeError("Missing parameter [delay_msec] in DelayNode");
    started_ = true;
    deadline_ = Clock::now() + std::chrono::milliseconds(msec);
    setStatus(NodeStatus::RUNNING);
    return NodeStatus::RUNNING;
  }
  if (Clock::now() < deadline_) return NodeStatus::RUNNING;
  const NodeStatus s = child_->executeTick();
  if (isStatusCompleted(s)) {
    started_ = false;
    resetChild();
  }
  return s;
}

void DelayNode::halt() {
  started_ = false;
  DecoratorNode::halt();
}

}  // namespace airet::bt
