#pragma once
// Script and ScriptCondition: run a script (the condition tests its result).
#include "../model_ports.hpp"
#include "airet/bt/node.hpp"

namespace airet::bt {

class ScriptNode : public SyncActionNode {
 public:
  ScriptNode(const std::string& n, const NodeConfig& c, bool condition)
      : SyncActionNode(n, c), condition_(condition) {
    const std::string raw = getRawPortValue("code");
    if (!isBlackboardPointer(raw)) load();
  }
  static ModelPorts providedPorts() {
    return {InputPort<std::string>("code", "Piece of code that can be parsed")};
  }
  // ScriptCondition's: in BT.CPP an untyped port with its own description.
  static ModelPorts conditionPorts() {
    return {InputPort("code", "Piece of code that can be parsed. Must return false or true")};
  }
  NodeType type() const override { return condition_ ? NodeType::CONDITION : NodeType::ACTION; }

 protected:
  NodeStatus tick() override;

 private:
  void load() {
    std::string code;
    if (!getInput("code", code))
      throw RuntimeError(std::string("Missing port [code] in ") +
                         (condition_ ? "ScriptCondition" : "Script"));
    if (code == code_ && executor_) return;
    auto fn = parseScript(code);
    if (!fn) throw RuntimeError(fn.error());
    executor_ = fn.value();
    code_ = code;
  }
  bool condition_;
  std::string code_;
  ScriptFunction executor_;
};

}  // namespace airet::bt
