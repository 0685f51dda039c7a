#include "decorators/run_once_node.hpp"

namespace airet::bt {

NodeStatus RunOnceNode::tick() {
  bool skip = true;
  if (auto r = getInput<bool>("then_skip")) skip = r.value();
  if (already_ticked_) return skip ? NodeStatus::SKIPPED : returned_;
  setStatus(NodeStatus::RUNNING);
  const NodeStatus s = child_->executeTick();
  if (isStatusCompleted(s)) {
    already_ticked_ = true;
    returned_ = s;
    resetChild();
  }
  return s;
}

}  // namespace airet::bt
