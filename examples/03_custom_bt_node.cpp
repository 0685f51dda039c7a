// Example 03 — a behaviour-tree node of your own beside the built-in ones, in a
// BehaviorTree.CPP v4 tree: a synchronous action with an input and an output port.
#include <cstdio>
#include <string>

#include "airet/bt/factory.hpp"

// A node is a class with a constructor (name, config) and a static providedPorts().
class Greet : public airet::bt::SyncActionNode {
 public:
  Greet(const std::string& name, const airet::bt::NodeConfig& config)
      : SyncActionNode(name, config) {}

  static airet::bt::PortsList providedPorts() {
    return {airet::bt::InputPort<std::string>("who", "whom to greet"),
            airet::bt::OutputPort<std::string>("said", "what was said")};
  }

 protected:
  airet::bt::NodeStatus tick() override {
    const auto who = getInput<std::string>("who");
    if (!who) return airet::bt::NodeStatus::FAILURE;  // a missing port is the tree's mistake
    const std::string line = "hello, " + who.value();
    std::printf("%s\n", line.c_str());
    setOutput("said", line);
    return airet::bt::NodeStatus::SUCCESS;
  }
};

int main() {
  airet::bt::BehaviorTreeFactory factory;
  factory.registerNodeType<Greet>("Greet");

  // The output of one node feeds the next through the blackboard entry {said}.
  const auto tree = R"(
    <root BTCPP_format="4" main_tree_to_execute="Main">
      <BehaviorTree ID="Main">
        <Sequence>
          <Greet who="Tiago" said="{said}"/>
          <Greet who="{said}"/>
        </Sequence>
      </BehaviorTree>
    </root>)";
  auto t = factory.createTreeFromText(tree);
  const auto status = t.tickWhileRunning();
  std::printf("tree: %s\n", airet::bt::toStr(status));
  return status == airet::bt::NodeStatus::SUCCESS ? 0 : 1;
}
