#include "decorators/precondition_node.hpp"

namespace airet::bt {

NodeStatus PreconditionNode::tick() {
  loadExecutor();
  NodeStatus else_status = NodeStatus::FAILURE;
  if (!getInput("else", else_status))
    throw RuntimeError("Missing parameter [else] in Precondition");
  ScriptEnvironment env = scriptEnvironment();
  const bool tick_child = children_running_ || scriptResultIsTrue(executor_(env));
  if (!tick_child) return else_status;
  const NodeStatus s = child_->executeTick();
  children_running_ = s == NodeStatus::RUNNING;
  if (!children_running_) resetChild();
  return s;
}

void PreconditionNode::halt() {
  children_running_ = false;
  DecoratorNode::halt();
}

}  // namespace airet::bt
