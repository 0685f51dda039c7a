#pragma once
// IfThenElse: the first child chooses between the second and the (optional) third.
#include "airet/bt/node.hpp"

namespace airet::bt {

class IfThenElseNode : public ControlNode {
 public:
  using ControlNode::ControlNode;

 protected:
  NodeStatus tick() override;
  void halt() override;

 private:
  size_t child_idx_ = 0;
};

}  // namespace airet::bt
