#pragma once
// SkipUnlessUpdated and WaitValueUpdate: tick the child only after the entry changed.
// SkipUnlessUpdated (if_not_updated = SKIPPED) and WaitValueUpdate (RUNNING).
#include "../model_ports.hpp"
#include "airet/bt/node.hpp"

namespace airet::bt {

class EntryUpdatedDecorator : public DecoratorNode {
 public:
  EntryUpdatedDecorator(const std::string& n, const NodeConfig& c, NodeStatus if_not_updated)
      : DecoratorNode(n, c), if_not_updated_(if_not_updated) {
    auto it = config().input_ports.find("entry");
    if (it == config().input_ports.end() || it->second.empty())
      throw RuntimeError("Missing port 'entry' in " + n);
    std::string_view stripped;
    entry_key_ = isBlackboardPointer(it->second, &stripped) ? std::string(stripped) : it->second;
  }
  static ModelPorts providedPorts() { return {InputPort<Any>("entry", "Entry to check")}; }

 protected:
  NodeStatus tick() override;
  void halt() override;

 private:
  NodeStatus if_not_updated_;
  std::string entry_key_;
  int64_t sequence_id_ = -1;
  bool still_executing_ = false;
};

}  // namespace airet::bt
