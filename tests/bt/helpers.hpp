#pragma once
// Test nodes whose result the test sets, and which count ticks and halts.
#include <map>
#include <string>

#include "airet/bt/factory.hpp"

namespace airet::bt::testing {

// Shared switchboard: test_node name -> status to return; counters per name.
struct Board {
  std::map<std::string, NodeStatus> result;
  std::map<std::string, int> ticks;
  std::map<std::string, int> halts;
};

inline Board& board() {
  static Board b;
  return b;
}

// An asynchronous action: returns board().result[name] (RUNNING by default).
class TestAction : public StatefulActionNode {
 public:
  TestAction(const std::string& name, const NodeConfig& config)
      : StatefulActionNode(name, config) {}
  NodeStatus onStart() override { return onRunning(); }
  NodeStatus onRunning() override {
    board().ticks[name()]++;
    auto it = board().result.find(name());
    return it == board().result.end() ? NodeStatus::RUNNING : it->second;
  }
  void onHalted() override { board().halts[name()]++; }
};

inline void resetBoard() {
  board() = Board{};
}

inline std::string wrap(const std::string& body) {
  return "<root BTCPP_format=\"4\"><BehaviorTree ID=\"Main\">" + body + "</BehaviorTree></root>";
}

inline void registerTestNodes(BehaviorTreeFactory& factory) {
  factory.registerNodeType<TestAction>("TestAction");
}

}  // namespace airet::bt::testing
