// The C++ API for custom nodes: typed ports, sync/stateful actions, conditions, lambdas, enums.
#include <gtest/gtest.h>

#include "airet/bt/factory.hpp"

using namespace airet::bt;

namespace {

struct Pose {
  double x = 0, y = 0;
};
}  // namespace

// Custom port types are converted from their XML literal by a specialisation.
template <>
Pose airet::bt::convertFromString<Pose>(std::string_view text) {
  auto parts = splitString(text, ';');
  if (parts.size() != 2) throw RuntimeError("a Pose is \"x;y\"");
  return Pose{convertFromString<double>(parts[0]), convertFromString<double>(parts[1])};
}

namespace {

class ComputeGrasp : public SyncActionNode {
 public:
  ComputeGrasp(const std::string& name, const NodeConfig& config) : SyncActionNode(name, config) {}
  static PortsList providedPorts() {
    return {InputPort<double>("width", 0.08, "opening in m"), InputPort<Pose>("target"),
            OutputPort<Pose>("grasp"), OutputPort<bool>("ok")};
  }

 protected:
  NodeStatus tick() override {
    const double width = getInput<double>("width").value();
    auto target = getInput<Pose>("target");
    if (!target) return NodeStatus::FAILURE;
    setOutput("grasp", Pose{target.value().x + width, target.value().y});
    setOutput("ok", true);
    return NodeStatus::SUCCESS;
  }
};

// Runs for `cycles` ticks, then succeeds; records halts.
class MoveArm : public StatefulActionNode {
 public:
  MoveArm(const std::string& name, const NodeConfig& config) : StatefulActionNode(name, config) {}
  static PortsList providedPorts() { return {InputPort<int>("cycles", 2, "ticks to run")}; }
  static inline int halted = 0;
  NodeStatus onStart() override {
    remaining_ = getInput<int>("cycles").value();
    return NodeStatus::RUNNING;
  }
  NodeStatus onRunning() override {
    return --remaining_ > 0 ? NodeStatus::RUNNING : NodeStatus::SUCCESS;
  }
  void onHalted() override { ++halted; }

 private:
  int remaining_ = 0;
};

}  // namespace

TEST(CustomNodes, TypedPortsLiteralsDefaultsAndOutputs) {
  BehaviorTreeFactory f;
  f.registerNodeType<ComputeGrasp>("ComputeGrasp");
  auto t = f.createTreeFromText(
      "<root BTCPP_format=\"4\"><BehaviorTree ID=\"M\"><ComputeGrasp target=\"1;2\" grasp=\"{g}\" "
      "ok=\"{ok}\"/></BehaviorTree></root>");
  EXPECT_EQ(t.tickOnce(), NodeStatus::SUCCESS);
  auto g = t.rootBlackboard()->get<Pose>("g");
  ASSERT_TRUE(g);
  EXPECT_DOUBLE_EQ(g.value().x, 1.08);
  EXPECT_DOUBLE_EQ(g.value().y, 2);
  EXPECT_EQ(t.rootBlackboard()->getAny("ok").toString(), "true");
  // A literal that does not convert is a load-time error.
  BehaviorTreeFactory f2;
  f2.registerNodeType<ComputeGrasp>("ComputeGrasp");
  EXPECT_THROW(
      f2.createTreeFromText("<root BTCPP_format=\"4\"><BehaviorTree ID=\"M\"><ComputeGrasp "
                            "target=\"1\" grasp=\"{g}\"/></BehaviorTree></root>"),
      RuntimeError);
}

TEST(CustomNodes, StatefulActionRunsAndIsHalted) {
  BehaviorTreeFactory f;
  f.registerNodeType<MoveArm>("MoveArm");
  MoveArm::halted = 0;
  auto t = f.createTreeFromText(
      "<root BTCPP_format=\"4\"><BehaviorTree ID=\"M\"><MoveArm "
      "cycles=\"3\"/></BehaviorTree></root>");
  int ticks = 0;
  NodeStatus s;
  do {
    s = t.tickOnce();
    ++ticks;
  } while (s == NodeStatus::RUNNING);
  EXPECT_EQ(ticks, 4);  // onStart, then three onRunning
  auto t2 = f.createTreeFromText(
      "<root BTCPP_format=\"4\"><BehaviorTree ID=\"M\"><ReactiveSequence><ScriptCondition "
      "code=\"go\"/><MoveArm cycles=\"5\"/></ReactiveSequence></BehaviorTree></root>");
  t2.rootBlackboard()->set("go", true);
  EXPECT_EQ(t2.tickOnce(), NodeStatus::RUNNING);
  t2.rootBlackboard()->set("go", false);
  EXPECT_EQ(t2.tickOnce(), NodeStatus::FAILURE);
  EXPECT_EQ(MoveArm::halted, 1);
}

