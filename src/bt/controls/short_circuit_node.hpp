#pragma once
// Sequence, Fallback and their asynchronous variants (AsyncSequence, AsyncFallback).
// Sequence (stops at the first FAILURE) and Fallback (stops at the first SUCCESS), with their
// asynchronous variants, which yield with a wake-up signal after each child that finished at once.
#include "airet/bt/node.hpp"

namespace airet::bt {

class ShortCircuitNode : public ControlNode {
 public:
  ShortCircuitNode(const std::string& n, const NodeConfig& c, bool async, NodeStatus stop_on)
      : ControlNode(n, c),
        async_(async),
        stop_on_(stop_on),
        go_on_(stop_on == NodeStatus::FAILURE ? NodeStatus::SUCCESS : NodeStatus::FAILURE) {}

 protected:
  NodeStatus tick() override;
  void halt() override;

 private:
  bool async_;
  NodeStatus stop_on_;
  NodeStatus go_on_;
  size_t current_ = 0;
  size_t skipped_ = 0;
};

}  // namespace airet::bt
