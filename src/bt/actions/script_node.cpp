#include "actions/script_node.hpp"

namespace airet::bt {

NodeStatus ScriptNode::tick() {
  load();
  ScriptEnvironment env = scriptEnvironment();
  const Any result = executor_(env);
  if (!condition_) return NodeStatus::SUCCESS;
  return scriptResultIsTrue(result) ? NodeStatus::SUCCESS : NodeStatus::FAILURE;
}

}  // namespace airet::bt
