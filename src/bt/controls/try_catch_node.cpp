#include "controls/try_catch_node.hpp"

namespace airet::bt {

NodeStatus TryCatchNode::tick() {
  const size_t try_count = children_.size() - 1;
  if (!isStatusActive(status())) skipped_ = 0;
  setStatus(NodeStatus::RUNNING);
  if (!catching_) {
    while (current_ < try_count) {
      const NodeStatus s = children_[current_]->executeTick();
      if (s == NodeStatus::RUNNING) return s;
      if (s == NodeStatus::FAILURE) {
        haltChildren(0);
        catching_ = true;
        break;
      }
      if (s == NodeStatus::SKIPPED) ++skipped_;
      ++current_;
    }
    if (!catching_) {
      const bool all_skipped = skipped_ == try_count;
      resetChildren();
      current_ = 0;
      return all_skipped ? NodeStatus::SKIPPED : NodeStatus::SUCCESS;
    }
  }
  const NodeStatus c = children_.back()->executeTick();
  if (c == NodeStatus::RUNNING) return c;
  resetChildren();
  current_ = 0;
  catching_ = false;
  return NodeStatus::FAILURE;
}

// As in BT.CPP: the try children are halted first, then the catch child runs while TryCatch is
// still RUNNING (halted if it does not finish at once), and TryCatch itself goes IDLE last.
void TryCatchNode::halt() {
  bool catch_on_halt = false;
  getInput("catch_on_halt", catch_on_halt);
  if (catch_on_halt && !catching_ && isStatusActive(status())) {
    for (size_t i = 0; i + 1 < children_.size(); ++i) haltChild(i);
    if (children_.back()->executeTick() == NodeStatus::RUNNING) haltChild(children_.size() - 1);
  }
  current_ = 0;
  skipped_ = 0;
  catching_ = false;
  ControlNode::halt();
}

}  // namespace airet::bt
