// _failureIf, _successIf, _skipIf, _while, _onSuccess, _onFailure, _onHalted, _post.
#include <gtest/gtest.h>

#include "helpers.hpp"

using namespace airet::bt;
using namespace airet::bt::testing;

namespace {
struct ConditionsTest : ::testing::Test {
  BehaviorTreeFactory factory;
  void SetUp() override {
    resetBoard();
    registerTestNodes(factory);
  }
  Tree make(const std::string& body) { return factory.createTreeFromText(wrap(body)); }
};
}  // namespace

TEST_F(ConditionsTest, PreConditionsReplaceTheTick) {
  EXPECT_EQ(make("<AlwaysSuccess _failureIf=\"true\"/>").tickOnce(), NodeStatus::FAILURE);
  EXPECT_EQ(make("<AlwaysFailure _successIf=\"1 &lt; 2\"/>").tickOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(make("<AlwaysFailure _skipIf=\"true\"/>").tickOnce(), NodeStatus::SKIPPED);
  EXPECT_EQ(make("<AlwaysFailure _while=\"false\"/>").tickOnce(), NodeStatus::SKIPPED);
  // order: _failureIf before _successIf
  EXPECT_EQ(make("<AlwaysSuccess _successIf=\"true\" _failureIf=\"true\"/>").tickOnce(),
            NodeStatus::FAILURE);
}

TEST_F(ConditionsTest, WhileHaltsARunningNode) {
  auto t = make(
      "<Sequence><TestAction name=\"A\" _while=\"go\" _onHalted=\"halted := true\"/></Sequence>");
  t.rootBlackboard()->set("go", true);
  EXPECT_EQ(t.tickOnce(), NodeStatus::RUNNING);
  t.rootBlackboard()->set("go", false);
  EXPECT_EQ(t.tickOnce(), NodeStatus::SKIPPED);
  EXPECT_EQ(board().halts["A"], 1);
  EXPECT_TRUE(t.rootBlackboard()->getEntry("halted"));
}

TEST_F(ConditionsTest, PreConditionsAreNotCheckedWhileRunning) {
  auto t = make("<TestAction name=\"A\" _failureIf=\"stop\"/>");
  t.rootBlackboard()->set("stop", false);
  EXPECT_EQ(t.tickOnce(), NodeStatus::RUNNING);
  t.rootBlackboard()->set("stop", true);
  EXPECT_EQ(t.tickOnce(), NodeStatus::RUNNING);
}

TEST_F(ConditionsTest, PostConditionsRunInOrder) {
  auto t = make(
      "<Sequence><AlwaysSuccess _onSuccess=\"log := 's'\" _post=\"log := log .. 'p'\"/>"
      "<ForceSuccess><AlwaysFailure _onFailure=\"f := 1\" _post=\"log := log .. "
      "'q'\"/></ForceSuccess></Sequence>");
  EXPECT_EQ(t.tickOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(t.rootBlackboard()->get<std::string>("log").value(), "spq");
  EXPECT_EQ(t.rootBlackboard()->get<int>("f").value(), 1);
}

TEST_F(ConditionsTest, SkippedNodeStaysIdle) {
  auto t = make(
      "<Sequence><AlwaysSuccess name=\"s\" _skipIf=\"true\"/><TestAction name=\"A\"/></Sequence>");
  EXPECT_EQ(t.tickOnce(), NodeStatus::RUNNING);
  for (auto* n : t.nodes())
    if (n->name() == "s") {
      EXPECT_EQ(n->status(), NodeStatus::IDLE);
    }
}