TEST(CustomNodes, LambdaActionsConditionsAndEnums) {
  BehaviorTreeFactory f;
  int calls = 0;
  f.registerSimpleAction("Count",
                         [&](TreeNode& node) {
                           calls += node.getInput<int>("by").value();
                           return NodeStatus::SUCCESS;
                         },
                         {InputPort<int>("by", 1, "increment")});
  f.registerSimpleCondition("IsEven", [&](TreeNode&) {
    return calls % 2 == 0 ? NodeStatus::SUCCESS : NodeStatus::FAILURE;
  });
  f.registerScriptingEnum("BLUE", 3);
  auto t = f.createTreeFromText(
      "<root BTCPP_format=\"4\"><BehaviorTree ID=\"M\"><Sequence><Count/><Count "
      "by=\"{step}\"/><IsEven/>"
      "<Script code=\"c := BLUE\"/></Sequence></BehaviorTree></root>");
  t.rootBlackboard()->set("step", 3);
  EXPECT_EQ(t.tickOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(calls, 4);
  EXPECT_DOUBLE_EQ(t.rootBlackboard()->get<double>("c").value(), 3);
  EXPECT_THROW(f.registerSimpleAction("Count", [](TreeNode&) { return NodeStatus::SUCCESS; }),
               LogicError);
}

TEST(CustomNodes, SyncActionMustNotReturnRunning) {
  BehaviorTreeFactory f;
  f.registerSimpleAction("Bad", [](TreeNode&) { return NodeStatus::RUNNING; });
  auto t = f.createTreeFromText(
      "<root BTCPP_format=\"4\"><BehaviorTree ID=\"M\"><Bad/></BehaviorTree></root>");
  EXPECT_THROW(t.tickOnce(), LogicError);
}

TEST(CustomNodes, PortTypeConflictIsALoadError) {
  BehaviorTreeFactory f;
  f.registerNodeType<ComputeGrasp>("ComputeGrasp");
  f.registerNodeType<MoveArm>("MoveArm");
  EXPECT_THROW(
      f.createTreeFromText("<root BTCPP_format=\"4\"><BehaviorTree "
                           "ID=\"M\"><Sequence><ComputeGrasp target=\"1;2\" grasp=\"{x}\"/>"
                           "<MoveArm cycles=\"{x}\"/></Sequence></BehaviorTree></root>"),
      RuntimeError);
}

TEST(CustomNodes, ManifestsListBuiltInsAndRegistrationsMadeLater) {
  // Factories share the built-ins; manifests() lists them with the factory's own nodes, and a
  // reference taken before a registration or removal sees it.
  BehaviorTreeFactory f;
  const auto& manifests = f.manifests();
  EXPECT_TRUE(manifests.contains("Sequence"));
  EXPECT_FALSE(manifests.contains("Later"));
  f.registerSimpleAction("Later", [](TreeNode&) { return NodeStatus::SUCCESS; });
  EXPECT_TRUE(manifests.contains("Later"));
  EXPECT_TRUE(manifests.contains("Sequence"));
  EXPECT_THROW(f.registerSimpleAction("Sequence", [](TreeNode&) { return NodeStatus::SUCCESS; }),
               LogicError);
  EXPECT_THROW(f.unregisterBuilder("Sequence"), LogicError);
  EXPECT_TRUE(f.unregisterBuilder("Later"));
  EXPECT_FALSE(manifests.contains("Later"));
  BehaviorTreeFactory other;  // another factory does not see this one's nodes
  f.registerSimpleAction("Mine", [](TreeNode&) { return NodeStatus::SUCCESS; });
  EXPECT_FALSE(other.manifests().contains("Mine"));
  EXPECT_EQ(other.builtinNodes(), f.builtinNodes());
}
