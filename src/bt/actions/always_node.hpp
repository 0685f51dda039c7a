#pragma once
// AlwaysSuccess and AlwaysFailure.
#include "airet/bt/node.hpp"

namespace airet::bt {

class AlwaysNode : public SyncActionNode {
 public:
  AlwaysNode(const std::string& n, const NodeConfig& c, NodeStatus s)
      : SyncActionNode(n, c), s_(s) {}

 protected:
  NodeStatus tick() override { return s_; }

 private:
  NodeStatus s_;
};

}  // namespace airet::bt
