#include "actions/was_entry_updated_node.hpp"

namespace airet::bt {

NodeStatus WasEntryUpdatedNode::tick() {
  auto entry = config().blackboard->getEntry(entry_key_);
  if (!entry) return NodeStatus::FAILURE;
  const auto seq = [&] {
    std::scoped_lock lock(entry->mutex);
    return static_cast<int64_t>(entry->sequence_id);
  }();
  if (seq == sequence_id_) return NodeStatus::FAILURE;
  sequence_id_ = seq;
  return NodeStatus::SUCCESS;
}

}  // namespace airet::bt
