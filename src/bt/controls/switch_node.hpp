#pragma once
// Switch2..Switch6: ticks the child whose case_N equals `variable`, else the last one.
#include "../model_ports.hpp"
#include "airet/bt/node.hpp"

namespace airet::bt {

// Equal as strings, as integers (enums included) or as reals (float epsilon), as in BT.CPP.
bool checkStringEquality(const std::string& a, const std::string& b, const ScriptingEnums* enums);

template <size_t N>
class SwitchNode : public ControlNode {
 public:
  using ControlNode::ControlNode;
  static ModelPorts providedPorts() {
    ModelPorts ports;
    ports.insert(InputPort<std::string>("variable"));
    for (size_t i = 1; i <= N; ++i)
      ports.insert(InputPort<std::string>("case_" + std::to_string(i)));
    return ports;
  }

 protected:
  NodeStatus tick() override {
    int match = static_cast<int>(N);
    std::string variable, value;
    if (getInput("variable", variable)) {
      for (size_t i = 0; i < N; ++i) {
        if (getInput("case_" + std::to_string(i + 1), value) &&
            checkStringEquality(variable, value, config().enums.get())) {
          match = static_cast<int>(i);
          break;
        }
      }
    }
    if (running_child_ != -1 && running_child_ != match)
      haltChild(static_cast<size_t>(running_child_));
    const NodeStatus s = children_[static_cast<size_t>(match)]->executeTick();
    if (s == NodeStatus::SKIPPED) {
      running_child_ = -1;
      return s;
    }
    if (s == NodeStatus::RUNNING) {
      running_child_ = match;
    } else {
      resetChildren();
      running_child_ = -1;
    }
    return s;
  }
  void halt() override {
    running_child_ = -1;
    ControlNode::halt();
  }

 private:
  int running_child_ = -1;
};

}  // namespace airet::bt
