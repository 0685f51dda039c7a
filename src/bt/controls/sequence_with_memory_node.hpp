#pragma once
// SequenceWithMemory: resumes at the failed child on the next tick.
#include "airet/bt/node.hpp"

namespace airet::bt {

class SequenceWithMemoryNode : public ControlNode {
 public:
  using ControlNode::ControlNode;

 protected:
  NodeStatus tick() override;
  void halt() override { ControlNode::halt(); }  // memory survives a halt, as in BT.CPP

 private:
  size_t current_ = 0;
  size_t skipped_ = 0;
};

}  // namespace airet::bt
