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

void TryCatchNode::halt() {
  bool catch_on_halt = false;
  getInput("catch_on_halt", catch_on_halt);
  const bool was_trying = status() == NodeStatus::RUNNING && !catching_;
  ControlNode::halt();
  if (catch_on_halt && was_trying) {
    children_.back()->executeTick();
    if (children_.back()->status() == NodeStatus::RUNNING) children_.back()->haltNode();
    children_.back()->resetStatus();
  }
  current_ = 0;
  catching_ = false;
}

}  // namespace airet::bt
