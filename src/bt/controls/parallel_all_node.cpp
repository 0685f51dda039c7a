#include "controls/parallel_all_node.hpp"

#include <algorithm>

namespace airet::bt {

NodeStatus ParallelAllNode::tick() {
  int max_failures = 0;
  if (!getInput("max_failures", max_failures))
    throw RuntimeError("Missing parameter [max_failures] in ParallelNode");
  const size_t count = children_.size();
  const size_t failure_threshold =
      max_failures < 0
          ? static_cast<size_t>(std::max(static_cast<int>(count) + max_failures + 1, 0))
          : static_cast<size_t>(max_failures);
  if (count < failure_threshold)
    throw LogicError("Number of children is less than threshold. Can never fail.");
  setStatus(NodeStatus::RUNNING);
  size_t skipped = 0;
  for (size_t i = 0; i < count; ++i) {
    if (completed_.count(i) != 0) continue;
    const NodeStatus s = children_[i]->executeTick();
    switch (s) {
      case NodeStatus::SUCCESS:
        completed_.insert(i);
        break;
      case NodeStatus::FAILURE:
        completed_.insert(i);
        ++failure_;
        break;
      case NodeStatus::RUNNING:
        break;
      case NodeStatus::SKIPPED:
        ++skipped;
        break;
      case NodeStatus::IDLE:
        throw LogicError("[" + name() + "]: A children should not return IDLE");
    }
  }
  if (skipped == count) return NodeStatus::SKIPPED;
  if (skipped + completed_.size() >= count) {
    haltChildren();
    completed_.clear();
    const NodeStatus s = failure_ >= failure_threshold ? NodeStatus::FAILURE : NodeStatus::SUCCESS;
    failure_ = 0;
    return s;
  }
  return NodeStatus::RUNNING;
}

void ParallelAllNode::halt() {
  completed_.clear();
  failure_ = 0;
  ControlNode::halt();
}

}  // namespace airet::bt
