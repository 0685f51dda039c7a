#pragma once
// Parallel: SUCCESS/FAILURE once success_count/failure_count children finished so.
#include <set>

#include "../model_ports.hpp"
#include "airet/bt/node.hpp"

namespace airet::bt {

class ParallelNode : public ControlNode {
 public:
  using ControlNode::ControlNode;
  static ModelPorts providedPorts() {
    return {InputPort<int>("success_count", -1,
                           "number of children that need to succeed to trigger a SUCCESS"),
            InputPort<int>("failure_count", 1,
                           "number of children that need to fail to trigger a FAILURE")};
  }

 protected:
  NodeStatus tick() override;
  void halt() override;

 private:
  void clear() {
    completed_.clear();
    success_ = 0;
    failure_ = 0;
  }
  std::set<size_t> completed_;
  size_t success_ = 0;
  size_t failure_ = 0;
};

}  // namespace airet::bt
