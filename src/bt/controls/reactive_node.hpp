#pragma once
// ReactiveSequence and ReactiveFallback: every tick restarts from the first child.
// ReactiveSequence (sequence=true) and ReactiveFallback: every tick restarts from child 0.
#include "airet/bt/node.hpp"

namespace airet::bt {

class ReactiveNode : public ControlNode {
 public:
  ReactiveNode(const std::string& n, const NodeConfig& c, bool sequence)
      : ControlNode(n, c), sequence_(sequence) {}

 protected:
  NodeStatus tick() override;
  void halt() override;

 private:
  bool sequence_;
  int running_child_ = -1;
};

}  // namespace airet::bt
