#include "decorators/keep_running_until_failure_node.hpp"

namespace airet::bt {

NodeStatus KeepRunningUntilFailureNode::tick() {
  setStatus(NodeStatus::RUNNING);
  const NodeStatus s = child_->executeTick();
  switch (s) {
    case NodeStatus::FAILURE:
      resetChild();
      return NodeStatus::FAILURE;
    case NodeStatus::SUCCESS:
      resetChild();
      return NodeStatus::RUNNING;
    case NodeStatus::RUNNING:
      return NodeStatus::RUNNING;
    default:
      return status();
  }
}

}  // namespace airet::bt
