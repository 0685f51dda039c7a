#include "controls/parallel_node.hpp"

#include <algorithm>

namespace airet::bt {

NodeStatus ParallelNode::tick() {
  int success_threshold = -1, failure_threshold = 1;
  if (!getInput("success_count", success_threshold))
    throw RuntimeError("Missing parameter [success_count] in ParallelNode");
  if (!getInput("failure_count", failure_threshold))
    throw RuntimeError("Missing parameter [failure_count] in ParallelNode");
  const size_t count = children_.size();
  auto threshold = [&](int t) {
    return t < 0 ? static_cast<size_t>(std::max(static_cast<int>(count) + t + 1, 0))
                 : static_cast<size_t>(t);
  };
  const size_t required_success = threshold(success_threshold);
  const size_t required_failure = threshold(failure_threshold);
  if (count < required_success)
    throw LogicError("Number of children is less than threshold. Can never succeed.");
  if (count < required_failure)
    throw LogicError("Number of children is less than threshold. Can never fail.");
  setStatus(NodeStatus::RUNNING);
  size_t skipped = 0;
  for (size_t i = 0; i < count; ++i) {
    if (completed_.count(i) == 0) {
      const NodeStatus s = children_[i]->executeTick();
      switch (s) {
        case NodeStatus::SKIPPED:
          ++skipped;
          break;
        case NodeStatus::SUCCESS:
          completed_.insert(i);
          ++success_;
          break;
        case NodeStatus::FAILURE:
          completed_.insert(i);
          ++failure_;
          break;
        case NodeStatus::RUNNING:
          break;
        case NodeStatus::IDLE:
          throw LogicError("[" + name() + "]: A children should not return IDLE");
      }
    }
    if (success_ >= required_success ||
        (success_threshold < 0 && success_ + skipped >= required_success)) {
      clear();
      resetChildren();
      return NodeStatus::SUCCESS;
    }
    if (count - failure_ < required_success || failure_ == required_failure) {
      clear();
      resetChildren();
      return NodeStatus::FAILURE;
    }
  }
  return skipped == count ? NodeStatus::SKIPPED : NodeStatus::RUNNING;
}

void ParallelNode::halt() {
  clear();
  ControlNode::halt();
}

}  // namespace airet::bt
