// SubTree blackboards: remapping, {=}, constants, _autoremap, TreeNodesModel defaults, @key.
#include <gtest/gtest.h>

#include "helpers.hpp"

using namespace airet::bt;

namespace {
Tree make(BehaviorTreeFactory& f, const std::string& xml) {
  return f.createTreeFromText(xml);
}
}  // namespace

TEST(SubTree, RemappingWritesThroughToTheParent) {
  BehaviorTreeFactory f;
  auto t = make(f, R"(<root BTCPP_format="4" main_tree_to_execute="Main">
    <BehaviorTree ID="Main"><Sequence>
      <Script code="goal := 'shelf'"/>
      <SubTree ID="Child" target="{goal}" out="{result}" item="{=}" speed="0.5" n="3"/>
    </Sequence></BehaviorTree>
    <BehaviorTree ID="Child"><Script code="out := target .. '!'; item := speed * n; local := 1"/></BehaviorTree>
  </root>)");
  EXPECT_EQ(t.tickOnce(), NodeStatus::SUCCESS);
  auto bb = t.rootBlackboard();
  EXPECT_EQ(bb->get<std::string>("result").value(), "shelf!");
  EXPECT_DOUBLE_EQ(bb->get<double>("item").value(), 1.5);
  EXPECT_FALSE(bb->getEntry("local"));  // child-local entry
  EXPECT_FALSE(bb->getEntry("speed"));  // constants stay in the child
  EXPECT_EQ(t.subtrees().size(), 2u);
  EXPECT_EQ(t.subtrees()[1]->blackboard->getAny("n").type(), std::type_index(typeid(int)));
}

TEST(SubTree, AutoremapSharesEveryEntry) {
  BehaviorTreeFactory f;
  auto t = make(f, R"(<root BTCPP_format="4" main_tree_to_execute="Main">
    <BehaviorTree ID="Main"><Sequence><Script code="a := 1"/>
      <SubTree ID="Child" _autoremap="true"/></Sequence></BehaviorTree>
    <BehaviorTree ID="Child"><Script code="b := a + 1; _hidden := 5"/></BehaviorTree>
  </root>)");
  EXPECT_EQ(t.tickOnce(), NodeStatus::SUCCESS);
  EXPECT_DOUBLE_EQ(t.rootBlackboard()->get<double>("b").value(), 2);
  EXPECT_FALSE(t.rootBlackboard()->getEntry("_hidden"));
}

TEST(SubTree, RootBlackboardWithAt) {
  BehaviorTreeFactory f;
  auto t = make(f, R"(<root BTCPP_format="4" main_tree_to_execute="Main">
    <BehaviorTree ID="Main"><SubTree ID="A"/></BehaviorTree>
    <BehaviorTree ID="A"><SubTree ID="B"/></BehaviorTree>
    <BehaviorTree ID="B"><Script code="@deep := 'yes'"/></BehaviorTree>
  </root>)");
  EXPECT_EQ(t.tickOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(t.rootBlackboard()->get<std::string>("deep").value(), "yes");
}

TEST(SubTree, ModelDefaultsAndMandatoryPorts) {
  const std::string trees = R"(
    <BehaviorTree ID="Child"><Script code="out := 'x' .. speed"/></BehaviorTree>
    <TreeNodesModel><SubTree ID="Child">
      <input_port name="speed" default="2"/><output_port name="out" default="{res}"/>
      <input_port name="target"/>
    </SubTree></TreeNodesModel>)";
  BehaviorTreeFactory f;
  EXPECT_THROW(
      make(
          f,
          R"(<root BTCPP_format="4" main_tree_to_execute="Main"><BehaviorTree ID="Main"><SubTree ID="Child"/></BehaviorTree>)" +
              trees + "</root>"),
      RuntimeError);
  BehaviorTreeFactory g;
  auto t = make(
      g,
      R"(<root BTCPP_format="4" main_tree_to_execute="Main"><BehaviorTree ID="Main"><SubTree ID="Child" target="{t}"/></BehaviorTree>)" +
          trees + "</root>");
  EXPECT_EQ(t.tickOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(t.rootBlackboard()->get<std::string>("res").value(), "x2");
}

TEST(SubTree, HaltPropagatesIntoSubtrees) {
  BehaviorTreeFactory f;
  airet::bt::testing::resetBoard();
  airet::bt::testing::registerTestNodes(f);
  auto t = make(f, R"(<root BTCPP_format="4" main_tree_to_execute="Main">
    <BehaviorTree ID="Main"><ReactiveSequence><ScriptCondition code="go"/><SubTree ID="S"/></ReactiveSequence></BehaviorTree>
    <BehaviorTree ID="S"><TestAction name="inner"/></BehaviorTree></root>)");
  t.rootBlackboard()->set("go", true);
  EXPECT_EQ(t.tickOnce(), NodeStatus::RUNNING);
  t.rootBlackboard()->set("go", false);
  EXPECT_EQ(t.tickOnce(), NodeStatus::FAILURE);
  EXPECT_EQ(airet::bt::testing::board().halts["inner"], 1);
}
