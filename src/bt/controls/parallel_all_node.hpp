#pragma once
// ParallelAll: runs every child to completion; FAILURE if max_failures were reached.
#include <set>

#include "../model_ports.hpp"
#include "airet/bt/node.hpp"

namespace airet::bt {

class ParallelAllNode : public ControlNode {
 public:
  using ControlNode::ControlNode;
  static ModelPorts providedPorts() {
    return {InputPort<int>("max_failures", 1,
                           "If the number of children returning FAILURE exceeds this value, "
                           "ParallelAll returns FAILURE")};
  }

 protected:
  NodeStatus tick() override;
  void halt() override;

 private:
  std::set<size_t> completed_;
  size_t failure_ = 0;
};

}  // namespace airet::bt
