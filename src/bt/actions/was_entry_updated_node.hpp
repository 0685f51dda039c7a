#pragma once
// WasEntryUpdated: SUCCESS if the entry changed since the last tick.
#include "../model_ports.hpp"
#include "airet/bt/node.hpp"

namespace airet::bt {

class WasEntryUpdatedNode : public SyncActionNode {
 public:
  WasEntryUpdatedNode(const std::string& n, const NodeConfig& c) : SyncActionNode(n, c) {
    const std::string raw = getRawPortValue("entry");
    std::string_view stripped;
    entry_key_ = isBlackboardPointer(raw, &stripped) ? std::string(stripped) : raw;
  }
  static ModelPorts providedPorts() { return {InputPort<Any>("entry", "Entry to check")}; }

 protected:
  NodeStatus tick() override;

 private:
  std::string entry_key_;
  int64_t sequence_id_ = -1;
};

}  // namespace airet::bt
