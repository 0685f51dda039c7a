#include "decorators/entry_updated_node.hpp"

namespace airet::bt {

NodeStatus EntryUpdatedDecorator::tick() {
  if (still_executing_) {
    const NodeStatus s = child_->executeTick();
    still_executing_ = s == NodeStatus::RUNNING;
    return s;
  }
  auto entry = config().blackboard->getEntry(entry_key_);
  if (!entry) return if_not_updated_;
  const auto seq = [&] {
    std::scoped_lock lock(entry->mutex);
    return static_cast<int64_t>(entry->sequence_id);
  }();
  if (seq == sequence_id_) return if_not_updated_;
  sequence_id_ = seq;
  const NodeStatus s = child_->executeTick();
  still_executing_ = s == NodeStatus::RUNNING;
  return s;
}

void EntryUpdatedDecorator::halt() {
  still_executing_ = false;
  DecoratorNode::halt();
}

}  // namespace airet::bt
