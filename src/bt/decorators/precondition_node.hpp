#pragma once
// Precondition: ticks the child only if the script `if` is true, else returns `else`.
#include "../model_ports.hpp"
#include "airet/bt/node.hpp"

namespace airet::bt {

class PreconditionNode : public DecoratorNode {
 public:
  using DecoratorNode::DecoratorNode;
  static ModelPorts providedPorts() {
    return {
        InputPort<std::string>("if"),
        InputPort<NodeStatus>("else", NodeStatus::FAILURE, "Return status if condition is false")};
  }

 protected:
  NodeStatus tick() override;
  void halt() override;

 private:
  void loadExecutor() {
    std::string script;
    if (!getInput("if", script)) throw RuntimeError("Missing parameter [if] in Precondition");
    if (script == script_ && executor_) return;
    auto fn = parseScript(script);
    if (!fn) throw RuntimeError(fn.error());
    executor_ = fn.value();
    script_ = script;
  }
  std::string script_;
  ScriptFunction executor_;
  bool children_running_ = false;
};

}  // namespace airet::bt
